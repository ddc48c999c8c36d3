// Integration of the hexahedra with the rest of the engine:
//  * a node set tied to a rigid body: the body carries the nodes' mass and inertia and the
//    solid's forces (a column under a heavy cap reaches static equilibrium);
//  * mass scaling to a target step: added mass against its closed form, step reached, reported;
//  * the step follows the deformation: a block crushed to 60 % lowers the step during the run
//    and keeps its samples on the output grid;
//  * meshes from LS-DYNA keyword (mm) and Gmsh files in a scenario;
//  * input errors point at file:line:col.
// Material values are test inputs chosen for the mechanics, not tissue data.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "io/results_writer.hpp"
#include "support/approx.hpp"
#include "verification/solids_engine/engine_util.hpp"

namespace necksim::test {
namespace {

const char* kHead = "format_version = 1\n[simulation]\nend_time = 1.0\n";

// ----------------------------------------------------------------------------------- tie ----
TEST(SolidsEngineTie, ColumnCarriesATiedCapToStaticEquilibrium) {
  const std::string t = R"(format_version = 1
[simulation]
end_time = 0.5
output_interval = 1e-3
gravity = [0.0, 0.0, -9.81]
damping = 120.0
[[body]]
name = "cap"
mass = 1.0
inertia = [1e-4, 1e-4, 1e-4]
position = [0.0, 0.0, 0.11]
[[solid]]
name = "column"
material = { type = "elastic", density = 1000.0, E = 1.0e6, nu = 0.3 }
[solid.box]
nx = 2
ny = 2
nz = 10
size = [0.02, 0.02, 0.1]
origin = [-0.01, -0.01, 0.0]
[[node_set]]
name = "foot"
solid = "column"
z = 0.0
[[node_set]]
name = "head"
solid = "column"
z = 0.1
[[tie]]
nodes = "head"
body = "cap"
[[motion]]
name = "base"
target = "foot"
others = "fixed"
[[channel]]
name = "cap_dz"
kind = "displacement"
point = "cap"
component = "z"
[[channel]]
name = "cap_rx"
kind = "angle"
body = "cap"
component = "x"
[[channel]]
name = "base_fz"
kind = "reaction"
motion = "base"
component = "z"
[[channel]]
name = "top_node_dz"
kind = "displacement"
point = "column.95"
component = "z"
)";
  const Model m = modelFromToml(t);
  // the 9 head nodes joined the body: composite mass and inertia
  double tied = 0;
  Mat3 I = Mat3::Zero();
  int n_tied = 0;
  for (size_t n = 0; n < m.nodes.size(); ++n)
    if (m.nodes.tied_body[n] == 0) {
      ++n_tied;
      tied += m.nodes.mass[n];
      const Vec3 d = m.nodes.x0[n] - m.bodies.x0[0];
      I += m.nodes.mass[n] * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
    }
  EXPECT_EQ(n_tied, 9);
  EXPECT_NEAR_REL(tied, 4 * 1e-3 * 4 / 8.0, 1e-12,
                  0.0);  // 4 top elements of 1 g, half their nodes on the face
  EXPECT_NEAR_REL(m.bodies.mass[0], 1.0 + tied, 1e-14, 0.0);
  const Vec3 c = (1.0 * Vec3(0, 0, 0.11) + tied * Vec3(0, 0, 0.1)) / (1.0 + tied);
  EXPECT_NEAR(m.bodies.x0[0].z(), c.z(), 1e-15);
  const Vec3 d_cap = Vec3(0, 0, 0.11) - c;
  I += 1e-4 * Mat3::Identity() +
       1.0 * (d_cap.squaredNorm() * Mat3::Identity() - d_cap * d_cap.transpose());
  Eigen::SelfAdjointEigenSolver<Mat3> es(I);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR_REL(m.bodies.inertia[0](k), es.eigenvalues()(k), 1e-12, 0.0);

  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  const double total = m.totalMass();
  const double EA = 1e6 * 0.02 * 0.02, L = 0.1, g = 9.81;
  const double column = m.solids.blocks[0].mass;
  const double delta_1d = (m.bodies.mass[0] * g * L + (column - tied) * g * L / 2) / EA;
  const double dz = channel(m, r, "cap_dz").back();
  std::printf(
      "tied cap on a column (engine): base reaction %.6f N (weight %.6f N), cap settles %.5e m "
      "(1-D %.5e m), top node %.5e m\n",
      channel(m, r, "base_fz").back(), total * g, -dz, delta_1d,
      -channel(m, r, "top_node_dz").back());
  EXPECT_NEAR_REL(channel(m, r, "base_fz").back(), total * g, 1e-4,
                  0.0);                       // the whole weight reaches the clamp
  EXPECT_NEAR_REL(-dz, delta_1d, 0.05, 0.0);  // 3-D end effects only
  EXPECT_NEAR_REL(channel(m, r, "top_node_dz").back(), dz, 1e-3,
                  0.0);                                       // the tied node moves with the cap
  EXPECT_LT(std::abs(channel(m, r, "cap_rx").back()), 1e-6);  // symmetric: no tilt
}

// -------------------------------------------------------------------------- node-set loads ----
TEST(SolidsEngineLoads, NodeSetLoadDistributions) {
  // the top face of a 2 x 2 x 1 box: 4 corner, 4 edge and 1 centre node with masses 1 : 2 : 4
  auto loads = [](const std::string& distribution) {
    const Model m = modelFromToml(std::string(R"(format_version = 1
[simulation]
end_time = 1.0
[[curve]]
name = "one"
points = [[0.0, 1.0], [1.0, 1.0]]
[[solid]]
name = "b"
material = { type = "elastic", density = 1000.0, E = 1.0e6, nu = 0.3 }
[solid.box]
nx = 2
ny = 2
size = [1.0, 1.0, 0.5]
[[node_set]]
name = "top"
solid = "b"
z = 0.5
[[load]]
name = "press"
target = "top"
z = { curve = "one", scale = -8.0 }
)") + "distribution = \"" + distribution +
                                  "\"\n");
    std::map<std::string, double> f;
    for (const auto& l : m.loads)
      f[m.nodes.name[static_cast<size_t>(l.point.index)]] = l.component[2].scale;
    return f;
  };
  // node ids of the top layer: 10..18, corner 10, edge 11, centre 14
  const auto mass = loads("mass"), equal = loads("equal"), each = loads("each");
  ASSERT_EQ(mass.size(), 9u);
  double total = 0;
  for (const auto& [n, v] : mass) total += v;
  EXPECT_NEAR(total, -8.0, 1e-12);
  EXPECT_NEAR(mass.at("b.10"), -8.0 / 16.0, 1e-12);  // weights 1 : 2 : 4 (total 16)
  EXPECT_NEAR(mass.at("b.11"), -8.0 * 2 / 16.0, 1e-12);
  EXPECT_NEAR(mass.at("b.14"), -8.0 * 4 / 16.0, 1e-12);
  EXPECT_NEAR(equal.at("b.10"), -8.0 / 9.0, 1e-12);
  EXPECT_NEAR(equal.at("b.14"), -8.0 / 9.0, 1e-12);
  EXPECT_NEAR(each.at("b.14"), -8.0, 0.0);
}

// A one-element block resting on a rigid plane under gravity with a nonlinear force-penetration
// curve: each bottom node carries a quarter of the weight, at the penetration the curve gives.
TEST(SolidsEngineContact, ForcePenetrationCurveCarriesTheWeight) {
  const Model m = modelFromToml(R"(format_version = 1
[simulation]
end_time = 0.5
output_interval = 1e-3
gravity = [0.0, 0.0, -9.81]
damping = 100.0
[[curve]]
name = "fd"
quantity = "force"
points = [[0.0, 0.0], [1.0e-4, 0.5], [2.0e-4, 2.0], [4.0e-4, 8.0]]
[[solid]]
name = "b"
material = { type = "elastic", density = 1000.0, E = 1.0e6, nu = 0.3 }
[solid.box]
size = [0.1, 0.1, 0.1]
[[contact]]
name = "floor"
slave = "b"
damping = 0.2
master = { type = "plane", point = [0.0, 0.0, 0.0], normal = [0.0, 0.0, 1.0] }
penalty = { curve = "fd" }
[[channel]]
name = "pen"
kind = "contact"
contact = "floor"
quantity = "penetration"
[[channel]]
name = "fn"
kind = "contact"
contact = "floor"
quantity = "normal_force"
[[channel]]
name = "e"
kind = "contact"
contact = "floor"
quantity = "energy"
)");
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  const double W = 1.0 * 9.81, f = W / 4;  // 1 kg
  // on the curve's segment from (2e-4, 2) to (4e-4, 8): delta = 2e-4 + (f - 2) / 3e4
  const double delta = 2e-4 + (f - 2.0) / 3e4;
  const double energy =
      4 * (0.5 * 1e-4 * 0.5 + 0.5 * (0.5 + 2.0) * 1e-4 + 0.5 * (2.0 + f) * (delta - 2e-4));
  std::printf(
      "force-penetration curve: penetration %.6e m (curve %.6e m), normal force %.6f N (weight "
      "%.6f N), energy %.6e J (%.6e J)\n",
      channel(m, r, "pen").back(), delta, channel(m, r, "fn").back(), W, channel(m, r, "e").back(),
      energy);
  EXPECT_NEAR_REL(channel(m, r, "fn").back(), W, 1e-4, 0.0);
  EXPECT_NEAR_REL(channel(m, r, "pen").back(), delta, 1e-4, 0.0);
  EXPECT_NEAR_REL(channel(m, r, "e").back(), energy, 1e-3, 0.0);
}

// -------------------------------------------------------------------------- mass scaling ----
std::string scaledBlock(const std::string& mass_scaling) {
  return R"(format_version = 1
[simulation]
end_time = 0.01
output_interval = 1e-3
[[solid]]
name = "block"
material = { type = "elastic", density = 1000.0, E = 1.0e7, nu = 0.3 }
velocity = [0.0, 0.0, 0.5]
)" + mass_scaling +
         R"(
[solid.box]
nx = 2
ny = 2
nz = 4
size = [0.02, 0.02, 0.02]
)";
}

