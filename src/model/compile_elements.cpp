// compile() of the discrete element families: paths, Hill muscles, general nonlinear springs,
// ligaments and 6-DOF bushings.
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "model/compile_context.hpp"
#include "model/compile_controllers.hpp"

namespace necksim {
namespace {

namespace hill = forces::hill;
namespace act = forces::activation;
namespace gs = forces::general_spring;
namespace lig = forces::ligament;

}  // namespace

void indexPathSlots(PathTable& P, size_t bodies) {
  // order: body points by body, then ground points, then node points; equal points merge
  auto rank = [&](const PointHandle& h) {
    switch (h.kind) {
      case PointHandle::Kind::Body:
        return static_cast<std::int64_t>(h.index);
      case PointHandle::Kind::Ground:
        return static_cast<std::int64_t>(bodies);
      case PointHandle::Kind::Node:
        return static_cast<std::int64_t>(bodies) + 1 + h.index;
    }
    return std::int64_t{0};
  };
  auto less = [&](const PointHandle& a, const PointHandle& b) {
    const auto ra = rank(a), rb = rank(b);
    if (ra != rb) return ra < rb;
    const Vec3& u = a.local;
    const Vec3& v = b.local;
    return std::tie(u.x(), u.y(), u.z()) < std::tie(v.x(), v.y(), v.z());
  };
  std::vector<std::int32_t> order(P.point.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::int32_t>(i);
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return less(P.point[static_cast<size_t>(a)], P.point[static_cast<size_t>(b)]);
  });
  P.slot.assign(P.point.size(), -1);
  P.local_x.clear();
  P.local_y.clear();
  P.local_z.clear();
  P.slot_node.clear();
  P.body_slots.assign(bodies + 1, 0);
  const PointHandle* prev = nullptr;
  for (const std::int32_t i : order) {
    const PointHandle& h = P.point[static_cast<size_t>(i)];
    if (!prev || less(*prev, h)) {  // a new distinct point
      P.local_x.push_back(h.local.x());
      P.local_y.push_back(h.local.y());
      P.local_z.push_back(h.local.z());
      P.slot_node.push_back(h.kind == PointHandle::Kind::Node ? h.index : -1);
      if (h.kind == PointHandle::Kind::Body) ++P.body_slots[static_cast<size_t>(h.index) + 1];
    }
    P.slot[static_cast<size_t>(i)] = static_cast<std::int32_t>(P.slot_node.size()) - 1;
    prev = &h;
  }
  for (size_t b = 0; b < bodies; ++b) P.body_slots[b + 1] += P.body_slots[b];
}

