#include "human/upper_body.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "io/csv_table.hpp"
#include "io/curve_reader.hpp"
#include "io/scenario_reader.hpp"

namespace necksim::human {
namespace {

namespace fs = std::filesystem;

Vec3 point(const io::CsvTable& t, size_t row, const char* x, const char* y, const char* z) {
  return {t.number(row, x), t.number(row, y), t.number(row, z)};
}

// Support value of an axis-aligned ellipsoid (centre c, semi-axes a) for the plane normal n: the
// plane n.x = h(n) touches it from the -n side.
double support(const Vec3& c, const Vec3& a, const Vec3& n) {
  return n.dot(c) - a.cwiseProduct(n).norm();
}

struct Ellipsoid {
  std::string name, body, surface;
  Vec3 centre, semi_axes;
  SourceLoc loc;
};

class Builder {
 public:
  Builder(const UpperBodyOptions& o, Spec& spec) : o_(o), spec_(spec) {}

  void build() {
    if (!findBody("thorax") || !findBody("head"))
      throwInputError(o_.loc, "upper_body", "",
                      "needs the head-neck model: add a [head_neck] table", {},
                      "[head_neck] and [upper_body]");
    if (spec_.simulation.gravity.norm() <= 0)
      throwInputError(o_.loc, "upper_body", "", "the seated occupant needs gravity",
                      "[simulation] gravity = [0, 0, 0]", "e.g. [0.0, 0.0, -9.81]");
    addSegments();
    addLandmarks();
    addJoints();
    readContacts();
    addSledAndSeat();
    addContacts();
    if (o_.channels) addChannels();
  }

 private:
  std::string file(const std::string& rel) const { return (o_.data_dir / rel).string(); }
  BodySpec* findBody(const std::string& n) {
    for (auto& b : spec_.bodies)
      if (b.name == n) return &b;
    return nullptr;
  }
  void addCurve(const std::string& name, std::vector<double> x, std::vector<double> y,
                units::Quantity q, const SourceLoc& loc) {
    CurveSpec c;
    c.name = name;
    c.loc = loc;
    c.quantity = q;
    c.curve = LoadCurve::fromPoints(std::move(x), std::move(y), name, loc);
    spec_.curves.push_back(std::move(c));
  }
  LoadCurve readCurve(const std::string& rel, const std::string& name, units::Quantity q) {
    io::CurveFileRequest req;
    req.path = file(rel);
    req.format = "csv";
    req.name = name;
    req.requested_at = o_.loc;
    CurveSpec c;
    c.name = name;
    c.loc = SourceLoc{req.path, 1, 1};
    c.quantity = q;
    c.curve = io::readCurveFile(req);
    spec_.curves.push_back(c);
    return c.curve;
  }
  void addSite(const std::string& name, const std::string& body, const Vec3& global,
               const SourceLoc& loc) {
    SiteSpec s;
    s.name = name;
    s.loc = loc;
    s.body = body;
    if (body == "ground") {
      s.position = global;
    } else {
      const BodySpec* b = findBody(body);
      s.position = b->orientation.conjugate() * (global - b->position);
    }
    spec_.sites.push_back(s);
  }

