// Validation of the FE (hexahedral) intervertebral discs, [head_neck] discs = "fe"
// (src/human/fe_discs.hpp, docs/model/fe-discs.md): the model with FE discs is built and checked
// (solids, ties, mass), and the segmental flexion-extension study with FE discs
// (scenarios/segments-fe-discs.toml) is compared with Panjabi et al. 2001 at +/-1 N m (within
// 30 % of the mean, the rule of tests/validation/test_head_neck_model.cpp), with a stored
// regression reference and with the fully integrated element.
// CI cost: one level (C4-C5) with a 0.05 s ramp (~5 s; ~35 s with full integration); the five
// levels C2-C3 ... C6-C7 with the scenario's 0.1 s ramp are in docs/model/fe-discs.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/scenario_reader.hpp"
#include "model/compile.hpp"
#include "run/runner.hpp"
#include "run/segment_study.hpp"
#include "solids/hex8.hpp"
#include "support/scenario.hpp"

using namespace necksim;

namespace {
// A copy of data/human/head_neck (in the temp folder `name`) whose discs/fe_disc_model.csv has
// each row `key,from,` changed to `key,to,`.
struct RowChange {
  std::string key, from, to;
};
std::string dataDirWith(const std::string& name, const std::vector<RowChange>& changes) {
  namespace fs = std::filesystem;
  const fs::path src = fs::path(test::sourceDir()) / "data" / "human" / "head_neck";
  const fs::path dst = fs::temp_directory_path() / name;
  fs::remove_all(dst);
  fs::copy(src, dst, fs::copy_options::recursive);
  const fs::path csv = dst / "discs" / "fe_disc_model.csv";
  std::ifstream in(csv);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  for (const auto& [key, from, to] : changes) {
    const std::string row = "\n" + key + "," + from + ",";
    const auto at = s.find(row);
    if (at == std::string::npos)
      throw std::runtime_error("no " + row.substr(1) + " in " + csv.string());
    s.replace(at, row.size(), "\n" + key + "," + to + ",");
  }
  std::ofstream(csv) << s;
  return dst.string();
}

// the cervical annulus regions need the hexahedral nucleus (the fluid's cavity wall must be one
// annulus solid)
std::string cervicalDataDir() {
  return dataDirWith("necksim_head_neck_cervical_annulus",
                     {{"cervical_annulus", "0", "1"}, {"nucleus_fluid", "1", "0"}});
}

// C4-C5 of scenarios/segments-fe-discs.toml with the CI probe's 0.05 s ramp: the rotation at
// +1 and -1 N m (deg, flexion +), from the study's Panjabi rows; `data_dir` empty: the model's.
struct C4C5 {
  double flexion = 0, extension = 0, panjabi_flexion = 0, panjabi_extension = 0;
};
C4C5 runC4C5(const std::string& out_name, const std::string& data_dir) {
  nlohmann::json summary;
  const auto out = std::filesystem::temp_directory_path() / out_name;
  std::vector<std::string> sets = {"segment_study.levels=[\"C4-C5\"]",
                                   "segment_study.ramp_time=0.05"};
  if (!data_dir.empty()) sets.push_back("segment_study.head_neck.data_dir=\"" + data_dir + "\"");
  study::runSegmentStudy(test::sourceDir() + "/scenarios/segments-fe-discs.toml", sets, out,
                         summary, false);
  EXPECT_TRUE(std::filesystem::exists(out / "segments.csv"));
  EXPECT_FALSE(summary.contains("failures")) << summary["failures"].dump();
  C4C5 r;
  for (const auto& row : summary["panjabi2001_at_1Nm"]) {
    const double M = row["moment_Nm"];
    (M > 0 ? r.flexion : r.extension) = row["model_deg"];
    (M > 0 ? r.panjabi_flexion : r.panjabi_extension) = row["panjabi_deg"];
  }
  return r;
}
}  // namespace

