// FE intervertebral disc mesh (src/human/fe_discs.hpp): volume against the analytic elliptical
// frustum, positive Jacobians, tied faces on the endplates, and the material mappings.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include <cmath>
#include <numbers>

#include "human/fe_discs.hpp"
#include "io/csv_table.hpp"
#include "solids/fluid_cavity.hpp"
#include "solids/hex8.hpp"
#include "support/approx.hpp"
#include "support/scenario.hpp"

using namespace necksim;
using human::DiscMesh;
using human::DiscMeshOptions;
using human::DiscPlate;

namespace {

struct MeshStats {
  double volume = 0;
  double min_jacobian_ratio = 1e9;
};

MeshStats stats(const solids::HexMesh& m) {
  MeshStats s;
  for (size_t e = 0; e < m.numElements(); ++e) {
    double X[8][3];
    m.elementCoords(e, X);
    solids::Hex8Reference ref;
    s.min_jacobian_ratio = std::min(s.min_jacobian_ratio, solids::hex8Precompute(X, ref));
    s.volume += ref.volume;
  }
  return s;
}

Vec3 node(const solids::HexMesh& m, long id) {
  const size_t i = static_cast<size_t>(id - 1);
  EXPECT_EQ(m.node_ids[i], id);
  return {m.coords[3 * i], m.coords[3 * i + 1], m.coords[3 * i + 2]};
}

// Analytic volume of an elliptical frustum with semi-axes (a0, b0) at the base and (a1, b1) at
// the top (linear in between), height h: pi h int_0^1 a(t) b(t) dt. A mesh whose boundary is
// the affine image of the regular n-gon inscribed in the ellipse has (n/2) sin(2 pi/n)/pi of it.
double frustum(double a0, double b0, double a1, double b1, double h) {
  const double da = a1 - a0, db = b1 - b0;
  return std::numbers::pi * h * (a0 * b0 + 0.5 * (a0 * db + b0 * da) + da * db / 3.0);
}
double polygonFactor(int n) {
  return 0.5 * n * std::sin(2 * std::numbers::pi / n) / std::numbers::pi;
}

DiscPlate plate(Vec3 c, Vec3 n, double depth, double width) {
  DiscPlate p;
  p.centre = c;
  p.normal = n.normalized();
  p.ap_depth = depth;
  p.lateral_width = width;
  return p;
}

void expectFrustumVolume(const DiscPlate& lo, const DiscPlate& up, double h) {
  DiscMeshOptions o;
  const DiscMesh d = human::meshDisc(lo, up, o, {});
  const MeshStats sn = stats(d.nucleus), sa = stats(d.annulus);
  const double V = frustum(0.5 * lo.ap_depth, 0.5 * lo.lateral_width, 0.5 * up.ap_depth,
                           0.5 * up.lateral_width, h) *
                   polygonFactor(4 * o.core);
  EXPECT_NEAR_REL(sn.volume + sa.volume, V, 1e-10, 0.0);
  // the nucleus is the boundary polygon scaled by sqrt(fraction): exactly that share of the volume
  EXPECT_NEAR_REL(sn.volume / (sn.volume + sa.volume), o.nucleus_area_fraction, 1e-10, 0.0);
  EXPECT_GT(sn.min_jacobian_ratio, 0.2);
  EXPECT_GT(sa.min_jacobian_ratio, 0.2);
}

TEST(FeDiscMesh, CervicalAnnulusRegionsFollowMercerAndBogduk) {
  // 16 sectors of 22.5 deg from anterior: centres 11.25, 33.75, ... deg; with vertical fibres from
  // 150 deg and no fibres from 112.5 deg: the two sectors astride the posterior midline are
  // vertical, the next two on each side have no fibres, the rest (anterior crescent and the
  // lateral walls up to 101.25 deg) are oblique; symmetric left/right
  const std::vector<int> expected = {0, 0, 0, 0, 0, 2, 2, 1, 1, 2, 2, 0, 0, 0, 0, 0};
  for (int i = 0; i < 16; ++i)
    EXPECT_EQ(human::cervicalAnnulusRegion(i, 16, 150.0, 112.5), expected[static_cast<size_t>(i)])
        << "sector " << i;
  // degenerate bounds: 180 / 180 puts every sector in the oblique crescent
  for (int i = 0; i < 16; ++i) EXPECT_EQ(human::cervicalAnnulusRegion(i, 16, 180.0, 180.0), 0);
}

TEST(FeDiscMesh, AnnulusGroupsPartitionTheAnnulusAndKeepEachElementsAxes) {
  const DiscPlate lo = plate({0, 0, 0}, {0, 0, 1}, 0.017, 0.030),
                  up = plate({0, 0, 0.005}, {0, 0, -1}, 0.021, 0.027);
  const DiscMesh d = human::meshDisc(lo, up, DiscMeshOptions{}, {});
  std::vector<int> region(16);
  for (int i = 0; i < 16; ++i)
    region[static_cast<size_t>(i)] = human::cervicalAnnulusRegion(i, 16, 150.0, 112.5);
  const auto groups = human::annulusGroups(d, region, 3);
  ASSERT_EQ(groups.size(), 3u);
  std::map<long, size_t> element_index;
  for (size_t e = 0; e < d.annulus.numElements(); ++e) element_index[d.annulus.element_ids[e]] = e;
  size_t ne = 0;
  for (size_t g = 0; g < 3; ++g) {
    const auto& m = groups[g].mesh;
    ne += m.numElements();
    ASSERT_EQ(groups[g].element_axes.size(), m.numElements());
    for (size_t e = 0; e < m.numElements(); ++e) {
      const size_t k = element_index.at(m.element_ids[e]);
      EXPECT_EQ(region[static_cast<size_t>(d.annulus_sector[k])], static_cast<int>(g));
      EXPECT_NEAR((groups[g].element_axes[e].axis1 - d.annulus_axes[k].axis1).norm(), 0.0, 0.0);
    }
  }
  EXPECT_EQ(ne, d.annulus.numElements());
  // 3 rings x 4 layers per sector: 10 oblique, 2 vertical and 4 fibre-free sectors
  EXPECT_EQ(groups[0].mesh.numElements(), 10u * 3 * 4);
  EXPECT_EQ(groups[1].mesh.numElements(), 2u * 3 * 4);
  EXPECT_EQ(groups[2].mesh.numElements(), 4u * 3 * 4);
}

TEST(FeDiscMesh, BondedAnnulusTakesTheNucleusIdsOnTheInterfaceOnly) {
  const DiscPlate lo = plate({0, 0, 0}, {0, 0, 1}, 0.017, 0.030),
                  up = plate({0, 0, 0.005}, {0, 0, -1}, 0.021, 0.027);
  const DiscMeshOptions o;
  const DiscMesh d = human::meshDisc(lo, up, o, {});
  const auto ids = human::bondedAnnulusIds(d);
  ASSERT_EQ(ids.size(), d.annulus.numNodes());
  const long n_nucleus = static_cast<long>(d.nucleus.numNodes());
  size_t shared = 0;
  std::set<long> seen;
  for (size_t n = 0; n < ids.size(); ++n) {
    EXPECT_TRUE(seen.insert(ids[n]).second) << "id " << ids[n] << " twice";
    if (ids[n] <= n_nucleus) {
      ++shared;
      // the shared node is the nucleus node at the same place
      const size_t m = static_cast<size_t>(ids[n] - 1);
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(d.annulus.coords[3 * n + static_cast<size_t>(k)],
                  d.nucleus.coords[3 * m + static_cast<size_t>(k)]);
    }
  }
  // the interface: the nucleus boundary ring (4 core nodes around) on every node layer
  EXPECT_EQ(shared, static_cast<size_t>(4 * o.core * (o.layers + 1)));
  EXPECT_EQ(*seen.rbegin(), n_nucleus + static_cast<long>(ids.size() - shared));
}

}  // namespace

