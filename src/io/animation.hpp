#pragma once
// The recorded motion of a run, for animation writers (VTK series, the HTML report): body poses
// and line elements (muscles, ligaments, springs) at the animation sample times. Filled by the
// runner; SI units, global frame (x anterior, y left, z superior).
#include <array>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace necksim::io {

struct SurfaceMesh {
  std::vector<Vec3> vertices;  // m, in the body frame (origin at the body CG, body axes)
  std::vector<std::array<int, 3>> triangles;  // 0-based vertex indices
};

struct AnimatedBody {
  std::string name;
  SurfaceMesh mesh;               // may be empty: writers then draw a small box
  std::vector<Vec3> position;     // per frame: CG position (m)
  std::vector<Quat> orientation;  // per frame: body axes -> global
};

struct AnimatedLine {
  std::string name;
  std::string kind;                       // "muscle", "ligament", "spring", "bushing"
  std::string group;                      // anatomical group or type (may be empty)
  std::vector<std::vector<Vec3>> points;  // per frame: polyline (m)
  std::vector<double> force;              // per frame: tension (N)
};

struct Animation {
  std::vector<double> time;  // s
  std::vector<AnimatedBody> bodies;
  std::vector<AnimatedLine> lines;
  // hexahedral solids: connectivity into hex_nodes (VTK_HEXAHEDRON order), and per frame the node
  // positions (m, global) and each element's von Mises stress (Pa)
  std::vector<std::array<int, 8>> hexes;
  std::vector<std::vector<Vec3>> hex_nodes;
  std::vector<std::vector<double>> hex_von_mises;
  [[nodiscard]] size_t frames() const { return time.size(); }
};

/// One output channel of a run with its metadata (for the ISO-MME and OpenSim writers).
struct ChannelData {
  std::string name;  // necksim channel name, e.g. "head_ax"
  std::string unit;  // unit of `values`, e.g. "m/s^2"
  std::vector<double> values;
};

}  // namespace necksim::io
