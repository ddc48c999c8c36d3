#include "run/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "dynamics/integrator.hpp"
#include "dynamics/kinematics.hpp"
#include "forces/fluid_cavities.hpp"
#include "forces/solid_blocks.hpp"
#include "run/adaptive_step.hpp"
#include "run/output_size.hpp"
#include "run/settling.hpp"
#include "sensors/sensors.hpp"
#include "solids/hex8.hpp"

namespace necksim {
namespace {

constexpr double kRunawayFactor = 10.0;

// The first discrete element whose force is not finite (a law that overflowed), if any.
std::string elementCulprit(const Model& m, const State& s) {
  auto find = [](const char* family, const std::vector<double>& force,
                 const std::vector<std::string>& names,
                 const std::vector<SourceLoc>& locs) -> std::string {
    for (size_t i = 0; i < force.size(); ++i)
      if (!std::isfinite(force[i]))
        return fmt::format("{} '{}' (defined at {}), whose force is not finite", family, names[i],
                           locs[i].str());
    return {};
  };
  for (std::string who :
       {find("muscle", s.muscle_force, m.muscles.name, m.muscles.loc),
        find("ligament", s.ligament_force, m.ligaments.name, m.ligaments.loc),
        find("spring", s.spring_force, m.springs.name, m.springs.loc),
        find("nonlinear spring", s.gspring_force, m.general_springs.name, m.general_springs.loc),
        find("ellipsoid contact", s.econtact_normal, m.ellipsoid_contacts.name,
             m.ellipsoid_contacts.loc)})
    if (!who.empty()) return who;
  for (size_t i = 0; i < s.bushing_f.size(); ++i)
    for (double f : s.bushing_f[i])
      if (!std::isfinite(f))
        return fmt::format("bushing '{}' (defined at {}), whose force is not finite",
                           m.bushings.name[i], m.bushings.loc[i].str());
  return {};
}

// The element, body or node with the first non-finite value, or the largest kinetic energy;
// `law` is set when it is an element whose force law overflowed.
std::string culprit(const Model& m, const State& s, bool* nonfinite, bool* law) {
  *law = false;
  if (std::string hex = forces::solidCulprit(m, s);
      !hex.empty()) {  // an inverted hexahedron is the cause
    *nonfinite = true;
    return hex;
  }
  if (std::string cavity = forces::cavityCulprit(m, s); !cavity.empty()) {
    *nonfinite = true;
    return cavity;
  }
  if (std::string element = elementCulprit(m, s); !element.empty()) {
    *nonfinite = *law = true;
    return element;
  }
  for (size_t i = 0; i < m.bodies.size(); ++i)
    if (!s.body_x[i].allFinite() || !s.body_v[i].allFinite() || !s.body_w[i].allFinite() ||
        !s.body_q[i].coeffs().allFinite()) {
      *nonfinite = true;
      return fmt::format("body '{}' (defined at {})", m.bodies.name[i], m.bodies.loc[i].str());
    }
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (!s.node_x[i].allFinite() || !s.node_v[i].allFinite()) {
      *nonfinite = true;
      return fmt::format("node '{}' (defined at {})", m.nodes.name[i], m.nodes.loc[i].str());
    }
  *nonfinite = false;
  double best = -1;
  std::string who;
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const double ke = 0.5 * m.bodies.mass[i] * s.body_v[i].squaredNorm() +
                      0.5 * s.body_w[i].dot(m.bodies.inertia[i].cwiseProduct(s.body_w[i]));
    if (ke > best) {
      best = ke;
      who = fmt::format("body '{}' ({:.3g} J)", m.bodies.name[i], ke);
    }
  }
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    if (m.nodes.tied_body[i] >= 0) continue;
    const double ke = 0.5 * s.node_mass[i] * s.node_v[i].squaredNorm();
    if (ke > best) {
      best = ke;
      who = fmt::format("node '{}' ({:.3g} J)", m.nodes.name[i], ke);
    }
  }
  return who;
}

std::string stepHint(const Model& m, const State& s) {
  std::string hint;
  if (std::isfinite(m.dt.stable)) {
    hint = fmt::format(
        "the time step {:.4g} s is {:.3g} x the stable step {:.4g} s (controlled by {})", s.dt,
        s.dt / m.dt.stable, m.dt.stable, m.dt.controlling);
    if (m.sim.dt)
      hint += "; remove simulation.dt to use the stable step, or lower it";
    else
      hint += "; lower simulation.dt_safety or check stiff elements and penalties";
  } else {
    hint = fmt::format("the time step is {:.4g} s; give a smaller simulation.dt", s.dt);
  }
  return hint;
}

}  // namespace

