// A converged settling that ends early (simulation.settle_tolerance, run/settling.hpp) gives the
// same event as one that settles to t = 0: on the main job every rated channel's peak within
// 0.1 % and every ISO/TS 18571 score within 0.001, with far fewer steps. The jump is refused where
// it would change the physics: an input that still changes before settle_end.
#include <gtest/gtest.h>

#include <cmath>

#include "run/outputs.hpp"
#include "support/scenario.hpp"

using namespace necksim;

namespace {

Model stemper(const std::vector<std::string>& overrides) {
  return compile(
      io::readScenario(test::sourceDir() + "/scenarios/rear-stemper-1.8.toml", overrides));
}

double peakAbs(const std::vector<double>& v) {
  double p = 0;
  for (const double x : v) p = std::max(p, std::abs(x));
  return p;
}

// the early and the full settling of the main job with `extra` overrides give the same event
void expectSameEvent(const std::vector<std::string>& extra) {
  std::vector<std::string> full_sets = extra;
  full_sets.emplace_back("simulation.settle_tolerance=0");
  const Model early = stemper(extra);
  ASSERT_GT(early.sim.settle_tolerance, 0.0) << "the main job settles with a tolerance";
  const Model full = stemper(full_sets);
  const RunResult a = run(early), b = run(full);
  ASSERT_TRUE(a.completed) << a.failure;
  ASSERT_TRUE(b.completed) << b.failure;
  ASSERT_FALSE(std::isnan(a.settling.converged_time));
  EXPECT_LT(a.settling.converged_time, -0.1);  // at least a fifth of the settling skipped
  EXPECT_TRUE(std::isnan(b.settling.converged_time));
  EXPECT_LT(a.steps, b.steps);
  ASSERT_EQ(a.time.size(), b.time.size());
  const auto ra = rateRun(early, a), rb = rateRun(full, b);
  ASSERT_EQ(ra[0]["channels"].size(), rb[0]["channels"].size());
  for (size_t k = 0; k < ra[0]["channels"].size(); ++k) {
    const auto& x = ra[0]["channels"][k];
    const auto& y = rb[0]["channels"][k];
    EXPECT_NEAR(x["overall"].get<double>(), y["overall"].get<double>(), 1e-3) << x["channel"];
    const int c = test::channelIndex(early, x["channel"].get<std::string>());
    ASSERT_GE(c, 0);
    const double pa = peakAbs(a.values[static_cast<size_t>(c)]);
    const double pb = peakAbs(b.values[static_cast<size_t>(c)]);
    EXPECT_NEAR(pa, pb, 1e-3 * pb) << x["channel"];
  }
  EXPECT_LT(a.energy.relativeError(), 0.01);
}

}  // namespace

TEST(SettlingEarlyEnd, MainJobEventUnchangedWithFewerSteps) {
  expectSameEvent({});
}

// A case of the activation study: balanced co-contraction, the head held with its vertical free
// during the settling (a drive with a free DOF: that DOF is dynamics, in the kinetic energy).
TEST(SettlingEarlyEnd, ActivationStudyCaseWithTheHeadFreeVertically) {
  expectSameEvent({"head_neck.activation=\"study_0.5\"",
                   "head_neck.postural_activation=\"balance\"", "head_neck.postural_tone=true",
                   "motion.head_hold.z=\"free\""});
}

TEST(SettlingEarlyEnd, RefusedWhileAnInputStillChanges) {
  // the head released at -0.05 s instead of 0: its hold changes the model before settle_end, so
  // the settling may end early only after the release, and the run reports when it did
  const Model m = stemper({"motion.head_hold.until=-0.05"});
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  // (the head then settles on the neck again, which may not converge before 0)
  if (!std::isnan(r.settling.converged_time)) {
    EXPECT_GE(r.settling.converged_time, -0.05);
  }
  // outputs in the settling: blocked, and said so
  const Model written = stemper({"simulation.output_start=-0.5"});
  const RunResult w = run(written);
  ASSERT_TRUE(w.completed) << w.failure;
  EXPECT_TRUE(std::isnan(w.settling.converged_time));
  EXPECT_NE(w.settling.early_end_blocker.find("output_start"), std::string::npos)
      << w.settling.early_end_blocker;
}
