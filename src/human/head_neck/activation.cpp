// Head-neck builder: the postural activation (static optimisation) and postural tone.
#include <algorithm>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/nnls.hpp"
#include "human/head_neck/builder.hpp"

namespace necksim::human::detail {
namespace {

// Solutions of the static optimisation by their exact inputs, shared by every model the process
// compiles: the cases of a sweep or study mostly differ in keys that leave the posture and the
// muscles alone, and one solve of 161 muscles takes about a second while a look-up takes
// microseconds. The key is the whole input (compared exactly, not by a hash), so a hit returns
// bitwise what the solve would. Bounded (oldest out first), thread-safe (studies compile cases on
// several threads).
class PosturalSolutionCache {
 public:
  std::optional<Eigen::VectorXd> find(const std::vector<double>& key) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [k, x] : entries_)
      if (k == key) {
        ++hits_;
        return x;
      }
    return std::nullopt;
  }
  std::size_t hits() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return hits_;
  }
  void add(std::vector<double> key, Eigen::VectorXd x) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (entries_.size() == kCapacity) entries_.pop_front();
    entries_.emplace_back(std::move(key), std::move(x));
  }

 private:
  static constexpr size_t kCapacity = 8;
  std::mutex mutex_;
  std::size_t hits_ = 0;
  std::deque<std::pair<std::vector<double>, Eigen::VectorXd>> entries_;
};

PosturalSolutionCache& posturalCache() {
  static PosturalSolutionCache cache;
  return cache;
}

bool upperCervical(const std::string& joint) {
  return joint == "C0-C1" || joint == "C1-C2";
}

std::vector<double> posturalKey(const Eigen::MatrixXd& A, const Eigen::VectorXd& rhs,
                                const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                const std::vector<std::string>& joints, bool balance) {
  std::vector<double> k{static_cast<double>(A.rows()), static_cast<double>(A.cols()),
                        balance ? 1.0 : 0.0};
  for (const std::string& j : joints) k.push_back(upperCervical(j) ? 1.0 : 0.0);
  for (const Eigen::VectorXd* v : {&rhs, &lo, &hi}) k.insert(k.end(), v->begin(), v->end());
  k.insert(k.end(), A.data(), A.data() + A.size());
  return k;
}

// The static optimisation proper: the bounded least-squares compromise, then (balance) the least
// change that balances exactly every joint the muscles can balance.
NnlsResult solvePostural(const Eigen::MatrixXd& A, const Eigen::VectorXd& rhs,
                         const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                         const std::vector<std::string>& joints, bool balance) {
  const Eigen::Index nj = A.rows(), n = A.cols();
  NnlsResult r = boundedLeastSquares(A, rhs, lo, hi, 1e-6);
  if (balance) {
    // the least change of the preset levels (min |da|) that balances exactly every joint the
    // muscles can balance; the upper cervical joints, out of reach without the suboccipital
    // muscles, are left to postural_tone (a least-squares fit there would switch whole groups
    // off to approach them)
    std::vector<Eigen::Index> rows;
    for (Eigen::Index jj = 0; jj < nj; ++jj) {
      if (!upperCervical(joints[static_cast<size_t>(jj / 3)])) rows.push_back(jj);
    }
    Eigen::MatrixXd Ar(static_cast<Eigen::Index>(rows.size()), n);
    Eigen::VectorXd br(static_cast<Eigen::Index>(rows.size()));
    for (size_t k = 0; k < rows.size(); ++k) {
      Ar.row(static_cast<Eigen::Index>(k)) = A.row(rows[k]);
      br(static_cast<Eigen::Index>(k)) = rhs(rows[k]);
    }
    const NnlsResult exact = boundedLeastNorm(Ar, br, lo, hi, 1e-6, 2000);  // N m, Newton steps
    if (exact.converged) r = exact;
  }
  return r;
}

}  // namespace

}  // namespace necksim::human::detail

namespace necksim::human {
std::size_t posturalSolutionsReused() {
  return detail::posturalCache().hits();
}
}  // namespace necksim::human

