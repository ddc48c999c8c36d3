// Closed-form checks of the hexahedra through the engine (scenario -> compile -> step -> sensors):
//  * patch test: a linear velocity field on a distorted 3 x 3 x 3 patch (boundary nodes driven by
//    [[motion]]s, interior nodes free) stays exactly linear and every element carries the stress
//    of the material at that F;
//  * neo-Hookean uniaxial tension to stretch 1.5 (one element, prescribed node motion) against the
//    closed-form Cauchy stress;
//  * viscoelastic (Prony) shear relaxation against the closed form of the recursive convolution.
// Material values are test inputs chosen for the mechanics, not tissue data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "solids/materials/material.hpp"
#include "support/approx.hpp"
#include "verification/solids_engine/engine_util.hpp"

namespace necksim::test {
namespace {

// ------------------------------------------------------------------------------ patch test ----
// u = B X t with B constant: F = I + B t. tr B > 0 keeps the patch in expansion (no bulk
// viscosity).
const Mat3 kB = (Mat3() << 0.10, 0.03, -0.02, 0.01, 0.06, 0.04, -0.03, 0.02, 0.08).finished();

std::string patchScenario(const std::string& formulation, const std::string& hourglass) {
  std::string t = R"(format_version = 1
[simulation]
end_time = 1.0
output_interval = 0.1
[[curve]]
name = "one"
points = [[0.0, 1.0], [10.0, 1.0]]
[[solid]]
name = "patch"
)";
  t += "formulation = \"" + formulation + "\"\n";
  if (!hourglass.empty()) t += "hourglass = \"" + hourglass + "\"\n";
  t += R"(material = { type = "elastic", density = 1000.0, E = 1.0e6, nu = 0.3 }
[solid.box]
nx = 3
ny = 3
nz = 3
size = [1.0, 1.0, 1.0]
distortion = 0.3
seed = 7
[[channel]]
name = "sxy_centre"
kind = "solid"
solid = "patch"
element = 14
quantity = "sxy"
)";
  // boundary nodes: velocity B X, prescribed; the box's boundary nodes are not distorted
  for (int k = 0; k <= 3; ++k)
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 3; ++i) {
        if (i > 0 && i < 3 && j > 0 && j < 3 && k > 0 && k < 3) continue;
        const Vec3 X(i / 3.0, j / 3.0, k / 3.0);
        const Vec3 v = kB * X;
        t += fmt::format("[[motion]]\ntarget = \"patch.{}\"\n", boxNodeId(3, 3, i, j, k));
        for (int d = 0; d < 3; ++d)
          t += fmt::format("{} = {{ velocity = \"one\", scale = {:.17g} }}\n", "xyz"[d], v(d));
      }
  return t;
}

void patchTest(const std::string& formulation, const std::string& hourglass) {
  SCOPED_TRACE(formulation + " " + hourglass);
  Model m = modelFromToml(patchScenario(formulation, hourglass));
  ASSERT_EQ(m.solids.blocks.size(), 1u);
  const SolidBlock& B = m.solids.blocks[0];
  // interior nodes start on the linear velocity field too
  std::vector<size_t> interior;
  for (int k = 1; k < 3; ++k)
    for (int j = 1; j < 3; ++j)
      for (int i = 1; i < 3; ++i)
        interior.push_back(solidNode(m, "patch", boxNodeId(3, 3, i, j, k)));
  for (size_t n : interior) {
    EXPECT_EQ(m.node_motion[n], -1);
    m.nodes.v0[n] = kB * m.nodes.x0[n];
  }
  // the interior nodes were moved off the grid: the patch is distorted
  EXPECT_GT((m.nodes.x0[interior[0]] - Vec3(1 / 3.0, 1 / 3.0, 1 / 3.0)).norm(), 0.01);
  State s = makeState(m);
  initialize(m, s);
  const RunResult r = run(m, s, {});
  ASSERT_TRUE(r.completed) << r.failure;
  EXPECT_NEAR(s.time, 1.0, 1e-9);
  const double t = s.time;
  const Mat3 F = Mat3::Identity() + kB * t;
  for (size_t n : interior) {
    const Vec3 expect = m.nodes.x0[n] + kB * m.nodes.x0[n] * t;
    EXPECT_LT((s.node_x[n] - expect).norm(), 1e-11) << m.nodes.name[n];
    EXPECT_LT((s.node_v[n] - kB * m.nodes.x0[n]).norm(), 1e-10) << m.nodes.name[n];
  }
  solids::StressPoint sp;
  solids::stressElastic(B.material, F, sp);
  const Mat3 sigma = solids::cauchyFromPK2(F, sp.S);
  double vs[6];
  solids::toVoigt(sigma, vs);
  const auto& out = s.solids.blocks[0].per_element;
  ASSERT_EQ(out.size(), 27u);
  const double scale = sigma.norm();
  for (size_t e = 0; e < out.size(); ++e)
    for (int c = 0; c < 6; ++c)
      EXPECT_NEAR_REL(out[e].cauchy[c], vs[c], 1e-9, 1e-9 * scale)
          << "element " << e + 1 << " component " << c;
  EXPECT_LT(s.solids.blocks[0].totals.hourglass_energy,
            1e-12 * s.solids.blocks[0].totals.strain_energy);
  EXPECT_LT(s.solids.blocks[0].hourglass_dissipated,
            1e-15 * s.solids.blocks[0].totals.strain_energy);
  // the channel reads the same stress at the last sample
  EXPECT_NEAR_REL(channel(m, r, "sxy_centre").back(), vs[3], 1e-9, 1e-9 * scale);
  std::printf("patch test (%s %s): %ld steps, sxy = %.9g Pa (material %.9g Pa)\n",
              formulation.c_str(), hourglass.c_str(), static_cast<long>(r.steps),
              channel(m, r, "sxy_centre").back(), vs[3]);
}

