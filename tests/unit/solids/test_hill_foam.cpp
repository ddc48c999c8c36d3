// Hill foam (hill_foam, LS-DYNA *MAT_HILL_FOAM / MAT_177) and the foam matrix of fibre_annulus:
// uniaxial-stress closed form, S = 2 dW/dC by central differences (through P = F S = dW/dF),
// objectivity, small-strain moduli, the wave-modulus bound, the law through the hexahedron, foam
// matrix + fibres, and the input checks.
//
// Test inputs: the annulus constants of the VIVA+ 0.2 neck model (LS-DYNA *MAT_HILL_FOAM in
// jobindjohn/vivaplus_v0.2, model/common/vivaplus-20-Neck.k): C = (0.115, 2.101, -0.893) MPa,
// b = (4, -1, -2), n = 2. They are used here as numbers that exercise mixed signs and negative
// exponents, not as shipped tissue data.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include "solids/hex8.hpp"
#include "support/approx.hpp"
#include "unit/solids/hex_test_util.hpp"

namespace necksim::solids {
namespace {

const std::vector<double> kC = {0.115e6, 2.101e6, -0.893e6};  // Pa
const std::vector<double> kB = {4.0, -1.0, -2.0};
constexpr double kN = 2.0;
const SourceLoc kLoc{"<test>", 0, 0};

MaterialParams foam(const std::vector<double>& C = kC, const std::vector<double>& b = kB,
                    double n = kN) {
  MaterialParams p;
  p.kind = MaterialKind::HillFoam;
  setMaterialParameter(p, "density", 1100.0, kLoc, "foam");
  setMaterialParameter(p, "foam_n", n, kLoc, "foam");
  setFoamSeries(p, C, b, kLoc, "foam");
  finalizeMaterial(p, kLoc, "foam");
  return p;
}

// Closed forms, independent of the tensor code.
double lateralStretch(double l) {
  return std::pow(l, -kN / (1.0 + 2.0 * kN));
}
double nominalStress(double l) {  // P_11 = sum C_j (l^b_j - lt^b_j) / l
  const double lt = lateralStretch(l);
  double P = 0.0;
  for (size_t j = 0; j < kC.size(); ++j)
    P += kC[j] * (std::pow(l, kB[j]) - std::pow(lt, kB[j])) / l;
  return P;
}
double energy(const Vec3& l) {
  const double J = l[0] * l[1] * l[2];
  double W = 0.0;
  for (size_t j = 0; j < kC.size(); ++j) {
    const double b = kB[j];
    W += kC[j] / b *
         (std::pow(l[0], b) + std::pow(l[1], b) + std::pow(l[2], b) - 3.0 +
          (std::pow(J, -kN * b) - 1.0) / kN);
  }
  return W;
}

StressPoint eval(const MaterialParams& p, const Mat3& F, const MaterialAxes* axes = nullptr) {
  StressPoint sp;
  evaluateMaterial(p, F, axes, 0.0, nullptr, sp);
  return sp;
}

const double kStretches[] = {0.7, 0.9, 1.1, 1.5};

TEST(HillFoam, UniaxialStressClosedForm) {
  const MaterialParams p = foam();
  for (double l : kStretches) {
    const double lt = lateralStretch(l);
    const Mat3 F = Vec3(l, lt, lt).asDiagonal();
    const StressPoint sp = eval(p, F);
    const double P11 = F(0, 0) * sp.S(0, 0), P = nominalStress(l);
    EXPECT_NEAR_REL(P11, P, 1e-10, 0.0) << "stretch " << l;
    EXPECT_LE(std::abs(sp.S(1, 1)), 1e-9 * std::abs(sp.S(0, 0))) << "stretch " << l;
    EXPECT_LE(std::abs(sp.S(2, 2)), 1e-9 * std::abs(sp.S(0, 0))) << "stretch " << l;
    EXPECT_LE((sp.S - Mat3(sp.S.diagonal().asDiagonal())).norm(), 1e-12 * std::abs(sp.S(0, 0)));
    EXPECT_NEAR_REL(sp.W, energy(Vec3(l, lt, lt)), 1e-10, 0.0) << "stretch " << l;
    std::printf(
        "hill_foam uniaxial: stretch %.2f, lateral %.6f, P11 %.9g Pa (closed form %.9g Pa, rel. "
        "error %.1e), S22/S11 %.2e\n",
        l, lt, P11, P, std::abs(P11 / P - 1.0), sp.S(1, 1) / sp.S(0, 0));
  }
  // Tension pulls, compression pushes, and the axial stress is not trivially zero.
  EXPECT_GT(nominalStress(1.1), 1e4);
  EXPECT_LT(nominalStress(0.9), -1e4);
}

// P = dW/dF by central differences (equivalent to S = 2 dW/dC, the law's S enters through F S).
void checkDerivative(const MaterialParams& p, const Mat3& F) {
  const StressPoint sp = eval(p, F);
  const Mat3 P = F * sp.S;
  const double h = 1e-6;
  Mat3 Pfd;
  for (int i = 0; i < 3; ++i)
    for (int J = 0; J < 3; ++J) {
      Mat3 Fp = F, Fm = F;
      Fp(i, J) += h;
      Fm(i, J) -= h;
      Pfd(i, J) = (eval(p, Fp).W - eval(p, Fm).W) / (2.0 * h);
    }
  EXPECT_LT((P - Pfd).norm(), 1e-7 * P.norm()) << "P\n" << P << "\nfd\n" << Pfd;
  EXPECT_LT((sp.S - sp.S.transpose()).norm(), 1e-14 * sp.S.norm());
  std::printf("hill_foam dW/dF: |P - P_fd| / |P| = %.2e\n", (P - Pfd).norm() / P.norm());
}

Mat3 rotation(const Vec3& axis, double angle) {
  return axisAngle(axis.normalized(), angle).toRotationMatrix();
}

TEST(HillFoam, StressIsTheDerivativeOfTheEnergy) {
  const MaterialParams p = foam();
  const Mat3 F = (Mat3() << 1.12, 0.21, -0.08, 0.05, 0.86, 0.17, -0.11, 0.09, 1.27).finished();
  {
    SCOPED_TRACE("general F");
    Eigen::SelfAdjointEigenSolver<Mat3> es(F.transpose() * F);
    ASSERT_GT(es.eigenvalues()[1] - es.eigenvalues()[0], 0.05);
    ASSERT_GT(es.eigenvalues()[2] - es.eigenvalues()[1], 0.05);
    checkDerivative(p, F);
  }
  {
    SCOPED_TRACE("two equal stretches");
    const Mat3 R = rotation(Vec3(0.3, -0.5, 0.8), 0.9), Q = rotation(Vec3(1, 2, -1), -0.4);
    checkDerivative(p, Q * Vec3(0.82, 1.13, 1.13).asDiagonal() * R.transpose());
  }
  {
    SCOPED_TRACE("equal stretches, compressed");
    const Mat3 R = rotation(Vec3(-0.2, 0.7, 0.1), 1.3);
    checkDerivative(p, Vec3(0.93, 0.93, 0.75).asDiagonal() * R.transpose());
  }
  // Rest: no stress, no energy.
  const StressPoint rest = eval(p, Mat3::Identity());
  EXPECT_LT(rest.S.norm(), 1e-9);
  EXPECT_LT(std::abs(rest.W), 1e-9);
}

TEST(HillFoam, ObjectiveUnderRotations) {
  const MaterialParams p = foam();
  const Mat3 F = (Mat3() << 0.91, 0.14, 0.03, -0.07, 1.18, 0.12, 0.02, -0.15, 0.95).finished();
  const StressPoint a = eval(p, F);
  for (const Mat3& Q : {rotation(Vec3(1, 0, 0), 2.1), rotation(Vec3(0.4, -1, 0.3), -0.8),
                        rotation(Vec3(1, 1, 1), 3.0)}) {
    const StressPoint b = eval(p, Q * F);
    EXPECT_LT((b.S - a.S).norm(), 1e-11 * a.S.norm());
    EXPECT_NEAR_REL(b.W, a.W, 1e-11, 0.0);
    EXPECT_NEAR_REL(b.wave_modulus, a.wave_modulus, 1e-10, 0.0);
  }
}

TEST(HillFoam, SmallStrainModuliFromFinalizeMaterial) {
  const MaterialParams p = foam();
  double cb = 0.0;
  for (size_t j = 0; j < kC.size(); ++j) cb += kC[j] * kB[j];
  ASSERT_NEAR_REL(cb, 0.145e6, 1e-12, 0.0);
  const double mu0 = 0.5 * cb, K0 = (1.0 / 3.0 + kN) * cb;
  EXPECT_NEAR_REL(p.mu0, mu0, 1e-14, 0.0);
  EXPECT_NEAR_REL(p.lambda0 + 2.0 / 3.0 * p.mu0, K0, 1e-14, 0.0);
  EXPECT_NEAR_REL(p.lambda0 / (2.0 * (p.lambda0 + p.mu0)), kN / (1.0 + 2.0 * kN), 1e-14, 0.0);
  EXPECT_NEAR_REL(p.youngs0, 9.0 * K0 * mu0 / (3.0 * K0 + mu0), 1e-14, 0.0);
  EXPECT_NEAR_REL(p.wave_modulus0, K0 + 4.0 / 3.0 * mu0, 1e-14, 0.0);
  EXPECT_NEAR_REL(p.bulk_wave_ratio, 3.0 * K0 / (K0 + 4.0 / 3.0 * mu0), 1e-14, 0.0);
  EXPECT_EQ(p.fibre_wave_modulus0, 0.0);
  // The law at F = I + eps agrees with linear elasticity of these moduli.
  const Mat3 H = (Mat3() << 1.0, 0.4, -0.3, 0.2, -0.6, 0.5, 0.1, 0.3, 0.8).finished();
  const double e = 1e-6;
  const Mat3 eps = 0.5 * e * (H + H.transpose());
  const Mat3 lin = p.lambda0 * eps.trace() * Mat3::Identity() + 2.0 * p.mu0 * eps;
  const StressPoint sp = eval(p, Mat3::Identity() + e * H);
  EXPECT_LT((sp.S - lin).norm(), 1e-5 * lin.norm());
  // ... and the wave modulus at rest is exactly lambda0 + 2 mu0.
  EXPECT_NEAR_REL(eval(p, Mat3::Identity()).wave_modulus, p.wave_modulus0, 1e-12, 0.0);
  std::printf(
      "hill_foam small strain: mu0 %.6g Pa, K0 %.6g Pa, nu0 %.6f, |S - S_lin|/|S_lin| %.2e\n",
      p.mu0, p.lambda0 + 2.0 / 3.0 * p.mu0, p.lambda0 / (2.0 * (p.lambda0 + p.mu0)),
      (sp.S - lin).norm() / lin.norm());
}

// The wave modulus bounds rho0 c^2 of every wave: the largest eigenvalue of the acoustic tensor
// A_iJkL N_J N_L (A = dP/dF by central differences, N = F^T d for current unit directions d).
TEST(HillFoam, WaveModulusBoundsTheAcousticTensor) {
  const MaterialParams p = foam();
  std::vector<Mat3> Fs = {
      Vec3(0.7, lateralStretch(0.7), lateralStretch(0.7)).asDiagonal(),
      Vec3(1.5, lateralStretch(1.5), lateralStretch(1.5)).asDiagonal(),
      Vec3(0.6, 0.6, 0.6).asDiagonal(), Vec3(1.3, 1.3, 1.3).asDiagonal(),
      (Mat3() << 1.12, 0.21, -0.08, 0.05, 0.86, 0.17, -0.11, 0.09, 1.27).finished()};
  double worst = 0.0, tightest = 1e300;
  for (const Mat3& F : Fs) {
    const StressPoint sp = eval(p, F);
    // A(i, J, k, L) = dP_iJ / dF_kL
    double A[3][3][3][3];
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k)
      for (int L = 0; L < 3; ++L) {
        Mat3 Fp = F, Fm = F;
        Fp(k, L) += h;
        Fm(k, L) -= h;
        const Mat3 dP = (Fp * eval(p, Fp).S - Fm * eval(p, Fm).S) / (2.0 * h);
        for (int i = 0; i < 3; ++i)
          for (int J = 0; J < 3; ++J) A[i][J][k][L] = dP(i, J);
      }
    double max_c2 = 0.0;
    std::mt19937 rng(3);
    std::normal_distribution<double> nd;
    for (int trial = 0; trial < 400; ++trial) {
      Vec3 d = trial < 3 ? Vec3::Unit(trial) : Vec3(nd(rng), nd(rng), nd(rng));
      d.normalize();
      const Vec3 N = F.transpose() * d;
      Mat3 Q = Mat3::Zero();
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
          for (int J = 0; J < 3; ++J)
            for (int L = 0; L < 3; ++L) Q(i, k) += A[i][J][k][L] * N[J] * N[L];
      max_c2 = std::max(
          max_c2,
          Eigen::SelfAdjointEigenSolver<Mat3>(0.5 * (Q + Q.transpose())).eigenvalues().maxCoeff());
    }
    EXPECT_GE(sp.wave_modulus, max_c2) << F;
    worst = std::max(worst, max_c2 / sp.wave_modulus);
    tightest = std::min(tightest, sp.wave_modulus / max_c2);
  }
  std::printf(
      "hill_foam wave modulus: max (rho0 c^2) / bound %.4f, bound / max (rho0 c^2) >= %.3f\n",
      worst, tightest);
}

// ---------------------------------------------------------------------------------------------
// Through the hexahedron: one unit cube in homogeneous uniaxial stress.

TEST(HillFoam, UniaxialStressThroughTheHexahedron) {
  const MaterialParams p = foam();
  for (Hex8Formulation form : {Hex8Formulation::OnePoint, Hex8Formulation::SelectiveReduced}) {
    Hex8Params hp;
    hp.formulation = form;
    for (double l : kStretches) {
      const double lt = lateralStretch(l);
      double X[8][3], x[8][3], v[8][3];
      test::boxElement(1.0, 1.0, 1.0, X);
      test::mapAffine(Vec3(l, lt, lt).asDiagonal(), Vec3::Zero(), X, x);
      test::zero(v);
      Hex8Output out;
      hex8InternalForces(hp, p, X, x, v, nullptr, 0.0, nullptr, out);
      double fx = 0.0, fy = 0.0, fz = 0.0;
      for (int I = 0; I < 8; ++I) {
        if (test::kNat[I][0] > 0) fx += out.f[I][0];
        if (test::kNat[I][1] > 0) fy += out.f[I][1];
        if (test::kNat[I][2] > 0) fz += out.f[I][2];
      }
      const double P = nominalStress(l);  // reference face area 1: the face force is P
      EXPECT_NEAR_REL(-fx, P, 1e-10, 0.0) << "stretch " << l;
      EXPECT_LE(std::abs(fy), 1e-9 * std::abs(P));
      EXPECT_LE(std::abs(fz), 1e-9 * std::abs(P));
      EXPECT_NEAR_REL(out.cauchy[0], P / (lt * lt), 1e-10, 0.0);
      EXPECT_NEAR_REL(out.strain_energy, energy(Vec3(l, lt, lt)), 1e-10, 0.0);
      EXPECT_EQ(out.hourglass_energy, 0.0);
      EXPECT_GT(out.dt_crit, 0.0);
    }
  }
  EXPECT_EQ(hex8HistorySize(Hex8Params{}, p), 0u);
}

// ---------------------------------------------------------------------------------------------
// fibre_annulus with a Hill foam matrix = Hill foam + the fibres of fibre_annulus.

MaterialParams fibres(double k1, double c10, double kappa) {
  MaterialParams p;
  p.kind = MaterialKind::FibreAnnulus;
  for (const auto& [key, v] :
       {std::pair{"density", 1100.0}, std::pair{"c10", c10}, std::pair{"kappa", kappa},
        std::pair{"k1", k1}, std::pair{"k2", 3.0}, std::pair{"fibre_angle", 0.5}})
    setMaterialParameter(p, key, v, kLoc, "af");
  finalizeMaterial(p, kLoc, "af");
  return p;
}

TEST(HillFoam, FibreAnnulusFoamMatrixIsFoamPlusFibres) {
  const double k1 = 1.5e6;
  MaterialParams fa;
  fa.kind = MaterialKind::FibreAnnulus;
  for (const auto& [key, v] :
       {std::pair{"density", 1100.0}, std::pair{"k1", k1}, std::pair{"k2", 3.0},
        std::pair{"fibre_angle", 0.5}, std::pair{"foam_n", kN}})
    setMaterialParameter(fa, key, v, kLoc, "af");
  setFoamSeries(fa, kC, kB, kLoc, "af");
  finalizeMaterial(fa, kLoc, "af");
  const MaterialParams hf = foam();
  EXPECT_EQ(fa.mu0, hf.mu0);
  EXPECT_EQ(fa.lambda0, hf.lambda0);
  EXPECT_EQ(fa.wave_modulus0, hf.wave_modulus0);
  EXPECT_EQ(fa.fibre_wave_modulus0, 8.0 * k1);
  // The fibre term of a Mooney-Rivlin fibre_annulus with the same fibres: with k1 minus without.
  const MaterialParams mr = fibres(k1, 1e5, 5e7), mr0 = fibres(0.0, 1e5, 5e7);
  MaterialAxes axes;
  axes.axis1 = Vec3(0.2, 1.0, 0.1);
  axes.axis2 = Vec3(0.0, 0.3, 1.0);
  int engaged = 0;
  for (const Mat3& F :
       {Mat3((Mat3() << 1.08, 0.12, -0.05, 0.03, 1.15, 0.09, -0.04, 0.11, 0.93).finished()),
        Mat3(Vec3(0.85, 1.1, 1.2).asDiagonal()), Mat3(Vec3(1.0, 0.8, 0.9).asDiagonal())}) {
    const StressPoint a = eval(fa, F, &axes), f = eval(hf, F), m = eval(mr, F, &axes),
                      m0 = eval(mr0, F, &axes);
    const Mat3 fib = m.S - m0.S;
    engaged += fib.norm() > 0.0;
    const Mat3 expect = f.S + fib;
    EXPECT_LT((a.S - expect).norm(), 1e-12 * expect.norm()) << F;
    EXPECT_NEAR_REL(a.W, f.W + (m.W - m0.W), 1e-12, 1e-12 * std::abs(f.W));
    EXPECT_NEAR_REL(a.wave_modulus, f.wave_modulus + (m.wave_modulus - m0.wave_modulus), 1e-12,
                    0.0);
    // stressDecoupled (the fibre_annulus entry) forwards to the foam matrix, and so does the
    // element
    StressPoint d;
    stressDecoupled(fa, F, &axes, 0.0, nullptr, d);
    EXPECT_EQ((d.S - a.S).norm(), 0.0);
  }
  EXPECT_GE(engaged, 2);  // the fibres carry load in at least two of the states
}

// ---------------------------------------------------------------------------------------------
// Input checks (the scenario locations are tested in tests/input_errors).

void expectError(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no InputError, expected '" << fragment << "'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 7);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(HillFoam, InvalidSeriesAndMatrixCombinationsAreRejected) {
  const SourceLoc loc{"scenario.toml", 7, 3};
  auto set = [&](MaterialKind kind, std::vector<double> C, std::vector<double> b) {
    return [=] {
      MaterialParams p;
      p.kind = kind;
      setFoamSeries(p, C, b, loc, "m");
    };
  };
  const auto H = MaterialKind::HillFoam;
  expectError(set(H, {1e5, 2e5}, {2.0}), "foam_C and foam_b differ in length");
  expectError(set(H, {}, {}), "at least one term");
  expectError(set(H, std::vector<double>(7, 1e5), std::vector<double>(7, 2.0)),
              "too many Hill foam terms");
  expectError(set(H, {1e5, 2e5}, {2.0, 0.0}), "foam_b[1] must be finite and nonzero");
  expectError(set(H, {1e5, std::nan("")}, {2.0, 1.0}), "foam_C[1] is not finite");
  expectError(set(H, {1e5, -1e5}, {2.0, 2.0}), "must be positive");
  expectError(set(H, {-1e5}, {2.0}), "must be positive");
  expectError(set(MaterialKind::MooneyRivlin, {1e5}, {2.0}),
              "type mooney_rivlin has no Hill foam terms");
  // no Prony series on a foam
  expectError(
      [&] {
        MaterialParams p;
        p.kind = H;
        setPronySeries(p, std::vector<double>{0.2}, std::vector<double>{0.1}, loc, "m");
      },
      "no viscoelastic (Prony) option");
  expectError(
      [&] {
        MaterialParams p = fibres(1e6, 1e5, 5e7);
        p.c10 = p.bulk = 0.0;
        p.set_mask = 0;
        setFoamSeries(p, kC, kB, loc, "m");
        setPronySeries(p, std::vector<double>{0.2}, std::vector<double>{0.1}, loc, "m");
      },
      "a Hill foam matrix has no viscoelastic (Prony) option");
  // finalizeMaterial: fields set in code
  auto fin = [&](MaterialParams p) { return [=]() mutable { finalizeMaterial(p, loc, "m"); }; };
  MaterialParams p;
  p.kind = H;
  p.density = 1000.0;
  p.foam_n = 1.0;
  expectError(fin(p), "missing parameters 'foam_C' and 'foam_b'");
  p.n_foam = 1;
  p.foam_C[0] = 1e5;
  p.foam_b[0] = 0.0;
  expectError(fin(p), "foam_b[0] must be finite and nonzero");
  p.foam_b[0] = 2.0;
  EXPECT_NO_THROW(fin(p)());
  p.foam_n = 0.0;
  expectError(fin(p), "missing parameter 'foam_n'");
  p.foam_n = -0.5;
  expectError(fin(p), "'foam_n' out of range");
  p.foam_n = 1.0;
  p.n_foam = 7;
  expectError(fin(p), "invalid number of Hill foam terms");
  p.n_foam = 1;
  p.n_prony = 1;
  p.prony_g[0] = 0.1;
  p.prony_tau[0] = 0.1;
  expectError(fin(p), "viscoelastic");
  // fibre_annulus: one matrix, not both, not none
  MaterialParams f = fibres(1e6, 1e5, 5e7);
  f.n_foam = 1;
  f.foam_C[0] = 1e5;
  f.foam_b[0] = 2.0;
  f.foam_n = 1.0;
  expectError(fin(f), "either the Mooney-Rivlin matrix (c10, c01, kappa) or the Hill foam matrix");
  f.c10 = 0.0;
  f.set_mask = 0;
  expectError(fin(f), "kappa with foam_C");
  f.bulk = 0.0;
  EXPECT_NO_THROW(fin(f)());
  f.foam_n = 0.0;
  expectError(fin(f), "missing parameter 'foam_n'");
  f.n_foam = 0;
  expectError(fin(f), "missing parameter 'c10'");
  f.foam_n = 1.0;
  expectError(fin(f), "'foam_n' without the Hill foam series");
  EXPECT_THROW(setMaterialParameter(p, "c10", 1e5, loc, "m"), InputError);     // not a foam key
  EXPECT_THROW(setMaterialParameter(p, "foam_C", 1e5, loc, "m"), InputError);  // a list
  EXPECT_EQ(parseMaterialKind("hill_foam", loc), MaterialKind::HillFoam);
  EXPECT_EQ(materialKindName(MaterialKind::HillFoam), "hill_foam");
}

}  // namespace
}  // namespace necksim::solids
