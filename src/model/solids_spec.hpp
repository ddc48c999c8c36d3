#pragma once
// Spec entities of the continuum part of a scenario: hexahedral solids, node sets, ties of node
// sets to rigid bodies, penalty contacts and fluid cavities (read by io/scenario_solids.cpp,
// compiled by model/compile_solids.cpp). Units are SI throughout (meshes are converted when read).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/math.hpp"
#include "solids/hex8.hpp"
#include "solids/materials/material.hpp"
#include "solids/mesh.hpp"

namespace necksim {

/// One [[solid]]: a hexahedral mesh with one material and one element formulation. Its nodes
/// become engine nodes named "<solid>.<node id>" with the lumped mass of the elements.
struct SolidSpec {
  std::string name;
  SourceLoc loc;
  solids::HexMesh mesh;             // SI (m); node and element ids as given
  solids::MaterialParams material;  // finalized (validated) when read
  std::string material_kind;        // "elastic", ... (for messages and summaries)
  SourceLoc material_loc;
  solids::Hex8Params params;
  /// Material axes (fibre_annulus): one pair for the whole solid, or one per element (builders;
  /// the scenario file gives one pair); empty: global x, y.
  std::vector<solids::MaterialAxes> axes;
  std::optional<double> mass_scaling_dt;  // s: the time step the run should reach (see docs)
  /// Mass scaling also during the run (LS-DYNA DT2MS < 0 without MS1ST; OpenRadioss
  /// /DT/NODA/CST): an element whose step falls below the target as it deforms gets mass then.
  bool mass_scaling_dynamic = false;
  SourceLoc mass_scaling_loc;
  Vec3 velocity = Vec3::Zero();  // m/s, initial velocity of every node
  /// Shared nodes: the name of an earlier solid whose nodes this mesh's node ids refer to (same
  /// ids at the same coordinates). The two solids are then parts of one mesh, of different
  /// materials, joined node to node (LS-DYNA: two PIDs on one node set); empty: own nodes.
  std::string nodes_of;
  SourceLoc nodes_of_loc;
};

/// A named set of solid nodes: by ids (of one solid) and/or by geometric selectors on the
/// initial coordinates (all given selectors must hold).
struct NodeSetSpec {
  std::string name;
  SourceLoc loc;
  std::string solid;      // restrict to one solid; empty: every solid
  std::vector<long> ids;  // node ids (needs `solid`)
  bool has_ids = false;
  std::optional<std::array<Vec3, 2>> box;  // [min, max] corners, m
  struct Plane {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::UnitX();  // unit
  };
  std::vector<Plane> planes;  // |(x - point).normal| <= tolerance (x = 0 etc. are planes)
  double tolerance = 1e-6;    // m
  bool skin = false;          // only nodes on the boundary of their solid
};

/// [[tie]]: the nodes of a set move with a rigid body (their mass and inertia join the body).
struct TieSpec {
  std::string name;
  SourceLoc loc;
  std::string nodes;  // node set
  std::string body;
};

/// [[contact]]: penalty node-to-surface contact of a slave node set against a master.
struct ContactSpec {
  std::string name;
  SourceLoc loc;
  std::string slave;  // a node set, or a solid name (all its skin nodes)
  SourceLoc slave_loc;
  enum class Master { Solid, Surface, Plane, Ellipsoid } master = Master::Plane;
  SourceLoc master_loc;
  std::string master_solid;       // Solid: its skin faces are the segments
  std::string body = "ground";    // Surface / Plane / Ellipsoid: carrier (body frame = user frame)
  Vec3 point = Vec3::Zero();      // Plane: a point (body frame, m); Ellipsoid: centre
  Vec3 normal = Vec3::UnitZ();    // Plane: outward normal (body frame, unit)
  Vec3 semi_axes = Vec3::Ones();  // Ellipsoid: m
  Quat orientation = Quat::Identity();        // Ellipsoid axes in the body frame
  std::vector<Vec3> vertices;                 // Surface: body frame, m
  std::vector<std::array<int, 3>> triangles;  // Surface: 0-based vertex indices, outward CCW
  // normal stiffness: one of
  enum class Stiffness { Scale, Value, Curve } stiffness = Stiffness::Scale;
  double scale = 0.1;            // SOFT=0 scale factor s of k = s K A^2 / V
  double stiffness_value = 0.0;  // N/m
  std::string curve;             // force (N) vs penetration (m)
  SourceLoc stiffness_loc;
  double damping = 0.0;  // fraction of critical
  // friction
  double mu_static = 0.0, mu_dynamic = 0.0, decay = 0.0;  // -, -, s/m
  bool tanh_friction = false;
  double tangential_stiffness = 0.0;  // N/m (0: the normal stiffness)
  double tanh_velocity = 1e-3;        // m/s
  // search (segment masters)
  int search_interval = 100;            // steps
  std::optional<double> search_margin;  // m; default: a tenth of the mean segment size
  double release_depth = 0.5;
};

/// [[fluid_cavity]]: a closed surface of faces over engine nodes (solid nodes "<solid>.<id>" or
/// [[node]]s) enclosing a fluid of bulk modulus K at a uniform pressure p = K ln(V0 / V), V0 the
/// enclosed volume at t0 (solids/fluid_cavity.hpp). Its mass (density x V0) is lumped onto the
/// surface nodes in proportion to their area.
struct FluidCavitySpec {
  std::string name;
  SourceLoc loc;
  std::vector<std::vector<std::string>> faces;  // node names, counter-clockwise seen from outside
  std::vector<SourceLoc> face_locs;             // (faces) or empty
  double bulk_modulus = 0.0;                    // Pa
  double density = 0.0;                         // kg/m^3
};

}  // namespace necksim