TEST(SolidsEnginePatch, LinearFieldOnDistortedMeshOnePointStiffness) {
  patchTest("one_point", "stiffness");
}
TEST(SolidsEnginePatch, LinearFieldOnDistortedMeshOnePointViscous) {
  patchTest("one_point", "viscous");
}
TEST(SolidsEnginePatch, LinearFieldOnDistortedMeshSelectiveReduced) {
  patchTest("selective_reduced", "");
}

// -------------------------------------------------------------------- neo-Hookean uniaxial ----
// Closed form (decoupled neo-Hookean, W = mu/2 (I1bar - 3) + kappa/2 (J - 1)^2) for
// F = diag(l, lt, lt), J = l lt^2: sigma_1 = (2 mu/3) J^(-5/3) (l^2 - lt^2) + kappa (J - 1),
// sigma_2 = -(mu/3) J^(-5/3) (l^2 - lt^2) + kappa (J - 1); lt from sigma_2 = 0 by bisection.
constexpr double kMu = 1.0e5, kKappa = 1.0e6;

double sigma2(double l, double lt) {
  const double J = l * lt * lt;
  return -(kMu / 3.0) * std::pow(J, -5.0 / 3.0) * (l * l - lt * lt) + kKappa * (J - 1.0);
}
double sigma1(double l, double lt) {
  const double J = l * lt * lt;
  return (2.0 * kMu / 3.0) * std::pow(J, -5.0 / 3.0) * (l * l - lt * lt) + kKappa * (J - 1.0);
}
double lateralStretch(double l) {
  double lo = 0.5, hi = 1.0;  // sigma2(lo) < 0 < sigma2(hi) for l > 1
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (sigma2(l, mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// TOML point arrays of the axial ("ux") and lateral ("ut") displacement curves of a unit cube
// stretched to l(k) at t = 0.1 k s, k = 0 ... 10, its lateral stretch given by `lateral`.
std::pair<std::string, std::string> stretchCurves(const std::function<double(int)>& l,
                                                  const std::function<double(double)>& lateral) {
  std::string ux = "[", ut = "[";
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.1 * k;
    ux += fmt::format("{}[{}, {:.17g}]", k ? ", " : "", t, l(k) - 1.0);
    ut += fmt::format("{}[{}, {:.17g}]", k ? ", " : "", t, lateral(l(k)) - 1.0);
  }
  return {ux + "]", ut + "]"};
}

// A unit one-element cube in uniaxial stress, every node prescribed: x = l X, y = lt Y,
// z = lt Z from the curves "ux", "ut" (the four x = 1 nodes are the motion "pull"); `solid_keys`
// are the solid's formulation and material lines. Channels: sxx, syy, szz of element 1 and the
// x reaction of "pull".
std::string uniaxialCube(const std::pair<std::string, std::string>& curves,
                         const std::string& solid_keys) {
  std::string t = fmt::format(R"(format_version = 1
[simulation]
end_time = 1.0
output_interval = 0.1
dt = 1.0e-3
[[curve]]
name = "ux"
points = {}
[[curve]]
name = "ut"
points = {}
[[solid]]
name = "cube"
{}[solid.box]
size = [1.0, 1.0, 1.0]
[[channel]]
name = "sxx"
kind = "solid"
solid = "cube"
element = 1
quantity = "sxx"
[[channel]]
name = "syy"
kind = "solid"
solid = "cube"
element = 1
quantity = "syy"
[[channel]]
name = "szz"
kind = "solid"
solid = "cube"
element = 1
quantity = "szz"
[[channel]]
name = "pull"
kind = "reaction"
motion = "pull"
component = "x"
)",
                              curves.first, curves.second, solid_keys);
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 1; ++i) {
        t += fmt::format("[[motion]]\nname = \"{}\"\ntarget = \"cube.{}\"\nothers = \"fixed\"\n",
                         i ? "pull" : "hold", boxNodeId(1, 1, i, j, k));
        if (i) t += "x = { displacement = \"ux\" }\n";
        if (j) t += "y = { displacement = \"ut\" }\n";
        if (k) t += "z = { displacement = \"ut\" }\n";
      }
  return t;
}

