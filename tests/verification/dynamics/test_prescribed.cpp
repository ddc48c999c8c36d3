// Verification of prescribed motion: acceleration curves integrate exactly to their velocity and
// displacement; the three-point drive reproduces a known rigid rotation; reactions and their work.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/prescribed.hpp"
#include "support/approx.hpp"
#include "support/scenario.hpp"

using namespace necksim;

TEST(PrescribedMotion, AccelerationCurveIntegratesExactly) {
  // a(t): 0 at 0, 50 at 0.02, -20 at 0.05, 0 at 0.08 (m/s^2), global x of a body, others fixed
  const Model m = test::modelFromToml(R"(
format_version = 1
[simulation]
end_time = 0.1
dt = 1.7e-4
[[curve]]
name = "a"
quantity = "acceleration"
points = [[0.0, 0.0], [0.02, 50.0], [0.05, -20.0], [0.08, 0.0]]
[[body]]
name = "sled"
mass = 10.0
inertia = [1.0, 1.0, 1.0]
velocity = [1.5, 0.0, 0.0]
[[motion]]
target = "sled"
x = { acceleration = "a" }
others = "fixed"
)");
  State s = makeState(m);
  initialize(m, s);
  const LoadCurve& a = m.curves[0];
  double max_dv = 0, max_dx = 0, max_da = 0;
  while (s.time < 0.1 - 1e-12) {
    step(m, s);
    const double t = s.time;
    const double v = 1.5 + a.integral(t) - a.integral(0.0);
    const double x = 1.5 * t + a.doubleIntegral(t) - a.doubleIntegral(0.0) - a.integral(0.0) * t;
    max_dv = std::max(max_dv, std::abs(s.body_v[0].x() - v));
    max_dx = std::max(max_dx, std::abs(s.body_x[0].x() - x));
    max_da = std::max(max_da, std::abs(s.body_a[0].x() - a.value(t)));
  }
  EXPECT_LT(max_dv, 1e-9);
  EXPECT_LT(max_dx, 1e-9);
  EXPECT_LT(max_da, 1e-9);
  // hand check of the exact integral: velocity gain over the pulse = area = 0.5*0.02*50 + ...
  const double area =
      0.5 * 0.02 * 50 + 0.5 * (50 - 20) * 0.03 * 0 + (0.5 * 0.03 * (50 + -20)) + 0.5 * 0.03 * -20;
  EXPECT_NEAR(s.body_v[0].x() - 1.5, area, 1e-12);
}

TEST(PrescribedMotion, ThreePointDriveReproducesRigidRotation) {
  // Three points of a body follow a rigid rotation of 0.4 rad about y through the point c at
  // constant rate w = 4 rad/s plus a translation along x at 2 m/s. Their displacement curves are
  // sampled from the exact motion; the body must follow the same rigid motion.
  const Vec3 c(0.1, 0.0, 0.5);
  const std::array<Vec3, 3> p0 = {Vec3(0.0, 0.0, 0.4), Vec3(0.0, 0.05, 0.2), Vec3(0.12, 0.0, 0.3)};
  const double w = 4.0, T = 0.1;
  auto exact = [&](const Vec3& p, double t) {
    const Mat3 R = Eigen::AngleAxisd(w * t, Vec3::UnitY()).toRotationMatrix();
    return Vec3(c + R * (p - c) + Vec3(2.0 * t, 0, 0));
  };
  std::string curves;
  const int n = 2001;  // fine sampling: piecewise-linear between samples
  for (int i = 0; i < 3; ++i)
    for (int k : {0, 2}) {
      curves += fmt::format("[[curve]]\nname = \"p{}{}\"\nquantity = \"length\"\npoints = [", i,
                            "xyz"[k]);
      for (int j = 0; j < n; ++j) {
        const double t = T * j / (n - 1);
        curves +=
            fmt::format("[{:.17g}, {:.17g}],", t,
                        exact(p0[static_cast<size_t>(i)], t)(k) - p0[static_cast<size_t>(i)](k));
      }
      curves += "]\n";
    }
  std::string toml = fmt::format(R"(
format_version = 1
[simulation]
end_time = {}
dt = 5e-5
{}
[[body]]
name = "torso"
mass = 30.0
inertia = [1.0, 0.8, 0.5]
position = [0.05, 0.0, 0.3]
velocity = [2.0, 0.0, 0.0]
angular_velocity = [0.0, 4.0, 0.0]
[[site]]
name = "t1"
body = "torso"
global_position = [{}, {}, {}]
[[site]]
name = "t6"
body = "torso"
global_position = [{}, {}, {}]
[[site]]
name = "st"
body = "torso"
global_position = [{}, {}, {}]
[[three_point_motion]]
body = "torso"
points = [ {{ site = "t1", x = {{ displacement = "p0x" }}, z = {{ displacement = "p0z" }} }},
           {{ site = "t6", x = {{ displacement = "p1x" }}, z = {{ displacement = "p1z" }} }},
           {{ site = "st", x = {{ displacement = "p2x" }}, z = {{ displacement = "p2z" }} }} ]
)",
                                 T, curves, p0[0].x(), p0[0].y(), p0[0].z(), p0[1].x(), p0[1].y(),
                                 p0[1].z(), p0[2].x(), p0[2].y(), p0[2].z());
  const Model m = test::modelFromToml(toml);
  State s = makeState(m);
  initialize(m, s);
  while (s.time < T - 1e-12) step(m, s);
  const double t = s.time;
  const Mat3 R_exact = Eigen::AngleAxisd(w * t, Vec3::UnitY()).toRotationMatrix();
  const Mat3 R_body = (s.body_q[0] * m.bodies.q0[0].conjugate()).toRotationMatrix();
  EXPECT_LT((R_body - R_exact).norm(), 1e-9);
  EXPECT_LT((s.body_x[0] - exact(Vec3(0.05, 0.0, 0.3), t)).norm(), 1e-9);
  // angular velocity from the point velocities: the slopes of the sampled displacement curves are
  // chord velocities, off by up to (segment length) x (centripetal acceleration) ~ 2.5e-4 m/s
  EXPECT_NEAR((s.body_R[0] * s.body_w[0] - Vec3(0, w, 0)).norm(), 0.0, 1e-3);
}