  // --- segments: the thorax becomes the upper trunk; the other segments are new bodies ---------
  void addSegments() {
    const io::CsvTable t = io::CsvTable::read(file("segments.csv"));
    for (size_t r = 0; r < t.rows(); ++r) {
      const std::string name = t.text(r, "name");
      const double m = t.number(r, "mass_kg");
      const Vec3 cg = point(t, r, "cg_x_m", "cg_y_m", "cg_z_m");
      Mat3 Ig;
      const double ixy = t.number(r, "Ixy_kgm2"), ixz = t.number(r, "Ixz_kgm2"),
                   iyz = t.number(r, "Iyz_kgm2");
      Ig << t.number(r, "Ixx_kgm2"), ixy, ixz, ixy, t.number(r, "Iyy_kgm2"), iyz, ixz, iyz,
          t.number(r, "Izz_kgm2");
      if (!(m > 0))
        throwInputError(t.loc(r), "segment", name, "mass must be positive", fmt::format("{}", m));
      mass_[name] = m;
      if (name == "thorax") {
        // keep the head-neck thorax frame (T1 anatomical axes); move its origin to the new CG and
        // re-express the sites already on it so that they stay where they are
        BodySpec* th = findBody("thorax");
        const Mat3 R = th->orientation.toRotationMatrix();
        for (auto& s : spec_.sites)
          if (s.body == "thorax") s.position = R.transpose() * (th->position + R * s.position - cg);
        th->mass = m;
        th->position = cg;
        th->inertia = R.transpose() * Ig * R;
        th->inertia = 0.5 * (th->inertia + th->inertia.transpose()).eval();
        th->loc = t.loc(r);
        continue;
      }
      if (findBody(name))
        throwInputError(t.loc(r), "segment", name, "is already a body of the scenario");
      BodySpec b;
      b.name = name;
      b.loc = t.loc(r);
      b.mass = m;
      b.position = cg;
      b.inertia = Ig;  // global axes = body axes at t0
      spec_.bodies.push_back(b);
    }
  }

  void addLandmarks() {
    const io::CsvTable t = io::CsvTable::read(file("landmarks.csv"));
    for (size_t r = 0; r < t.rows(); ++r) {
      const Vec3 p = point(t, r, "x_m", "y_m", "z_m");
      landmark_[t.text(r, "name")] = p;
      addSite(t.text(r, "name"), t.text(r, "body"), p, t.loc(r));
    }
  }

  // --- joints -----------------------------------------------------------------------------------
  double inertiaAbout(const std::string& body, const Vec3& c, const Vec3& e) {
    const BodySpec* b = findBody(body);
    const Mat3 R = b->orientation.toRotationMatrix();
    const Mat3 Iw = R * b->inertia * R.transpose();
    const Vec3 r = b->position - c;
    return e.dot(Iw * e) + b->mass * (r - r.dot(e) * e).squaredNorm();
  }

