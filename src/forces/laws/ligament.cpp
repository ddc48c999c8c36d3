#include "forces/laws/ligament.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace necksim::forces::ligament {

namespace {

const SourceLoc& locOf(const LoadCurve& c, const SourceLoc& fallback) {
  return c.loc().file.empty() ? fallback : c.loc();
}

void checkLength(const SourceLoc& loc, std::string_view name, std::string_view key, double v) {
  if (!(std::isfinite(v) && v >= 0.0))
    throwInputError(loc, "ligament", name, fmt::format("{} [m] is negative or not finite", key),
                    fmt::format("{}", v), fmt::format("{} >= 0 m", key));
}

}  // namespace

void validate(const Params& p, const SourceLoc& loc, std::string_view name) {
  const LoadCurve& c = p.curve;
  if (c.empty()) throwInputError(loc, "ligament", name, "force-deflection curve has no points");
  const SourceLoc& cl = locOf(c, loc);
  for (size_t i = 0; i < c.size(); ++i)
    if (c.y()[i] < 0.0)
      throwInputError(cl, "ligament", name,
                      fmt::format("curve '{}' point {} has a negative force", c.name(), i + 1),
                      fmt::format("({} m, {} N)", c.x()[i], c.y()[i]),
                      "force >= 0 (a ligament only pulls)");
  const double tol = 1e-12 * std::max(1.0, c.yMaxAbs());
  if (std::abs(c.value(0.0)) > tol)
    throwInputError(
        cl, "ligament", name,
        fmt::format(
            "curve '{}' does not start at zero force (the force would jump when the ligament "
            "becomes taut)",
            c.name()),
        fmt::format("curve(0) = {} N", c.value(0.0)), "curve(0) = 0 N");
  checkLength(loc, name, "slack", p.slack);
  checkLength(loc, name, "pre_deflection", p.pre_deflection);
  if (p.slack > 0.0 && p.pre_deflection > 0.0)
    throwInputError(loc, "ligament", name, "slack and pre_deflection are both given",
                    fmt::format("slack {} m, pre_deflection {} m", p.slack, p.pre_deflection),
                    "at most one of them non-zero");
  if (p.rate == RateModel::MultiplierCurve) {
    if (!p.rate_multiplier || p.rate_multiplier->empty())
      throwInputError(loc, "ligament", name,
                      "rate model 'multiplier curve' needs a rate multiplier curve");
    const LoadCurve& m = *p.rate_multiplier;
    for (size_t i = 0; i < m.size(); ++i)
      if (!(m.y()[i] >= 0.0))
        throwInputError(
            locOf(m, loc), "ligament", name,
            fmt::format("rate multiplier curve '{}' point {} is negative", m.name(), i + 1),
            fmt::format("({} m/s, {})", m.x()[i], m.y()[i]), "multiplier >= 0");
  }
  if (p.rate == RateModel::LinearViscous && !(std::isfinite(p.damping) && p.damping >= 0.0))
    throwInputError(loc, "ligament", name, "damping [N s/m] is negative or not finite",
                    fmt::format("{}", p.damping), "damping >= 0 N s/m");
  if (p.failure) {
    if (!(std::isfinite(p.failure_deflection) && p.failure_deflection > 0.0))
      throwInputError(loc, "ligament", name,
                      "failure deflection d_f [m] is missing or not positive",
                      fmt::format("{}", p.failure_deflection), "d_f > 0 m");
    if (!(std::isfinite(p.failure_softening) && p.failure_softening >= 0.0))
      throwInputError(loc, "ligament", name,
                      "failure softening deflection Delta_f [m] is missing or negative",
                      fmt::format("{}", p.failure_softening), "Delta_f >= 0 m");
    if (!(c.value(p.failure_deflection) > 0.0))
      throwInputError(
          cl, "ligament", name,
          fmt::format("curve '{}' is zero at the failure deflection", c.name()),
          fmt::format("curve({} m) = {} N", p.failure_deflection, c.value(p.failure_deflection)),
          "a positive force at d_f");
  }
}

double damageAt(const Params& p, double max_deflection) {
  if (!p.failure || max_deflection <= p.failure_deflection) return 0.0;
  const double over = max_deflection - p.failure_deflection;
  if (over >= p.failure_softening) return 1.0;  // also covers Delta_f == 0
  const double envelope = p.curve.value(p.failure_deflection) * (1.0 - over / p.failure_softening);
  const double undamaged = p.curve.value(max_deflection);
  if (!(undamaged > 0.0)) return 1.0;
  return std::clamp(1.0 - envelope / undamaged, 0.0, 1.0);
}

Result evaluate(const Params& p, const State& in, double delta, double delta_dot) {
  Result r;
  const double d = delta - p.slack + p.pre_deflection;
  r.deflection = d;
  r.taut = d > 0.0;
  r.state.max_deflection = std::max(in.max_deflection, std::max(d, 0.0));
  r.state.damage = std::max(in.damage, damageAt(p, r.state.max_deflection));
  r.ruptured = r.state.damage >= 1.0;
  if (!r.taut || r.ruptured) return r;
  const double keep = 1.0 - r.state.damage;
  const double fc = p.curve.value(d);
  double fr = fc;
  if (p.rate == RateModel::MultiplierCurve) fr = fc * p.rate_multiplier->value(delta_dot);
  if (p.rate == RateModel::LinearViscous) fr = fc + p.damping * delta_dot;
  r.static_force = keep * fc;
  r.force = std::max(0.0, keep * fr);
  r.stored_energy = keep * (p.curve.integral(d) - p.curve.integral(0.0));
  return r;
}

}  // namespace necksim::forces::ligament
