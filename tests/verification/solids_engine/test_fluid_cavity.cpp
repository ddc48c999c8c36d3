// Fluid cavities in the engine, against closed forms: a square piston of side a on a column of
// fluid of height h (bulk modulus K), the cap tied to a rigid body of mass M, the base fixed.
// The enclosed volume is V = a^2 h exactly (the side faces stay planar rectangles), so
//  * small oscillations have w^2 = K a^4 / (V0 M) (pressure mode of stiffness K a^4 / V0), and the
//    cavity's stable step is 2 / w;
//  * a large one conserves (1/2) M v0^2 = W(V_min), which fixes the peak pressure K ln(V0/V_min);
//  * with a fluid density the piston carries exactly half of the fluid's mass (its four nodes
//    hold the top face and half of each side face: (a^2 + 2 a h) / (2 a^2 + 4 a h) = 1/2).
// Values are test inputs chosen for the mechanics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "solids/fluid_cavity.hpp"
#include "verification/solids_engine/engine_util.hpp"

namespace necksim::test {
namespace {

constexpr double kA = 0.02, kH = 0.01, kK = 1.0e6, kM = 1.0;

std::string piston(double v0, double end_time, double density = 0.0,
                   const std::string& extra = "") {
  std::string t = fmt::format(R"(format_version = 1
[simulation]
end_time = {}
dt = 1e-5
output_interval = 1e-5
[output]
report = false
iso_mme = false
opensim = false
vtk = false
[[body]]
name = "piston"
mass = {}
inertia = [1e-4, 1e-4, 1e-4]
position = [0.0, 0.0, {}]
velocity = [0.0, 0.0, {}]
)",
                              end_time, kM, kH, v0);
  const double s = 0.5 * kA;
  const double xy[4][2] = {{-s, -s}, {s, -s}, {s, s}, {-s, s}};
  for (int i = 0; i < 4; ++i) {
    t += fmt::format("[[node]]\nname = \"b{}\"\nposition = [{}, {}, 0.0]\nfixed = true\n", i,
                     xy[i][0], xy[i][1]);
    t += fmt::format("[[node]]\nname = \"t{}\"\nposition = [{}, {}, {}]\nbody = \"piston\"\n", i,
                     xy[i][0], xy[i][1], kH);
  }
  t += fmt::format(R"([[fluid_cavity]]
name = "column"
bulk_modulus = {}
density = {}
faces = [["b0", "b3", "b2", "b1"], ["t0", "t1", "t2", "t3"], ["b0", "b1", "t1", "t0"],
         ["b1", "b2", "t2", "t1"], ["b2", "b3", "t3", "t2"], ["b3", "b0", "t0", "t3"]]
[[channel]]
name = "p"
kind = "fluid_cavity"
cavity = "column"
quantity = "pressure"
[[channel]]
name = "v"
kind = "fluid_cavity"
cavity = "column"
quantity = "volume"
[[channel]]
name = "z"
kind = "displacement"
point = "piston"
component = "z"
)",
                   kK, density);
  return t + extra;
}

TEST(FluidCavityEngine, PistonOscillatesAtTheClosedFormFrequency) {
  const double V0 = kA * kA * kH, w = std::sqrt(kK * std::pow(kA, 4) / (V0 * kM));
  const double v0 = -0.01;  // amplitude v0 / w = 0.5 % of h
  const Model m = modelFromToml(piston(v0, 0.1));
  ASSERT_EQ(m.solids.cavities.size(), 1u);
  EXPECT_NEAR(m.solids.cavities[0].V0, V0, 1e-15 * V0);
  EXPECT_NEAR(m.solids.cavities[0].dt0, 2.0 / w, 1e-9 * 2.0 / w);
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  const auto& z = channel(m, r, "z");
  const auto& V = channel(m, r, "v");
  const auto& p = channel(m, r, "p");
  // the volume is exactly a^2 h(t); the pressure follows the law
  for (size_t i = 0; i < z.size(); i += 97) {
    EXPECT_NEAR(V[i], kA * kA * (kH + z[i]), 1e-12 * V0);
    EXPECT_NEAR(p[i], solids::fluidPressure(kK, V0, V[i]), 1e-9 * kK * std::abs(v0) / (w * kH));
  }
  // period from the upward zero crossings of z (linear interpolation)
  std::vector<double> up;
  for (size_t i = 1; i < z.size(); ++i)
    if (z[i - 1] < 0 && z[i] >= 0)
      up.push_back(r.time[i - 1] + (r.time[i] - r.time[i - 1]) * (-z[i - 1]) / (z[i] - z[i - 1]));
  ASSERT_GE(up.size(), 2u);
  const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  EXPECT_NEAR(period, 2 * std::numbers::pi / w, 2e-3 * 2 * std::numbers::pi / w);
  const double amp = *std::max_element(z.begin(), z.end());
  EXPECT_NEAR(amp, std::abs(v0) / w, 0.01 * std::abs(v0) / w);
}