  void addJoints() {
    const io::CsvTable t = io::CsvTable::read(file("joints.csv"));
    for (size_t r = 0; r < t.rows(); ++r)
      joint_[t.text(r, "joint")] = point(t, r, "x_m", "y_m", "z_m");
    // the bodies each joint carries (above a spine joint, distal to a limb joint): the gravity
    // moment they exert about it sets the joint's postural tone
    std::vector<std::string> above_t9 = {
        "head", "C1",     "C2",          "C3",        "C4",          "C5",       "C6",
        "C7",   "thorax", "upper_arm_L", "forearm_L", "upper_arm_R", "forearm_R"};
    std::vector<std::string> above_l3 = above_t9;
    above_l3.push_back("abdomen");
    const std::map<std::string, std::vector<std::string>> carried = {
        {"T9-T10", above_t9},
        {"L3-L4", above_l3},
        {"shoulder_L", {"upper_arm_L", "forearm_L"}},
        {"elbow_L", {"forearm_L"}},
        {"hip_L", {"thigh_L", "leg_L"}},
        {"knee_L", {"leg_L"}},
        {"shoulder_R", {"upper_arm_R", "forearm_R"}},
        {"elbow_R", {"forearm_R"}},
        {"hip_R", {"thigh_R", "leg_R"}},
        {"knee_R", {"leg_R"}}};
    addCurve("ub_constant_one", {-1e3, 1e3}, {1.0, 1.0}, units::Quantity::Dimensionless, o_.loc);
    const Vec3 g = spec_.simulation.gravity;
    for (size_t r = 0; r < t.rows(); ++r) {
      const std::string name = t.text(r, "joint"), parent = t.text(r, "parent"),
                        child = t.text(r, "child"), kind = t.text(r, "kind");
      const Vec3 c = joint_[name];
      if (!findBody(parent) || !findBody(child))
        throwInputError(t.loc(r), "joint", name, "joins an unknown body");
      BushingSpec b;
      b.name = "joint_" + name;
      b.loc = t.loc(r);
      b.position = c;
      Vec3 z = Vec3::UnitZ();
      if (kind == "spine") {
        // the lower body is body_a (as the neck's joints): rotations of the upper body relative to
        // it, flexion positive about +y; z along the spine (T9-T10: the abdomen's T9-T10 to L3-L4
        // line; L3-L4: the L3-L4 to H-point line)
        b.body_a = child;
        b.body_b = parent;
        z = (name == "T9-T10" ? joint_.at("T9-T10") - joint_.at("L3-L4")
                              : joint_.at("L3-L4") - landmark_.at("H_point"))
                .normalized();
      } else {
        b.body_a = parent;
        b.body_b = child;
      }
      Vec3 y = Vec3::UnitY() - z.dot(Vec3::UnitY()) * z;
      y.normalize();
      Mat3 R;
      R.col(0) = y.cross(z);
      R.col(1) = y;
      R.col(2) = z;
      b.orientation = Quat(R).normalized();
      const BodySpec *A = findBody(b.body_a), *B = findBody(b.body_b);
      const double m_red = A->mass * B->mass / (A->mass + B->mass);
      // postural tone (no data in our sources; docs/model/upper-body.md): the muscles of a relaxed
      // seated volunteer hold the initial posture. A constant moment pair balances the gravity
      // moment of the carried bodies in that posture, and a linear rotational stiffness in parallel
      // with the passive joint keeps it stable (below).
      Vec3 Mg = Vec3::Zero(), mr = Vec3::Zero();
      double mc = 0;
      auto it = carried.find(name);
      if (it == carried.end())
        throwInputError(t.loc(r), "joint", name, "has no list of carried bodies in the builder");
      for (const auto& cb : it->second) {
        const BodySpec* cbs = findBody(cb);
        if (!cbs)
          throwInputError(t.loc(r), "joint", name,
                          fmt::format("carries the unknown body '{}'", cb));
        Mg += (cbs->position - c).cross(cbs->mass * g);
        mc += cbs->mass;
        mr += cbs->mass * (cbs->position - c);
      }
      // the carried weight at its full lever arm (the joint-to-CM distance) deflects the joint by
      // posture_sag_rad: this also exceeds, by the factor 1 / posture_sag_rad, the toppling
      // stiffness m g L of the carried bodies as an inverted pendulum, so the posture is stable
      const double k_tone = std::max(mc * g.norm() * (mr / mc).norm() / o_.posture_sag_rad, 1.0);
      // body_b is the carried side (the upper body of a spine joint, the distal one of a limb)
      for (const auto& [target, sign] : {std::pair{b.body_b, -1.0}, std::pair{b.body_a, 1.0}}) {
        LoadSpec l;
        l.name = fmt::format("tone_{}_{}", name, target);
        l.loc = t.loc(r);
        l.target = target;
        l.moment = true;
        for (int k = 0; k < 3; ++k)
          l.component[static_cast<size_t>(k)] =
              DofMotion{MotionKind::None, "ub_constant_one", sign * Mg(k), t.loc(r)};
        spec_.loads.push_back(l);
      }
      for (int k = 0; k < 6; ++k) {
        BushingDofSpec& d = b.dof[static_cast<size_t>(k)];
        d.active = true;
        d.loc = t.loc(r);
        const Vec3 e = R.col(k % 3);
        const double Ia = inertiaAbout(b.body_a, c, e), Ib = inertiaAbout(b.body_b, c, e);
        const double I_red = Ia * Ib / (Ia + Ib);
        double k_lin = 0;
        if (kind == "spine") {
          static const char* dofs[6] = {"x", "y", "z", "rx", "ry", "rz"};
          const std::string cname = fmt::format("ub_{}_{}", name, dofs[k]);
          const LoadCurve lc =
              readCurve(fmt::format("joint_curves/{}_{}.csv", name, dofs[k]), cname,
                        k < 3 ? units::Quantity::Force : units::Quantity::Moment);
          d.curve = cname;
          // secant stiffness of the first piece on either side of zero (for the damping)
          const auto X = lc.x(), Y = lc.y();
          for (size_t i = 1; i < X.size(); ++i)
            if (X[i - 1] * X[i] <= 0 || X[i] == 0 || X[i - 1] == 0)
              k_lin = std::max(k_lin, (Y[i] - Y[i - 1]) / (X[i] - X[i - 1]));
          if (k >= 3) {  // the tone in parallel: the curve plus k_tone x
            std::vector<double> xs(X.begin(), X.end()), ys(Y.begin(), Y.end());
            for (size_t i = 0; i < xs.size(); ++i) ys[i] += k_tone * xs[i];
            const std::string tname = cname + "_toned";
            addCurve(tname, xs, ys, units::Quantity::Moment,
                     SourceLoc{file(fmt::format("joint_curves/{}_{}.csv", name, dofs[k])), 1, 1});
            d.curve = tname;
            k_lin += k_tone;
          }
        } else if (k < 3) {
          // the joint centre is held by a stiff numerical spring (a ball joint by penalty): 1 mm
          // under 1 kN; its frequency stays far above the body modes and its step far above the
          // neck's
          k_lin = 1e6;
          d.stiffness = k_lin;
        } else {
          // limb rotations: the postural tone alone (no passive joint data in our sources)
          k_lin = k_tone;
          d.stiffness = k_lin;
        }
        d.damping = 2.0 * o_.joint_damping_ratio *
                    std::sqrt(std::max(k_lin, 0.0) * (k < 3 ? m_red : I_red));
      }
      spec_.bushings.push_back(b);
    }
  }

