#pragma once
// Compiled continuum part of the Model (immutable during a run) and its State part (sized once
// by initSolidsState, called from makeState). SI units.
//
// Solid nodes are engine nodes: solid b owns the contiguous node range
// [node_base, node_base + node_count) of the node table, and its connectivity is local to that
// range, so the element kernels read State::node_x / node_v / node_f directly (no gather).
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "contact/node_to_surface.hpp"
#include "core/curve.hpp"
#include "core/error.hpp"
#include "core/math.hpp"
#include "core/thread_pool.hpp"
#include "solids/fluid_cavity.hpp"
#include "solids/hex8.hpp"

namespace necksim {

/// A step below this fraction of the initial step means an element is collapsing (or a penalty
/// spring on a light body stiffening without bound): the run stops instead of creeping on
/// (LS-DYNA stops on *CONTROL_TERMINATION DTMIN in the same way; its default is no limit). With
/// dynamic mass scaling the same fraction of the target step marks an element that would need
/// 10^6 times its mass: it gets none and the run stops (forces::addMassDuringRun).
inline constexpr double kMinStepRatio = 1e-3;

/// One [[solid]] as an element block.
struct SolidBlock {
  std::string name;
  SourceLoc loc;
  std::string material_kind;
  solids::Hex8Params params;
  solids::MaterialParams material;
  std::vector<std::array<int, 8>> connectivity;   // (n_el) local node indices
  std::vector<solids::Hex8Reference> reference;   // (n_el)
  std::vector<solids::Hex8GaussReference> gauss;  // (n_el) SelectiveReduced, else empty
  std::vector<solids::MaterialAxes> axes;         // (n_el) or empty
  std::vector<long> element_ids, node_ids;        // user ids (n_el), (n_nodes)
  std::vector<SourceLoc> element_locs;            // (n_el) or empty
  std::int32_t node_base = 0, node_count = 0;     // engine node range
  std::vector<double>
      dt_factor;                 // (n_el) sqrt(scaled / material mass) when mass-scaled, else empty
  double mass = 0.0;             // kg, from the material density
  double added_mass = 0.0;       // kg, mass scaling
  double mass_scaling_dt = 0.0;  // s, requested step (0: none)
  bool mass_scaling_dynamic = false;  // mass is also added during the run (forces/solid_blocks.hpp)
  bool per_element = false;       // keep every element's outputs (stress channels, mass scaling)
  bool work_from_forces = false;  // viscoelastic: internal work as the integral of f . dx
  std::size_t history_per_element = 0;
  double dt0 = 0.0;      // s, smallest element step at the initial configuration
  int dt0_element = -1;  // its element index
  [[nodiscard]] solids::Hex8Block block() const {
    return solids::Hex8Block{&params, &material, connectivity, reference, gauss, axes};
  }
};

/// One [[contact]] interface.
struct ContactInterface {
  std::string name;
  SourceLoc loc;
  enum class Master : std::uint8_t { Segments, Plane, Ellipsoid } master = Master::Plane;
  contact::PenaltyParams params;        // stiffness set per slave / segment
  std::vector<int> slaves;              // global node indices
  std::vector<double> slave_stiffness;  // (n_slaves) N/m, analytic masters (Scale / Value)
  contact::NodeToSurfaceSpec surface;   // Segments: slaves, segments, stiffness, search
  std::int32_t body = -1;               // analytic master carrier (-1: ground)
  Vec3 point =
      Vec3::Zero();  // Plane point / ellipsoid centre: body principal frame (ground: world)
  Vec3 normal = Vec3::UnitZ();       // Plane normal, same frame
  Mat3 rotation = Mat3::Identity();  // Ellipsoid axes, same frame
  Vec3 semi_axes = Vec3::Ones();     // m
  std::vector<int> involved;         // slave and master nodes (sorted): their forces make the work
  int curve = -1;                    // index into SolidsTable::contact_curves (Curve law)
  double k_max = 0.0;                // N/m, largest penalty tangent (time step)
  double dt0 = 0.0;                  // s, penalty stable step at t0
  std::string dt0_what;              // "contact 'c' (node block.12)"
};

/// One [[fluid_cavity]] (solids/fluid_cavity.hpp).
struct FluidCavity {
  std::string name;
  SourceLoc loc;
  solids::CavitySurface surface;  // faces over local indices into `nodes`
  std::vector<int> nodes;         // global node indices (local -> global)
  // per local node: -1 free node, -2 does not move (fixed, prescribed, or on a fixed or
  // prescribed body), else its slot in rigid_bodies (the moving bodies that carry cavity nodes)
  std::vector<int> rigid_slot;
  std::vector<int> rigid_bodies;
  double bulk_modulus = 0.0;  // Pa
  double V0 = 0.0;            // m^3, enclosed at t0
  double fluid_mass = 0.0;    // kg, density x V0 (lumped onto `nodes`)
  double dt0 = 0.0;           // s, stable step of the pressure mode at t0
};

struct SolidsTable {
  std::vector<SolidBlock> blocks;
  std::vector<ContactInterface> contacts;
  std::vector<FluidCavity> cavities;
  std::vector<LoadCurve>
      contact_curves;                // force-penetration curves (PenaltyParams point into this)
  std::vector<double> contact_mass;  // (n_nodes) kg: node mass, or the body mass of a tied node
  double added_mass = 0.0;           // kg, total of mass scaling
  [[nodiscard]] bool empty() const {
    return blocks.empty() && contacts.empty() && cavities.empty();
  }

