#include "solids/fluid_cavity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <fmt/format.h>

namespace necksim::solids {

void CavitySurface::addFace(std::span<const int> face) {
  nodes.insert(nodes.end(), face.begin(), face.end());
  offsets.push_back(static_cast<int>(nodes.size()));
  for (int n : face) n_nodes = std::max(n_nodes, n + 1);
}

double cavityVolume(const CavitySurface& s, std::span<const Vec3> x, std::span<Vec3> gradient) {
  const bool grad = !gradient.empty();
  if (grad) std::fill(gradient.begin(), gradient.end(), Vec3::Zero());
  // reference point: the mean node (keeps the tetrahedra small: less round-off)
  Vec3 o = Vec3::Zero();
  for (const Vec3& p : x) o += p;
  if (!x.empty()) o /= static_cast<double>(x.size());
  double six_v = 0.0;
  for (std::size_t f = 0; f < s.numFaces(); ++f) {
    const int begin = s.offsets[f], end = s.offsets[f + 1];
    const int n = end - begin;
    Vec3 c = Vec3::Zero();
    for (int k = begin; k < end; ++k)
      c += x[static_cast<std::size_t>(s.nodes[static_cast<std::size_t>(k)])];
    c = c / n - o;
    Vec3 dc = Vec3::Zero();  // d(6V)/dc of this face
    for (int k = 0; k < n; ++k) {
      const int ia = s.nodes[static_cast<std::size_t>(begin + k)];
      const int ib = s.nodes[static_cast<std::size_t>(begin + (k + 1) % n)];
      const Vec3 a = x[static_cast<std::size_t>(ia)] - o, b = x[static_cast<std::size_t>(ib)] - o;
      six_v += a.dot(b.cross(c));
      if (grad) {
        gradient[static_cast<std::size_t>(ia)] += b.cross(c);
        gradient[static_cast<std::size_t>(ib)] += c.cross(a);
        dc += a.cross(b);
      }
    }
    if (grad)
      for (int k = begin; k < end; ++k)
        gradient[static_cast<std::size_t>(s.nodes[static_cast<std::size_t>(k)])] += dc / n;
  }
  if (grad)
    for (Vec3& g : gradient) g /= 6.0;
  return six_v / 6.0;
}

std::vector<double> cavityNodeAreas(const CavitySurface& s, std::span<const Vec3> x) {
  std::vector<double> share(x.size(), 0.0);
  for (std::size_t f = 0; f < s.numFaces(); ++f) {
    const int begin = s.offsets[f], end = s.offsets[f + 1], n = end - begin;
    auto node = [&](int k) {
      return x[static_cast<std::size_t>(s.nodes[static_cast<std::size_t>(k)])];
    };
    Vec3 c = Vec3::Zero();
    for (int k = begin; k < end; ++k) c += node(k);
    c /= n;
    double area = 0;
    for (int k = 0; k < n; ++k)
      area += 0.5 * (node(begin + k) - c).cross(node(begin + (k + 1) % n) - c).norm();
    for (int k = begin; k < end; ++k)
      share[static_cast<std::size_t>(s.nodes[static_cast<std::size_t>(k)])] += area / n;
  }
  return share;
}

std::string SurfaceDefect::describe(const std::function<std::string(int)>& node_name) const {
  switch (kind) {
    case Kind::FaceTooSmall:
      return "has fewer than 3 nodes";
    case Kind::RepeatedNode:
      return fmt::format("repeats node '{}'", node_name(a));
    case Kind::OpenEdge:
      return fmt::format("has edge '{}'-'{}' that no other face shares: the surface is not closed",
                         node_name(a), node_name(b));
    case Kind::InconsistentOrientation:
      return fmt::format(
          "runs edge '{}'-'{}' in the same direction as another face: the faces are not "
          "consistently oriented",
          node_name(a), node_name(b));
    case Kind::ManyFaces:
      return fmt::format("has edge '{}'-'{}' that more than two faces share", node_name(a),
                         node_name(b));
  }
  return {};
}

std::optional<SurfaceDefect> checkClosedSurface(const CavitySurface& s) {
  using Kind = SurfaceDefect::Kind;
  // per undirected edge: the faces running it a->b (a < b) and b->a
  struct Use {
    int forward = 0, backward = 0, face = -1;
  };
  std::map<std::pair<int, int>, Use> edges;
  for (std::size_t f = 0; f < s.numFaces(); ++f) {
    const int begin = s.offsets[f], end = s.offsets[f + 1], n = end - begin;
    const int fi = static_cast<int>(f);
    if (n < 3) return SurfaceDefect{Kind::FaceTooSmall, fi};
    for (int i = begin; i < end; ++i)
      for (int j = i + 1; j < end; ++j)
        if (s.nodes[static_cast<std::size_t>(i)] == s.nodes[static_cast<std::size_t>(j)])
          return SurfaceDefect{Kind::RepeatedNode, fi, s.nodes[static_cast<std::size_t>(i)]};
    for (int k = 0; k < n; ++k) {
      const int a = s.nodes[static_cast<std::size_t>(begin + k)];
      const int b = s.nodes[static_cast<std::size_t>(begin + (k + 1) % n)];
      Use& u = edges[{std::min(a, b), std::max(a, b)}];
      (a < b ? u.forward : u.backward) += 1;
      if (u.face < 0) u.face = fi;
      if (u.forward > 1 || u.backward > 1) {
        if (u.forward + u.backward > 2) return SurfaceDefect{Kind::ManyFaces, fi, a, b};
        return SurfaceDefect{Kind::InconsistentOrientation, fi, a, b};
      }
    }
  }
  for (const auto& [e, u] : edges) {
    if (u.forward + u.backward > 2)
      return SurfaceDefect{Kind::ManyFaces, u.face, e.first, e.second};
    if (u.forward != 1 || u.backward != 1)
      return SurfaceDefect{Kind::OpenEdge, u.face, e.first, e.second};
  }
  return std::nullopt;
}

double fluidPressure(double K, double V0, double V) {
  return -K * std::log1p((V - V0) / V0);
}

double fluidEnergy(double K, double V0, double V) {
  // K V0 ((1 + e) ln(1 + e) - e), e = V / V0 - 1: the two terms cancel to O(e^2), so small
  // changes take the series sum_k>=2 (-e)^k / (k (k - 1)) (error < e^7 / 42)
  const double e = (V - V0) / V0;
  if (std::abs(e) < 1e-2)
    return K * V0 * e * e * (1.0 / 2 + e * (-1.0 / 6 + e * (1.0 / 12 + e * (-1.0 / 20 + e / 30))));
  return K * V0 * ((1 + e) * std::log1p(e) - e);
}

double fluidCavityStableStep(double K, double V, double g_mobility_g) {
  const double w2 = K / V * g_mobility_g;
  if (!(w2 > 0)) return std::numeric_limits<double>::infinity();
  return 2.0 / std::sqrt(w2);
}

}  // namespace necksim::solids