static void initAnimation(const Model& m, io::Animation& a) {
  a = {};
  for (size_t i = 0; i < m.bodies.size(); ++i) a.bodies.push_back({m.bodies.name[i], {}, {}, {}});
  for (size_t i = 0; i < m.muscles.size(); ++i)
    a.lines.push_back({m.muscles.name[i], "muscle", m.muscles.group[i], {}, {}});
  for (size_t i = 0; i < m.ligaments.size(); ++i)
    a.lines.push_back({m.ligaments.name[i], "ligament", m.ligaments.type[i], {}, {}});
  for (size_t i = 0; i < m.springs.size(); ++i)
    a.lines.push_back({m.springs.name[i], "spring", "", {}, {}});
  for (size_t i = 0; i < m.general_springs.size(); ++i)
    a.lines.push_back({m.general_springs.name[i], "spring", "", {}, {}});
  int base = 0;  // solids: their nodes in block order
  for (const auto& B : m.solids.blocks) {
    for (const auto& h : B.connectivity) {
      std::array<int, 8> g{};
      for (size_t k = 0; k < 8; ++k) g[k] = base + h[k];
      a.hexes.push_back(g);
    }
    base += B.node_count;
  }
}

static void recordFrame(const Model& m, const State& s, io::Animation& a) {
  a.time.push_back(s.time);
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const Quat q = sensors::userOrientation(m, s, i);
    a.bodies[i].position.push_back(s.body_x[i] + s.body_R[i] * m.bodies.user_origin[i]);
    a.bodies[i].orientation.push_back(q);
  }
  size_t line = 0;
  auto path = [&](int p, double force) {
    std::vector<Vec3> pts;
    for (int k = m.paths.first(static_cast<size_t>(p)); k < m.paths.end(static_cast<size_t>(p));
         ++k)
      pts.push_back(kin::position(s, m.paths.point[static_cast<size_t>(k)]));
    a.lines[line].points.push_back(std::move(pts));
    a.lines[line].force.push_back(force);
    ++line;
  };
  for (size_t i = 0; i < m.muscles.size(); ++i) path(m.muscles.path[i], s.muscle_force[i]);
  for (size_t i = 0; i < m.ligaments.size(); ++i) path(m.ligaments.path[i], s.ligament_force[i]);
  for (size_t i = 0; i < m.springs.size(); ++i) {
    a.lines[line].points.push_back(
        {kin::position(s, m.springs.a[i]), kin::position(s, m.springs.b[i])});
    a.lines[line].force.push_back(s.spring_force[i]);
    ++line;
  }
  for (size_t i = 0; i < m.general_springs.size(); ++i)
    path(m.general_springs.path[i], s.gspring_force[i]);
  if (!a.hexes.empty()) {
    std::vector<Vec3> nodes;
    std::vector<double> vm;
    for (size_t b = 0; b < m.solids.blocks.size(); ++b) {
      const auto& B = m.solids.blocks[b];
      for (int k = 0; k < B.node_count; ++k)
        nodes.push_back(s.node_x[static_cast<size_t>(B.node_base + k)]);
      const auto& out = s.solids.blocks[b].per_element;
      for (size_t e = 0; e < B.connectivity.size(); ++e) {
        if (e >= out.size()) {
          vm.push_back(0.0);
          continue;
        }
        vm.push_back(solids::vonMisesStress(out[e].cauchy));
      }
    }
    a.hex_nodes.push_back(std::move(nodes));
    a.hex_von_mises.push_back(std::move(vm));
  }
}

RunResult run(const Model& m, const RunOptions& opt) {
  State s = makeState(m);
  initialize(m, s);
  return run(m, s, opt);
}

