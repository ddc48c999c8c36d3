#pragma once
// Geometry of path elements (muscles with via points, ligaments, general springs): the length is
// the sum of the segment lengths, the rate the sum of the segments' rates, and a tension T acts
// along every segment, equal and opposite on the points it joins (frictionless via points). The
// kernels read the point positions and velocities updatePathPoints() stores in the State, gather
// the forces per point, and applyPathSlotForces() puts them on the bodies and nodes.
#include <algorithm>
#include <cmath>

#include "model/model.hpp"
#include "model/state.hpp"

namespace necksim::forces {

struct PathKinematics {
  double length = 0;  // m
  double rate = 0;    // m/s, lengthening positive
};

/// World position, velocity and (for body points) offset from the body's CG of every distinct
/// path point, once per force evaluation (State::path, by PathTable slot: the points of a body are
/// contiguous, so the rotation is applied in one loop over plain arrays), and the slot forces
/// zeroed. The muscles, ligaments and springs that follow read these instead of rotating each
/// point twice.
inline void updatePathPoints(const PathTable& P, State& s) {
  auto& q = s.path;
  const size_t nb = P.body_slots.size() - 1;
  for (size_t b = 0; b < nb; ++b) {
    const Mat3& R = s.body_R[b];
    const Vec3 w = R * s.body_w[b];  // world angular velocity
    const Vec3& x = s.body_x[b];
    const Vec3& v = s.body_v[b];
    const double r00 = R(0, 0), r01 = R(0, 1), r02 = R(0, 2), r10 = R(1, 0), r11 = R(1, 1),
                 r12 = R(1, 2), r20 = R(2, 0), r21 = R(2, 1), r22 = R(2, 2);
    const size_t k1 = static_cast<size_t>(P.body_slots[b + 1]);
    for (size_t k = static_cast<size_t>(P.body_slots[b]); k < k1; ++k) {
      const double lx = P.local_x[k], ly = P.local_y[k], lz = P.local_z[k];
      const double rx = r00 * lx + r01 * ly + r02 * lz;
      const double ry = r10 * lx + r11 * ly + r12 * lz;
      const double rz = r20 * lx + r21 * ly + r22 * lz;
      q.rx[k] = rx;
      q.ry[k] = ry;
      q.rz[k] = rz;
      q.x[k] = x.x() + rx;
      q.y[k] = x.y() + ry;
      q.z[k] = x.z() + rz;
      q.vx[k] = v.x() + w.y() * rz - w.z() * ry;
      q.vy[k] = v.y() + w.z() * rx - w.x() * rz;
      q.vz[k] = v.z() + w.x() * ry - w.y() * rx;
    }
  }
  for (size_t k = static_cast<size_t>(P.body_slots[nb]); k < P.slots(); ++k) {
    const std::int32_t n = P.slot_node[k];
    const Vec3 x = n < 0 ? Vec3(P.local_x[k], P.local_y[k], P.local_z[k])  // ground
                         : s.node_x[static_cast<size_t>(n)];
    const Vec3 v = n < 0 ? Vec3::Zero() : s.node_v[static_cast<size_t>(n)];
    q.x[k] = x.x();
    q.y[k] = x.y();
    q.z[k] = x.z();
    q.vx[k] = v.x();
    q.vy[k] = v.y();
    q.vz[k] = v.z();
    q.rx[k] = q.ry[k] = q.rz[k] = 0.0;
  }
  std::fill(q.fx.begin(), q.fx.end(), 0.0);
  std::fill(q.fy.begin(), q.fy.end(), 0.0);
  std::fill(q.fz.begin(), q.fz.end(), 0.0);
}

/// The segment from slot i0 to slot i1: its components (m) and length.
struct SlotSegment {
  double dx, dy, dz, length;
};
inline SlotSegment slotSegment(const State::PathSlots& q, size_t i0, size_t i1) {
  const double dx = q.x[i1] - q.x[i0], dy = q.y[i1] - q.y[i0], dz = q.z[i1] - q.z[i0];
  return {dx, dy, dz, std::sqrt(dx * dx + dy * dy + dz * dz)};
}

/// Length and lengthening rate of path p from the points of updatePathPoints().
inline PathKinematics pathKinematics(const State& s, const PathTable& P, size_t p) {
  PathKinematics k;
  const auto& q = s.path;
  const size_t b = static_cast<size_t>(P.first(p)), e = static_cast<size_t>(P.end(p));
  size_t i0 = static_cast<size_t>(P.slot[b]);
  for (size_t i = b + 1; i < e; ++i) {
    const size_t i1 = static_cast<size_t>(P.slot[i]);
    const auto [dx, dy, dz, L] = slotSegment(q, i0, i1);
    k.length += L;
    if (L > 1e-15)
      k.rate +=
          (dx * (q.vx[i1] - q.vx[i0]) + dy * (q.vy[i1] - q.vy[i0]) + dz * (q.vz[i1] - q.vz[i0])) /
          L;
    i0 = i1;
  }
  return k;
}

/// Adds tension T (N, pulling the ends together) along every segment of path p to the slot forces:
/// each segment pulls its two points toward each other (frictionless via points).
inline void applyPathTension(State& s, const PathTable& P, size_t p, double T) {
  if (T == 0.0) return;
  auto& q = s.path;
  const size_t b = static_cast<size_t>(P.first(p)), e = static_cast<size_t>(P.end(p));
  size_t i0 = static_cast<size_t>(P.slot[b]);
  for (size_t i = b + 1; i < e; ++i) {
    const size_t i1 = static_cast<size_t>(P.slot[i]);
    const auto [dx, dy, dz, L] = slotSegment(q, i0, i1);
    if (L > 1e-15) {
      const double c = T / L;  // on the first point of the segment, toward the second
      q.fx[i0] += c * dx;
      q.fy[i0] += c * dy;
      q.fz[i0] += c * dz;
      q.fx[i1] -= c * dx;
      q.fy[i1] -= c * dy;
      q.fz[i1] -= c * dz;
    }
    i0 = i1;
  }
}

/// Moves the slot forces of the path elements onto their bodies (force and moment about the CG)
/// and nodes; call once after the last path element of the evaluation.
inline void applyPathSlotForces(const PathTable& P, State& s) {
  const auto& q = s.path;
  const size_t nb = P.body_slots.size() - 1;
  for (size_t b = 0; b < nb; ++b) {
    double fx = 0, fy = 0, fz = 0, tx = 0, ty = 0, tz = 0;
    const size_t k1 = static_cast<size_t>(P.body_slots[b + 1]);
    for (size_t k = static_cast<size_t>(P.body_slots[b]); k < k1; ++k) {
      fx += q.fx[k];
      fy += q.fy[k];
      fz += q.fz[k];
      tx += q.ry[k] * q.fz[k] - q.rz[k] * q.fy[k];
      ty += q.rz[k] * q.fx[k] - q.rx[k] * q.fz[k];
      tz += q.rx[k] * q.fy[k] - q.ry[k] * q.fx[k];
    }
    s.body_f[b] += Vec3(fx, fy, fz);
    s.body_t[b] += Vec3(tx, ty, tz);
  }
  for (size_t k = static_cast<size_t>(P.body_slots[nb]); k < P.slots(); ++k)
    if (const std::int32_t n = P.slot_node[k]; n >= 0)
      s.node_f[static_cast<size_t>(n)] += Vec3(q.fx[k], q.fy[k], q.fz[k]);
}

}  // namespace necksim::forces