TEST(FeDiscs, ModelWithFeDiscsHasSixTiedDiscsOfTissueMass) {
  const Spec lumped = io::readScenario(test::sourceDir() + "/scenarios/rear-stemper-1.8.toml", {});
  const Spec fe = io::readScenario(test::sourceDir() + "/scenarios/rear-stemper-1.8.toml",
                                   {"head_neck.discs=\"fe\""});
  EXPECT_TRUE(lumped.solids.empty());
  // per level C2-C3 ... C7-T1: the annulus, both faces tied, and the fluid nucleus in its cavity
  EXPECT_EQ(fe.solids.size(), 6u);
  EXPECT_EQ(fe.fluid_cavities.size(), 6u);
  EXPECT_EQ(fe.ties.size(), 6u * 2u);
  for (const auto& s : fe.solids) {
    EXPECT_NE(s.name.find("_annulus"), std::string::npos) << s.name;
    EXPECT_TRUE(s.nodes_of.empty()) << s.name;  // its own nodes: no nucleus mesh to share
  }
  // with the hexahedral nucleus and the cervical annulus regions (Mercer & Bogduk 1999):
  // nucleus, oblique crescent, posterior vertical fibres, posterolateral matrix; the annulus
  // parts share the nucleus's nodes (bonded: one mesh per disc, several materials)
  const Spec cervical = io::readScenario(
      test::sourceDir() + "/scenarios/rear-stemper-1.8.toml",
      {"head_neck.discs=\"fe\"", "head_neck.data_dir=\"" + cervicalDataDir() + "\""});
  EXPECT_EQ(cervical.solids.size(), 6u * 4u);
  EXPECT_TRUE(cervical.fluid_cavities.empty());
  for (const auto& s : cervical.solids) {
    const bool nucleus = s.name.find("_nucleus") != std::string::npos;
    EXPECT_EQ(s.nodes_of.empty(), nucleus) << s.name;
  }
  // the disc bushings are gone (C0-C1 and C1-C2 keep theirs)
  EXPECT_EQ(lumped.bushings.size() - fe.bushings.size(), 6u);
  double volume = 0, mass = 0;
  for (const auto& s : fe.solids) {
    for (size_t e = 0; e < s.mesh.numElements(); ++e) {
      double X[8][3];
      s.mesh.elementCoords(e, X);
      solids::Hex8Reference ref;
      ASSERT_GT(solids::hex8Precompute(X, ref), 0.0) << s.name;
      volume += ref.volume;
      mass += ref.volume * s.material.density;
    }
    EXPECT_NEAR(s.material.density, 1000.0, 1e-9) << s.name;  // VIVA+ (disc_continuum_material.csv)
  }
  const Model m = compile(fe);
  const Model ml = compile(lumped);
  ASSERT_EQ(m.solids.cavities.size(), 6u);
  double nucleus_volume = 0;
  for (const auto& c : m.solids.cavities) {
    nucleus_volume += c.V0;
    EXPECT_NEAR(c.fluid_mass, 1000.0 * c.V0, 1e-12) << c.name;  // VIVA+ nucleus density
    EXPECT_NEAR(c.bulk_modulus, 1.72e9, 1.0) << c.name;         // VIVA+ nucleus bulk modulus
  }
  // the nucleus is nucleus_area_fraction = 0.45 of each disc's cross-section
  EXPECT_NEAR(nucleus_volume / (nucleus_volume + volume), 0.45, 0.01);
  volume += nucleus_volume;
  mass += 1000.0 * nucleus_volume;
  // six cervical discs of ~4.5 cm^2 cross-section and 4.1-4.7 mm height along their axis
  // (min_disc_height 4.1 mm; the posed gaps are 1.6-4.7 mm): 1.5-2.4 cm^3 each
  EXPECT_GT(volume, 6 * 1.5e-6);
  EXPECT_LT(volume, 6 * 2.4e-6);
  double total = 0, total_l = 0;
  for (double b : m.bodies.mass) total += b;
  for (double b : ml.bodies.mass) total_l += b;
  // the tied endplate nodes' mass joins the bodies: the bodies gain part of the discs' mass (and
  // of the mass added by mass scaling), never more than the discs' mass plus 2 g per disc
  EXPECT_GT(total - total_l, 0.2 * mass);
  EXPECT_LT(total - total_l, mass + 6 * 0.002);
}

