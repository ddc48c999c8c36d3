// 8-node hexahedron kernels (formulations and sources in hex8.hpp).
#include "solids/hex8.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace necksim::solids {
namespace {

constexpr double kXi[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
constexpr double kEta[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
constexpr double kZeta[8] = {-1, -1, -1, -1, 1, 1, 1, 1};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// dN_I/dxi at natural point (r, s, t), [node][natural dir].
void shapeDerivatives(double r, double s, double t, double d[8][3]) {
  for (int I = 0; I < 8; ++I) {
    const double a = 1.0 + kXi[I] * r, b = 1.0 + kEta[I] * s, c = 1.0 + kZeta[I] * t;
    d[I][0] = 0.125 * kXi[I] * b * c;
    d[I][1] = 0.125 * kEta[I] * a * c;
    d[I][2] = 0.125 * kZeta[I] * a * b;
  }
}

double shapeValue(int I, double r, double s, double t) {
  return 0.125 * (1.0 + kXi[I] * r) * (1.0 + kEta[I] * s) * (1.0 + kZeta[I] * t);
}

Mat3 jacobian(const double X[8][3], const double d[8][3]) {
  Mat3 J = Mat3::Zero();  // J_ij = dX_i / dxi_j
  for (int I = 0; I < 8; ++I)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) J(i, j) += X[I][i] * d[I][j];
  return J;
}

// F = sum_I x_I (x) g_I for gradients g (8 x 3), as a plain row-major 3x3.
inline void gradientOf(const double x[8][3], const double g[8][3], double F[9]) {
  for (int k = 0; k < 9; ++k) F[k] = 0.0;
  for (int I = 0; I < 8; ++I) {
    const double g0 = g[I][0], g1 = g[I][1], g2 = g[I][2];
    for (int i = 0; i < 3; ++i) {
      const double xi = x[I][i];
      F[3 * i] += xi * g0;
      F[3 * i + 1] += xi * g1;
      F[3 * i + 2] += xi * g2;
    }
  }
}

inline Mat3 toMat(const double F[9]) {
  Mat3 m;
  m << F[0], F[1], F[2], F[3], F[4], F[5], F[6], F[7], F[8];
  return m;
}

// Inverse-transpose (cofactor / det) of a 3x3 with its determinant; det <= 0 leaves G untouched.
inline double inverseTranspose(const Mat3& A, Mat3& G) {
  Mat3 cof;
  cof(0, 0) = A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1);
  cof(0, 1) = A(1, 2) * A(2, 0) - A(1, 0) * A(2, 2);
  cof(0, 2) = A(1, 0) * A(2, 1) - A(1, 1) * A(2, 0);
  cof(1, 0) = A(0, 2) * A(2, 1) - A(0, 1) * A(2, 2);
  cof(1, 1) = A(0, 0) * A(2, 2) - A(0, 2) * A(2, 0);
  cof(1, 2) = A(0, 1) * A(2, 0) - A(0, 0) * A(2, 1);
  cof(2, 0) = A(0, 1) * A(1, 2) - A(0, 2) * A(1, 1);
  cof(2, 1) = A(0, 2) * A(1, 0) - A(0, 0) * A(1, 2);
  cof(2, 2) = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
  const double det = A(0, 0) * cof(0, 0) + A(0, 1) * cof(0, 1) + A(0, 2) * cof(0, 2);
  if (det > 0.0) G = cof / det;
  return det;
}

void fillNaN(Hex8Output& out) {
  for (auto& fi : out.f) fi[0] = fi[1] = fi[2] = kNaN;
  for (double& c : out.cauchy) c = kNaN;
  out.strain_energy = out.hourglass_energy = out.hourglass_dissipation =
      out.bulk_viscosity_dissipation = kNaN;
  out.volume = out.char_length = out.wave_speed = out.volumetric_rate =
      out.bulk_viscosity_pressure = kNaN;
  out.dt_crit = kNaN;
}

struct ElasticLaw {
  static void eval(const MaterialParams& p, const Mat3& F, const MaterialAxes*, double, double*,
                   StressPoint& s) {
    stressElastic(p, F, s);
  }
};
struct HillFoamLaw {
  static void eval(const MaterialParams& p, const Mat3& F, const MaterialAxes* axes, double,
                   double*, StressPoint& s) {
    stressHillFoam(p, F, axes, s);
  }
};
struct DecoupledLaw {
  static void eval(const MaterialParams& p, const Mat3& F, const MaterialAxes* axes, double dt,
                   double* h, StressPoint& s) {
    stressDecoupled(p, F, axes, dt, h, s);
  }
};

double maxFaceArea(const double x[8][3]) {
  double a2 = 0.0;
  for (const auto& n : kHex8Faces) {
    double d1[3], d2[3];
    for (int j = 0; j < 3; ++j) {
      d1[j] = x[n[2]][j] - x[n[0]][j];
      d2[j] = x[n[3]][j] - x[n[1]][j];
    }
    const double cx = d1[1] * d2[2] - d1[2] * d2[1], cy = d1[2] * d2[0] - d1[0] * d2[2],
                 cz = d1[0] * d2[1] - d1[1] * d2[0];
    a2 = std::max(a2, cx * cx + cy * cy + cz * cz);
  }
  return 0.5 * std::sqrt(a2);
}

// Bulk viscosity, stable time step and the remaining outputs, shared by both formulations.
// F0invT: inverse-transpose of the mean-gradient F0. sigma: element Cauchy stress without bulk
// viscosity. wave_modulus: rho0 c^2 (max over the points).
void finish(const Hex8Params& hp, const MaterialParams& mat, const Hex8Reference& ref,
            const double x[8][3], const double v[8][3], const Mat3& F0invT, double J0,
            double volume, double wave_modulus, double dt, Mat3 sigma, Hex8Output& out) {
  double Fd[9];
  gradientOf(v, ref.grad, Fd);
  // tr D = tr(Fdot F0^-1) = Fdot : F0^-T
  const double d = Fd[0] * F0invT(0, 0) + Fd[1] * F0invT(0, 1) + Fd[2] * F0invT(0, 2) +
                   Fd[3] * F0invT(1, 0) + Fd[4] * F0invT(1, 1) + Fd[5] * F0invT(1, 2) +
                   Fd[6] * F0invT(2, 0) + Fd[7] * F0invT(2, 1) + Fd[8] * F0invT(2, 2);
  const double c = std::sqrt(std::max(wave_modulus, 0.0) / mat.density);
  const double L = volume / maxFaceArea(x);

  double q = 0.0;
  out.bulk_viscosity_dissipation = 0.0;
  if (hp.bulk_viscosity && d < 0.0) {
    const double vb = J0 * ref.volume;
    const double l = std::cbrt(vb);
    const double rho = mat.density / J0;
    q = rho * l * (hp.bulk_viscosity_quadratic * l * d * d - hp.bulk_viscosity_linear * c * d);
    const double s = q * vb;  // f_I += q vb F0^-T b_I
    for (int I = 0; I < 8; ++I) {
      const double* b = ref.grad[I];
      for (int i = 0; i < 3; ++i)
        out.f[I][i] += s * (F0invT(i, 0) * b[0] + F0invT(i, 1) * b[1] + F0invT(i, 2) * b[2]);
    }
    out.bulk_viscosity_dissipation = -q * vb * d * dt;
    sigma -= q * Mat3::Identity();
  }
  toVoigt(sigma, out.cauchy);
  out.volume = volume;
  out.char_length = L;
  out.wave_speed = c;
  out.volumetric_rate = d;
  out.bulk_viscosity_pressure = q;
  out.dt_crit = hex8StableTimeStep(hp, L, c, d, mat.bulk_wave_ratio);
}

template <class Law>
void onePoint(const Hex8Params& hp, const MaterialParams& mat, const Hex8Reference& ref,
              const double x[8][3], const double v[8][3], const MaterialAxes* axes, double dt,
              double* history, Hex8Output& out) {
  double Fa[9];
  gradientOf(x, ref.grad, Fa);
  const Mat3 F0 = toMat(Fa);
  Mat3 F0invT;
  const double J0 = inverseTranspose(F0, F0invT);
  if (!(J0 > 0.0)) return fillNaN(out);
  StressPoint sp;
  Law::eval(mat, F0, axes, dt, history, sp);
  const Mat3 P = F0 * sp.S;
  const double V0 = ref.volume;
  for (int I = 0; I < 8; ++I) {
    const double* b = ref.grad[I];
    for (int i = 0; i < 3; ++i)
      out.f[I][i] = -V0 * (P(i, 0) * b[0] + P(i, 1) * b[1] + P(i, 2) * b[2]);
  }
  out.strain_energy = V0 * sp.W;
  out.hourglass_energy = 0.0;
  out.hourglass_dissipation = 0.0;
  const double volume = J0 * V0;

  // Hourglass control on the FB orthogonal modes.
  const double qh = hp.hourglass_coefficient;
  if (qh > 0.0) {
    const bool stiff = hp.hourglass == HourglassForm::Stiffness;
    const double(*u)[3] = stiff ? x : v;
    double coeff;
    if (stiff) {
      coeff = qh * mat.youngs0 * V0 * ref.grad_sq_sum / 72.0;
    } else {
      const double rho = mat.density / J0;
      const double c = std::sqrt(std::max(sp.wave_modulus, 0.0) / mat.density);
      coeff = 0.25 * qh * rho * std::cbrt(volume * volume) * c;
    }
    double sum_sq = 0.0;
    for (int a = 0; a < 4; ++a) {
      const double* g = ref.gamma[a];
      double q0 = 0.0, q1 = 0.0, q2 = 0.0;
      for (int J = 0; J < 8; ++J) {
        q0 += u[J][0] * g[J];
        q1 += u[J][1] * g[J];
        q2 += u[J][2] * g[J];
      }
      sum_sq += q0 * q0 + q1 * q1 + q2 * q2;
      q0 *= coeff;
      q1 *= coeff;
      q2 *= coeff;
      for (int I = 0; I < 8; ++I) {
        out.f[I][0] -= g[I] * q0;
        out.f[I][1] -= g[I] * q1;
        out.f[I][2] -= g[I] * q2;
      }
    }
    if (stiff)
      out.hourglass_energy = 0.5 * coeff * sum_sq;
    else
      out.hourglass_dissipation = coeff * sum_sq * dt;
  }
  const Mat3 sigma = P * F0.transpose() / J0;
  finish(hp, mat, ref, x, v, F0invT, J0, volume, sp.wave_modulus, dt, sigma, out);
}

template <class Law>
void selectiveReduced(const Hex8Params& hp, const MaterialParams& mat, const Hex8Reference& ref,
                      const Hex8GaussReference* gauss, const double x[8][3], const double v[8][3],
                      const MaterialAxes* axes, double dt, double* history, Hex8Output& out) {
  if (!gauss) return fillNaN(out);
  double Fa[9];
  gradientOf(x, ref.grad, Fa);
  const Mat3 F0 = toMat(Fa);
  Mat3 F0invT;
  const double J0 = inverseTranspose(F0, F0invT);
  if (!(J0 > 0.0)) return fillNaN(out);
  const int hs = materialHistorySize(mat);
  for (auto& fi : out.f) fi[0] = fi[1] = fi[2] = 0.0;
  double W = 0.0, volume = 0.0, wave = 0.0;
  Mat3 sigma = Mat3::Zero();
  // F0^-T b_I is the same at every Gauss point.
  double Gb[8][3];
  for (int I = 0; I < 8; ++I) {
    const double* b = ref.grad[I];
    for (int i = 0; i < 3; ++i)
      Gb[I][i] = F0invT(i, 0) * b[0] + F0invT(i, 1) * b[1] + F0invT(i, 2) * b[2];
  }
  for (int g = 0; g < 8; ++g) {
    const double(*G)[3] = gauss->grad[g];
    gradientOf(x, G, Fa);
    const Mat3 F = toMat(Fa);
    Mat3 FinvT;
    const double J = inverseTranspose(F, FinvT);
    if (!(J > 0.0)) return fillNaN(out);
    const double alpha = std::cbrt(J0 / J);
    const Mat3 Fb = alpha * F;
    StressPoint sp;
    Law::eval(mat, Fb, axes, dt, history ? history + g * hs : nullptr, sp);
    const Mat3 P = Fb * sp.S;
    const double w = gauss->weight[g];
    const double PF3 = P.cwiseProduct(Fb).sum() / 3.0;
    const Mat3 aP = (w * alpha) * P;
    const Mat3 cF = (w * PF3) * FinvT;
    const double cb = w * PF3;
    for (int I = 0; I < 8; ++I) {
      const double G0 = G[I][0], G1 = G[I][1], G2 = G[I][2];
      for (int i = 0; i < 3; ++i)
        out.f[I][i] -= (aP(i, 0) - cF(i, 0)) * G0 + (aP(i, 1) - cF(i, 1)) * G1 +
                       (aP(i, 2) - cF(i, 2)) * G2 + cb * Gb[I][i];
    }
    W += w * sp.W;
    volume += w * J;
    wave = std::max(wave, sp.wave_modulus);
    sigma += (w / J0) * (P * Fb.transpose());  // sigma_g = P Fbar^T / det Fbar, det Fbar = J0
  }
  sigma /= ref.volume;
  out.strain_energy = W;
  out.hourglass_energy = 0.0;
  out.hourglass_dissipation = 0.0;
  finish(hp, mat, ref, x, v, F0invT, J0, volume, wave, dt, sigma, out);
}

template <class Law>
void dispatchFormulation(const Hex8Params& hp, const MaterialParams& mat, const Hex8Reference& ref,
                         const Hex8GaussReference* gauss, const double x[8][3],
                         const double v[8][3], const MaterialAxes* axes, double dt, double* history,
                         Hex8Output& out) {
  if (hp.formulation == Hex8Formulation::OnePoint)
    onePoint<Law>(hp, mat, ref, x, v, axes, dt, history, out);
  else
    selectiveReduced<Law>(hp, mat, ref, gauss, x, v, axes, dt, history, out);
}

template <class Law>
void blockLoop(const Hex8Block& block, const double* x, const double* v, double dt, double* history,
               double* f, Hex8BlockTotals& totals, std::span<Hex8Output> per_element) {
  const Hex8Params& hp = *block.params;
  const MaterialParams& mat = *block.material;
  const std::size_t hs = hex8HistorySize(hp, mat);
  const std::size_t n = block.connectivity.size();
  const bool has_axes = !block.axes.empty();
  const bool has_gauss = !block.gauss.empty();
  totals = Hex8BlockTotals{};
  totals.dt_min = std::numeric_limits<double>::infinity();
  double xe[8][3], ve[8][3];
  Hex8Output local;
  for (std::size_t e = 0; e < n; ++e) {
    const auto& conn = block.connectivity[e];
    for (int I = 0; I < 8; ++I) {
      const std::size_t k = 3 * static_cast<std::size_t>(conn[static_cast<std::size_t>(I)]);
      xe[I][0] = x[k];
      xe[I][1] = x[k + 1];
      xe[I][2] = x[k + 2];
      ve[I][0] = v[k];
      ve[I][1] = v[k + 1];
      ve[I][2] = v[k + 2];
    }
    Hex8Output& out = per_element.empty() ? local : per_element[e];
    dispatchFormulation<Law>(hp, mat, block.reference[e], has_gauss ? &block.gauss[e] : nullptr, xe,
                             ve, has_axes ? &block.axes[e] : nullptr, dt,
                             hs ? history + e * hs : nullptr, out);
    for (int I = 0; I < 8; ++I) {
      const std::size_t k = 3 * static_cast<std::size_t>(conn[static_cast<std::size_t>(I)]);
      f[k] += out.f[I][0];
      f[k + 1] += out.f[I][1];
      f[k + 2] += out.f[I][2];
    }
    totals.strain_energy += out.strain_energy;
    totals.hourglass_energy += out.hourglass_energy;
    totals.hourglass_dissipation += out.hourglass_dissipation;
    totals.bulk_viscosity_dissipation += out.bulk_viscosity_dissipation;
    // A non-finite element (inverted, NaN state) becomes the controlling one so that the engine
    // sees NaN and can name it; the first such element is kept.
    if (std::isnan(totals.dt_min)) continue;
    if (std::isnan(out.dt_crit) || out.dt_crit < totals.dt_min) {
      totals.dt_min = out.dt_crit;
      totals.dt_element = static_cast<int>(e);
    }
  }
}

}  // namespace