namespace {

// Adds a path to the model; returns its index and its initial length.
int addPath(CompileContext& ctx, const std::vector<PointRef>& path, std::string_view kind,
            const std::string& name, const SourceLoc& loc, double* length0) {
  if (path.size() < 2)
    throwInputError(loc, kind, name, "path needs at least two points",
                    fmt::format("{} point(s)", path.size()),
                    "origin, optional via points, insertion");
  PathTable& P = ctx.m.paths;
  double L = 0;
  Vec3 prev = Vec3::Zero();
  bool two_bodies = false;
  PointHandle first{};
  for (size_t i = 0; i < path.size(); ++i) {
    const PointHandle h = ctx.resolve(path[i], kind, name);
    const Vec3 x = ctx.worldPos0(h);
    if (i > 0)
      L += (x - prev).norm();
    else
      first = h;
    if (i > 0 &&
        (h.kind != first.kind || h.index != first.index || h.kind == PointHandle::Kind::Node))
      two_bodies = true;
    prev = x;
    P.point.push_back(h);
  }
  P.offset.push_back(static_cast<std::int32_t>(P.point.size()));
  if (!two_bodies)
    throwInputError(loc, kind, name,
                    "all path points are on the same body: the element would do nothing");
  if (!(L > 0)) throwInputError(loc, kind, name, "initial path length is zero", "0 m", "> 0 m");
  *length0 = L;
  return static_cast<int>(P.size()) - 1;
}

act::Source compileActivation(const CompileContext& ctx, const MuscleSpec& s) {
  const ActivationSpec& a = s.activation;
  act::Source src;
  switch (a.kind) {
    case ActivationSpec::Kind::Constant:
      src = act::Constant{a.level};
      break;
    case ActivationSpec::Kind::Curve: {
      const int c =
          ctx.curve(a.curve, a.loc, "muscle", s.name, "activation", units::Quantity::Dimensionless,
                    /*time_function=*/true);
      // an activation is a number in [0, 1]: a curve of a physical quantity (a force whose values
      // happen to lie in [0, 1]) is a wrong reference, not an activation
      const auto q = ctx.spec.curves[static_cast<size_t>(c)].quantity;
      if (q != units::Quantity::Dimensionless)
        throwInputError(
            a.loc, "muscle", s.name,
            fmt::format("activation: curve '{}' holds a {}", a.curve, units::quantityName(q)), {},
            "a dimensionless curve (no quantity, or quantity = \"dimensionless\")");
      src = act::Curve{ctx.m.curves[static_cast<size_t>(c)]};
      break;
    }
    case ActivationSpec::Kind::Feedback:  // its tone, the activation at rest (the muscle was just
                                          // added to feedback_muscles)
      src = act::Constant{forces::control::neuralInput(ctx.m.feedback_muscles.back().input, 0.0)};
      break;
    case ActivationSpec::Kind::Step: {
      act::StepParams p;
      p.A_init = a.A_init;
      p.E_init = a.E_init;
      p.T_ref = a.T_ref;
      p.T_nc = a.T_nc;
      p.T_a = a.T_a;
      p.form = a.as_printed ? act::Eq5Form::AsPrinted : act::Eq5Form::Dynamics;
      src = p;
      break;
    }
  }
  act::validate(src, a.loc.file.empty() ? s.loc : a.loc, s.name);
  return src;
}

void compileMuscles(CompileContext& ctx) {
  MuscleTable& M = ctx.m.muscles;
  for (size_t i = 0; i < ctx.spec.muscles.size(); ++i) {
    const MuscleSpec& s = ctx.spec.muscles[i];
    ctx.names.add(
        s.name, s.loc, "muscle",
        EntityRef{EntityKind::Element, static_cast<int>(i), static_cast<int>(Family::Muscle)});
    double L0 = 0;
    const int path = addPath(ctx, s.path, "muscle", s.name, s.loc, &L0);
    hill::HillParams p;
    p.F_max = s.F_max;
    p.L_ofib = s.L_ofib.value_or(L0);
    p.aL_opt = s.aL_opt;
    p.C_sh = s.C_sh;
    p.v_max = s.v_max;
    p.C_short = s.C_short;
    p.C_leng = s.C_leng;
    p.C_mvl = s.C_mvl;
    p.C_damp = s.C_damp;
    p.use_force_velocity = s.force_velocity;
    p.passive = s.passive;
    p.passive_strain_at_fmax = s.passive ? s.passive_strain_at_fmax : hill::kUnset;
    p.passive_shape = s.passive ? s.passive_shape : hill::kUnset;
    if (!s.force_velocity) {
      // F_v == 1: the velocity constants are not used; keep them valid for validate()
      if (!(p.v_max > 0)) p.v_max = 1.0;
      if (!(p.C_short > 0)) p.C_short = 1.0;
      if (!(p.C_leng > 0)) p.C_leng = 1.0;
      if (!(p.C_mvl > 0)) p.C_mvl = 1.0;
    }
    hill::validate(p, s.loc, s.name);
    M.name.push_back(s.name);
    M.loc.push_back(s.loc);
    M.group.push_back(s.group);
    M.side.push_back(s.side);
    M.role.push_back(s.role);
    M.path.push_back(path);
    M.params.push_back(p);
    // closed loop: a controller drives it (model/compile_controllers.hpp)
    const bool feedback = s.activation.kind == ActivationSpec::Kind::Feedback;
    M.feedback.push_back(feedback ? compileFeedbackMuscle(ctx, s, static_cast<int>(i)) : -1);
    M.activation.push_back(compileActivation(ctx, s));
  }
}

void compileGeneralSprings(CompileContext& ctx) {
  GeneralSpringTable& G = ctx.m.general_springs;
  for (size_t i = 0; i < ctx.spec.general_springs.size(); ++i) {
    const GeneralSpringSpec& s = ctx.spec.general_springs[i];
    ctx.names.add(s.name, s.loc, "nonlinear spring",
                  EntityRef{EntityKind::Element, static_cast<int>(i),
                            static_cast<int>(Family::GeneralSpring)});
    double L0 = 0;
    const int path = addPath(ctx, s.path, "nonlinear spring", s.name, s.loc, &L0);
    gs::Params p;
    const auto lin = LoadCurve::Extrapolation::Linear;
    p.f = ctx.m
              .curves[static_cast<size_t>(
                  ctx.curve(s.f, s.loc, "nonlinear spring", s.name, "f", units::Quantity::Force))]
              .withExtrapolation(lin);
    p.A = s.A;
    p.B = s.B;
    p.D = s.B != 0.0 ? s.D : gs::Params{}.D;
    if (!s.g.empty())
      p.g = ctx.m.curves[static_cast<size_t>(
          ctx.curve(s.g, s.loc, "nonlinear spring", s.name, "g", units::Quantity::Dimensionless))];
    p.C = s.C;
    if (s.hysteresis) {
      p.unloading = gs::Unloading::Hysteresis;
      if (s.f_unload.empty())
        throwInputError(s.loc, "nonlinear spring", s.name,
                        "unloading = \"hysteresis\" needs f_unload");
      p.f_unload =
          ctx.m
              .curves[static_cast<size_t>(ctx.curve(s.f_unload, s.loc, "nonlinear spring", s.name,
                                                    "f_unload", units::Quantity::Force))]
              .withExtrapolation(lin);
      p.K_unload = s.K_unload;
    }
    gs::validate(p, s.loc, s.name);
    G.name.push_back(s.name);
    G.loc.push_back(s.loc);
    G.path.push_back(path);
    G.params.push_back(std::move(p));
    G.rest_length.push_back(s.rest_length.value_or(L0));
  }
}

void compileLigaments(CompileContext& ctx) {
  LigamentTable& L = ctx.m.ligaments;
  for (size_t i = 0; i < ctx.spec.ligaments.size(); ++i) {
    const LigamentSpec& s = ctx.spec.ligaments[i];
    ctx.names.add(
        s.name, s.loc, "ligament",
        EntityRef{EntityKind::Element, static_cast<int>(i), static_cast<int>(Family::Ligament)});
    double L0 = 0;
    const int path = addPath(ctx, s.path, "ligament", s.name, s.loc, &L0);
    lig::Params p;
    p.curve = ctx.m
                  .curves[static_cast<size_t>(ctx.curve(s.curve, s.loc, "ligament", s.name, "curve",
                                                        units::Quantity::Force))]
                  .withExtrapolation(LoadCurve::Extrapolation::Linear);
    p.slack = s.slack;
    p.pre_deflection = s.pre_deflection;
    if (s.rate == "multiplier") {
      p.rate = lig::RateModel::MultiplierCurve;
      if (s.rate_multiplier.empty())
        throwInputError(s.loc, "ligament", s.name, "rate = \"multiplier\" needs rate_multiplier");
      p.rate_multiplier = ctx.m.curves[static_cast<size_t>(
          ctx.curve(s.rate_multiplier, s.loc, "ligament", s.name, "rate_multiplier"))];
    } else if (s.rate == "viscous") {
      p.rate = lig::RateModel::LinearViscous;
      p.damping = s.damping;
    }
    p.failure = s.failure;
    if (s.failure) {
      p.failure_deflection = s.failure_deflection;
      p.failure_softening = s.failure_softening;
    }
    lig::validate(p, s.loc, s.name);
    if (!(s.scale > 0) || !std::isfinite(s.scale))
      throwInputError(s.loc, "ligament", s.name, "scale must be positive",
                      fmt::format("{}", s.scale), "> 0");
    L.name.push_back(s.name);
    L.type.push_back(s.type);
    L.level.push_back(s.level);
    L.loc.push_back(s.loc);
    L.path.push_back(path);
    L.params.push_back(std::move(p));
    L.rest_length.push_back(s.rest_length.value_or(L0));
    L.scale.push_back(s.scale);
    L.initial_length.push_back(L0);
  }
}

void compileBushings(CompileContext& ctx) {
  BushingTable& B = ctx.m.bushings;
  const BodyTable& bodies = ctx.m.bodies;
  for (size_t i = 0; i < ctx.spec.bushings.size(); ++i) {
    const BushingSpec& s = ctx.spec.bushings[i];
    ctx.names.add(
        s.name, s.loc, "bushing",
        EntityRef{EntityKind::Element, static_cast<int>(i), static_cast<int>(Family::Bushing)});
    const int a = ctx.body(s.body_a, s.loc, "bushing", s.name, true);
    const int b = ctx.body(s.body_b, s.loc, "bushing", s.name, true);
    if (a == b)
      throwInputError(s.loc, "bushing", s.name, "connects a body to itself",
                      fmt::format("'{}'", s.body_a));
    const Quat frame = s.orientation.normalized();
    auto local = [&](int body, Vec3& off, Quat& q) {
      if (body < 0) {
        off = s.position;
        q = frame;
      } else {
        const size_t bi = static_cast<size_t>(body);
        off = bodies.q0[bi].conjugate() * (s.position - bodies.x0[bi]);
        q = (bodies.q0[bi].conjugate() * frame).normalized();
      }
    };
    Vec3 oa, ob;
    Quat qa, qb;
    local(a, oa, qa);
    local(b, ob, qb);
    std::array<BushingDof, 6> dof;
    bool any = false;
    static const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
    for (size_t k = 0; k < 6; ++k) {
      const BushingDofSpec& d = s.dof[k];
      BushingDof& c = dof[k];
      if (!d.active) continue;
      any = true;
      c.active = true;
      c.damping = d.damping;
      c.damping_reference_stiffness = d.damping_reference_stiffness;
      c.scale = d.scale;
      c.sign_mode = d.sign_mode;
      if (!d.curve.empty()) {
        const auto want = k < 3 ? units::Quantity::Force : units::Quantity::Moment;
        c.has_curve = true;
        c.curve = ctx.m
                      .curves[static_cast<size_t>(
                          ctx.curve(d.curve, d.loc, "bushing", s.name, names[k], want))]
                      .withExtrapolation(LoadCurve::Extrapolation::Linear);
        if (std::abs(c.curve.value(0.0)) > 1e-9 * std::max(1.0, c.curve.yMaxAbs()))
          throwInputError(
              d.loc, "bushing", s.name,
              fmt::format("{} curve '{}' does not pass through zero", names[k], d.curve),
              fmt::format("{} at zero deflection", c.curve.value(0.0)),
              "0 (no force without deflection)");
      } else {
        c.stiffness = d.stiffness;
      }
      if (!(c.damping >= 0) || !(c.stiffness >= 0) || !(c.scale > 0) ||
          !(c.damping_reference_stiffness >= 0))
        throwInputError(d.loc, "bushing", s.name,
                        fmt::format("{}: stiffness, damping, damping_reference_stiffness and "
                                    "scale must not be negative",
                                    names[k]));
    }
    if (!any)
      throwInputError(s.loc, "bushing", s.name, "has no active degree of freedom", {},
                      "at least one of x y z rx ry rz");
    B.name.push_back(s.name);
    B.loc.push_back(s.loc);
    B.body_a.push_back(a);
    B.body_b.push_back(b);
    B.offset_a.push_back(oa);
    B.offset_b.push_back(ob);
    B.frame_a.push_back(qa);
    B.frame_b.push_back(qb);
    B.dof.push_back(dof);
    B.until.push_back(s.until.value_or(std::numeric_limits<double>::infinity()));
  }
}

void compileEllipsoidContacts(CompileContext& ctx) {
  EllipsoidContactTable& C = ctx.m.ellipsoid_contacts;
  const BodyTable& bodies = ctx.m.bodies;
  for (size_t i = 0; i < ctx.spec.ellipsoid_contacts.size(); ++i) {
    const EllipsoidContactSpec& s = ctx.spec.ellipsoid_contacts[i];
    const char* kind = "ellipsoid contact";
    ctx.names.add(s.name, s.loc, kind,
                  EntityRef{EntityKind::Element, static_cast<int>(i),
                            static_cast<int>(Family::EllipsoidContact)});
    const int e = ctx.body(s.ellipsoid_body, s.loc, kind, s.name, false);
    const int p = ctx.body(s.plane_body, s.loc, kind, s.name, true);
    if (e == p)
      throwInputError(s.loc, kind, s.name, "puts the ellipsoid and the plane on the same body",
                      fmt::format("'{}'", s.ellipsoid_body));
    if (!(s.semi_axes.minCoeff() > 0))
      throwInputError(
          s.loc, kind, s.name, "semi-axes must be positive",
          fmt::format("[{}, {}, {}]", s.semi_axes.x(), s.semi_axes.y(), s.semi_axes.z()));
    if (std::abs(s.plane_normal.norm() - 1.0) > 1e-9)
      throwInputError(s.loc, kind, s.name, "plane normal must be a unit vector");
    if (s.bounded &&
        (std::abs(s.plane_u.dot(s.plane_normal)) > 1e-9 || std::abs(s.plane_u.norm() - 1.0) > 1e-9))
      throwInputError(s.loc, kind, s.name, "the plane's u axis must be a unit vector in the plane");
    if (s.bounded && !(s.extent[0] < s.extent[1] && s.extent[2] < s.extent[3]))
      throwInputError(
          s.loc, kind, s.name, "the plane extent is empty",
          fmt::format("[{}, {}, {}, {}]", s.extent[0], s.extent[1], s.extent[2], s.extent[3]),
          "[u_min, u_max, w_min, w_max] with min < max");
    const size_t ei = static_cast<size_t>(e);
    const Mat3 Re = bodies.q0[ei].toRotationMatrix();
    C.name.push_back(s.name);
    C.loc.push_back(s.loc);
    C.body_e.push_back(e);
    C.body_p.push_back(p);
    C.centre.push_back(Re.transpose() * (s.centre - bodies.x0[ei]));
    C.axes.push_back(Re.transpose() * s.orientation.normalized().toRotationMatrix());
    C.semi_axes.push_back(s.semi_axes);
    if (p < 0) {
      C.plane_point.push_back(s.plane_point);
      C.plane_normal.push_back(s.plane_normal);
      C.plane_u.push_back(s.plane_u);
    } else {
      const size_t pi = static_cast<size_t>(p);
      const Mat3 Rp = bodies.q0[pi].toRotationMatrix();
      C.plane_point.push_back(Rp.transpose() * (s.plane_point - bodies.x0[pi]));
      C.plane_normal.push_back(Rp.transpose() * s.plane_normal);
      C.plane_u.push_back(Rp.transpose() * s.plane_u);
    }
    C.bounded.push_back(s.bounded ? 1 : 0);
    C.extent.push_back(s.extent);
    contact::PenaltyParams par;
    LoadCurve curve;
    if (!s.curve.empty()) {
      curve = ctx.m.curves[static_cast<size_t>(
          ctx.curve(s.curve, s.loc, kind, s.name, "force", units::Quantity::Force))];
      if (curve.xMin() > 0 || std::abs(curve.value(0.0)) > 1e-9 * std::max(1.0, curve.yMaxAbs()))
        throwInputError(
            s.loc, kind, s.name,
            fmt::format(
                "force-penetration curve '{}' must start at zero penetration with zero force",
                s.curve));
      par.normal_law = contact::NormalLaw::Curve;
    } else {
      if (!(s.stiffness > 0))
        throwInputError(s.loc, kind, s.name,
                        "needs a force-penetration curve or a positive stiffness");
      par.normal_law = contact::NormalLaw::Linear;
      par.stiffness = s.stiffness;
    }
    par.damping_ratio = s.damping_ratio;
    par.friction = s.friction == "spring" ? contact::FrictionLaw::ElasticSpring
                   : s.friction == "tanh" ? contact::FrictionLaw::Tanh
                                          : contact::FrictionLaw::None;
    par.mu_static = s.mu_static;
    par.mu_dynamic = s.mu_dynamic;
    par.decay = s.decay;
    // the stick spring of the friction law: given, or the largest normal tangent stiffness
    par.tangential_stiffness = s.tangential_stiffness > 0 ? s.tangential_stiffness
                               : par.normal_law == contact::NormalLaw::Curve ? curve.maxAbsSlope()
                                                                             : s.stiffness;
    par.tanh_velocity = s.tanh_velocity;
    C.curve.push_back(std::move(curve));
    C.params.push_back(par);
    const double me = bodies.mass[ei];
    C.effective_mass.push_back(p < 0 || bodies.fixed[static_cast<size_t>(p)]
                                   ? me
                                   : me * bodies.mass[static_cast<size_t>(p)] /
                                         (me + bodies.mass[static_cast<size_t>(p)]));
  }
}

}  // namespace

void compileDiscreteElements(CompileContext& ctx) {
  compileMuscles(ctx);
  compileGeneralSprings(ctx);
  compileLigaments(ctx);
  compileBushings(ctx);
  compileEllipsoidContacts(ctx);
}

}  // namespace necksim
