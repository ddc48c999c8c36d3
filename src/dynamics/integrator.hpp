#pragma once
// Explicit central-difference time stepping in velocity-Verlet form (algebraically the leapfrog
// scheme of LS-DYNA/OpenRadioss, with velocities also available at whole steps):
//   v(n+1/2) = v(n) + a(n) dt/2;  x(n+1) = x(n) + v(n+1/2) dt;  forces at n+1 (velocity-dependent
//   forces see v(n+1/2));  v(n+1) = v(n+1/2) + a(n+1) dt/2.
// Rigid bodies: angular momentum kicks by the torque, free rotation by the symplectic splitting
// of rigid_rotation.hpp. After step() the State is consistent at one time: positions,
// velocities, accelerations, element forces and energies all at State::time.
#include "model/model.hpp"
#include "model/state.hpp"

namespace necksim {

/// Computes forces and accelerations at the initial time (call once after makeState()).
void initialize(const Model& m, State& s);

/// Advances the state by s.dt. Allocates nothing.
void step(const Model& m, State& s);

/// Sums element, gravity and load forces into the accumulators at the current positions
/// (velocities as stored). `first` marks the initial evaluation (no work increments).
void computeForces(const Model& m, State& s, bool first);

/// Moves the clock to t (s) with the model at rest: free bodies and nodes stop where they are
/// (their kinetic energy is booked as external work, as kinetic damping does) and the forces and
/// accelerations are evaluated there without work increments. The drives must be constant between
/// s.time and t (run/settling.hpp checks it): the end of a converged settling.
void restAt(const Model& m, State& s, double t);

/// Kinetic energy (J) of the current state.
double kineticEnergy(const Model& m, const State& s);

}  // namespace necksim
