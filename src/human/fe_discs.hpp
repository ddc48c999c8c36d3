#pragma once
// Intervertebral discs of hexahedral solid elements (the paper's FE discs), the alternative to the
// lumped 6-DOF disc bushings of the head-neck model: `[head_neck] discs = "fe"`. For each motion
// segment C2-C3 ... C7-T1 a hexahedral disc (nucleus and fibre-reinforced annulus) is meshed
// between the facing endplates (data/human/head_neck/endplates.csv), its endplate nodes are tied
// to the two vertebrae (their mass and inertia join the bodies), and its materials come from
// data/human/head_neck/mechanics/disc_continuum_material.csv; the modelling choices (mesh
// resolution, nucleus area fraction, fibre sheets, interface penalty) are in
// data/human/head_neck/discs/fe_disc_model.csv. C0-C1 and C1-C2 have no disc and keep their
// joints. See docs/model/fe-discs.md.
//
// Per level `L` ("C4-C5") the builder adds: the solid `disc_<L>_annulus` and, with
// `nucleus_fluid = 1` (the default), the fluid cavity `disc_<L>_nucleus` bounded by the annulus's
// inner wall and the two endplates (nucleusCavityFaces; channel disc_<L>_nucleus_pressure, Pa);
// with `nucleus_fluid = 0` the solid `disc_<L>_nucleus` instead (with `bonded_interface = 1` the
// annulus shares the nucleus's interface nodes: one mesh of two materials, SolidSpec::nodes_of;
// else separate nodes, optionally a penalty contact of the nucleus's lateral surface against the
// annulus); node sets and ties of the endplate faces to the two vertebrae, and
// (with `channels`) the channels disc_<L>_annulus_energy (J; with cervical_annulus: of the
// oblique crescent `disc_<L>_annulus`, the load-bearing part), disc_<L>_nucleus_energy (J) and
// disc_<L>_von_mises_anterior / _posterior (Pa, annulus, mid-height outer ring; the posterior
// one in `disc_<L>_annulus_posterior` with cervical_annulus).
#include <string>
#include <vector>

#include "core/math.hpp"
#include "human/head_neck.hpp"
#include "model/spec.hpp"
#include "solids/materials/material.hpp"
#include "solids/mesh.hpp"

