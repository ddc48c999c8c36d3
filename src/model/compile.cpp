#include "model/compile.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "dynamics/timestep.hpp"
#include "model/channels.hpp"
#include "model/compile_context.hpp"
#include "model/compile_controllers.hpp"
#include "model/compile_solids.hpp"
#include "model/compile_tissue.hpp"
#include "model/names.hpp"

namespace necksim {
namespace {

std::string vecStr(const Vec3& v) {
  return fmt::format("[{:.6g}, {:.6g}, {:.6g}]", v.x(), v.y(), v.z());
}

// Principal decomposition: columns of P are the principal directions (right-handed).
void principal(const Mat3& I, Vec3& moments, Mat3& P) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(I);
  moments = es.eigenvalues();
  P = es.eigenvectors();
  if (P.determinant() < 0) P.col(2) = -P.col(2);
}

void checkInertia(const BodySpec& b) {
  const Mat3& I = b.inertia;
  if (!I.allFinite()) throwInputError(b.loc, "body", b.name, "inertia is not finite");
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * std::max(1.0, I.cwiseAbs().maxCoeff()))
    throwInputError(b.loc, "body", b.name, "inertia tensor is not symmetric");
  Vec3 m;
  Mat3 P;
  principal(I, m, P);
  if (m.minCoeff() <= 0)
    throwInputError(b.loc, "body", b.name, "inertia tensor is not positive definite",
                    fmt::format("principal moments {} kg m^2", vecStr(m)),
                    "all principal moments > 0");
  const double tol = 1e-9 * m.maxCoeff();
  if (m(0) + m(1) < m(2) - tol || m(0) + m(2) < m(1) - tol || m(1) + m(2) < m(0) - tol)
    throwInputError(b.loc, "body", b.name,
                    "inertia violates the triangle inequality (no mass distribution has it)",
                    fmt::format("principal moments {} kg m^2", vecStr(m)),
                    "I1 + I2 >= I3 for every ordering");
}

bool kindMatchesQuantity(MotionKind kind, units::Quantity q, bool rotational) {
  using units::Quantity;
  if (q == Quantity::Dimensionless) return true;  // undeclared: trust the user
  switch (kind) {
    case MotionKind::Displacement:
      return q == (rotational ? Quantity::Angle : Quantity::Length);
    case MotionKind::Velocity:
      return q == (rotational ? Quantity::AngularVelocity : Quantity::Velocity);
    case MotionKind::Acceleration:
      return q == (rotational ? Quantity::AngularAcceleration : Quantity::Acceleration);
    default:
      return true;
  }
}

const char* kindName(MotionKind k) {
  switch (k) {
    case MotionKind::Displacement:
      return "displacement";
    case MotionKind::Velocity:
      return "velocity";
    case MotionKind::Acceleration:
      return "acceleration";
    case MotionKind::Fixed:
      return "fixed";
    default:
      return "none";
  }
}

}  // namespace

PointHandle CompileContext::resolve(const PointRef& ref, std::string_view kind,
                                    std::string_view owner) const {
  if (ref.name == "ground") return PointHandle{PointHandle::Kind::Ground, -1, Vec3::Zero()};
  const EntityRef* e = names.find(ref.name);
  if (!e)
    throwInputError(ref.loc, kind, owner, fmt::format("refers to an unknown point '{}'", ref.name),
                    {}, fmt::format("a site, body or node name{}", names.suggest(ref.name)));
  switch (e->kind) {
    case EntityKind::Site:
      return m.sites.point[static_cast<size_t>(e->index)];
    case EntityKind::Body:
      return PointHandle{PointHandle::Kind::Body, e->index, Vec3::Zero()};
    case EntityKind::Node: {
      const size_t ni = static_cast<size_t>(e->index);
      if (m.nodes.tied_body[ni] >= 0)
        return PointHandle{PointHandle::Kind::Body, m.nodes.tied_body[ni], m.nodes.tied_local[ni]};
      return PointHandle{PointHandle::Kind::Node, e->index, Vec3::Zero()};
    }
    default:
      break;
  }
  throwInputError(ref.loc, kind, owner, fmt::format("'{}' is not a point", ref.name), {},
                  "a site, body or node");
}