double hex8Precompute(const double X[8][3], Hex8Reference& ref, Hex8GaussReference* gauss) {
  const double g = 1.0 / std::sqrt(3.0);
  double d[8][3];
  double min_det = std::numeric_limits<double>::infinity();
  double V0 = 0.0;
  Hex8GaussReference local;
  Hex8GaussReference& gr = gauss ? *gauss : local;
  for (int I = 0; I < 8; ++I) {
    ref.node_volume[I] = 0.0;
    ref.grad[I][0] = ref.grad[I][1] = ref.grad[I][2] = 0.0;
  }
  for (int p = 0; p < 8; ++p) {
    const double r = g * kXi[p], s = g * kEta[p], t = g * kZeta[p];
    shapeDerivatives(r, s, t, d);
    const Mat3 J = jacobian(X, d);
    const double det = J.determinant();
    min_det = std::min(min_det, det);
    const Mat3 Jinv = J.inverse();
    gr.weight[p] = det;  // Gauss weights are 1 in each direction
    V0 += det;
    for (int I = 0; I < 8; ++I) {
      for (int j = 0; j < 3; ++j)
        gr.grad[p][I][j] = d[I][0] * Jinv(0, j) + d[I][1] * Jinv(1, j) + d[I][2] * Jinv(2, j);
      for (int j = 0; j < 3; ++j) ref.grad[I][j] += det * gr.grad[p][I][j];
      ref.node_volume[I] += det * shapeValue(I, r, s, t);
    }
  }
  shapeDerivatives(0.0, 0.0, 0.0, d);
  min_det = std::min(min_det, jacobian(X, d).determinant());
  ref.volume = V0;
  ref.grad_sq_sum = 0.0;
  if (V0 > 0.0) {
    for (int I = 0; I < 8; ++I)
      for (int j = 0; j < 3; ++j) {
        ref.grad[I][j] /= V0;
        ref.grad_sq_sum += ref.grad[I][j] * ref.grad[I][j];
      }
  }
  // Hourglass base vectors h (eta zeta, xi zeta, xi eta, xi eta zeta at the nodes) made
  // orthogonal to the linear fields: g = h - (h . X_j) b_j.
  for (int a = 0; a < 4; ++a) {
    double h[8];
    for (int I = 0; I < 8; ++I) {
      switch (a) {
        case 0:
          h[I] = kEta[I] * kZeta[I];
          break;
        case 1:
          h[I] = kXi[I] * kZeta[I];
          break;
        case 2:
          h[I] = kXi[I] * kEta[I];
          break;
        default:
          h[I] = kXi[I] * kEta[I] * kZeta[I];
          break;
      }
    }
    double hx[3] = {0.0, 0.0, 0.0};
    for (int I = 0; I < 8; ++I)
      for (int j = 0; j < 3; ++j) hx[j] += h[I] * X[I][j];
    for (int I = 0; I < 8; ++I)
      ref.gamma[a][I] =
          h[I] - (hx[0] * ref.grad[I][0] + hx[1] * ref.grad[I][1] + hx[2] * ref.grad[I][2]);
  }
  const double mean_det = V0 / 8.0;
  return mean_det > 0.0 ? min_det / mean_det : (min_det > 0.0 ? 0.0 : min_det);
}

