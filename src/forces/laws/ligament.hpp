#pragma once
// Tension-only ligament law: force from a force-deflection curve, with optional slack or
// pre-deflection, optional rate effect and optional irreversible failure (damage). Pure function
// with explicit state.
//
// Inputs: delta [m] elongation of the element from its reference length (the length the builder
// gives it), delta_dot [m/s] its rate. Effective deflection of the ligament fibres:
//   d = delta - slack + pre_deflection        [m]
// (slack: the ligament is loose for the first `slack` metres of elongation; pre_deflection: it is
// already stretched by that much in the reference configuration; at most one of the two is
// non-zero). Static force  F_c = curve(d) for d > 0, 0 for d <= 0 (a ligament never pushes). Rate
// effect (RateModel):
//   None            F_r = F_c
//   MultiplierCurve F_r = F_c * m(delta_dot), m [-] a curve of the deflection rate [m/s], m >= 0
//   LinearViscous   F_r = F_c + c * delta_dot for d > 0 (0 while slack), c [N s/m] >= 0
// Failure (optional): with d_max the largest d reached (state, irreversible), d_f the failure
// deflection and Delta_f >= 0 the softening deflection, the damage D in [0, 1] (state, never
// decreases) is
//   D = 0                                                      for d_max <= d_f
//   D = 1 - F_c(d_f) (1 - (d_max - d_f)/Delta_f) / F_c(d_max)  for d_f < d_max < d_f + Delta_f
//   D = 1                                                      for d_max >= d_f + Delta_f
// (Delta_f = 0: D jumps to 1 beyond d_f), so that on the monotonic loading envelope the force falls
// linearly from F_c(d_f) at d_f to 0 at d_f + Delta_f, and unloading / reloading below d_max follow
// the damaged curve (1 - D) F_c(d) through the origin (continuum damage, secant unloading). Total:
// F = max(0, (1 - D) F_r). D = 1 means ruptured: the force is 0 from then on, whatever happens.
// Stored energy (for bookkeeping): (1 - D) * integral_0^d curve for d > 0, else 0.
#include <limits>
#include <optional>
#include <string_view>

#include "core/curve.hpp"
#include "core/error.hpp"

namespace necksim::forces::ligament {

enum class RateModel {
  None,             ///< static curve only
  MultiplierCurve,  ///< force scaled by m(delta_dot)
  LinearViscous,    ///< force plus c * delta_dot while taut
};

struct Params {
  LoadCurve curve;     ///< force [N] versus effective deflection d [m]; curve(0) = 0, values >= 0
  double slack = 0.0;  ///< [m] >= 0, elongation taken up before the ligament becomes taut
  double pre_deflection = 0.0;  ///< [m] >= 0, deflection already present at delta = 0
  RateModel rate = RateModel::None;
  std::optional<LoadCurve>
      rate_multiplier;   ///< MultiplierCurve: m [-] versus deflection rate [m/s]
  double damping = 0.0;  ///< LinearViscous: c [N s/m] >= 0
  bool failure = false;
  double failure_deflection = std::numeric_limits<double>::quiet_NaN();  ///< d_f [m] > 0
  double failure_softening = std::numeric_limits<double>::quiet_NaN();   ///< Delta_f [m] >= 0
};

/// Throws InputError (entity "ligament" `name`, at `loc` or at the offending curve's location) when
/// the curve is empty, has a negative value or curve(0) != 0; slack or pre_deflection is negative,
/// not finite, or both are non-zero; the rate model's curve / coefficient is missing or negative;
/// failure is on and d_f <= 0 or Delta_f < 0 or unset, or the curve is 0 at d_f (nothing to fail).
void validate(const Params& p, const SourceLoc& loc, std::string_view name);

struct State {
  double max_deflection = 0.0;  ///< d_max [m], largest effective deflection reached (>= 0)
  double damage = 0.0;          ///< D [-] in [0, 1], irreversible
};

struct Result {
  double force = 0.0;          ///< [N] total (>= 0)
  double static_force = 0.0;   ///< [N] (1 - D) F_c(d): the rate-independent part
  double deflection = 0.0;     ///< [m] effective deflection d
  double stored_energy = 0.0;  ///< [J] (1 - D) integral_0^d curve
  bool taut = false;           ///< d > 0
  bool ruptured = false;       ///< D == 1
  State state;                 ///< state after this evaluation
};

[[nodiscard]] Result evaluate(const Params& p, const State& in, double delta, double delta_dot);

/// Damage D(d_max) [-] of the failure law above (0 when failure is off), without the history max.
[[nodiscard]] double damageAt(const Params& p, double max_deflection);

}  // namespace necksim::forces::ligament