namespace necksim::human::detail {

// --- postural activation -------------------------------------------------------------------
// Static optimisation (as OpenSim's): the smallest additional activations (min sum of squares,
// each muscle between its preset level and 1; with "balance" between 0 and 1, i.e. the least
// change of the preset levels up or down) for which the muscles' active forces balance
// gravity in the initial posture, i.e. the sagittal moment about every joint of everything
// above it vanishes while ligaments, discs and passive muscle elements are unloaded.
void Builder::solvePosturalActivation() {
  const Vec3 g = spec_.simulation.gravity;
  const size_t nm = spec_.muscles.size();
  std::vector<std::string> joints;
  for (size_t j = 0; j + 1 < kBodies.size(); ++j)
    if (sel_.has(kBodies[j]) && sel_.has(kBodies[j + 1])) joints.push_back(kLevels[j]);
  // three rows per joint: the moment about x (lateral bending), y (sagittal) and z (axial); the
  // lateral and axial rows keep the small left-right asymmetry of the muscle geometry from
  // tilting the head slowly sideways during settling
  const Eigen::Index nj = static_cast<Eigen::Index>(3 * joints.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nj, static_cast<Eigen::Index>(nm));
  Eigen::VectorXd G = Eigen::VectorXd::Zero(nj), a0(static_cast<Eigen::Index>(nm));
  auto above = [&](const std::string& body, size_t j) {
    const auto ib = std::find(kBodies.begin(), kBodies.end(), body) - kBodies.begin();
    return static_cast<size_t>(ib) <= j;
  };
  for (Eigen::Index jj = 0; jj < nj; ++jj) {
    const int comp = static_cast<int>(jj % 3);
    const size_t j = static_cast<size_t>(
        std::find(kLevels.begin(), kLevels.end(), joints[static_cast<size_t>(jj / 3)]) -
        kLevels.begin());
    const Vec3 c = joint_centre_.at(kLevels[j]);
    for (size_t k = 0; k <= j; ++k)
      if (const BodySpec* b = findBody(kBodies[k]))
        G(jj) += (b->position - c).cross(b->mass * g)(comp);
    for (size_t i = 0; i < nm; ++i) {
      const auto& pts = muscle_points_[i];
      double M = 0;  // moment of a unit tension on the chain above the joint
      for (size_t k = 0; k + 1 < pts.size(); ++k) {
        const Vec3 n = (pts[k + 1].second - pts[k].second).normalized();
        if (above(pts[k].first, j)) M += (pts[k].second - c).cross(n)(comp);
        if (above(pts[k + 1].first, j)) M += (pts[k + 1].second - c).cross(-n)(comp);
      }
      A(jj, static_cast<Eigen::Index>(i)) = spec_.muscles[i].F_max * M;
    }
  }
  for (size_t i = 0; i < nm; ++i)
    a0(static_cast<Eigen::Index>(i)) = spec_.muscles[i].activation.level;
  // A (a0 + da) + G = 0; 0 <= da <= 1 - a0
  const Eigen::VectorXd rhs = -G - A * a0;
  const Eigen::Index n = static_cast<Eigen::Index>(nm);
  if (std::getenv("NECKSIM_DEBUG_POSTURAL")) {
    for (Eigen::Index jj = 0; jj < nj; ++jj) {
      double pos = 0, neg = 0;
      for (Eigen::Index i = 0; i < n; ++i) (A(jj, i) > 0 ? pos : neg) += A(jj, i);
      fmt::print(stderr, "{} {}: gravity {:.3f}  A*a0 {:.3f}  max + {:.2f}  max - {:.2f}\n",
                 joints[static_cast<size_t>(jj / 3)], "xyz"[jj % 3], G(jj), (A * a0)(jj), pos, neg);
    }
  }
  // The paper's muscle groups lack the suboccipital muscles, so exact balance at C0-C1 and C1-C2
  // is out of reach: take the least-squares compromise (a tiny activation penalty picks the
  // smallest set); the rest is carried by the passive joints and found by the settling phase.
  const Eigen::VectorXd lo = o_.postural_balance ? Eigen::VectorXd(-a0) : Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd hi = Eigen::VectorXd::Ones(n) - a0;
  std::vector<double> key = posturalKey(A, rhs, lo, hi, joints, o_.postural_balance);
  NnlsResult r;
  if (auto hit = posturalCache().find(key)) {
    r.x = std::move(*hit);
  } else {
    r = solvePostural(A, rhs, lo, hi, joints, o_.postural_balance);
    posturalCache().add(std::move(key), r.x);
  }
  const Eigen::VectorXd residual = A * r.x - rhs;
  postural_residual_.clear();
  for (Eigen::Index jj = 0; jj < nj; ++jj)
    postural_residual_.emplace_back(
        fmt::format("{} m{}", joints[static_cast<size_t>(jj / 3)], "xyz"[jj % 3]), residual(jj));
  for (size_t i = 0; i < nm; ++i)
    spec_.muscles[i].activation.level =
        std::clamp(a0(static_cast<Eigen::Index>(i)) + r.x(static_cast<Eigen::Index>(i)), 0.0, 1.0);
  if (!o_.postural_tone) return;
  // what the muscles cannot balance (mostly at C0-C1 and C1-C2, where the suboccipital muscles
  // are missing) is held by a constant moment pair at each joint: the chain above joint j then
  // sees -(muscle + gravity moment) exactly, so the initial posture is an equilibrium
  Eigen::VectorXd a(n);
  for (Eigen::Index i = 0; i < n; ++i)
    a(i) = spec_.muscles[static_cast<size_t>(i)].activation.level;
  const Eigen::VectorXd unbalanced = A * a + G;
  if (std::getenv("NECKSIM_DEBUG_POSTURAL"))
    for (size_t jj = 0; jj < joints.size(); ++jj)
      fmt::print(stderr, "{}: muscles {:.3f} {:.3f} {:.3f}  gravity {:.3f} {:.3f} {:.3f}\n",
                 joints[jj], (A * a)(3 * jj), (A * a)(3 * jj + 1), (A * a)(3 * jj + 2), G(3 * jj),
                 G(3 * jj + 1), G(3 * jj + 2));
  CurveSpec one;
  one.name = "hn_constant_one";
  one.loc = o_.loc;
  one.curve = LoadCurve::fromPoints({-1e3, 1e3}, {1.0, 1.0}, one.name, o_.loc);
  spec_.curves.push_back(one);
  for (size_t jj = 0; jj < joints.size(); ++jj) {
    const size_t j = static_cast<size_t>(std::find(kLevels.begin(), kLevels.end(), joints[jj]) -
                                         kLevels.begin());
    Vec3 B;
    for (int k = 0; k < 3; ++k) B(k) = -unbalanced(static_cast<Eigen::Index>(3 * jj) + k);
    for (const auto& [body, sign] : {std::pair{kBodies[j], 1.0}, std::pair{kBodies[j + 1], -1.0}}) {
      LoadSpec l;
      l.name = fmt::format("postural_tone_{}_{}", kLevels[j], body);
      l.loc = o_.loc;
      l.target = body;
      l.moment = true;
      for (int k = 0; k < 3; ++k)
        l.component[static_cast<size_t>(k)] =
            DofMotion{MotionKind::None, one.name, sign * B(k), o_.loc};
      spec_.loads.push_back(l);
    }
  }
}

}  // namespace necksim::human::detail
