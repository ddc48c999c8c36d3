#include "forces/fluid_cavities.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace necksim::forces {

double cavityMobility(const Model& m, const FluidCavity& c, std::span<const Vec3> g,
                      std::span<const Vec3> node_x, std::span<const double> node_inv_mass,
                      std::span<const Vec3> body_x, std::span<const Mat3> body_R,
                      std::span<Vec3> rigid_force, std::span<Vec3> rigid_torque) {
  double q = 0.0;
  std::fill(rigid_force.begin(), rigid_force.end(), Vec3::Zero());
  std::fill(rigid_torque.begin(), rigid_torque.end(), Vec3::Zero());
  for (size_t l = 0; l < c.nodes.size(); ++l) {
    const int slot = c.rigid_slot[l];
    const size_t n = static_cast<size_t>(c.nodes[l]);
    if (slot == -1) {
      q += g[l].squaredNorm() * node_inv_mass[n];
    } else if (slot >= 0) {
      const size_t k = static_cast<size_t>(slot);
      const size_t b = static_cast<size_t>(c.rigid_bodies[k]);
      rigid_force[k] += g[l];
      rigid_torque[k] += (node_x[n] - body_x[b]).cross(g[l]);
    }
  }
  for (size_t k = 0; k < c.rigid_bodies.size(); ++k) {
    const size_t b = static_cast<size_t>(c.rigid_bodies[k]);
    const Vec3 t_body = body_R[b].transpose() * rigid_torque[k];  // principal axes
    q += rigid_force[k].squaredNorm() * m.bodies.inv_mass[b] +
         t_body.dot(m.bodies.inv_inertia[b].cwiseProduct(t_body));
  }
  return q;
}

void accumulateFluidCavities(const Model& m, State& s, bool first) {
  double stored_all = 0.0, work_all = 0.0;
  for (size_t k = 0; k < m.solids.cavities.size(); ++k) {
    const FluidCavity& c = m.solids.cavities[k];
    FluidCavityState& cs = s.solids.cavities[k];
    for (size_t l = 0; l < c.nodes.size(); ++l) cs.x[l] = s.node_x[static_cast<size_t>(c.nodes[l])];
    const double V = solids::cavityVolume(c.surface, cs.x, cs.gradient);
    const double p = solids::fluidPressure(c.bulk_modulus, c.V0, V);  // NaN once V <= 0
    for (size_t l = 0; l < c.nodes.size(); ++l)
      s.node_f[static_cast<size_t>(c.nodes[l])] += p * cs.gradient[l];
    const double W = solids::fluidEnergy(c.bulk_modulus, c.V0, V);
    if (!first) work_all += W - cs.stored;
    cs.volume = V;
    cs.pressure = p;
    cs.stored = W;
    if (first) {
      cs.peak_pressure = p;
      cs.min_volume = V;
    } else {
      cs.peak_pressure = std::max(cs.peak_pressure, p);
      cs.min_volume = std::min(cs.min_volume, V);
    }
    stored_all += W;
    if (V > 0) {
      const double q = cavityMobility(m, c, cs.gradient, s.node_x, s.node_inv_mass, s.body_x,
                                      s.body_R, cs.rigid_force, cs.rigid_torque);
      cs.dt = solids::fluidCavityStableStep(c.bulk_modulus, V, q);
    } else {
      cs.dt = std::nan("");  // folded through itself: cavityCulprit names it
    }
  }
  s.energy.internal += stored_all;
  s.energy.work_internal += work_all;
}

std::string cavityCulprit(const Model& m, const State& s) {
  for (size_t k = 0; k < m.solids.cavities.size(); ++k) {
    const FluidCavity& c = m.solids.cavities[k];
    const double V = s.solids.cavities[k].volume;
    if (V > 0 && std::isfinite(V)) continue;
    return fmt::format(
        "fluid cavity '{}' (defined at {}): its enclosed volume is {:.4g} m^3 (V0 = {:.4g} m^3): "
        "the surface has folded through itself",
        c.name, c.loc.str(), V, c.V0);
  }
  return {};
}

}  // namespace necksim::forces
