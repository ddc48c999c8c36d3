#include "dynamics/integrator.hpp"

#include "dynamics/kinematics.hpp"
#include "dynamics/prescribed.hpp"
#include "dynamics/rigid_rotation.hpp"
#include "forces/contacts.hpp"
#include "forces/controllers.hpp"
#include "forces/discrete_elements.hpp"
#include "forces/ellipsoid_contacts.hpp"
#include "forces/fluid_cavities.hpp"
#include "forces/path.hpp"
#include "forces/solid_blocks.hpp"
#include "forces/spring.hpp"

namespace necksim {
namespace {

void refreshRotations(State& s) {
  for (size_t i = 0; i < s.body_q.size(); ++i) s.body_R[i] = s.body_q[i].toRotationMatrix();
}

void updateTiedNodes(const Model& m, State& s) {
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const int b = m.nodes.tied_body[i];
    if (b < 0) continue;
    const size_t bi = static_cast<size_t>(b);
    const Vec3 r = s.body_R[bi] * m.nodes.tied_local[i];
    s.node_x[i] = s.body_x[bi] + r;
    s.node_v[i] = s.body_v[bi] + (s.body_R[bi] * s.body_w[bi]).cross(r);
  }
}

// Forces that elements put on tied nodes act on their body.
void transferTiedNodeForces(const Model& m, State& s) {
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const int b = m.nodes.tied_body[i];
    if (b < 0) continue;
    const size_t bi = static_cast<size_t>(b);
    const Vec3& f = s.node_f[i];
    s.body_f[bi] += f;
    s.body_t[bi] += (s.node_x[i] - s.body_x[bi]).cross(f);
  }
}

void applyLoads(const Model& m, State& s, bool first) {
  double work = 0;
  for (size_t i = 0; i < m.loads.size(); ++i) {
    const CompiledLoad& L = m.loads[i];
    Vec3 val = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      const CompiledDof& c = L.component[static_cast<size_t>(k)];
      if (c.curve >= 0) val(k) = c.scale * m.curves[static_cast<size_t>(c.curve)].value(s.time);
    }
    if (L.body_frame) {  // components in the body axes the scenario gave (not the principal axes)
      const size_t b = static_cast<size_t>(L.point.index);
      val = s.body_R[b] * (m.bodies.user_from_principal[b].conjugate() * val);
    }
    if (L.moment) {
      const size_t b = static_cast<size_t>(L.point.index);
      kin::applyMoment(s, L.point, val);
      if (!first)
        work +=
            0.5 *
            (s.load_value[i] + val).dot(rotationVector(s.body_q[b] * s.body_q_prev[b].conjugate()));
    } else {
      const Vec3 p = kin::position(s, L.point);
      kin::applyForce(s, L.point, val);
      if (!first) work += 0.5 * (s.load_value[i] + val).dot(p - s.load_point[i]);
      s.load_point[i] = p;
    }
    s.load_value[i] = val;
  }
  s.energy.external_work += work;
}