std::string uniaxialScenario(const std::string& formulation) {
  return uniaxialCube(
      stretchCurves([](int k) { return 1.0 + 0.05 * k; }, lateralStretch),
      fmt::format("formulation = \"{}\"\nmaterial = {{ type = \"neo_hookean\", density = 1000.0, "
                  "mu = {}, kappa = {} }}\n",
                  formulation, kMu, kKappa));
}

void uniaxial(const std::string& formulation) {
  SCOPED_TRACE(formulation);
  const Model m = modelFromToml(uniaxialScenario(formulation));
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  ASSERT_EQ(r.time.size(), 11u);
  const auto& sxx = channel(m, r, "sxx");
  const auto& syy = channel(m, r, "syy");
  const auto& szz = channel(m, r, "szz");
  const auto& pull = channel(m, r, "pull");
  double max_err = 0;
  for (size_t k = 1; k < r.time.size(); ++k) {
    const double l = 1.0 + 0.05 * static_cast<double>(k), lt = lateralStretch(l),
                 s1 = sigma1(l, lt);
    EXPECT_NEAR(r.time[k], 0.1 * static_cast<double>(k), 1e-9);
    EXPECT_NEAR_REL(sxx[k], s1, 1e-6, 0.0) << "stretch " << l;
    EXPECT_LT(std::abs(syy[k]), 1e-6 * s1) << "stretch " << l;
    EXPECT_LT(std::abs(szz[k]), 1e-6 * s1) << "stretch " << l;
    // the drive holds the x = 1 face: reaction = Cauchy stress x current area
    EXPECT_NEAR_REL(pull[k], s1 * lt * lt, 1e-6, 0.0) << "stretch " << l;
    max_err =
        std::max({max_err, std::abs(sxx[k] / s1 - 1), std::abs(pull[k] / (s1 * lt * lt) - 1)});
  }
  std::printf(
      "neo-Hookean uniaxial (%s): stretch 1.5, sigma_xx = %.10g Pa (closed form %.10g Pa), max "
      "rel. error %.2e\n",
      formulation.c_str(), sxx.back(), sigma1(1.5, lateralStretch(1.5)), max_err);
}

TEST(SolidsEngineMaterial, NeoHookeanUniaxialToStretch1p5OnePoint) {
  uniaxial("one_point");
}
TEST(SolidsEngineMaterial, NeoHookeanUniaxialToStretch1p5SelectiveReduced) {
  uniaxial("selective_reduced");
}