TEST(SolidsEngineMassScaling, AddsTheMassThatReachesTheTargetStep) {
  const Model plain = modelFromToml(scaledBlock(""));
  const double dt_el = plain.solids.blocks[0].dt0;  // 5 mm x 5 mm x 5 mm elements: all equal
  EXPECT_EQ(plain.solids.added_mass, 0.0);
  const double target = 2.0e-4;
  const Model m = modelFromToml(scaledBlock(fmt::format("mass_scaling = {{ dt = {} }}", target)));
  // every element needs (T / dt_el)^2 x its mass, T = target / dt_safety (0.9)
  const double T = target / 0.9, mass = plain.solids.blocks[0].mass;
  const double expect = mass * ((T / dt_el) * (T / dt_el) - 1.0);
  std::printf(
      "mass scaling: element step %.4g s -> %.4g s, added %.6g kg (%.4g x the mass), chosen step "
      "%.4g s\n",
      dt_el, m.solids.blocks[0].dt0, m.solids.added_mass, m.solids.added_mass / mass, m.dt.chosen);
  EXPECT_NEAR_REL(m.solids.added_mass, expect, 1e-9, 0.0);
  EXPECT_NEAR_REL(m.totalMass(), mass + expect, 1e-9, 0.0);
  EXPECT_NEAR_REL(m.solids.blocks[0].dt0, T, 1e-9, 0.0);
  EXPECT_NEAR_REL(m.dt.stable, T, 1e-9, 0.0);
  EXPECT_LE(m.dt.chosen, target * (1 + 1e-12));
  EXPECT_GT(m.dt.chosen, 0.9 * target);
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  EXPECT_EQ(r.dt_reductions, 0);
  const nlohmann::json j = io::makeSummary(m, r);
  EXPECT_NEAR_REL(j["solids"]["added_mass"].get<double>(), expect, 1e-9, 0.0);
  EXPECT_NEAR_REL(j["solids"]["blocks"][0]["added_mass"].get<double>(), expect, 1e-9, 0.0);
}

