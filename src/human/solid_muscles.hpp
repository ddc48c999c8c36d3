#pragma once
// The paper's "base model" neck muscles: passive solid elements instead of the 161 spring-dashpot
// Hill muscles (`[head_neck] muscle_model = "solid"`), for the base-vs-revised comparison of its
// first validation step (Figure 11). Each muscle group and side becomes one hexahedral solid:
// for every Hill muscle element of the group, one slender square prism per straight piece of
// its path (origin -> via points -> insertion) with the muscle's physiological cross-section
// (F_max / specific tension); the end faces of each piece are tied to the bodies that carry the
// path points. Material: the VIVA+ passive muscle law mapped to a neo-Hookean solid
// (data/human/head_neck/solid_muscles/). No activation. See docs/model/base-model.md.
#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "human/head_neck.hpp"
#include "model/spec.hpp"
#include "solids/mesh.hpp"

namespace necksim::human {

/// Adds the passive solid muscles to `spec` (bodies and landmark sites of the head-neck model
/// already present). `muscle_points`: per Hill muscle of data/human/head_neck/muscles.csv, its
/// path points (body name, global position), in the order of the table; `groups` and `sides`
/// alongside.
struct MusclePathPoints {
  std::string id, group, side;
  std::vector<std::pair<std::string, Vec3>> points;
};
void buildSolidMuscles(const HeadNeckOptions& opt, const std::vector<MusclePathPoints>& muscles,
                       Spec& spec);

/// Parameters of the solid muscles (data/human/head_neck/solid_muscles/parameters.csv; every
/// value carries its source there). SI units.
struct SolidMuscleParams {
  double specific_tension = 0.0;  // Pa: PCSA = F_max / specific_tension (VIVA+ PIS)
  double density = 0.0;           // kg/m^3
  double shear = 0.0;             // Pa, neo-Hookean mu
  double bulk = 0.0;              // Pa, kappa
  double element_length = 0.0;    // m: target hexahedron length along a piece (n = ceil(L / this))
  std::string formulation = "selective_reduced";  // Hex8 formulation: selective_reduced | one_point
  double mass_scaling_dt = 0.0;                   // s; 0: no mass scaling
};
SolidMuscleParams readSolidMuscleParams(const std::filesystem::path& csv);

/// The node indices (0-based, into HexMesh::node_ids) of the two end faces of a prism.
struct PrismFaces {
  std::array<int, 4> start{}, end{};
};

/// Appends to `mesh` a straight prism from `a` to `b` (m) with a square cross-section of area
/// `area` (m^2), split into `n_along` >= 1 hexahedra along a -> b (one across). The section's
/// first edge is `side_hint` (m, any length) projected normal to b - a (global y, then x, if
/// that degenerates). Node and element ids continue from the largest present; every new element
/// gets `part`. Nodes are in LS-DYNA order with a positive Jacobian (n1..n4 at the a-end,
/// counter-clockwise seen from b). Volume: exactly area x |b - a|.
PrismFaces appendPrism(solids::HexMesh& mesh, const Vec3& a, const Vec3& b, double area,
                       int n_along, long part, const Vec3& side_hint = Vec3::UnitY());

/// The name of the solid of a group and side ("muscle_<group with '_' for ' '>_<side>").
std::string solidMuscleName(const std::string& group, const std::string& side);

}  // namespace necksim::human
