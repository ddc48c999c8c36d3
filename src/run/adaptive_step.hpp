#pragma once
// The time step follows the state where the stable step does: the solids' element steps shrink
// as hexahedra deform (shorter characteristic length, compression with bulk viscosity), penalty
// contacts with light bodies stiffen as more nodes touch, and rate-dependent ligaments damp in
// proportion to their force (F_c dm/d(rate)). The kernels compute the solids' current steps in
// every force evaluation (State::solids.dt); the ligaments' part is a short loop over their links
// (TimeStepInfo::rate_links), so the runner checks both after every step.
#include <string>

#include "model/model.hpp"
#include "model/state.hpp"

namespace necksim {

enum class StepChange { Unchanged, Lowered, Collapsed };

/// The stable step of the discrete elements now (s): the fixed part of the model's bound
/// (TimeStepInfo::lam, mu_fixed) with the rate-dependent ligaments' damping at their current
/// static force added to the decay rate (per-end sums; Weyl: the sum of the parts bounds the
/// whole). Infinity when nothing limits it.
double discreteStableStep(const Model& m, State& s);

/// Keeps s.dt <= simulation.dt_safety x the current stable step (the solids' smallest and the
/// discrete elements'), for an automatic step (no simulation.dt; a given step is the user's
/// choice). The step is only ever lowered. A reduction between outputs picks equal steps that land
/// on the next output time `t_next`; at an output time (`on_grid`) the step becomes the largest
/// divisor of the output interval allowed so far, so that the samples stay on the output grid.
/// Counts reductions in s.solids. Collapsed: the step needed is below kMinStepRatio
/// (model/solids_model.hpp) x the initial step (s.dt is left as it was).
StepChange adaptTimeStep(const Model& m, State& s, double t_next, bool on_grid);

/// What controls the current step: the solids' element or contact (solidStepController) when they
/// are below the discrete elements, else "rate-dependent ligaments (most: ligament 'X', N)".
std::string stepController(const Model& m, State& s);

/// The element or contact that controls the solids' current step: "hex 12 of solid 'block'
/// (step 3.2e-07 s)" or "contact 'c' (step ...)".
std::string solidStepController(const Model& m, const State& s);

}  // namespace necksim
