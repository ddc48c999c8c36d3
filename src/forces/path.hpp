#pragma once
// Geometry of path elements (muscles with via points, ligaments, general springs): the length is
// the sum of the segment lengths, the rate the sum of the segments' rates, and a tension T acts
// along every segment, equal and opposite on the points it joins (frictionless via points). The
// kernels read the point positions and velocities updatePathPoints() stores in the State.
#include "dynamics/kinematics.hpp"

namespace necksim::forces {

struct PathKinematics {
  double length = 0;  // m
  double rate = 0;    // m/s, lengthening positive
};

/// World position, velocity and (for body points) offset from the body's CG of every path point,
/// once per force evaluation (State::path_x, path_v, path_r): the muscles, ligaments and springs
/// that follow then read them instead of rotating each point twice.
inline void updatePathPoints(const PathTable& P, State& s) {
  for (size_t b = 0; b < s.body_R.size(); ++b) s.body_w_world[b] = s.body_R[b] * s.body_w[b];
  for (size_t j = 0; j < P.point.size(); ++j) {
    const PointHandle& h = P.point[j];
    const size_t i = static_cast<size_t>(h.index);
    switch (h.kind) {
      case PointHandle::Kind::Ground:
        s.path_x[j] = h.local;
        s.path_v[j].setZero();
        s.path_r[j].setZero();
        break;
      case PointHandle::Kind::Body: {
        const Vec3 r = s.body_R[i] * h.local;
        s.path_r[j] = r;
        s.path_x[j] = s.body_x[i] + r;
        s.path_v[j] = s.body_v[i] + s.body_w_world[i].cross(r);
        break;
      }
      case PointHandle::Kind::Node:
        s.path_x[j] = s.node_x[i];
        s.path_v[j] = s.node_v[i];
        s.path_r[j].setZero();
        break;
    }
  }
}

/// Length and lengthening rate of path p from the points of updatePathPoints().
inline PathKinematics pathKinematics(const State& s, const PathTable& P, size_t p) {
  PathKinematics k;
  const size_t b = static_cast<size_t>(P.first(p)), e = static_cast<size_t>(P.end(p));
  for (size_t i = b + 1; i < e; ++i) {
    const Vec3 d = s.path_x[i] - s.path_x[i - 1];
    const double L = d.norm();
    k.length += L;
    if (L > 1e-15) k.rate += d.dot(s.path_v[i] - s.path_v[i - 1]) / L;
  }
  return k;
}

/// Applies tension T (N, pulling the ends together) along every segment of path p: each point
/// takes the pull of the segment after it minus that of the segment before it, once.
inline void applyPathTension(State& s, const PathTable& P, size_t p, double T) {
  if (T == 0.0) return;
  const size_t b = static_cast<size_t>(P.first(p)), e = static_cast<size_t>(P.end(p));
  Vec3 f_before = Vec3::Zero();  // pull of the segment ending at point j, toward its start
  for (size_t j = b; j < e; ++j) {
    Vec3 f_after = Vec3::Zero();  // pull of the segment starting at point j, toward its end
    if (j + 1 < e) {
      const Vec3 d = s.path_x[j + 1] - s.path_x[j];
      const double L = d.norm();
      if (L > 1e-15) f_after = (T / L) * d;
    }
    const Vec3 f = f_after - f_before;
    f_before = f_after;
    const PointHandle& h = P.point[j];
    const size_t i = static_cast<size_t>(h.index);
    if (h.kind == PointHandle::Kind::Body) {
      s.body_f[i] += f;
      s.body_t[i] += s.path_r[j].cross(f);
    } else if (h.kind == PointHandle::Kind::Node) {
      s.node_f[i] += f;
    }
  }
}

}  // namespace necksim::forces
