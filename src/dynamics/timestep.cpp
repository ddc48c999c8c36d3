#include "dynamics/timestep.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include <Eigen/Eigenvalues>

#include "forces/ellipsoid_contacts.hpp"
#include "forces/laws/bushing_damping.hpp"
#include "forces/solid_blocks.hpp"

namespace necksim {
namespace {

// A body or node that moves under the forces for at least part of the run.
bool isFree(const Model& m, const PointHandle& h) {
  switch (h.kind) {
    case PointHandle::Kind::Ground:
      return false;
    case PointHandle::Kind::Node: {
      const size_t i = static_cast<size_t>(h.index);
      if (m.nodes.inv_mass[i] <= 0) return false;
      return !(m.node_motion[i] >= 0 &&
               m.motions[static_cast<size_t>(m.node_motion[i])].until >= m.sim.end_time);
    }
    case PointHandle::Kind::Body: {
      const size_t i = static_cast<size_t>(h.index);
      if (m.bodies.inv_mass[i] <= 0 || m.body_three_point[i] >= 0) return false;
      return !(m.body_motion[i] >= 0 &&
               m.motions[static_cast<size_t>(m.body_motion[i])].until >= m.sim.end_time);
    }
  }
  return false;
}

// Flexibility (inverse effective mass or inertia) of a point along a direction, at t0; zero for
// what is held (a drive that ends counts as free).
double flexibility(const Model& m, const PointHandle& h, const StiffnessLink& l) {
  if (!isFree(m, h)) return 0.0;
  switch (h.kind) {
    case PointHandle::Kind::Ground:
      return 0.0;
    case PointHandle::Kind::Node:
      return l.rotational ? 0.0 : m.nodes.inv_mass[static_cast<size_t>(h.index)];
    case PointHandle::Kind::Body: {
      const size_t i = static_cast<size_t>(h.index);
      const Mat3 R = m.bodies.q0[i].toRotationMatrix();
      const Vec3 invI = m.bodies.inv_inertia[i];
      if (l.rotational) {
        const Vec3 e = R.transpose() * l.direction;
        return e.dot(invI.cwiseProduct(e));
      }
      const Vec3 rxn = R.transpose() * (R * h.local).cross(l.direction);
      return m.bodies.inv_mass[i] + rxn.dot(invI.cwiseProduct(rxn));
    }
  }
  return 0.0;
}

struct EndKey {
  int kind, index;
  bool operator<(const EndKey& o) const { return kind != o.kind ? kind < o.kind : index < o.index; }
};

}  // namespace

std::vector<StiffnessLink> collectStiffnessLinks(const Model& m) {
  std::vector<StiffnessLink> links;
  const auto& S = m.springs;
  auto pos0 = [&](const PointHandle& h) -> Vec3 {
    switch (h.kind) {
      case PointHandle::Kind::Ground:
        return h.local;
      case PointHandle::Kind::Body:
        return m.bodies.x0[static_cast<size_t>(h.index)] +
               m.bodies.q0[static_cast<size_t>(h.index)] * h.local;
      case PointHandle::Kind::Node:
        return m.nodes.x0[static_cast<size_t>(h.index)];
    }
    return Vec3::Zero();
  };
  for (size_t i = 0; i < S.size(); ++i) {
    StiffnessLink l;
    l.a = S.a[i];
    l.b = S.b[i];
    Vec3 d = pos0(S.b[i]) - pos0(S.a[i]);
    l.direction = d.norm() > 1e-12 ? Vec3(d.normalized()) : Vec3::UnitX();
    l.stiffness = S.k[i];
    l.damping = S.c[i];
    l.element = fmt::format("spring '{}'", S.name[i]);
    links.push_back(l);
    // A zero-length or compressed-through spring acts in every direction: add the other two axes.
    if (d.norm() <= 1e-12) {
      for (const Vec3& e : {Vec3::UnitY().eval(), Vec3::UnitZ().eval()}) {
        l.direction = e;
        links.push_back(l);
      }
    }
  }
  // path elements: one link per segment with the element's largest tangent stiffness. A via point
  // on the straight line between its neighbours (a curved muscle's point on a vertebra it crosses)
  // does not move the path length to first order (its length gradient u_in - u_out is zero), so it
  // is skipped: the link spans its neighbours, which is the exact rank-one bound k g^T M^-1 g of a
  // straight path.
  auto addPath = [&](int path, double k, double c, const std::string& what) {
    const size_t p = static_cast<size_t>(path);
    std::vector<PointHandle> pts;
    for (int j = m.paths.first(p); j < m.paths.end(p); ++j) {
      const PointHandle& h = m.paths.point[static_cast<size_t>(j)];
      const bool via = j > m.paths.first(p) && j + 1 < m.paths.end(p);
      if (via) {
        const Vec3 u_in = pos0(h) - pos0(pts.back());
        const Vec3 u_out = pos0(m.paths.point[static_cast<size_t>(j + 1)]) - pos0(h);
        if (u_in.norm() > 1e-12 && u_out.norm() > 1e-12 &&
            (u_in.normalized() - u_out.normalized()).norm() < 1e-6)
          continue;
      }
      pts.push_back(h);
    }
    for (size_t j = 0; j + 1 < pts.size(); ++j) {
      StiffnessLink l;
      l.a = pts[j];
      l.b = pts[j + 1];
      const Vec3 d = pos0(l.b) - pos0(l.a);
      l.direction = d.norm() > 1e-12 ? Vec3(d.normalized()) : Vec3::UnitX();
      l.stiffness = k;
      l.damping = c;
      l.element = what;
      links.push_back(l);
    }
  };
  namespace hill = forces::hill;
  for (size_t i = 0; i < m.muscles.size(); ++i) {
    const hill::HillParams& p = m.muscles.params[i];
    // active: N_a <= 1, F_v <= C_mvl; |dF_l/d delta| <= sqrt(2) e^(-1/2) / width
    const double w = p.C_sh * p.aL_opt * p.L_ofib;
    const double fv = p.use_force_velocity ? std::max(1.0, p.C_mvl) : 1.0;
    double k = p.F_max * fv * std::sqrt(2.0) * std::exp(-0.5) / w;
    // passive: its slope at 50 % strain (the exponential has no finite maximum; documented bound)
    if (p.passive) k += p.F_max * hill::passiveForceLengthSlope(p, 0.5 * p.L_ofib);
    double c = p.C_damp;
    // the force-velocity curve acts like a damper: dF/d(delta_dot) <= F_max dF_v/dv_n / v_max
    if (p.use_force_velocity)
      c += p.F_max * std::max((1.0 + p.C_short) / p.C_short, (p.C_mvl - 1.0) / p.C_leng) / p.v_max;
    addPath(m.muscles.path[i], k, c, fmt::format("muscle '{}'", m.muscles.name[i]));
  }
  for (size_t i = 0; i < m.general_springs.size(); ++i) {
    const auto& p = m.general_springs.params[i];
    double r = std::abs(p.A);
    if (p.g) r += p.g->yMaxAbs();
    addPath(m.general_springs.path[i], r * p.f.maxAbsSlope(), p.C,
            fmt::format("nonlinear spring '{}'", m.general_springs.name[i]));
  }
  for (size_t i = 0; i < m.ligaments.size(); ++i) {
    const auto& p = m.ligaments.params[i];
    double k = m.ligaments.scale[i] * p.curve.maxAbsSlope();
    const double c = m.ligaments.scale[i] * p.damping;
    if (p.rate_multiplier) k *= std::max(1.0, p.rate_multiplier->yMaxAbs());
    const size_t first = links.size();
    addPath(m.ligaments.path[i], k, c, fmt::format("ligament '{}'", m.ligaments.name[i]));
    // F_c(d) m(rate) is a damper of coefficient F_c dm/d(rate): the run follows it with the force
    // (its bound, the force at failure, is several times what a run reaches)
    if (p.rate_multiplier)
      for (size_t e = first; e < links.size(); ++e) {
        links[e].rate_ligament = static_cast<std::int32_t>(i);
        links[e].rate_damping_per_newton = p.rate_multiplier->maxAbsSlope();
      }
  }
  const auto& B = m.bushings;
  for (size_t i = 0; i < B.size(); ++i) {
    const int ba = B.body_a[i], bb = B.body_b[i];
    const PointHandle ha = ba < 0 ? PointHandle{PointHandle::Kind::Ground, -1, B.offset_a[i]}
                                  : PointHandle{PointHandle::Kind::Body, ba, B.offset_a[i]};
    const PointHandle hb = bb < 0 ? PointHandle{PointHandle::Kind::Ground, -1, B.offset_b[i]}
                                  : PointHandle{PointHandle::Kind::Body, bb, B.offset_b[i]};
    const Mat3 axes =
        ba < 0 ? B.frame_a[i].toRotationMatrix()
               : Mat3((m.bodies.q0[static_cast<size_t>(ba)] * B.frame_a[i]).toRotationMatrix());
    for (int k = 0; k < 6; ++k) {
      const BushingDof& d = B.dof[i][static_cast<size_t>(k)];
      if (!d.active) continue;
      StiffnessLink l;
      l.a = ha;
      l.b = hb;
      l.direction = axes.col(k % 3);
      l.rotational = k >= 3;
      l.stiffness = d.has_curve ? d.scale * d.curve.maxAbsSlope() : d.stiffness;
      // the damping where the curve is stiffest
      l.damping =
          forces::tangentScaledDamping(d.damping, d.damping_reference_stiffness, l.stiffness);
      l.element = fmt::format(
          "bushing '{}' ({})", B.name[i],
          std::array<const char*, 6>{"x", "y", "z", "rx", "ry", "rz"}[static_cast<size_t>(k)]);
      links.push_back(l);
    }
  }
  // ellipsoid-plane contacts: the largest normal tangent stiffness along the plane normal and
  // the friction stick spring in the plane, at the t0 deepest point
  const auto& E = m.ellipsoid_contacts;
  for (size_t i = 0; i < E.size(); ++i) {
    const size_t be = static_cast<size_t>(E.body_e[i]);
    const int bp = E.body_p[i];
    const Mat3 Re = m.bodies.q0[be].toRotationMatrix();
    Vec3 p0 = E.plane_point[i], n = E.plane_normal[i], u = E.plane_u[i];
    if (bp >= 0) {
      const Mat3 Rp = m.bodies.q0[static_cast<size_t>(bp)].toRotationMatrix();
      p0 = m.bodies.x0[static_cast<size_t>(bp)] + Rp * p0;
      n = Rp * n;
      u = Rp * u;
    }
    const forces::EllipsoidPlaneGap g = forces::ellipsoidPlaneGap(
        m.bodies.x0[be] + Re * E.centre[i], Re * E.axes[i], E.semi_axes[i], p0, n);
    StiffnessLink l;
    l.a = PointHandle{PointHandle::Kind::Body, E.body_e[i],
                      Re.transpose() * (g.contact - m.bodies.x0[be])};
    l.b = bp < 0 ? PointHandle{PointHandle::Kind::Ground, -1, g.contact}
                 : PointHandle{PointHandle::Kind::Body, bp,
                               m.bodies.q0[static_cast<size_t>(bp)].toRotationMatrix().transpose() *
                                   (g.contact - m.bodies.x0[static_cast<size_t>(bp)])};
    const auto& par = E.params[i];
    const double k =
        par.normal_law == contact::NormalLaw::Curve ? E.curve[i].maxAbsSlope() : par.stiffness;
    l.direction = n;
    l.stiffness = k;
    l.damping = 2.0 * par.damping_ratio * std::sqrt(k * E.effective_mass[i]);
    l.element = fmt::format("ellipsoid contact '{}' (normal)", E.name[i]);
    links.push_back(l);
    if (par.friction == contact::FrictionLaw::ElasticSpring) {
      for (const Vec3& t : {u, Vec3(n.cross(u))}) {
        l.direction = t;
        l.stiffness = par.tangential_stiffness;
        l.damping = 0;
        l.element = fmt::format("ellipsoid contact '{}' (friction)", E.name[i]);
        links.push_back(l);
      }
    }
  }
  return links;
}

namespace {

// Per-end sums (element eigenvalue theorem): cheap for any size, conservative.
TimeStepInfo sumBound(const Model& m, const std::vector<StiffnessLink>& links) {
  // Eigenvalue contributions of each link at each of its ends, summed per end: stiffness (k x
  // flexibility) for the highest frequency, damping (c x flexibility) for the highest decay rate.
  // Each bound uses its own partition of the end masses (element eigenvalue theorem), so a stiff
  // spring does not steal the mass a damper needs, and vice versa.
  std::map<EndKey, double> ksum, csum;
  auto key = [](const PointHandle& h) { return EndKey{static_cast<int>(h.kind), h.index}; };
  std::vector<std::array<double, 2>> flex(links.size());
  for (size_t e = 0; e < links.size(); ++e) {
    const auto& l = links[e];
    flex[e] = {flexibility(m, l.a, l), flexibility(m, l.b, l)};
    if (l.a.kind != PointHandle::Kind::Ground) {
      ksum[key(l.a)] += l.stiffness * flex[e][0];
      csum[key(l.a)] += l.damping * flex[e][0];
    }
    if (l.b.kind != PointHandle::Kind::Ground) {
      ksum[key(l.b)] += l.stiffness * flex[e][1];
      csum[key(l.b)] += l.damping * flex[e][1];
    }
  }
  TimeStepInfo info;
  info.stable = std::numeric_limits<double>::infinity();
  for (size_t e = 0; e < links.size(); ++e) {
    const auto& l = links[e];
    double lam = 0,
           mu = 0;  // bounds of omega^2 and of the decay rate c/m of the modes this link is in
    if (flex[e][0] > 0) {
      lam += l.stiffness > 0 ? ksum[key(l.a)] : 0.0;
      mu += l.damping > 0 ? csum[key(l.a)] : 0.0;
    }
    if (flex[e][1] > 0) {
      lam += l.stiffness > 0 ? ksum[key(l.b)] : 0.0;
      mu += l.damping > 0 ? csum[key(l.b)] : 0.0;
    }
    if (!(lam > 0) && !(mu > 0)) continue;
    info.lam = std::max(info.lam, lam);  // the run combines the largest of each (conservative)
    info.mu_fixed = std::max(info.mu_fixed, mu);
    const double dt = dampedStableStep(lam, mu);
    if (dt < info.stable) {
      info.stable = dt;
      info.controlling = l.element;
    }
    info.limiting.emplace_back(dt, l.element);
  }
  std::sort(info.limiting.begin(), info.limiting.end());
  // keep the five smallest distinct elements
  std::vector<std::pair<double, std::string>> top;
  for (const auto& e : info.limiting) {
    bool seen = false;
    for (const auto& t : top) seen |= t.second == e.second;
    if (!seen) top.push_back(e);
    if (top.size() == 5) break;
  }
  info.limiting = top;
  info.mode = "per-end sums of the element bounds";
  return info;
}

// The largest model the assembled estimate handles: a dense symmetric eigenproblem of this size
// costs a few ms at compile time; larger models (solid meshes) keep the per-end sums.
constexpr int kMaxAssembledDofs = 300;

// The bound matrices K = sum k g g^T and C = sum c g g^T of the links, with each link at its
// largest tangent stiffness, assembled in mass-normalised coordinates (M^-1/2 K M^-1/2), and their
// largest eigenvalues: omega_max^2 and the largest decay rate of the whole model (Rayleigh: no
// mode of the real tangent exceeds them while no element exceeds its largest slope). Exact for
// linear models; the per-end sums (sumBound) over-estimate chains of light bodies by 2-4x.
// Empty when a link ends on more free degrees of freedom than kMaxAssembledDofs.
std::optional<TimeStepInfo> assembledBound(const Model& m,
                                           const std::vector<StiffnessLink>& links) {
  std::vector<int> body_dof(m.bodies.size(), -1), node_dof(m.nodes.size(), -1);
  std::vector<double> inv_sqrt_mass;  // per DOF
  auto dofOf = [&](const PointHandle& h) -> int {
    if (!isFree(m, h)) return -1;
    const size_t i = static_cast<size_t>(h.index);
    if (h.kind == PointHandle::Kind::Node) {
      if (node_dof[i] < 0) {
        node_dof[i] = static_cast<int>(inv_sqrt_mass.size());
        for (int k = 0; k < 3; ++k) inv_sqrt_mass.push_back(std::sqrt(m.nodes.inv_mass[i]));
      }
      return node_dof[i];
    }
    if (body_dof[i] < 0) {
      body_dof[i] = static_cast<int>(inv_sqrt_mass.size());
      for (int k = 0; k < 3; ++k) inv_sqrt_mass.push_back(std::sqrt(m.bodies.inv_mass[i]));
      for (int k = 0; k < 3; ++k) inv_sqrt_mass.push_back(std::sqrt(m.bodies.inv_inertia[i](k)));
    }
    return body_dof[i];
  };
  // each link's gradient: up to 6 entries per end (sparse), mass-normalised
  struct Entry {
    int dof;
    double value;
  };
  std::vector<std::vector<Entry>> grads(links.size());
  for (size_t e = 0; e < links.size(); ++e) {
    const StiffnessLink& l = links[e];
    for (int end = 0; end < 2; ++end) {
      const PointHandle& h = end == 0 ? l.a : l.b;
      const double sign = end == 0 ? -1.0 : 1.0;
      const int d = dofOf(h);
      if (d < 0) continue;
      if (static_cast<int>(inv_sqrt_mass.size()) > kMaxAssembledDofs) return std::nullopt;
      if (h.kind == PointHandle::Kind::Node) {
        if (l.rotational) continue;  // nodes take no moment
        for (int k = 0; k < 3; ++k) grads[e].push_back({d + k, sign * l.direction(k)});
        continue;
      }
      const Mat3 R = m.bodies.q0[static_cast<size_t>(h.index)].toRotationMatrix();
      // translation in world axes; rotation in principal axes (where the inertia is diagonal)
      const Vec3 rot = l.rotational ? Vec3(R.transpose() * l.direction)
                                    : Vec3(R.transpose() * (R * h.local).cross(l.direction));
      if (!l.rotational)
        for (int k = 0; k < 3; ++k) grads[e].push_back({d + k, sign * l.direction(k)});
      for (int k = 0; k < 3; ++k) grads[e].push_back({d + 3 + k, sign * rot(k)});
    }
    for (Entry& g : grads[e]) g.value *= inv_sqrt_mass[static_cast<size_t>(g.dof)];
  }
  const int n = static_cast<int>(inv_sqrt_mass.size());
  TimeStepInfo info;
  info.stable = std::numeric_limits<double>::infinity();
  if (n == 0) return info;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), C = Eigen::MatrixXd::Zero(n, n);
  for (size_t e = 0; e < links.size(); ++e)
    for (const Entry& gi : grads[e])
      for (const Entry& gj : grads[e]) {
        K(gi.dof, gj.dof) += links[e].stiffness * gi.value * gj.value;
        C(gi.dof, gj.dof) += links[e].damping * gi.value * gj.value;
      }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ek(K), ec(C);
  const double lam = std::max(ek.eigenvalues()(n - 1), 0.0);
  const double mu = std::max(ec.eigenvalues()(n - 1), 0.0);
  info.lam = lam;
  info.mu_fixed = mu;
  if (!(lam > 0) && !(mu > 0)) return info;
  info.stable = dampedStableStep(lam, mu);
  // the mode that limits more: the stiffest (2 / omega) or the most damped (2 / decay rate)
  const bool damping_controls = mu > 0 && (lam <= 0 || 2.0 / mu < 2.0 / std::sqrt(lam));
  const Eigen::VectorXd phi =
      damping_controls ? ec.eigenvectors().col(n - 1).eval() : ek.eigenvectors().col(n - 1).eval();
  const double top = damping_controls ? mu : lam;
  std::map<std::string, double> share;  // element -> fraction of the mode's eigenvalue
  for (size_t e = 0; e < links.size(); ++e) {
    double gphi = 0;
    for (const Entry& g : grads[e]) gphi += g.value * phi(g.dof);
    const double coef = damping_controls ? links[e].damping : links[e].stiffness;
    // one element can give several links (segments, bushing axes): name it once
    std::string name = links[e].element;
    if (const auto p = name.find(" ("); p != std::string::npos && name.back() == ')') name.erase(p);
    share[name] += coef * gphi * gphi / top;
  }
  for (const auto& [name, f] : share) info.mode_shares.emplace_back(f, name);
  std::sort(info.mode_shares.rbegin(), info.mode_shares.rend());
  if (info.mode_shares.size() > 5) info.mode_shares.resize(5);
  info.controlling = info.mode_shares.empty() ? "" : info.mode_shares.front().second;
  info.mode = fmt::format("{} mode: omega_max {:.4g} rad/s, largest decay rate {:.4g} 1/s",
                          damping_controls ? "most damped" : "stiffest", std::sqrt(lam), mu);
  return info;
}

}  // namespace