// ---------------------------------------------------------------------- adaptive step ----
// A block crushed to half its height in 20 ms between a fixed floor and a lid at 1 m/s: its
// elements get shorter and stiffer, so their step falls. `mass_scaling`: lines for [[solid]];
// `simulation`: more lines for [simulation].
std::string crushedBlock(const std::string& mass_scaling, const std::string& simulation = "") {
  return R"(format_version = 1
[simulation]
end_time = 0.02
output_interval = 5e-4
)" + simulation +
         R"(
[[curve]]
name = "crush"
points = [[0.0, 1.0], [0.02, 1.0]]
[[solid]]
name = "block"
material = { type = "neo_hookean", density = 1000.0, mu = 1.0e5, kappa = 1.0e6 }
)" + mass_scaling +
         R"(
[solid.box]
nx = 4
ny = 4
nz = 4
size = [0.04, 0.04, 0.04]
[[node_set]]
name = "floor"
solid = "block"
z = 0.0
[[node_set]]
name = "lid"
solid = "block"
z = 0.04
[[motion]]
target = "floor"
z = "fixed"
[[motion]]
target = "lid"
z = { velocity = "crush", scale = -1.0 }   # 1 m/s from the start: 20 mm of 40 mm within 20 ms
[[channel]]
name = "dt"
kind = "solid"
solid = "block"
quantity = "time_step"
[[channel]]
name = "se"
kind = "solid"
solid = "block"
quantity = "strain_energy"
)";
}

TEST(SolidsEngineTimeStep, CrushedBlockLowersTheStepAndStaysOnTheOutputGrid) {
  const Model m = modelFromToml(crushedBlock(""));
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  const auto& dt = channel(m, r, "dt");
  std::printf(
      "crushed block: element step %.4g s -> %.4g s; run step %.4g s (chosen) -> min %.4g s, mean "
      "%.4g s, %d reductions, %ld steps\n",
      dt.front(), dt.back(), m.dt.chosen, r.dt_min, r.dt_mean, r.dt_reductions,
      static_cast<long>(r.steps));
  EXPECT_LT(dt.back(), 0.75 * dt.front());  // the elements got shorter and stiffer
  EXPECT_GT(r.dt_reductions, 0);
  EXPECT_LT(r.dt_min,
            0.9 * dt.back() * (1 + 1e-9) + 1e-15);  // below safety x the element step at the end
  EXPECT_LT(r.dt_min, r.dt_mean);
  ASSERT_EQ(r.time.size(), 41u);
  for (size_t k = 0; k < r.time.size(); ++k)
    EXPECT_NEAR(r.time[k], 5e-4 * static_cast<double>(k), 1e-10) << k;
  EXPECT_LT(r.energy.max_relative_error, 0.02);
  const nlohmann::json j = io::makeSummary(m, r);
  EXPECT_EQ(j["dt_reductions"].get<int>(), r.dt_reductions);
  // the summary names what set the smallest step, and when: an element of the crushed block,
  // late in the crush (the elements get shorter and stiffer as it goes on)
  EXPECT_EQ(r.dt_min_controlling.rfind("hex ", 0), 0u) << r.dt_min_controlling;
  EXPECT_NE(r.dt_min_controlling.find("of solid 'block'"), std::string::npos);
  EXPECT_GT(r.dt_min_time, 0.01);
  EXPECT_LE(r.dt_min_time, 0.02 + 1e-12);
  EXPECT_EQ(j["dt_min_controlling"].get<std::string>(), r.dt_min_controlling);
  EXPECT_DOUBLE_EQ(j["dt_min_time"].get<double>(), r.dt_min_time);
}