// ------------------------------------------------------------------------ Prony relaxation ----
// Simple shear gamma applied over the first step t1 = dt, then held. For the normalised Prony
// series on the isochoric stress with the step-wise linear convolution,
//   sigma_12(t) = mu gamma [(1 - sum g) + sum g_i (1 - exp(-t1/tau_i)) / (t1/tau_i) exp(-(t -
//   t1)/tau_i)].
void relaxation(const std::string& formulation) {
  SCOPED_TRACE(formulation);
  const double mu = 2.0e5, gamma = 0.3, dt = 1e-3;
  const double g[2] = {0.3, 0.2}, tau[2] = {0.01, 0.1};
  std::string t = fmt::format(R"(format_version = 1
[simulation]
end_time = 0.5
output_interval = 0.01
dt = {}
[[curve]]
name = "gamma"
points = [[0.0, 0.0], [{}, {}], [10.0, {}]]
[[solid]]
name = "cube"
formulation = "{}"
material = {{ type = "neo_hookean", density = 1000.0, mu = {}, kappa = 5.0e6, prony_g = [{}, {}], prony_tau = [{}, {}] }}
[solid.box]
size = [1.0, 1.0, 1.0]
[[channel]]
name = "sxy"
kind = "solid"
solid = "cube"
element = 1
quantity = "sxy"
)",
                              dt, dt, gamma, gamma, formulation, mu, g[0], g[1], tau[0], tau[1]);
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 1; ++i) {
        t += fmt::format("[[motion]]\ntarget = \"cube.{}\"\nothers = \"fixed\"\n",
                         boxNodeId(1, 1, i, j, k));
        if (j) t += "x = { displacement = \"gamma\" }\n";
      }
  const Model m = modelFromToml(t);
  EXPECT_TRUE(m.solids.blocks[0].work_from_forces);
  // the shear is applied within one step (the drive's velocity jumps from 0.3 / dt to 0, which the
  // energy balance of prescribed motion does not follow): no energy watch here
  RunOptions opt;
  opt.check_energy = false;
  const RunResult r = run(m, opt);
  ASSERT_TRUE(r.completed) << r.failure;
  const auto& sxy = channel(m, r, "sxy");
  double max_err = 0;
  for (size_t k = 1; k < r.time.size(); ++k) {
    const double tk = r.time[k];
    double f = 1.0 - g[0] - g[1];
    for (int i = 0; i < 2; ++i)
      f += g[i] * (-std::expm1(-dt / tau[i])) / (dt / tau[i]) * std::exp(-(tk - dt) / tau[i]);
    const double expect = mu * gamma * f;
    EXPECT_NEAR_REL(sxy[k], expect, 1e-6, 0.0) << "t = " << tk;
    max_err = std::max(max_err, std::abs(sxy[k] - expect) / expect);
  }
  std::printf(
      "Prony shear relaxation (%s): sigma_xy(0.01 s) = %.8g Pa, (0.5 s) = %.8g Pa, max rel. error "
      "%.2e\n",
      formulation.c_str(), sxy[1], sxy.back(), max_err);
}

TEST(SolidsEngineMaterial, PronyShearRelaxationOnePoint) {
  relaxation("one_point");
}
TEST(SolidsEngineMaterial, PronyShearRelaxationSelectiveReduced) {
  relaxation("selective_reduced");
}

}  // namespace
}  // namespace necksim::test

namespace necksim::test {
namespace {

// --------------------------------------------------------------------------- fibre annulus ----
// The material axes of a [[solid]] reach the kernels: one element stretched homogeneously by
// F = diag(1.2, 1, 1) (all nodes prescribed) carries the Cauchy stress of the law evaluated
// directly with the same axes (fibres at +-30 deg from axis 1 = (cos 20, sin 20, 0) towards
// axis 2 = z).
TEST(SolidsEngineMaterial, FibreAnnulusUsesTheSolidsMaterialAxes) {
  const double a = 20.0 * kRadPerDeg;
  std::string t = fmt::format(R"(format_version = 1
[simulation]
end_time = 1.0
output_interval = 1.0
dt = 1.0e-2
[[curve]]
name = "ux"
points = [[0.0, 0.0], [1.0, 0.2]]
[[solid]]
name = "lamella"
material = {{ type = "fibre_annulus", density = 1000.0, c10 = 1.0e5, kappa = 5.0e6, k1 = 2.0e6, k2 = 5.0, fibre_angle = {} }}
material_axes = {{ axis1 = [{}, {}, 0.0], axis2 = [0.0, 0.0, 1.0] }}
[solid.box]
size = [1.0, 1.0, 1.0]
)",
                              30.0 * kRadPerDeg, std::cos(a), std::sin(a));
  const char* comps[6] = {"sxx", "syy", "szz", "sxy", "syz", "szx"};
  for (const char* c : comps)
    t += fmt::format(
        "[[channel]]\nname = \"{0}\"\nkind = \"solid\"\nsolid = \"lamella\"\nelement = 1\nquantity "
        "= \"{0}\"\n",
        c);
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 1; ++i) {
        t += fmt::format("[[motion]]\ntarget = \"lamella.{}\"\nothers = \"fixed\"\n",
                         boxNodeId(1, 1, i, j, k));
        if (i) t += "x = { displacement = \"ux\" }\n";
      }
  const Model m = modelFromToml(t);
  ASSERT_EQ(m.solids.blocks[0].axes.size(), 1u);
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  Mat3 F = Mat3::Identity();
  F(0, 0) = 1.2;
  solids::StressPoint sp;
  solids::stressDecoupled(m.solids.blocks[0].material, F, &m.solids.blocks[0].axes[0], 0.0, nullptr,
                          sp);
  double v[6];
  solids::toVoigt(solids::cauchyFromPK2(F, sp.S), v);
  // without the fibres (k1 = 0) the shear stress xy would vanish: the axes make it
  EXPECT_GT(std::abs(v[3]), 0.05 * std::abs(v[0]));
  for (int c = 0; c < 6; ++c)
    EXPECT_NEAR_REL(channel(m, r, comps[c]).back(), v[c], 1e-10, 1e-10 * std::abs(v[0]))
        << comps[c];
  std::printf(
      "fibre annulus (engine): sigma_xx %.6g Pa, sigma_xy %.6g Pa (direct evaluation %.6g, %.6g)\n",
      channel(m, r, "sxx").back(), channel(m, r, "sxy").back(), v[0], v[3]);
}

}  // namespace
}  // namespace necksim::test

