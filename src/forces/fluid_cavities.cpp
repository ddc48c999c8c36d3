#include "forces/fluid_cavities.hpp"

#include <cmath>
#include <map>

#include <fmt/format.h>

namespace necksim::forces {

double cavityMobility(const Model& m, const FluidCavity& c, std::span<const Vec3> g,
                      std::span<const Vec3> node_x, std::span<const double> node_inv_mass,
                      std::span<const Vec3> body_x, std::span<const Mat3> body_R) {
  double q = 0.0;
  struct Rigid {
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  };
  std::map<int, Rigid> rigid;  // per carrying body: sum of g and of r x g
  for (size_t l = 0; l < c.nodes.size(); ++l) {
    const size_t n = static_cast<size_t>(c.nodes[l]);
    if (m.nodes.fixed[n] || m.node_motion[n] >= 0) continue;
    const int b = m.nodes.tied_body[n];
    if (b < 0) {
      q += g[l].squaredNorm() * node_inv_mass[n];
      continue;
    }
    Rigid& r = rigid[b];
    r.force += g[l];
    r.torque += (node_x[n] - body_x[static_cast<size_t>(b)]).cross(g[l]);
  }
  for (const auto& [b, r] : rigid) {
    const size_t bi = static_cast<size_t>(b);
    if (m.bodies.fixed[bi] || m.body_motion[bi] >= 0 || m.body_three_point[bi] >= 0) continue;
    const Vec3 t_body = body_R[bi].transpose() * r.torque;  // principal axes
    q += r.force.squaredNorm() * m.bodies.inv_mass[bi] +
         t_body.dot(m.bodies.inv_inertia[bi].cwiseProduct(t_body));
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
    cs.dt = V > 0
                ? solids::fluidCavityStableStep(c.bulk_modulus, V,
                                                cavityMobility(m, c, cs.gradient, s.node_x,
                                                               s.node_inv_mass, s.body_x, s.body_R))
                : std::nan("");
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
