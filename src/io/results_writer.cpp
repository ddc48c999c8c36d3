#include "io/results_writer.hpp"

#include "forces/laws/activation.hpp"

#include <cmath>
#include <ostream>

#include "io/atomic_file.hpp"

namespace necksim::io {

void writeChannelsCsv(const std::filesystem::path& path, const Model& m, const RunResult& r) {
  writeAtomically(path, [&](std::ostream& os) {
    os << "time";
    for (const auto& c : m.channels) os << ',' << c.name;
    os << "\ns";
    for (const auto& c : m.channels) os << ',' << c.unit;
    os << '\n';
    std::string line;
    for (size_t k = 0; k < r.time.size(); ++k) {
      line = fmt::format("{:.9g}", r.time[k]);
      for (size_t c = 0; c < m.channels.size(); ++c)
        line += fmt::format(",{:.10g}", r.values[c][k]);
      line += '\n';
      os << line;
    }
  });
}

nlohmann::json makeSummary(const Model& m, const RunResult& r) {
  using nlohmann::json;
  json j;
  j["necksim_version"] = NECKSIM_VERSION;
  j["scenario"] = m.source_file;
  j["title"] = m.title;
  j["status"] = r.completed ? "completed" : "unstable";
  if (!r.completed) j["failure"] = r.failure;
  j["steps"] = r.steps;
  j["dt_min"] = r.dt_min;
  j["dt_mean"] = r.dt_mean;
  j["dt_stable"] = std::isfinite(m.dt.stable) ? json(m.dt.stable) : json(nullptr);
  j["dt_controlling"] = m.dt.controlling;
  j["dt_reason"] = m.dt.reason;
  if (!m.solids.empty() || !m.dt.rate_links.empty()) {
    // the step followed the solids' element/contact steps or the rate-dependent ligaments
    j["dt_reductions"] = r.dt_reductions;
    if (!r.dt_min_controlling.empty()) {
      j["dt_min_time"] = r.dt_min_time;
      j["dt_min_controlling"] = r.dt_min_controlling;
    }
  }
  if (!m.solids.empty()) {
    j["solids"] = solidsInfo(m);
    // dynamic mass scaling: what the run added on top of the initial mass scaling (kg)
    j["solids"]["added_mass_during_run"] = r.added_mass_during_run;
    const double ms = j["solids"]["mass"].get<double>();
    j["solids"]["added_mass_during_run_fraction"] = ms > 0 ? r.added_mass_during_run / ms : 0.0;
    for (size_t b = 0; b < r.added_mass_per_solid.size() && b < j["solids"]["blocks"].size(); ++b)
      j["solids"]["blocks"][b]["added_mass_during_run"] = r.added_mass_per_solid[b];
    for (size_t c = 0; c < r.cavity_extremes.size() && c < j["solids"]["fluid_cavities"].size();
         ++c) {
      j["solids"]["fluid_cavities"][c]["peak_pressure_Pa"] = r.cavity_extremes[c].peak_pressure;
      j["solids"]["fluid_cavities"][c]["min_volume_m3"] = r.cavity_extremes[c].min_volume;
    }
  }
  j["wall_seconds"] = r.wall_seconds;
  j["peak_resident_memory_bytes"] = r.peak_resident_bytes;
  j["start_time"] = m.sim.start_time;
  j["end_time"] = r.time.empty() ? m.sim.start_time : r.time.back();
  j["total_mass"] = m.totalMass();
  if (r.settling.evaluated) {
    j["settling"] = {{"end_time", r.settling.time},
                     {"max_speed", r.settling.max_speed},
                     {"fastest_body", r.settling.body},
                     {"max_angular_speed", r.settling.max_angular_speed},
                     {"fastest_rotating_body", r.settling.angular_body},
                     {"units", "end_time s, max_speed m/s, max_angular_speed rad/s"},
                     {"definition",
                      "at the end of the settling phase (simulation.settle_end): the largest CG "
                      "speed and the largest "
                      "angular speed over the bodies not held by a prescribed motion"}};
    // simulation.settle_tolerance: when the converged settling ended (the speeds are those
    // there, before the bodies were stopped and the clock moved to settle_end), or why it could not
    if (!std::isnan(r.settling.converged_time))
      j["settling"]["converged_time"] = r.settling.converged_time;
    if (!r.settling.early_end_blocker.empty())
      j["settling"]["early_end_blocked_by"] = r.settling.early_end_blocker;
  }
  j["energy"] = {
      {"kinetic", r.energy.kinetic},
      {"kinetic_discrete", r.energy.kinetic_discrete},
      {"internal", r.energy.internal},
      {"dissipated", r.energy.dissipated()},
      {"external_work", r.energy.external_work},
      {"added_mass_work", r.energy.added_mass_work},
      {"initial_total", r.energy.initial_total},
      {"error", r.energy.error()},
      {"scale", r.energy.scale},
      {"relative_error", r.energy.relativeError()},
      {"max_abs_error", r.energy.max_abs_error},
      {"running_relative_error", r.energy.max_relative_error},
      {"final_relative_error", r.final_relative_error},
      {"units", "J"},
      {"definition",
       "error = kinetic_discrete + internal + dissipated - external_work - added_mass_work - "
       "initial_total, where kinetic_discrete is the kinetic "
       "energy of the central-difference scheme (from the half-step velocities) and "
       "added_mass_work the change of that kinetic energy by mass added during the run (dynamic "
       "mass scaling: a node keeps its momentum, so it is <= 0 in practice); relative_error = "
       "max over the run of "
       "|error| (max_abs_error) / scale, scale = largest over the run of kinetic + internal, "
       "|external_work|, |work on elements|; "
       "running_relative_error = max over the run of |error| / (scale up to that time), stricter "
       "while energies are still small"},
  };
  json peaks = json::object();
  for (size_t c = 0; c < m.channels.size(); ++c) {
    const auto& v = r.values[c];
    if (v.empty()) continue;
    size_t imax = 0, imin = 0;
    for (size_t k = 1; k < v.size(); ++k) {
      if (v[k] > v[imax]) imax = k;
      if (v[k] < v[imin]) imin = k;
    }
    const size_t ipk = std::abs(v[imax]) >= std::abs(v[imin]) ? imax : imin;
    peaks[m.channels[c].name] = {{"unit", m.channels[c].unit}, {"peak", v[ipk]},
                                 {"peak_time", r.time[ipk]},   {"max", v[imax]},
                                 {"max_time", r.time[imax]},   {"min", v[imin]},
                                 {"min_time", r.time[imin]}};
  }
  j["peaks"] = peaks;
  return j;
}

void writeJson(const std::filesystem::path& path, const nlohmann::json& j) {
  writeAtomically(path, [&](std::ostream& os) { os << j.dump(2) << '\n'; });
}

nlohmann::json solidsInfo(const Model& m) {
  using nlohmann::json;
  json blocks = json::array();
  for (const auto& b : m.solids.blocks)
    blocks.push_back(
        {{"name", b.name},
         {"elements", b.connectivity.size()},
         {"nodes", b.node_count},
         {"material", b.material_kind},
         {"mass", b.mass},
         {"added_mass", b.added_mass},
         {"mass_scaling_dt", b.mass_scaling_dt > 0 ? json(b.mass_scaling_dt) : json(nullptr)}});
  json contacts = json::array();
  for (const auto& c : m.solids.contacts)
    contacts.push_back({{"name", c.name}, {"slave_nodes", c.slaves.size()}});
  json cavities = json::array();
  for (const auto& c : m.solids.cavities)
    cavities.push_back({{"name", c.name},
                        {"faces", c.surface.numFaces()},
                        {"nodes", c.nodes.size()},
                        {"V0_m3", c.V0},
                        {"bulk_modulus_Pa", c.bulk_modulus},
                        {"fluid_mass_kg", c.fluid_mass}});
  double mass = 0;
  for (const auto& b : m.solids.blocks) mass += b.mass;
  return {{"blocks", blocks},
          {"contacts", contacts},
          {"fluid_cavities", cavities},
          {"mass", mass},
          {"added_mass", m.solids.added_mass},
          {"added_mass_fraction", mass > 0 ? m.solids.added_mass / mass : 0.0},
          {"units", "kg"}};
}

nlohmann::json modelInfo(const Model& m) {
  using nlohmann::json;
  json j;
  j["title"] = m.title;
  j["scenario"] = m.source_file;
  j["bodies"] = m.bodies.size();
  j["nodes"] = m.nodes.size();
  j["sites"] = m.sites.size();
  json el;
  el["spring"] = m.springs.size();
  el["muscle"] = m.muscles.size();
  el["nonlinear_spring"] = m.general_springs.size();
  el["ligament"] = m.ligaments.size();
  el["bushing"] = m.bushings.size();
  el["ellipsoid_contact"] = m.ellipsoid_contacts.size();
  size_t hex = 0;
  for (const auto& b : m.solids.blocks) hex += b.connectivity.size();
  el["hexahedron"] = hex;
  j["elements"] = el;
  // muscles by group (name as in the paper's Table 1): elements and total F_max per side
  json groups = json::object();
  for (size_t i = 0; i < m.muscles.size(); ++i) {
    const std::string g = m.muscles.group[i].empty() ? "(no group)" : m.muscles.group[i];
    json& e = groups[g];
    if (e.is_null())
      e = {{"elements", 0}, {"fmax_total_N", json::object()}, {"role", m.muscles.role[i]}};
    e["elements"] = e["elements"].get<int>() + 1;
    const std::string side = m.muscles.side[i].empty() ? "-" : m.muscles.side[i];
    double f = e["fmax_total_N"].contains(side) ? e["fmax_total_N"][side].get<double>() : 0.0;
    e["fmax_total_N"][side] = f + m.muscles.params[i].F_max;
    // F_max-weighted activation N_a at t = 0 (summed here, divided below)
    const double a0 =
        forces::activation::activationAt(m.muscles.activation[i], 0.0) * m.muscles.params[i].F_max;
    e["activation_at_0"] = e.value("activation_at_0", 0.0) + a0;
  }
  double a_sum = 0, f_sum = 0;
  for (auto& [g, e] : groups.items()) {
    double fg = 0;
    for (const auto& [side, f] : e["fmax_total_N"].items()) fg += f.get<double>();
    a_sum += e["activation_at_0"].get<double>();
    f_sum += fg;
    e["activation_at_0"] = fg > 0 ? e["activation_at_0"].get<double>() / fg : 0.0;
  }
  j["muscles"] = {{"count", m.muscles.size()},
                  {"groups", groups},
                  {"activation_at_0", f_sum > 0 ? a_sum / f_sum : 0.0}};
  json lig = json::object();
  for (size_t i = 0; i < m.ligaments.size(); ++i) {
    const std::string t = m.ligaments.type[i].empty() ? "(no type)" : m.ligaments.type[i];
    lig[t] = lig.contains(t) ? lig[t].get<int>() + 1 : 1;
  }
  j["ligaments"] = {{"count", m.ligaments.size()}, {"types", lig}};
  if (!m.controllers.empty()) {  // closed-loop muscle control (docs/forces/controller.md)
    json ctl = json::array();
    for (size_t c = 0; c < m.controllers.size(); ++c) {
      int driven = 0;
      for (const auto& f : m.feedback_muscles) driven += f.controller == static_cast<int>(c);
      ctl.push_back({{"name", m.controllers[c].name},
                     {"axes", m.controllers[c].n_axes},
                     {"delay_s", m.controllers[c].delay},
                     {"muscles", driven}});
    }
    j["controllers"] = ctl;
  }
  json joints = json::array();
  for (size_t i = 0; i < m.bushings.size(); ++i) joints.push_back(m.bushings.name[i]);
  j["joints"] = joints;
  j["motions"] = m.motions.size() + m.three_point.size();
  j["loads"] = m.loads.size();
  j["channels"] = m.channels.size();
  size_t capsules = 0;  // tissue injury outputs (run/tissue.hpp)
  for (const auto& t : m.tissue_channels)
    capsules += t.measure == TissueChannelSpec::Measure::CapsularStrain ? 1 : 0;
  j["tissue"] = {{"range_checks", m.range_checks.size()},
                 {"capsular_strain_channels", capsules},
                 {"disc_pressure_channels", m.tissue_channels.size() - capsules}};
  j["curves"] = m.curves.size();
  j["total_mass"] = m.totalMass();
  if (!m.solids.empty()) j["solids"] = solidsInfo(m);
  json per = json::object();
  for (size_t i = 0; i < m.bodies.size(); ++i) per[m.bodies.name[i]] = m.bodies.mass[i];
  j["body_mass"] = per;
  j["time_step"] = {{"stable", std::isfinite(m.dt.stable) ? json(m.dt.stable) : json(nullptr)},
                    {"controlling", m.dt.controlling},
                    {"chosen", m.dt.chosen},
                    {"reason", m.dt.reason}};
  return j;
}

}  // namespace necksim::io
