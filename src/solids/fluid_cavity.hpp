#pragma once
// Fluid-filled cavity kernels: a closed surface of polygonal faces whose enclosed volume carries
// a uniform hydrostatic pressure (Abaqus *FLUID CAVITY with a hydraulic fluid; LS-DYNA
// *AIRBAG_LINEAR_FLUID). Used for a disc's nucleus pulposus: an incompressible-like fluid with no
// shear stiffness, so there is no solid element that can be sheared flat. Pure functions, SI.
//
// Discretisation: each face (n >= 3 nodes, ordered counter-clockwise seen from outside) is split
// into n triangles (a_i, a_i+1, c) around the mean c of its nodes (quads need not be planar; a
// planar convex polygon keeps its exact area and centroid). The volume is the sum of the signed
// tetrahedra (o, a, b, c) from a reference point o; for a closed surface it does not depend on
// o, and its gradient dV/dx_I (the node's outward area vector) is exact, so the pressure forces
// f_I = p dV/dx_I are conservative and their resultant vanishes on a closed surface.
//
// Fluid law (hydraulic fluid, Abaqus: rho = rho0 exp(p / K)): p = K ln(V0 / V), stored energy
// W(V) = K (V ln(V / V0) - V + V0) >= 0 with dW/dV = -p; for small volume changes
// p = K (V0 - V) / V0 (a linear fluid of bulk modulus K).
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace necksim::solids {

/// Faces of a cavity in compressed-row form over local node indices 0 .. n_nodes - 1: face f
/// has the nodes nodes[offsets[f]] .. nodes[offsets[f + 1] - 1].
struct CavitySurface {
  std::vector<int> offsets{0};
  std::vector<int> nodes;
  int n_nodes = 0;
  [[nodiscard]] std::size_t numFaces() const { return offsets.size() - 1; }
  void addFace(std::span<const int> face);
};

/// Enclosed volume (m^3, positive for outward-oriented faces) of the surface with node
/// positions x (n_nodes). With `gradient` (n_nodes, overwritten): dV/dx of every node (m^2).
double cavityVolume(const CavitySurface& s, std::span<const Vec3> x, std::span<Vec3> gradient = {});

/// Each node's share of the surface area (m^2; n_nodes): every face's area (the same
/// triangulation as cavityVolume) in equal parts to its nodes. The shares sum to the area.
std::vector<double> cavityNodeAreas(const CavitySurface& s, std::span<const Vec3> x);

/// What is wrong with a surface as the boundary of a cavity, or nullopt if it is closed and
/// consistently oriented: every edge is shared by exactly two faces that run it in opposite
/// directions. `a`, `b`: local indices of the first bad edge. Faces must have >= 3 distinct
/// nodes (checked too).
struct SurfaceDefect {
  enum class Kind { FaceTooSmall, RepeatedNode, OpenEdge, InconsistentOrientation, ManyFaces };
  Kind kind;
  int face = -1;       // the face where it was found
  int a = -1, b = -1;  // edge (or repeated node in a)
  /// What is wrong, naming nodes by `node_name(local index)`.
  [[nodiscard]] std::string describe(const std::function<std::string(int)>& node_name) const;
};
std::optional<SurfaceDefect> checkClosedSurface(const CavitySurface& s);

/// Hydraulic fluid pressure p = K ln(V0 / V) (Pa): K bulk modulus (Pa), V0 and V in m^3.
[[nodiscard]] double fluidPressure(double K, double V0, double V);
/// Stored energy K (V ln(V / V0) - V + V0) (J).
[[nodiscard]] double fluidEnergy(double K, double V0, double V);

/// Stable step of the cavity's pressure mode (s): the stiffness is rank one, (K / V) g g^T with g
/// = dV/dx, so its largest frequency is w^2 = (K / V) g^T M^-1 g exactly; `g_mobility_g` is that
/// quadratic form (m^4/kg: sum over free nodes of |g_I|^2 / m_I, plus for each rigid body carrying
/// nodes |sum g_I|^2 / M + T^T I^-1 T with T = sum r_I x g_I). Returns 2 / w (inf when w = 0).
[[nodiscard]] double fluidCavityStableStep(double K, double V, double g_mobility_g);

}  // namespace necksim::solids