TimeStepInfo estimateStableStep(const Model& m, const std::vector<StiffnessLink>& links) {
  if (auto a = assembledBound(m, links)) return *a;
  return sumBound(m, links);
}

double dampedStableStep(double lam, double mu) {
  if (lam > 0) {
    const double w = std::sqrt(lam);
    const double xi = mu / (2.0 * w);
    return 2.0 / w * (std::sqrt(1.0 + xi * xi) - xi);
  }
  return mu > 0 ? 2.0 / mu : std::numeric_limits<double>::infinity();  // a pure damper
}

namespace {

// The rate-dependent ligaments' links with the flexibility of their ends, for the runner.
void collectRateLinks(const Model& m, const std::vector<StiffnessLink>& links, TimeStepInfo& info) {
  std::map<EndKey, std::int32_t> ends;
  for (const StiffnessLink& l : links) {
    if (l.rate_ligament < 0) continue;
    TimeStepInfo::RateLink r;
    r.ligament = l.rate_ligament;
    r.damping_per_newton = l.rate_damping_per_newton;
    const std::array<const PointHandle*, 2> hs{&l.a, &l.b};
    for (size_t k = 0; k < 2; ++k) {
      const double f = flexibility(m, *hs[k], l);
      if (!(f > 0)) continue;
      const EndKey key{static_cast<int>(hs[k]->kind), hs[k]->index};
      const auto it = ends.emplace(key, static_cast<std::int32_t>(ends.size())).first;
      r.end[k] = it->second;
      r.flex[k] = f;
    }
    info.rate_links.push_back(r);
  }
  info.rate_ends = static_cast<std::int32_t>(ends.size());
}

}  // namespace