  // --- seat, floor and sled ---------------------------------------------------------------------
  void readContacts() {
    const io::CsvTable t = io::CsvTable::read(file("contacts.csv"));
    for (size_t r = 0; r < t.rows(); ++r) {
      Ellipsoid e;
      e.name = t.text(r, "name");
      e.body = t.text(r, "body");
      e.surface = t.text(r, "surface");
      e.centre = point(t, r, "x_m", "y_m", "z_m");
      e.semi_axes = point(t, r, "a_x_m", "a_y_m", "a_z_m");
      e.loc = t.loc(r);
      if (e.surface != "pan" && e.surface != "back" && e.surface != "floor")
        throwInputError(e.loc, "contact ellipsoid", e.name,
                        fmt::format("unknown surface '{}'", e.surface), {}, "pan, back or floor");
      if (!findBody(e.body))
        throwInputError(e.loc, "contact ellipsoid", e.name,
                        fmt::format("body '{}' is unknown", e.body));
      ell_.push_back(e);
    }
  }
  const Ellipsoid& ellipsoid(const std::string& n) const {
    for (const auto& e : ell_)
      if (e.name == n) return e;
    throwInputError(o_.loc, "upper_body", "", fmt::format("contacts.csv has no ellipsoid '{}'", n));
  }

  struct Plane {
    Vec3 point, normal, u;
    std::array<double, 4> extent{};
    bool bounded = false;
  };

