#pragma once
// The State: everything that changes during a run (MuJoCo mjData / Simbody State idea). A run can
// be copied, restarted or run many times over one Model. Sized once by makeState(); step() never
// allocates.
#include <array>
#include <cstdint>
#include <vector>

#include "contact/penalty.hpp"
#include "core/math.hpp"
#include "forces/laws/general_spring.hpp"
#include "forces/laws/ligament.hpp"
#include "model/control_model.hpp"
#include "model/solids_model.hpp"

namespace necksim {

struct Model;

struct EnergyState {
  double kinetic = 0;  // J, at the current time, from the whole-step velocities
  // J, kinetic energy of the central-difference scheme, sum of m v(n-1/2).v(n+1/2) / 2: with it the
  // discrete energy of linear elastic systems is conserved exactly for any stable step, so the
  // balance error measures real non-conservation instead of the O((w dt)^2) phase error of the
  // whole-step velocities (with v(n -/+ 1/2) = v(n) -/+ a(n) dt/2 it is kinetic - sum m a^2 dt^2 /
  // 8).
  double kinetic_discrete = 0;
  double internal = 0;       // J, stored in elements now
  double work_internal = 0;  // J, cumulative work done on all elements (stored + dissipated)
  double external_work = 0;  // J, cumulative work of gravity, loads and prescribed-motion reactions
  // J, change of the scheme's kinetic energy by mass added during the run (dynamic mass scaling:
  // a node that gets dm keeps its momentum, so its kinetic energy drops; forces::addMassDuringRun)
  double added_mass_work = 0;
  double initial_total = 0;  // J, kinetic + internal at the start
  double scale = 0;          // J, largest energy magnitude seen (for the relative error)
  double supplied = 0;       // J, largest energy ever put in: max of initial_total + external_work
  double max_relative_error =
      0;  // max over the run of |error| / (scale so far): strict, noisy while energies are tiny
  double max_abs_error = 0;  // J, max over the run of |error|
  /// The balance figure reported: the largest error relative to the largest energy of the run.
  [[nodiscard]] double relativeError() const { return scale > 0 ? max_abs_error / scale : 0.0; }
  [[nodiscard]] double dissipated() const { return work_internal - internal; }
  [[nodiscard]] double error() const {
    return kinetic_discrete + work_internal - external_work - added_mass_work - initial_total;
  }
};

struct State {
  double time = 0;  // s
  double dt = 0;    // s, the step used by the next call of step()
  std::int64_t steps = 0;

  // rigid bodies (principal axes, CG): position, orientation, linear velocity (global),
  // angular velocity (body principal axes), and the latest accelerations (global)
  std::vector<Vec3> body_x, body_v, body_w, body_a, body_alpha;
  std::vector<Quat> body_q;
  std::vector<Mat3> body_R;          // rotation matrix of body_q, refreshed before forces
  std::vector<Vec3> body_f, body_t;  // accumulated force and torque about the CG (global)
  std::vector<Vec3> body_f_applied,
      body_t_applied;  // forces of elements/gravity/loads (for reactions)

  std::vector<Vec3> body_x_prev;  // CG at the start of the current step (for work integrals)
  std::vector<Quat> body_q_prev;

  // nodes
  std::vector<Vec3> node_x, node_v, node_a, node_f, node_x_prev;
  // kg, 1/kg: the Model's node masses, plus what dynamic mass scaling adds during the run
  std::vector<double> node_mass, node_inv_mass;

  // springs: tension and length at the last force evaluation (for the work integral)
  std::vector<double> spring_force, spring_length, spring_rate;  // N (tension +), m, m/s
  std::vector<Vec3> spring_fvec, spring_dvec;  // force on end a, separation b - a (global)

  // path elements (muscles, general springs, ligaments): length, rate and tension at the last
  // force evaluation (m, m/s, N)
  std::vector<double> muscle_length, muscle_rate, muscle_force, muscle_active, muscle_passive,
      muscle_damping, muscle_activation, muscle_energy;
  // path points by slot (PathTable::slot) at the current force evaluation, structure of arrays:
  // world position (m), velocity (m/s), offset from the body's CG (m, world; zero for ground and
  // node points) and the force the path elements put on it (N), until applyPathSlotForces()
  struct PathSlots {
    std::vector<double> x, y, z, vx, vy, vz, rx, ry, rz, fx, fy, fz;
  } path;
  std::vector<double> gspring_length, gspring_rate, gspring_force;
  std::vector<forces::general_spring::State> gspring_state;
  std::vector<double> ligament_length, ligament_rate, ligament_force, ligament_energy;
  std::vector<double> ligament_static_force;  // N, scale x (1 - D) F_c(d): without the rate factor
  std::vector<double> rate_end_sum;  // 1/s, scratch of the runner's step bound (TimeStepInfo)
  std::vector<forces::ligament::State> ligament_state;
  // ligament failure events (failure on): the time (s) of the first force evaluation at which the
  // effective deflection d passed the failure deflection d_f, and d then (m); NaN until it fails
  std::vector<double> ligament_failure_time, ligament_failure_deflection;
  // bushings: deflections (joint frame of body a: 3 translations m, rotation vector rad), forces
  // and moments on body b in that frame (N, N m), stored energy (J)
  std::vector<std::array<double, 6>> bushing_q, bushing_f;
  std::vector<double> bushing_energy, bushing_damping_power;
  // ellipsoid-plane contacts: penalty state, normal and friction force on the ellipsoid body
  // (N, global), penetration (m), contact point (m, global), stored energy (J)
  std::vector<contact::ContactPointState> econtact_state;
  std::vector<double> econtact_normal, econtact_penetration, econtact_energy;
  std::vector<double> econtact_power;  // W, normal damping power of the last evaluation
  std::vector<Vec3> econtact_force, econtact_point;
  std::vector<std::uint8_t> muscle_degenerate;  // set when a path length went to zero

  // drives (motions, then three-point motions): exact rates at the current time, and the
  // reaction force/moment (global) the drive exerts on its body or node
  std::vector<Vec3> drive_v, drive_a, drive_w, drive_alpha;
  std::vector<Vec3> motion_reaction_f, motion_reaction_t;
  // applied loads: force/moment and point position at the last evaluation
  std::vector<Vec3> load_value, load_point;

  // settling damping forces of the last evaluation (for its work)
  std::vector<Vec3> settle_f, settle_t, settle_node_f;
  double settle_ke_prev = 0;  // kinetic damping: kinetic energy of the previous step (J)

  SolidsState solids;  // hexahedral blocks and contacts: history, outputs, search workspaces

  ControlState control;  // closed-loop muscle controllers and their muscles (control_model.hpp)

  EnergyState energy;
};

/// Sizes a State for `model` and sets the initial conditions (t = start_time). Forces and
/// accelerations at t0 are computed by initialize() in dynamics/integrator.hpp.
State makeState(const Model& model);

}  // namespace necksim
