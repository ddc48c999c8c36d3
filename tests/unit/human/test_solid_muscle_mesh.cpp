// The prism mesh of the base model's solid muscles (src/human/solid_muscles.hpp): positive
// Jacobians, the specified cross-section, exact volume, end faces where they belong, and the
// parameter table read with its ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "human/solid_muscles.hpp"
#include "solids/hex8.hpp"
#include "support/approx.hpp"
#include "support/scenario.hpp"

using namespace necksim;

namespace {

// node coordinates of mesh node index i
Vec3 node(const solids::HexMesh& m, int i) {
  const auto k = static_cast<size_t>(i);
  return {m.coords[3 * k], m.coords[3 * k + 1], m.coords[3 * k + 2]};
}

// area of the planar quad a, b, c, d (m^2)
double quadArea(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return 0.5 * (c - a).cross(d - b).norm();
}

}  // namespace

TEST(SolidMusclePrism, PositiveJacobiansSectionAreaAndVolume) {
  // an oblique piece (like a sternocleidomastoid fascicle), three elements, and a second piece
  // along a coordinate axis (the degenerate-hint fallback: hint parallel to the axis)
  solids::HexMesh m;
  const Vec3 a(-0.145, 0.064, 0.630), b(-0.112, 0.053, 0.463);
  const double A = 124e-6;  // m^2 (124 mm^2)
  const auto f1 = human::appendPrism(m, a, b, A, 3, 1);
  const auto f2 = human::appendPrism(m, Vec3(0, 0, 0), Vec3(0, 0.05, 0), 8e-6, 1, 2);  // along y
  ASSERT_EQ(m.numElements(), 4u);
  ASSERT_EQ(m.numNodes(), 16u + 8u);
  EXPECT_EQ(m.node_ids.back(), 24);
  EXPECT_EQ(m.element_ids.back(), 4);
  EXPECT_EQ(m.part_ids.front(), 1);
  EXPECT_EQ(m.part_ids.back(), 2);
  EXPECT_NO_THROW(solids::validateHexMesh(m, {"test", 0, 0}));
  double vol1 = 0, vol2 = 0;
  for (size_t e = 0; e < m.numElements(); ++e) {
    double X[8][3];
    m.elementCoords(e, X);
    solids::Hex8Reference ref;
    const double quality = solids::hex8Precompute(X, ref);
    EXPECT_GT(quality, 0.99) << "element " << e << ": a straight prism has a constant Jacobian";
    (m.part_ids[e] == 1 ? vol1 : vol2) += ref.volume;
  }
  EXPECT_NEAR_REL(vol1, A * (b - a).norm(), 1e-12, 0.0);
  EXPECT_NEAR_REL(vol2, 8e-6 * 0.05, 1e-12, 0.0);
  // end faces: the section area as specified, centred on the end points, normal to the axis
  for (const auto& [face, centre, area, axis] :
       {std::tuple{f1.start, a, A, Vec3((b - a).normalized())},
        std::tuple{f1.end, b, A, Vec3((b - a).normalized())},
        std::tuple{f2.start, Vec3(0, 0, 0), 8e-6, Vec3(Vec3::UnitY())},
        std::tuple{f2.end, Vec3(0, 0.05, 0), 8e-6, Vec3(Vec3::UnitY())}}) {
    const Vec3 p0 = node(m, face[0]), p1 = node(m, face[1]), p2 = node(m, face[2]),
               p3 = node(m, face[3]);
    EXPECT_NEAR_REL(quadArea(p0, p1, p2, p3), area, 1e-12, 0.0);
    EXPECT_LT(((p0 + p1 + p2 + p3) / 4 - centre).norm(), 1e-12);
    for (const Vec3& p : {p0, p1, p2, p3}) EXPECT_LT(std::abs((p - centre).dot(axis)), 1e-12);
    // counter-clockwise about the axis (LS-DYNA order: n1..n4 seen from the far end)
    EXPECT_GT((p1 - p0).cross(p2 - p1).dot(axis), 0.0);
  }
}

TEST(SolidMusclePrism, RejectsDegenerateInput) {
  solids::HexMesh m;
  EXPECT_THROW(human::appendPrism(m, Vec3(0, 0, 0), Vec3(0, 0, 0), 1e-6, 1, 1), InputError);
  EXPECT_THROW(human::appendPrism(m, Vec3(0, 0, 0), Vec3(0, 0, 1), 0.0, 1, 1), InputError);
  EXPECT_THROW(human::appendPrism(m, Vec3(0, 0, 0), Vec3(0, 0, 1), 1e-6, 0, 1), InputError);
  EXPECT_EQ(m.numNodes(), 0u);
}

TEST(SolidMuscleParams, TableGivesTheVivaPlusLawAndPis) {
  const auto p = human::readSolidMuscleParams(test::sourceDir() +
                                              "/data/human/head_neck/solid_muscles/parameters.csv");
  // VIVA+ 305102 Ogden mu1 = 800 Pa, alpha1 = 8 -> G = mu1 alpha1 / 2; PR 0.49 -> K
  EXPECT_NEAR_REL(p.shear, 800.0 * 8.0 / 2.0, 1e-12, 0.0);
  EXPECT_NEAR_REL(p.bulk, 2.0 * p.shear * 1.49 / (3.0 * (1.0 - 2.0 * 0.49)), 1e-8, 0.0);
  EXPECT_NEAR_REL(p.specific_tension, 0.5e6, 1e-12, 0.0);
  EXPECT_GT(p.density, 1000.0);
  EXPECT_LT(p.density, 1100.0);
  EXPECT_GT(p.element_length, 0.0);
}

TEST(SolidMuscleParams, RejectsOutOfRangeAndMissingValues) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string good =
      "specific_tension,500000,Pa,x\ndensity,1060,kg/"
      "m^3,x\nbulk_modulus,1e5,Pa,x\nelement_length,0.04,m,x\nmass_scaling_dt,0,s,x\n";
  auto write = [&](const std::string& name, const std::string& rows) {
    const auto p = dir / name;
    std::ofstream(p) << "parameter,value,unit,source\n" << rows;
    return p;
  };
  EXPECT_NO_THROW(
      human::readSolidMuscleParams(write("necksim_sm_ok.csv", good + "shear_modulus,3200,Pa,x\n")));
  EXPECT_THROW(
      human::readSolidMuscleParams(write("necksim_sm_neg.csv", good + "shear_modulus,-1,Pa,x\n")),
      InputError);
  EXPECT_THROW(human::readSolidMuscleParams(write("necksim_sm_missing.csv", good)), InputError);
  EXPECT_THROW(
      human::readSolidMuscleParams(
          write("necksim_sm_form.csv", good + "shear_modulus,3200,Pa,x\nformulation,full,-,x\n")),
      InputError);
}