void hex8FaceAreas(const double x[8][3], double area[6]) {
  for (int f = 0; f < 6; ++f) {
    const int* n = kHex8Faces[f];
    const Vec3 d1(x[n[2]][0] - x[n[0]][0], x[n[2]][1] - x[n[0]][1], x[n[2]][2] - x[n[0]][2]);
    const Vec3 d2(x[n[3]][0] - x[n[1]][0], x[n[3]][1] - x[n[1]][1], x[n[3]][2] - x[n[1]][2]);
    area[f] = 0.5 * d1.cross(d2).norm();
  }
}

void hex8InternalForces(const Hex8Params& hp, const MaterialParams& mat, const Hex8Reference& ref,
                        const Hex8GaussReference* gauss, const double x[8][3], const double v[8][3],
                        const MaterialAxes* axes, double dt, double* history, Hex8Output& out) {
  if (mat.kind == MaterialKind::Elastic)
    dispatchFormulation<ElasticLaw>(hp, mat, ref, gauss, x, v, axes, dt, history, out);
  else if (mat.kind == MaterialKind::HillFoam || mat.n_foam > 0)
    dispatchFormulation<HillFoamLaw>(hp, mat, ref, gauss, x, v, axes, dt, history, out);
  else
    dispatchFormulation<DecoupledLaw>(hp, mat, ref, gauss, x, v, axes, dt, history, out);
}

void hex8InternalForces(const Hex8Params& hp, const MaterialParams& mat, const double X[8][3],
                        const double x[8][3], const double v[8][3], const MaterialAxes* axes,
                        double dt, double* history, Hex8Output& out) {
  Hex8Reference ref;
  Hex8GaussReference gauss;
  hex8Precompute(X, ref, &gauss);
  hex8InternalForces(hp, mat, ref, &gauss, x, v, axes, dt, history, out);
}

void hex8BlockInternalForces(const Hex8Block& block, const double* x, const double* v, double dt,
                             double* history, double* f, Hex8BlockTotals& totals,
                             std::span<Hex8Output> per_element) {
  if (block.material->kind == MaterialKind::Elastic)
    blockLoop<ElasticLaw>(block, x, v, dt, history, f, totals, per_element);
  else if (block.material->kind == MaterialKind::HillFoam || block.material->n_foam > 0)
    blockLoop<HillFoamLaw>(block, x, v, dt, history, f, totals, per_element);
  else
    blockLoop<DecoupledLaw>(block, x, v, dt, history, f, totals, per_element);
}

}  // namespace necksim::solids