// Dynamic mass scaling: the same crush with [solid.mass_scaling] dynamic = true and the target
// at the initial step. The run keeps its first step (no reduction), the mass it adds is exactly
// what the State's node masses gained, the energy balance (with the kinetic energy change of
// the added mass booked) holds as well as without, and the crush's strain energy stays that of
// the unscaled run.
TEST(SolidsEngineMassScaling, DynamicScalingKeepsTheStepOfACrushedBlock) {
  const Model plain = modelFromToml(crushedBlock(""));
  const RunResult r0 = run(plain);
  ASSERT_TRUE(r0.completed) << r0.failure;
  const double target = plain.dt.chosen;  // 0.9 x the initial element step
  // the crush to half height needs several times the block's mass: allow it
  const Model m = modelFromToml(
      crushedBlock(fmt::format("mass_scaling = {{ dt = {}, dynamic = true }}", target),
                   "max_added_mass_fraction = 10.0"));
  ASSERT_TRUE(m.solids.blocks[0].mass_scaling_dynamic);
  EXPECT_NEAR_REL(m.solids.added_mass, 0.0, 0.0, 1e-12 * plain.solids.blocks[0].mass);
  State s = makeState(m);
  initialize(m, s);
  const RunResult r = run(m, s, RunOptions{});
  ASSERT_TRUE(r.completed) << r.failure;
  double gained = 0.0;
  size_t heavier = 0;
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    EXPECT_GE(s.node_mass[i], m.nodes.mass[i]) << i;
    EXPECT_DOUBLE_EQ(s.node_inv_mass[i], 1.0 / s.node_mass[i]) << i;
    gained += s.node_mass[i] - m.nodes.mass[i];
    if (s.node_mass[i] > m.nodes.mass[i]) ++heavier;
  }
  const double mass = m.solids.blocks[0].mass;
  std::printf(
      "dynamic mass scaling: step %.4g s kept (unscaled run: min %.4g s, %d reductions); added "
      "%.4g kg (%.3f x the block) on %zu of %zu nodes, kinetic energy change %.3g J; energy error "
      "%.3g (unscaled %.3g); strain energy at the end %.6g J (unscaled %.6g J)\n",
      r.dt_min, r0.dt_min, r0.dt_reductions, r.added_mass_during_run,
      r.added_mass_during_run / mass, heavier, m.nodes.size(), r.energy.added_mass_work,
      r.energy.max_relative_error, r0.energy.max_relative_error, channel(m, r, "se").back(),
      channel(plain, r0, "se").back());
  EXPECT_GT(r0.dt_reductions, 0);  // without it the step falls (the test above)
  EXPECT_EQ(r.dt_reductions, 0);
  EXPECT_GE(r.dt_min, target * (1 - 1e-12));
  EXPECT_GT(r.added_mass_during_run, 0.0);
  EXPECT_NEAR_REL(gained, r.added_mass_during_run, 1e-9, 0.0);
  EXPECT_NEAR_REL(s.solids.blocks[0].added_mass, r.added_mass_during_run, 1e-12, 0.0);
  EXPECT_LT(r.energy.added_mass_work, 0.0);  // momentum kept: the kinetic energy drops
  EXPECT_LT(r.energy.max_relative_error, 0.02);
  const nlohmann::json j = io::makeSummary(m, r);
  EXPECT_DOUBLE_EQ(j["solids"]["added_mass_during_run"].get<double>(), r.added_mass_during_run);
  EXPECT_DOUBLE_EQ(j["solids"]["blocks"][0]["added_mass_during_run"].get<double>(),
                   r.added_mass_during_run);
  EXPECT_DOUBLE_EQ(j["energy"]["added_mass_work"].get<double>(), r.energy.added_mass_work);
  // the crush is prescribed: the strain energy it stores hardly depends on the block's inertia
  EXPECT_NEAR_REL(channel(m, r, "se").back(), channel(plain, r0, "se").back(), 0.05, 0.0);
  // a flag of the wrong type is an error at its place
  const std::string e = errorOf(crushedBlock("mass_scaling = { dt = 1e-4, dynamic = 1 }"));
  EXPECT_NE(e.find("dynamic"), std::string::npos) << e;
  EXPECT_NE(e.find(":12:"), std::string::npos) << e;
}