namespace necksim::human {

/// One endplate as in endplates.csv (global frame, m): centre, unit normal pointing out of the
/// vertebra into the disc, AP depth and lateral width (full lengths, m).
struct DiscPlate {
  Vec3 centre = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double ap_depth = 0.0;
  double lateral_width = 0.0;
};

/// Mesh resolution and partition of a disc (dimensionless counts and fractions).
struct DiscMeshOptions {
  int core = 4;  // elements per side of the nucleus's central square (even, >= 2); 4 core around
  int nucleus_rings = 1;  // element rings from the central square to the nucleus boundary
  int annulus_rings = 3;  // element rings of the annulus
  int layers = 4;         // elements through the height (>= 3)
  double nucleus_area_fraction = 0.45;  // nucleus / disc cross-section area, (0, 1)
  /// 1: the cross-section goes linearly from the lower plate's ellipse to the upper one's (a
  /// frustum); 0: both ends take the mean of the two ellipses (a cylinder); in between: blended.
  double section_interpolation = 1.0;
  /// m: a gap between the plates thinner than this along the axis gives a disc of this height,
  /// centred on the gap: each face moves (min_height - gap) / 2 into its vertebra, parallel to
  /// its plate (the vertebrae are rigid; the disc's deformable height is the anatomical one). 0:
  /// the gap itself.
  double min_height = 0.0;
};

/// The meshed disc. Node ids are 1-based per solid; node (p, k) of the 2D pattern p at layer k
/// (k = 0 on the lower endplate ... layers on the upper one).
struct DiscMesh {
  solids::HexMesh nucleus, annulus;
  std::vector<long> nucleus_lower, nucleus_upper;  // node ids on the lower / upper endplate
  std::vector<long> annulus_lower, annulus_upper;
  std::vector<long> nucleus_interface;  // nucleus boundary nodes off the endplates (contact slaves)
  std::vector<solids::MaterialAxes> annulus_axes;  // per annulus element: circumferential, axial
  std::vector<int> annulus_sector;  // per annulus element: angular sector 0 .. 4 core - 1
  long annulus_anterior_element = 0, annulus_posterior_element = 0;  // outer ring, mid-height
  // disc frame (global, unit): x anterior, y left, z along the spine (mean of the plate normals)
  Vec3 ex = Vec3::UnitX(), ey = Vec3::UnitY(), ez = Vec3::UnitZ();
  Vec3 lower_centre = Vec3::Zero(), upper_centre = Vec3::Zero();  // m, face centres (on the plates)
  double height = 0.0;  // m, (upper_centre - lower_centre) . ez
  double gap = 0.0;     // m, the same between the plates themselves (height unless min_height)
};

/// Meshes a disc between the superior plate of the lower vertebra (`lower`, normal up) and the
/// inferior plate of the upper one (`upper`, normal down). Axis ez = the mean of the two plate
/// normals; the disc is centred on the line along ez through the midpoint of the plate centres,
/// its faces lie in the two endplate planes. The cross-section is the ellipse of the plate's depth
/// (along ex) and width (along ey) at each end, interpolated linearly in between (an elliptical
/// frustum; with tilted plates a wedge). In the plane the pattern is an O-grid: a central square of
/// core x core elements, `nucleus_rings` rings to the nucleus boundary (the ellipse scaled by
/// sqrt(nucleus_area_fraction)), then `annulus_rings` rings to the outer boundary, 4 core
/// elements around. Throws InputError at `loc` for invalid options or a degenerate geometry.
DiscMesh meshDisc(const DiscPlate& lower, const DiscPlate& upper, const DiscMeshOptions& opt,
                  const SourceLoc& loc);

/// One angular sector of the annulus as a mesh of its own (node and element ids of the annulus
/// kept), its endplate node ids and one pair of material axes (the mean of its elements'): the
/// annulus split into 4 core solids, each with its own fibre axes, for engines that take one
/// pair of axes per solid. Adjacent sectors share no nodes: they are joined through the tied
/// endplates only (no circumferential continuity: no hoop stress across sectors).
struct DiscSector {
  solids::HexMesh mesh;
  std::vector<long> lower, upper;
  solids::MaterialAxes axes;                       // mean of its elements' axes
  std::vector<solids::MaterialAxes> element_axes;  // per element, as in DiscMesh::annulus_axes
};
std::vector<DiscSector> annulusSectors(const DiscMesh& d);

/// The annulus split into `groups` meshes by angular sector: element e goes to group
/// group_of_sector[annulus_sector[e]] (node and element ids of the annulus kept).
std::vector<DiscSector> annulusGroups(const DiscMesh& d, const std::vector<int>& group_of_sector,
                                      int groups);

/// Region of the cervical annulus (Mercer & Bogduk 1999, Spine 24:619: a crescent of oblique
/// fibres thick anteriorly, tapering laterally towards the uncinate processes, deficient
/// posterolaterally, and posteriorly only a thin layer of paramedian vertical fibres) of the
/// angular sector `sector` of `sectors` (sector i spans [i, i + 1) x 360 / sectors deg from
/// anterior): by the angle of its centre from anterior, folded to [0, 180] deg: 1 (posterior,
/// vertical fibres) from `vertical_from_deg`, 2 (posterolateral, no fibres) from
/// `deficient_from_deg` up to that, else 0 (oblique fibres).
int cervicalAnnulusRegion(int sector, int sectors, double vertical_from_deg,
                          double deficient_from_deg);

/// Node ids that bond the annulus to the nucleus (one mesh, two materials): per annulus node (in
/// the order of `d.annulus.node_ids`, ids 1..n) the nucleus's id where the two meshes have a node
/// at the same place (the interface), else a new id after the nucleus's largest.
std::vector<long> bondedAnnulusIds(const DiscMesh& d);

/// The boundary of the nucleus as faces over annulus node ids, counter-clockwise seen from the
/// annulus (outward from the nucleus): the annulus's inner wall (its skin faces on the nucleus
/// boundary, reversed) and the two endplate caps (the inner ring of annulus nodes on each plate,
/// one polygon each). A closed surface: the fluid nucleus's cavity (nucleus_fluid = 1).
std::vector<std::vector<long>> nucleusCavityFaces(const DiscMesh& d);

/// Small-strain shear and bulk moduli (Pa) of the LS-DYNA Hill foam
/// W = sum_j C_j/b_j (l1^b_j + l2^b_j + l3^b_j - 3 + (J^(-n b_j) - 1)/n):
/// mu = 1/2 sum C_j b_j, K = (1/3 + n) sum C_j b_j. C: Pa; b, n: dimensionless.
void hillFoamSmallStrainModuli(const std::vector<double>& C, const std::vector<double>& b, double n,
                               double& mu, double& K);

/// Holzapfel-Gasser-Ogden fibre constants (k1 in Pa, k2 dimensionless) whose uniaxial nominal
/// fibre stress P(e) = (1 + e) 2 k1 (I4 - 1) exp(k2 (I4 - 1)^2), I4 = (1 + e)^2, passes through
/// two points of a toe-then-linear fibre curve: P(2 e_toe) = E_lin e_toe (the linear region's line
/// at twice its x-intercept) and P(e_peak) = s_peak. Throws InputError at `loc` when no k2 >= 0
/// fits (the curve is less convex than the quadratic fibre) or an input is not positive.
void fitHgoFibre(double e_toe, double E_lin, double e_peak, double s_peak, const SourceLoc& loc,
                 double& k1, double& k2);

/// Adds the solids, node sets, ties, contacts and channels of the FE discs of `levels` (e.g.
/// "C4-C5") to `spec`, whose vertebral bodies already exist (global positions of the seated
/// posture).
void buildFeDiscs(const HeadNeckOptions& opt, const std::vector<std::string>& levels, Spec& spec);

}  // namespace necksim::human