// Mass-proportional damping -c m v (and -c I w): simulation.settle_damping before t = 0 (dynamic
// relaxation to the equilibrium under gravity) plus simulation.damping at all times (quasi-static
// loading). Its work counts as external work.
void applySettleDamping(const Model& m, State& s, bool first) {
  const double c = (s.time < m.sim.settle_end ? m.sim.settle_damping : 0.0) + m.sim.damping;
  double work = 0;
  const bool on = c > 0;
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    if (!first)
      work += 0.5 * (s.settle_f[i].dot(s.body_x[i] - s.body_x_prev[i]) +
                     s.settle_t[i].dot(rotationVector(s.body_q[i] * s.body_q_prev[i].conjugate())));
    if (!on || m.bodies.fixed[i]) {
      s.settle_f[i].setZero();
      s.settle_t[i].setZero();
      continue;
    }
    const Vec3 f = -c * m.bodies.mass[i] * s.body_v[i];
    const Vec3 t = -c * (s.body_R[i] * m.bodies.inertia[i].cwiseProduct(s.body_w[i]));
    if (!first)
      work += 0.5 * (f.dot(s.body_x[i] - s.body_x_prev[i]) +
                     t.dot(rotationVector(s.body_q[i] * s.body_q_prev[i].conjugate())));
    s.body_f[i] += f;
    s.body_t[i] += t;
    s.settle_f[i] = f;
    s.settle_t[i] = t;
  }
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    if (m.nodes.tied_body[i] >= 0) continue;
    if (!first) work += 0.5 * s.settle_node_f[i].dot(s.node_x[i] - s.node_x_prev[i]);
    if (!on) {
      s.settle_node_f[i].setZero();
      continue;
    }
    const Vec3 f = -c * s.node_mass[i] * s.node_v[i];
    if (!first) work += 0.5 * f.dot(s.node_x[i] - s.node_x_prev[i]);
    s.node_f[i] += f;
    s.settle_node_f[i] = f;
  }
  s.energy.external_work += work;
}

// Kinetic damping (dynamic relaxation, Cundall 1976): when the kinetic energy passes a peak, all
// free velocities are set to zero; the model then creeps to its static equilibrium in a few
// cycles of its slowest mode. The kinetic energy removed counts as (negative) external work.
void applyKineticDamping(const Model& m, State& s) {
  const double ke = s.energy.kinetic;
  if (ke < s.settle_ke_prev) {
    for (size_t i = 0; i < m.bodies.size(); ++i)
      if (m.body_motion[i] < 0 && m.body_three_point[i] < 0) {
        s.body_v[i].setZero();
        s.body_w[i].setZero();
      }
    for (size_t i = 0; i < m.nodes.size(); ++i)
      if (m.nodes.tied_body[i] < 0 && m.node_motion[i] < 0) s.node_v[i].setZero();
    updateTiedNodes(m, s);
    const double ke_after = kineticEnergy(m, s);
    s.energy.external_work -= ke - ke_after;
    s.energy.kinetic = ke_after;
    s.energy.kinetic_discrete -= ke - ke_after;
    s.settle_ke_prev = 0;
    return;
  }
  s.settle_ke_prev = ke;
}

// Accelerations of free bodies and nodes from the accumulated forces (drives override theirs).
void computeAccelerations(const Model& m, State& s) {
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    if (m.bodies.fixed[i]) {
      s.body_a[i].setZero();
      s.body_alpha[i].setZero();
      continue;
    }
    s.body_a[i] = s.body_f[i] * m.bodies.inv_mass[i];
    const Vec3& I = m.bodies.inertia[i];
    const Vec3& w = s.body_w[i];
    const Vec3 tb = s.body_R[i].transpose() * s.body_t[i];
    const Vec3 alpha_b = (tb - w.cross(I.cwiseProduct(w))).cwiseProduct(m.bodies.inv_inertia[i]);
    s.body_alpha[i] = s.body_R[i] * alpha_b;
  }
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    if (m.nodes.tied_body[i] >= 0) continue;  // set below from the body
    s.node_a[i] = s.node_f[i] * s.node_inv_mass[i];
  }
}

void tiedNodeAccelerations(const Model& m, State& s) {
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const int b = m.nodes.tied_body[i];
    if (b < 0) continue;
    const PointHandle h{PointHandle::Kind::Body, b, m.nodes.tied_local[i]};
    s.node_a[i] = kin::acceleration(s, h);
  }
}

// Kinetic energy of the central-difference scheme minus the whole-step one: sum m a^2 (dt/2)^2 / 2
// (and the rotational analogue), J.
double schemeCorrection(const Model& m, const State& s) {
  double corr = 0;
  const double h2 = 0.25 * s.dt * s.dt;
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    if (m.bodies.fixed[i]) continue;
    corr += 0.5 * m.bodies.mass[i] * s.body_a[i].squaredNorm() * h2;
    const Vec3& I = m.bodies.inertia[i];
    const Vec3& w = s.body_w[i];
    const Vec3 tau_b =
        I.cwiseProduct(s.body_R[i].transpose() * s.body_alpha[i]) + w.cross(I.cwiseProduct(w));
    corr += 0.5 * tau_b.dot(tau_b.cwiseQuotient(I)) * h2;
  }
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes.tied_body[i] < 0) corr += 0.5 * s.node_mass[i] * s.node_a[i].squaredNorm() * h2;
  return corr;
}

