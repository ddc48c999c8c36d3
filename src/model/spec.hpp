#pragma once
// The Spec: an editable description of a model, filled by the scenario reader or by builders
// (human/), before anything is checked. Every entity remembers where it came from, so that
// compile() can point errors at the input (MuJoCo mjSpec idea). Units are SI throughout.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/curve.hpp"
#include "core/error.hpp"
#include "core/math.hpp"
#include "core/units.hpp"
#include "model/solids_spec.hpp"
#include "model/tissue_spec.hpp"

namespace necksim {

struct SpecEntity {
  std::string name;
  SourceLoc loc;
};

/// A reference to a point by name: a site, a body (its centre of gravity), a node, or "ground".
struct PointRef {
  std::string name;
  SourceLoc loc;
};

struct CurveSpec : SpecEntity {
  LoadCurve curve;  // SI abscissa and ordinate
  units::Quantity quantity = units::Quantity::Dimensionless;
};

struct BodySpec : SpecEntity {
  double mass = 0;                       // kg
  Mat3 inertia = Mat3::Zero();           // kg m^2, about the CG, in body axes
  Vec3 position = Vec3::Zero();          // m, CG in the global frame
  Quat orientation = Quat::Identity();   // body axes -> global
  Vec3 velocity = Vec3::Zero();          // m/s, global
  Vec3 angular_velocity = Vec3::Zero();  // rad/s, global frame
  bool fixed = false;                    // welded to ground
  // surface for pictures (VTK, report): an OBJ file whose vertices, after `mesh_transform`
  // (rotation, then translation), are global positions in the initial configuration (m)
  std::string mesh_file;
  Mat3 mesh_rotation = Mat3::Identity();
  Vec3 mesh_translation = Vec3::Zero();
  // or an inline surface (builders: seat planes, contact ellipsoids), global positions at t0 (m)
  std::vector<Vec3> mesh_vertices;
  std::vector<std::array<int, 3>> mesh_triangles;
};

struct NodeSpec : SpecEntity {
  double mass = 0;               // kg (may be 0 when tied to a body or when elements add mass)
  Vec3 position = Vec3::Zero();  // m, global
  Vec3 velocity = Vec3::Zero();  // m/s, global
  std::string tied_body;         // non-empty: the node moves with this rigid body
  bool fixed = false;
};

struct SiteSpec : SpecEntity {
  std::string body;              // "ground" for a fixed world point
  Vec3 position = Vec3::Zero();  // m, in the body frame (origin at the body's CG)
};

/// Linear spring-damper between two points: f = k (L - L0) + c dL/dt, tension positive.
struct SpringSpec : SpecEntity {
  PointRef a, b;
  double stiffness = 0;               // N/m
  double damping = 0;                 // N s/m
  std::optional<double> rest_length;  // m; default: initial distance
  bool tension_only = false;          // a cable: no force when shorter than L0
};

/// A muscle's activation N_a(t): constant, a curve of time, the paper's eq 5 step, or driven by a
/// [[controller]] (closed loop, docs/forces/controller.md).
struct ActivationSpec {
  enum class Kind { Constant, Curve, Step, Feedback } kind = Kind::Constant;
  double level = 0.0;  // Constant
  std::string curve;   // Curve: name of a [[curve]] of N_a [-] vs time [s]
  // Step (eq 5), times in s; T_nc, T_a also the excitation/activation time constants of Feedback
  double A_init = 0, E_init = 0, T_ref = 0, T_nc = 0, T_a = 0;
  bool as_printed = false;  // Step: eq 5 exactly as printed instead of the dynamics' solution
  // Feedback: u = clamp(base + sum_d w_d demand_d + k_L max(0, stretch(t - length_delay) -
  // length_threshold), 0, 1) drives the dynamics (T_nc, T_a; T_d while deactivating)
  std::string controller;  // name of the [[controller]]
  SourceLoc controller_loc;
  double base = 0.0;                                    // [-] tone / co-contraction
  bool base_floor = false;                              // u = max(base, drive) instead of the sum
  std::vector<std::pair<std::string, double>> weights;  // controller direction -> weight [-]
  std::vector<SourceLoc> weight_locs;
  std::optional<double> T_d;  // s, deactivation time constant (default T_a)
  double length_gain = 0.0, length_threshold = 0.0, length_delay = 0.0;  // -, -, s
  SourceLoc loc;
};

/// The paper's Hill muscle (eqs 1-7) along a path of two or more points (origin, via points,
/// insertion). Parameters as in forces/laws/hill.hpp; L_ofib defaults to the initial path length.
struct MuscleSpec : SpecEntity {
  std::vector<PointRef> path;
  double F_max = 0, aL_opt = 1, C_sh = 0, v_max = 0, C_short = 0, C_leng = 0, C_mvl = 0, C_damp = 0;
  std::optional<double> L_ofib;
  bool force_velocity = true;
  bool passive = false;
  double passive_strain_at_fmax = 0, passive_shape = 0;
  ActivationSpec activation;
  std::string group;  // anatomical group (outputs, presets)
  std::string side;   // "L", "R", "M" or empty
  std::string role;   // "flexor", "extensor", "other"
};

/// The general nonlinear spring-dashpot of eq 8 between points (forces/laws/general_spring.hpp).
struct GeneralSpringSpec : SpecEntity {
  std::vector<PointRef> path;
  std::string f, g, f_unload;  // curve names: force vs deflection, rate factor vs rate, unloading
  double A = 1.0, B = 0.0, D = 0.0, C = 0.0, K_unload = 0.0;
  bool hysteresis = false;
  std::optional<double> rest_length;  // m, deflection measured from it; default initial length
};

/// Tension-only ligament with slack/pre-deflection, rate effect and failure
/// (forces/laws/ligament.hpp).
struct LigamentSpec : SpecEntity {
  std::vector<PointRef> path;
  std::string curve;   // force vs deflection
  double scale = 1.0;  // multiplies the force of the curve (e.g. for calibration, documented)
  std::optional<double> rest_length;
  double slack = 0.0, pre_deflection = 0.0;
  std::string rate;             // "none", "multiplier", "viscous"
  std::string rate_multiplier;  // curve of the multiplier vs deflection rate
  double damping = 0.0;
  bool failure = false;
  double failure_deflection = 0.0, failure_softening = 0.0;
  std::string type;   // anatomical type for outputs (ALL, PLL, ...)
  std::string level;  // motion segment for outputs ("C5-C6"; builders; empty for user ligaments)
};

/// One degree of freedom of a 6-DOF bushing: linear stiffness or a curve, damping, and whether
/// it acts in both directions, only in compression (negative deflection) or only in tension.
struct BushingDofSpec {
  bool active = false;
  double stiffness = 0.0;  // N/m or N m/rad (used when no curve)
  std::string curve;       // force [N] vs deflection [m] or moment [N m] vs rotation [rad]
  double scale = 1.0;      // multiplies the curve's force
  double damping = 0.0;    // N s/m or N m s/rad
  // N/m or N m/rad; > 0: the damping grows with sqrt(tangent stiffness / this) above it
  // (forces/laws/bushing_damping.hpp); 0: constant damping
  double damping_reference_stiffness = 0.0;
  int sign_mode = 0;  // 0 both, -1 compression only (deflection < 0), +1 tension only
  SourceLoc loc;
};

/// 6-DOF bushing between two bodies at a joint frame (global position and axes at t0). The
/// translation is measured in the joint frame attached to body_a; the rotation is the rotation
/// vector of body_b's joint frame relative to body_a's.
struct BushingSpec : SpecEntity {
  std::string body_a, body_b;
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
  std::array<BushingDofSpec, 6> dof;  // x y z rx ry rz
  std::optional<double> until;  // s: the bushing is removed from then on (a settling constraint)
};

/// Contact of an ellipsoid fixed to one body with a finite or infinite plane fixed to another body
/// or the ground (the multibody contact of MADYMO-type occupant models): the penalty law of
/// contact/penalty.hpp acts at the ellipsoid's deepest point. Geometry is global at t0 (m).
struct EllipsoidContactSpec : SpecEntity {
  std::string ellipsoid_body;  // the slave side
  Vec3 centre = Vec3::Zero();
  Quat orientation = Quat::Identity();  // ellipsoid axes -> global
  Vec3 semi_axes = Vec3::Ones();        // m, along the ellipsoid axes
  std::string plane_body = "ground";    // the master side
  Vec3 plane_point = Vec3::Zero();
  Vec3 plane_normal = Vec3::UnitZ();  // unit, pointing to the side the ellipsoid stays on
  bool bounded = false;               // finite plane: the contact point must lie in the extent
  Vec3 plane_u = Vec3::UnitX();       // in-plane axis of the extent (unit, normal to plane_normal)
  std::array<double, 4> extent{};  // u_min u_max w_min w_max (m, from plane_point; w = normal x u)
  std::string curve;               // force [N] vs penetration [m]; empty: linear `stiffness`
  double stiffness = 0.0;          // N/m
  double damping_ratio = 0.0;      // of critical for the two bodies' reduced mass
  std::string friction = "none";   // "none", "spring" (elastic-plastic), "tanh"
  double mu_static = 0.0, mu_dynamic = 0.0, decay = 0.0;  // -, -, s/m
  double tangential_stiffness = 0.0;  // N/m (spring law; 0: the normal tangent stiffness)
  double tanh_velocity = 1e-3;        // m/s
};

/// One controlled axis of a [[controller]]: the component of the sensed rotation vector (or
/// displacement) along `axis`, with a name for each direction of its demand.
struct ControllerAxisSpec {
  std::string name;
  Vec3 axis = Vec3::UnitY();       // global axes, or the reference body's axes (need not be unit)
  std::string positive, negative;  // direction names (default "<name>_pos", "<name>_neg")
  SourceLoc loc;
};

/// A closed-loop muscle controller (docs/forces/controller.md): the posture at reference_time is
/// held by a PID law on the sensed deviation, delayed by `delay`.
struct ControllerSpec : SpecEntity {
  bool position_sensor = false;      // false: orientation of `body`; true: position of `point`
  std::string body;                  // orientation sensor: the sensed body
  std::string point;                 // position sensor: a site, body or node
  std::string reference = "global";  // "global" or the body whose axes the deviation is taken in
  std::optional<double> reference_time;  // s; default max(0, start_time)
  std::vector<ControllerAxisSpec> axes;  // 1 to 3
  double KP = 0, KI = 0, KD = 0;         // 1/rad, 1/(rad s), s/rad (position: per m)
  double delay = 0;                      // s, neural delay of the sensed signal
  double sample_interval = 1e-4;         // s, sampling of the delay line
  double derivative_filter = 0;          // s, time constant of a low pass on the error rate
  SourceLoc body_loc, reference_loc, reference_time_loc, delay_loc;
};

enum class MotionKind { None, Fixed, Displacement, Velocity, Acceleration };

/// One prescribed degree of freedom: a curve of displacement (m or rad), velocity or acceleration.
struct DofMotion {
  MotionKind kind = MotionKind::None;
  std::string curve;   // curve name (unused for Fixed)
  double scale = 1.0;  // multiplies the curve
  SourceLoc loc;
  bool explicit_free = false;  // written "free": stays free even with others = "fixed"
};

enum class MotionFrame { Global, BodyInitial, Body };

/// Prescribed motion of a body or node: DOFs x y z (translation of the CG / node) and rx ry rz
/// (rotation). Unspecified DOFs are free, or fixed when `others_fixed` (a translation written
/// "free" stays free). Rotations are all or
/// nothing: if any rotational DOF is prescribed, the other two are held (zero rate).
struct MotionSpec : SpecEntity {
  std::string target;
  MotionFrame frame = MotionFrame::Global;
  bool others_fixed = false;
  std::optional<double> until;  // s: the prescription ends here and the target is free from then on
  std::array<DofMotion, 6> dof;  // x y z rx ry rz
};

/// The paper's torso drive: translations of three points of one rigid body (e.g. T1, T6 and the
/// sternum) prescribed in the global frame; the body follows the best rigid fit of the three.
struct ThreePointMotionSpec : SpecEntity {
  std::string body;
  std::array<std::string, 3> sites;
  std::array<std::array<DofMotion, 3>, 3> point_dof;  // [point][x y z]; None = zero displacement
};

/// External force or moment applied to a point or body, from curves per component.
struct LoadSpec : SpecEntity {
  std::string target;                       // site / body / node
  bool moment = false;                      // a moment acts on the body of the target
  MotionFrame frame = MotionFrame::Global;  // Global or Body (moving axes)
  std::array<DofMotion, 3> component;       // kind ignored; curve + scale per axis
  std::string distribution =
      "mass";  // target a node set: "mass" (total split by nodal mass), "equal", "each"
};

enum class ChannelKind {
  Position,
  Displacement,
  Velocity,
  Acceleration,  // of a point
  Angle,
  AngularVelocity,
  AngularAcceleration,   // of a body
  RelativeAngle,         // body relative to another body
  Element,               // an element's output
  Energy,                // global energies
  Reaction,              // of a prescribed motion
  RelativeDisplacement,  // displacement of a point minus that of another
  SectionForce,
  SectionMoment,  // resultant on a set of bodies from the rest
  ElementSum,     // sum of one quantity over several elements
  Solid,          // a hexahedral solid: element stress or block totals
  Contact,        // a contact interface: force, penetration, energies
  FluidCavity,    // a fluid cavity: pressure, volume, energy
  Controller,     // a [[controller]]: measured, error, rate, integral, output, demand_<dir>
  Constant        // internal: fixed value (tests)
};

struct ChannelSpec : SpecEntity {
  ChannelKind kind = ChannelKind::Position;
  std::string point;                  // kinematics of a point
  std::string body;                   // angles
  std::string relative_to;            // RelativeAngle: reference body
  std::string frame;                  // "global" or a body name: axes the vector is expressed in
  std::string component;              // x y z magnitude (vectors); x y z for angles (Cardan XYZ)
  std::string element;                // Element; Solid / Contact / Controller: its name
  std::optional<long> element_id;     // Solid: element id (stress quantities)
  std::vector<std::string> elements;  // ElementSum
  std::vector<std::string> bodies;    // SectionForce / SectionMoment: the bodies cut free
  std::string quantity;  // Element: force length rate energy ...; Energy: kinetic internal ...
  double scale = 1.0;
  std::string unit;          // output unit; default SI (angles: deg)
  double unit_factor = 1.0;  // SI value * unit_factor = written value
};

struct SimulationSpec {
  SourceLoc loc;
  double start_time = 0.0;             // s; negative for a settling phase before the event
  double end_time = 0.0;               // s
  std::optional<double> dt;            // s; default: stable step * safety
  double dt_safety = 0.9;              // fraction of the stable step
  double output_interval = 1e-3;       // s
  std::optional<double> output_start;  // s; default: 0 if start_time < 0 else start_time
  Vec3 gravity = Vec3::Zero();         // m/s^2
  double energy_error_limit = 0.05;    // stop when |energy error| / energy scale exceeds this
  // stop when dynamic mass scaling has added more than this fraction of the model's mass
  // (LS-DYNA *CONTROL_TERMINATION ENDMAS, there in percent)
  double max_added_mass_fraction = 0.05;
  double settle_damping = 0.0;  // 1/s: mass-proportional damping applied before t = 0 (settling)
  double damping = 0.0;         // 1/s: mass-proportional damping at all times (quasi-static tests)
  bool settle_kinetic =
      false;  // kinetic damping before t = 0: velocities zeroed at each kinetic-energy peak
  double settle_end =
      0.0;  // s: settling (damping) ends here (<= 0; e.g. before a slope-sled release)
  // s: muscle activations rise linearly from 0 at start_time to their value at start_time + this
  // (within the settling), so the muscles load the model gradually (0: in full from the start)
  double settle_activation_ramp = 0.0;
  // The settling ends early, once converged (dynamic relaxation convergence, LS-DYNA
  // *CONTROL_DYNAMIC_RELAXATION DRTOL): when the kinetic energy has stayed below this fraction of
  // its largest value in the settling for settle_window seconds and nothing changes with time
  // until settle_end, the free bodies and nodes are stopped and the clock jumps to settle_end
  // (run/settling.hpp). 0: settle until settle_end.
  double settle_tolerance = 0.0;
  double settle_window = 0.02;  // s
  // threads for the solid blocks inside each step (the calling one included); results are the
  // same for any number (forces/solid_blocks.hpp)
  unsigned threads = 1;
  /// The factor of every muscle's activation at time t (s): the settling ramp, else 1.
  [[nodiscard]] double activationRamp(double t) const {
    if (!(settle_activation_ramp > 0) || t >= start_time + settle_activation_ramp) return 1.0;
    return t <= start_time ? 0.0 : (t - start_time) / settle_activation_ramp;
  }
  SourceLoc dt_loc;
  SourceLoc output_interval_loc;  // of the key (its table's when not given)
};

/// What a run writes besides channels.csv and summary.json.
struct OutputSpec {
  std::vector<std::string> corridors;  // corridor index files (post/corridor.hpp) to rate against
  bool report = true;                  // report.html
  bool iso_mme = true;                 // ISO-MME data set
  bool opensim = true;                 // .mot / .sto
  bool vtk = true;                     // .vtu + .pvd series
  bool criteria = true;                // injury criteria in summary.json
  double animation_interval = 2e-3;    // s, frames of the animation (VTK, report)
  std::string test_name;               // ISO-MME test number; default: the scenario's file name
  SourceLoc loc;
  SourceLoc animation_interval_loc;  // of the key (the table's when not given)
};

struct Spec {
  std::string title;
  OutputSpec output;
  std::string source_file;  // scenario path
  SimulationSpec simulation;
  std::vector<CurveSpec> curves;
  std::vector<BodySpec> bodies;
  std::vector<NodeSpec> nodes;
  std::vector<SiteSpec> sites;
  std::vector<SpringSpec> springs;
  std::vector<MuscleSpec> muscles;
  std::vector<GeneralSpringSpec> general_springs;
  std::vector<LigamentSpec> ligaments;
  std::vector<BushingSpec> bushings;
  std::vector<EllipsoidContactSpec> ellipsoid_contacts;
  std::vector<MotionSpec> motions;
  std::vector<ThreePointMotionSpec> three_point_motions;
  std::vector<LoadSpec> loads;
  std::vector<ControllerSpec> controllers;
  std::vector<ChannelSpec> channels;
  // continuum part (model/solids_spec.hpp)
  std::vector<SolidSpec> solids;
  std::vector<NodeSetSpec> node_sets;
  std::vector<TieSpec> ties;
  std::vector<ContactSpec> contacts;
  std::vector<FluidCavitySpec> fluid_cavities;
  // tissue injury outputs (model/tissue_spec.hpp)
  std::vector<RangeCheckSpec> range_checks;
  std::vector<TissueChannelSpec> tissue_channels;
};

}  // namespace necksim
