#pragma once
// Early end of the settling phase, once it has converged (dynamic relaxation convergence, as
// LS-DYNA's *CONTROL_DYNAMIC_RELAXATION ends at DRTOL and starts the transient): when the kinetic
// energy has stayed below simulation.settle_tolerance x its largest value in the settling for
// simulation.settle_window seconds, and nothing in the model changes with time from now until
// simulation.settle_end, the rest of the settling would only creep toward the same equilibrium:
// the runner stops the free bodies and nodes and moves the clock to settle_end (restAt()).
//
// "Nothing changes with time" is checked, not assumed: every prescribed DOF, load component and
// open-loop muscle activation must be constant over [now, settle_end] (piecewise-linear curves:
// at both ends and every knot between), the settling activation ramp must be over, and the bodies
// and nodes a drive holds must be at rest. Static blockers (reported once in summary.json): no
// tolerance, closed-loop controllers (their delays follow the clock), outputs written during the
// settling.
#include <limits>
#include <string>

#include "model/model.hpp"
#include "model/state.hpp"

namespace necksim {

struct SettleWatch {
  bool enabled = false;  // a tolerance is set and no static blocker applies
  std::string blocker;   // why it is off although simulation.settle_tolerance > 0
  double ke_max = 0;     // J, largest kinetic energy of the settling so far
  double below_since = std::numeric_limits<double>::quiet_NaN();  // s
};

/// The watch for a run of `m` (static blockers resolved here).
SettleWatch makeSettleWatch(const Model& m);

/// True when the settling has converged at s.time (after a step) and the inputs are constant until
/// settle_end: the runner may then call restAt(m, s, settle_end).
bool settlingConverged(const Model& m, const State& s, SettleWatch& w);

}  // namespace necksim
