// Cost of the solid and contact kernels: ns per hexahedron-step for each formulation and
// material, and ns per contact-node-step (node-to-surface with the bucket search, and node to
// an analytic ellipsoid); and the same through the engine's step() (BM_Engine*: scenario ->
// compile -> step, everything a run does per step). Run: build/release/bench/bench_solids
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <fmt/format.h>

#include "contact/node_to_surface.hpp"
#include "dynamics/integrator.hpp"
#include "io/scenario_reader.hpp"
#include "model/compile.hpp"
#include "solids/hex8.hpp"
#include "solids/mesh.hpp"

namespace {

using namespace necksim;

solids::MaterialParams material(int kind) {
  solids::MaterialParams p;
  p.density = 1100.0;
  const SourceLoc loc{"<bench>", 0, 0};
  switch (kind) {
    case 0:
      p.kind = solids::MaterialKind::Elastic;
      p.youngs = 1e7;
      p.poisson = 0.3;
      break;
    case 1:
      p.kind = solids::MaterialKind::NeoHookean;
      p.shear = 1e5;
      p.bulk = 5e6;
      break;
    case 2: {
      p.kind = solids::MaterialKind::NeoHookean;
      p.shear = 1e5;
      p.bulk = 5e6;
      const std::vector<double> g = {0.3, 0.2, 0.1}, tau = {1e-3, 1e-2, 1e-1};
      solids::setPronySeries(p, g, tau, loc, "visco");
      break;
    }
    case 3:
      p.kind = solids::MaterialKind::FibreAnnulus;
      p.c10 = 5e4;
      p.bulk = 5e6;
      p.k1 = 1e6;
      p.k2 = 2.0;
      p.fibre_angle = 0.5;
      break;
    default: {
      // the VIVA+ annulus ground substance (docs/model/fe-discs.md): 4 the Hill foam alone,
      // 5 as the matrix of fibre_annulus (the FE discs' annulus)
      const std::vector<double> C = {0.115e6, 2.101e6, -0.893e6}, b = {4.0, -1.0, -2.0};
      p.kind = kind == 4 ? solids::MaterialKind::HillFoam : solids::MaterialKind::FibreAnnulus;
      solids::setFoamSeries(p, C, b, loc, "foam");
      p.foam_n = 2.0;
      if (kind == 5) {
        p.k1 = 1e6;
        p.k2 = 2.0;
        p.fibre_angle = 0.5;
      }
      break;
    }
  }
  solids::finalizeMaterial(p, loc, "bench");
  return p;
}

const char* kMaterialNames[] = {"elastic",       "neo_hookean", "visco_neo_hookean_3prony",
                                "fibre_annulus", "hill_foam",   "fibre_annulus_hill_foam"};

// args: formulation (0 one-point stiffness HG, 1 one-point viscous HG, 2 selective-reduced),
// material
void BM_Hex8Step(benchmark::State& state) {
  const int form = static_cast<int>(state.range(0));
  const int mat_kind = static_cast<int>(state.range(1));
  solids::BoxMeshSpec spec;
  spec.nx = spec.ny = spec.nz = 16;
  spec.size = {0.08, 0.08, 0.08};
  spec.distortion = 0.2;
  const solids::HexMesh mesh = solids::boxHexMesh(spec);
  solids::Hex8Params hp;
  hp.formulation =
      form == 2 ? solids::Hex8Formulation::SelectiveReduced : solids::Hex8Formulation::OnePoint;
  hp.hourglass = form == 1 ? solids::HourglassForm::Viscous : solids::HourglassForm::Stiffness;
  const solids::MaterialParams mat = material(mat_kind);
  std::vector<solids::Hex8Reference> ref(mesh.numElements());
  std::vector<solids::Hex8GaussReference> gauss(form == 2 ? mesh.numElements() : 0);
  for (std::size_t e = 0; e < mesh.numElements(); ++e) {
    double X[8][3];
    mesh.elementCoords(e, X);
    solids::hex8Precompute(X, ref[e], form == 2 ? &gauss[e] : nullptr);
  }
  std::mt19937 rng(1);
  std::vector<double> x = mesh.coords, v(x.size()), f(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] *= 1.02;
    x[k] += 1e-4 * (static_cast<double>(rng()) / 4294967295.0 - 0.5);
    v[k] = 0.1 * (static_cast<double>(rng()) / 4294967295.0 - 0.5);
  }
  std::vector<double> history(mesh.numElements() * solids::hex8HistorySize(hp, mat), 0.0);
  const solids::Hex8Block block{&hp, &mat, mesh.connectivity, ref, gauss, {}};
  solids::Hex8BlockTotals totals;
  for (auto _ : state) {
    solids::hex8BlockInternalForces(block, x.data(), v.data(), 1e-7,
                                    history.empty() ? nullptr : history.data(), f.data(), totals);
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
  const auto n = static_cast<double>(mesh.numElements());
  state.counters["s_per_hex"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(form == 2
                                 ? "selective-reduced"
                                 : (form == 1 ? "1-point viscous HG" : "1-point stiffness HG")) +
                 ", " + kMaterialNames[mat_kind]);
}
BENCHMARK(BM_Hex8Step)->ArgsProduct({{0, 1, 2}, {0, 1, 2, 3, 4, 5}})->Unit(benchmark::kMillisecond);

// Node-to-surface: the top skin of a plate as master, a second plate's bottom nodes as slaves
// lying 0.1 element sizes inside it (every slave in contact). Search rebuilt every 100 steps.
void BM_ContactNodeToSurfaceStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  solids::BoxMeshSpec lower;
  lower.nx = lower.ny = n;
  lower.size = {1.0, 1.0, 0.05};
  solids::HexMesh mesh = solids::boxHexMesh(lower);
  const std::size_t base = mesh.numNodes();
  std::vector<int> slaves;
  const double h = 1.0 / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {  // slave grid offset by half an element, 0.1 h below the top
      slaves.push_back(static_cast<int>(mesh.numNodes()));
      mesh.node_ids.push_back(static_cast<long>(mesh.numNodes()) + 1);
      for (double c : {(i + 0.5) * h * 0.999, (j + 0.5) * h * 0.999, 0.05 - 0.1 * h})
        mesh.coords.push_back(c);
    }
  const auto skin = solids::boundaryFaces(mesh);
  contact::NodeToSurfaceSpec cs;
  const std::vector<double> bulk = {1e7};
  std::vector<solids::BoundaryFace> top;
  for (const auto& f : skin)
    if (f.local_face == 1) top.push_back(f);
  contact::segmentsFromSkin(mesh, top, bulk, 0.1, cs.segments, cs.segment_stiffness);
  cs.slave_nodes = slaves;
  cs.params.friction = contact::FrictionLaw::ElasticSpring;
  cs.params.mu_static = cs.params.mu_dynamic = 0.3;
  cs.params.damping_ratio = 0.1;
  cs.schedule = contact::SearchSchedule{100, 0.2 * h};
  contact::NodeToSurfaceWorkspace ws;
  std::vector<contact::ContactPointState> st(slaves.size());
  std::vector<double> x = mesh.coords, v(x.size(), 0.0), m(mesh.numNodes(), 0.01), f(x.size(), 0.0);
  for (std::size_t k = 3 * base; k < x.size(); k += 3) v[k] = 0.01;
  contact::ContactTotals totals;
  for (auto _ : state) {
    contact::nodeToSurfaceStep(cs, ws, st, x.data(), v.data(), m.data(), 1e-6, f.data(), totals);
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["s_per_node"] = benchmark::Counter(
      static_cast<double>(slaves.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["active"] = totals.active;
}
BENCHMARK(BM_ContactNodeToSurfaceStep)->Arg(16)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);

// Search rebuild alone (grid + candidate lists), to show the about-linear growth with N.
void BM_ContactSearchRebuild(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double s = 1.0 / n;
  std::vector<contact::Aabb> boxes(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  std::vector<Vec3> pts(boxes.size());
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const Vec3 c(u(rng), u(rng), 0.01 * u(rng));
    boxes[k].add(c - Vec3::Constant(0.6 * s));
    boxes[k].add(c + Vec3::Constant(0.6 * s));
    pts[k] = Vec3(u(rng), u(rng), 0.01 * u(rng));
  }
  contact::BucketGrid grid;
  std::vector<std::pair<int, int>> pairs;
  for (auto _ : state) {
    grid.build(boxes);
    contact::bucketCandidates(grid, pts, pairs);
    benchmark::DoNotOptimize(pairs.data());
  }
  state.counters["s_per_node"] = benchmark::Counter(
      static_cast<double>(pts.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ContactSearchRebuild)->Arg(32)->Arg(128)->Arg(512)->Unit(benchmark::kMillisecond);

// One node against a rigid ellipsoid (head-like semi-axes), with friction.
void BM_ContactNodeToEllipsoid(benchmark::State& state) {
  contact::PenaltyParams p;
  p.stiffness = 1e5;
  p.friction = contact::FrictionLaw::ElasticSpring;
  p.mu_static = p.mu_dynamic = 0.3;
  contact::Ellipsoid e;
  e.semi_axes = Vec3(0.09, 0.075, 0.11);
  e.rotation = Eigen::AngleAxisd(0.3, Vec3::UnitY()).toRotationMatrix();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> pts(1024);
  for (auto& q : pts)
    q = e.centre +
        e.rotation * Vec3(u(rng), u(rng), u(rng)).normalized().cwiseProduct(e.semi_axes) * 0.999;
  std::vector<contact::ContactPointState> st(pts.size());
  contact::NodeContact nc;
  for (auto _ : state) {
    for (std::size_t k = 0; k < pts.size(); ++k) {
      contact::nodeToEllipsoid(p, pts[k], Vec3(0.01, 0, 0), 0.01, e, Vec3::Zero(), Vec3::Zero(),
                               1e-6, st[k], nc);
      benchmark::DoNotOptimize(nc);
    }
  }
  state.counters["s_per_node"] = benchmark::Counter(
      static_cast<double>(pts.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ContactNodeToEllipsoid)->Unit(benchmark::kMicrosecond);

// --- through the engine --------------------------------------------------------------------

necksim::Model engineModel(const std::string& toml) {
  return necksim::compile(necksim::io::readScenarioString(toml, "bench.toml"));
}

// A vibrating n x n x n neo-Hookean block (0.1 m, bottom fixed, initial velocity 1 m/s along x):
// one step() of the engine per iteration, reported per hexahedron.
void BM_EngineHexStep(benchmark::State& state) {
  const int form = static_cast<int>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  const char* forms[3] = {"formulation = \"one_point\"\nhourglass = \"stiffness\"",
                          "formulation = \"one_point\"\nhourglass = \"viscous\"",
                          "formulation = \"selective_reduced\""};
  const necksim::Model m = engineModel(fmt::format(R"(format_version = 1
[simulation]
end_time = 1.0
output_interval = 1e-3
[[solid]]
name = "block"
{}
material = {{ type = "neo_hookean", density = 1100.0, mu = 1.0e5, kappa = 5.0e6 }}
velocity = [1.0, 0.0, 0.0]
[solid.box]
nx = {}
ny = {}
nz = {}
size = [0.1, 0.1, 0.1]
distortion = 0.2
[[node_set]]
name = "base"
solid = "block"
z = 0.0
[[motion]]
target = "base"
others = "fixed"
)",
                                                   forms[form], n, n, n));
  necksim::State s = necksim::makeState(m);
  necksim::initialize(m, s);
  for (auto _ : state) {
    necksim::step(m, s);
    benchmark::DoNotOptimize(s.node_x.data());
  }
  state.counters["s_per_hex"] = benchmark::Counter(
      static_cast<double>(n * n * n),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(form == 2
                                 ? "selective-reduced"
                                 : (form == 1 ? "1-point viscous HG" : "1-point stiffness HG")) +
                 ", neo_hookean, engine step()");
}
BENCHMARK(BM_EngineHexStep)->ArgsProduct({{0, 1, 2}, {8, 16, 24}})->Unit(benchmark::kMillisecond);

// A 32 x 32 x 2 one-point plate (0.32 x 0.32 x 0.02 m, 2048 hexahedra) under gravity, with a
// contact of 1089 slave nodes (contact = 1) or the same model without it (contact = 0), through
// step(); the cost per contact-node-step is the difference / 1089 (docs/solids/README.md).
// Every slave is evaluated every step (analytic masters have no search).
//  case 1: the plate's bottom nodes, held in z 10 um inside a rigid plane, slide on it at 1 m/s
//          (friction mu = 0.3): all 1089 in contact;
//  case 2: the same nodes 10 um inside the top skin of a second 32 x 32 x 2 plate fixed at its
//          base (node-to-segment with the bucket search every 100 steps, friction): all in contact;
//  case 3: the plate's top nodes against a fixed rigid sphere (R = 0.1 m) 1 mm deep, the plate's
//          bottom held in z: a few nodes in contact, all 1089 checked.
void BM_EngineContactStep(benchmark::State& state) {
  const int kind = static_cast<int>(state.range(0));
  const bool with = state.range(1) != 0;
  std::string t = R"(format_version = 1
[simulation]
end_time = 10.0
output_interval = 1e-3
gravity = [0.0, 0.0, -9.81]
[[solid]]
name = "plate"
material = { type = "neo_hookean", density = 1100.0, mu = 1.0e5, kappa = 5.0e6 }
velocity = [1.0, 0.0, 0.0]
[solid.box]
nx = 32
ny = 32
nz = 2
size = [0.32, 0.32, 0.02]
origin = [-0.16, -0.16, -1.0e-5]
[[node_set]]
name = "bottom"
solid = "plate"
z = -1.0e-5
[[node_set]]
name = "top"
solid = "plate"
z = 0.01999
[[motion]]
target = "bottom"
z = "fixed"
)";
  if (kind == 2)
    t += R"([[solid]]
name = "floor"
material = { type = "neo_hookean", density = 1100.0, mu = 1.0e5, kappa = 5.0e6 }
[solid.box]
nx = 32
ny = 32
nz = 2
size = [0.32, 0.32, 0.02]
origin = [-0.16, -0.16, -0.02]
[[node_set]]
name = "floor_base"
solid = "floor"
z = -0.02
[[motion]]
target = "floor_base"
others = "fixed"
)";
  if (kind == 3)
    t += R"([[body]]
name = "ball"
mass = 1.0
inertia = [4e-3, 4e-3, 4e-3]
position = [0.0, 0.0, 0.11899]
fixed = true
)";
  const char* contacts[4] = {
      "", R"(master = { type = "plane", point = [0.0, 0.0, 0.0], normal = [0.0, 0.0, 1.0] }
friction = { mu = 0.3 }
slave = "bottom")",
      R"(master = { type = "solid", solid = "floor" }
friction = { mu = 0.3 }
slave = "bottom")",
      R"(master = { type = "ellipsoid", body = "ball", radius = 0.1 }
slave = "top")"};
  if (with) t += fmt::format("[[contact]]\nname = \"c\"\ndamping = 0.1\n{}\n", contacts[kind]);
  const necksim::Model m = engineModel(t);
  necksim::State s = necksim::makeState(m);
  necksim::initialize(m, s);
  for (int k = 0; k < 200; ++k) necksim::step(m, s);
  for (auto _ : state) {
    necksim::step(m, s);
    benchmark::DoNotOptimize(s.node_x.data());
  }
  state.counters["active"] = s.solids.contacts.empty() ? 0 : s.solids.contacts[0].active;
  state.counters["s_per_slave"] = benchmark::Counter(
      1089.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  const char* labels[4] = {"", "plane", "skin to skin", "rigid sphere"};
  state.SetLabel(std::string(labels[kind]) +
                 (with ? ", with the contact" : ", without the contact"));
}
BENCHMARK(BM_EngineContactStep)->ArgsProduct({{1, 2, 3}, {0, 1}})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