// The added mass is bounded (simulation.max_added_mass_fraction, LS-DYNA ENDMAS): the same crush
// with the default bound (5 % of the model's mass) stops early with a message that names the
// solid, and keeps what it computed up to there.
TEST(SolidsEngineMassScaling, DynamicScalingStopsAtTheAddedMassBound) {
  const Model plain = modelFromToml(crushedBlock(""));
  const Model m = modelFromToml(
      crushedBlock(fmt::format("mass_scaling = {{ dt = {}, dynamic = true }}", plain.dt.chosen)));
  EXPECT_DOUBLE_EQ(m.sim.max_added_mass_fraction, 0.05);
  const RunResult r = run(m);
  std::printf("added-mass bound: %s\n", r.failure.c_str());
  ASSERT_FALSE(r.completed);
  EXPECT_NE(r.failure.find("dynamic mass scaling added"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("simulation.max_added_mass_fraction"), std::string::npos);
  EXPECT_NE(r.failure.find("solid 'block'"), std::string::npos);
  EXPECT_GT(r.added_mass_during_run, 0.05 * m.totalMass());
  EXPECT_LT(r.added_mass_during_run, 0.2 * m.totalMass());  // stopped soon after crossing it
  ASSERT_FALSE(r.time.empty());
  EXPECT_LT(r.time.back(), 0.02);
}

// Tension-only fibres (fibre_annulus) add 8 k1 to rho0 c^2 at the first stretch; the initial
// step (and mass scaling) include them, so a slow stretch keeps the run at its first step. Before
// this the rest step ignored the fibres and the run's step fell 4-5 times at the first stretch
// (the FE discs of the head-neck model, docs/model/fe-discs.md).
TEST(SolidsEngineTimeStep, FibreStretchKeepsTheInitialStep) {
  auto scenario = [](double k1) {
    return fmt::format(R"(format_version = 1
[simulation]
end_time = 0.01
output_interval = 5e-4
[[curve]]
name = "pull"
points = [[0.0, 1.0], [0.01, 1.0]]
[[solid]]
name = "lamella"
material = {{ type = "fibre_annulus", density = 1000.0, c10 = 3.6e4, c01 = 0.0, kappa = 3.4e5, k1 = {}, k2 = 9.0, fibre_angle = 0.9 }}
material_axes = {{ axis1 = [1.0, 0.0, 0.0], axis2 = [0.0, 0.0, 1.0] }}
[solid.box]
nx = 2
ny = 2
nz = 2
size = [0.01, 0.01, 0.01]
[[node_set]]
name = "floor"
solid = "lamella"
z = 0.0
[[node_set]]
name = "lid"
solid = "lamella"
z = 0.01
[[motion]]
target = "floor"
z = "fixed"
[[motion]]
target = "lid"
z = {{ velocity = "pull", scale = 0.01 }}   # 1 % axial stretch in 10 ms
[[channel]]
name = "dt"
kind = "solid"
solid = "lamella"
quantity = "time_step"
)",
                       k1);
  };
  const double k1 = 1.0e6;
  const Model m = modelFromToml(scenario(k1)), matrix_only = modelFromToml(scenario(0.0));
  const auto& mat = m.solids.blocks[0].material;
  // the rest step includes the engaged fibres: sqrt(1 + 8 k1 / (lambda0 + 2 mu0)) below the
  // matrix's (bulk viscosity's linear term scales with c as well)
  const double ratio = matrix_only.solids.blocks[0].dt0 / m.solids.blocks[0].dt0;
  EXPECT_NEAR_REL(ratio, std::sqrt(1.0 + 8.0 * k1 / mat.wave_modulus0), 1e-6, 0.0);
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  const auto& dt = channel(m, r, "dt");
  double lowest = dt[1];
  for (size_t k = 1; k < dt.size(); ++k) lowest = std::min(lowest, dt[k]);
  std::printf(
      "stretched lamella: rest step %.4g s (matrix only %.4g s), lowest element step %.4g "
      "s, %d reductions\n",
      m.solids.blocks[0].dt0, matrix_only.solids.blocks[0].dt0, lowest, r.dt_reductions);
  EXPECT_GT(lowest, 0.98 * m.solids.blocks[0].dt0);
  EXPECT_EQ(r.dt_reductions, 0);
}

