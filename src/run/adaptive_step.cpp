#include "run/adaptive_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dynamics/timestep.hpp"

namespace necksim {

double discreteStableStep(const Model& m, State& s) {
  const TimeStepInfo& d = m.dt;
  double mu = 0;
  if (!d.rate_links.empty()) {
    std::fill(s.rate_end_sum.begin(), s.rate_end_sum.end(), 0.0);
    for (const auto& l : d.rate_links) {
      const double c =
          l.damping_per_newton * s.ligament_static_force[static_cast<size_t>(l.ligament)];
      for (size_t k = 0; k < 2; ++k)
        if (l.end[k] >= 0) s.rate_end_sum[static_cast<size_t>(l.end[k])] += c * l.flex[k];
    }
    for (const auto& l : d.rate_links) {
      double e = 0;
      for (size_t k = 0; k < 2; ++k)
        if (l.end[k] >= 0) e += s.rate_end_sum[static_cast<size_t>(l.end[k])];
      mu = std::max(mu, e);
    }
  }
  return dampedStableStep(d.lam, d.mu_fixed + mu);
}

StepChange adaptTimeStep(const Model& m, State& s, double t_next, bool on_grid) {
  if (m.sim.dt || (m.solids.empty() && m.dt.rate_links.empty())) return StepChange::Unchanged;
  const double now =
      m.solids.empty()
          ? discreteStableStep(m, s)
          : std::min(s.solids.dt, m.dt.rate_links.empty() ? s.solids.dt : discreteStableStep(m, s));
  // (a relative margin of 1e-9 keeps rounding from lowering a step that is exactly at its limit)
  const double allowed = m.sim.dt_safety * now * (1.0 + 1e-9);
  if (!std::isfinite(allowed))
    return StepChange::Unchanged;  // NaN: the instability watch reports it
  if (!(allowed >= kMinStepRatio * m.dt.chosen)) return StepChange::Collapsed;
  const double interval = m.sim.output_interval;
  SolidsState& ss = s.solids;
  if (!(ss.regular_dt > 0.0)) ss.regular_dt = m.dt.chosen;
  bool lowered = false;
  if (allowed < ss.regular_dt) {
    ss.regular_dt = interval / std::ceil(interval / allowed - 1e-9);
    lowered = true;
  }
  if (on_grid) {
    lowered = lowered || ss.regular_dt < s.dt * (1.0 - 1e-12);
    s.dt = ss.regular_dt;
  } else if (s.dt > allowed) {
    const double remaining = t_next - s.time;
    s.dt = remaining > 0.0 ? remaining / std::ceil(remaining / allowed - 1e-9) : ss.regular_dt;
    lowered = true;
  }
  if (lowered) ++ss.dt_reductions;
  return lowered ? StepChange::Lowered : StepChange::Unchanged;
}

std::string stepController(const Model& m, State& s) {
  const double discrete = discreteStableStep(m, s);
  if (!m.solids.empty() && s.solids.dt <= discrete) return solidStepController(m, s);
  size_t most = 0;
  double force = -1;
  for (const auto& l : m.dt.rate_links) {
    const size_t i = static_cast<size_t>(l.ligament);
    if (s.ligament_static_force[i] > force) {
      force = s.ligament_static_force[i];
      most = i;
    }
  }
  if (force < 0) return "";
  return fmt::format(
      "rate-dependent ligaments (step {:.3g} s; most loaded: ligament '{}', {:.4g} N)", discrete,
      m.ligaments.name[most], force);
}

std::string solidStepController(const Model& m, const State& s) {
  std::string who;
  double best = std::numeric_limits<double>::infinity();
  for (size_t b = 0; b < m.solids.blocks.size(); ++b) {
    const SolidBlockState& bs = s.solids.blocks[b];
    if (bs.dt < best && bs.dt_element >= 0) {
      best = bs.dt;
      who = fmt::format("hex {} of solid '{}' (step {:.3g} s)",
                        m.solids.blocks[b].element_ids[static_cast<size_t>(bs.dt_element)],
                        m.solids.blocks[b].name, bs.dt);
    }
  }
  for (size_t c = 0; c < m.solids.contacts.size(); ++c)
    if (s.solids.contacts[c].dt < best) {
      best = s.solids.contacts[c].dt;
      who = fmt::format("contact '{}' (step {:.3g} s)", m.solids.contacts[c].name, best);
    }
  return who;
}

}  // namespace necksim