// Validation against Panjabi 2001 at +/-1 N m (within 30 % of the mean in flexion and in
// extension, the rule of tests/validation/test_head_neck_model.cpp; measured 0.93 and 1.12 with
// this ramp), and a regression check of both values against
// tests/validation/data/fe_discs_reference.json.
TEST(FeDiscs, SegmentFlexionExtensionAgainstPanjabi) {
  const C4C5 r = runC4C5("necksim_segments_fe", "");
  std::ifstream in(test::sourceDir() + "/tests/validation/data/fe_discs_reference.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json ref = nlohmann::json::parse(in)["C4-C5"];
  std::printf(
      "FE discs C4-C5 at +/-1 N m: flexion %+.3f deg (Panjabi %+.2f, ratio %.2f; reference "
      "%+.3f), extension %+.3f deg (Panjabi %+.2f, ratio %.2f; reference %+.3f)\n",
      r.flexion, r.panjabi_flexion, r.flexion / r.panjabi_flexion, ref["flexion_deg"].get<double>(),
      r.extension, r.panjabi_extension, r.extension / r.panjabi_extension,
      ref["extension_deg"].get<double>());
  EXPECT_NEAR(r.flexion / r.panjabi_flexion, 1.0, 0.3);
  EXPECT_NEAR(r.extension / r.panjabi_extension, 1.0, 0.3);
  const double tol = ref["relative_tolerance"];
  EXPECT_NEAR(r.flexion, ref["flexion_deg"].get<double>(),
              tol * std::abs(ref["flexion_deg"].get<double>()));
  EXPECT_NEAR(r.extension, ref["extension_deg"].get<double>(),
              tol * std::abs(ref["extension_deg"].get<double>()));
}

// The one-point hexahedra (QH = 1) against the fully integrated (selective-reduced, F-bar)
// element: within 5 % in flexion and extension (measured 2.2 % and 0.1 %). With QH = 0.1 the
// one-point discs were 30 % softer in flexion, where the hourglass modes carry the bending of
// the disc; with the posed 2.19 mm gap instead of min_disc_height the two differed by 37 % in
// extension (docs/model/fe-discs.md).
TEST(FeDiscs, OnePointElementsAgreeWithFullIntegration) {
  const C4C5 one_point = runC4C5("necksim_segments_fe_one_point", "");
  const C4C5 full = runC4C5(
      "necksim_segments_fe_full",
      dataDirWith("necksim_head_neck_fully_integrated", {{"one_point_elements", "1", "0"}}));
  std::printf(
      "C4-C5 at +1 N m: one-point %+.3f deg, selective-reduced %+.3f deg; at -1 N m: "
      "%+.3f / %+.3f deg\n",
      one_point.flexion, full.flexion, one_point.extension, full.extension);
  EXPECT_NEAR(one_point.flexion, full.flexion, 0.05 * std::abs(full.flexion));
  EXPECT_NEAR(one_point.extension, full.extension, 0.05 * std::abs(full.extension));
}

// The whole rear impact with FE discs (Stemper 2004, 1.8 m/s; ~4 min): with the fluid nucleus it
// runs to the end (the hexahedral nucleus was sheared flat at 0.15 s), conserves energy, needs
// little mass scaling during the run, and its head-T1 kinematics match the stored reference
// (tests/validation/data/fe_discs_reference.json, "rear-stemper-1.8").
TEST(FeDiscs, RearImpactRunsToTheEnd) {
  const Model m = compile(io::readScenario(test::sourceDir() + "/scenarios/rear-stemper-1.8.toml",
                                           {"head_neck.discs=\"fe\""}));
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  EXPECT_NEAR(r.time.back(), m.sim.end_time, 1e-9);
  // summary.json's energy.relative_error (measured 1.0e-6; the running value, stricter while the
  // energies are still small in the settling, is 4.7e-4)
  EXPECT_LT(r.energy.max_abs_error / r.energy.scale, 1e-4);
  double model_mass = 0;
  for (double b : m.bodies.mass) model_mass += b;
  EXPECT_LT(r.added_mass_during_run, 0.01 * model_mass);
  std::ifstream in(test::sourceDir() + "/tests/validation/data/fe_discs_reference.json");
  const nlohmann::json ref = nlohmann::json::parse(in)["rear-stemper-1.8"];
  const double tol = ref["relative_tolerance"];
  for (const auto& [channel, key] :
       {std::pair{"head_t1_angle", "head_t1_angle_peak_deg"},
        std::pair{"head_t1_retraction", "head_t1_retraction_peak_m"}}) {
    const int c = test::channelIndex(m, channel);
    ASSERT_GE(c, 0) << channel;
    const auto& v = r.values[static_cast<size_t>(c)];
    double peak = 0;
    for (double x : v)
      if (std::abs(x) > std::abs(peak)) peak = x;
    const double expected = ref[key];
    std::printf("FE-disc rear impact: %s peak %.4g (reference %.4g)\n", channel, peak, expected);
    EXPECT_NEAR(peak, expected, tol * std::abs(expected)) << channel;
  }
  // every nucleus is loaded: its pressure leaves zero (a disconnected cavity would stay at 0)
  for (const auto& c : m.solids.cavities) {
    const int i = test::channelIndex(m, c.name + "_pressure");
    ASSERT_GE(i, 0) << c.name;
    double peak = 0;
    for (double x : r.values[static_cast<size_t>(i)]) peak = std::max(peak, std::abs(x));
    EXPECT_GT(peak, 1e4) << c.name;
  }
}

TEST(FeDiscs, AnnulusFibresFollowTheWallElementByElement) {
  // the builder gives one pair of material axes per annulus element; the compiled block keeps
  // them (not the first pair for all): the circumferential axis turns around the disc
  const Spec spec = io::readScenario(test::sourceDir() + "/scenarios/rear-stemper-1.8.toml",
                                     {"head_neck.discs=\"fe\""});
  const Model m = compile(spec);
  int checked = 0;
  for (size_t i = 0; i < spec.solids.size(); ++i) {
    const auto& s = spec.solids[i];
    if (s.name.find("annulus") == std::string::npos) continue;
    const auto& b = m.solids.blocks[i];
    ASSERT_EQ(s.axes.size(), s.mesh.numElements()) << s.name;
    ASSERT_EQ(b.axes.size(), s.axes.size()) << s.name;
    double min_dot = 1.0;
    for (size_t e = 0; e < b.axes.size(); ++e) {
      EXPECT_NEAR((b.axes[e].axis1 - s.axes[e].axis1).norm(), 0.0, 1e-12)
          << s.name << " element " << e;
      min_dot = std::min(min_dot, b.axes[e].axis1.dot(b.axes[0].axis1));
    }
    EXPECT_LT(min_dot, -0.9) << s.name
                             << ": some element's circumferential axis points the other way round";
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

// The FE-disc neck on two threads (simulation.threads: the solid blocks in groups that share no
// node, a group per task) gives bitwise the channels of one thread: 5 ms of the settling and the
// first 5 ms of the Stemper pulse.
TEST(FeDiscs, TwoThreadsGiveBitwiseTheChannelsOfOne) {
  const std::string file = test::sourceDir() + "/scenarios/rear-stemper-1.8.toml";
  const std::vector<std::string> sets = {"head_neck.discs=\"fe\"", "simulation.start_time=-0.005",
                                         "simulation.end_time=0.005",
                                         "simulation.settle_tolerance=0"};
  auto with = [&](const char* threads) {
    std::vector<std::string> v = sets;
    v.emplace_back(threads);
    return compile(io::readScenario(file, v));
  };
  const Model one = with("simulation.threads=1"), two = with("simulation.threads=2");
  State s2 = makeState(two);
  ASSERT_TRUE(s2.solids.pool);
  EXPECT_GT(s2.solids.block_groups.size(), 1u);
  const RunResult a = run(one), b = run(two);
  ASSERT_TRUE(a.completed) << a.failure;
  ASSERT_TRUE(b.completed) << b.failure;
  ASSERT_EQ(a.values.size(), b.values.size());
  ASSERT_EQ(a.time.size(), b.time.size());
  for (size_t c = 0; c < a.values.size(); ++c)
    for (size_t k = 0; k < a.time.size(); ++k)
      ASSERT_EQ(a.values[c][k], b.values[c][k]) << one.channels[c].name << " at t = " << a.time[k];
  EXPECT_EQ(a.energy.error(), b.energy.error());
}