TEST(PrescribedMotion, RigidFitIsExactForRigidInput) {
  const std::array<Vec3, 3> p0 = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 2, 1)};
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 d(0.3, -0.2, 1.0);
  std::array<Vec3, 3> p;
  for (size_t i = 0; i < 3; ++i) p[i] = R * p0[i] + d;
  Mat3 Rf;
  Vec3 c0, c;
  prescribed::fitRigid(p0, p, Rf, c0, c);
  EXPECT_LT((Rf - R).norm(), 1e-12);
  EXPECT_LT((c - (R * c0 + d)).norm(), 1e-12);
}

TEST(PrescribedMotion, ReactionWorkClosesTheEnergyBalance) {
  // A driven base shakes a mass on a spring: the work of the drive's reaction must equal the
  // change of kinetic + stored energy.
  const Model m = test::modelFromToml(R"(
format_version = 1
[simulation]
end_time = 0.5
dt = 1e-5
gravity = [0.0, 0.0, -9.81]
[[curve]]
name = "a"
quantity = "acceleration"
points = [[0.0, 0.0], [0.05, 30.0], [0.1, 0.0], [0.15, -30.0], [0.2, 0.0]]
[[body]]
name = "base"
mass = 5.0
inertia = [0.1, 0.1, 0.1]
[[node]]
name = "m"
mass = 1.0
position = [0.0, 0.0, 0.3]
[[spring]]
name = "k"
a = "base"
b = "m"
stiffness = 2000.0
damping = 1.0
[[motion]]
target = "base"
x = { acceleration = "a" }
others = "fixed"
)");
  State s = makeState(m);
  initialize(m, s);
  while (s.time < 0.5 - 1e-9) step(m, s);
  EXPECT_GT(std::abs(s.energy.external_work), 0.1);
  EXPECT_LT(std::abs(s.energy.error()) / s.energy.scale, 1e-4);
}

TEST(PrescribedMotion, AnExplicitFreeTranslationStaysFreeWithOthersFixed) {
  // others = "fixed" holds x, y and the rotations; z = "free" falls under gravity: z = -g t^2 / 2
  const Model m = test::modelFromToml(R"(
format_version = 1
[simulation]
end_time = 0.5
dt = 1e-4
gravity = [3.0, 0.0, -9.81]
[[body]]
name = "b"
mass = 1.0
inertia = [1.0e-2, 1.0e-2, 1.0e-2]
[[motion]]
target = "b"
others = "fixed"
z = "free"
)");
  State s = makeState(m);
  initialize(m, s);
  while (s.time < 0.5 - 1e-9) step(m, s);
  EXPECT_NEAR(s.body_x[0].z(), -0.5 * 9.81 * 0.25, 1e-9);
  EXPECT_NEAR(s.body_x[0].x(), 0.0, 1e-12);  // held although gravity pulls along x
  EXPECT_NEAR(s.body_w[0].norm(), 0.0, 1e-12);
}