RunResult run(const Model& m, State& s, const RunOptions& opt) {
  const auto t_wall0 = std::chrono::steady_clock::now();
  RunResult r;
  const size_t nc = m.channels.size();
  r.values.assign(nc, {});
  const double interval = m.sim.output_interval;
  const double t_end = m.sim.end_time;
  const double model_mass = m.totalMass();  // kg at t0 (dynamic mass scaling limit)
  const double span = t_end - m.sim.start_time;
  // refuse outputs that cannot fit before reserving them (an InputError at the interval's key)
  requireOutputFits(m, opt.record_animation);
  const auto expected =
      static_cast<size_t>(std::floor((t_end - m.output_start) / interval + 1e-9)) + 1;
  r.time.reserve(expected);
  for (auto& v : r.values) v.reserve(expected);
  std::vector<double> buf(nc);
  std::int64_t next_k = 0;
  auto sampleIfDue = [&]() {
    const double next = m.output_start + static_cast<double>(next_k) * interval;
    if (s.time + 0.5 * s.dt >= next && next <= t_end + 0.5 * s.dt) {
      sensors::evaluate(m, s, buf);
      r.time.push_back(next);  // the nominal sample time (the state's differs by round-off only)
      for (size_t c = 0; c < nc; ++c) r.values[c].push_back(buf[c]);
      ++next_k;
      return true;
    }
    return false;
  };
  const bool sampled0 = sampleIfDue();
  // animation frames: body poses (user frames) and line elements
  const double anim_dt = std::max(m.output.animation_interval, interval);
  std::int64_t next_frame = 0;
  if (opt.record_animation) initAnimation(m, r.animation);
  auto frameIfDue = [&]() {
    if (!opt.record_animation) return;
    const double next = m.output_start + static_cast<double>(next_frame) * anim_dt;
    if (s.time + 0.5 * s.dt >= next && next <= t_end + 0.5 * s.dt) {
      recordFrame(m, s, r.animation);
      r.animation.time.back() = next;
      ++next_frame;
    }
  };
  frameIfDue();
  // the state at t0 may already need a smaller step than the compiled one (loaded ligaments)
  if (adaptTimeStep(m, s, m.output_start + static_cast<double>(next_k) * interval, sampled0) ==
      StepChange::Collapsed)
    r.failure = fmt::format(
        "unstable: the stable step at t = {:.6g} s is below {:.3g} x the "
        "compiled step {:.4g} s: {}",
        s.time, kMinStepRatio, m.dt.chosen, stepController(m, s));
  double dt_sum = 0, dt_min = s.dt;
  const std::int64_t steps0 = s.steps;
  auto last_progress = t_wall0;
  const double limit = m.sim.energy_error_limit;
  const bool settles = m.sim.start_time < m.sim.settle_end - 0.5 * s.dt;
  SettleWatch settle_watch = makeSettleWatch(m);
  r.settling.early_end_blocker = settle_watch.blocker;
  while (r.failure.empty() && s.time < t_end - 0.5 * s.dt) {
    step(m, s);
    // a converged settling ends here: the state as it is, the clock at settle_end
    const bool converged = settles && settlingConverged(m, s, settle_watch);
    if (converged) r.settling.converged_time = s.time;
    if (settles && !r.settling.evaluated &&
        (converged || s.time >= m.sim.settle_end - 0.5 * s.dt)) {
      r.settling.evaluated = true;
      r.settling.time = converged ? m.sim.settle_end : s.time;
      for (size_t b = 0; b < m.bodies.size(); ++b) {
        if (m.bodies.fixed[b] || m.body_three_point[b] >= 0) continue;
        if (m.body_motion[b] >= 0 &&
            m.motions[static_cast<size_t>(m.body_motion[b])].until > s.time)
          continue;
        const double v = s.body_v[b].norm(), w = s.body_w[b].norm();
        if (v > r.settling.max_speed) {
          r.settling.max_speed = v;
          r.settling.body = m.bodies.name[b];
        }
        if (w > r.settling.max_angular_speed) {
          r.settling.max_angular_speed = w;
          r.settling.angular_body = m.bodies.name[b];
        }
      }
    }
    if (converged) restAt(m, s, m.sim.settle_end);  // after the speeds are recorded
    dt_sum += s.dt;
    if (s.dt < dt_min) {
      // a new smallest step (the step only goes down when the solids or the rate-dependent
      // ligaments lower it)
      dt_min = s.dt;
      r.dt_min_time = s.time;
      r.dt_min_controlling =
          m.solids.empty() ? stepController(m, s) : forces::smallestSolidStep(m, s);
    }
    // instability watch
    const EnergyState& e = s.energy;
    const double rel = e.scale > 0 ? std::abs(e.error()) / e.scale : 0.0;
    const bool bad_energy =
        opt.check_energy && (s.steps - steps0) > 10 && e.scale > 1e-12 && rel > limit;
    // runaway: the mechanical energy far above all energy ever supplied (a passive model cannot
    // do that; a stable explicit run overshoots by a bounded factor only near the step limit)
    const double mech = e.kinetic + e.internal;
    const bool runaway =
        opt.check_energy && e.supplied > 1e-12 && mech > kRunawayFactor * e.supplied;
    if (!std::isfinite(e.kinetic) || !std::isfinite(e.work_internal) || bad_energy || runaway) {
      bool nonfinite = false, law = false;
      const std::string who = culprit(m, s, &nonfinite, &law);
      if (nonfinite || !std::isfinite(e.kinetic)) {
        r.failure = fmt::format(
            "unstable: the state became non-finite at t = {:.6g} s (step {}) in {}; hint: {}",
            s.time, s.steps, who.empty() ? "the model" : who,
            law ? "its law overflowed at the deflection it reached: check that element's "
                  "parameters and curves (a steep exponential or a curve extrapolated far beyond "
                  "its data), or " +
                      stepHint(m, s)
                : stepHint(m, s));
      } else if (runaway) {
        r.failure = fmt::format(
            "unstable: the kinetic + internal energy grew to {:.3g} times the energy supplied to "
            "the model at t = {:.6g} s (step {}); "
            "most kinetic energy: {}; hint: {}",
            mech / e.supplied, s.time, s.steps, who, stepHint(m, s));
      } else {
        r.failure = fmt::format(
            "unstable: the energy balance error reached {:.3g}% of the energy scale at t = {:.6g} "
            "s (step {}), above the limit {:.3g}% "
            "(simulation.energy_error_limit); most kinetic energy: {}; hint: {}",
            100 * rel, s.time, s.steps, 100 * limit, who, stepHint(m, s));
      }
      break;
    }
    const bool sampled = sampleIfDue();
    frameIfDue();
    // dynamic mass scaling: a collapsing element, or more mass than the run may add
    if (s.solids.collapsed_block >= 0) {
      const SolidBlock& B = m.solids.blocks[static_cast<size_t>(s.solids.collapsed_block)];
      const size_t el = static_cast<size_t>(s.solids.collapsed_element);
      r.failure = fmt::format(
          "unstable: hex {} of solid '{}' is collapsing at t = {:.6g} s (step {}): its step "
          "{:.3g} s is below {:.3g} x the mass-scaling target {:.3g} s, so dynamic mass scaling "
          "would need 10^6 times its mass; hint: check the mesh and loads there (an element "
          "crushed flat or inverted)",
          B.element_ids[el], B.name, s.time, s.steps, s.solids.collapsed_dt, kMinStepRatio,
          B.mass_scaling_dt / m.sim.dt_safety);
      break;
    }
    if (s.solids.added_mass > m.sim.max_added_mass_fraction * model_mass) {
      size_t most = 0;
      for (size_t b = 1; b < s.solids.blocks.size(); ++b)
        if (s.solids.blocks[b].added_mass > s.solids.blocks[most].added_mass) most = b;
      r.failure = fmt::format(
          "stopped: dynamic mass scaling added {:.4g} kg by t = {:.6g} s (step {}), {:.3g} % of "
          "the model's {:.4g} kg, above simulation.max_added_mass_fraction = {:.3g}; most to "
          "solid '{}' ({:.4g} kg); hint: elements there are being crushed or sheared far: check "
          "the mesh and loads, or lower the mass-scaling dt",
          s.solids.added_mass, s.time, s.steps, 100.0 * s.solids.added_mass / model_mass,
          model_mass, m.sim.max_added_mass_fraction, m.solids.blocks[most].name,
          s.solids.blocks[most].added_mass);
      break;
    }
    // solids and rate-dependent ligaments: their steps change with the state
    // (run/adaptive_step.hpp)
    if (adaptTimeStep(m, s, m.output_start + static_cast<double>(next_k) * interval, sampled) ==
        StepChange::Collapsed) {
      r.failure = fmt::format(
          "unstable: the stable step fell below {:.3g} x the initial step {:.4g} s at t = {:.6g} s "
          "(step {}): {} is collapsing; "
          "hint: check the mesh and loads there (an element crushed flat or inverted), or a stiff "
          "penalty on a light body",
          kMinStepRatio, m.dt.chosen, s.time, s.steps, stepController(m, s));
      break;
    }
    if (opt.progress && (s.steps & 1023) == 0) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::milliseconds(200)) {
        opt.progress((s.time - m.sim.start_time) / span, s.time);
        last_progress = now;
      }
    }
  }
  r.completed = r.failure.empty();
  if (opt.progress && r.completed) opt.progress(1.0, s.time);
  r.steps = s.steps - steps0;
  r.dt_min = dt_min;
  r.dt_mean = r.steps > 0 ? dt_sum / static_cast<double>(r.steps) : s.dt;
  r.energy = s.energy;
  r.dt_reductions = s.solids.dt_reductions;
  r.added_mass_during_run = s.solids.added_mass;
  for (const auto& bs : s.solids.blocks) r.added_mass_per_solid.push_back(bs.added_mass);
  for (const auto& cs : s.solids.cavities)
    r.cavity_extremes.push_back({cs.peak_pressure, cs.min_volume});
  for (size_t i = 0; i < m.ligaments.size(); ++i)
    if (!std::isnan(s.ligament_failure_time[i]))
      r.ligament_failures.push_back(
          {i, s.ligament_failure_time[i], s.ligament_failure_deflection[i]});
  std::stable_sort(r.ligament_failures.begin(), r.ligament_failures.end(),
                   [](const auto& a, const auto& b) { return a.time < b.time; });
  r.final_relative_error = s.energy.scale > 0 ? std::abs(s.energy.error()) / s.energy.scale : 0.0;
  r.peak_resident_bytes = peakResidentBytes();
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();
  return r;
}

}  // namespace necksim