  void addSledAndSeat() {
    // pan: through the lowest pan ellipsoid point, front edge up by pan_angle_deg
    const double a = o_.pan_angle_deg * kRadPerDeg;
    const Vec3 np(-std::sin(a), 0.0, std::cos(a));
    double dp = std::numeric_limits<double>::infinity();
    for (const auto& e : ell_)
      if (e.surface == "pan") dp = std::min(dp, support(e.centre, e.semi_axes, np));
    // back: tangent to the upper-back and sacrum ellipsoids (normal (cos b, 0, sin b), b = recline)
    const Ellipsoid &ub = ellipsoid("upper_back"), &sa = ellipsoid("sacrum");
    auto nb = [](double b) { return Vec3(std::cos(b), 0.0, std::sin(b)); };
    auto f = [&](double b) {
      return support(ub.centre, ub.semi_axes, nb(b)) - support(sa.centre, sa.semi_axes, nb(b));
    };
    double lo = -0.5, hi = 1.0;  // rad
    if (f(lo) * f(hi) > 0)
      throwInputError(o_.loc, "upper_body", "",
                      "no seat-back plane touches both the upper back and the sacrum");
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (f(lo) * f(mid) <= 0 ? hi : lo) = mid;
    }
    back_recline_ = 0.5 * (lo + hi);
    const Vec3 nbk = nb(back_recline_);
    const double db = support(ub.centre, ub.semi_axes, nbk);
    // the pan-back edge (y = 0): np.p = dp, nbk.p = db in the x-z plane
    Eigen::Matrix2d M;
    M << np.x(), np.z(), nbk.x(), nbk.z();
    const Eigen::Vector2d xz = M.inverse() * Eigen::Vector2d(dp, db);
    const Vec3 edge(xz(0), 0.0, xz(1));
    pan_.point = back_.point = edge;
    pan_.normal = np;
    pan_.u = Vec3(std::cos(a), 0.0, std::sin(a));
    pan_.extent = {0.0, 0.6, -0.3, 0.3};  // 0.6 m deep, 0.6 m wide (geometric choice)
    pan_.bounded = true;
    back_.normal = nbk;
    back_.u = Vec3(-std::sin(back_recline_), 0.0, std::cos(back_recline_));
    back_.extent = {0.0, o_.back_height, -0.3, 0.3};
    back_.bounded = true;
    double dfl = std::numeric_limits<double>::infinity();
    for (const auto& e : ell_)
      if (e.surface == "floor") dfl = std::min(dfl, support(e.centre, e.semi_axes, Vec3::UnitZ()));
    floor_.point = Vec3(0.0, 0.0, dfl);
    floor_.normal = Vec3::UnitZ();
    floor_.u = Vec3::UnitX();

    // sled: a rigid body under the seat carrying the pan, back and floor
    BodySpec s;
    s.name = "sled";
    s.loc = o_.loc;
    s.mass = o_.sled_mass;
    s.inertia = Mat3::Identity() * (0.1 * o_.sled_mass);  // kg m^2 (its rotations are held)
    s.position = edge + Vec3(0.2, 0.0, -0.15);
    // picture: the pan, back and floor surfaces as rectangles (two triangles each)
    auto quad = [&](const Vec3& p0, const Vec3& u, const Vec3& w, const std::array<double, 4>& e) {
      const int n0 = static_cast<int>(s.mesh_vertices.size());
      for (const auto& [cu, cw] : {std::pair{e[0], e[2]}, std::pair{e[1], e[2]},
                                   std::pair{e[1], e[3]}, std::pair{e[0], e[3]}})
        s.mesh_vertices.push_back(p0 + cu * u + cw * w);
      s.mesh_triangles.push_back({n0, n0 + 1, n0 + 2});
      s.mesh_triangles.push_back({n0, n0 + 2, n0 + 3});
    };
    quad(pan_.point, pan_.u, pan_.normal.cross(pan_.u), pan_.extent);
    quad(back_.point, back_.u, back_.normal.cross(back_.u), back_.extent);
    quad(Vec3(edge.x(), 0.0, dfl), Vec3::UnitX(), Vec3::UnitY(), {0.0, 1.1, -0.3, 0.3});
    spec_.bodies.push_back(s);
    addSite("sled_cg", "sled", s.position, o_.loc);

