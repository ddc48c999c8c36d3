// Issue 16, item 2: the speed work (a larger stable step, the converged settling, the new data
// layout) must not change the results beyond tolerance. The main job as it runs now against the
// same job run by the binary before that work (tests/validation/data/main_job_pre_speedup.json):
// every ISO/TS 18571 score within 0.01, every rated channel's peak within 2 %, and the energy
// balance error of the same order (within 10 times).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run/outputs.hpp"
#include "support/scenario.hpp"

using namespace necksim;

TEST(SpeedTolerances, MainJobScoresPeaksAndEnergyAsBeforeTheSpeedWork) {
  std::ifstream in(test::dataDir() + "/validation/data/main_job_pre_speedup.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json ref = nlohmann::json::parse(in);
  const Model m =
      compile(io::readScenario(test::sourceDir() + "/" + ref["scenario"].get<std::string>()));
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  const auto ratings = rateRun(m, r);
  ASSERT_EQ(ratings.size(), 1u);
  const double score_tol = ref["score_tolerance"], peak_tol = ref["peak_relative_tolerance"];
  size_t checked = 0;
  for (const auto& row : ratings[0]["channels"]) {
    const std::string name = row["channel"];
    ASSERT_TRUE(ref["channels"].contains(name)) << name;
    const auto& e = ref["channels"][name];
    EXPECT_NEAR(row["overall"].get<double>(), e["overall"].get<double>(), score_tol) << name;
    const int c = test::channelIndex(m, name);
    ASSERT_GE(c, 0) << name;
    double peak = 0;
    for (const double v : r.values[static_cast<size_t>(c)]) peak = std::max(peak, std::abs(v));
    const double expected = e["peak_abs"];
    EXPECT_NEAR(peak, expected, peak_tol * expected) << name;
    ++checked;
  }
  EXPECT_EQ(checked, ref["channels"].size());
  EXPECT_LT(r.energy.relativeError(), 10.0 * ref["energy_relative_error"].get<double>());
}