void updateEnergies(const Model& m, State& s, bool first) {
  // gravity: exact work of a uniform field
  if (!first) {
    double wg = 0;
    const Vec3 g = m.sim.gravity;
    for (size_t i = 0; i < m.bodies.size(); ++i)
      wg += m.bodies.mass[i] * g.dot(s.body_x[i] - s.body_x_prev[i]);
    for (size_t i = 0; i < m.nodes.size(); ++i)
      if (m.nodes.tied_body[i] < 0) wg += s.node_mass[i] * g.dot(s.node_x[i] - s.node_x_prev[i]);
    s.energy.external_work += wg;
  }
  s.energy.kinetic = kineticEnergy(m, s);
  s.energy.kinetic_discrete = s.energy.kinetic - schemeCorrection(m, s);
  EnergyState& e = s.energy;
  if (first) {
    e.work_internal = e.internal;
    e.initial_total = e.kinetic_discrete + e.internal;
  }
  e.supplied = std::max(
      {e.supplied, e.initial_total, e.initial_total + e.external_work + e.added_mass_work});
  e.scale = std::max({e.scale, e.kinetic + std::abs(e.internal), std::abs(e.external_work),
                      std::abs(e.work_internal)});
  e.max_abs_error = std::max(e.max_abs_error, std::abs(e.error()));
  if (e.scale > 0)
    e.max_relative_error = std::max(e.max_relative_error, std::abs(e.error()) / e.scale);
}

}  // namespace

double kineticEnergy(const Model& m, const State& s) {
  double ke = 0;
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    ke += 0.5 * m.bodies.mass[i] * s.body_v[i].squaredNorm();
    ke += 0.5 * s.body_w[i].dot(m.bodies.inertia[i].cwiseProduct(s.body_w[i]));
  }
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes.tied_body[i] < 0) ke += 0.5 * s.node_mass[i] * s.node_v[i].squaredNorm();
  return ke;
}

void computeForces(const Model& m, State& s, bool first) {
  for (auto& f : s.body_f) f.setZero();
  for (auto& t : s.body_t) t.setZero();
  for (auto& f : s.node_f) f.setZero();
  s.energy.internal = 0;
  refreshRotations(s);
  updateTiedNodes(m, s);
  const Vec3 g = m.sim.gravity;
  for (size_t i = 0; i < m.bodies.size(); ++i) s.body_f[i] += m.bodies.mass[i] * g;
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes.tied_body[i] < 0) s.node_f[i] += s.node_mass[i] * g;
  applySettleDamping(m, s, first);
  forces::updatePathPoints(m.paths, s);  // read by the controllers and the path elements
  if (!m.controllers.empty()) forces::updateControllers(m, s, first);  // muscle activations
  forces::accumulateSprings(m, s, first);
  forces::accumulateMuscles(m, s, first);
  forces::accumulateGeneralSprings(m, s, first);
  forces::accumulateLigaments(m, s, first);
  forces::applyPathSlotForces(m.paths, s);  // the last path element family is done
  forces::accumulateBushings(m, s, first);
  forces::accumulateEllipsoidContacts(m, s, first);
  if (!m.solids.empty()) {
    forces::accumulateSolids(m, s, first);         // hexahedra (forces/solid_blocks.hpp)
    forces::accumulateContacts(m, s, first);       // penalty contacts (forces/contacts.hpp)
    forces::accumulateFluidCavities(m, s, first);  // (forces/fluid_cavities.hpp)
  }
  applyLoads(m, s, first);
  transferTiedNodeForces(m, s);
}

