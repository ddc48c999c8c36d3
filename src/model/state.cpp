#include "model/state.hpp"

#include <limits>

#include "model/compile_controllers.hpp"
#include "model/compile_solids.hpp"
#include "model/model.hpp"

namespace necksim {

State makeState(const Model& m) {
  State s;
  const size_t nb = m.bodies.size(), nn = m.nodes.size();
  s.time = m.sim.start_time;
  s.dt = m.dt.chosen;
  s.body_x = m.bodies.x0;
  s.body_v = m.bodies.v0;
  s.body_w = m.bodies.w0_body;
  s.body_q = m.bodies.q0;
  s.body_a.assign(nb, Vec3::Zero());
  s.body_alpha.assign(nb, Vec3::Zero());
  s.body_R.resize(nb);
  for (size_t i = 0; i < nb; ++i) s.body_R[i] = s.body_q[i].toRotationMatrix();
  s.body_f.assign(nb, Vec3::Zero());
  s.body_t.assign(nb, Vec3::Zero());
  s.body_x_prev = s.body_x;
  s.body_q_prev = s.body_q;
  s.node_x = m.nodes.x0;
  s.node_v = m.nodes.v0;
  s.node_a.assign(nn, Vec3::Zero());
  s.node_f.assign(nn, Vec3::Zero());
  s.node_x_prev = s.node_x;
  s.node_mass = m.nodes.mass;
  s.node_inv_mass = m.nodes.inv_mass;
  const size_t ns = m.springs.size();
  s.spring_force.assign(ns, 0.0);
  s.spring_length.assign(ns, 0.0);
  s.spring_rate.assign(ns, 0.0);
  s.spring_fvec.assign(ns, Vec3::Zero());
  s.spring_dvec.assign(ns, Vec3::Zero());
  const size_t nm = m.muscles.size();
  for (auto* v : {&s.muscle_length, &s.muscle_rate, &s.muscle_force, &s.muscle_active,
                  &s.muscle_passive, &s.muscle_damping, &s.muscle_activation, &s.muscle_energy})
    v->assign(nm, 0.0);
  s.muscle_degenerate.assign(nm, 0);
  auto& ps = s.path;
  for (auto* v : {&ps.x, &ps.y, &ps.z, &ps.vx, &ps.vy, &ps.vz, &ps.rx, &ps.ry, &ps.rz, &ps.fx,
                  &ps.fy, &ps.fz})
    v->assign(m.paths.slots(), 0.0);
  const size_t ng = m.general_springs.size();
  for (auto* v : {&s.gspring_length, &s.gspring_rate, &s.gspring_force}) v->assign(ng, 0.0);
  s.gspring_state.assign(ng, {});
  const size_t nl = m.ligaments.size();
  for (auto* v : {&s.ligament_length, &s.ligament_rate, &s.ligament_force, &s.ligament_energy,
                  &s.ligament_static_force})
    v->assign(nl, 0.0);
  s.rate_end_sum.assign(static_cast<size_t>(m.dt.rate_ends), 0.0);
  s.ligament_state.assign(nl, {});
  s.ligament_failure_time.assign(nl, std::numeric_limits<double>::quiet_NaN());
  s.ligament_failure_deflection.assign(nl, std::numeric_limits<double>::quiet_NaN());
  const size_t nbu = m.bushings.size();
  s.bushing_q.assign(nbu, {});
  s.bushing_f.assign(nbu, {});
  s.bushing_energy.assign(nbu, 0.0);
  s.bushing_damping_power.assign(nbu, 0.0);
  const size_t nec = m.ellipsoid_contacts.size();
  s.econtact_state.assign(nec, {});
  s.econtact_normal.assign(nec, 0.0);
  s.econtact_penetration.assign(nec, 0.0);
  s.econtact_energy.assign(nec, 0.0);
  s.econtact_power.assign(nec, 0.0);
  s.econtact_force.assign(nec, Vec3::Zero());
  s.econtact_point.assign(nec, Vec3::Zero());
  const size_t nd = m.motions.size() + m.three_point.size();
  s.drive_v.assign(nd, Vec3::Zero());
  s.drive_a.assign(nd, Vec3::Zero());
  s.drive_w.assign(nd, Vec3::Zero());
  s.drive_alpha.assign(nd, Vec3::Zero());
  s.motion_reaction_f.assign(nd, Vec3::Zero());
  s.motion_reaction_t.assign(nd, Vec3::Zero());
  s.load_value.assign(m.loads.size(), Vec3::Zero());
  s.load_point.assign(m.loads.size(), Vec3::Zero());
  s.settle_f.assign(nb, Vec3::Zero());
  s.settle_t.assign(nb, Vec3::Zero());
  s.settle_node_f.assign(nn, Vec3::Zero());
  initSolidsState(m, s);
  initControlState(m, s);
  return s;
}

}  // namespace necksim