    double occupant = 0;
    for (const auto& b : spec_.bodies)
      if (b.name != "sled") occupant += b.mass;
    occupant_mass_ = occupant;
    if (o_.sled == "prescribed") {
      MotionSpec m;
      m.name = "sled_drive";
      m.loc = o_.loc;
      m.target = "sled";
      m.others_fixed = true;
      m.dof[0] = DofMotion{MotionKind::Acceleration, o_.pulse, 1.0, o_.loc};
      spec_.motions.push_back(m);
      return;
    }
    // slope sled: the scenario's frame is the rails' frame (x along the rails, forward = uphill;
    // the seat is mounted parallel to them), so gravity has a rearward component g sin(slope). The
    // sled is released at rest a distance s = h / sin(slope) up the rails, h = dv^2 / (2 g)
    // (frictionless: it meets the absorber with dv), at the time that puts that instant at t = 0.
    const Vec3 gv = spec_.simulation.gravity;
    const double gmag = gv.norm(), th = std::atan2(-gv.x(), -gv.z());
    if (!(gv.x() < 0) || std::abs(gv.y()) > 1e-9 * gmag)
      throwInputError(
          spec_.simulation.loc, "simulation", "",
          "a slope sled runs in the rails' frame: gravity needs a rearward (-x) component",
          fmt::format("gravity = [{}, {}, {}]", gv.x(), gv.y(), gv.z()),
          fmt::format("[-g sin(slope), 0, -g cos(slope)], for {} deg: [{:.4f}, 0.0, {:.4f}]",
                      o_.slope_deg, -9.81 * std::sin(o_.slope_deg * kRadPerDeg),
                      -9.81 * std::cos(o_.slope_deg * kRadPerDeg)));
    if (std::abs(th - o_.slope_deg * kRadPerDeg) > 1e-3)
      throwInputError(o_.loc, "upper_body", "",
                      fmt::format("slope_deg = {} does not match the slope of the gravity vector",
                                  o_.slope_deg),
                      fmt::format("{:.3f} deg", th / kRadPerDeg), "the same slope in both");
    const Vec3 d = -Vec3::UnitX();  // down the rails
    const double h = o_.delta_v * o_.delta_v / (2.0 * gmag), s_rail = h / std::sin(th);
    release_ = -std::sqrt(2.0 * s_rail / (gmag * std::sin(th)));
    if (spec_.simulation.start_time > release_ - 0.2)
      throwInputError(spec_.simulation.loc, "simulation", "",
                      fmt::format("start_time must leave the occupant time to settle before the "
                                  "slope-sled release at {:.4f} s",
                                  release_),
                      fmt::format("{}", spec_.simulation.start_time),
                      fmt::format("<= {:.3f} (0.2 s of settling at least)", release_ - 0.2));
    if (spec_.simulation.settle_end == 0.0)
      spec_.simulation.settle_end = release_;  // settling ends at the release
    MotionSpec hold;
    hold.name = "sled_hold";
    hold.loc = o_.loc;
    hold.target = "sled";
    hold.others_fixed = true;
    hold.until = release_;
    spec_.motions.push_back(hold);
    // rails: a bushing that holds every DOF but the travel along the rails (stiff numerical
    // springs)
    BushingSpec rail;
    rail.name = "sled_rails";
    rail.loc = o_.loc;
    rail.body_a = "ground";
    rail.body_b = "sled";
    rail.position = s.position;
    Mat3 R;
    R.col(0) = d;
    R.col(1) = Vec3::UnitY();
    R.col(2) = d.cross(Vec3::UnitY());
    rail.orientation = Quat(R).normalized();
    for (int k = 1; k < 6; ++k) {
      BushingDofSpec& q = rail.dof[static_cast<size_t>(k)];
      q.active = true;
      q.loc = o_.loc;
      q.stiffness = k < 3 ? 1e7 : 1e6;
      q.damping = 2.0 * std::sqrt(q.stiffness * (k < 3 ? o_.sled_mass : s.inertia(0, 0)));
    }
    spec_.bushings.push_back(rail);
    // energy absorber at the end of the rails: the general nonlinear spring of eq 8, compression
    // only, linear loading k, hysteretic unloading (stiffness 100 k) to zero force, so the energy
    // is absorbed and the sled does not rebound; k gives the
    // peak deceleration absorber_peak_g for the whole sled + occupant mass at dv (a = dv sqrt(k/M))
    const double M_total = o_.sled_mass + occupant;
    const double apk = o_.absorber_peak_g * units::kStandardGravity;
    absorber_k_ = M_total * (apk / o_.delta_v) * (apk / o_.delta_v);
    const double L0 = 0.3;  // m, free length of the absorber element (geometry only)
    addSite("sled_bumper", "sled", s.position, o_.loc);
    addSite("absorber_end", "ground", s.position + (s_rail + L0) * d, o_.loc);
    addCurve("ub_absorber_f", {-1.0, 0.0, 1.0}, {-absorber_k_, 0.0, 0.0}, units::Quantity::Force,
             o_.loc);
    addCurve("ub_absorber_unload", {-1.0, 0.0, 1.0}, {0.0, 0.0, 0.0}, units::Quantity::Force,
             o_.loc);
    GeneralSpringSpec ab;
    ab.name = "absorber";
    ab.loc = o_.loc;
    ab.path = {PointRef{"sled_bumper", o_.loc}, PointRef{"absorber_end", o_.loc}};
    ab.f = "ub_absorber_f";
    ab.f_unload = "ub_absorber_unload";
    ab.hysteresis = true;
    ab.K_unload =
        100.0 * absorber_k_;  // unloads almost vertically to f_unload = 0: the energy is absorbed
    ab.rest_length = L0;
    spec_.general_springs.push_back(ab);
  }