Vec3 CompileContext::worldPos0(const PointHandle& h) const {
  switch (h.kind) {
    case PointHandle::Kind::Ground:
      return h.local;
    case PointHandle::Kind::Body:
      return m.bodies.x0[static_cast<size_t>(h.index)] +
             m.bodies.q0[static_cast<size_t>(h.index)] * h.local;
    case PointHandle::Kind::Node:
      return m.nodes.x0[static_cast<size_t>(h.index)];
  }
  return Vec3::Zero();
}

void rejectStep(const CurveSpec& c, std::string_view kind, std::string_view owner,
                std::string_view what) {
  const auto i = c.curve.firstStep();
  if (!i) return;
  throwInputError(c.loc, "curve", c.name,
                  fmt::format("has a step (points {} and {} at the same abscissa) but {} '{}' uses "
                              "it as {}, which cannot jump",
                              *i, *i + 1, kind, owner, what),
                  fmt::format("x = {}", c.curve.x()[*i]),
                  "strictly increasing abscissae (steps are for time functions: accelerations, "
                  "loads, activations)");
}

int CompileContext::curve(const std::string& name, const SourceLoc& loc, std::string_view kind,
                          std::string_view owner, std::string_view what, units::Quantity want,
                          bool time_function) const {
  auto it = curve_index.find(name);
  if (it == curve_index.end())
    throwInputError(loc, kind, owner, fmt::format("{} refers to an unknown curve '{}'", what, name),
                    {}, "the name of a [[curve]]");
  const auto q = spec.curves[static_cast<size_t>(it->second)].quantity;
  if (want != units::Quantity::Dimensionless && q != units::Quantity::Dimensionless && q != want)
    throwInputError(loc, kind, owner,
                    fmt::format("{}: curve '{}' holds a {}", what, name, units::quantityName(q)),
                    {}, fmt::format("a curve of {}", units::quantityName(want)));
  if (!time_function) rejectStep(spec.curves[static_cast<size_t>(it->second)], kind, owner, what);
  return it->second;
}

int CompileContext::body(const std::string& name, const SourceLoc& loc, std::string_view kind,
                         std::string_view owner, bool allow_ground) const {
  if (allow_ground && name == "ground") return -1;
  auto it = body_index.find(name);
  if (it == body_index.end())
    throwInputError(
        loc, kind, owner, fmt::format("body '{}' is unknown", name), {},
        fmt::format("a body name{}{}", allow_ground ? " or 'ground'" : "", names.suggest(name)));
  return it->second;
}

double Model::totalMass() const {
  double m = 0;
  for (size_t i = 0; i < bodies.size(); ++i) m += bodies.mass[i];
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes.tied_body[i] < 0) m += nodes.mass[i];
  return m;
}

