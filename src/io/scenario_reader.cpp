#include "io/scenario_reader.hpp"

#include <utility>

#include <cctype>
#include <fstream>
#include <sstream>

#include "forces/laws/hill.hpp"
#include "io/curve_reader.hpp"
#include "io/scenario_channels.hpp"
#include "io/scenario_controller.hpp"
#include "io/scenario_elements.hpp"
#include "io/scenario_overrides.hpp"
#include "io/scenario_range_checks.hpp"
#include "io/scenario_solids.hpp"

namespace necksim::io {

std::vector<ScenarioBuilder>& scenarioBuilders() {
  static std::vector<ScenarioBuilder> b;
  return b;
}

void registerScenarioBuilder(const std::string& table,
                             std::function<void(TableReader&, Spec&)> build) {
  auto& b = scenarioBuilders();
  for (const auto& e : b)
    if (e.table == table) return;
  b.push_back({table, std::move(build)});
}

// ---------------------------------------------------------------------------- helpers ------
Quat readOrientation(TableReader& r, std::string_view key) {
  const toml::table* t = r.table(key);
  if (!t) return Quat::Identity();
  TableReader o(*t, r.ctx(), r.kind() + " orientation", r.name());
  Quat q = Quat::Identity();
  int forms = 0;
  if (o.has("axis")) {
    const Vec3 axis = o.vec3("axis");
    // scaled by its largest component before it is normalised: the norm of [1e300, 0, 0]
    // overflows, and the axis would silently become zero (the identity)
    const double big = axis.cwiseAbs().maxCoeff();
    if (!(big >= 1e-12) || !std::isfinite(big)) o.fail("axis", "must not be zero");
    const double deg = o.number("angle_deg");
    q = axisAngle((axis / big).normalized(), deg * kRadPerDeg);
    ++forms;
  } else {
    o.optVec3("axis");
    o.optNumber("angle_deg");
  }
  if (o.has("quaternion")) {
    auto v = o.numbers("quaternion");
    if (v.size() != 4)
      o.fail("quaternion", "must have 4 numbers", fmt::format("{}", v.size()), "[w, x, y, z]");
    Quat qq(v[0], v[1], v[2], v[3]);
    const double big = qq.coeffs().cwiseAbs().maxCoeff();  // scaled first, as the axis
    if (!(big >= 1e-12) || !std::isfinite(big)) o.fail("quaternion", "must not be zero");
    qq.coeffs() /= big;
    q = qq.normalized();
    ++forms;
  } else {
    o.numbers("quaternion");
  }
  if (o.has("cardan_xyz_deg")) {
    const Vec3 a = o.vec3("cardan_xyz_deg") * kRadPerDeg;
    q = Quat(rotationFromCardanXYZ(a));
    ++forms;
  } else {
    o.optVec3("cardan_xyz_deg");
  }
  o.finish();
  if (forms != 1)
    throwInputError(o.loc(), r.kind(), r.name(), "orientation must be given in exactly one form",
                    fmt::format("{} forms", forms),
                    "{axis, angle_deg}, {quaternion} or {cardan_xyz_deg}");
  return q;
}

namespace {

Mat3 readInertia(TableReader& r) {
  const toml::node* n = r.node("inertia");
  if (!n)
    throwInputError(r.loc(), r.kind(), r.name(), "missing required key 'inertia'", {},
                    "[Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] in kg m^2");
  const toml::array* a = n->as_array();
  if (!a) r.fail("inertia", "must be an array", tomlValueStr(*n));
  Mat3 I = Mat3::Zero();
  if (a->size() == 3 && (*a)[0].is_array()) {
    for (size_t i = 0; i < 3; ++i) {
      const toml::array* row = (*a)[i].as_array();
      if (!row || row->size() != 3) r.failAt((*a)[i], "inertia matrix rows must have 3 numbers");
      for (size_t j = 0; j < 3; ++j) {
        auto v = (*row)[j].value<double>();
        if (!v) r.failAt((*row)[j], "inertia entries must be numbers");
        I(static_cast<int>(i), static_cast<int>(j)) = *v;
      }
    }
    return I;
  }
  std::vector<double> v = r.numbers("inertia");
  if (v.size() == 3) {
    I.diagonal() << v[0], v[1], v[2];
  } else if (v.size() == 6) {
    I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  } else {
    r.fail("inertia", "must have 3 or 6 numbers (or be a 3x3 matrix)",
           fmt::format("{} numbers", v.size()),
           "[Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (tensor components, kg m^2)");
  }
  return I;
}

DofMotion readDof(TableReader& r, std::string_view key) {
  DofMotion d;
  const toml::node* n = r.node(key);
  if (!n) return d;
  d.loc = r.ctx().locOf(*n);
  if (n->is_string()) {
    const std::string v = n->as_string()->get();
    if (v == "fixed")
      d.kind = MotionKind::Fixed;
    else if (v == "free") {
      d.kind = MotionKind::None;
      d.explicit_free = true;
    } else
      r.fail(key, "has an unknown value", fmt::format("\"{}\"", v),
             "\"fixed\", \"free\" or { acceleration|velocity|displacement = \"curve\" }");
    return d;
  }
  if (!n->is_table()) r.fail(key, "must be \"fixed\", \"free\" or a table", tomlValueStr(*n));
  TableReader t(*n->as_table(), r.ctx(), r.kind(), r.name());
  int forms = 0;
  for (auto [name, kind] : {std::pair{"acceleration", MotionKind::Acceleration},
                            std::pair{"velocity", MotionKind::Velocity},
                            std::pair{"displacement", MotionKind::Displacement}}) {
    if (auto c = t.optString(name)) {
      d.kind = kind;
      d.curve = *c;
      ++forms;
    }
  }
  d.scale = t.number("scale", 1.0, Range::any());
  t.finish();
  if (forms != 1)
    throwInputError(d.loc, r.kind(), r.name(), fmt::format("'{}' must name exactly one curve", key),
                    fmt::format("{} curves", forms), "one of acceleration, velocity, displacement");
  return d;
}

MotionFrame readFrame(TableReader& r, std::string_view key, bool allow_initial) {
  std::vector<std::string> allowed = {"global", "body"};
  if (allow_initial) allowed.push_back("body_initial");
  const std::string f = r.choice(key, allowed, "global");
  return f == "global" ? MotionFrame::Global
         : f == "body" ? MotionFrame::Body
                       : MotionFrame::BodyInitial;
}

// ---------------------------------------------------------------------------- sections ------
void readSimulation(TableReader& r, Spec& spec) {
  SimulationSpec& s = spec.simulation;
  s.loc = r.loc();
  s.start_time = r.number("start_time", 0.0, Range::any());
  s.end_time = r.number("end_time", Range::any());
  if (r.has("dt")) s.dt_loc = r.locOf("dt");
  s.dt = r.optNumber("dt", Range::positive());
  s.dt_safety = r.number("dt_safety", 0.9, {0.0, 1.0, true, false});
  s.output_interval_loc = r.has("output_interval") ? r.locOf("output_interval") : r.loc();
  s.output_interval = r.number("output_interval", 1e-3, Range::positive());
  s.output_start = r.optNumber("output_start");
  if (auto g = r.optVec3("gravity")) s.gravity = *g;
  s.energy_error_limit = r.number("energy_error_limit", 0.05, Range::positive());
  s.max_added_mass_fraction = r.number("max_added_mass_fraction", 0.05, Range::positive());
  s.settle_damping = r.number("settle_damping", 0.0, Range::nonNegative());
  s.damping = r.number("damping", 0.0, Range::nonNegative());
  s.settle_kinetic = r.choice("settle_method", {"viscous", "kinetic"}, "viscous") == "kinetic";
  s.settle_end = r.number("settle_end", 0.0, Range::closed(s.start_time, 0.0));
  s.settle_activation_ramp =
      r.number("settle_activation_ramp", 0.0, Range::closed(0.0, s.settle_end - s.start_time));
  s.settle_tolerance = r.number("settle_tolerance", 0.0, {0.0, 1.0, false, true});
  s.settle_window = r.number("settle_window", 0.02, Range::positive());
  s.threads = static_cast<unsigned>(r.integer("threads", 1, 1, 256));
  r.finish();
}

void readCurve(TableReader& r, Spec& spec) {
  CurveSpec c;
  c.loc = r.loc();
  c.name = r.string("name");
  r.setName(c.name);
  const std::string qname = r.string("quantity", "dimensionless");
  auto q = units::parseQuantity(qname);
  if (!q)
    r.fail("quantity", "is not a known quantity", fmt::format("\"{}\"", qname),
           "e.g. acceleration, velocity, length, angle, force, moment, dimensionless");
  c.quantity = *q;
  double xf = 1.0, yf = 1.0;
  std::string err;
  if (auto sys = r.optString("units")) {
    auto tf = units::systemFactor(*sys, units::Quantity::Time, &err);
    auto vf = tf ? units::systemFactor(*sys, c.quantity, &err) : std::nullopt;
    if (!tf || !vf) r.fail("units", err);
    xf = *tf;
    yf = *vf;
    if (r.has("time_unit") || r.has("value_unit"))
      r.fail("units", "cannot be combined with time_unit/value_unit");
  }
  if (auto tu = r.optString("time_unit")) {
    auto f = units::parseUnit(*tu, &err);
    if (!f || !units::unitMatchesQuantity(*tu, units::Quantity::Time))
      r.fail("time_unit", err.empty() ? "is not a unit of time" : err, *tu, "e.g. s, ms");
    xf = *f;
  }
  if (auto vu = r.optString("value_unit")) {
    auto f = units::parseUnit(*vu, &err);
    if (!f) r.fail("value_unit", err);
    if (c.quantity != units::Quantity::Dimensionless &&
        !units::unitMatchesQuantity(*vu, c.quantity))
      r.fail("value_unit", fmt::format("is not a unit of {}", units::quantityName(c.quantity)),
             *vu);
    yf = *f;
  }
  const double sx = r.number("time_scale", 1.0, Range::any()),
               ox = r.number("time_offset", 0.0, Range::any());
  const double sy = r.number("scale", 1.0, Range::any()),
               oy = r.number("offset", 0.0, Range::any());
  if (sx == 0.0) r.fail("time_scale", "must not be zero");
  const bool has_points = r.has("points"), has_file = r.has("file");
  if (has_points == has_file)
    throwInputError(c.loc, "curve", c.name, "needs exactly one of 'points' or 'file'");
  LoadCurve curve;
  if (has_points) {
    const toml::node* n = r.node("points");
    const toml::array* a = n->as_array();
    if (!a) r.fail("points", "must be an array of [x, y] pairs", tomlValueStr(*n));
    std::vector<double> xs, ys;
    std::vector<SourceLoc> locs;
    for (const auto& e : *a) {
      const toml::array* p = e.as_array();
      if (!p || p->size() != 2) r.failAt(e, "each point must be [x, y]", tomlValueStr(e));
      auto x = (*p)[0].value<double>(), y = (*p)[1].value<double>();
      if (!x || !y) r.failAt(e, "point coordinates must be numbers", tomlValueStr(e));
      xs.push_back(*x * xf);
      ys.push_back(*y * yf);
      locs.push_back(r.ctx().locOf(e));
    }
    r.optString("file");
    r.optString("format");
    r.integer("id", -1, -1, std::numeric_limits<long>::max());
    r.optString("title");
    r.integer("time_column", 0, 0, 1000);
    r.integer("value_column", 1, 0, 1000);
    curve = LoadCurve::fromPoints(std::move(xs), std::move(ys), c.name, c.loc, std::move(locs));
  } else {
    r.numbers("points");
    CurveFileRequest req;
    req.path = r.optPath("file")->string();
    req.format = r.choice("format", {"csv", "keyword"}, std::string());
    req.keyword_id = r.integer("id", -1, -1, std::numeric_limits<long>::max());
    req.keyword_title = r.string("title", "");
    req.csv_x_column = static_cast<int>(r.integer("time_column", 0, 0, 1000));
    req.csv_y_column = static_cast<int>(r.integer("value_column", 1, 0, 1000));
    req.x_factor = xf;
    req.y_factor = yf;
    req.name = c.name;
    req.requested_at = r.locOf("file");
    curve = readCurveFile(req);
  }
  r.finish();
  c.curve = (sx != 1.0 || sy != 1.0 || ox != 0.0 || oy != 0.0) ? curve.transformed(sx, sy, ox, oy)
                                                               : curve;
  spec.curves.push_back(std::move(c));
}

void readBody(TableReader& r, Spec& spec) {
  BodySpec b;
  b.loc = r.loc();
  b.name = r.string("name");
  r.setName(b.name);
  b.mass = r.number("mass", Range::positive());
  b.inertia = readInertia(r);
  b.position = r.optVec3("position").value_or(Vec3::Zero());
  b.orientation = readOrientation(r, "orientation");
  b.velocity = r.optVec3("velocity").value_or(Vec3::Zero());
  const auto wg = r.optVec3("angular_velocity");
  const auto wb = r.optVec3("angular_velocity_body");
  if (wg && wb) r.fail("angular_velocity_body", "cannot be combined with angular_velocity");
  b.angular_velocity = wg ? *wg : (wb ? Vec3(b.orientation * *wb) : Vec3::Zero());
  b.fixed = r.boolean("fixed", false);
  r.finish();
  spec.bodies.push_back(std::move(b));
}

void readNode(TableReader& r, Spec& spec) {
  NodeSpec n;
  n.loc = r.loc();
  n.name = r.string("name");
  r.setName(n.name);
  n.mass = r.number("mass", 0.0, Range::nonNegative());
  n.position = r.vec3("position");
  n.velocity = r.optVec3("velocity").value_or(Vec3::Zero());
  n.tied_body = r.string("body", "");
  n.fixed = r.boolean("fixed", false);
  r.finish();
  spec.nodes.push_back(std::move(n));
}

void readSite(TableReader& r, Spec& spec) {
  SiteSpec s;
  s.loc = r.loc();
  s.name = r.string("name");
  r.setName(s.name);
  s.body = r.string("body");
  const auto local = r.optVec3("position");
  const auto global = r.optVec3("global_position");
  if (local.has_value() == global.has_value())
    throwInputError(s.loc, "site", s.name,
                    "needs exactly one of 'position' (body frame) or 'global_position'");
  r.finish();
  if (local) {
    s.position = *local;
  } else {
    // convert from the global frame with the body's initial pose
    if (s.body == "ground") {
      s.position = *global;
    } else {
      const BodySpec* body = nullptr;
      for (const auto& b : spec.bodies)
        if (b.name == s.body) body = &b;
      if (!body)
        throwInputError(
            s.loc, "site", s.name,
            fmt::format("body '{}' is unknown (define bodies before their sites)", s.body));
      s.position = body->orientation.conjugate() * (*global - body->position);
    }
  }
  spec.sites.push_back(std::move(s));
}

void readMotion(TableReader& r, Spec& spec) {
  MotionSpec m;
  m.loc = r.loc();
  m.target = r.string("target");
  m.name = r.string("name", m.target);
  r.setName(m.name);
  m.frame = readFrame(r, "frame", true);
  m.others_fixed = r.choice("others", {"free", "fixed"}, "free") == "fixed";
  m.until = r.optNumber("until");
  const char* keys[6] = {"x", "y", "z", "rx", "ry", "rz"};
  for (size_t k = 0; k < 6; ++k) m.dof[k] = readDof(r, keys[k]);
  r.finish();
  spec.motions.push_back(std::move(m));
}

void readThreePoint(TableReader& r, Spec& spec) {
  ThreePointMotionSpec tp;
  tp.loc = r.loc();
  tp.body = r.string("body");
  tp.name = r.string("name", tp.body);
  r.setName(tp.name);
  auto pts = r.tables("points");
  if (pts.size() != 3)
    r.fail("points", "must list exactly three points", fmt::format("{}", pts.size()),
           "3 tables { site = ..., x = ..., z = ... }");
  for (size_t p = 0; p < 3; ++p) {
    TableReader pr(*pts[p], r.ctx(), "three-point motion", tp.name);
    tp.sites[p] = pr.string("site");
    tp.point_dof[p][0] = readDof(pr, "x");
    tp.point_dof[p][1] = readDof(pr, "y");
    tp.point_dof[p][2] = readDof(pr, "z");
    pr.finish();
  }
  r.finish();
  spec.three_point_motions.push_back(std::move(tp));
}

void readLoad(TableReader& r, Spec& spec) {
  LoadSpec l;
  l.loc = r.loc();
  l.name = r.string("name");
  r.setName(l.name);
  l.target = r.string("target");
  l.moment = r.choice("kind", {"force", "moment"}, "force") == "moment";
  l.frame = readFrame(r, "frame", false);
  l.distribution = r.choice("distribution", {"mass", "equal", "each"}, "mass");  // node-set targets
  const char* keys[3] = {"x", "y", "z"};
  for (size_t k = 0; k < 3; ++k) {
    const toml::node* n = r.node(keys[k]);
    if (!n) continue;
    DofMotion& d = l.component[k];
    d.loc = r.ctx().locOf(*n);
    if (!n->is_table())
      r.fail(keys[k], "must be a table { curve = \"name\", scale = 1.0 }", tomlValueStr(*n));
    TableReader t(*n->as_table(), r.ctx(), "load", l.name);
    d.curve = t.string("curve");
    d.scale = t.number("scale", 1.0, Range::any());
    t.finish();
  }
  r.finish();
  spec.loads.push_back(std::move(l));
}

Spec buildSpec(toml::table& root, TomlContext& ctx, const std::vector<std::string>& overrides) {
  for (size_t i = 0; i < overrides.size(); ++i)
    applyOverride(root, overrides[i], static_cast<int>(i), ctx);
  Spec spec;
  spec.source_file = ctx.file;
  TableReader r(root, ctx, "scenario", "");
  const toml::node* fv = root.get("format_version");
  if (!fv)
    throwInputError(SourceLoc{ctx.file, 1, 1}, "scenario", "", "missing 'format_version'", {},
                    fmt::format("format_version = {}", kScenarioFormatVersion));
  const long ver = r.integer("format_version", 0, 0, 1000000);
  if (ver != kScenarioFormatVersion)
    r.fail("format_version", "is not supported by this necksim", fmt::format("{}", ver),
           fmt::format("{}", kScenarioFormatVersion));
  spec.title = r.string("title", "");
  if (const toml::table* sim = r.table("simulation")) {
    TableReader sr(*sim, ctx, "simulation");
    readSimulation(sr, spec);
  } else {
    throwInputError(SourceLoc{ctx.file, 1, 1}, "scenario", "", "missing [simulation] table", {},
                    "[simulation] with end_time");
  }
  if (const toml::table* out = r.table("output")) {
    TableReader orr(*out, ctx, "output");
    OutputSpec& o = spec.output;
    o.loc = orr.loc();
    const toml::node* cn = out->get("corridors");
    for (const auto& c : orr.strings("corridors"))
      o.corridors.push_back(ctx.resolvePath(*cn, c).string());
    o.report = orr.boolean("report", true);
    o.iso_mme = orr.boolean("iso_mme", true);
    o.opensim = orr.boolean("opensim", true);
    o.vtk = orr.boolean("vtk", true);
    o.criteria = orr.boolean("criteria", true);
    o.animation_interval_loc =
        orr.has("animation_interval") ? orr.locOf("animation_interval") : orr.loc();
    o.animation_interval = orr.number("animation_interval", 2e-3, Range::positive());
    o.test_name = orr.string("test_name", "");
    orr.finish();
  }
  for (const toml::table* t : r.tables("curve")) {
    TableReader cr(*t, ctx, "curve");
    readCurve(cr, spec);
  }
  for (const toml::table* t : r.tables("body")) {
    TableReader br(*t, ctx, "body");
    readBody(br, spec);
  }
  // builders (human models, ...) come after the plain bodies they may attach to
  for (const auto& b : scenarioBuilders()) {
    if (const toml::table* t = r.table(b.table)) {
      TableReader br(*t, ctx, b.table);
      b.build(br, spec);
      br.finish();
    }
  }
  for (const toml::table* t : r.tables("node")) {
    TableReader nr(*t, ctx, "node");
    readNode(nr, spec);
  }
  for (const toml::table* t : r.tables("site")) {
    TableReader sr(*t, ctx, "site");
    readSite(sr, spec);
  }
  for (const toml::table* t : r.tables("spring")) {
    TableReader sr(*t, ctx, "spring");
    readSpring(sr, spec, false);
  }
  for (const toml::table* t : r.tables("damper")) {
    TableReader sr(*t, ctx, "damper");
    readSpring(sr, spec, true);
  }
  for (const toml::table* t : r.tables("muscle")) {
    TableReader mr(*t, ctx, "muscle");
    readMuscle(mr, spec);
  }
  for (const toml::table* t : r.tables("nonlinear_spring")) {
    TableReader mr(*t, ctx, "nonlinear spring");
    readGeneralSpring(mr, spec);
  }
  for (const toml::table* t : r.tables("ligament")) {
    TableReader mr(*t, ctx, "ligament");
    readLigament(mr, spec);
  }
  for (const toml::table* t : r.tables("bushing")) {
    TableReader mr(*t, ctx, "bushing");
    readBushing(mr, spec);
  }
  for (const toml::table* t : r.tables("ellipsoid_contact")) {
    TableReader mr(*t, ctx, "ellipsoid contact");
    readEllipsoidContact(mr, spec);
  }
  for (const toml::table* t : r.tables("motion")) {
    TableReader mr(*t, ctx, "motion");
    readMotion(mr, spec);
  }
  for (const toml::table* t : r.tables("three_point_motion")) {
    TableReader mr(*t, ctx, "three-point motion");
    readThreePoint(mr, spec);
  }
  for (const toml::table* t : r.tables("load")) {
    TableReader lr(*t, ctx, "load");
    readLoad(lr, spec);
  }
  readControllers(r, spec);    // [[controller]] (io/scenario_controller.hpp)
  readSolidSections(r, spec);  // [[solid]], [[node_set]], [[tie]], [[contact]]
  for (const toml::table* t : r.tables("channel")) {
    TableReader cr(*t, ctx, "channel");
    readChannel(cr, spec);
  }
  readRangeChecks(r, spec);  // [[range_check]] (io/scenario_range_checks.hpp)
  r.finish();
  return spec;
}

Spec parseAndBuild(const std::string& text, const std::string& name,
                   const std::filesystem::path& base, const std::vector<std::string>& overrides) {
  TomlContext ctx;
  ctx.file = name;
  ctx.base_dir = base;
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw InputError(
        SourceLoc{name, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column)},
        fmt::format("TOML syntax: {}", e.description()));
  }
  return buildSpec(root, ctx, overrides);
}

}  // namespace

toml::table parseScenarioDocument(const std::string& path,
                                  const std::vector<std::string>& overrides, TomlContext& ctx) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInputError(SourceLoc{path, 0, 0}, "scenario", path, "cannot be opened for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  ctx.file = path;
  ctx.base_dir = std::filesystem::absolute(path).parent_path();
  toml::table root;
  try {
    root = toml::parse(ss.str(), path);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw InputError(
        SourceLoc{path, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column)},
        fmt::format("TOML syntax: {}", e.description()));
  }
  for (size_t i = 0; i < overrides.size(); ++i)
    applyOverride(root, overrides[i], static_cast<int>(i), ctx);
  return root;
}

Spec readScenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInputError(SourceLoc{path, 0, 0}, "scenario", path, "cannot be opened for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::filesystem::path base = std::filesystem::absolute(path).parent_path();
  return parseAndBuild(ss.str(), path, base, overrides);
}

Spec readScenarioString(const std::string& text, const std::string& name,
                        const std::vector<std::string>& overrides) {
  return parseAndBuild(text, name, std::filesystem::current_path(), overrides);
}

}  // namespace necksim::io