  void addContacts() {
    const LoadCurve law =
        readCurve("soft_tissue_force.csv", "ub_soft_tissue", units::Quantity::Force);
    (void)law;
    for (const auto& e : ell_) {
      const Plane& p = e.surface == "pan" ? pan_ : e.surface == "back" ? back_ : floor_;
      EllipsoidContactSpec c;
      c.name = fmt::format("contact_{}", e.name);
      c.loc = e.loc;
      c.ellipsoid_body = e.body;
      c.centre = e.centre;
      c.semi_axes = e.semi_axes;
      c.plane_body = "sled";
      c.plane_point = p.point;
      c.plane_normal = p.normal;
      c.plane_u = p.u;
      c.bounded = p.bounded;
      c.extent = p.extent;
      c.curve = "ub_soft_tissue";
      c.damping_ratio = o_.contact_damping;
      c.friction = o_.friction > 0 ? "spring" : "none";
      c.mu_static = c.mu_dynamic = o_.friction;
      spec_.ellipsoid_contacts.push_back(c);
      (e.surface == "pan"    ? pan_contacts_
       : e.surface == "back" ? back_contacts_
                             : floor_contacts_)
          .push_back(c.name);
    }
  }

  // --- channels (README)
  // --------------------------------------------------------------------------
  void channel(ChannelSpec c) {
    c.loc = o_.loc;
    spec_.channels.push_back(std::move(c));
  }
  void addChannels() {
    auto kin = [&](const std::string& name, ChannelKind k, const std::string& pt,
                   const std::string& frame, const std::string& comp) {
      ChannelSpec c;
      c.name = name;
      c.kind = k;
      c.point = pt;
      c.frame = frame;
      c.component = comp;
      channel(c);
    };
    kin("sternum_ax", ChannelKind::Acceleration, "sternum_mid", "thorax", "x");
    kin("sternum_az", ChannelKind::Acceleration, "sternum_mid", "thorax", "z");
    kin("sled_ax", ChannelKind::Acceleration, "sled_cg", "global", "x");
    kin("sled_vx", ChannelKind::Velocity, "sled_cg", "global", "x");
    kin("pelvis_x", ChannelKind::Displacement, "H_point", "global", "x");
    kin("pelvis_z", ChannelKind::Displacement, "H_point", "global", "z");
    for (const auto& [name, body] :
         {std::pair{"t1_rot", "thorax"}, std::pair{"pelvis_rot", "pelvis"}}) {
      ChannelSpec c;
      c.name = name;
      c.kind = ChannelKind::Angle;
      c.body = body;
      c.frame = "global";
      c.component = "y";
      c.scale = -1.0;
      channel(c);
    }
    // the seat's forces on the occupant (global), summed over the contacts of each surface
    for (const auto& [surface, ids] :
         {std::pair{"seat_back", back_contacts_}, std::pair{"seat_pan", pan_contacts_},
          std::pair{"floor", floor_contacts_}}) {
      for (const auto& [q, suffix] :
           {std::pair{"fx", "_fx"}, std::pair{"fz", "_fz"}, std::pair{"force", "_normal"}}) {
        ChannelSpec c;
        c.name = std::string(surface) + suffix;
        c.kind = ChannelKind::ElementSum;
        c.elements = ids;
        c.quantity = q;
        channel(c);
      }
    }
    if (o_.sled == "slope") {
      ChannelSpec c;
      c.name = "absorber_force";
      c.kind = ChannelKind::Element;
      c.element = "absorber";
      c.quantity = "force";
      c.scale = -1.0;  // compression positive
      channel(c);
    }
  }