namespace necksim::test {
namespace {

// ----------------------------------------------------------------------- Hill foam uniaxial ----
// One hill_foam element (VIVA+ 0.2 annulus constants of *MAT_HILL_FOAM as test inputs, read from
// the scenario's foam_C / foam_b arrays), every node prescribed on the uniaxial-stress path
// F = diag(l, lt, lt), lt = l^(-n/(1+2n)) (closed form: the lateral stress vanishes exactly), in
// tension to l = 1.5 and in compression to l = 0.7 (bulk viscosity off there: it would add its
// pressure to the channels). Closed form: P = sum C_j (l^b_j - lt^b_j) / l, sigma_xx = P / lt^2.
constexpr double kFoamC[3] = {0.115e6, 2.101e6, -0.893e6}, kFoamB[3] = {4.0, -1.0, -2.0},
                 kFoamN = 2.0;

double foamLateral(double l) {
  return std::pow(l, -kFoamN / (1.0 + 2.0 * kFoamN));
}
double foamNominal(double l) {
  double P = 0.0;
  for (int j = 0; j < 3; ++j)
    P += kFoamC[j] * (std::pow(l, kFoamB[j]) - std::pow(foamLateral(l), kFoamB[j])) / l;
  return P;
}

void foamUniaxial(const std::string& formulation, double l_end) {
  SCOPED_TRACE(formulation + " to " + std::to_string(l_end));
  const std::string t = uniaxialCube(
      stretchCurves([l_end](int k) { return 1.0 + 0.1 * k * (l_end - 1.0); }, foamLateral),
      fmt::format(
          "formulation = \"{}\"\nbulk_viscosity = {}\nmaterial = {{ type = \"hill_foam\", "
          "density = 1100.0, foam_n = {}, foam_C = [{}, {}, {}], foam_b = [{}, {}, {}] }}\n",
          formulation, l_end > 1.0 ? "true" : "false", kFoamN, kFoamC[0], kFoamC[1], kFoamC[2],
          kFoamB[0], kFoamB[1], kFoamB[2]));
  const Model m = modelFromToml(t);
  ASSERT_EQ(m.solids.blocks[0].material.kind, solids::MaterialKind::HillFoam);
  ASSERT_EQ(m.solids.blocks[0].material.n_foam, 3);
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  ASSERT_EQ(r.time.size(), 11u);
  const auto& sxx = channel(m, r, "sxx");
  const auto& syy = channel(m, r, "syy");
  const auto& pull = channel(m, r, "pull");
  double max_err = 0;
  for (size_t k = 1; k < r.time.size(); ++k) {
    const double l = 1.0 + 0.1 * static_cast<double>(k) * (l_end - 1.0), lt = foamLateral(l);
    const double P = foamNominal(l);
    EXPECT_NEAR_REL(sxx[k], P / (lt * lt), 1e-6, 0.0) << "stretch " << l;
    EXPECT_LT(std::abs(syy[k]), 1e-6 * std::abs(P)) << "stretch " << l;
    // the drive holds the x = 1 face (reference area 1): reaction = nominal stress
    EXPECT_NEAR_REL(pull[k], P, 1e-6, 0.0) << "stretch " << l;
    max_err = std::max({max_err, std::abs(sxx[k] * lt * lt / P - 1), std::abs(pull[k] / P - 1)});
  }
  std::printf(
      "hill_foam uniaxial (%s, engine): stretch %.2f, P = %.10g Pa (closed form %.10g Pa), max "
      "rel. error %.2e\n",
      formulation.c_str(), l_end, pull.back(), foamNominal(l_end), max_err);
}

TEST(SolidsEngineMaterial, HillFoamUniaxialTensionAndCompressionOnePoint) {
  foamUniaxial("one_point", 1.5);
  foamUniaxial("one_point", 0.7);
}
TEST(SolidsEngineMaterial, HillFoamUniaxialTensionAndCompressionSelectiveReduced) {
  foamUniaxial("selective_reduced", 1.5);
  foamUniaxial("selective_reduced", 0.7);
}

}  // namespace
}  // namespace necksim::test
