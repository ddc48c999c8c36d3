// Validation against the NBDL 15 g frontal volunteers (scenarios/frontal-nbdl-15g.toml; the data:
// docs/validation/nbdl15g-data.md): the controlled living model against the volunteers' corridors,
// each verdict recomputed from the corridor files, and the regression reference of the run
// (tests/validation/data/nbdl_reference.json; tools/regression/update_nbdl_reference.sh).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <variant>

#include <nlohmann/json.hpp>

#include "human/head_neck.hpp"
#include "post/corridor.hpp"
#include "run/outputs.hpp"
#include "support/scenario.hpp"

using namespace necksim;

namespace {

struct Peak {
  double value = 0, time = 0;
};
Peak minimum(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1) {
  Peak p{1e300, 0};
  for (size_t k = 0; k < v.size(); ++k)
    if (t[k] >= t0 && t[k] <= t1 && v[k] < p.value) p = {v[k], t[k]};
  return p;
}

}  // namespace

TEST(FrontalNbdl, ControlledNeckAgainstTheVolunteers) {
  const Model m = compile(io::readScenario(test::sourceDir() + "/scenarios/frontal-nbdl-15g.toml"));
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  EXPECT_LT(r.energy.relativeError(), 0.01);
  // the running figure peaks in the settling, while the energies are still small (1.4 % at the
  // step the assembled bound allows, 0.7 % at the per-end sums' step): the same order
  EXPECT_LT(r.energy.max_relative_error, 0.02);
  const auto ch = channelMap(m, r);
  const auto set =
      post::loadCorridorSet(test::sourceDir() + "/data/corridors/nbdl15g-frontal/corridors.toml");
  // ISO/TS 18571 against the corridors' mid curves: every rated channel, and the mean at the
  // issue's target for this case (0.65; ISO/TS 18571 grades 0.58-0.80 "fair")
  const auto ratings = rateRun(m, r);
  ASSERT_EQ(ratings.size(), 1u);
  EXPECT_EQ(ratings[0]["channels"].size(), set.size());
  EXPECT_GE(ratings[0]["mean_overall"].get<double>(), 0.65);
  // the head's peak flexion: within the band of the volunteers' corridor at its extreme
  const auto& rot = post::findCorridor(set, "head_rot");
  double lowest_lower = 0, lowest_mid = 0;
  for (size_t k = 0; k < rot.bounds.t.size(); ++k) {
    lowest_lower = std::min(lowest_lower, rot.bounds.lower[k]);
    lowest_mid = std::min(lowest_mid, rot.bounds.mid[k]);
  }
  const Peak head = minimum(r.time, ch.at("head_rot"), 0.05, 0.2);
  const double band = lowest_mid - lowest_lower;  // one SD of the runs at the peak
  EXPECT_NEAR(head.value, lowest_mid, 2.0 * band) << "model peak flexion " << head.value << " deg";
  // the head's z acceleration (head frame): its largest magnitude within twice that of the
  // volunteers' mean (the corridor's mid curve), the bound for a neck that reaches its end
  // range without an end-stop blow
  const auto& az = post::findCorridor(set, "head_az");
  double az_vol = 0, az_model = 0;
  for (double v : az.bounds.mid) az_vol = std::max(az_vol, std::abs(v));
  for (size_t k = 0; k < r.time.size(); ++k)
    if (r.time[k] >= 0.05 && r.time[k] <= 0.2)
      az_model = std::max(az_model, std::abs(ch.at("head_az")[k]));
  std::printf("head_az peak magnitude: model %.1f m/s^2, volunteers' mean %.1f m/s^2\n", az_model,
              az_vol);
  EXPECT_LT(az_model, 2.0 * az_vol);
  // the chin meets the chest at the end of the flexion, not before the head has flexed
  double first_contact = NAN;
  for (size_t k = 0; k < r.time.size(); ++k)
    if (ch.at("chin_chest_force")[k] > 1.0) {
      first_contact = r.time[k];
      break;
    }
  ASSERT_TRUE(std::isfinite(first_contact)) << "no chin-chest contact";
  double rot_at_contact = 0;
  for (size_t k = 0; k < r.time.size(); ++k)
    if (r.time[k] <= first_contact) rot_at_contact = ch.at("head_t1_angle")[k];
  EXPECT_LT(rot_at_contact, -40.0)
      << "contact at a head-T1 flexion of " << rot_at_contact << " deg";
  // the controller answers the flexion with extension demand (after the neural delay)
  double ext = 0;
  for (size_t k = 0; k < r.time.size(); ++k)
    ext = std::max(ext, ch.at("head_control_demand_extension")[k]);
  EXPECT_GT(ext, 0.5);
  // regression reference of the rated channels' peaks and the mean score
  std::ifstream in(test::dataDir() + "/validation/data/nbdl_reference.json");
  ASSERT_TRUE(in.good());
  nlohmann::json ref;
  in >> ref;
  ASSERT_GE(ref["peaks"].size(), 6u);
  int checked = 0;
  for (const auto& [name, e] : ref["peaks"].items()) {
    const auto& v = ch.at(name);
    double peak = 0, t_peak = 0;
    for (size_t k = 0; k < v.size(); ++k)
      if (std::abs(v[k]) > std::abs(peak)) {
        peak = v[k];
        t_peak = r.time[k];
      }
    EXPECT_NEAR(peak, e["value"].get<double>(), e["tolerance"].get<double>()) << name;
    EXPECT_NEAR(t_peak, e["time"].get<double>(), e["time_tolerance"].get<double>()) << name;
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(ref["peaks"].size()));
  EXPECT_NEAR(ratings[0]["mean_overall"].get<double>(), ref["mean_overall"].get<double>(),
              ref["mean_overall_tolerance"].get<double>());
}

// The cases of a study share the static optimisation: a second build of the same posture with a
// key that does not touch it (here the end time) takes the cached solution, bitwise the same.
TEST(FrontalNbdl, StudyCasesShareThePosturalSolution) {
  const std::string file = test::sourceDir() + "/scenarios/frontal-nbdl-15g.toml";
  const Model a = compile(io::readScenario(file));
  const std::size_t before = human::posturalSolutionsReused();
  const Model b = compile(io::readScenario(file, {"simulation.end_time=0.1"}));
  EXPECT_GT(human::posturalSolutionsReused(), before);
  ASSERT_EQ(a.muscles.size(), b.muscles.size());
  size_t constant = 0;
  for (size_t i = 0; i < a.muscles.size(); ++i) {
    const auto* x = std::get_if<forces::activation::Constant>(&a.muscles.activation[i]);
    const auto* y = std::get_if<forces::activation::Constant>(&b.muscles.activation[i]);
    ASSERT_EQ(x == nullptr, y == nullptr);
    if (x) {
      EXPECT_EQ(x->level, y->level) << a.muscles.name[i];
      ++constant;
    }
  }
  EXPECT_GT(constant, 0u);
}
