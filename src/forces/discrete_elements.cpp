#include "forces/discrete_elements.hpp"

#include <cmath>

#include "dynamics/kinematics.hpp"
#include "forces/laws/bushing_damping.hpp"
#include "forces/path.hpp"

namespace necksim::forces {

double musclePotential(const hill::HillParams& p, double Na, double delta) {
  double U = 0;
  if (p.passive) {
    const double eps = delta / p.L_ofib;
    if (eps > 0) {
      const double em = p.passive_strain_at_fmax, K = p.passive_shape;
      U += p.F_max * p.L_ofib *
           (K != 0.0 ? ((em / K) * std::expm1(K * eps / em) - eps) / std::expm1(K)
                     : eps * eps / (2.0 * em));
    }
  }
  if (Na != 0.0) {
    const double a = p.L_ofib * (1.0 - p.aL_opt), w = p.C_sh * p.aL_opt * p.L_ofib;
    U += Na * p.F_max * w * (0.5 * std::sqrt(kPi)) * (std::erf((delta + a) / w) - std::erf(a / w));
  }
  return U;
}

void accumulateMuscles(const Model& m, State& s, bool first) {
  const MuscleTable& M = m.muscles;
  const double ramp = m.sim.activationRamp(s.time);  // settling ramp ([simulation])
  double stored = 0, work = 0;
  for (size_t i = 0; i < M.size(); ++i) {
    const size_t p = static_cast<size_t>(M.path[i]);
    const PathKinematics k = pathKinematics(s, m.paths, p);
    const hill::HillParams& hp = M.params[i];
    // closed loop: the activation its controller drives (forces/controllers.hpp)
    const std::int32_t fb = M.feedback[i];
    const double Na = (fb < 0 ? activation::activationAt(M.activation[i], s.time)
                              : s.control.muscles[static_cast<size_t>(fb)].activation) *
                      ramp;
    const double delta = k.length - hp.L_ofib;
    const hill::HillForce f = hill::totalForce(hp, Na, delta, k.rate);
    applyPathTension(s, m.paths, p, f.total);
    if (!first) work += 0.5 * (s.muscle_force[i] + f.total) * (k.length - s.muscle_length[i]);
    const double U = f.degenerate ? 0.0 : musclePotential(hp, Na, delta);
    stored += U;
    s.muscle_length[i] = k.length;
    s.muscle_rate[i] = k.rate;
    s.muscle_force[i] = f.total;
    s.muscle_active[i] = f.active;
    s.muscle_passive[i] = f.passive;
    s.muscle_damping[i] = f.damping;
    s.muscle_activation[i] = Na;
    s.muscle_energy[i] = U;
    if (f.degenerate) s.muscle_degenerate[i] = 1;
  }
  s.energy.internal += stored;
  s.energy.work_internal += work;
}

void accumulateGeneralSprings(const Model& m, State& s, bool first) {
  const GeneralSpringTable& G = m.general_springs;
  double stored = 0, work = 0;
  for (size_t i = 0; i < G.size(); ++i) {
    const size_t p = static_cast<size_t>(G.path[i]);
    const PathKinematics k = pathKinematics(s, m.paths, p);
    const double delta = k.length - G.rest_length[i];
    if (first) s.gspring_state[i] = general_spring::initialState(G.params[i], delta);
    const general_spring::Result r =
        general_spring::evaluate(G.params[i], s.gspring_state[i], delta, k.rate);
    applyPathTension(s, m.paths, p, r.force);
    if (!first) work += r.work_increment;
    stored += r.stored_energy;
    s.gspring_state[i] = r.state;
    s.gspring_length[i] = k.length;
    s.gspring_rate[i] = k.rate;
    s.gspring_force[i] = r.force;
  }
  s.energy.internal += stored;
  s.energy.work_internal += work;
}

void accumulateLigaments(const Model& m, State& s, bool first) {
  const LigamentTable& L = m.ligaments;
  double stored = 0, work = 0;
  for (size_t i = 0; i < L.size(); ++i) {
    const size_t p = static_cast<size_t>(L.path[i]);
    const PathKinematics k = pathKinematics(s, m.paths, p);
    const double delta = k.length - L.rest_length[i];
    const ligament::Result r = ligament::evaluate(L.params[i], s.ligament_state[i], delta, k.rate);
    // failure event: the first evaluation beyond d_f (d_max then passes d_f: damage starts)
    if (L.params[i].failure && r.deflection > L.params[i].failure_deflection &&
        std::isnan(s.ligament_failure_time[i])) {
      s.ligament_failure_time[i] = s.time;
      s.ligament_failure_deflection[i] = r.deflection;
    }
    const double T = L.scale[i] * r.force;
    applyPathTension(s, m.paths, p, T);
    if (!first) work += 0.5 * (s.ligament_force[i] + T) * (k.length - s.ligament_length[i]);
    const double U = L.scale[i] * r.stored_energy;
    stored += U;
    s.ligament_state[i] = r.state;
    s.ligament_length[i] = k.length;
    s.ligament_rate[i] = k.rate;
    s.ligament_force[i] = T;
    s.ligament_static_force[i] = L.scale[i] * r.static_force;
    s.ligament_energy[i] = U;
  }
  s.energy.internal += stored;
  s.energy.work_internal += work;
}

namespace {

struct JointFrame {
  Mat3 R;  // joint axes in world (columns)
  Vec3 p;  // origin, world
  Vec3 v;  // velocity of the origin, world
  Vec3 w;  // angular velocity of the body, world
};

JointFrame jointFrame(const State& s, int body, const Vec3& offset, const Quat& frame) {
  JointFrame j;
  if (body < 0) {
    j.R = frame.toRotationMatrix();
    j.p = offset;
    j.v.setZero();
    j.w.setZero();
    return j;
  }
  const size_t b = static_cast<size_t>(body);
  j.R = s.body_R[b] * frame.toRotationMatrix();
  const Vec3 r = s.body_R[b] * offset;
  j.p = s.body_x[b] + r;
  j.w = s.body_R[b] * s.body_w[b];
  j.v = s.body_v[b] + j.w.cross(r);
  return j;
}

// Inverse of the right Jacobian of SO(3) at rotation vector psi: maps the gradient of a potential
// in rotation-vector coordinates to the conjugate moment (exact energy conservation).
Mat3 rightJacobianInverse(const Vec3& psi) {
  const double th = psi.norm();
  const Mat3 K = skew(psi);
  double c2;
  if (th < 1e-4)
    c2 = 1.0 / 12.0 + th * th / 720.0;
  else
    c2 = 1.0 / (th * th) - (1.0 + std::cos(th)) / (2.0 * th * std::sin(th));
  return Mat3::Identity() + 0.5 * K + c2 * K * K;
}

// Force of one DOF at deflection q and its potential (both zero when the DOF is off or gated).
void dofLaw(const BushingDof& d, double q, double& force, double& energy) {
  force = energy = 0;
  if (!d.active) return;
  if ((d.sign_mode < 0 && q >= 0) || (d.sign_mode > 0 && q <= 0)) return;
  if (d.has_curve) {
    force = d.scale * d.curve.value(q);
    energy = d.scale * (d.curve.integral(q) - d.curve.integral(0.0));
  } else {
    force = d.stiffness * q;
    energy = 0.5 * d.stiffness * q * q;
  }
}

bool dofGated(const BushingDof& d, double q) {
  return !d.active || (d.sign_mode < 0 && q >= 0) || (d.sign_mode > 0 && q <= 0);
}

// damping coefficient at deflection q: constant, or following the tangent stiffness
double dofDamping(const BushingDof& d, double q) {
  if (dofGated(d, q)) return 0.0;
  if (!(d.damping_reference_stiffness > 0.0)) return d.damping;
  const double k_t = d.has_curve ? d.scale * d.curve.slope(q) : d.stiffness;
  return tangentScaledDamping(d.damping, d.damping_reference_stiffness, k_t);
}

}  // namespace

void bushingDeflection(const Model& m, const State& s, size_t i, std::array<double, 6>& q,
                       std::array<double, 6>& qdot) {
  const BushingTable& B = m.bushings;
  const JointFrame a = jointFrame(s, B.body_a[i], B.offset_a[i], B.frame_a[i]);
  const JointFrame b = jointFrame(s, B.body_b[i], B.offset_b[i], B.frame_b[i]);
  const Vec3 r = b.p - a.p;
  const Vec3 d = a.R.transpose() * r;
  const Vec3 ddot = a.R.transpose() * ((b.v - a.v) - a.w.cross(r));
  const Vec3 psi = rotationVector(Quat(a.R.transpose() * b.R));
  const Vec3 ws = a.R.transpose() * (b.w - a.w);
  for (int k = 0; k < 3; ++k) {
    q[static_cast<size_t>(k)] = d(k);
    q[static_cast<size_t>(3 + k)] = psi(k);
    qdot[static_cast<size_t>(k)] = ddot(k);
    qdot[static_cast<size_t>(3 + k)] = ws(k);
  }
}

void accumulateBushings(const Model& m, State& s, bool first) {
  const BushingTable& B = m.bushings;
  double stored = 0, work = 0;
  for (size_t i = 0; i < B.size(); ++i) {
    if (s.time > B.until[i]) {  // removed: its stored energy leaves without work on the bodies
                                // (booked as dissipated)
      if (s.bushing_energy[i] != 0.0 || s.bushing_damping_power[i] != 0.0) {
        s.bushing_energy[i] = 0.0;
        s.bushing_damping_power[i] = 0.0;
        s.bushing_q[i] = {};
        s.bushing_f[i] = {};
      }
      continue;
    }
    const JointFrame a = jointFrame(s, B.body_a[i], B.offset_a[i], B.frame_a[i]);
    const JointFrame b = jointFrame(s, B.body_b[i], B.offset_b[i], B.frame_b[i]);
    const Vec3 r = b.p - a.p;
    const Vec3 d = a.R.transpose() * r;
    const Vec3 ddot = a.R.transpose() * ((b.v - a.v) - a.w.cross(r));
    const Vec3 psi = rotationVector(Quat(a.R.transpose() * b.R));
    const Vec3 ws = a.R.transpose() * (b.w - a.w);
    const auto& dof = B.dof[i];
    Vec3 F, G;  // restoring force (joint frame a) and gradient of the rotational potential
    double U = 0, P = 0;
    for (int k = 0; k < 3; ++k) {
      double f, e;
      dofLaw(dof[static_cast<size_t>(k)], d(k), f, e);
      const double c = dofDamping(dof[static_cast<size_t>(k)], d(k));
      F(k) = f + c * ddot(k);
      P += c * ddot(k) * ddot(k);
      U += e;
      dofLaw(dof[static_cast<size_t>(3 + k)], psi(k), f, e);
      G(k) = f;
      U += e;
    }
    Vec3 M = rightJacobianInverse(psi) * G;  // M . omega_rel = G . d(psi)/dt (conjugate moment)
    for (int k = 0; k < 3; ++k) {
      const double c = dofDamping(dof[static_cast<size_t>(3 + k)], psi(k));
      M(k) += c * ws(k);
      P += c * ws(k) * ws(k);
    }
    // the force pair acts at b's joint origin (so the moments balance); moments equal and opposite
    const Vec3 Fw = a.R * F, Mw = a.R * M;
    if (B.body_b[i] >= 0) {
      const PointHandle hb{PointHandle::Kind::Body, B.body_b[i], B.offset_b[i]};
      kin::applyForce(s, hb, -Fw);
      kin::applyMoment(s, hb, -Mw);
    }
    if (B.body_a[i] >= 0) {
      const size_t ai = static_cast<size_t>(B.body_a[i]);
      s.body_f[ai] += Fw;
      s.body_t[ai] += (b.p - s.body_x[ai]).cross(Fw) + Mw;
    }
    if (!first) work += (U - s.bushing_energy[i]) + 0.5 * (s.bushing_damping_power[i] + P) * s.dt;
    stored += U;
    for (int k = 0; k < 3; ++k) {
      s.bushing_q[i][static_cast<size_t>(k)] = d(k);
      s.bushing_q[i][static_cast<size_t>(3 + k)] = psi(k);
      s.bushing_f[i][static_cast<size_t>(k)] = F(k);
      s.bushing_f[i][static_cast<size_t>(3 + k)] = M(k);
    }
    s.bushing_energy[i] = U;
    s.bushing_damping_power[i] = P;
  }
  s.energy.internal += stored;
  s.energy.work_internal += work;
}

}  // namespace necksim::forces
