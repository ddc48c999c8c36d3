#include "sensors/solid_channels.hpp"

#include <cmath>

namespace necksim::sensors {
namespace {

double vonMises(const double c[6]) {
  const double dxy = c[0] - c[1], dyz = c[1] - c[2], dzx = c[2] - c[0];
  return std::sqrt(0.5 * (dxy * dxy + dyz * dyz + dzx * dzx) +
                   3.0 * (c[3] * c[3] + c[4] * c[4] + c[5] * c[5]));
}

}  // namespace

double solidChannelValue(const Model& m, const State& s, const CompiledChannel& ch) {
  const size_t idx = static_cast<size_t>(ch.element_index);
  if (ch.kind == ChannelKind::Contact) {
    const ContactState& c = s.solids.contacts[idx];
    switch (ch.element_quantity) {
      case 0:
        return ch.component == 3 ? c.force.norm() : c.force(ch.component);
      case 1:
        return c.normal_force;
      case 2:
        return c.penetration;
      case 3:
        return c.stored;
      case 4:
        return c.friction_dissipated;
      case 5:
        return c.damping_dissipated;
      case 6:
        return static_cast<double>(c.active);
      case 7:
        return c.work;
      default:
        return c.work - (c.stored + c.friction_dissipated + c.damping_dissipated);
    }
  }
  if (ch.kind == ChannelKind::FluidCavity) {
    const FluidCavityState& c = s.solids.cavities[idx];
    switch (ch.element_quantity) {
      case 0:
        return c.pressure;
      case 1:
        return c.volume;
      case 2:
        return c.volume / m.solids.cavities[idx].V0;
      case 3:
        return c.stored;
      default:
        return c.dt;
    }
  }
  const SolidBlock& B = m.solids.blocks[idx];
  const SolidBlockState& bs = s.solids.blocks[idx];
  if (ch.sub_index >= 0) {
    const size_t e = static_cast<size_t>(ch.sub_index);
    const solids::Hex8Output& o = bs.per_element[e];
    switch (ch.element_quantity) {
      case 0:
        return vonMises(o.cauchy);
      case 1:
      case 2:
      case 3:
      case 4:
      case 5:
      case 6:
        return o.cauchy[ch.element_quantity - 1];
      case 7:
        return -(o.cauchy[0] + o.cauchy[1] + o.cauchy[2]) / 3.0;
      case 8:
        return o.volume / B.reference[e].volume;
      case 9:
        return o.strain_energy;
      case 10:
        return o.hourglass_energy;
      default:
        return o.dt_crit * (bs.dt_factor.empty() ? 1.0 : bs.dt_factor[e]);
    }
  }
  switch (ch.element_quantity) {
    case 0:
      return bs.totals.strain_energy;
    case 1:
      return bs.totals.hourglass_energy;
    case 2:
      return bs.stored;
    case 3:
      return bs.hourglass_dissipated;
    case 4:
      return bs.bulk_viscosity_dissipated;
    case 5:
      return bs.work - bs.stored;
    case 6: {
      double ke = 0;
      for (std::int32_t n = B.node_base; n < B.node_base + B.node_count; ++n) {
        const size_t i = static_cast<size_t>(n);
        if (m.nodes.tied_body[i] < 0) ke += 0.5 * s.node_mass[i] * s.node_v[i].squaredNorm();
      }
      return ke;
    }
    case 7:
      return bs.dt;
    case 10:
      return bs.added_mass;
    default: {
      // centre-of-mass velocity or displacement of the block's nodes
      Vec3 sum = Vec3::Zero();
      double mass = 0;
      for (std::int32_t n = B.node_base; n < B.node_base + B.node_count; ++n) {
        const size_t i = static_cast<size_t>(n);
        const double mi = s.node_mass[i];
        sum += mi * (ch.element_quantity == 8 ? s.node_v[i] : Vec3(s.node_x[i] - m.nodes.x0[i]));
        mass += mi;
      }
      const Vec3 mean = mass > 0 ? Vec3(sum / mass) : Vec3(Vec3::Zero());
      return ch.component == 3 ? mean.norm() : mean(ch.component);
    }
  }
}

}  // namespace necksim::sensors
