#include "human/head_neck.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

#include "core/nnls.hpp"
#include "forces/laws/hill.hpp"
#include "human/fe_discs.hpp"
#include "human/solid_muscles.hpp"
#include "io/csv_table.hpp"
#include "io/curve_reader.hpp"
#include "io/scenario_reader.hpp"

namespace necksim::human {
namespace {

namespace fs = std::filesystem;

// Bodies from head to thorax; motion segment "Cn-Cm" joins consecutive entries.
const std::vector<std::string> kBodies = {"head", "C1", "C2", "C3",    "C4",
                                          "C5",   "C6", "C7", "thorax"};
const std::vector<std::string> kLevels = {"C0-C1", "C1-C2", "C2-C3", "C3-C4",
                                          "C4-C5", "C5-C6", "C6-C7", "C7-T1"};

std::string dataFile(const HeadNeckOptions& o, const std::string& rel) {
  return (o.data_dir / rel).string();
}

Mat3 frameMatrix(const io::CsvTable& t, size_t row) {
  Mat3 R;
  R << t.number(row, "R11"), t.number(row, "R12"), t.number(row, "R13"), t.number(row, "R21"),
      t.number(row, "R22"), t.number(row, "R23"), t.number(row, "R31"), t.number(row, "R32"),
      t.number(row, "R33");
  if ((R.transpose() * R - Mat3::Identity()).norm() > 1e-5 || R.determinant() < 0)
    throwInputError(t.loc(row), "frame", t.text(row, "frame"), "is not a rotation matrix");
  // re-orthonormalise the 7-digit table values so that the body frame is exactly orthonormal
  Eigen::JacobiSVD<Mat3> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

Vec3 point(const io::CsvTable& t, size_t row, const std::string& x, const std::string& y,
           const std::string& z) {
  return {t.number(row, x), t.number(row, y), t.number(row, z)};
}

// Which bodies and levels the options select.
struct Selection {
  std::set<std::string> bodies;
  std::set<std::string> levels;
  [[nodiscard]] bool has(const std::string& b) const { return bodies.count(b) > 0; }
};

Selection select(const HeadNeckOptions& o) {
  Selection s;
  if (o.levels.empty()) {
    s.bodies.insert(kBodies.begin(), kBodies.end());
    s.levels.insert(kLevels.begin(), kLevels.end());
    return s;
  }
  for (const auto& lv : o.levels) {
    auto it = std::find(kLevels.begin(), kLevels.end(), lv);
    if (it == kLevels.end())
      throwInputError(o.loc, "head_neck", "", fmt::format("unknown motion segment '{}'", lv), {},
                      "one of C0-C1 ... C7-T1");
    const size_t i = static_cast<size_t>(it - kLevels.begin());
    s.levels.insert(lv);
    s.bodies.insert(kBodies[i]);
    s.bodies.insert(kBodies[i + 1]);
  }
  return s;
}

class Builder {
 public:
  Builder(const HeadNeckOptions& o, Spec& spec) : o_(o), spec_(spec), sel_(select(o)) {}

  void build() {
    readPose();
    addBodies();
    addLandmarks();
    addJoints();
    if (o_.discs == "fe") {
      std::vector<std::string> disc_levels;
      for (const auto& lv : kLevels)
        if (sel_.levels.count(lv) && lv != "C0-C1" && lv != "C1-C2") disc_levels.push_back(lv);
      buildFeDiscs(o_, disc_levels, spec_);
    }
    addLigaments();
    if (o_.facets) addFacets();
    if (o_.muscles) addMuscles();
    if (o_.muscles && o_.muscle_model == "solid") {
      // the base model: the same muscle lines, as passive solids instead of Hill elements
      std::vector<MusclePathPoints> paths;
      for (size_t i = 0; i < spec_.muscles.size(); ++i)
        paths.push_back({spec_.muscles[i].name, spec_.muscles[i].group, spec_.muscles[i].side,
                         muscle_points_[i]});
      spec_.muscles.clear();
      muscle_by_group_side_.clear();  // no Hill muscle channels
      buildSolidMuscles(o_, paths, spec_);
    }
    if (o_.muscles && o_.muscle_model != "solid") applyDominantGroups();
    if (o_.muscles && o_.postural) solvePosturalActivation();
    if (o_.channels) addChannels();
  }

 private:
  // --- posture -----------------------------------------------------------------------------
  // The head may be re-posed about the C0-C1 joint centre (extension positive: a rotation about
  // -y, since +y (left) rotations flex); everything on the head moves with it.
  void readPose() {
    const io::CsvTable joints = io::CsvTable::read(dataFile(o_, "joints.csv"));
    for (size_t r = 0; r < joints.rows(); ++r) {
      joint_centre_[joints.text(r, "joint")] = point(joints, r, "x_m", "y_m", "z_m");
      if (joints.text(r, "joint") == "C0-C1") oc_ = point(joints, r, "x_m", "y_m", "z_m");
    }
    head_rot_ =
        Eigen::AngleAxisd(-o_.head_extension_deg * kRadPerDeg, Vec3::UnitY()).toRotationMatrix();
  }
  [[nodiscard]] Vec3 pose(const std::string& body, const Vec3& p) const {
    return body == "head" ? Vec3(oc_ + head_rot_ * (p - oc_)) : p;
  }

  // --- bodies ---------------------------------------------------------------------------------
  void addBodies() {
    const io::CsvTable bodies = io::CsvTable::read(dataFile(o_, "bodies.csv"));
    const io::CsvTable frames = io::CsvTable::read(dataFile(o_, "frames.csv"));
    // head: anatomical frame (Frankfort); thorax: the T1 anatomical frame; vertebrae: body frames
    std::map<std::string, Mat3> frame;
    for (size_t r = 0; r < frames.rows(); ++r) {
      const std::string f = frames.text(r, "frame");
      const std::string b = frames.text(r, "body");
      if (f == "head_anatomical" || f == "T1_anatomical" ||
          (f == "body_" + b && b != "head" && b != "thorax"))
        frame[b] = frameMatrix(frames, r);
    }
    for (size_t r = 0; r < bodies.rows(); ++r) {
      const std::string name = bodies.text(r, "name");
      if (!sel_.has(name)) continue;
      BodySpec b;
      b.name = name;
      b.loc = bodies.loc(r);
      b.mass = bodies.number(r, "mass_kg");
      Mat3 Ig;
      const double ixy = bodies.number(r, "Ixy_kgm2"), ixz = bodies.number(r, "Ixz_kgm2"),
                   iyz = bodies.number(r, "Iyz_kgm2");
      Ig << bodies.number(r, "Ixx_kgm2"), ixy, ixz, ixy, bodies.number(r, "Iyy_kgm2"), iyz, ixz,
          iyz, bodies.number(r, "Izz_kgm2");
      auto it = frame.find(name);
      if (it == frame.end())
        throwInputError(bodies.loc(r), "body", name, "has no frame in frames.csv");
      Mat3 R = it->second;
      if (name == "head") {
        R = head_rot_ * R;
        Ig = head_rot_ * Ig * head_rot_.transpose();
      }
      b.position = pose(name, point(bodies, r, "cg_x_m", "cg_y_m", "cg_z_m"));
      b.orientation = Quat(R).normalized();
      b.inertia = R.transpose() * Ig * R;  // tensor in body axes
      b.inertia = 0.5 * (b.inertia + b.inertia.transpose()).eval();
      const fs::path mesh = o_.data_dir / "meshes" / (name + ".obj");
      if (fs::exists(mesh)) {
        b.mesh_file = mesh.string();
        if (name == "head") {  // the file is in the seated posture: apply the head's re-pose
          b.mesh_rotation = head_rot_;
          b.mesh_translation = oc_ - head_rot_ * oc_;
        }
      }
      spec_.bodies.push_back(b);
    }
  }

  void addSite(const std::string& name, const std::string& body, const Vec3& global,
               const SourceLoc& loc) {
    SiteSpec s;
    s.name = name;
    s.loc = loc;
    s.body = body;
    const BodySpec* b = findBody(body);
    s.position = b->orientation.conjugate() * (global - b->position);
    spec_.sites.push_back(s);
  }
  const BodySpec* findBody(const std::string& name) const {
    for (const auto& b : spec_.bodies)
      if (b.name == name) return &b;
    return nullptr;
  }

  void addLandmarks() {
    const io::CsvTable lm = io::CsvTable::read(dataFile(o_, "landmarks.csv"));
    for (size_t r = 0; r < lm.rows(); ++r) {
      const std::string body = lm.text(r, "body");
      if (!sel_.has(body)) continue;
      const std::string name = lm.text(r, "name");
      const Vec3 p = pose(body, point(lm, r, "x_m", "y_m", "z_m"));
      addSite(name, body, p, lm.loc(r));
      landmark_[name] = p;
      if (lm.hasColumn("nx") && !lm.text(r, "nx").empty()) {
        Vec3 n = point(lm, r, "nx", "ny", "nz");
        if (body == "head") n = head_rot_ * n;
        normal_[name] = n.normalized();
      }
    }
  }

  // --- joints: lumped discs and upper cervical joints ------------------------------------------
  void addCurveFromFile(const std::string& name, const std::string& rel, units::Quantity q,
                        const SourceLoc& requested) {
    if (curve_names_.count(name)) return;
    io::CurveFileRequest req;
    req.path = dataFile(o_, rel);
    req.format = "csv";
    req.name = name;
    req.requested_at = requested;
    CurveSpec c;
    c.name = name;
    c.loc = SourceLoc{req.path, 1, 1};
    c.quantity = q;
    c.curve = io::readCurveFile(req);
    spec_.curves.push_back(std::move(c));
    curve_names_.insert(name);
  }
  void addCurvePoints(const std::string& name, std::vector<double> x, std::vector<double> y,
                      units::Quantity q, const SourceLoc& loc) {
    CurveSpec c;
    c.name = name;
    c.loc = loc;
    c.quantity = q;
    c.curve = LoadCurve::fromPoints(std::move(x), std::move(y), name, loc);
    spec_.curves.push_back(std::move(c));
    curve_names_.insert(name);
  }

  // Reduced inertia of the joint's two bodies about the joint axis `e` through `c` (each about the
  // axis, combined as I_a I_b / (I_a + I_b)): with it, a damping ratio is a fraction of the
  // critical damping of the joint's own mode (the two bodies rocking against each other), which
  // keeps that mode damped without overdamping it. The thorax counts as infinitely heavy.
  double bodyInertia(const std::string& name, const Vec3& c, const Vec3& e) const {
    const BodySpec* b = findBody(name);
    const Mat3 R = b->orientation.toRotationMatrix();
    const Mat3 Iw = R * b->inertia * R.transpose();
    const Vec3 r = b->position - c;
    return e.dot(Iw * e) + b->mass * (r - r.dot(e) * e).squaredNorm();
  }
  double reducedInertia(const std::string& upper, const std::string& lower, const Vec3& c,
                        const Vec3& e) const {
    const double Iu = bodyInertia(upper, c, e);
    if (lower == "thorax") return Iu;
    const double Il = bodyInertia(lower, c, e);
    return Iu * Il / (Iu + Il);
  }
  double reducedMass(const std::string& upper, const std::string& lower) const {
    const double mu = findBody(upper)->mass;
    if (lower == "thorax") return mu;
    const double ml = findBody(lower)->mass;
    return mu * ml / (mu + ml);
  }

  void addJoints() {
    const io::CsvTable joints = io::CsvTable::read(dataFile(o_, "joints.csv"));
    const io::CsvTable trans =
        io::CsvTable::read(dataFile(o_, "mechanics/joints/translational_stiffness.csv"));
    const io::CsvTable plates = io::CsvTable::read(dataFile(o_, "endplates.csv"));
    std::map<std::string, double> k_trans;
    for (size_t r = 0; r < trans.rows(); ++r)
      k_trans[trans.text(r, "dof")] = trans.number(r, "stiffness");
    auto ktr = [&](const std::string& k) {
      auto it = k_trans.find(k);
      if (it == k_trans.end())
        throwInputError(SourceLoc{trans.path(), 1, 1}, "data table", trans.path(),
                        fmt::format("has no row '{}'", k));
      return it->second;
    };
    std::map<std::string, Vec3> plate_normal;
    for (size_t r = 0; r < plates.rows(); ++r)
      plate_normal[plates.text(r, "vertebra") + "_" + plates.text(r, "plate")] =
          point(plates, r, "nx", "ny", "nz").normalized();
    std::map<std::string, Vec3> centre;
    for (size_t r = 0; r < joints.rows(); ++r)
      centre[joints.text(r, "joint")] = point(joints, r, "x_m", "y_m", "z_m");

    for (size_t r = 0; r < joints.rows(); ++r) {
      const std::string level = joints.text(r, "joint");
      if (!sel_.levels.count(level)) continue;
      // FE discs replace the lumped disc bushings (C0-C1 and C1-C2 have no disc: they keep theirs)
      if (o_.discs == "fe" && level != "C0-C1" && level != "C1-C2") continue;
      const std::string upper = joints.text(r, "upper_body"), lower = joints.text(r, "lower_body");
      const Vec3 c = point(joints, r, "x_m", "y_m", "z_m");  // C0-C1: the pivot of any head re-pose
      // joint axes: z along the spine (mean of the facing endplate normals for discs; the C1-C2 to
      // C0-C1 line for the upper joints), y lateral (left), x anterior
      Vec3 z;
      const std::string lower_v = lower == "thorax" ? "T1" : lower;
      if (plate_normal.count(lower_v + "_superior") && plate_normal.count(upper + "_inferior"))
        z = (plate_normal[lower_v + "_superior"] - plate_normal[upper + "_inferior"]).normalized();
      else
        z = (centre["C0-C1"] - centre["C1-C2"]).normalized();
      Vec3 y = Vec3::UnitY() - z.dot(Vec3::UnitY()) * z;
      y.normalize();
      const Vec3 x = y.cross(z);
      Mat3 R;
      R.col(0) = x;
      R.col(1) = y;
      R.col(2) = z;
      BushingSpec b;
      b.name = fmt::format("bushing_{}", level);
      b.loc = joints.loc(r);
      b.body_a = lower;
      b.body_b = upper;
      b.position = c;
      b.orientation = Quat(R).normalized();
      // rotational curves (flexion/extension about y, lateral bending about x, axial rotation
      // about z) from mechanics/joints/<set>_<level>_<FE|LB|AR>.csv (sign: + = flexion / left);
      // set "none" leaves the rotations free (ligaments and facets alone, for the calibration)
      const double I_fe = reducedInertia(upper, lower, c, y),
                   I_lb = reducedInertia(upper, lower, c, x),
                   I_ar = reducedInertia(upper, lower, c, z);
      const double m_above = reducedMass(upper, lower);
      if (o_.joint_curves != "none") {
        for (const auto& [dofname, axis, sign, inertia] :
             {std::tuple{"FE", 4, 1.0, I_fe}, std::tuple{"LB", 3, -1.0, I_lb},
              std::tuple{"AR", 5, 1.0, I_ar}}) {
          const std::string rel =
              fmt::format("mechanics/joints/{}_{}_{}.csv", o_.joint_curves, level, dofname);
          const std::string cname = fmt::format("hn_{}_{}_{}", o_.joint_curves, level, dofname);
          if (!fs::exists(dataFile(o_, rel)))
            throwInputError(o_.loc, "head_neck", "",
                            fmt::format("joint_curves = \"{}\" has no {} curve for {}",
                                        o_.joint_curves, dofname, level),
                            dataFile(o_, rel), "an existing file");
          io::CurveFileRequest req;
          req.path = dataFile(o_, rel);
          req.name = cname;
          req.requested_at = o_.loc;
          const LoadCurve raw = io::readCurveFile(req);
          // lateral bending to the left (data +) is a rotation about -x: mirror the curve
          std::vector<double> xs, ys;
          const auto X = raw.x(), Y = raw.y();
          for (size_t k = 0; k < X.size(); ++k) {
            const size_t kk = sign > 0 ? k : X.size() - 1 - k;
            xs.push_back(sign * X[kk]);
            ys.push_back(sign * Y[kk]);
          }
          addCurvePoints(cname, xs, ys, units::Quantity::Moment, SourceLoc{req.path, 1, 1});
          BushingDofSpec& d = b.dof[static_cast<size_t>(axis)];
          d.active = true;
          d.curve = cname;
          d.loc = SourceLoc{req.path, 1, 1};
          // damping: a fraction of critical for the secant stiffness at 1 N m and the two bodies
          const LoadCurve lc = LoadCurve::fromPoints(xs, ys, cname, {});
          double k_sec = 0;
          for (double mm : {1.0, -1.0}) {
            // rotation where |moment| reaches 1 N m on this branch
            const auto XX = lc.x(), YY = lc.y();
            for (size_t k = 1; k < XX.size(); ++k)
              if ((YY[k] - mm) * (YY[k - 1] - mm) <= 0 && YY[k] != YY[k - 1]) {
                const double th =
                    XX[k - 1] + (mm - YY[k - 1]) * (XX[k] - XX[k - 1]) / (YY[k] - YY[k - 1]);
                if (th != 0) k_sec = std::max(k_sec, mm / th);
              }
          }
          d.damping = 2.0 * o_.joint_damping_ratio * std::sqrt(std::max(k_sec, 0.0) * inertia);
        }
      }
      // translations: anterior-posterior shear from the C6-C7 motion-segment shear tests
      // (data/literature/c6c7_shear_mean_curves.csv, mean loading curves at 10 mm/s, to 1 mm, then
      // linear with the last slope), lateral shear with the posterior curve (no lateral data),
      // axial compression/tension from the VIVA+ thoracic joints
      // (mechanics/joints/translational_stiffness.csv, which Panjabi et al. 1976's thoracic medians
      // match; no cervical data); used at every level.
      if (!curve_names_.count("hn_shear_x"))
        addShearCurves(ktr("axial_compression"), ktr("axial_tension"), trans);
      for (const auto& [axis, cname, k] :
           {std::tuple{0, std::string("hn_shear_x"), shear_k_},
            std::tuple{1, std::string("hn_shear_y"), shear_k_},
            std::tuple{2, std::string("hn_translation_axial"), ktr("axial_compression")}}) {
        BushingDofSpec& d = b.dof[static_cast<size_t>(axis)];
        d.active = true;
        d.curve = cname;
        d.loc = SourceLoc{trans.path(), 1, 1};
        d.damping = 2.0 * o_.joint_damping_ratio * std::sqrt(k * m_above);
      }
      spec_.bushings.push_back(b);
    }
  }

  void addShearCurves(double k_comp, double k_tens, const io::CsvTable& trans) {
    const std::string path =
        std::string(NECKSIM_SOURCE_DIR) + "/data/literature/c6c7_shear_mean_curves.csv";
    const io::CsvTable sh = io::CsvTable::read(path);
    std::vector<std::pair<double, double>> ant{{0.0, 0.0}}, pos{{0.0, 0.0}};
    for (size_t r = 0; r < sh.rows(); ++r) {
      if (std::abs(sh.number(r, "displacement_rate_m_per_s") - 0.01) > 1e-9) continue;
      auto& v = sh.text(r, "shear_direction") == "anterior" ? ant : pos;
      v.emplace_back(sh.number(r, "displacement_m"), sh.number(r, "force_mean_N"));
    }
    std::sort(ant.begin(), ant.end());
    std::sort(pos.begin(), pos.end());
    if (ant.size() < 3 || pos.size() < 3)
      throwInputError(SourceLoc{path, 1, 1}, "data table", path, "has no 10 mm/s shear curves");
    std::vector<double> x, y;
    for (auto it = pos.rbegin(); it != pos.rend(); ++it)
      if (it->first > 0) {
        x.push_back(-it->first);
        y.push_back(-it->second);
      }
    for (const auto& [d, f] : ant) {
      x.push_back(d);
      y.push_back(f);
    }
    addCurvePoints("hn_shear_x", x, y, units::Quantity::Force, sh.loc(0));
    // lateral: the posterior branch on both sides (the softer one; no lateral data)
    std::vector<double> xl, yl;
    for (auto it = pos.rbegin(); it != pos.rend(); ++it)
      if (it->first > 0) {
        xl.push_back(-it->first);
        yl.push_back(-it->second);
      }
    for (const auto& [d, f] : pos) {
      xl.push_back(d);
      yl.push_back(f);
    }
    addCurvePoints("hn_shear_y", xl, yl, units::Quantity::Force, sh.loc(0));
    shear_k_ = pos.back().second / pos.back().first;  // secant, for the damping
    const double dd = 0.01;
    addCurvePoints("hn_translation_axial", {-dd, 0.0, dd}, {-k_comp * dd, 0.0, k_tens * dd},
                   units::Quantity::Force, SourceLoc{trans.path(), 1, 1});
  }

  // --- ligaments ---------------------------------------------------------------------------
  void addLigaments() {
    const io::CsvTable geo = io::CsvTable::read(dataFile(o_, "ligaments_geometry.csv"));
    const io::CsvTable sub = io::CsvTable::read(dataFile(o_, "mechanics/ligament_properties.csv"));
    const io::CsvTable upper =
        io::CsvTable::read(dataFile(o_, "mechanics/upper_cervical_ligaments.csv"));
    auto subRow = [&](const std::string& type, const std::string& levels) -> int {
      for (size_t r = 0; r < sub.rows(); ++r)
        if (sub.text(r, "type") == type && sub.text(r, "levels") == levels)
          return static_cast<int>(r);
      return -1;
    };
    for (size_t r = 0; r < geo.rows(); ++r) {
      const std::string a = geo.text(r, "body_a"), b = geo.text(r, "body_b");
      if (!sel_.has(a) || !sel_.has(b)) continue;
      const std::string id = geo.text(r, "id"), type = geo.text(r, "ligament"),
                        level = geo.text(r, "level");
      // curve: subaxial types by level group (C2-C5 / C5-T1, else C2-T1); upper cervical by type
      std::string curve_file, cname;
      double d_fail = 0;
      const bool upper_level = level == "C0-C1" || level == "C1-C2" || level == "C0-C2";
      if (!upper_level) {
        const bool high = level == "C2-C3" || level == "C3-C4" || level == "C4-C5";
        int row = subRow(type, high ? "C2-C5" : "C5-T1");
        if (row < 0) row = subRow(type, "C2-T1");
        if (row < 0)
          throwInputError(
              geo.loc(r), "ligament", id,
              fmt::format("no properties for type {} in ligament_properties.csv", type));
        curve_file = sub.text(static_cast<size_t>(row), "curve_file");
        d_fail = sub.number(static_cast<size_t>(row), "failure_deflection_m");
      } else {
        const std::string key = type == "CL" ? (level == "C0-C1" ? "CL_C0C1" : "CL_C1C2") : type;
        size_t row = upper.rows();
        for (size_t k = 0; k < upper.rows(); ++k)
          if (upper.text(k, "type") == key) row = k;
        if (row == upper.rows())
          throwInputError(geo.loc(r), "ligament", id,
                          fmt::format("no properties for {} in upper_cervical_ligaments.csv", key));
        curve_file = upper.text(row, "curve_file");
        d_fail = upper.number(row, "failure_deflection_m");
      }
      cname = "hn_lig_" + fs::path(curve_file).stem().string();
      addCurveFromFile(cname, "mechanics/" + curve_file, units::Quantity::Force, geo.loc(r));
      const std::string sa = id + ":a", sb = id + ":b";
      const Vec3 pa = pose(a, point(geo, r, "ax_m", "ay_m", "az_m")),
                 pb = pose(b, point(geo, r, "bx_m", "by_m", "bz_m"));
      addSite(sa, a, pa, geo.loc(r));
      addSite(sb, b, pb, geo.loc(r));
      LigamentSpec l;
      l.name = id;
      l.loc = geo.loc(r);
      l.path = {PointRef{sa, geo.loc(r)}, PointRef{sb, geo.loc(r)}};
      l.curve = cname;
      l.type = type;
      l.scale = o_.ligament_scale;
      l.rate = "none";
      if (o_.ligament_rate == "vivaplus") addRateFactor(l, type, level, (pb - pa).norm());
      if (o_.ligament_slack == "neutral_zone") l.slack = neutralZoneSlack(level, a, pa, b, pb);
      l.failure = o_.ligament_failure;
      l.failure_deflection = d_fail;
      // force falls to zero over a quarter of the failure deflection (choice:
      // docs/model/mechanics.md)
      l.failure_softening = 0.25 * d_fail;
      spec_.ligaments.push_back(l);
      ligament_ids_.push_back(id);
    }
  }

  // Strain-rate factor of the ligament force: the peak-stress factors of the VIVA+ rate-dependent
  // ligament curves (mechanics/rate_factors_vivaplus.csv: factor 1 at the reference rate, the
  // tabulated factors at 40x and 300x it; held beyond; 1 for shortening), as a multiplier of the
  // deflection rate (strain rate x rest length). Types without VIVA+ data (ISL and the upper
  // cervical ligaments) keep the quasi-static curve.
  void addRateFactor(LigamentSpec& l, const std::string& type, const std::string& level,
                     double L0) {
    if (rate_.rows() == 0)
      rate_ = io::CsvTable::read(dataFile(o_, "mechanics/rate_factors_vivaplus.csv"));
    std::vector<std::pair<double, double>> pts;  // strain rate (1/s), factor
    for (size_t r = 0; r < rate_.rows(); ++r) {
      if (rate_.text(r, "type") != type || rate_.text(r, "level") != level) continue;
      if (pts.empty()) pts.emplace_back(rate_.number(r, "rate_ref_per_s"), 1.0);
      pts.emplace_back(rate_.number(r, "rate_per_s"), rate_.number(r, "peak_stress_factor"));
    }
    if (pts.size() < 2) return;
    std::sort(pts.begin(), pts.end());
    std::vector<double> x = {-1.0, 0.0}, y = {1.0, 1.0};
    for (const auto& [e, f] : pts) {
      x.push_back(e * L0);
      y.push_back(f);
    }
    const std::string cname = "hn_rate_" + l.name;
    addCurvePoints(cname, x, y, units::Quantity::Dimensionless, rate_.loc(0));
    l.rate = "multiplier";
    l.rate_multiplier = cname;
  }

  // Slack that keeps a ligament loose over the neutral zone of its level: the largest elongation it
  // sees when the upper body turns about the joint's lateral axis to the neutral-zone ends of
  // Panjabi et al. 2001 (flexion and extension; the rotation at zero moment of their mean loading
  // curves). Ligaments spanning C0-C2 use the sum of the C0-C1 and C1-C2 zones about C1-C2.
  double neutralZoneSlack(const std::string& level, const std::string& a, const Vec3& pa,
                          const std::string& b, const Vec3& pb) {
    if (nz_.empty()) readNeutralZones();
    std::vector<std::string> levels = {level};
    if (level == "C0-C2") levels = {"C0-C1", "C1-C2"};
    double flex = 0, ext = 0;
    for (const auto& lv : levels) {
      const std::string src = lv == "C7-T1" ? "C6-C7" : lv;  // no C7-T1 data: as C6-C7 (documented)
      auto it = nz_.find(src);
      if (it == nz_.end()) return 0.0;
      flex += it->second.first;
      ext += it->second.second;
    }
    const Vec3 c = joint_centre_.at(levels.back());
    // which end is on the upper body of the level (closer to the head)
    const auto ia = std::find(kBodies.begin(), kBodies.end(), a),
               ib = std::find(kBodies.begin(), kBodies.end(), b);
    const bool b_upper = ib < ia;
    const Vec3 up = b_upper ? pb : pa, lo = b_upper ? pa : pb;
    const double L0 = (up - lo).norm();
    double slack = 0;
    for (double th : {flex, ext}) {
      const Mat3 R =
          Eigen::AngleAxisd(th * kRadPerDeg, Vec3::UnitY()).toRotationMatrix();  // + = flexion
      slack = std::max(slack, (c + R * (up - c) - lo).norm() - L0);
    }
    return slack;
  }
  double facetGap(const std::string& level, const Vec3& p, const Vec3& n) {
    if (nz_.empty()) readNeutralZones();
    auto it = rot1_.find(level == "C7-T1" ? "C6-C7" : level);
    if (it == rot1_.end()) return 0.0;
    const Vec3 c = joint_centre_.at(level);
    double gap = 0;
    for (double th : {it->second.first, it->second.second}) {
      const Mat3 R = Eigen::AngleAxisd(th * kRadPerDeg, Vec3::UnitY()).toRotationMatrix();
      gap =
          std::max(gap, -n.dot(c + R * (p - c) - p));  // closure of the upper facet onto the lower
    }
    return gap;
  }
  void readNeutralZones() {
    const io::CsvTable pan =
        io::CsvTable::read(std::string(NECKSIM_SOURCE_DIR) + "/data/segments/Panjabi2001_tidy.csv");
    for (size_t r = 0; r < pan.rows(); ++r) {
      if (pan.text(r, "direction") != "flexion_extension" || pan.text(r, "curve") != "mean")
        continue;
      const double mom = pan.number(r, "moment_Nm");
      if (std::abs(std::abs(mom) - 1.0) < 0.05) {
        auto& z1 = rot1_[pan.text(r, "level")];
        (mom > 0 ? z1.first : z1.second) = pan.number(r, "rotation_deg");
      }
      if (std::abs(mom) > 0.05) continue;
      const double rot = pan.number(r, "rotation_deg");
      auto& z = nz_[pan.text(r, "level")];
      (rot > 0 ? z.first : z.second) = rot;
    }
  }

  // --- facets: compression-only along the facet normal (cartilage) ------------------------------
  void addFacets() {
    // properties: data/human/head_neck/mechanics/facets.csv (area, cartilage thickness, curve)
    const io::CsvTable props = io::CsvTable::read(dataFile(o_, "mechanics/facets.csv"));
    for (size_t r = 0; r < props.rows(); ++r) {
      const std::string level = props.text(r, "level");
      if (!sel_.levels.count(level)) continue;
      for (const char* side : {"L", "R"}) {
        const std::string lm = fmt::format("facet_{}_{}", level, side);
        if (!landmark_.count(lm) || !normal_.count(lm)) continue;
        const auto i = std::find(kLevels.begin(), kLevels.end(), level) - kLevels.begin();
        const std::string upper = kBodies[static_cast<size_t>(i)],
                          lower = kBodies[static_cast<size_t>(i) + 1];
        const Vec3 n = normal_[lm];
        Vec3 y = Vec3::UnitY() - n.dot(Vec3::UnitY()) * n;
        y.normalize();
        Mat3 R;
        R.col(0) = y.cross(n);
        R.col(1) = y;
        R.col(2) = n;
        BushingSpec b;
        b.name = fmt::format("facet_contact_{}_{}", level, side);
        b.loc = props.loc(r);
        b.body_a = lower;
        b.body_b = upper;
        b.position = landmark_[lm];
        b.orientation = Quat(R).normalized();
        BushingDofSpec& d = b.dof[2];
        d.active = true;
        d.sign_mode = -1;
        // The joint curves (calibrated on Panjabi 2001 to +/-1 N m) already hold what disc and
        // facets carry together up to 1 N m; these elements are the facets' contact stops beyond
        // it: the gap is the closure along n at Panjabi's mean rotations at +/-1 N m.
        const double gap = facetGap(level, landmark_[lm], n);
        const std::string cname = fmt::format("hn_facet_{}_{}", level, side);
        {
          // force = area x cartilage stress(strain), strain = (closure - gap) / cartilage thickness
          const double area = props.number(r, "area_m2"),
                       t = props.number(r, "cartilage_thickness_m");
          std::vector<double> x = {0.0}, y2 = {0.0};
          if (gap > 0) {
            x.insert(x.begin(), -gap);
            y2.insert(y2.begin(), 0.0);
          }
          for (const auto& [eps, sigma] : facetStressStrain(props, r)) {
            x.insert(x.begin(), -gap - eps * t);
            y2.insert(y2.begin(), -sigma * area);
          }
          addCurvePoints(cname, std::move(x), std::move(y2), units::Quantity::Force, props.loc(r));
        }
        d.curve = cname;
        d.loc = props.loc(r);
        spec_.bushings.push_back(b);
      }
    }
  }
  std::vector<std::pair<double, double>> facetStressStrain(const io::CsvTable& props,
                                                           size_t r) const {
    std::vector<std::pair<double, double>> pts;
    for (const char* e : {"0.05", "0.1", "0.2", "0.3", "0.5"}) {
      const std::string col = fmt::format("stress_at_strain_{}_Pa", e);
      if (props.hasColumn(col)) pts.emplace_back(std::stod(e), props.number(r, col));
    }
    return pts;
  }

  // --- muscles ---------------------------------------------------------------------------------
  void addMuscles() {
    const io::CsvTable mus = io::CsvTable::read(dataFile(o_, "muscles.csv"));
    const io::CsvTable via = io::CsvTable::read(dataFile(o_, "muscle_via_points.csv"));
    const io::CsvTable grp = io::CsvTable::read(dataFile(o_, "muscle_groups.csv"));
    const io::CsvTable law = io::CsvTable::read(dataFile(o_, "muscle_law.csv"));
    std::map<std::string, double> lawv;
    for (size_t r = 0; r < law.rows(); ++r) lawv[law.text(r, "parameter")] = law.number(r, "value");
    std::map<std::string, size_t> group_row;
    for (size_t r = 0; r < grp.rows(); ++r) group_row[grp.text(r, "group")] = r;
    for (const auto& [g, level] : o_.group_activation)
      if (!group_row.count(g))
        throwInputError(o_.loc, "head_neck", "",
                        fmt::format("group_activation names an unknown muscle group '{}'", g), {},
                        "a group name of the paper's Table 1, e.g. \"Sternocleidomastoid\"");
    const auto& preset0 = forces::hill::activationPreset(o_.activation, o_.loc);
    const auto preset = o_.activation_level
                            ? forces::hill::withLevel(preset0, *o_.activation_level, o_.loc)
                            : preset0;
    for (size_t r = 0; r < mus.rows(); ++r) {
      const std::string ob = mus.text(r, "origin_body"), ib = mus.text(r, "insertion_body");
      const std::string id = mus.text(r, "id");
      std::vector<std::pair<std::string, Vec3>> pts;
      pts.emplace_back(ob, pose(ob, point(mus, r, "origin_x_m", "origin_y_m", "origin_z_m")));
      std::vector<std::tuple<int, std::string, Vec3>> vias;
      for (size_t k = 0; k < via.rows(); ++k)
        if (via.text(k, "muscle_id") == id)
          vias.emplace_back(static_cast<int>(via.number(k, "order")), via.text(k, "body"),
                            pose(via.text(k, "body"), point(via, k, "x_m", "y_m", "z_m")));
      std::sort(vias.begin(), vias.end(),
                [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
      for (const auto& [order, body, p] : vias) pts.emplace_back(body, p);
      pts.emplace_back(ib,
                       pose(ib, point(mus, r, "insertion_x_m", "insertion_y_m", "insertion_z_m")));
      bool inside = true;
      for (const auto& [body, p] : pts) inside &= sel_.has(body);
      if (!inside) continue;
      MuscleSpec m;
      m.name = id;
      m.loc = mus.loc(r);
      for (size_t k = 0; k < pts.size(); ++k) {
        const std::string site = fmt::format("{}:{}", id,
                                             k == 0                ? std::string("o")
                                             : k + 1 == pts.size() ? std::string("i")
                                                                   : fmt::format("v{}", k));
        addSite(site, pts[k].first, pts[k].second, mus.loc(r));
        m.path.push_back(PointRef{site, mus.loc(r)});
      }
      m.group = mus.text(r, "group");
      m.side = mus.text(r, "side");
      m.role = mus.text(r, "class");
      auto gi = group_row.find(m.group);
      if (gi == group_row.end())
        throwInputError(mus.loc(r), "muscle", id,
                        fmt::format("group '{}' is not in muscle_groups.csv", m.group));
      const size_t g = gi->second;
      m.F_max = mus.number(r, "fmax_N");
      m.aL_opt = grp.number(g, "aL_opt");
      m.C_sh = grp.number(g, "C_sh");
      m.C_short = grp.number(g, "C_short");
      m.C_leng = grp.number(g, "C_leng");
      m.C_mvl = grp.number(g, "C_mvl");
      m.force_velocity = o_.force_velocity;
      m.C_damp = o_.muscle_damping;
      m.passive = o_.passive_muscles;
      m.passive_strain_at_fmax = lawv.at("passive_strain_at_fmax");
      m.passive_shape = lawv.at("passive_shape");
      // L_ofib: the initial path length in the (possibly re-posed) posture; v_max in L_opt/s
      double L0 = 0;
      for (size_t k = 1; k < pts.size(); ++k) L0 += (pts[k].second - pts[k - 1].second).norm();
      m.L_ofib = L0;
      m.v_max = grp.number(g, "v_max_Lopt_per_s") * L0;
      m.activation.kind = ActivationSpec::Kind::Constant;
      m.activation.loc = o_.loc;
      const auto role = m.role == "flexor"     ? forces::hill::MuscleRole::Flexor
                        : m.role == "extensor" ? forces::hill::MuscleRole::Extensor
                                               : forces::hill::MuscleRole::Other;
      auto ga = o_.group_activation.find(m.group);
      m.activation.level =
          ga != o_.group_activation.end() ? ga->second : forces::hill::levelFor(preset, role);
      spec_.muscles.push_back(m);
      muscle_points_.push_back(pts);
      muscle_by_group_side_[m.group + "|" + m.side].push_back(id);
    }
  }

  // --- the paper's "dominant muscles in flexion and extension" (its Figure 10 case) -------------
  // The paper does not list them. A group is dominant when it provides at least 10 % of the
  // model's total flexion or of its total extension moment capacity (F_max times the sagittal
  // moment arm, summed over the joints C0-C1 ... C7-T1 it crosses); the 10 % threshold is our
  // choice (docs/model/head-neck.md lists the groups it selects). Presets with a separate
  // flexor/extensor level (study_flexors_extensors) give it to these groups only.
  void applyDominantGroups() {
    const auto preset = forces::hill::activationPreset(o_.activation, o_.loc);
    std::map<std::string, std::pair<double, double>> cap;  // group -> (flexion, extension) N m
    double flex = 0, ext = 0;
    for (size_t i = 0; i < spec_.muscles.size(); ++i) {
      const auto& pts = muscle_points_[i];
      for (size_t j = 0; j < kLevels.size(); ++j) {
        if (!joint_centre_.count(kLevels[j])) continue;
        const Vec3 c = joint_centre_.at(kLevels[j]);
        auto above = [&](const std::string& body) {
          return static_cast<size_t>(std::find(kBodies.begin(), kBodies.end(), body) -
                                     kBodies.begin()) <= j;
        };
        double M = 0;
        for (size_t k = 0; k + 1 < pts.size(); ++k) {
          const Vec3 n = (pts[k + 1].second - pts[k].second).normalized();
          if (above(pts[k].first)) M += (pts[k].second - c).cross(n).y();
          if (above(pts[k + 1].first)) M += (pts[k + 1].second - c).cross(-n).y();
        }
        M *= spec_.muscles[i].F_max;  // + about y = flexion
        auto& g = cap[spec_.muscles[i].group];
        if (M > 0) {
          g.first += M;
          flex += M;
        } else {
          g.second -= M;
          ext -= M;
        }
      }
    }
    dominant_groups_.clear();
    for (const auto& [g, fe] : cap)
      if (fe.first >= 0.1 * flex || fe.second >= 0.1 * ext) dominant_groups_.insert(g);
    for (auto& m : spec_.muscles)
      if (dominant_groups_.count(m.group))
        m.role = "dominant " + m.role;  // reported by `necksim info`
    if (std::isnan(preset.flexor_extensor_level)) return;
    for (auto& m : spec_.muscles) {
      if (o_.group_activation.count(m.group)) continue;  // an explicit group level wins
      m.activation.level =
          dominant_groups_.count(m.group) ? preset.flexor_extensor_level : preset.level;
    }
  }

  // --- postural activation -------------------------------------------------------------------
  // Static optimisation (as OpenSim's): the smallest additional activations (min sum of squares,
  // each muscle between its preset level and 1; with "balance" between 0 and 1, i.e. the least
  // change of the preset levels up or down) for which the muscles' active forces balance
  // gravity in the initial posture, i.e. the sagittal moment about every joint of everything
  // above it vanishes while ligaments, discs and passive muscle elements are unloaded.
  void solvePosturalActivation() {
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
                   joints[static_cast<size_t>(jj / 3)], "xyz"[jj % 3], G(jj), (A * a0)(jj), pos,
                   neg);
      }
    }
    // The paper's muscle groups lack the suboccipital muscles, so exact balance at C0-C1 and C1-C2
    // is out of reach: take the least-squares compromise (a tiny activation penalty picks the
    // smallest set); the rest is carried by the passive joints and found by the settling phase.
    const Eigen::VectorXd lo =
        o_.postural_balance ? Eigen::VectorXd(-a0) : Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd hi = Eigen::VectorXd::Ones(n) - a0;
    NnlsResult r = boundedLeastSquares(A, rhs, lo, hi, 1e-6);
    if (o_.postural_balance) {
      // the least change of the preset levels (min |da|) that balances exactly every joint the
      // muscles can balance; the upper cervical joints, out of reach without the suboccipital
      // muscles, are left to postural_tone (a least-squares fit there would switch whole groups
      // off to approach them)
      std::vector<Eigen::Index> rows;
      for (Eigen::Index jj = 0; jj < nj; ++jj) {
        const std::string& jn = joints[static_cast<size_t>(jj / 3)];
        if (jn != "C0-C1" && jn != "C1-C2") rows.push_back(jj);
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
    const Eigen::VectorXd residual = A * r.x - rhs;
    postural_residual_.clear();
    for (Eigen::Index jj = 0; jj < nj; ++jj)
      postural_residual_.emplace_back(
          fmt::format("{} m{}", joints[static_cast<size_t>(jj / 3)], "xyz"[jj % 3]), residual(jj));
    for (size_t i = 0; i < nm; ++i)
      spec_.muscles[i].activation.level = std::clamp(
          a0(static_cast<Eigen::Index>(i)) + r.x(static_cast<Eigen::Index>(i)), 0.0, 1.0);
    if (!o_.postural_tone) return;
    // what the muscles cannot balance (mostly at C0-C1 and C1-C2, where the suboccipital muscles
    // are missing) is held by a constant moment pair at each joint: the chain above joint j then
    // sees
    // -(muscle + gravity moment) exactly, so the initial posture is an equilibrium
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
      for (const auto& [body, sign] :
           {std::pair{kBodies[j], 1.0}, std::pair{kBodies[j + 1], -1.0}}) {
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

  // --- standard channels (names and signs documented in the README) ------------------------------
  void channel(ChannelSpec c) {
    c.loc = o_.loc;
    spec_.channels.push_back(std::move(c));
  }
  void addChannels() {
    const bool full = sel_.has("head") && sel_.has("thorax");
    auto kin = [&](const std::string& name, ChannelKind k, const std::string& point,
                   const std::string& frame, const std::string& comp, double scale = 1.0) {
      ChannelSpec c;
      c.name = name;
      c.kind = k;
      c.point = point;
      c.frame = frame;
      c.component = comp;
      c.scale = scale;
      channel(c);
    };
    auto ang = [&](const std::string& name, ChannelKind k, const std::string& body,
                   const std::string& frame, const std::string& comp, double scale,
                   const std::string& unit = {}) {
      ChannelSpec c;
      c.name = name;
      c.kind = k;
      c.body = body;
      c.frame = frame;
      c.component = comp;
      c.scale = scale;
      c.unit = unit;
      channel(c);
    };
    if (full) {
      // head CG acceleration in the head (anatomical) frame
      kin("head_ax", ChannelKind::Acceleration, "head", "head", "x");
      kin("head_az", ChannelKind::Acceleration, "head", "head", "z");
      // about the lateral axis, extension positive (the head's +y is left: a +y rotation flexes)
      ang("head_ry_vel", ChannelKind::AngularVelocity, "head", "head", "y", -1.0);
      ang("head_ry_acc", ChannelKind::AngularAcceleration, "head", "head", "y", -1.0);
      ChannelSpec ht;
      ht.name = "head_t1_angle";
      ht.kind = ChannelKind::RelativeAngle;
      ht.body = "head";
      ht.relative_to = "thorax";
      ht.component = "y";
      ht.scale = -1.0;
      channel(ht);
      ChannelSpec rt;
      rt.name = "head_t1_retraction";
      rt.kind = ChannelKind::RelativeDisplacement;
      rt.point = "head";
      rt.relative_to = "T1_centre";
      rt.frame = "global";
      rt.component = "x";
      channel(rt);
      kin("t1_ax", ChannelKind::Acceleration, "T1_centre", "thorax", "x");
      kin("t1_az", ChannelKind::Acceleration, "T1_centre", "thorax", "z");
      kin("head_x", ChannelKind::Displacement, "head", "global", "x");
      kin("head_z", ChannelKind::Displacement, "head", "global", "z");
      kin("t1_x", ChannelKind::Displacement, "T1_centre", "global", "x");
      kin("t1_z", ChannelKind::Displacement, "T1_centre", "global", "z");
    }
    // intervertebral rotations (upper relative to lower, extension positive) and absolute rotations
    for (size_t i = 0; i + 1 < kBodies.size(); ++i) {
      const std::string up = kBodies[i], lo = kBodies[i + 1];
      if (!sel_.has(up) || !sel_.has(lo)) continue;
      ChannelSpec c;
      // c0c1 (head on C1), c1c2, c2c3 ... c6c7, c7t1 (C7 on the thorax)
      c.name = fmt::format("c{}{}", up == "head" ? "0" : up.substr(1),
                           lo == "thorax" ? "t1" : "c" + lo.substr(1));
      c.kind = ChannelKind::RelativeAngle;
      c.body = up;
      c.relative_to = lo;
      c.component = "y";
      c.scale = -1.0;
      channel(c);
    }
    // S-shape indicator inputs (post/s_shape.hpp): upper cervical (head on C2), lower (C5 on T1)
    for (const auto& [name, up, lo] :
         {std::tuple{"c0c2", "head", "C2"}, std::tuple{"c5t1", "C5", "thorax"}}) {
      if (!sel_.has(up) || !sel_.has(lo)) continue;
      ChannelSpec c;
      c.name = name;
      c.kind = ChannelKind::RelativeAngle;
      c.body = up;
      c.relative_to = lo;
      c.component = "y";
      c.scale = -1.0;
      channel(c);
    }
    for (size_t i = 1; i <= 7; ++i)
      if (sel_.has(kBodies[i]))
        ang(fmt::format("c{}_rot", i), ChannelKind::Angle, kBodies[i], "global", "y", -1.0);
    if (sel_.has("head")) ang("head_rot", ChannelKind::Angle, "head", "global", "y", -1.0);
    // section loads: upper neck (on the head, at the C0-C1 joint, head frame) and lower neck (on
    // head + C1..C7, at the C7-T1 joint, T1 frame); everything the rest of the model exerts
    if (full) {
      for (const char* comp : {"x", "y", "z"}) {
        ChannelSpec f;
        f.name = fmt::format("upper_neck_f{}", comp);
        f.kind = ChannelKind::SectionForce;
        f.bodies = {"head"};
        f.point = "joint_C0-C1";
        f.frame = "head";
        f.component = comp;
        channel(f);
      }
      for (const char* comp : {"x", "y", "z"}) {
        ChannelSpec f;
        f.name = fmt::format("upper_neck_m{}", comp);
        f.kind = ChannelKind::SectionMoment;
        f.bodies = {"head"};
        f.point = "joint_C0-C1";
        f.frame = "head";
        f.component = comp;
        channel(f);
      }
      const std::vector<std::string> above = {"head", "C1", "C2", "C3", "C4", "C5", "C6", "C7"};
      for (const char* comp : {"x", "y", "z"}) {
        ChannelSpec f;
        f.name = fmt::format("lower_neck_f{}", comp);
        f.kind = ChannelKind::SectionForce;
        f.bodies = above;
        f.point = "joint_C7-T1";
        f.frame = "thorax";
        f.component = comp;
        channel(f);
      }
      for (const char* comp : {"x", "y", "z"}) {
        ChannelSpec f;
        f.name = fmt::format("lower_neck_m{}", comp);
        f.kind = ChannelKind::SectionMoment;
        f.bodies = above;
        f.point = "joint_C7-T1";
        f.frame = "thorax";
        f.component = comp;
        channel(f);
      }
    }
    // muscle force per group and side, ligament forces
    for (const auto& [key, ids] : muscle_by_group_side_) {
      const std::string group = key.substr(0, key.find('|')), side = key.substr(key.find('|') + 1);
      std::string slug;
      for (char ch : group)
        slug += ch == ' ' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      ChannelSpec c;
      c.name = fmt::format("muscle_{}_{}", slug, side);
      c.kind = ChannelKind::ElementSum;
      c.elements = ids;
      c.quantity = "force";
      channel(c);
    }
    for (const auto& id : ligament_ids_) {
      ChannelSpec c;
      c.name = "ligament_" + id;
      c.kind = ChannelKind::Element;
      c.element = id;
      c.quantity = "force";
      channel(c);
    }
    for (const char* e : {"kinetic", "internal", "dissipated", "external_work", "error"}) {
      ChannelSpec c;
      c.name = fmt::format("energy_{}", e);
      c.kind = ChannelKind::Energy;
      c.quantity = e;
      channel(c);
    }
  }

  const HeadNeckOptions& o_;
  Spec& spec_;
  Selection sel_;
  Vec3 oc_ = Vec3::Zero();
  Mat3 head_rot_ = Mat3::Identity();
  std::map<std::string, Vec3> landmark_, normal_;
  std::set<std::string> curve_names_;
  std::map<std::string, std::vector<std::string>> muscle_by_group_side_;
  std::vector<std::string> ligament_ids_;
  std::set<std::string> dominant_groups_;
  std::vector<std::vector<std::pair<std::string, Vec3>>> muscle_points_;
  std::vector<std::pair<std::string, double>>
      postural_residual_;  // joint, unbalanced moment (N m)  // per muscle: path points (body,
                           // global)
  std::map<std::string, std::pair<double, double>>
      nz_;  // level -> (flexion, extension) neutral-zone ends, deg
  std::map<std::string, std::pair<double, double>>
      rot1_;  // level -> Panjabi rotations at +/-1 N m, deg
  std::map<std::string, Vec3> joint_centre_;
  io::CsvTable rate_;
  double shear_k_ = 0;  // N/m, secant shear stiffness (damping)
};

}  // namespace

const std::vector<std::string>& muscleGroups() {
  static const std::vector<std::string> g = {
      "Levator Scapulae",        "Trapezius Descendens",
      "Trapezius Transversa",    "Sternocleidomastoid",
      "Scalenus Anterior",       "Scalenus Medius",
      "Scalenus Posterior",      "Longus Capitis",
      "Longus Colli Vertical",   "Longus Colli Oblique Inferior",
      "Rectus Capitis Anterior", "Lumped Hyoid",
      "Multifidus Cervicis",     "Splenius Capitis",
      "Splenius Cervicis",       "Semispinalis Capitis",
      "Semispinalis Cervicis",   "Longissimus Capitis",
      "Longissimus Cervicis"};
  return g;
}

HeadNeckOptions readHeadNeckOptions(io::TableReader& r) {
  HeadNeckOptions o;
  o.loc = r.loc();
  o.data_dir =
      r.optPath("data_dir").value_or(fs::path(NECKSIM_SOURCE_DIR) / "data" / "human" / "head_neck");
  if (!fs::exists(o.data_dir / "bodies.csv"))
    r.fail("data_dir", "does not hold the head-neck tables (bodies.csv, muscles.csv, ...)",
           o.data_dir.string());
  o.discs = r.choice("discs", {"lumped", "fe"}, "lumped");
  o.joint_curves = r.choice("joint_curves", {"calibrated", "disc_only", "none"}, "calibrated");
  o.muscles = r.boolean("muscles", true);
  o.activation = r.string("activation", "cadaver");
  (void)forces::hill::activationPreset(o.activation, r.locOf("activation"));
  o.activation_level = r.optNumber("activation_level", io::Range::closed(0.0, 1.0));
  if (const toml::table* g = r.table("group_activation")) {
    for (const auto& [k, v] : *g) {
      auto val = v.value<double>();
      if (!val || *val < 0 || *val > 1)
        throwInputError(r.ctx().locOf(v), "head_neck", "",
                        fmt::format("group_activation '{}' must be a number in [0, 1]", k.str()),
                        io::tomlValueStr(v));
      o.group_activation[std::string(k.str())] = *val;
    }
  }
  // true / "add": raise activations above the preset; "balance": move them up or down (a braced
  // human co-contracts around the preset level with no net moment beyond gravity's)
  if (const toml::node* pn = r.node("postural_activation"); pn && pn->is_string()) {
    o.postural_balance = r.choice("postural_activation", {"add", "balance"}, "add") == "balance";
    o.postural = true;
  } else {
    o.postural = r.boolean("postural_activation", false);
  }
  o.postural_tone = r.boolean("postural_tone", false);
  if (o.postural_tone && !o.postural) r.fail("postural_tone", "needs postural_activation = true");
  o.force_velocity = r.boolean("force_velocity", false);
  o.muscle_damping = r.number("muscle_damping", 0.0, io::Range::nonNegative());
  o.passive_muscles = r.boolean("passive_muscles", true);
  o.head_extension_deg = r.number("head_extension_deg", 0.0, io::Range::closed(-45.0, 45.0));
  o.ligament_scale = r.number("ligament_scale", 1.0, io::Range::positive());
  o.ligament_failure = r.boolean("ligament_failure", true);
  o.ligament_slack = r.choice("ligament_slack", {"neutral_zone", "none"}, "neutral_zone");
  o.ligament_rate = r.choice("ligament_rate", {"vivaplus", "none"}, "vivaplus");
  o.facets = r.boolean("facets", true);
  if (o.facets && !fs::exists(o.data_dir / "mechanics" / "facets.csv"))
    r.fail("facets",
           "needs mechanics/facets.csv (facet area, cartilage thickness and stress-strain), which "
           "this data set lacks");
  o.levels = r.strings("levels");
  o.channels = r.boolean("channels", true);
  o.joint_damping_ratio = r.number("joint_damping_ratio", 1.0, io::Range::nonNegative());
  o.muscle_model = r.choice("muscle_model", {"spring_dashpot", "solid"}, "spring_dashpot");
  if (o.muscle_model == "solid" && (o.postural || o.postural_tone || o.activation != "cadaver" ||
                                    r.has("activation_level") || r.has("group_activation")))
    r.fail("muscle_model", "\"solid\" (passive solid muscles) takes no activation", "\"solid\"",
           "\"spring_dashpot\" for activated muscles");
  return o;
}

void buildHeadNeck(const HeadNeckOptions& opt, Spec& spec) {
  Builder(opt, spec).build();
}

void registerHeadNeckBuilder() {
  io::registerScenarioBuilder("head_neck", [](io::TableReader& r, Spec& spec) {
    buildHeadNeck(readHeadNeckOptions(r), spec);
  });
}

}  // namespace necksim::human