  const UpperBodyOptions& o_;
  Spec& spec_;
  std::map<std::string, double> mass_;
  std::map<std::string, Vec3> landmark_, joint_;
  std::vector<Ellipsoid> ell_;
  Plane pan_, back_, floor_;
  std::vector<std::string> pan_contacts_, back_contacts_, floor_contacts_;
  double back_recline_ = 0, release_ = 0, absorber_k_ = 0, occupant_mass_ = 0;
};

}  // namespace

UpperBodyOptions readUpperBodyOptions(io::TableReader& r) {
  UpperBodyOptions o;
  o.loc = r.loc();
  o.data_dir = r.optPath("data_dir")
                   .value_or(fs::path(NECKSIM_SOURCE_DIR) / "data" / "human" / "upper_body");
  if (!fs::exists(o.data_dir / "segments.csv"))
    r.fail("data_dir",
           "does not hold the upper-body tables (segments.csv, joints.csv, contacts.csv, ...)",
           o.data_dir.string());
  o.sled = r.choice("sled", {"prescribed", "slope"}, "prescribed");
  if (o.sled == "prescribed") {
    if (!r.has("pulse"))
      r.fail("sled", "\"prescribed\" needs 'pulse' (the name of a sled x acceleration [[curve]])",
             "\"prescribed\"");
    o.pulse = r.string("pulse");
  }
  o.slope_deg = r.number("slope_deg", 10.0, io::Range{0.0, 45.0, true, false});
  o.delta_v = r.number("delta_v", 8.0 / 3.6, io::Range::positive());
  o.absorber_peak_g = r.number("absorber_peak_g", 3.6, io::Range::positive());
  o.sled_mass = r.number("sled_mass", 200.0, io::Range::positive());
  o.pan_angle_deg = r.number("pan_angle_deg", 0.0, io::Range::closed(-20.0, 30.0));
  o.back_height = r.number("back_height", 0.6, io::Range::positive());
  o.friction = r.number("friction", 0.3, io::Range::closed(0.0, 2.0));
  o.contact_damping = r.number("contact_damping", 0.3, io::Range::closed(0.0, 2.0));
  o.posture_sag_rad = r.number("posture_sag_rad", 0.1, io::Range::positive());
  o.joint_damping_ratio = r.number("joint_damping_ratio", 1.0, io::Range::nonNegative());
  o.channels = r.boolean("channels", true);
  return o;
}

void buildUpperBody(const UpperBodyOptions& opt, Spec& spec) {
  Builder(opt, spec).build();
}

void registerUpperBodyBuilder() {
  io::registerScenarioBuilder("upper_body", [](io::TableReader& r, Spec& spec) {
    buildUpperBody(readUpperBodyOptions(r), spec);
  });
}

}  // namespace necksim::human
