// NIC of a run (summary.json criteria.NIC) against an independent recomputation from the raw
// channels.csv of the same run, with a filter and an integration written here from the
// definitions: SAE J211-1 CFC 60 (4-pole phaseless Butterworth: a 2-pole section run forward then
// backward), NIC = 0.2 a_rel + v_rel^2 with a_rel = a_x(T1) - a_x(head) (Bostrom 1996, UN GTR 7).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/csv_table.hpp"
#include "support/scenario.hpp"

namespace {

// One pass of the SAE J211-1 (Appendix C) 2-pole Butterworth section, CFC class `cfc`, sample
// interval T; the series is extended at both ends by its point reflection about the end value
// (x_{-k} = 2 x_0 - x_k), over 10 ms, so that the start-up transient stays outside the data.
std::vector<double> j211Pass(const std::vector<double>& x, double T, double cfc) {
  const double wd = 2.0 * M_PI * cfc * 2.0775, wa = std::sin(wd * T / 2) / std::cos(wd * T / 2);
  const double den = 1.0 + std::sqrt(2.0) * wa + wa * wa;
  const double a0 = wa * wa / den, a1 = 2 * a0, a2 = a0;
  const double b1 = -2.0 * (wa * wa - 1.0) / den, b2 = (-1.0 + std::sqrt(2.0) * wa - wa * wa) / den;
  const size_t pad = std::min(x.size() - 1, static_cast<size_t>(std::lround(0.010 / T)));
  std::vector<double> e;
  for (size_t k = pad; k >= 1; --k) e.push_back(2 * x.front() - x[k]);
  e.insert(e.end(), x.begin(), x.end());
  for (size_t k = 1; k <= pad; ++k) e.push_back(2 * x.back() - x[x.size() - 1 - k]);
  std::vector<double> y(e.size(), e.front());
  for (size_t i = 2; i < e.size(); ++i)
    y[i] = a0 * e[i] + a1 * e[i - 1] + a2 * e[i - 2] + b1 * y[i - 1] + b2 * y[i - 2];
  return {y.begin() + static_cast<std::ptrdiff_t>(pad),
          y.begin() + static_cast<std::ptrdiff_t>(pad + x.size())};
}

std::vector<double> cfc(const std::vector<double>& x, double T, double cls) {
  auto y = j211Pass(x, T, cls);
  std::reverse(y.begin(), y.end());
  y = j211Pass(y, T, cls);
  std::reverse(y.begin(), y.end());
  return y;
}

}  // namespace

TEST(NicRecomputation, StemperRunNicMatchesAnIndependentComputationFromChannelsCsv) {
  const auto out = std::filesystem::temp_directory_path() / "necksim_nic_recomputation";
  std::filesystem::remove_all(out);
  const std::string cmd = fmt::format(
      "'{}' run '{}/scenarios/rear-stemper-1.8.toml' --out '{}' --quiet --set output.report=false "
      "--set output.vtk=false "
      "--set output.iso_mme=false --set output.opensim=false > /dev/null",
      NECKSIM_BINARY, necksim::test::sourceDir(), out.string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  nlohmann::json summary;
  std::ifstream(out / "summary.json") >> summary;
  const double nic = summary["criteria"]["NIC"]["value"].get<double>();
  const double nic_time = summary["criteria"]["NIC"]["time"].get<double>();

  const auto t = necksim::io::CsvTable::read((out / "channels.csv").string());
  auto col = [&](const char* name) {
    std::vector<double> v;
    for (size_t r = 1; r < t.rows(); ++r) v.push_back(t.number(r, name));  // row 0: units
    return v;
  };
  const auto time = col("time");
  const double T = time[1] - time[0];
  const auto head = cfc(col("head_ax"), T, 60.0), t1 = cfc(col("t1_ax"), T, 60.0);
  double v = 0, best = -1e300, best_t = 0;
  for (size_t k = 0; k < time.size(); ++k) {
    const double a = t1[k] - head[k];
    if (k > 0) v += 0.5 * ((t1[k - 1] - head[k - 1]) + a) * T;  // trapezoidal rule from t = 0
    const double n = 0.2 * a + v * v;
    if (time[k] >= 0 && n > best) {
      best = n;
      best_t = time[k];
    }
  }
  ASSERT_GT(best, 1.0);  // a real, non-trivial NIC
  EXPECT_NEAR(nic, best, 0.01 * best) << "project " << nic << " m^2/s^2 at " << nic_time
                                      << " s, recomputed " << best << " at " << best_t;
  EXPECT_NEAR(nic_time, best_t, 2e-3);
}
