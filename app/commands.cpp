#include "app/commands.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "io/results_writer.hpp"
#include "io/scenario_reader.hpp"
#include "model/compile.hpp"
#include "post/validation.hpp"
#include "run/output_size.hpp"
#include "run/outputs.hpp"
#include "run/parallel.hpp"
#include "run/runner.hpp"
#include "run/segment_study.hpp"
#include "run/sweep.hpp"
#include "run/tissue.hpp"

namespace necksim::app {
namespace {

Model load(const std::string& scenario, const std::vector<std::string>& overrides) {
  const Spec spec = io::readScenario(scenario, overrides);
  return compile(spec);
}

void printSummary(const Model& m) {
  const auto info = io::modelInfo(m);
  fmt::print("model '{}' ({})\n", m.title.empty() ? m.source_file : m.title, m.source_file);
  fmt::print("  bodies {}, nodes {}, sites {}, springs {}, motions {}, loads {}, channels {}\n",
             m.bodies.size(), m.nodes.size(), m.sites.size(), m.springs.size(),
             m.motions.size() + m.three_point.size(), m.loads.size(), m.channels.size());
  fmt::print("  total mass {:.6g} kg\n", m.totalMass());
  if (!m.solids.empty()) {
    size_t hex = 0;
    double mass = 0;
    for (const auto& b : m.solids.blocks) {
      hex += b.connectivity.size();
      mass += b.mass;
    }
    fmt::print(
        "  solids {} ({} hexahedra, {:.6g} kg), contacts {}, fluid cavities {}; mass scaling added "
        "{:.6g} kg ({:.3g} "
        "% of the solids' mass)\n",
        m.solids.blocks.size(), hex, mass, m.solids.contacts.size(), m.solids.cavities.size(),
        m.solids.added_mass, mass > 0 ? 100.0 * m.solids.added_mass / mass : 0.0);
    for (const auto& b : m.solids.blocks)
      if (b.added_mass > 0 || b.mass_scaling_dynamic)
        fmt::print("    solid '{}': added {:.6g} kg to reach a step of {:.4g} s{}\n", b.name,
                   b.added_mass, b.mass_scaling_dt,
                   b.mass_scaling_dynamic ? "; more during the run where it falls below" : "");
    for (const auto& c : m.solids.cavities)
      fmt::print(
          "    fluid cavity '{}': {} faces on {} nodes, V0 {:.6g} m^3, bulk modulus {:.6g} Pa, "
          "fluid mass {:.6g} kg, pressure-mode step {:.4g} s\n",
          c.name, c.surface.numFaces(), c.nodes.size(), c.V0, c.bulk_modulus, c.fluid_mass, c.dt0);
  }
  if (std::isfinite(m.dt.stable))
    fmt::print("  stable time step {:.6g} s, controlled by {}\n", m.dt.stable, m.dt.controlling);
  else
    fmt::print("  stable time step: not limited by any element\n");
  if (!m.dt.mode.empty()) fmt::print("    discrete elements: {}\n", m.dt.mode);
  for (const auto& [f, what] : m.dt.mode_shares)
    fmt::print("    {:5.1f} % of that mode  {}\n", 100.0 * f, what);
  for (const auto& [dt, what] : m.dt.limiting) fmt::print("    {:.4g} s  {}\n", dt, what);
  if (!m.dt.rate_links.empty())
    fmt::print(
        "    rate-dependent ligaments: {} links; their damping grows with their force, the run "
        "lowers the step when it needs to\n",
        m.dt.rate_links.size());
  fmt::print("  time step used {:.6g} s ({})\n", m.dt.chosen, m.dt.reason);
  fmt::print("  simulated {:.6g} s to {:.6g} s, output every {:.6g} s from {:.6g} s\n",
             m.sim.start_time, m.sim.end_time, m.sim.output_interval, m.output_start);
}

}  // namespace

int checkCommand(const CheckArgs& a) {
  const Model m = load(a.scenario, a.overrides);
  // the outputs a run would record must fit (the run checks this again before it starts)
  const bool animation = m.output.vtk || m.output.report;
  requireOutputFits(m, animation);
  printSummary(m);
  const OutputSize o = estimateOutputSize(m, animation);
  fmt::print("outputs: {} samples, {} animation frames, about {:.1f} MB in memory\n", o.samples,
             o.frames, static_cast<double>(o.total()) / 1e6);
  fmt::print("ok\n");
  return 0;
}

int infoCommand(const CheckArgs& a, bool json) {
  const Model m = load(a.scenario, a.overrides);
  if (json) {
    std::cout << io::modelInfo(m).dump(2) << '\n';
  } else {
    printSummary(m);
  }
  return 0;
}

int runSegmentStudyCommand(const RunArgs& a, const std::filesystem::path& out, bool terminal) {
  nlohmann::json summary;
  const auto pts =
      study::runSegmentStudy(a.scenario, a.overrides, out, summary, terminal && !a.quiet);
  int ok = 0, n = 0;
  for (const auto& row : summary["panjabi2001_at_1Nm"]) {
    ++n;
    ok += row["within_30_percent"].get<bool>() ? 1 : 0;
    fmt::print("  {:6} {:+5.2f} N m: model {:+7.2f} deg, Panjabi {:+7.2f} deg (ratio {:.2f})\n",
               row["level"].get<std::string>(), row["moment_Nm"].get<double>(),
               row["model_deg"].get<double>(), row["panjabi_deg"].get<double>(),
               row["ratio"].get<double>());
  }
  int in = 0, nc = 0;
  for (const auto& row : summary["nightingale2007_corridors"]) {
    ++nc;
    in += row["inside"].get<bool>() ? 1 : 0;
  }
  fmt::print(
      "Panjabi 2001 at +/-1 N m: {} of {} within 30%; Nightingale 2007 corridors: {} of {} points "
      "inside\n",
      ok, n, in, nc);
  fmt::print("results in {}: segments.csv ({} points), summary.json\n", out.string(), pts.size());
  return 0;
}

int runCommand(const RunArgs& a, bool terminal) {
  const std::filesystem::path out =
      a.out.empty() ? std::filesystem::path("out") / std::filesystem::path(a.scenario).stem()
                    : std::filesystem::path(a.out);
  if (study::isSegmentStudy(a.scenario)) return runSegmentStudyCommand(a, out, terminal);
  const Model m = load(a.scenario, a.overrides);
  std::filesystem::create_directories(out);
  RunOptions opt;
  const bool show = terminal && !a.quiet;
  if (show) {
    opt.progress = [](double f, double t) {
      const int width = 40;
      const int n = static_cast<int>(std::round(f * width));
      fmt::print(stderr, "\r  [{}{}] {:5.1f}%  t = {:.4f} s",
                 std::string(static_cast<size_t>(n), '#'),
                 std::string(static_cast<size_t>(width - n), ' '), 100 * f, t);
      std::fflush(stderr);
    };
  }
  opt.record_animation = m.output.vtk || m.output.report;
  const RunResult r = run(m, opt);
  if (show) fmt::print(stderr, "\n");
  const nlohmann::json summary = writeRunOutputs(m, r, out);
  if (summary.contains("tissue"))  // failed ligaments, range of motion exceeded (run/tissue.hpp)
    for (const auto& line : tissueWarnings(summary["tissue"], a.quiet))
      fmt::print(stderr, "necksim: warning: {}\n", line);
  if (summary.contains("ratings"))
    for (const auto& set : summary["ratings"]) {
      fmt::print("ISO/TS 18571 against {}:\n", set["corridors"].get<std::string>());
      for (const auto& row : set["channels"])
        fmt::print(
            "  {:20} overall {:.3f} (corridor {:.3f}, phase {:.3f}, magnitude {:.3f}, slope "
            "{:.3f}) {}\n",
            row["channel"].get<std::string>(), row["overall"].get<double>(),
            row["corridor_score"].get<double>(), row["phase"].get<double>(),
            row["magnitude"].get<double>(), row["slope"].get<double>(),
            row["grade"].get<std::string>());
      if (!set["mean_overall"].is_null())
        fmt::print("  mean overall {:.3f}\n", set["mean_overall"].get<double>());
    }
  if (!r.completed) {
    std::cerr << "necksim: " << r.failure << '\n';
    std::cerr << fmt::format("necksim: partial results (up to the failure) in {}\n", out.string());
    return 2;
  }
  fmt::print("completed {} steps in {:.3g} s wall time; energy balance error {:.3g} (relative)\n",
             r.steps, r.wall_seconds, r.energy.relativeError());
  std::string files;
  for (const auto& f : summary["files"])
    files += (files.empty() ? "" : ", ") + f.get<std::string>();
  fmt::print("results in {}: {}\n", out.string(), files);
  if (summary.contains("output_errors"))
    for (const auto& e : summary["output_errors"])
      fmt::print(stderr, "necksim: warning: {}\n", e.get<std::string>());
  return 0;
}

// --- the paper's activation study ----------------------------------------------------------------
namespace {

struct StudyCase {
  std::string label;
  std::vector<std::string> overrides;
};

// The paper's parametric study (section "Simulation Model"): constant N_a = 0.005, 0.1, 0.5, 1.0;
// flexors and extensors at 0.5 with the rest at 0.1; and the cadaver for reference.
//
// "balanced" (default): a living subject holds the head still before the impact, so every case
// but the cadaver starts in equilibrium: the preset levels are moved by the least amount that
// balances gravity and the muscles' own net moments at C2-C3 ... C7-T1
// (head_neck.postural_activation = "balance"), the upper cervical remainder is held by postural
// tone, and while the neck settles the head hold (a motion named "head_hold", if the scenario has
// one) lets the head move vertically so the co-contraction's compression is already carried by the
// neck at t = 0. Without that, the uniform levels release tens of N m of net extension moment and
// hundreds of N of compression at t = 0 (head_az of 40 g within 1 ms at N_a = 1). "uniform" runs
// the paper's literal constant levels, with that release.
std::vector<StudyCase> activationCases(const std::string& mode, bool has_head_hold) {
  std::vector<StudyCase> cases = {
      {"cadaver", {"head_neck.activation=\"cadaver\""}},
      {"Na_0.005", {"head_neck.activation=\"study_0.005\""}},
      {"Na_0.1", {"head_neck.activation=\"study_0.1\""}},
      {"Na_0.5", {"head_neck.activation=\"study_0.5\""}},
      {"Na_1.0", {"head_neck.activation=\"study_1.0\""}},
      {"flexors_extensors_0.5", {"head_neck.activation=\"study_flexors_extensors\""}}};
  if (mode == "balanced")
    for (auto& c : cases) {
      if (c.label == "cadaver") continue;
      c.overrides.emplace_back("head_neck.postural_activation=\"balance\"");
      c.overrides.emplace_back("head_neck.postural_tone=true");
      if (has_head_hold) c.overrides.emplace_back("motion.head_hold.z=\"free\"");
    }
  return cases;
}

struct Peak {
  double value = 0, time = 0;
};
Peak peakOf(const std::vector<double>& t, const std::vector<double>& v, bool absolute) {
  Peak p;
  for (size_t k = 0; k < v.size(); ++k)
    if (k == 0 || (absolute ? std::abs(v[k]) > std::abs(p.value) : v[k] > p.value))
      p = {v[k], t[k]};
  return p;
}

}  // namespace

int sweepCommand(const StudyArgs& a, bool terminal) {
  if (!a.vary.empty() && !a.design.empty())
    throw InputError(SourceLoc{"<command line>", 1, 1},
                     "study sweep: give --vary axes or a --design table, not both");
  sweep::Options o;
  o.scenario = a.run.scenario;
  o.base_overrides = a.run.overrides;
  if (!a.design.empty()) {
    o.cases = sweep::readDesign(a.design);
  } else {
    std::vector<sweep::Axis> axes;
    for (size_t i = 0; i < a.vary.size(); ++i)
      axes.push_back(sweep::parseAxis(a.vary[i], static_cast<int>(i)));
    o.cases = sweep::fullFactorial(axes);
  }
  o.out = a.run.out.empty() ? std::filesystem::path("out") /
                                  (std::filesystem::path(a.run.scenario).stem().string() + "-sweep")
                            : std::filesystem::path(a.run.out);
  o.jobs = a.jobs;
  o.case_outputs = sweep::parseCaseOutputs(a.case_outputs);
  o.channels = a.channels;
  if (terminal && !a.run.quiet)
    o.progress = [](size_t done, size_t total, const std::string& label) {
      fmt::print(stderr, "\r  {} of {} cases done (last: {})   ", done, total, label);
      std::fflush(stderr);
    };
  const auto j = sweep::runSweep(o);
  if (terminal && !a.run.quiet) fmt::print(stderr, "\n");
  fmt::print("{} cases ({} completed) on {} threads in {:.3g} s ({:.0f} cases per hour)\n",
             j["cases"].size(), j["completed"].get<int>(), j["jobs"].get<unsigned>(),
             j["wall_seconds"].get<double>(), j["cases_per_hour"].get<double>());
  for (const auto& r : j["cases"])
    if (r["status"] != "completed")
      fmt::print(stderr, "necksim: case {} {}: {}\n", r["label"].get<std::string>(),
                 r["status"].get<std::string>(), r.value("message", std::string("")));
  fmt::print("results in {}: sweep.csv, sweep.json{}\n", o.out.string(),
             o.case_outputs == sweep::CaseOutputs::None ? "" : ", cases/<case>/");
  return j["completed"].get<int>() == static_cast<int>(j["cases"].size()) ? 0 : 2;
}

int studyCommand(const StudyArgs& args, bool terminal) {
  if (args.kind == "validation") return validationCommand(args, terminal);
  if (args.kind != "activation" && args.kind != "sweep")
    throw InputError(
        SourceLoc{"<command line>", 1, 1},
        fmt::format("unknown study '{}', expected: activation, sweep or validation", args.kind));
  if (args.inputs.size() != 1)
    throw InputError(
        SourceLoc{"<command line>", 1, 1},
        fmt::format("study {}: give one scenario file, got {}", args.kind, args.inputs.size()));
  StudyArgs a = args;
  a.run.scenario = a.inputs.front();
  if (a.kind == "sweep") return sweepCommand(a, terminal);
  if (a.activation_mode != "balanced" && a.activation_mode != "uniform")
    throwInputError(SourceLoc{"<command line>", 1, 1}, "option", "--activation-mode",
                    "unknown value", fmt::format("'{}'", a.activation_mode), "balanced or uniform");
  bool has_head_hold = false;
  for (const auto& ms : io::readScenario(a.run.scenario, a.run.overrides).motions)
    has_head_hold |= ms.name == "head_hold";
  const std::filesystem::path out =
      a.run.out.empty()
          ? std::filesystem::path("out") /
                (std::filesystem::path(a.run.scenario).stem().string() + "-activation-study")
          : std::filesystem::path(a.run.out);
  std::filesystem::create_directories(out);
  nlohmann::json study;
  study["scenario"] = a.run.scenario;
  study["study"] = "activation (the paper's parametric study: constant N_a during the impact)";
  study["activation_mode"] = a.activation_mode;
  study["cases"] = nlohmann::json::array();
  nlohmann::json overlay = {
      {"name", "activation study (the paper's N_a levels)"},
      {"channel_names", {"head_ax", "head_az", "head_t1_angle", "head_t1_retraction"}},
      {"cases", nlohmann::json::array()}};
  std::optional<Model> ref_model;
  std::optional<RunResult> ref_run;
  nlohmann::json ref_summary;
  std::string table =
      "case,head_ax_max_m_s2,head_ax_max_time_s,head_ax_min_m_s2,head_ax_min_time_s,head_az_max_m_"
      "s2,head_az_max_time_s,"
      "head_az_min_m_s2,head_az_min_time_s,head_t1_angle_peak_deg,head_t1_angle_peak_time_s,"
      "mean_activation,settle_max_speed_m_s,status\n";
  // The cases are independent: build them here (a bad scenario stops before anything runs), run
  // and write them on --jobs threads, then tabulate in case order.
  const auto cases = activationCases(a.activation_mode, has_head_hold);
  std::vector<Model> models;
  for (const auto& c : cases) {
    std::vector<std::string> ov = a.run.overrides;
    ov.insert(ov.end(), c.overrides.begin(), c.overrides.end());
    models.push_back(load(a.run.scenario, ov));
  }
  std::vector<RunResult> runs(cases.size());
  std::vector<nlohmann::json> summaries(cases.size());
  parallelFor(
      cases.size(), a.jobs,
      [&](size_t i) {
        runs[i] = run(models[i]);
        summaries[i] = writeRunOutputs(models[i], runs[i], out / cases[i].label);
      },
      [&](size_t i, size_t) {
        if (terminal && !a.run.quiet) fmt::print(stderr, "  case {} done\n", cases[i].label);
      });
  for (size_t ci = 0; ci < cases.size(); ++ci) {
    const StudyCase& c = cases[ci];
    const Model& m = models[ci];
    const RunResult& r = runs[ci];
    const nlohmann::json& summary = summaries[ci];
    const auto ch = channelMap(m, r);
    auto need = [&](const std::string& n) -> const std::vector<double>& {
      auto it = ch.find(n);
      if (it == ch.end())
        throw RunError(
            fmt::format("the activation study needs channel '{}' (a [head_neck] model)", n));
      return it->second;
    };
    const auto& ax = need("head_ax");
    const auto& az = need("head_az");
    const auto& ht = need("head_t1_angle");
    auto neg = [](std::vector<double> v) {
      for (auto& x : v) x = -x;
      return v;
    };
    const Peak axmax = peakOf(r.time, ax, false), azmax = peakOf(r.time, az, false);
    Peak axmin = peakOf(r.time, neg(ax), false), azmin = peakOf(r.time, neg(az), false);
    axmin.value = -axmin.value;
    azmin.value = -azmin.value;
    const Peak htp = peakOf(r.time, ht, true);
    nlohmann::json series = nlohmann::json::object();
    for (const char* n : {"head_ax", "head_az", "head_t1_angle", "head_t1_retraction"})
      if (ch.count(n)) series[n] = ch.at(n);
    overlay["cases"].push_back({{"label", c.label}, {"time", r.time}, {"series", series}});
    if (!ref_model && r.completed) {  // the report page shows the first completed case in full
      ref_model.emplace(m);
      ref_run.emplace(r);
      ref_summary = summary;
    }
    // F_max-weighted N_a at t = 0 (after balancing) and the fastest body when settling ends
    const double mean_activation = io::modelInfo(m)["muscles"].value("activation_at_0", 0.0);
    const double settle_speed = r.settling.evaluated ? r.settling.max_speed : 0.0;
    table += fmt::format(
        "{},{:.4g},{:.4f},{:.4g},{:.4f},{:.4g},{:.4f},{:.4g},{:.4f},{:.4g},{:.4f},{:.4g},{:.3g},{}"
        "\n",
        c.label, axmax.value, axmax.time, axmin.value, axmin.time, azmax.value, azmax.time,
        azmin.value, azmin.time, htp.value, htp.time, mean_activation, settle_speed,
        r.completed ? "completed" : "unstable");
    study["cases"].push_back({{"label", c.label},
                              {"overrides", c.overrides},
                              {"folder", c.label},
                              {"status", summary["status"]},
                              {"head_ax_max", {axmax.value, axmax.time}},
                              {"head_ax_min", {axmin.value, axmin.time}},
                              {"head_az_max", {azmax.value, azmax.time}},
                              {"head_az_min", {azmin.value, azmin.time}},
                              {"head_t1_angle_peak", {htp.value, htp.time}},
                              {"mean_activation", mean_activation},
                              {"settle_max_speed", settle_speed}});
  }
  io::writeAtomically(out / "activation_study.csv", [&](std::ostream& os) { os << table; });
  io::writeJson(out / "activation_study.json", study);
  std::string files = "activation_study.csv, activation_study.json";
  if (ref_model) {
    try {
      writeStudyReport(*ref_model, *ref_run, ref_summary, nlohmann::json::array({overlay}),
                       out / "report.html");
      files += ", report.html (overlays)";
    } catch (const std::exception& e) {
      fmt::print(stderr, "necksim: warning: study report.html: {}\n", e.what());
    }
  }
  fmt::print("{}", table);
  fmt::print("results in {}: {}, one folder per case\n", out.string(), files);
  return 0;
}

int rateCommand(const RateArgs& a) {
  // channels.csv of a finished run: row 1 names, row 2 units, then samples
  const std::filesystem::path csv = std::filesystem::path(a.result_dir) / "channels.csv";
  std::ifstream in(csv);
  if (!in) throw InputError(SourceLoc{csv.string(), 0, 0}, "cannot read the run's channels.csv");
  std::string line;
  std::vector<std::string> names;
  std::getline(in, line);
  {
    std::stringstream ss(line);
    std::string n;
    while (std::getline(ss, n, ',')) names.push_back(n);
  }
  std::getline(in, line);  // units
  std::vector<std::vector<double>> cols(names.size());
  int lineno = 2;
  while (std::getline(in, line)) {
    ++lineno;
    std::stringstream ss(line);
    std::string v;
    size_t c = 0;
    while (std::getline(ss, v, ',') && c < cols.size()) {
      try {
        cols[c++].push_back(std::stod(v));
      } catch (const std::exception&) {
        throw InputError(SourceLoc{csv.string(), lineno, 1},
                         fmt::format("value '{}' of column '{}' is not a number", v, names[c - 1]));
      }
    }
  }
  std::map<std::string, std::vector<double>> ch;
  for (size_t c = 1; c < names.size(); ++c) ch[names[c]] = cols[c];
  const auto set = post::loadCorridorSet(a.corridors);
  const auto j = post::ratingsJson(post::rateChannels(cols[0], ch, set), a.corridors);
  if (a.json) {
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  fmt::print("{:20} {:>8} {:>8} {:>8} {:>8} {:>8}  grade\n", "channel", "corridor", "phase",
             "magn.", "slope", "overall");
  for (const auto& row : j["channels"])
    fmt::print("{:20} {:8.3f} {:8.3f} {:8.3f} {:8.3f} {:8.3f}  {}\n",
               row["channel"].get<std::string>(), row["corridor_score"].get<double>(),
               row["phase"].get<double>(), row["magnitude"].get<double>(),
               row["slope"].get<double>(), row["overall"].get<double>(),
               row["grade"].get<std::string>());
  if (!j["mean_overall"].is_null())
    fmt::print("mean overall {:.3f}\n", j["mean_overall"].get<double>());
  return 0;
}

}  // namespace necksim::app
