// Fluid cavity kernels (solids/fluid_cavity.hpp): enclosed volume and its exact gradient on
// closed surfaces of non-planar quads and polygons, invariance under rigid motion, the closed-
// surface check, and the hydraulic fluid law (p = -dW/dV, the small-change series branch).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "solids/fluid_cavity.hpp"

namespace necksim::solids {
namespace {

// unit cube [0,1]^3: nodes i + 2 j + 4 k, six outward quads
CavitySurface cube() {
  CavitySurface s;
  const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : f) s.addFace(q);
  return s;
}
std::vector<Vec3> cubeNodes() {
  std::vector<Vec3> x;
  for (int n = 0; n < 8; ++n) x.emplace_back(n & 1, (n >> 1) & 1, (n >> 2) & 1);
  return x;
}

TEST(FluidCavity, CubeVolumeIsExactAndInvariantUnderRigidMotion) {
  const CavitySurface s = cube();
  std::vector<Vec3> x = cubeNodes();
  EXPECT_NEAR(cavityVolume(s, x), 1.0, 1e-15);
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (Vec3& p : x) p = R * p + Vec3(5, -3, 2);
  EXPECT_NEAR(cavityVolume(s, x), 1.0, 1e-13);
  // reversing every face flips the sign
  CavitySurface r;
  for (size_t f = 0; f < s.numFaces(); ++f) {
    std::vector<int> face(s.nodes.begin() + s.offsets[f], s.nodes.begin() + s.offsets[f + 1]);
    std::reverse(face.begin(), face.end());
    r.addFace(face);
  }
  EXPECT_NEAR(cavityVolume(r, x), -1.0, 1e-13);
}

TEST(FluidCavity, NodeAreasShareEachFaceEqually) {
  // unit cube: every corner touches three faces and takes a quarter of each
  const std::vector<double> a = cavityNodeAreas(cube(), cubeNodes());
  ASSERT_EQ(a.size(), 8u);
  for (double ai : a) EXPECT_NEAR(ai, 0.75, 1e-15);
}

TEST(FluidCavity, GradientIsTheExactDerivativeOnADistortedSurface) {
  const CavitySurface s = cube();
  std::vector<Vec3> x = cubeNodes();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (Vec3& p : x) p += Vec3(u(rng), u(rng), u(rng));  // warped (non-planar) quads
  std::vector<Vec3> g(8);
  const double V = cavityVolume(s, x, g);
  EXPECT_GT(V, 0.3);
  const double h = 1e-6;
  for (size_t n = 0; n < 8; ++n)
    for (int d = 0; d < 3; ++d) {
      std::vector<Vec3> xp = x, xm = x;
      xp[n](d) += h;
      xm[n](d) -= h;
      const double fd = (cavityVolume(s, xp) - cavityVolume(s, xm)) / (2 * h);
      EXPECT_NEAR(g[n](d), fd, 1e-9) << "node " << n << " dir " << d;
    }
  // a closed surface: no net force and no net moment from a uniform pressure
  Vec3 sum = Vec3::Zero(), moment = Vec3::Zero();
  for (size_t n = 0; n < 8; ++n) {
    sum += g[n];
    moment += x[n].cross(g[n]);
  }
  EXPECT_LT(sum.norm(), 1e-14);
  EXPECT_LT(moment.norm(), 1e-14);
}

TEST(FluidCavity, PlanarPolygonCapsKeepTheirAreaAndCentroid) {
  // a prism over a regular 12-gon of circumradius 1, height 2: caps as single 12-node faces
  const int n = 12;
  std::vector<Vec3> x;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      x.emplace_back(std::cos(a), std::sin(a), 2.0 * k);
    }
  CavitySurface s;
  std::vector<int> bottom, top;
  for (int i = 0; i < n; ++i) {
    bottom.push_back(n - 1 - i);  // clockwise seen from above = counter-clockwise from below
    top.push_back(n + i);
    s.addFace(std::vector<int>{i, (i + 1) % n, n + (i + 1) % n, n + i});
  }
  s.addFace(bottom);
  s.addFace(top);
  EXPECT_FALSE(checkClosedSurface(s).has_value());
  const double area = 0.5 * n * std::sin(2 * std::numbers::pi / n);
  std::vector<Vec3> g(x.size());
  EXPECT_NEAR(cavityVolume(s, x, g), 2.0 * area, 1e-13);
  // dV/dz summed over the top ring is the cap's area (the vertical side quads add nothing)
  double top_z = 0;
  for (int i = 0; i < n; ++i) top_z += g[static_cast<size_t>(n + i)].z();
  EXPECT_NEAR(top_z, area, 1e-13);
}