Model compile(const Spec& input) {
  // hexahedral solids: mesh nodes become nodes, node-set motions/loads expand
  // (model/compile_solids.hpp)
  SolidPrep solid_prep;
  Spec expanded;
  if (hasSolids(input)) expanded = expandSolids(input, solid_prep);
  const Spec& spec = hasSolids(input) ? expanded : input;
  Model m;
  m.title = spec.title;
  m.source_file = spec.source_file;
  m.sim = spec.simulation;
  m.output = spec.output;
  const SimulationSpec& sim = spec.simulation;

  // --- simulation ---------------------------------------------------------------------------
  if (!(sim.end_time > sim.start_time))
    throwInputError(sim.loc, "simulation", "", "end_time must be after start_time",
                    fmt::format("start_time {} s, end_time {} s", sim.start_time, sim.end_time),
                    "end_time > start_time");
  if (!(sim.output_interval > 0))
    throwInputError(sim.loc, "simulation", "", "output_interval must be positive",
                    fmt::format("{}", sim.output_interval));
  if (!(sim.dt_safety > 0 && sim.dt_safety <= 1))
    throwInputError(sim.loc, "simulation", "", "dt_safety out of range",
                    fmt::format("{}", sim.dt_safety), "(0, 1]");
  m.output_start = sim.output_start.value_or(sim.start_time < 0 ? 0.0 : sim.start_time);
  if (m.output_start < sim.start_time || m.output_start > sim.end_time)
    throwInputError(sim.loc, "simulation", "", "output_start outside the simulated interval",
                    fmt::format("{} s", m.output_start),
                    fmt::format("[{}, {}] s", sim.start_time, sim.end_time));

  CompileContext ctx{spec, m, {}, {}, {}};
  auto& curve_index = ctx.curve_index;
  NameTable& names = ctx.names;

  // --- curves -------------------------------------------------------------------------------
  for (const auto& c : spec.curves) {
    if (c.name.empty()) throwInputError(c.loc, "curve", "", "has no name");
    if (!curve_index.emplace(c.name, static_cast<int>(m.curves.size())).second)
      throwInputError(c.loc, "curve", c.name, "name is used twice");
    m.curves.push_back(c.curve);
  }
  auto curveQuantity = [&](int idx) { return spec.curves[static_cast<size_t>(idx)].quantity; };

  // --- bodies (own properties; tied nodes join below) ---------------------------------------
  const size_t nb = spec.bodies.size();
  for (size_t i = 0; i < nb; ++i) {
    const BodySpec& b = spec.bodies[i];
    names.add(b.name, b.loc, "body", EntityRef{EntityKind::Body, static_cast<int>(i)});
    if (!std::isfinite(b.mass) || b.mass <= 0)
      throwInputError(b.loc, "body", b.name, "mass must be positive", fmt::format("{} kg", b.mass),
                      "> 0 kg");
    checkInertia(b);
    if (!b.position.allFinite() || !b.velocity.allFinite() || !b.angular_velocity.allFinite())
      throwInputError(b.loc, "body", b.name, "initial position or velocity is not finite");
  }

  // --- nodes ----------------------------------------------------------------------------------
  const size_t nn = spec.nodes.size();
  auto& body_index = ctx.body_index;
  for (size_t i = 0; i < nb; ++i) body_index[spec.bodies[i].name] = static_cast<int>(i);
  std::vector<std::vector<int>> tied_nodes(nb);
  for (size_t i = 0; i < nn; ++i) {
    const NodeSpec& n = spec.nodes[i];
    names.add(n.name, n.loc, "node", EntityRef{EntityKind::Node, static_cast<int>(i)});
    if (!std::isfinite(n.mass) || n.mass < 0)
      throwInputError(n.loc, "node", n.name, "mass must not be negative",
                      fmt::format("{} kg", n.mass), ">= 0 kg");
    if (!n.tied_body.empty()) {
      auto it = body_index.find(n.tied_body);
      if (it == body_index.end())
        throwInputError(n.loc, "node", n.name, "is tied to an unknown body",
                        fmt::format("'{}'", n.tied_body), "the name of a body");
      tied_nodes[static_cast<size_t>(it->second)].push_back(static_cast<int>(i));
    }
  }

  // composite bodies
  BodyTable& B = m.bodies;
  for (size_t i = 0; i < nb; ++i) {
    const BodySpec& b = spec.bodies[i];
    const Mat3 R0 = b.orientation.normalized().toRotationMatrix();
    double mass = b.mass;
    Vec3 c = b.mass * b.position;
    for (int ni : tied_nodes[i]) {
      mass += spec.nodes[static_cast<size_t>(ni)].mass;
      c += spec.nodes[static_cast<size_t>(ni)].mass * spec.nodes[static_cast<size_t>(ni)].position;
    }
    c /= mass;
    auto shift = [](double mm, const Vec3& d) {
      return mm * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
    };
    Mat3 Ig = R0 * b.inertia * R0.transpose() + shift(b.mass, b.position - c);
    for (int ni : tied_nodes[i]) {
      const auto& n = spec.nodes[static_cast<size_t>(ni)];
      Ig += shift(n.mass, n.position - c);
    }
    Vec3 moments;
    Mat3 P;
    principal(Ig, moments, P);
    B.name.push_back(b.name);
    B.loc.push_back(b.loc);
    B.mass.push_back(mass);
    B.inv_mass.push_back(b.fixed ? 0.0 : 1.0 / mass);
    B.inertia.push_back(moments);
    B.inv_inertia.push_back(b.fixed ? Vec3(Vec3::Zero()) : Vec3(moments.cwiseInverse()));
    B.user_from_principal.push_back(Quat(R0.transpose() * P).normalized());
    B.user_origin.push_back(P.transpose() * (b.position - c));
    B.fixed.push_back(b.fixed ? 1 : 0);
    B.mesh_file.push_back(b.mesh_file);
    B.mesh_rotation.push_back(b.mesh_rotation);
    B.mesh_translation.push_back(b.mesh_translation);
    for (const auto& f : b.mesh_triangles)
      for (int v : f)
        if (v < 0 || v >= static_cast<int>(b.mesh_vertices.size()))
          throwInputError(b.loc, "body", b.name, "inline mesh: triangle vertex index out of range",
                          fmt::format("{}", v));
    B.mesh_vertices.push_back(b.mesh_vertices);
    B.mesh_triangles.push_back(b.mesh_triangles);
    B.x0.push_back(c);
    // velocity of the composite CG from the rigid velocity field of the body
    const Vec3 w = b.angular_velocity;
    B.v0.push_back(b.velocity + w.cross(c - b.position));
    B.w0_body.push_back(P.transpose() * w);
    B.q0.push_back(Quat(P).normalized());
  }
  auto bodyLocal = [&](int bi, const Vec3& world) -> Vec3 {
    const size_t i = static_cast<size_t>(bi);
    return B.q0[i].conjugate() * (world - B.x0[i]);
  };

  NodeTable& N = m.nodes;
  for (size_t i = 0; i < nn; ++i) {
    const NodeSpec& n = spec.nodes[i];
    N.name.push_back(n.name);
    N.loc.push_back(n.loc);
    const bool tied = !n.tied_body.empty();
    const int bi = tied ? body_index[n.tied_body] : -1;
    N.mass.push_back(n.mass);
    N.inv_mass.push_back((n.fixed || tied || n.mass <= 0) ? 0.0 : 1.0 / n.mass);
    N.x0.push_back(n.position);
    N.v0.push_back(n.velocity);
    N.tied_body.push_back(bi);
    N.tied_local.push_back(tied ? bodyLocal(bi, n.position) : Vec3::Zero());
    N.fixed.push_back(n.fixed ? 1 : 0);
  }

  // --- sites ----------------------------------------------------------------------------------
  for (size_t i = 0; i < spec.sites.size(); ++i) {
    const SiteSpec& s = spec.sites[i];
    names.add(s.name, s.loc, "site", EntityRef{EntityKind::Site, static_cast<int>(i)});
    PointHandle h;
    if (s.body == "ground") {
      h.kind = PointHandle::Kind::Ground;
      h.local = s.position;
    } else {
      auto it = body_index.find(s.body);
      if (it == body_index.end())
        throwInputError(s.loc, "site", s.name, "is on an unknown body", fmt::format("'{}'", s.body),
                        "the name of a body or 'ground'");
      const BodySpec& b = spec.bodies[static_cast<size_t>(it->second)];
      const Vec3 world = b.position + b.orientation.normalized() * s.position;
      h.kind = PointHandle::Kind::Body;
      h.index = it->second;
      h.local = bodyLocal(it->second, world);
    }
    m.sites.name.push_back(s.name);
    m.sites.loc.push_back(s.loc);
    m.sites.point.push_back(h);
  }

  auto resolve = [&](const PointRef& ref, std::string_view kind, std::string_view owner) {
    return ctx.resolve(ref, kind, owner);
  };
  auto worldPos0 = [&](const PointHandle& h) { return ctx.worldPos0(h); };

  // --- springs --------------------------------------------------------------------------------
  for (size_t i = 0; i < spec.springs.size(); ++i) {
    const SpringSpec& s = spec.springs[i];
    names.add(s.name, s.loc, "spring", EntityRef{EntityKind::Element, static_cast<int>(i)});
    if (!(s.stiffness >= 0) || !std::isfinite(s.stiffness))
      throwInputError(s.loc, "spring", s.name, "stiffness must not be negative",
                      fmt::format("{} N/m", s.stiffness), ">= 0 N/m");
    if (!(s.damping >= 0) || !std::isfinite(s.damping))
      throwInputError(s.loc, "spring", s.name, "damping must not be negative",
                      fmt::format("{} N s/m", s.damping), ">= 0 N s/m");
    if (s.stiffness == 0 && s.damping == 0)
      throwInputError(s.loc, "spring", s.name, "has neither stiffness nor damping");
    const PointHandle a = resolve(s.a, "spring", s.name);
    const PointHandle b = resolve(s.b, "spring", s.name);
    if (a.kind == b.kind && a.index == b.index && a.kind != PointHandle::Kind::Node &&
        a.kind == PointHandle::Kind::Body)
      throwInputError(s.loc, "spring", s.name, "connects a body to itself",
                      fmt::format("'{}'", B.name[static_cast<size_t>(a.index)]),
                      "two different bodies, nodes or ground");
    if (a.kind == PointHandle::Kind::Ground && b.kind == PointHandle::Kind::Ground)
      throwInputError(s.loc, "spring", s.name, "connects ground to ground");
    const double L0 = s.rest_length.value_or((worldPos0(b) - worldPos0(a)).norm());
    if (!(L0 >= 0))
      throwInputError(s.loc, "spring", s.name, "rest_length must not be negative",
                      fmt::format("{} m", L0));
    m.springs.name.push_back(s.name);
    m.springs.loc.push_back(s.loc);
    m.springs.a.push_back(a);
    m.springs.b.push_back(b);
    m.springs.k.push_back(s.stiffness);
    m.springs.c.push_back(s.damping);
    m.springs.rest_length.push_back(L0);
    m.springs.tension_only.push_back(s.tension_only ? 1 : 0);
  }

  compileControllers(ctx);  // before the muscles they drive (model/compile_controllers.hpp)
  compileDiscreteElements(ctx);

  // --- prescribed motion ------------------------------------------------------------------------
  m.body_motion.assign(nb, -1);
  m.body_three_point.assign(nb, -1);
  m.node_motion.assign(nn, -1);
  auto compileDof = [&](const DofMotion& d, bool rotational, std::string_view owner,
                        std::string_view dofname) {
    CompiledDof c;
    c.kind = d.kind;
    c.scale = d.scale;
    if (d.kind == MotionKind::Displacement || d.kind == MotionKind::Velocity ||
        d.kind == MotionKind::Acceleration) {
      auto it = curve_index.find(d.curve);
      if (it == curve_index.end())
        throwInputError(d.loc, "motion", owner,
                        fmt::format("{} of '{}' refers to an unknown curve", dofname, d.curve), {},
                        "the name of a [[curve]]");
      c.curve = it->second;
      if (d.kind != MotionKind::Acceleration)  // a jump in position or velocity is not a motion
        rejectStep(spec.curves[static_cast<size_t>(it->second)], "motion", owner,
                   fmt::format("the {} of {}", kindName(d.kind), dofname));
      const auto q = curveQuantity(it->second);
      if (!kindMatchesQuantity(d.kind, q, rotational))
        throwInputError(d.loc, "motion", owner,
                        fmt::format("{} is prescribed by {} but curve '{}' holds a {}", dofname,
                                    kindName(d.kind), d.curve, units::quantityName(q)),
                        {},
                        fmt::format("a curve whose quantity is the {} of a {}", kindName(d.kind),
                                    rotational ? "rotation" : "translation"));
    }
    return c;
  };
  for (size_t i = 0; i < spec.motions.size(); ++i) {
    const MotionSpec& ms = spec.motions[i];
    const EntityRef* e = names.find(ms.target);
    if (!e || (e->kind != EntityKind::Body && e->kind != EntityKind::Node))
      throwInputError(ms.loc, "motion", ms.name,
                      fmt::format("target '{}' is not a body or node", ms.target), {},
                      fmt::format("a body or node name{}", names.suggest(ms.target)));
    CompiledMotion cm;
    cm.name = ms.name.empty() ? ms.target : ms.name;
    cm.loc = ms.loc;
    cm.is_body = e->kind == EntityKind::Body;
    cm.index = e->index;
    cm.frame = ms.frame;
    if (ms.until) cm.until = *ms.until;
    const char* dofnames[6] = {"x", "y", "z", "rx", "ry", "rz"};
    for (int k = 0; k < 3; ++k) {
      DofMotion d = ms.dof[static_cast<size_t>(k)];
      if (d.kind == MotionKind::None && ms.others_fixed && !d.explicit_free)
        d.kind = MotionKind::Fixed;
      cm.trans[static_cast<size_t>(k)] = compileDof(d, false, cm.name, dofnames[k]);
    }
    bool any_rot = false;
    for (int k = 0; k < 3; ++k)
      any_rot |= ms.dof[static_cast<size_t>(3 + k)].kind != MotionKind::None;
    if (!cm.is_body && any_rot)
      throwInputError(ms.loc, "motion", cm.name, "prescribes a rotation of a node",
                      fmt::format("node '{}'", ms.target), "rotations only for bodies");
    cm.rotation_prescribed = cm.is_body && (any_rot || ms.others_fixed);
    for (int k = 0; k < 3; ++k) {
      DofMotion d = ms.dof[static_cast<size_t>(3 + k)];
      if (d.kind == MotionKind::None && cm.rotation_prescribed && d.explicit_free)
        throwInputError(
            d.loc, "motion", cm.name,
            fmt::format("{} is \"free\" but the rotation is prescribed", dofnames[3 + k]), {},
            "rotations all free or all prescribed (a given rotation, or others = \"fixed\", holds "
            "the other two)");
      if (d.kind == MotionKind::None && cm.rotation_prescribed) d.kind = MotionKind::Fixed;
      cm.rot[static_cast<size_t>(k)] = compileDof(d, true, cm.name, dofnames[3 + k]);
    }
    if (ms.frame == MotionFrame::Body) {
      int given = 0;
      for (const auto& d : cm.trans) given += d.kind != MotionKind::None;
      if (given != 0 && given != 3)
        throwInputError(
            ms.loc, "motion", cm.name,
            "in the moving body frame the translation must be prescribed on all three axes or none",
            fmt::format("{} of 3", given),
            "x, y and z (use others = \"fixed\") or frame = \"global\"");
      for (const auto& d : cm.trans)
        if (d.kind == MotionKind::Displacement)
          throwInputError(ms.loc, "motion", cm.name,
                          "a displacement cannot be given in the moving body frame", {},
                          "frame = \"global\" or \"body_initial\", or a velocity/acceleration");
      for (const auto& d : cm.rot)
        if (d.kind == MotionKind::Displacement)
          throwInputError(
              ms.loc, "motion", cm.name, "rotation angles cannot be given in the moving body frame",
              {}, "frame = \"global\" or \"body_initial\", or an angular velocity/acceleration");
    }
    if (cm.is_body && ms.frame == MotionFrame::BodyInitial) {
      const BodySpec& b = spec.bodies[static_cast<size_t>(cm.index)];
      cm.axes = b.orientation.normalized().toRotationMatrix();
    }
    if (cm.is_body) {
      if (m.body_motion[static_cast<size_t>(cm.index)] >= 0)
        throwInputError(ms.loc, "motion", cm.name,
                        fmt::format("body '{}' already has a prescribed motion", ms.target));
      if (spec.bodies[static_cast<size_t>(cm.index)].fixed)
        throwInputError(ms.loc, "motion", cm.name, fmt::format("body '{}' is fixed", ms.target));
      m.body_motion[static_cast<size_t>(cm.index)] = static_cast<int>(m.motions.size());
    } else {
      if (N.tied_body[static_cast<size_t>(cm.index)] >= 0)
        throwInputError(ms.loc, "motion", cm.name,
                        fmt::format("node '{}' is tied to a body: prescribe the body", ms.target));
      if (m.node_motion[static_cast<size_t>(cm.index)] >= 0)
        throwInputError(ms.loc, "motion", cm.name,
                        fmt::format("node '{}' already has a prescribed motion", ms.target));
      m.node_motion[static_cast<size_t>(cm.index)] = static_cast<int>(m.motions.size());
    }
    m.motions.push_back(cm);
  }
  for (size_t i = 0; i < spec.three_point_motions.size(); ++i) {
    const ThreePointMotionSpec& tp = spec.three_point_motions[i];
    auto it = body_index.find(tp.body);
    if (it == body_index.end())
      throwInputError(tp.loc, "three-point motion", tp.name,
                      fmt::format("body '{}' is unknown", tp.body), {},
                      fmt::format("a body name{}", names.suggest(tp.body)));
    const size_t bi = static_cast<size_t>(it->second);
    if (m.body_motion[bi] >= 0 || m.body_three_point[bi] >= 0 || B.fixed[bi])
      throwInputError(tp.loc, "three-point motion", tp.name,
                      fmt::format("body '{}' already has a prescribed motion", tp.body));
    CompiledThreePoint c;
    c.name = tp.name.empty() ? tp.body : tp.name;
    c.loc = tp.loc;
    c.body = it->second;
    for (int p = 0; p < 3; ++p) {
      const PointHandle h =
          resolve(PointRef{tp.sites[static_cast<size_t>(p)], tp.loc}, "three-point motion", c.name);
      if (h.kind != PointHandle::Kind::Body || h.index != it->second)
        throwInputError(tp.loc, "three-point motion", c.name,
                        fmt::format("point '{}' is not on body '{}'",
                                    tp.sites[static_cast<size_t>(p)], tp.body));
      c.p0[static_cast<size_t>(p)] = worldPos0(h);
      for (int k = 0; k < 3; ++k)
        c.dof[static_cast<size_t>(p)][static_cast<size_t>(k)] =
            compileDof(tp.point_dof[static_cast<size_t>(p)][static_cast<size_t>(k)], false, c.name,
                       fmt::format("{}.{}", tp.sites[static_cast<size_t>(p)], "xyz"[k]));
    }
    const Vec3 e1 = c.p0[1] - c.p0[0], e2 = c.p0[2] - c.p0[0];
    if (e1.cross(e2).norm() < 1e-6 * std::max(1e-12, e1.squaredNorm() + e2.squaredNorm()))
      throwInputError(tp.loc, "three-point motion", c.name,
                      "the three points are collinear: they do not fix a rotation");
    m.body_three_point[bi] = static_cast<int>(m.three_point.size());
    m.three_point.push_back(c);
  }

  // free nodes must have mass
  for (size_t i = 0; i < nn; ++i)
    if (N.tied_body[i] < 0 && !N.fixed[i] && m.node_motion[i] < 0 && N.mass[i] <= 0)
      throwInputError(N.loc[i], "node", N.name[i], "a free node needs a positive mass",
                      fmt::format("{} kg", N.mass[i]),
                      "> 0 kg, or tie it to a body, fix it, or prescribe its motion");

  // --- loads ---------------------------------------------------------------------------------
  for (const LoadSpec& ls : spec.loads) {
    CompiledLoad cl;
    cl.name = ls.name;
    cl.point = resolve(PointRef{ls.target, ls.loc}, "load", ls.name);
    cl.moment = ls.moment;
    cl.body_frame = ls.frame == MotionFrame::Body;
    if (cl.point.kind == PointHandle::Kind::Ground)
      throwInputError(ls.loc, "load", ls.name, "acts on ground");
    if (cl.moment && cl.point.kind != PointHandle::Kind::Body)
      throwInputError(ls.loc, "load", ls.name, "a moment needs a body (or a site on one) as target",
                      fmt::format("'{}'", ls.target));
    if (cl.body_frame && cl.point.kind != PointHandle::Kind::Body)
      throwInputError(ls.loc, "load", ls.name,
                      "frame = \"body\" needs a body (or a site on one) as target");
    for (int k = 0; k < 3; ++k) {
      const DofMotion& d = ls.component[static_cast<size_t>(k)];
      CompiledDof c;
      c.scale = d.scale;
      if (!d.curve.empty()) {
        auto it = curve_index.find(d.curve);
        if (it == curve_index.end())
          throwInputError(
              d.loc, "load", ls.name,
              fmt::format("component {} refers to an unknown curve '{}'", "xyz"[k], d.curve));
        c.curve = it->second;
        c.kind = MotionKind::Displacement;  // "active"
        const auto q = curveQuantity(it->second);
        const auto want = cl.moment ? units::Quantity::Moment : units::Quantity::Force;
        if (q != units::Quantity::Dimensionless && q != want)
          throwInputError(d.loc, "load", ls.name,
                          fmt::format("curve '{}' holds a {}", d.curve, units::quantityName(q)), {},
                          fmt::format("a {} curve", units::quantityName(want)));
      }
      cl.component[static_cast<size_t>(k)] = c;
    }
    m.loads.push_back(cl);
  }

  if (hasSolids(spec)) compileSolids(ctx, solid_prep);

  // --- channels -------------------------------------------------------------------------------
  compileChannels(spec, m, names);
  compileTissue(spec, m);  // range checks and tissue channels (model/compile_tissue.hpp)

  indexPathSlots(m.paths, m.bodies.size());  // the kernels' layout of the path points

  // --- time step ----------------------------------------------------------------------------
  m.dt = chooseTimeStep(m);
  return m;
}

}  // namespace necksim