  SolidsTable() = default;
  SolidsTable(SolidsTable&&) noexcept = default;
  SolidsTable& operator=(SolidsTable&&) noexcept = default;
  // A copy points its contacts' force curves at its own copy of the curves.
  SolidsTable(const SolidsTable& o)
      : blocks(o.blocks),
        contacts(o.contacts),
        cavities(o.cavities),
        contact_curves(o.contact_curves),
        contact_mass(o.contact_mass),
        added_mass(o.added_mass) {
    relinkCurves();
  }
  SolidsTable& operator=(const SolidsTable& o) {
    if (this != &o) {
      SolidsTable c(o);
      *this = std::move(c);
    }
    return *this;
  }
  void relinkCurves() {
    for (auto& c : contacts) {
      const LoadCurve* p =
          c.curve >= 0 ? &contact_curves[static_cast<std::size_t>(c.curve)] : nullptr;
      c.params.force_curve = p;
      c.surface.params.force_curve = p;
    }
  }
};

// --- State ----------------------------------------------------------------------------------

struct SolidBlockState {
  std::vector<double> history;                  // (n_el x history_per_element)
  std::vector<solids::Hex8Output> per_element;  // (n_el) when SolidBlock::per_element
  std::vector<double> f, f_prev;                // (node_count x 3) work_from_forces only, N
  solids::Hex8BlockTotals totals;               // of the last evaluation
  double stored = 0.0;                          // J, strain + hourglass of the last evaluation
  double hourglass_dissipated = 0.0;            // J, cumulative
  double bulk_viscosity_dissipated = 0.0;       // J, cumulative
  double work = 0.0;                            // J, cumulative work done on the block
  double work_step = 0.0;                       // J, work done on it in the last evaluation
  double dt = 0.0;  // s, current smallest element step (mass scaling applied)
  int dt_element = -1;
  std::vector<double> dt_factor;  // (n_el) SolidBlock::dt_factor, raised by mass added in the run
  double added_mass = 0.0;        // kg, added during the run (dynamic mass scaling)
};

struct ContactState {
  contact::NodeToSurfaceWorkspace workspace;       // Segments
  std::vector<contact::ContactPointState> points;  // (n_slaves)
  std::vector<double> f_all;   // (n_nodes x 3) Segments: scratch, zero outside a call
  std::vector<double> f_prev;  // (involved x 3) N, contact forces of the last evaluation
  Vec3 body_f_prev = Vec3::Zero(),
       body_t_prev = Vec3::Zero();  // analytic master: reaction on its body
  double work = 0.0;  // J, work done by the contact forces (LS-DYNA's sliding interface energy)
  Vec3 force = Vec3::Zero();  // N, resultant on the slave nodes
  double normal_force = 0.0;  // N, sum of the normal forces
  double penetration = 0.0;   // m, largest
  double stored = 0.0;        // J, normal + tangential penalty energy now
  double friction_dissipated = 0.0, damping_dissipated = 0.0;  // J, cumulative
  int active = 0;                                              // slave nodes in contact
  double dt = 0.0;                                             // s, current penalty stable step
};

struct FluidCavityState {
  double volume = 0.0;                           // m^3
  double pressure = 0.0;                         // Pa
  double peak_pressure = 0.0, min_volume = 0.0;  // Pa, m^3: extremes so far
  double stored = 0.0;                           // J, fluid energy W(V) of the last evaluation
  double dt = 0.0;                               // s, current stable step of the pressure mode
  std::vector<Vec3> x, gradient;                 // (nodes) scratch: positions, dV/dx
  std::vector<Vec3> rigid_force, rigid_torque;   // (rigid_bodies) scratch: sum g, sum r x g
};

struct SolidsState {
  std::vector<SolidBlockState> blocks;
  std::vector<ContactState> contacts;
  std::vector<FluidCavityState> cavities;
  double dt = 0.0;          // s, smallest current step of blocks and contacts (inf if none)
  double regular_dt = 0.0;  // s, step between outputs after the last reduction (0: the chosen step)
  int dt_reductions = 0;    // times the runner lowered the step for the solids
  double added_mass = 0.0;  // kg, total added during the run (dynamic mass scaling)
  // an element of a dynamically mass-scaled block whose material step fell below kMinStepRatio x
  // the target (collapsing; given no mass): block and element index, -1 if none
  int collapsed_block = -1, collapsed_element = -1;
  double collapsed_dt = 0.0;  // s, its material step then
  // simulation.threads > 1: the blocks in groups that share no node (blocks on the same nodes
  // stay together, in block order), one task per group on the pool (forces/solid_blocks.cpp)
  std::shared_ptr<ThreadPool> pool;
  std::vector<std::vector<std::int32_t>> block_groups;

  /// Sets dt to the smallest current step of the blocks, contacts and cavities (inf if none).
  void refreshStep() {
    dt = std::numeric_limits<double>::infinity();
    for (const auto& b : blocks) dt = std::min(dt, b.dt);
    for (const auto& c : contacts) dt = std::min(dt, c.dt);
    for (const auto& c : cavities) dt = std::min(dt, c.dt);
  }
};

}  // namespace necksim