void initialize(const Model& m, State& s) {
  refreshRotations(s);
  prescribed::prescribeInitial(m, s);
  computeForces(m, s, true);
  computeAccelerations(m, s);
  prescribed::prescribeRates(m, s, true);
  tiedNodeAccelerations(m, s);
  updateEnergies(m, s, true);
}

void restAt(const Model& m, State& s, double t) {
  const double kd_before = s.energy.kinetic_discrete;
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    if (m.body_motion[i] < 0 && m.body_three_point[i] < 0) {
      s.body_v[i].setZero();
      s.body_w[i].setZero();
    }
  }
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes.tied_body[i] < 0 && m.node_motion[i] < 0) s.node_v[i].setZero();
  const double t_prev = s.time;
  s.time = t;
  prescribed::prescribePositions(m, s, t_prev, t);
  // no displacement over the jump: every work increment of this evaluation is zero
  s.body_x_prev = s.body_x;
  s.body_q_prev = s.body_q;
  s.node_x_prev = s.node_x;
  computeForces(m, s, false);
  computeAccelerations(m, s);
  prescribed::prescribeRates(m, s, false);
  updateTiedNodes(m, s);
  tiedNodeAccelerations(m, s);
  s.energy.external_work -= kd_before - (kineticEnergy(m, s) - schemeCorrection(m, s));
  updateEnergies(m, s, false);
  s.settle_ke_prev = 0;
}

void step(const Model& m, State& s) {
  const double dt = s.dt, h = 0.5 * dt;
  const auto& B = m.bodies;
  // first half kick and drift
  for (size_t i = 0; i < B.size(); ++i) {
    s.body_x_prev[i] = s.body_x[i];
    s.body_q_prev[i] = s.body_q[i];
    if (B.fixed[i]) continue;
    s.body_v[i] += s.body_f[i] * (B.inv_mass[i] * h);
    const Vec3 Lw = s.body_R[i] * B.inertia[i].cwiseProduct(s.body_w[i]) + s.body_t[i] * h;
    s.body_x[i] += s.body_v[i] * dt;
    Vec3 pi = s.body_R[i].transpose() * Lw;
    rigid::freeRotation(B.inertia[i], dt, s.body_q[i], pi);
    s.body_w[i] = pi.cwiseProduct(B.inv_inertia[i]);
  }
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    s.node_x_prev[i] = s.node_x[i];
    if (m.nodes.tied_body[i] >= 0) continue;
    s.node_v[i] += s.node_f[i] * (s.node_inv_mass[i] * h);
    s.node_x[i] += s.node_v[i] * dt;
  }
  const double t_prev = s.time;
  s.time = t_prev + dt;
  prescribed::prescribePositions(m, s, t_prev, s.time);

  computeForces(m, s, false);
  if (!m.solids.empty()) forces::addMassDuringRun(m, s);  // dynamic mass scaling, if any

  // second half kick
  for (size_t i = 0; i < B.size(); ++i) {
    if (B.fixed[i]) continue;
    s.body_v[i] += s.body_f[i] * (B.inv_mass[i] * h);
    const Vec3 Lw = s.body_R[i] * B.inertia[i].cwiseProduct(s.body_w[i]) + s.body_t[i] * h;
    s.body_w[i] = (s.body_R[i].transpose() * Lw).cwiseProduct(B.inv_inertia[i]);
  }
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    if (m.nodes.tied_body[i] >= 0) continue;
    s.node_v[i] += s.node_f[i] * (s.node_inv_mass[i] * h);
  }
  computeAccelerations(m, s);
  prescribed::prescribeRates(m, s, false);
  updateTiedNodes(m, s);  // velocities at the whole step for sensors
  tiedNodeAccelerations(m, s);
  updateEnergies(m, s, false);
  if (m.sim.settle_kinetic && s.time < m.sim.settle_end) applyKineticDamping(m, s);
  ++s.steps;
}

}  // namespace necksim
