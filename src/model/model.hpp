#pragma once
// The Model: everything compile() derived from a Spec, immutable during a run (MuJoCo mjModel
// idea). Hot data are structures of arrays grouped by element family; names and source
// locations are kept beside them for messages and outputs. Units are SI.
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/curve.hpp"
#include "core/error.hpp"
#include "core/math.hpp"
#include "model/control_model.hpp"
#include "model/elements.hpp"
#include "model/solids_model.hpp"
#include "model/spec.hpp"
#include "model/tissue_model.hpp"

namespace necksim {

/// Rigid bodies. Internally each body is represented in its principal axes with its origin at the
/// composite CG (own mass plus tied nodes); `user_from_principal` and `user_origin` map back to the
/// frame the user described, for outputs.
struct BodyTable {
  std::vector<std::string> name;
  std::vector<SourceLoc> loc;
  std::vector<double> mass, inv_mass;      // kg, 1/kg (inv 0 for fixed bodies)
  std::vector<Vec3> inertia, inv_inertia;  // principal moments, kg m^2
  std::vector<Quat> user_from_principal;   // rotation principal axes -> user body axes
  std::vector<Vec3> user_origin;           // user frame origin, in principal coordinates from CG
  std::vector<std::uint8_t> fixed;
  std::vector<std::string> mesh_file;  // surface for pictures ("" none)
  std::vector<Mat3> mesh_rotation;     // file vertices -> initial global: R v + t
  std::vector<Vec3> mesh_translation;
  std::vector<std::vector<Vec3>> mesh_vertices;  // inline surface (global at t0), if any
  std::vector<std::vector<std::array<int, 3>>> mesh_triangles;
  // initial state
  std::vector<Vec3> x0, v0,
      w0_body;           // CG (m), velocity (m/s), angular velocity in principal axes (rad/s)
  std::vector<Quat> q0;  // principal axes -> global
  [[nodiscard]] size_t size() const { return name.size(); }
};

struct NodeTable {
  std::vector<std::string> name;
  std::vector<SourceLoc> loc;
  std::vector<double> mass, inv_mass;
  std::vector<Vec3> x0, v0;
  std::vector<std::int32_t> tied_body;  // -1 when free
  std::vector<Vec3> tied_local;         // offset from the body CG in principal axes
  std::vector<std::uint8_t> fixed;
  [[nodiscard]] size_t size() const { return name.size(); }
};

struct SiteTable {
  std::vector<std::string> name;
  std::vector<SourceLoc> loc;
  std::vector<PointHandle> point;
  [[nodiscard]] size_t size() const { return name.size(); }
};

/// Linear spring-dampers (tension positive).
struct SpringTable {
  std::vector<std::string> name;
  std::vector<SourceLoc> loc;
  std::vector<PointHandle> a, b;
  std::vector<double> k, c, rest_length;
  std::vector<std::uint8_t> tension_only;
  [[nodiscard]] size_t size() const { return name.size(); }
};

struct CompiledDof {
  MotionKind kind = MotionKind::None;
  std::int32_t curve = -1;
  double scale = 1.0;
};

/// Prescribed motion of one body or node (compiled from MotionSpec).
struct CompiledMotion {
  std::string name;
  SourceLoc loc;
  bool is_body = true;
  std::int32_t index = -1;
  MotionFrame frame = MotionFrame::Global;
  std::array<CompiledDof, 3> trans;  // x y z
  std::array<CompiledDof, 3> rot;    // rx ry rz (all None: rotation free)
  bool rotation_prescribed = false;
  Mat3 axes = Mat3::Identity();  // columns: axes of the prescription frame (Global / BodyInitial)
  double until = std::numeric_limits<double>::infinity();  // s, end of the prescription
};

struct CompiledThreePoint {
  std::string name;
  SourceLoc loc;
  std::int32_t body = -1;
  std::array<Vec3, 3> p0;  // initial world positions of the three points
  std::array<std::array<CompiledDof, 3>, 3> dof;
};

struct CompiledLoad {
  std::string name;
  PointHandle point;
  bool moment = false;
  bool body_frame = false;
  std::array<CompiledDof, 3> component;
};

struct CompiledChannel {
  std::string name;
  std::string unit;
  ChannelKind kind = ChannelKind::Position;
  PointHandle point;
  std::int32_t body = -1, ref_body = -1;  // -1: ground/global
  std::int32_t frame_body = -1;           // axes: -1 global
  int component = 0;                      // 0 1 2 x y z, 3 magnitude
  int element_family = -1, element_index = -1, element_quantity = 0;
  int energy_kind = 0;
  int motion_index = -1;
  std::vector<std::int32_t>
      motion_set;               // Reaction: every motion of that name (a node-set motion), summed
  std::int32_t sub_index = -1;  // Solid: element index in the block (-1: block totals)
  bool reaction_moment = false;
  PointHandle ref_point;  // RelativeDisplacement: the other point; Section*: reduction point
  Vec3 ref_initial = Vec3::Zero();
  std::vector<std::int32_t> section_bodies;  // Section*: bodies cut free
  std::vector<std::int32_t> sum_elements;    // ElementSum: element indices (one family)
  double factor = 1.0;                       // scale * unit factor
  Vec3 initial = Vec3::Zero();               // displacement reference / initial orientation data
  Quat q_ref0 = Quat::Identity();            // relative angle: initial relative orientation
};

struct TimeStepInfo {
  double stable = 0;        // s, largest stable step of the model (before the safety factor)
  std::string controlling;  // "spring 'k1'", ...
  std::vector<std::pair<double, std::string>>
      limiting;  // the smallest element steps (s), ascending (per-end sums and solids)
  // assembled estimate: the elements with the largest shares (fraction) of the limiting mode
  std::vector<std::pair<double, std::string>> mode_shares;
  std::string mode;  // how the discrete elements' step was bounded, and by which mode
  // The part of the bound that follows the run (run/adaptive_step.hpp): omega_max^2 (1/s^2) and
  // the largest decay rate (1/s) of the elements with fixed coefficients, and the rate-dependent
  // ligaments, whose damping F_c dm/d(rate) grows with their static force F_c: per end (a body or
  // node: `end`, -1 for ground and held ones) the flexibility along the ligament (1/kg) and the
  // damping per newton of force (s/m).
  double lam = 0, mu_fixed = 0;
  struct RateLink {
    std::int32_t ligament = -1;
    std::array<std::int32_t, 2> end{-1, -1};
    std::array<double, 2> flex{0.0, 0.0};
    double damping_per_newton = 0;
  };
  std::vector<RateLink> rate_links;
  std::int32_t rate_ends = 0;  // distinct ends of rate_links
  double chosen = 0;           // s, the step used
  std::string reason;          // how it was chosen
};

struct Model {
  std::string title;
  std::string source_file;
  SimulationSpec sim;
  OutputSpec output;
  std::vector<LoadCurve> curves;
  BodyTable bodies;
  NodeTable nodes;
  SiteTable sites;
  SpringTable springs;
  PathTable paths;
  MuscleTable muscles;
  GeneralSpringTable general_springs;
  LigamentTable ligaments;
  BushingTable bushings;
  EllipsoidContactTable ellipsoid_contacts;
  SolidsTable solids;  // hexahedral blocks and contacts (model/solids_model.hpp)
  std::vector<CompiledMotion> motions;
  std::vector<CompiledThreePoint> three_point;
  std::vector<CompiledLoad> loads;
  std::vector<CompiledController> controllers;     // closed-loop muscle control (control_model.hpp)
  std::vector<CompiledFeedback> feedback_muscles;  // the muscles they drive
  std::vector<CompiledChannel> channels;
  std::vector<CompiledRangeCheck> range_checks;  // tissue outputs (model/tissue_model.hpp)
  std::vector<CompiledTissueChannel> tissue_channels;
  TimeStepInfo dt;
  double output_start = 0;
  std::vector<std::int32_t> body_motion;       // per body: index into motions, or -1
  std::vector<std::int32_t> body_three_point;  // per body: index into three_point, or -1
  std::vector<std::int32_t> node_motion;       // per node: index into motions, or -1

  [[nodiscard]] double totalMass() const;
};

}  // namespace necksim