TimeStepInfo chooseTimeStep(const Model& m) {
  const std::vector<StiffnessLink> links = collectStiffnessLinks(m);
  TimeStepInfo info = estimateStableStep(m, links);
  collectRateLinks(m, links, info);
  forces::addSolidStableSteps(m, info);  // hexahedra and contact penalties
  const auto& sim = m.sim;
  // mass-proportional damping c: explicit decay limit dt < 2 / c
  const double c = std::max(sim.settle_damping, 0.0) + sim.damping;
  if (c > 0 && 2.0 / c < info.stable) {
    info.stable = 2.0 / c;
    info.controlling = "mass-proportional damping (simulation.settle_damping + damping)";
  }
  if (sim.dt) {
    if (!(*sim.dt > 0) || !std::isfinite(*sim.dt))
      throwInputError(sim.dt_loc, "simulation", "", "dt must be positive",
                      fmt::format("{} s", *sim.dt), "> 0 s");
    info.chosen = *sim.dt;
    info.reason = std::isfinite(info.stable)
                      ? fmt::format("given by simulation.dt ({:.4g} x the stable step)",
                                    info.chosen / info.stable)
                      : "given by simulation.dt";
    return info;
  }
  double dt;
  if (std::isfinite(info.stable)) {
    dt = sim.dt_safety * info.stable;
    info.reason = fmt::format("{} x stable step", sim.dt_safety);
  } else {
    dt = sim.output_interval / 10.0;
    info.reason = "no element limits the step: output_interval / 10";
  }
  const double n = std::ceil(sim.output_interval / dt - 1e-9);
  info.chosen = sim.output_interval / n;
  if (info.chosen < dt * (1 - 1e-12)) info.reason += ", reduced to divide the output interval";
  return info;
}

}  // namespace necksim