TEST(SolidsEngineTimeStep, CollapsingElementIsNamedWhenTheRunStops) {
  // the lid of a one-element block is driven through the floor
  const std::string t = R"(format_version = 1
[simulation]
end_time = 0.01
output_interval = 1e-3
[[curve]]
name = "through"
points = [[0.0, 0.0], [0.005, 1.5], [0.01, 1.5]]
[[solid]]
name = "block"
material = { type = "neo_hookean", density = 1000.0, mu = 1.0e5, kappa = 1.0e6 }
[solid.box]
size = [0.01, 0.01, 0.01]
[[node_set]]
name = "floor"
solid = "block"
z = 0.0
[[node_set]]
name = "lid"
solid = "block"
z = 0.01
[[motion]]
target = "floor"
others = "fixed"
[[motion]]
target = "lid"
others = "fixed"
z = { displacement = "through", scale = -0.01 }
)";
  const Model m = modelFromToml(t);
  const RunResult r = run(m);
  EXPECT_FALSE(r.completed);
  std::printf("%s\n", r.failure.c_str());
  // the element flattens: its step collapses before it inverts, and the run stops naming it
  EXPECT_NE(r.failure.find("hex 1 of solid 'block'"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("is collapsing"), std::string::npos) << r.failure;
  EXPECT_LT(r.time.back(), 0.005);
}

// --------------------------------------------------------------------------- mesh files ----
std::string writeFile(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("necksim_solids_engine_" + name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(SolidsEngineMesh, KeywordDeckInMillimetresAndGmshFile) {
  std::string deck = "*KEYWORD\n*NODE\n";
  int id = 1;
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 2; ++i)
        deck += fmt::format("{:8d}{:16.1f}{:16.1f}{:16.1f}\n", id++, 10.0 * i, 10.0 * j, 10.0 * k);
  deck += "*ELEMENT_SOLID\n";
  deck += fmt::format("{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}\n", 1, 5, 1, 2, 5, 4, 7,
                      8, 11, 10);
  deck += fmt::format("{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}\n", 2, 5, 2, 3, 6, 5, 8,
                      9, 12, 11);
  deck += "*END\n";
  const std::string kfile = writeFile("bar_mm.k", deck);
  const std::string gfile = writeFile(
      "cube.msh",
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 1 1\n1 0 0 0 1 1 1 0 0\n$EndEntities\n"
      "$Nodes\n1 8 1 8\n3 1 0 8\n1\n2\n3\n4\n5\n6\n7\n8\n"
      "0 0 0\n2 0 0\n2 2 0\n0 2 0\n0 0 2\n2 0 2\n2 2 2\n0 2 2\n$EndNodes\n"
      "$Elements\n1 1 1 1\n3 1 5 1\n7 1 2 3 4 5 6 7 8\n$EndElements\n");
  const std::string t = fmt::format(R"(format_version = 1
[simulation]
end_time = 1e-3
[[solid]]
name = "bar"
material = {{ type = "elastic", density = 1000.0, E = 1.0e6, nu = 0.3 }}
mesh = {{ file = "{}", length_unit = "mm" }}
[[solid]]
name = "cube"
material = {{ type = "neo_hookean", density = 500.0, mu = 1.0e5, kappa = 1.0e6 }}
mesh = {{ file = "{}", length_unit = "cm" }}
[[channel]]
name = "s"
kind = "solid"
solid = "cube"
element = 7
quantity = "von_mises"
)",
                                    kfile, gfile);
  const Model m = modelFromToml(t);
  ASSERT_EQ(m.solids.blocks.size(), 2u);
  EXPECT_EQ(m.solids.blocks[0].connectivity.size(), 2u);
  EXPECT_NEAR(m.nodes.x0[solidNode(m, "bar", 3)].x(), 0.02, 1e-15);  // 20 mm
  EXPECT_NEAR_REL(m.solids.blocks[0].mass, 1000.0 * 0.02 * 0.01 * 0.01, 1e-12, 0.0);
  EXPECT_NEAR(m.nodes.x0[solidNode(m, "cube", 7)].z(), 0.02, 1e-15);  // 2 cm
  EXPECT_NEAR_REL(m.solids.blocks[1].mass, 500.0 * 0.02 * 0.02 * 0.02, 1e-12, 0.0);
  EXPECT_EQ(m.solids.blocks[1].element_ids[0], 7);
  EXPECT_EQ(m.nodes.loc[solidNode(m, "bar", 1)].line, 3);  // node locations come from the deck
}

