#include "forces/solid_blocks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace necksim::forces {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "node arrays are read as (n x 3) doubles");

namespace {

double* raw(std::vector<Vec3>& v, std::int32_t first) {
  return v[static_cast<size_t>(first)].data();
}

// The block's current step: its elements' steps with their mass-scaling factors (a NaN, from an
// inverted element, becomes the controlling value).
void refreshBlockStep(SolidBlockState& bs) {
  bs.dt = std::numeric_limits<double>::infinity();
  for (size_t e = 0; e < bs.per_element.size(); ++e) {
    const double d = bs.per_element[e].dt_crit * bs.dt_factor[e];
    if (!(d >= bs.dt)) {
      bs.dt = d;
      bs.dt_element = static_cast<int>(e);
      if (std::isnan(d)) break;
    }
  }
}

}  // namespace

namespace {

// One block's internal forces, energies and current step; touches only the block's nodes and state.
void blockForces(const Model& m, State& s, size_t b, bool first) {
  {
    const SolidBlock& B = m.solids.blocks[b];
    SolidBlockState& bs = s.solids.blocks[b];
    const double* x = raw(s.node_x, B.node_base);
    const double* v = raw(s.node_v, B.node_base);
    double* f = B.work_from_forces ? bs.f.data() : raw(s.node_f, B.node_base);
    if (B.work_from_forces) std::fill(bs.f.begin(), bs.f.end(), 0.0);
    const double dt = first ? 0.0 : s.dt;
    solids::hex8BlockInternalForces(B.block(), x, v, dt,
                                    bs.history.empty() ? nullptr : bs.history.data(), f, bs.totals,
                                    std::span<solids::Hex8Output>(bs.per_element));
    const solids::Hex8BlockTotals& t = bs.totals;
    double stored = t.strain_energy + t.hourglass_energy;
    double work = 0.0;
    if (B.work_from_forces) {
      // trapezoidal work done on the block, -sum (f_prev + f)/2 . (x - x_prev), then the forces
      // join the nodes' accumulators
      double* nf = raw(s.node_f, B.node_base);
      const double* xp = raw(s.node_x_prev, B.node_base);
      const size_t n3 = 3 * static_cast<size_t>(B.node_count);
      for (size_t k = 0; k < n3; ++k) {
        if (!first) work -= 0.5 * (bs.f_prev[k] + bs.f[k]) * (x[k] - xp[k]);
        nf[k] += bs.f[k];
        bs.f_prev[k] = bs.f[k];
      }
      if (first) work = stored;
      // a viscoelastic block's stored energy is not known (the kernels give the instantaneous
      // potential, not the Maxwell branches' energy): like LS-DYNA's internal energy of a part,
      // its internal energy is the work done on it, relaxation losses included
      stored = bs.work + work;
    } else {
      work = first ? stored
                   : stored - bs.stored + t.hourglass_dissipation + t.bulk_viscosity_dissipation;
    }
    bs.hourglass_dissipated += t.hourglass_dissipation;
    bs.bulk_viscosity_dissipated += t.bulk_viscosity_dissipation;
    bs.work += work;
    bs.work_step = first ? 0.0 : work;
    bs.stored = stored;
    // current element step, with the mass-scaling factors
    if (bs.dt_factor.empty()) {
      bs.dt = t.dt_min;
      bs.dt_element = t.dt_element;
    } else {
      refreshBlockStep(bs);
    }
  }
}

}  // namespace

void accumulateSolids(const Model& m, State& s, bool first) {
  auto& ss = s.solids;
  if (ss.pool) {
    // a task per group of blocks that share no node: the same sums as one thread, bitwise
    auto task = [&](size_t g) {
      for (const std::int32_t b : ss.block_groups[g])
        blockForces(m, s, static_cast<size_t>(b), first);
    };
    ss.pool->run(ss.block_groups.size(), task);
  } else {
    for (size_t b = 0; b < m.solids.blocks.size(); ++b) blockForces(m, s, b, first);
  }
  double stored_all = 0.0, work_all = 0.0;  // in block order, whatever the threads
  for (const SolidBlockState& bs : ss.blocks) {
    stored_all += bs.stored;
    work_all += bs.work_step;
  }
  s.energy.internal += stored_all;
  s.energy.work_internal += work_all;
}

