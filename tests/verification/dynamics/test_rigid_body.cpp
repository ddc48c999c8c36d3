// Verification of the rigid-body integrator: torque-free asymmetric body (intermediate-axis flip)
// conserves kinetic energy and angular momentum; an axisymmetric body precesses at the closed-form
// rate; a full (non-diagonal) inertia tensor is handled through its principal axes.
#include <gtest/gtest.h>

#include <cmath>

#include "support/approx.hpp"
#include "support/scenario.hpp"

using namespace necksim;

namespace {
Vec3 angularMomentum(const Model& m, const State& s, size_t b) {
  return s.body_R[b] * m.bodies.inertia[b].cwiseProduct(s.body_w[b]);
}
}  // namespace

TEST(TorqueFreeBody, IntermediateAxisFlipConservesEnergyAndMomentum) {
  const Model m = test::modelFromToml(R"(
format_version = 1
[simulation]
end_time = 20.0
dt = 2e-5
[[body]]
name = "b"
mass = 1.0
inertia = [1.0e-3, 2.0e-3, 3.0e-3]
angular_velocity_body = [0.01, 10.0, 0.0]
)");
  State s = makeState(m);
  initialize(m, s);
  const double E0 = s.energy.kinetic;
  const Vec3 L0 = angularMomentum(m, s, 0);
  double max_dE = 0, max_dL = 0;
  int flips = 0;
  double prev_wy = s.body_w[0].y();
  while (s.time < 20.0 - 1e-9) {
    step(m, s);
    max_dE = std::max(max_dE, std::abs(s.energy.kinetic - E0) / E0);
    max_dL = std::max(max_dL, (angularMomentum(m, s, 0) - L0).norm() / L0.norm());
    const double wy = s.body_w[0].y();
    if ((wy > 0) != (prev_wy > 0)) ++flips;
    prev_wy = wy;
  }
  EXPECT_LT(max_dE, 1e-6);
  EXPECT_LT(max_dL, 1e-6);
  EXPECT_GE(flips, 2) << "the intermediate axis must flip within 20 s";
}

TEST(TorqueFreeBody, SymmetricBodyPrecessionRate) {
  // I1 = I2 = 3e-3, I3 = 5e-3: body-frame omega precesses about e3 at (I3 - I1)/I1 * w3.
  const Model m = test::modelFromToml(R"(
format_version = 1
[simulation]
end_time = 2.0
dt = 1e-5
[[body]]
name = "top"
mass = 1.0
inertia = [3.0e-3, 3.0e-3, 5.0e-3]
angular_velocity_body = [1.0, 0.0, 4.0]
)");
  State s = makeState(m);
  initialize(m, s);
  const double rate = (5.0 - 3.0) / 3.0 * 4.0;  // 2.667 rad/s
  // principal axes may be any rotation about e3 for I1 = I2: compare the angle of (wx, wy)
  auto angle = [&]() {
    const Vec3 wu = m.bodies.user_from_principal[0] * s.body_w[0];
    return std::atan2(wu.y(), wu.x());
  };
  const double a0 = angle();
  double unwrapped = 0, prev = a0;
  while (s.time < 2.0 - 1e-9) {
    step(m, s);
    const double a = angle();
    unwrapped += wrapAngle(a - prev);
    prev = a;
  }
  // Euler: dw1/dt = -Omega w2, dw2/dt = +Omega w1 with Omega = (I3-I1)/I1 w3: (w1, w2) turns at
  // +Omega
  EXPECT_NEAR_REL(unwrapped, rate * 2.0, 1e-6, 0.0);
}

TEST(RigidBody, FullInertiaTensorUsesPrincipalAxes) {
  // A box inertia rotated 30 deg about z, given as a full tensor: its free spin about the
  // principal axis with the largest moment must stay steady (no wobble).
  const double c = std::cos(kPi / 6), sn = std::sin(kPi / 6);
  Mat3 R;
  R << c, -sn, 0, sn, c, 0, 0, 0, 1;
  const Mat3 I = R * Vec3(2e-3, 4e-3, 5e-3).asDiagonal() * R.transpose();
  const Vec3 spin = 3.0 * Vec3::UnitZ();
  const std::string toml = fmt::format(R"(
format_version = 1
[simulation]
end_time = 1.0
dt = 1e-4
[[body]]
name = "box"
mass = 2.0
inertia = [{}, {}, {}, {}, {}, {}]
angular_velocity = [0.0, 0.0, 3.0]
)",
                                       I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
  const Model m = test::modelFromToml(toml);
  State s = makeState(m);
  initialize(m, s);
  while (s.time < 1.0 - 1e-9) step(m, s);
  const Vec3 w_world = s.body_R[0] * s.body_w[0];
  EXPECT_NEAR((w_world - spin).norm(), 0.0, 1e-10);
  EXPECT_NEAR(s.energy.kinetic, 0.5 * 5e-3 * 9.0, 1e-12);
}

TEST(RigidBody, BodyFrameLoadActsInTheGivenBodyAxesNotThePrincipalAxes) {
  // The same rotated full tensor; a constant 2 N force along the body's own x axis at the CG.
  // The body does not turn, so it must accelerate along global x at F/m = 1 m/s^2.
  const double c = std::cos(kPi / 6), sn = std::sin(kPi / 6);
  Mat3 R;
  R << c, -sn, 0, sn, c, 0, 0, 0, 1;
  const Mat3 I = R * Vec3(2e-3, 4e-3, 5e-3).asDiagonal() * R.transpose();
  const Model m =
      test::modelFromToml(fmt::format(R"(
format_version = 1
[simulation]
end_time = 1.0
dt = 1e-4
[[curve]]
name = "one"
points = [[0.0, 1.0], [10.0, 1.0]]
[[body]]
name = "box"
mass = 2.0
inertia = [{}, {}, {}, {}, {}, {}]
[[load]]
name = "push"
target = "box"
frame = "body"
x = {{ curve = "one", scale = 2.0 }}
)",
                                      I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
  ASSERT_GT((m.bodies.user_from_principal[0].toRotationMatrix() - Mat3::Identity()).norm(), 0.1);
  State s = makeState(m);
  initialize(m, s);
  while (s.time < 1.0 - 1e-9) step(m, s);
  EXPECT_NEAR((s.body_v[0] - Vec3(1.0, 0.0, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.body_w[0].norm(), 0.0, 1e-12);
}

TEST(RigidBody, InertiaViolatingTriangleInequalityIsRejected) {
  EXPECT_THROW(test::modelFromToml(R"(
format_version = 1
[simulation]
end_time = 1.0
[[body]]
name = "bad"
mass = 1.0
inertia = [1.0, 1.0, 3.0]
)"),
               InputError);
}
