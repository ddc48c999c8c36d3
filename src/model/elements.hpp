#pragma once
// Compiled tables of the discrete element families (structure of arrays, one table per family,
// so each kernel is a tight loop over one law). Paths are stored once for all path elements.
#include <cstdint>
#include <string>
#include <vector>

#include "contact/penalty.hpp"
#include "core/curve.hpp"
#include "core/error.hpp"
#include "core/math.hpp"
#include "forces/laws/activation.hpp"
#include "forces/laws/general_spring.hpp"
#include "forces/laws/hill.hpp"
#include "forces/laws/ligament.hpp"
#include "model/point.hpp"

namespace necksim {

/// Element families; the numbers index elementFamilies() (model/channels.cpp).
enum class Family : int {
  Spring = 0,
  Muscle = 1,
  GeneralSpring = 2,
  Ligament = 3,
  Bushing = 4,
  EllipsoidContact = 5
};

/// Points of all path elements: path p runs through point[offset[p]] ... point[offset[p+1]-1].
struct PathTable {
  std::vector<std::int32_t> offset{0};
  std::vector<PointHandle> point;
  // The distinct points of all paths, laid out for the kernels (forces/path.hpp): the points of
  // body 0, then of body 1, ... (slots [body_slots[b], body_slots[b + 1])), then ground and node
  // points. Structure of arrays: offsets from the CG in principal axes (m) for body slots, the
  // world position for ground slots; the node index for node slots (-1 otherwise).
  std::vector<std::int32_t> slot;  // per point: its slot
  std::vector<double> local_x, local_y, local_z;
  std::vector<std::int32_t> slot_node;
  std::vector<std::int32_t> body_slots{0};  // size bodies + 1
  [[nodiscard]] size_t size() const { return offset.size() - 1; }
  [[nodiscard]] size_t slots() const { return slot_node.size(); }
  [[nodiscard]] int first(size_t p) const { return offset[p]; }
  [[nodiscard]] int end(size_t p) const { return offset[p + 1]; }
};

/// Fills the slot layout of `P` (PathTable::slot ...) from its points, for a model of `bodies`
/// bodies: equal points (same body or node and offset) share a slot.
void indexPathSlots(PathTable& P, size_t bodies);

struct MuscleTable {
  std::vector<std::string> name, group, side, role;
  std::vector<SourceLoc> loc;
  std::vector<std::int32_t> path;
  std::vector<forces::hill::HillParams> params;
  // open-loop muscles: N_a(t); a muscle a controller drives holds Constant{its tone} here (its
  // activation at rest) and its index into Model::feedback_muscles in `feedback` (-1: open loop)
  std::vector<forces::activation::Source> activation;
  std::vector<std::int32_t> feedback;
  [[nodiscard]] size_t size() const { return name.size(); }
};

struct GeneralSpringTable {
  std::vector<std::string> name;
  std::vector<SourceLoc> loc;
  std::vector<std::int32_t> path;
  std::vector<forces::general_spring::Params> params;
  std::vector<double> rest_length;  // m
  [[nodiscard]] size_t size() const { return name.size(); }
};

struct LigamentTable {
  std::vector<std::string> name, type, level;
  std::vector<SourceLoc> loc;
  std::vector<std::int32_t> path;
  std::vector<forces::ligament::Params> params;
  std::vector<double> rest_length, scale;  // m, -
  std::vector<double> initial_length;      // m, path length in the model's initial posture (strain)
  [[nodiscard]] size_t size() const { return name.size(); }
};

/// One degree of freedom of a bushing (compiled).
struct BushingDof {
  bool active = false;
  bool has_curve = false;
  LoadCurve curve;         // linear extrapolation; SI
  double stiffness = 0.0;  // used when !has_curve
  double scale = 1.0;
  double damping = 0.0;
  double damping_reference_stiffness = 0.0;  // 0: constant damping (forces/laws/bushing_damping)
  int sign_mode = 0;                         // 0 both, -1 compression only, +1 tension only
};

struct BushingTable {
  std::vector<std::string> name;
  std::vector<SourceLoc> loc;
  std::vector<std::int32_t> body_a, body_b;  // -1: ground
  std::vector<Vec3> offset_a,
      offset_b;  // joint origin in each body's principal frame (m) (ground: world)
  std::vector<Quat> frame_a,
      frame_b;  // joint axes relative to each body's principal axes (ground: world)
  std::vector<std::array<BushingDof, 6>> dof;
  std::vector<double> until;  // s, removed after this time (+inf: never)
  [[nodiscard]] size_t size() const { return name.size(); }
};

/// Ellipsoid-plane contacts (compiled). Geometry in each body's principal frame (ground: world).
struct EllipsoidContactTable {
  std::vector<std::string> name;
  std::vector<SourceLoc> loc;
  std::vector<std::int32_t> body_e, body_p;  // ellipsoid body (>= 0), plane body (-1: ground)
  std::vector<Vec3> centre;                  // ellipsoid centre, body_e principal frame
  std::vector<Mat3> axes;                    // ellipsoid axes in body_e principal frame (columns)
  std::vector<Vec3> semi_axes;               // m
  std::vector<Vec3> plane_point, plane_normal, plane_u;  // body_p principal frame (ground: world)
  std::vector<std::uint8_t> bounded;
  std::vector<std::array<double, 4>> extent;   // u_min u_max w_min w_max (m)
  std::vector<LoadCurve> curve;                // force vs penetration (empty if linear)
  std::vector<contact::PenaltyParams> params;  // force_curve unset: the kernel binds `curve`
  std::vector<double> effective_mass;          // kg, reduced mass of the two bodies
  [[nodiscard]] size_t size() const { return name.size(); }
};

}  // namespace necksim