void addMassDuringRun(const Model& m, State& s) {
  const Vec3 g = m.sim.gravity;
  bool changed = false;
  for (size_t b = 0; b < m.solids.blocks.size(); ++b) {
    const SolidBlock& B = m.solids.blocks[b];
    SolidBlockState& bs = s.solids.blocks[b];
    if (!B.mass_scaling_dynamic || bs.per_element.empty()) continue;
    const double target = B.mass_scaling_dt / m.sim.dt_safety;
    if (!(bs.dt < target)) continue;  // every element at or above the target (or NaN: reported)
    const double rho = B.material.density;
    for (size_t e = 0; e < B.connectivity.size(); ++e) {
      const solids::Hex8Reference& ref = B.reference[e];
      const double dt_e = bs.per_element[e].dt_crit;
      if (dt_e < kMinStepRatio * target) {
        // collapsing (crushed flat, or about to invert): mass would hide it; stop the run instead
        if (s.solids.collapsed_block < 0) {
          s.solids.collapsed_block = static_cast<int>(b);
          s.solids.collapsed_element = static_cast<int>(e);
          s.solids.collapsed_dt = dt_e;
        }
        continue;
      }
      const double dm =
          solids::hex8DynamicAddedMass(rho * ref.volume, dt_e, bs.dt_factor[e], target);
      if (dm <= 0.0) continue;
      // the element's free nodes share it like its volume
      double w_free = 0.0;
      for (size_t I = 0; I < 8; ++I) {
        const size_t n = static_cast<size_t>(B.node_base + B.connectivity[e][I]);
        if (m.nodes.tied_body[n] < 0 && s.node_inv_mass[n] > 0.0) w_free += ref.node_volume[I];
      }
      bs.dt_factor[e] = std::max(bs.dt_factor[e], target / dt_e);
      if (w_free <= 0.0) continue;  // all nodes rigid or fixed: the element cannot vibrate
      for (size_t I = 0; I < 8; ++I) {
        const size_t n = static_cast<size_t>(B.node_base + B.connectivity[e][I]);
        if (m.nodes.tied_body[n] >= 0 || !(s.node_inv_mass[n] > 0.0)) continue;
        const double dmn = dm * ref.node_volume[I] / w_free;
        // the node keeps its momentum (no impulse): v(n+1/2) drops by m / (m + dmn). What that
        // does to the scheme's kinetic energy, exactly: (m v + f dt) . dv / 2 with f the node's
        // force at n+1 (the second half kick pairs it with the new velocity); and the gravity
        // work of this step is booked in updateEnergies with the new mass, half of dmn g . dx
        // too much (trapezoid)
        const double m_old = s.node_mass[n];
        s.node_f[n] += dmn * g;
        const Vec3 v_old = s.node_v[n];
        const Vec3 v_new = v_old * (m_old / (m_old + dmn));
        s.energy.added_mass_work += 0.5 * (m_old * v_old + s.node_f[n] * s.dt).dot(v_new - v_old) -
                                    0.5 * dmn * g.dot(s.node_x[n] - s.node_x_prev[n]);
        s.node_v[n] = v_new;
        s.node_mass[n] = m_old + dmn;
        s.node_inv_mass[n] = 1.0 / s.node_mass[n];
      }
      bs.added_mass += dm;
      s.solids.added_mass += dm;
    }
    refreshBlockStep(bs);  // with the raised factors
    changed = true;
  }
  if (changed) s.solids.refreshStep();
}

std::string solidCulprit(const Model& m, const State& s) {
  for (size_t b = 0; b < m.solids.blocks.size(); ++b) {
    const SolidBlock& B = m.solids.blocks[b];
    const SolidBlockState& bs = s.solids.blocks[b];
    if (!std::isnan(bs.dt) || bs.dt_element < 0) continue;
    const size_t e = static_cast<size_t>(bs.dt_element);
    return fmt::format("hex {} of solid '{}' (defined at {}): inverted or non-finite",
                       B.element_ids[e], B.name,
                       e < B.element_locs.size() ? B.element_locs[e].str() : B.loc.str());
  }
  return {};
}

std::string smallestSolidStep(const Model& m, const State& s) {
  double best = std::numeric_limits<double>::infinity();
  std::string what;
  for (size_t b = 0; b < m.solids.blocks.size(); ++b) {
    const SolidBlock& B = m.solids.blocks[b];
    const SolidBlockState& bs = s.solids.blocks[b];
    if (bs.dt < best && bs.dt_element >= 0) {
      best = bs.dt;
      what = fmt::format("hex {} of solid '{}'", B.element_ids[static_cast<size_t>(bs.dt_element)],
                         B.name);
    }
  }
  for (size_t c = 0; c < m.solids.contacts.size(); ++c)
    if (s.solids.contacts[c].dt < best) {
      best = s.solids.contacts[c].dt;
      what = fmt::format("contact '{}'", m.solids.contacts[c].name);
    }
  for (size_t c = 0; c < m.solids.cavities.size(); ++c)
    if (s.solids.cavities[c].dt < best) {
      best = s.solids.cavities[c].dt;
      what = fmt::format("fluid cavity '{}'", m.solids.cavities[c].name);
    }
  return what;
}

void addSolidStableSteps(const Model& m, TimeStepInfo& info) {
  auto add = [&](double dt, std::string what) {
    if (!(dt < std::numeric_limits<double>::infinity())) return;
    if (dt < info.stable) {
      info.stable = dt;
      info.controlling = what;
    }
    info.limiting.emplace_back(dt, std::move(what));
  };
  for (const SolidBlock& B : m.solids.blocks)
    if (B.dt0_element >= 0)
      add(B.dt0, fmt::format("hex {} of solid '{}'",
                             B.element_ids[static_cast<size_t>(B.dt0_element)], B.name));
  for (const ContactInterface& c : m.solids.contacts) add(c.dt0, c.dt0_what);
  for (const FluidCavity& c : m.solids.cavities)
    add(c.dt0, fmt::format("fluid cavity '{}' (pressure mode)", c.name));
  std::sort(info.limiting.begin(), info.limiting.end());
  if (info.limiting.size() > 5) info.limiting.resize(5);
}

}  // namespace necksim::forces