TEST(FluidCavity, ClosedSurfaceCheckNamesTheDefect) {
  using Kind = SurfaceDefect::Kind;
  EXPECT_FALSE(checkClosedSurface(cube()).has_value());
  CavitySurface open;
  const CavitySurface c = cube();
  for (size_t f = 0; f < 5; ++f)
    open.addFace(
        std::vector<int>(c.nodes.begin() + c.offsets[f], c.nodes.begin() + c.offsets[f + 1]));
  ASSERT_TRUE(checkClosedSurface(open).has_value());
  EXPECT_EQ(checkClosedSurface(open)->kind, Kind::OpenEdge);
  CavitySurface flipped = open;
  flipped.addFace(std::vector<int>{1, 5, 7, 3});  // the sixth face, inward
  ASSERT_TRUE(checkClosedSurface(flipped).has_value());
  EXPECT_EQ(checkClosedSurface(flipped)->kind, Kind::InconsistentOrientation);
  CavitySurface small;
  small.addFace(std::vector<int>{0, 1});
  EXPECT_EQ(checkClosedSurface(small)->kind, Kind::FaceTooSmall);
  CavitySurface repeated;
  repeated.addFace(std::vector<int>{0, 1, 0});
  EXPECT_EQ(checkClosedSurface(repeated)->kind, Kind::RepeatedNode);
  const auto name = [](int i) { return "n" + std::to_string(i); };
  EXPECT_NE(checkClosedSurface(open)->describe(name).find("not closed"), std::string::npos);
}

TEST(FluidCavity, PressureIsMinusTheEnergyDerivative) {
  const double K = 2.0e9, V0 = 1e-6;
  EXPECT_EQ(fluidEnergy(K, V0, V0), 0.0);
  EXPECT_NEAR(fluidPressure(K, V0, 0.5 * V0), K * std::log(2.0), 1e-6);
  for (double r : {0.3, 0.9, 0.995, 0.99999, 1.0 + 1e-7, 1.004, 1.2, 3.0}) {
    const double V = r * V0, h = 1e-7 * V0;
    const double dW = (fluidEnergy(K, V0, V + h) - fluidEnergy(K, V0, V - h)) / (2 * h);
    EXPECT_NEAR(dW, -fluidPressure(K, V0, V), 1e-6 * K * std::max(1e-3, std::abs(r - 1)))
        << "V/V0 = " << r;
    EXPECT_GE(fluidEnergy(K, V0, V), 0.0);
  }
  // the series branch (|V/V0 - 1| < 1e-2) meets the closed form at the switch
  for (double e : {0.00999999, -0.00999999}) {
    const double closed = K * V0 * ((1 + e) * std::log1p(e) - e);
    EXPECT_NEAR(fluidEnergy(K, V0, (1 + e) * V0), closed, 1e-9 * closed);
  }
  // small changes: W = K V0 e^2 / 2 to leading order, with no cancellation
  EXPECT_NEAR(fluidEnergy(K, V0, (1 + 1e-9) * V0), 0.5 * K * V0 * 1e-18,
              1e-6 * 0.5 * K * V0 * 1e-18);
}

TEST(FluidCavity, StableStepOfTheRankOnePressureMode) {
  // one free node of mass m moving along the gradient g: k = K |g|^2 / V, dt = 2 sqrt(m / k)
  const double K = 1e6, V = 1e-6, g2 = 1e-8, mass = 1e-3;
  EXPECT_NEAR(fluidCavityStableStep(K, V, g2 / mass), 2 * std::sqrt(mass / (K * g2 / V)), 1e-15);
  EXPECT_TRUE(std::isinf(fluidCavityStableStep(K, V, 0.0)));
}

}  // namespace
}  // namespace necksim::solids
