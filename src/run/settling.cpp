#include "run/settling.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dynamics/prescribed.hpp"

namespace necksim {
namespace {

// m/s or rad/s: the rate of a prescribed DOF at rest (the drives set it exactly, up to rounding)
constexpr double kStillRate = 1e-12;

// True when f(t) holds at every time where a piecewise-linear curve must be compared to know it is
// constant on [a, b]: the ends and the knots between (a polygon is constant on an interval iff it
// is at those points). No allocation: the runner may ask after every step.
template <class F>
bool atCheckTimes(const LoadCurve& c, double a, double b, F f) {
  if (!f(a) || !f(b)) return false;
  for (const double x : c.x())
    if (x > a && x < b && !f(x)) return false;
  return true;
}

// A prescribed DOF holds still over [a, b]: zero rate and acceleration there (a displacement curve:
// the same value), so the body it drives keeps its position.
bool dofStill(const CompiledDof& d, const std::vector<LoadCurve>& curves, double t0, double a,
              double b) {
  if (d.kind == MotionKind::None || d.kind == MotionKind::Fixed || d.curve < 0) return true;
  const double x_a = prescribed::evalDof(d, curves, a, t0, 0.0, 0.0).x;
  return atCheckTimes(curves[static_cast<size_t>(d.curve)], a, b, [&](double t) {
    const prescribed::DofValue v = prescribed::evalDof(d, curves, t, t0, 0.0, 0.0);
    return v.v == 0.0 && v.a == 0.0 && v.x == x_a;
  });
}

bool curveConstant(const LoadCurve& c, double a, double b) {
  const double y = c.value(a);
  return atCheckTimes(c, a, b, [&](double t) { return c.value(t) == y; });
}

bool activationConstant(const forces::activation::Source& src, double a, double b) {
  namespace act = forces::activation;
  if (const auto* st = std::get_if<act::StepParams>(&src)) return st->T_ref >= b;
  if (const auto* cv = std::get_if<act::Curve>(&src)) return curveConstant(cv->curve, a, b);
  return true;  // Constant
}

// The inputs of the model are constant over [a, b] and the driven bodies and nodes are at rest.
bool inputsConstant(const Model& m, const State& s, double a, double b) {
  const double t0 = m.sim.start_time;
  if (m.sim.activationRamp(a) != 1.0) return false;
  for (const CompiledMotion& cm : m.motions) {
    if (cm.until <= a) continue;     // released already
    if (cm.until < b) return false;  // a release still to come
    const size_t i = static_cast<size_t>(cm.index);
    const Vec3 v = cm.is_body ? s.body_v[i] : s.node_v[i];
    const Vec3 w = cm.is_body ? Vec3(s.body_R[i] * s.body_w[i]) : Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      // a prescribed DOF holds still, and its rate is zero now (an initial velocity along an
      // acceleration-driven axis would carry the body on); the free DOFs are dynamics, in the
      // kinetic energy
      const Vec3 n = cm.axes.col(k);
      const CompiledDof& dt = cm.trans[static_cast<size_t>(k)];
      const CompiledDof& dr = cm.rot[static_cast<size_t>(k)];
      if (dt.kind != MotionKind::None &&
          (!dofStill(dt, m.curves, t0, a, b) || std::abs(n.dot(v)) > kStillRate))
        return false;
      if (dr.kind != MotionKind::None &&
          (!dofStill(dr, m.curves, t0, a, b) || std::abs(n.dot(w)) > kStillRate))
        return false;
    }
  }
  for (const CompiledThreePoint& tp : m.three_point) {
    for (const auto& point : tp.dof)
      for (const CompiledDof& d : point)
        if (!dofStill(d, m.curves, t0, a, b)) return false;
    const size_t i = static_cast<size_t>(tp.body);
    if (s.body_v[i].norm() > kStillRate || s.body_w[i].norm() > kStillRate) return false;
  }
  for (const double until : m.bushings.until)  // a settling constraint removed before b
    if (until > a && until < b) return false;
  for (const CompiledLoad& L : m.loads)
    for (const CompiledDof& c : L.component)
      if (c.curve >= 0 && !curveConstant(m.curves[static_cast<size_t>(c.curve)], a, b))
        return false;
  for (const auto& src : m.muscles.activation)
    if (!activationConstant(src, a, b)) return false;
  return true;
}

}  // namespace

SettleWatch makeSettleWatch(const Model& m) {
  SettleWatch w;
  const SimulationSpec& sim = m.sim;
  if (!(sim.settle_tolerance > 0) || !(sim.start_time < sim.settle_end)) return w;
  if (!m.controllers.empty())
    w.blocker = "closed-loop controllers: their delays and filters follow the clock";
  else if (m.output_start < sim.settle_end)
    w.blocker = "outputs are written during the settling (simulation.output_start < settle_end)";
  else if (const double n = (m.output_start - sim.settle_end) / m.dt.chosen;
           std::abs(n - std::round(n)) > 1e-6)
    w.blocker = "settle_end is not on the output grid of the time step";
  w.enabled = w.blocker.empty();
  return w;
}

bool settlingConverged(const Model& m, const State& s, SettleWatch& w) {
  if (!w.enabled || !(s.time < m.sim.settle_end - 0.5 * s.dt)) return false;
  const double ke = s.energy.kinetic;
  w.ke_max = std::max(w.ke_max, ke);
  if (!(ke <= m.sim.settle_tolerance * w.ke_max) || !(w.ke_max > 0)) {
    w.below_since = std::numeric_limits<double>::quiet_NaN();
    return false;
  }
  if (std::isnan(w.below_since)) w.below_since = s.time;
  if (s.time - w.below_since < m.sim.settle_window) return false;
  return inputsConstant(m, s, s.time, m.sim.settle_end);
}

}  // namespace necksim