// --------------------------------------------------------------------------- shared nodes ----
// A bar of two materials in series, one LS-DYNA deck with two parts: the second [[solid]] takes
// the nodes of the first (nodes_of). Clamped at x = 0 and pulled at x = L by F, it comes to rest
// at the series extension F (L1 / E1 + L2 / E2) / A (nu = 0: uniaxial stress, exact for the
// hexahedra). Two solids without shared nodes would not carry the load across x = L1.
TEST(SolidsEngineSharedNodes, TwoMaterialBarExtendsLikeSpringsInSeries) {
  const double h = 0.01, le = 0.025;  // m: cross-section side, element length (4 along x)
  std::string deck = "*KEYWORD\n*NODE\n";
  auto nid = [](int i, int j, int k) { return 1 + i + 5 * (j + 2 * k); };
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 4; ++i)
        deck += fmt::format("{:8d}{:16.6f}{:16.6f}{:16.6f}\n", nid(i, j, k), 1e3 * le * i,
                            1e3 * h * j, 1e3 * h * k);
  deck += "*ELEMENT_SOLID\n";
  for (int i = 0; i < 4; ++i)
    deck +=
        fmt::format("{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}\n", i + 1, i < 2 ? 1 : 2,
                    nid(i, 0, 0), nid(i + 1, 0, 0), nid(i + 1, 1, 0), nid(i, 1, 0), nid(i, 0, 1),
                    nid(i + 1, 0, 1), nid(i + 1, 1, 1), nid(i, 1, 1));
  deck += "*END\n";
  const std::string kfile = writeFile("two_part_bar_mm.k", deck);
  const double E1 = 1.0e6, E2 = 3.0e6, F = 0.1;  // Pa, Pa, N
  const std::string t = fmt::format(R"(format_version = 1
[simulation]
end_time = 0.6
output_interval = 1e-3
damping = 150.0
[[curve]]
name = "one"
points = [[0.0, 1.0], [1.0, 1.0]]
[[solid]]
name = "soft"
material = {{ type = "elastic", density = 1000.0, E = {}, nu = 0.0 }}
mesh = {{ file = "{}", length_unit = "mm", part = 1 }}
[[solid]]
name = "stiff"
nodes_of = "soft"
material = {{ type = "elastic", density = 2000.0, E = {}, nu = 0.0 }}
mesh = {{ file = "{}", length_unit = "mm", part = 2 }}
[[node_set]]
name = "clamp"
solid = "soft"
x = 0.0
[[node_set]]
name = "end"
solid = "stiff"
x = 0.1
[[motion]]
name = "clamp"
target = "clamp"
others = "fixed"
[[load]]
name = "pull"
target = "end"
x = {{ curve = "one", scale = {} }}
distribution = "equal"
[[channel]]
name = "tip_dx"
kind = "displacement"
point = "soft.5"
component = "x"
[[channel]]
name = "joint_dx"
kind = "displacement"
point = "soft.3"
component = "x"
)",
                                    E1, kfile, E2, kfile, F);
  const Model m = modelFromToml(t);
  // one node list: 20 nodes, the 4 at x = L1 shared; each part's mass on them
  EXPECT_EQ(m.nodes.size(), 20u);
  ASSERT_EQ(m.solids.blocks.size(), 2u);
  EXPECT_EQ(m.solids.blocks[0].node_base, m.solids.blocks[1].node_base);
  const double V = 2 * le * h * h;
  EXPECT_NEAR_REL(m.totalMass(), 1000.0 * V + 2000.0 * V, 1e-12, 0.0);
  EXPECT_NEAR_REL(m.nodes.mass[solidNode(m, "soft", 3)], (1000.0 + 2000.0) * le * h * h / 8, 1e-12,
                  0.0);
  const RunResult r = run(m);
  ASSERT_TRUE(r.completed) << r.failure;
  const double A = h * h, L1 = 2 * le, L2 = 2 * le;
  const double joint = F * L1 / (E1 * A), tip = joint + F * L2 / (E2 * A);
  std::printf("two-material bar on shared nodes: joint %.6e m (series %.6e), tip %.6e m (%.6e)\n",
              channel(m, r, "joint_dx").back(), joint, channel(m, r, "tip_dx").back(), tip);
  EXPECT_NEAR_REL(channel(m, r, "joint_dx").back(), joint, 2e-3, 0.0);
  EXPECT_NEAR_REL(channel(m, r, "tip_dx").back(), tip, 2e-3, 0.0);
}

TEST(SolidsEngineSharedNodes, ErrorsPointAtTheSharingSolid) {
  const std::string first =
      "[[solid]]\nname = \"a\"\nmaterial = { type = \"elastic\", density = 1.0, E = 1.0, nu = 0.3 "
      "}\n[solid.box]\nsize = [1.0, 1.0, 1.0]\n";
  auto second = [](const std::string& of, double x) {
    return fmt::format(
        "[[solid]]\nname = \"b\"\nnodes_of = \"{}\"\nmaterial = {{ type = \"elastic\", density = "
        "1.0, E = 1.0, nu = 0.3 }}\nnodes = [[1, {}, 0.0, 0.0], [2, 1.0, 0.0, 0.0], [4, 1.0, 1.0, "
        "0.0], [3, 0.0, 1.0, 0.0], [5, 0.0, 0.0, 1.0], [6, 1.0, 0.0, 1.0], [8, 1.0, 1.0, 1.0], "
        "[7, 0.0, 1.0, 1.0]]\nelements = [[1, 1, 2, 4, 3, 5, 6, 8, 7]]\n",
        of, x);
  };
  // the box's node ids: 1 + i + 2 (j + 2 k)
  EXPECT_EQ(errorOf(std::string(kHead) + first + second("a", 0.0)), "(no error)");
  auto e = errorOf(std::string(kHead) + first + second("c", 0.0));
  EXPECT_NE(e.find("test.toml:11:12: error: solid 'b': nodes_of: solid 'c' is not defined before"),
            std::string::npos)
      << e;
  e = errorOf(std::string(kHead) + second("a", 0.0) + first);
  EXPECT_NE(e.find("solid 'b': nodes_of: solid 'a' is not defined before this one"),
            std::string::npos)
      << e;
  e = errorOf(std::string(kHead) + first + second("a", 0.25));
  EXPECT_NE(e.find("solid 'b': node 1 is at (0.25, 0, 0) m, node 1 of solid 'a' at (0, 0, 0) m"),
            std::string::npos)
      << e;
}