TEST(FeDiscMesh, CoaxialFrustumVolume) {
  const double h = 0.005;
  expectFrustumVolume(plate({0, 0, 0}, {0, 0, 1}, 0.017, 0.030),
                      plate({0, 0, h}, {0, 0, -1}, 0.021, 0.027), h);
}

TEST(FeDiscMesh, OffsetPlateCentresGiveAFrustumAboutTheirMidpoint) {
  // upper plate centre offset anteriorly and laterally: the disc is centred between the two
  const double h = 0.0045;
  const DiscPlate lo = plate({0, 0, 0}, {0, 0, 1}, 0.018, 0.033),
                  up = plate({0.002, -0.001, h}, {0, 0, -1}, 0.020, 0.030);
  expectFrustumVolume(lo, up, h);
  const DiscMesh d = human::meshDisc(lo, up, DiscMeshOptions{}, {});
  EXPECT_NEAR((d.lower_centre - Vec3(0.001, -0.0005, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((d.upper_centre - Vec3(0.001, -0.0005, h)).norm(), 0.0, 1e-15);
}

TEST(FeDiscMesh, TiltedEndplatesThroughTheCentresKeepTheVolume) {
  // wedge (lordotic) disc: plates tilted +-3 deg about the lateral axis through the centres; the
  // height added on one side is taken from the other, so the frustum volume is unchanged
  const double h = 0.005, t = 3.0 * std::numbers::pi / 180.0;
  const DiscPlate lo = plate({0, 0, 0}, {std::sin(t), 0, std::cos(t)}, 0.018, 0.031);
  const DiscPlate up = plate({0, 0, h}, {std::sin(t), 0, -std::cos(t)}, 0.020, 0.029);
  expectFrustumVolume(lo, up, h);
  const DiscMesh d = human::meshDisc(lo, up, DiscMeshOptions{}, {});
  // the disc axis is the mean of the plate normals: here exactly z
  EXPECT_NEAR((d.ez - Vec3::UnitZ()).norm(), 0.0, 1e-14);
  // the anterior edge is the taller one (plates open towards +x): wedge, not a prism
  double zmax_ant = -1, zmax_post = -1;
  for (long id : d.annulus_upper) {
    const Vec3 x = node(d.annulus, id);
    if (x(0) > 0.0099) zmax_ant = std::max(zmax_ant, x(2));
    if (x(0) < -0.0099) zmax_post = std::max(zmax_post, x(2));
  }
  EXPECT_NEAR(zmax_ant - zmax_post, 2 * 0.010 * std::tan(t), 1e-6);
}

TEST(FeDiscMesh, NucleusCavityIsClosedAndEnclosesTheNucleusVolume) {
  // the fluid nucleus's cavity (annulus inner wall + two caps): closed, outward, and enclosing
  // the hexahedral nucleus's volume (the same boundary; the wall quads are split around their
  // centres instead of being bilinear, a difference of second order in their warp)
  const double t = 3.0 * std::numbers::pi / 180.0;
  for (const double tilt : {0.0, t}) {
    const DiscPlate lo = plate({0, 0, 0}, {std::sin(tilt), 0, std::cos(tilt)}, 0.018, 0.031);
    const DiscPlate up = plate({0, 0, 0.005}, {std::sin(tilt), 0, -std::cos(tilt)}, 0.020, 0.029);
    DiscMeshOptions o;
    o.section_interpolation = 1.0;  // a frustum: warped wall quads
    const DiscMesh d = human::meshDisc(lo, up, o, {});
    const auto faces = human::nucleusCavityFaces(d);
    // 4 core x layers wall quads and the two caps of 4 core nodes
    ASSERT_EQ(faces.size(), static_cast<size_t>(4 * o.core * o.layers + 2));
    EXPECT_EQ(faces[faces.size() - 2].size(), static_cast<size_t>(4 * o.core));
    std::map<long, int> local;
    std::vector<Vec3> x;
    solids::CavitySurface surf;
    for (const auto& f : faces) {
      std::vector<int> face;
      for (long id : f) {
        auto [it, added] = local.emplace(id, static_cast<int>(x.size()));
        if (added) x.push_back(node(d.annulus, id));
        face.push_back(it->second);
      }
      surf.addFace(face);
    }
    EXPECT_FALSE(solids::checkClosedSurface(surf).has_value());
    // only annulus nodes on the nucleus boundary: 4 core around x (layers + 1)
    EXPECT_EQ(x.size(), static_cast<size_t>(4 * o.core * (o.layers + 1)));
    EXPECT_NEAR_REL(solids::cavityVolume(surf, x), stats(d.nucleus).volume, 1e-4, 0.0);
  }
}

TEST(FeDiscMesh, EveryLevelOfTheModelHasPositiveJacobiansAndFacesOnTheEndplates) {
  const io::CsvTable t =
      io::CsvTable::read(test::sourceDir() + "/data/human/head_neck/endplates.csv");
  auto get = [&](const std::string& v, const std::string& p) {
    for (size_t r = 0; r < t.rows(); ++r)
      if (t.text(r, "vertebra") == v && t.text(r, "plate") == p)
        return plate({t.number(r, "x_m"), t.number(r, "y_m"), t.number(r, "z_m")},
                     {t.number(r, "nx"), t.number(r, "ny"), t.number(r, "nz")},
                     t.number(r, "ap_depth_m"), t.number(r, "lateral_width_m"));
    ADD_FAILURE() << "no plate " << v << " " << p;
    return DiscPlate{};
  };
  const std::vector<std::pair<std::string, std::string>> levels = {
      {"C2", "C3"}, {"C3", "C4"}, {"C4", "C5"}, {"C5", "C6"}, {"C6", "C7"}, {"C7", "T1"}};
  for (const auto& [u, l] : levels) {
    SCOPED_TRACE(u + "-" + l);
    const DiscPlate lo = get(l, "superior"), up = get(u, "inferior");
    DiscMeshOptions o;
    o.section_interpolation =
        0.0;  // the model's choice (data/human/head_neck/discs/fe_disc_model.csv)
    const DiscMesh d = human::meshDisc(lo, up, o, {});
    const int n2d_nuc = (o.core + 1) * (o.core + 1) + 4 * o.core * o.nucleus_rings;
    const int n2d_ann = 4 * o.core * (o.annulus_rings + 1);
    EXPECT_EQ(d.nucleus.numElements(),
              static_cast<size_t>(o.layers * (o.core * o.core + 4 * o.core * o.nucleus_rings)));
    EXPECT_EQ(d.annulus.numElements(),
              static_cast<size_t>(o.layers * 4 * o.core * o.annulus_rings));
    EXPECT_EQ(d.nucleus_lower.size(), static_cast<size_t>(n2d_nuc));
    EXPECT_EQ(d.annulus_upper.size(), static_cast<size_t>(n2d_ann));
    EXPECT_EQ(d.annulus_axes.size(), d.annulus.numElements());
    EXPECT_GT(stats(d.nucleus).min_jacobian_ratio, 0.1);
    EXPECT_GT(stats(d.annulus).min_jacobian_ratio, 0.1);
    // tied faces: on the endplate planes; the outer ring on the plates' ellipses
    for (const auto* m : {&d.nucleus, &d.annulus}) {
      const auto& lower_ids = m == &d.nucleus ? d.nucleus_lower : d.annulus_lower;
      const auto& upper_ids = m == &d.nucleus ? d.nucleus_upper : d.annulus_upper;
      for (long id : lower_ids) EXPECT_NEAR((node(*m, id) - lo.centre).dot(lo.normal), 0.0, 1e-12);
      for (long id : upper_ids) EXPECT_NEAR((node(*m, id) - up.centre).dot(up.normal), 0.0, 1e-12);
    }
    // face centres: on the plates, within half the plates' offset across the axis of their
    // centroids
    EXPECT_NEAR((d.lower_centre - lo.centre).dot(lo.normal), 0.0, 1e-12);
    EXPECT_NEAR((d.upper_centre - up.centre).dot(up.normal), 0.0, 1e-12);
    const Vec3 off = up.centre - lo.centre - (up.centre - lo.centre).dot(d.ez) * d.ez;
    EXPECT_LT((d.lower_centre - lo.centre).norm(), 0.5 * off.norm() * 1.1 + 1e-9);
    double rmax = 0;
    for (long id : d.annulus_lower) {
      const Vec3 r = node(d.annulus, id) - d.lower_centre;
      const double u2 = r.dot(d.ex) / (0.25 * (lo.ap_depth + up.ap_depth)),
                   v2 = r.dot(d.ey) / (0.25 * (lo.lateral_width + up.lateral_width));
      rmax = std::max(rmax, std::hypot(u2, v2));
    }
    EXPECT_NEAR(rmax, 1.0, 1e-9);
    // interface nodes are on the nucleus boundary, off the endplates
    EXPECT_EQ(d.nucleus_interface.size(), static_cast<size_t>(4 * o.core * (o.layers - 1)));
    EXPECT_GT(d.height, 0.001);  // along the axis: 1.6 mm (C5-C6) to 4.7 mm (C2-C3) in this posture
    EXPECT_LT(d.height, 0.008);
    // annulus axes: axis 2 from the lower to the upper plate along the (sheared, flared) wall,
    // axis 1 around the disc
    for (size_t e = 0; e < d.annulus_axes.size(); ++e) {
      EXPECT_GT(d.annulus_axes[e].axis2.dot(d.ez),
                0.99);  // a cylinder (the wedge tilts the ends only)
      EXPECT_LT(std::abs(d.annulus_axes[e].axis1.dot(d.ez)), 0.2);
    }
    EXPECT_GT(d.annulus_axes[0].axis1.dot(d.ey),
              0.95);  // element 1: anterior, fibres around = lateral
  }
}

// min_height: a gap thinner than it gives a disc of that height centred on the gap, each face
// moved by half the difference into its vertebra along the axis and parallel to its plate; a
// thicker gap is left as it is.
TEST(FeDiscMesh, MinHeightInsetsTheFacesIntoTheVertebrae) {
  const double gap = 0.002, hmin = 0.0041, inset = 0.5 * (hmin - gap);
  const DiscPlate lo = plate({0, 0, 0}, {0, 0, 1}, 0.017, 0.030),
                  up = plate({0, 0, gap}, {0, 0, -1}, 0.017, 0.030);
  DiscMeshOptions o;
  o.min_height = hmin;
  const DiscMesh d = human::meshDisc(lo, up, o, {});
  EXPECT_NEAR(d.gap, gap, 1e-15);
  EXPECT_NEAR(d.height, hmin, 1e-15);
  EXPECT_NEAR((d.lower_centre - Vec3(0, 0, -inset)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((d.upper_centre - Vec3(0, 0, gap + inset)).norm(), 0.0, 1e-15);
  // the volume is that of the taller cylinder
  const double V = frustum(0.0085, 0.015, 0.0085, 0.015, hmin) * polygonFactor(4 * o.core);
  EXPECT_NEAR_REL(stats(d.nucleus).volume + stats(d.annulus).volume, V, 1e-10, 0.0);
  // tilted plates (a wedge): each face stays parallel to its plate, moved by `inset` along ez
  const double t = 4.0 * std::numbers::pi / 180.0;
  const DiscPlate tl = plate({0, 0, 0}, {std::sin(t), 0, std::cos(t)}, 0.018, 0.031),
                  tu = plate({0, 0, gap}, {std::sin(t), 0, -std::cos(t)}, 0.020, 0.029);
  const DiscMesh w = human::meshDisc(tl, tu, o, {});
  EXPECT_NEAR(w.height, hmin, 1e-15);
  for (long id : w.annulus_lower)
    EXPECT_NEAR((node(w.annulus, id) - tl.centre).dot(tl.normal), -inset * w.ez.dot(tl.normal),
                1e-12);
  for (long id : w.annulus_upper)
    EXPECT_NEAR((node(w.annulus, id) - tu.centre).dot(tu.normal), inset * w.ez.dot(tu.normal),
                1e-12);
  EXPECT_GT(stats(w.nucleus).min_jacobian_ratio, 0.2);
  EXPECT_GT(stats(w.annulus).min_jacobian_ratio, 0.2);
  // a gap above min_height: unchanged
  o.min_height = 0.001;
  const DiscMesh thick = human::meshDisc(lo, up, o, {});
  EXPECT_NEAR(thick.height, gap, 1e-15);
  EXPECT_NEAR(thick.lower_centre.z(), 0.0, 1e-15);
  o.min_height = -1e-3;
  EXPECT_THROW(human::meshDisc(lo, up, o, {}), InputError);
}

TEST(FeDiscMesh, RejectsBadOptions) {
  const DiscPlate lo = plate({0, 0, 0}, {0, 0, 1}, 0.017, 0.030),
                  up = plate({0, 0, 0.005}, {0, 0, -1}, 0.017, 0.030);
  DiscMeshOptions o;
  o.layers = 2;
  EXPECT_THROW(human::meshDisc(lo, up, o, {}), InputError);
  o = DiscMeshOptions{};
  o.core = 3;
  EXPECT_THROW(human::meshDisc(lo, up, o, {}), InputError);
  // upper plate below the lower one; both plates facing up
  EXPECT_THROW(human::meshDisc(plate({0, 0, 0.005}, {0, 0, 1}, 0.017, 0.030),
                               plate({0, 0, 0}, {0, 0, -1}, 0.017, 0.030), DiscMeshOptions{}, {}),
               InputError);
  EXPECT_THROW(
      human::meshDisc(lo, plate({0, 0, 0.005}, {0, 0, 1}, 0.017, 0.030), DiscMeshOptions{}, {}),
      InputError);
}

TEST(FeDiscMaterial, HillFoamSmallStrainModuliGiveTheFoamPoissonRatio) {
  // Hill foam: nu = n / (1 + 2 n) for any C_j, b_j (Storakers 1986); ground substance of VIVA+
  double mu = 0, K = 0;
  human::hillFoamSmallStrainModuli({115000, 2.101e6, -893000}, {4, -1, -2}, 2.0, mu, K);
  EXPECT_NEAR_REL(mu, 0.5 * (115000 * 4 - 2.101e6 + 893000 * 2), 1e-14, 0.0);
  const double nu = (3 * K - 2 * mu) / (2 * (3 * K + mu));
  EXPECT_NEAR(nu, 2.0 / 5.0, 1e-14);
  // one-term Ogden limit: b = 2, n -> 0 is neo-Hookean-like with mu = C b / 2
  human::hillFoamSmallStrainModuli({1000}, {2}, 0.0, mu, K);
  EXPECT_NEAR(mu, 1000, 1e-12);
  EXPECT_NEAR(K, 2000.0 / 3.0, 1e-9);
}

TEST(FeDiscMaterial, HgoFibreFitPassesThroughBothCurvePoints) {
  double k1 = 0, k2 = 0;
  const double e_t = 0.036, E = 68e6, e_p = 0.105, s_p = 4.79e6;
  human::fitHgoFibre(e_t, E, e_p, s_p, {}, k1, k2);
  auto P = [&](double e) {
    const double l = 1 + e, i4 = l * l - 1;
    return l * 2 * k1 * i4 * std::exp(k2 * i4 * i4);
  };
  EXPECT_NEAR_REL(P(e_p), s_p, 1e-9, 0.0);
  EXPECT_NEAR_REL(P(2 * e_t), E * e_t, 1e-9, 0.0);
  EXPECT_GT(k2, 0.0);
  // a curve less convex than the quadratic fibre has no k2 >= 0
  EXPECT_THROW(human::fitHgoFibre(0.01, 1e6, 0.105, 2e4, {}, k1, k2), InputError);
}

TEST(FeDiscMesh, AnnulusSectorsPartitionTheAnnulus) {
  const DiscPlate lo = plate({0, 0, 0}, {0, 0, 1}, 0.017, 0.030),
                  up = plate({0, 0, 0.005}, {0, 0, -1}, 0.021, 0.027);
  DiscMeshOptions o;
  o.section_interpolation = 0.0;  // a cylinder of the mean ellipse: axial walls
  const DiscMesh d = human::meshDisc(lo, up, o, {});
  const auto sectors = human::annulusSectors(d);
  ASSERT_EQ(sectors.size(), static_cast<size_t>(4 * o.core));
  size_t ne = 0, nl = 0;
  double V = 0;
  for (size_t i = 0; i < sectors.size(); ++i) {
    const auto& s = sectors[i];
    ne += s.mesh.numElements();
    nl += s.lower.size();
    V += stats(s.mesh).volume;
    EXPECT_EQ(s.lower.size(),
              static_cast<size_t>(2 * (o.annulus_rings + 1)));  // two radial lines of nodes
    // one pair of axes per sector: around the disc at the sector's mid-angle, and axial
    const double th = 2 * std::numbers::pi * (static_cast<double>(i) + 0.5) / (4 * o.core);
    const Vec3 tangent =
        Vec3(-0.5 * 0.019 * std::sin(th), 0.5 * 0.0285 * std::cos(th), 0).normalized();
    EXPECT_GT(s.axes.axis1.dot(tangent), 0.99) << i;
    EXPECT_GT(s.axes.axis2.dot(Vec3::UnitZ()), 0.99) << i;
  }
  EXPECT_EQ(ne, d.annulus.numElements());
  EXPECT_EQ(nl, 2 * d.annulus_lower.size());  // every radial line of nodes belongs to two sectors
  EXPECT_NEAR_REL(V, stats(d.annulus).volume, 1e-12, 0.0);
}
