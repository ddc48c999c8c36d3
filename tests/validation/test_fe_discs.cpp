// Validation of the FE (hexahedral) intervertebral discs, [head_neck] discs = "fe"
// (src/human/fe_discs.hpp, docs/model/fe-discs.md): the model with FE discs is built and checked
// (solids, ties, mass), and the segmental flexion-extension study with FE discs
// (scenarios/segments-fe-discs.toml) is compared with Panjabi et al. 2001 at +/-1 N m by the
// rule of tests/validation/test_head_neck_model.cpp (rotation within 30 % of the mean).
// CI cost: one level (C4-C5) with a 0.05 s ramp (~30 s on this machine); the five levels
// C2-C3 ... C6-C7 with the scenario's 0.1 s ramp are in docs/model/fe-discs.md (a few minutes).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/scenario_reader.hpp"
#include "model/compile.hpp"
#include "run/segment_study.hpp"
#include "solids/hex8.hpp"
#include "support/scenario.hpp"

using namespace necksim;

namespace {
// A copy of data/human/head_neck with cervical_annulus = 1 in discs/fe_disc_model.csv.
std::string cervicalDataDir() {
  namespace fs = std::filesystem;
  const fs::path src = fs::path(test::sourceDir()) / "data" / "human" / "head_neck";
  const fs::path dst = fs::temp_directory_path() / "necksim_head_neck_cervical_annulus";
  fs::remove_all(dst);
  fs::copy(src, dst, fs::copy_options::recursive);
  const fs::path csv = dst / "discs" / "fe_disc_model.csv";
  std::ifstream in(csv);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string key = "\ncervical_annulus,0,";
  const auto at = s.find(key);
  if (at == std::string::npos) throw std::runtime_error("no cervical_annulus,0 in " + csv.string());
  s.replace(at, key.size(), "\ncervical_annulus,1,");
  std::ofstream(csv) << s;
  return dst.string();
}
}  // namespace

TEST(FeDiscs, ModelWithFeDiscsHasSixTiedDiscsOfTissueMass) {
  const Spec lumped = io::readScenario(test::sourceDir() + "/scenarios/rear-stemper-1.8.toml", {});
  const Spec fe = io::readScenario(test::sourceDir() + "/scenarios/rear-stemper-1.8.toml",
                                   {"head_neck.discs=\"fe\""});
  EXPECT_TRUE(lumped.solids.empty());
  // per level C2-C3 ... C7-T1: the nucleus and the annulus, both faces of each tied
  EXPECT_EQ(fe.solids.size(), 6u * 2u);
  EXPECT_EQ(fe.ties.size(), 6u * 2u * 2u);
  // with the cervical annulus regions (Mercer & Bogduk 1999): nucleus, oblique crescent,
  // posterior vertical fibres, posterolateral matrix
  const Spec cervical = io::readScenario(
      test::sourceDir() + "/scenarios/rear-stemper-1.8.toml",
      {"head_neck.discs=\"fe\"", "head_neck.data_dir=\"" + cervicalDataDir() + "\""});
  EXPECT_EQ(cervical.solids.size(), 6u * 4u);
  // bonded: the annulus parts share the nucleus's nodes (one mesh per disc, two materials)
  for (size_t i = 0; i < fe.solids.size(); ++i) {
    const bool nucleus = fe.solids[i].name.find("_nucleus") != std::string::npos;
    EXPECT_EQ(fe.solids[i].nodes_of.empty(), nucleus) << fe.solids[i].name;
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
  // six cervical discs of ~4.5 cm^2 cross-section and 1.6-4.7 mm height along their axis in this
  // posture: 0.7-2.1 cm^3 each
  EXPECT_GT(volume, 6 * 0.7e-6);
  EXPECT_LT(volume, 6 * 2.1e-6);
  const Model m = compile(fe);
  const Model ml = compile(lumped);
  double total = 0, total_l = 0;
  for (double b : m.bodies.mass) total += b;
  for (double b : ml.bodies.mass) total_l += b;
  // the tied endplate nodes' mass joins the bodies: the bodies gain part of the discs' mass (and
  // of the mass added by mass scaling), never more than the discs' mass plus 2 g per disc
  EXPECT_GT(total - total_l, 0.2 * mass);
  EXPECT_LT(total - total_l, mass + 6 * 0.002);
}

TEST(FeDiscs, SegmentFlexionExtensionAgainstPanjabi) {
  nlohmann::json summary;
  const auto out = std::filesystem::temp_directory_path() / "necksim_segments_fe";
  const auto pts = study::runSegmentStudy(
      test::sourceDir() + "/scenarios/segments-fe-discs.toml",
      {"segment_study.levels=[\"C4-C5\"]", "segment_study.ramp_time=0.05"}, out, summary, false);
  ASSERT_TRUE(std::filesystem::exists(out / "segments.csv"));
  ASSERT_FALSE(summary.contains("failures")) << summary["failures"].dump();
  int checked = 0;
  for (const auto& row : summary["panjabi2001_at_1Nm"]) {
    ++checked;
    // within 30 % of Panjabi's mean in flexion and extension (docs/model/fe-discs.md: measured
    // 0.76 and 0.99 with this ramp)
    EXPECT_TRUE(row["within_30_percent"].get<bool>())
        << row["moment_Nm"] << " N m: model " << row["model_deg"] << " deg vs Panjabi "
        << row["panjabi_deg"] << " deg";
  }
  EXPECT_EQ(checked, 2);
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
