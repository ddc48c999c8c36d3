// The stable step of the discrete elements: the assembled bound is the exact highest frequency of
// a linear model (the per-end sums are 2-4x below it for chains), damping lowers it by the closed
// form of a damped mode, and a rate-dependent ligament, whose damping grows with its force, makes
// the run lower the step: at the compiled step its force chatters.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Eigenvalues>

#include "dynamics/timestep.hpp"
#include "run/runner.hpp"
#include "support/scenario.hpp"

using namespace necksim;

namespace {

// a wall - node a - node b chain of two springs
const char* kChain = R"(
format_version = 1
[simulation]
end_time = 0.01
output_interval = 1e-3
[[node]]
name = "a"
mass = 0.01
position = [0.0, 0.0, 0.0]
[[node]]
name = "b"
mass = 0.02
position = [0.01, 0.0, 0.0]
[[site]]
name = "wall"
body = "ground"
position = [-0.01, 0.0, 0.0]
[[spring]]
name = "stiff"
a = "wall"
b = "a"
stiffness = 1.0e6
damping = {c}
[[spring]]
name = "link"
a = "a"
b = "b"
stiffness = 5.0e5
)";

std::string chain(double c) {
  std::string s = kChain;
  s.replace(s.find("{c}"), 3, fmt::format("{}", c));
  return s;
}

// A node held by a ligament to the wall and pulled by a 100 N load: the ligament's rate factor
// rises with slope 100 s/m, so the ligament is a damper of F_c x 100 s/m on 10 g, which grows as
// the ligament creeps toward 100 N (at 30 N: decay rate 3e5 1/s). (The factor does not saturate in
// the range the run reaches: a saturating one bounds the force, and the instability stays a bounded
// chatter instead of a blow-up.)
const char* kRateLigament = R"(
format_version = 1
[simulation]
end_time = 0.05
output_interval = 1e-3
[[curve]]
name = "lig_force"
points = [[0.0, 0.0], [0.1, 1000.0]]
[[curve]]
name = "rate_factor"
points = [[-1.0, 1.0], [0.0, 1.0], [100.0, 10001.0]]
[[curve]]
name = "pull"
points = [[0.0, 100.0], [1.0, 100.0]]
[[node]]
name = "n"
mass = 0.01
position = [0.0, 0.0, 0.0]
[[site]]
name = "wall"
body = "ground"
position = [-0.05, 0.0, 0.0]
[[ligament]]
name = "lig"
a = "wall"
b = "n"
curve = "lig_force"
rate = "multiplier"
rate_multiplier = "rate_factor"
[[load]]
name = "pull"
target = "n"
x = { curve = "pull" }
[[channel]]
name = "F"
kind = "element"
element = "lig"
quantity = "force"
)";

// largest |F - 100 N| of the ligament force channel over the last 20 ms of the run
double lateDeviation(const Model& m, const RunResult& r) {
  size_t c = 0;
  while (m.channels[c].name != "F") ++c;
  double dev = 0;
  for (size_t k = 0; k < r.time.size(); ++k)
    if (r.time[k] >= 0.03) dev = std::max(dev, std::abs(r.values[c][k] - 100.0));
  return dev;
}

}  // namespace

TEST(StableStep, AssembledBoundIsTheExactHighestFrequencyOfALinearChain) {
  const Model m = test::modelFromToml(chain(0.0));
  const double k1 = 1e6, k2 = 5e5, m1 = 0.01, m2 = 0.02;
  // M^-1/2 K M^-1/2 of the two axial DOFs (the transverse ones carry no stiffness)
  Eigen::Matrix2d A;
  A << (k1 + k2) / m1, -k2 / std::sqrt(m1 * m2), -k2 / std::sqrt(m1 * m2), k2 / m2;
  const double lam = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(A).eigenvalues()(1);
  EXPECT_NEAR(m.dt.stable, 2.0 / std::sqrt(lam), 1e-9 * m.dt.stable);
  EXPECT_NE(m.dt.mode.find("stiffest mode"), std::string::npos) << m.dt.mode;
  ASSERT_FALSE(m.dt.mode_shares.empty());
  double total = 0;
  for (const auto& [f, name] : m.dt.mode_shares) total += f;
  EXPECT_NEAR(total, 1.0, 1e-9);  // the shares of one mode's eigenvalue add up
}

TEST(StableStep, DampingLowersTheStepByTheDampedModeFormula) {
  // the damper sits on the wall spring: its only mode is node a's, decay rate c / m_a
  const double c = 300.0;  // N s/m
  const Model m = test::modelFromToml(chain(c));
  const Model m0 = test::modelFromToml(chain(0.0));
  const double w = 2.0 / m0.dt.stable;  // omega_max of the undamped chain
  const double mu = c / 0.01;
  const double xi = mu / (2.0 * w);
  EXPECT_NEAR(m.dt.stable, 2.0 / w * (std::sqrt(1.0 + xi * xi) - xi), 1e-9 * m.dt.stable);
  EXPECT_NEAR(dampedStableStep(0.0, mu), 2.0 / mu, 1e-15);
  EXPECT_TRUE(std::isinf(dampedStableStep(0.0, 0.0)));
}

TEST(StableStep, RateDependentLigamentLowersTheStepAndChattersWithoutIt) {
  const Model m = test::modelFromToml(kRateLigament);
  ASSERT_EQ(m.dt.rate_links.size(), 1u);
  EXPECT_NEAR(m.dt.rate_links[0].damping_per_newton, 100.0, 1e-9);  // the factor's slope, s/m
  // compiled from the stiffness bound alone: the curve's slope times the factor's largest value
  EXPECT_NEAR(m.dt.stable, 2.0 / std::sqrt(1e4 * 10001.0 / 0.01), 1e-9 * m.dt.stable);
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  EXPECT_GT(r.dt_reductions, 0);
  // the ligament creeps (F_c grows as sqrt(t), to ~30 N at 50 ms: a damper of ~3e3 N s/m, decay
  // rate 3e5 1/s): the step comes down to a few microseconds
  EXPECT_LT(r.dt_min, 0.5 * m.dt.chosen);
  EXPECT_NE(r.dt_min_controlling.find("ligament 'lig'"), std::string::npos) << r.dt_min_controlling;
  EXPECT_LT(r.energy.relativeError(), 1e-2);
  EXPECT_LT(lateDeviation(m, r), 1.0);  // at rest on the load
  // the same model held at the compiled step (simulation.dt): once the force is up, the damper
  // runs above its explicit limit and the force chatters (bounded: the factor is 1 for shortening)
  const Model fixed =
      test::modelFromToml(kRateLigament, {fmt::format("simulation.dt={:.17g}", m.dt.chosen)});
  const RunResult bad = run(fixed);
  EXPECT_GT(lateDeviation(fixed, bad), 50.0);
}
