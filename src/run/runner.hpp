#pragma once
// The time loop: steps a State from start_time to end_time, samples the channels at the output
// interval, watches for instability (non-finite state, energy balance error past the limit) and
// reports progress.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "io/animation.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace necksim {

struct RunOptions {
  /// Called now and then with the fraction done (0..1) and the simulated time.
  std::function<void(double fraction, double time)> progress;
  bool check_energy = true;
  bool record_animation =
      false;  // body poses and line elements every model.output.animation_interval
};

struct RunResult {
  std::vector<double> time;                 // s, one per sample
  std::vector<std::vector<double>> values;  // [channel][sample], output units
  std::int64_t steps = 0;
  double dt_min = 0, dt_mean = 0;  // s
  int dt_reductions = 0;   // times the step was lowered for the solids (run/adaptive_step.hpp)
  double dt_min_time = 0;  // s, when the step first reached dt_min
  std::string
      dt_min_controlling;  // what set it then ("hex 12 of solid 'b'"); empty: the initial step's
  double added_mass_during_run = 0;  // kg, by dynamic mass scaling ([solid.mass_scaling] dynamic)
  std::vector<double> added_mass_per_solid;  // kg, the same per solid block
  struct CavityExtremes {
    double peak_pressure = 0, min_volume = 0;  // Pa, m^3 over the run (fluid cavities)
  };
  std::vector<CavityExtremes> cavity_extremes;  // per fluid cavity
  double wall_seconds = 0;
  std::uint64_t peak_resident_bytes = 0;  // of the process at the end of the run (getrusage)
  EnergyState energy;                     // at the end
  double final_relative_error = 0;
  // the state at the end of the settling phase (simulation.settle_end, when the run starts before
  // it): the largest CG speed (m/s) and angular speed (rad/s) of the free bodies, and which bodies
  struct Settling {
    bool evaluated = false;
    double time = 0, max_speed = 0, max_angular_speed = 0;
    std::string body, angular_body;
    // s, when a converged settling ended early (run/settling.hpp; the speeds above are those
    // there, before the bodies were stopped); NaN when it ran to settle_end
    double converged_time = std::numeric_limits<double>::quiet_NaN();
    std::string early_end_blocker;  // why settle_tolerance could not end it early ("" if none)
  } settling;
  // ligaments that started to fail (State::ligament_failure_time), in the order they failed
  struct LigamentFailure {
    size_t ligament = 0;    // index in Model::ligaments
    double time = 0;        // s (before 0: during the settling)
    double deflection = 0;  // m, effective deflection d at that time (> failure deflection)
  };
  std::vector<LigamentFailure> ligament_failures;
  bool completed = false;
  std::string failure;      // set when the run stopped early
  io::Animation animation;  // when RunOptions::record_animation (no meshes)
};

/// Runs the model from a fresh initial state. On instability it stops, fills `failure` and
/// returns what was computed so far (completed = false).
RunResult run(const Model& m, const RunOptions& opt = {});

/// Same on a given state (initialised by the caller with initialize()).
RunResult run(const Model& m, State& s, const RunOptions& opt);

}  // namespace necksim