TEST(FluidCavityEngine, LargeCompressionConservesEnergyAndReachesThePeakPressure) {
  const double V0 = kA * kA * kH, v0 = -1.0;
  const Model m = modelFromToml(piston(v0, 0.05));
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  // V_min from (1/2) M v0^2 = W(V_min), by bisection on (0, V0)
  const double ke = 0.5 * kM * v0 * v0;
  double lo = 1e-6 * V0, hi = V0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (solids::fluidEnergy(kK, V0, mid) > ke ? lo : hi) = mid;
  }
  const double p_peak = solids::fluidPressure(kK, V0, 0.5 * (lo + hi));
  const auto& p = channel(m, r, "p");
  EXPECT_NEAR(*std::max_element(p.begin(), p.end()), p_peak, 2e-3 * p_peak);
  EXPECT_GT(0.5 * (lo + hi), 0.3 * V0);  // a large (nonlinear) compression, not a small one
  EXPECT_LT(0.5 * (lo + hi), 0.7 * V0);
  EXPECT_LT(r.energy.max_relative_error, 1e-4);
}

TEST(FluidCavityEngine, PistonCarriesHalfTheFluidMass) {
  const double rho = 1000.0, V0 = kA * kA * kH;
  const Model m = modelFromToml(piston(0.0, 0.01, rho));
  ASSERT_EQ(m.bodies.size(), 1u);
  EXPECT_NEAR(m.bodies.mass[0], kM + 0.5 * rho * V0, 1e-12);
  EXPECT_NEAR(m.solids.cavities[0].fluid_mass, rho * V0, 1e-15);
}

// A cavity is only a cavity if its surface is closed and points out: the reader and the
// compiler say where and what is wrong.
std::string withFaces(const std::string& faces) {
  std::string t = piston(0.0, 0.01);
  const auto a = t.find("faces = "), b = t.find("[[channel]]");
  return t.substr(0, a) + faces + "\n" + t.substr(b);
}

TEST(FluidCavityEngine, BadSurfacesAreInputErrors) {
  struct Case {
    const char* what;
    std::string faces;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {"open (the side b3-b0 missing)",
       R"(faces = [["b0", "b3", "b2", "b1"], ["t0", "t1", "t2", "t3"], ["b0", "b1", "t1", "t0"],
         ["b1", "b2", "t2", "t1"], ["b2", "b3", "t3", "t2"]])",
       {"test.toml:", "fluid cavity 'column'", "the surface is not closed"}},
      {"one face reversed",
       R"(faces = [["b0", "b3", "b2", "b1"], ["t0", "t3", "t2", "t1"], ["b0", "b1", "t1", "t0"],
         ["b1", "b2", "t2", "t1"], ["b2", "b3", "t3", "t2"], ["b3", "b0", "t0", "t3"]])",
       {"not consistently oriented"}},
      {"every face inward",
       R"(faces = [["b1", "b2", "b3", "b0"], ["t3", "t2", "t1", "t0"], ["t0", "t1", "b1", "b0"],
         ["t1", "t2", "b2", "b1"], ["t2", "t3", "b3", "b2"], ["t3", "t0", "b0", "b3"]])",
       {"encloses a volume of -4e-06 m^3", "reverse every face's node order"}},
      {"an unknown node",
       R"(faces = [["b0", "b3", "b2", "bx"], ["t0", "t1", "t2", "t3"], ["b0", "b1", "t1", "t0"],
         ["b1", "b2", "t2", "t1"], ["b2", "b3", "t3", "t2"], ["b3", "b0", "t0", "t3"]])",
       {"face 1 names node 'bx', which does not exist"}},
  };
  for (const Case& c : cases) {
    const std::string e = errorOf(withFaces(c.faces));
    for (const auto& x : c.expected) EXPECT_NE(e.find(x), std::string::npos) << c.what << ": " << e;
  }
}

TEST(FluidCavityEngine, NonPositiveBulkModulusIsAnInputError) {
  std::string t = piston(0.0, 0.01);
  t.replace(t.find("bulk_modulus = "), std::string("bulk_modulus = 1000000").size(),
            "bulk_modulus = -1");
  const std::string e = errorOf(t);
  EXPECT_NE(e.find("bulk_modulus"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
}

}  // namespace
}  // namespace necksim::test
