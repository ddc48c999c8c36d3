#pragma once
// Fluid cavities in the engine's force loop (solids/fluid_cavity.hpp): the enclosed volume of
// each cavity's surface gives its pressure p = K ln(V0 / V), which pushes on the surface nodes
// (f_I = p dV/dx_I; on nodes tied to a rigid body it reaches the body through the tie). The
// fluid is conservative: its stored energy W(V) is internal energy, and the work done on it is
// the increment of W, so the balance error measures the scheme's own non-conservation (as for
// the elastic solids). Each cavity's pressure mode has its exact stable step, 2 / w with
// w^2 = (K / V) g^T M^-1 g, updated at every evaluation.
#include <span>
#include <string>

#include "model/model.hpp"
#include "model/state.hpp"

namespace necksim::forces {

/// Adds the pressure forces of all fluid cavities; updates their volume, pressure, energy and
/// step (State::solids.cavities). `first`: the initial evaluation.
void accumulateFluidCavities(const Model& m, State& s, bool first);

/// g^T M^-1 g of cavity `c` (m^4/kg) for the volume gradient g (local nodes): free nodes
/// |g_I|^2 / m_I; nodes on a rigid body move with it (translation and rotation: |sum g|^2 / M +
/// T^T I^-1 T, T = sum (x_I - x_body) x g_I); fixed and prescribed nodes and bodies do not move
/// (FluidCavity::rigid_slot). rigid_force, rigid_torque: scratch of c.rigid_bodies.size().
double cavityMobility(const Model& m, const FluidCavity& c, std::span<const Vec3> g,
                      std::span<const Vec3> node_x, std::span<const double> node_inv_mass,
                      std::span<const Vec3> body_x, std::span<const Mat3> body_R,
                      std::span<Vec3> rigid_force, std::span<Vec3> rigid_torque);

/// The first cavity whose volume went non-positive or non-finite, as "fluid cavity 'c' (defined
/// at FILE:LINE:COL): ...", or empty.
std::string cavityCulprit(const Model& m, const State& s);

}  // namespace necksim::forces