// ------------------------------------------------------------------------------ errors ----

TEST(SolidsEngineErrors, PointAtTheInput) {
  // line 6 col 1: the material table's unknown parameter
  auto e = errorOf(
      std::string(kHead) +
      "[[solid]]\nname = \"b\"\n[solid.box]\nsize = [1.0, 1.0, 1.0]\n[solid.material]\ntype = "
      "\"mooney_rivlin\"\ndensity = 1.0\nc10 = 1.0\nc11 = 2.0\n");
  EXPECT_NE(
      e.find("test.toml:12:7: error: material 'b': unknown parameter 'c11' for type mooney_rivlin"),
      std::string::npos)
      << e;
  e = errorOf(std::string(kHead) +
              "[[solid]]\nname = \"b\"\nmaterial = { type = \"elastic\", density = 1.0, E = 1.0, "
              "nu = 0.5 }\n[solid.box]\nsize = [1.0, 1.0, 1.0]\n");
  EXPECT_NE(e.find("test.toml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("'nu'"), std::string::npos) << e;
  e = errorOf(std::string(kHead) +
              "[[solid]]\nname = \"b\"\nmaterial = { type = \"elastic\", density = 1.0, E = 1.0, "
              "nu = 0.3 }\nformulation = \"full\"\n[solid.box]\nsize = [1.0, 1.0, 1.0]\n");
  EXPECT_NE(
      e.find("test.toml:7:15: error: solid 'b': 'formulation' has an unknown value, got \"full\""),
      std::string::npos)
      << e;
  const std::string block =
      "[[solid]]\nname = \"b\"\nmaterial = { type = \"elastic\", density = 1.0, E = 1.0, nu = 0.3 "
      "}\n[solid.box]\nsize = [1.0, 1.0, 1.0]\n";
  e = errorOf(std::string(kHead) + block + "[[node_set]]\nname = \"s\"\nsolid = \"b\"\nx = 2.0\n");
  EXPECT_NE(e.find("test.toml:9:1: error: node set 's': selects no node"), std::string::npos) << e;
  e = errorOf(std::string(kHead) + block +
              "[[contact]]\nname = \"c\"\nslave = \"nobody\"\nmaster = { type = \"plane\", point = "
              "[0.0, 0.0, 0.0], normal = [0.0, 0.0, 1.0] }\n");
  EXPECT_NE(e.find("test.toml:11:9: error: contact 'c': slave 'nobody' is not a node set or solid"),
            std::string::npos)
      << e;
  e = errorOf(std::string(kHead) + block +
              "[[channel]]\nname = \"s\"\nkind = \"solid\"\nsolid = \"b\"\nelement = 99\nquantity "
              "= \"sxx\"\n");
  EXPECT_NE(e.find("test.toml:9:1: error: channel 's': solid 'b' has no element 99"),
            std::string::npos)
      << e;
  e = errorOf(
      std::string(kHead) + block +
      "[[channel]]\nname = \"s\"\nkind = \"contact\"\ncontact = \"b\"\nquantity = \"force\"\n");
  EXPECT_NE(e.find("channel 's': contact 'b' is unknown"), std::string::npos) << e;
  e = errorOf(std::string(kHead) + block + "[[tie]]\nnodes = \"b\"\nbody = \"x\"\n");
  EXPECT_NE(e.find("test.toml:9:1: error: tie 'b->x': node set 'b' is unknown"), std::string::npos)
      << e;
  e = errorOf(std::string(kHead) +
              "[[solid]]\nname = \"b\"\nmaterial = { type = \"elastic\", density = 1.0, E = 1.0, "
              "nu = 0.3 }\n"
              "nodes = [[1, 0.0, 0.0, 0.0]]\nelements = [[1, 1, 2, 3, 4, 5, 6, 7, 8]]\n");
  EXPECT_NE(e.find("test.toml:8:20: error: solid 'b': element 1: node 2 is not defined"),
            std::string::npos)
      << e;
  e = errorOf(std::string(kHead) + block +
              "[[curve]]\nname = \"k\"\nquantity = \"length\"\npoints = [[0.0, 0.0], [1.0, 1.0]]\n"
              "[[contact]]\nname = \"c\"\nslave = \"b\"\nmaster = { type = \"plane\", point = "
              "[0.0, 0.0, 0.0], normal = [0.0, 0.0, 1.0] }\n"
              "penalty = { curve = \"k\" }\n");
  EXPECT_NE(e.find("contact 'c': penalty curve: curve 'k' holds a length"), std::string::npos) << e;
}

}  // namespace
}  // namespace necksim::test
