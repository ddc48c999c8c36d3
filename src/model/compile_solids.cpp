#include "model/compile_solids.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <unordered_map>

#include "contact/penalty.hpp"
#include "forces/fluid_cavities.hpp"

namespace necksim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec3 meshNode(const solids::HexMesh& mesh, size_t i) {
  return {mesh.coords[3 * i], mesh.coords[3 * i + 1], mesh.coords[3 * i + 2]};
}

double bboxDiagonal(const solids::HexMesh& mesh) {
  Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
  for (size_t i = 0; i < mesh.numNodes(); ++i) {
    lo = lo.cwiseMin(meshNode(mesh, i));
    hi = hi.cwiseMax(meshNode(mesh, i));
  }
  return (hi - lo).norm();
}

std::vector<char> skinNodes(const solids::HexMesh& mesh) {
  std::vector<char> on(mesh.numNodes(), 0);
  for (const auto& f : solids::boundaryFaces(mesh))
    for (int n : f.nodes) on[static_cast<size_t>(n)] = 1;
  return on;
}

// Shared nodes (`nodes_of`): the nodes of `part` join the node list of `root` (the first solid of
// the chain); a node id both have must be at the same place (to 1e-9 of the part's size).
void joinNodeList(solids::HexMesh& root, const std::string& root_name, const SolidSpec& part) {
  const solids::HexMesh& pm = part.mesh;
  std::unordered_map<long, size_t> index;
  for (size_t n = 0; n < root.numNodes(); ++n) index.emplace(root.node_ids[n], n);
  const double tol = 1e-9 * bboxDiagonal(pm);
  for (size_t n = 0; n < pm.numNodes(); ++n) {
    const Vec3 p = meshNode(pm, n);
    auto it = index.find(pm.node_ids[n]);
    if (it == index.end()) {
      index.emplace(pm.node_ids[n], root.numNodes());
      root.node_ids.push_back(pm.node_ids[n]);
      root.coords.insert(root.coords.end(), {p(0), p(1), p(2)});
      if (!root.node_locs.empty())
        root.node_locs.push_back(n < pm.node_locs.size() ? pm.node_locs[n] : part.nodes_of_loc);
      continue;
    }
    const Vec3 q = meshNode(root, it->second);
    if ((p - q).norm() > tol)
      throwInputError(
          n < pm.node_locs.size() ? pm.node_locs[n] : part.nodes_of_loc, "solid", part.name,
          fmt::format("node {} is at ({:.9g}, {:.9g}, {:.9g}) m, node {} of solid '{}' at ({:.9g}, "
                      "{:.9g}, {:.9g}) m",
                      pm.node_ids[n], p(0), p(1), p(2), pm.node_ids[n], root_name, q(0), q(1),
                      q(2)),
          {}, "shared nodes at the same coordinates");
  }
}

// The mesh of a part on shared nodes rewritten onto its root's node list (ids, coordinates,
// order; joinNodeList has put every node of the part there), connectivity mapped by node id.
solids::HexMesh onSharedNodes(const solids::HexMesh& pm, const solids::HexMesh& root) {
  std::unordered_map<long, int> index;
  for (size_t n = 0; n < root.numNodes(); ++n) index.emplace(root.node_ids[n], static_cast<int>(n));
  solids::HexMesh k = pm;
  k.node_ids = root.node_ids;
  k.coords = root.coords;
  k.node_locs = root.node_locs;
  for (auto& c : k.connectivity)
    for (auto& v : c) v = index.at(pm.node_ids[static_cast<size_t>(v)]);
  return k;
}

// Resolves `nodes_of`: each part's nodes join its root's node list, then every part's mesh is
// rewritten onto that list. Returns per solid its root's index (-1: owns its nodes).
std::vector<int> shareNodes(std::vector<SolidSpec>& solids) {
  std::vector<int> root(solids.size(), -1);
  std::unordered_map<std::string, int> seen;
  for (size_t i = 0; i < solids.size(); ++i) {
    const SolidSpec& s = solids[i];
    if (!s.nodes_of.empty()) {
      auto it = seen.find(s.nodes_of);
      if (it == seen.end())
        throwInputError(
            s.nodes_of_loc, "solid", s.name,
            fmt::format("nodes_of: solid '{}' is not defined before this one", s.nodes_of), {},
            "the name of an earlier [[solid]]");
      const int r = root[static_cast<size_t>(it->second)] >= 0
                        ? root[static_cast<size_t>(it->second)]
                        : it->second;
      root[i] = r;
      SolidSpec& owner = solids[static_cast<size_t>(r)];
      if (owner.velocity != s.velocity)
        throwInputError(s.loc, "solid", s.name,
                        fmt::format("has another initial velocity than solid '{}' whose nodes it "
                                    "shares",
                                    owner.name),
                        {}, "the same velocity (or none)");
      joinNodeList(owner.mesh, owner.name, s);
    }
    seen.emplace(s.name, static_cast<int>(i));
  }
  for (size_t i = 0; i < solids.size(); ++i)
    if (root[i] >= 0)
      solids[i].mesh = onSharedNodes(solids[i].mesh, solids[static_cast<size_t>(root[i])].mesh);
  return root;
}

// Per-element outputs of a block at its reference configuration (at rest, dt = 0).
std::vector<solids::Hex8Output> referenceOutputs(
    const SolidSpec& s, const std::vector<solids::Hex8Reference>& ref,
    const std::vector<solids::Hex8GaussReference>& gauss) {
  const size_t ne = s.mesh.numElements();
  std::vector<solids::Hex8Output> out(ne);
  std::vector<double> v(s.mesh.coords.size(), 0.0), f(s.mesh.coords.size(), 0.0);
  std::vector<double> hist(ne * solids::hex8HistorySize(s.params, s.material), 0.0);
  std::vector<solids::MaterialAxes> axes;  // one pair per element, or one for the whole solid
  if (s.axes.size() == ne)
    axes = s.axes;
  else if (!s.axes.empty())
    axes.assign(ne, s.axes[0]);
  const solids::Hex8Block block{&s.params, &s.material, s.mesh.connectivity, ref, gauss, axes};
  solids::Hex8BlockTotals totals;
  solids::hex8BlockInternalForces(block, s.mesh.coords.data(), v.data(), 0.0,
                                  hist.empty() ? nullptr : hist.data(), f.data(), totals, out);
  return out;
}

// Wave speed (m/s) of an element at rest with its fibres (fibre_annulus) just stretched: the
// tension-only fibres add nothing at rest but 8 k1 to rho0 c^2 at the first stretch (at rest a
// family may count as stretched or not by round-off, hence the max).
double restWaveSpeed(const solids::MaterialParams& mat, const solids::Hex8Output& o) {
  return std::sqrt(std::max(o.wave_speed * o.wave_speed,
                            (mat.wave_modulus0 + mat.fibre_wave_modulus0) / mat.density));
}

// Element step at rest under the slightest compression and the slightest fibre stretch: with
// bulk viscosity the kernels' step L / (Q + sqrt(Q^2 + c_dt^2)) takes Q = Cl c as soon as
// tr D < 0 (LS-DYNA's rule), a drop of 4 % (nu = 0.3) from the step at rest; engaged fibres raise
// c (restWaveSpeed). The initial step and the mass scaling use this bound, so that the first
// compression or stretch of an element does not lower the run's step.
double compressionStep(const solids::Hex8Params& hp, const solids::MaterialParams& mat,
                       const solids::Hex8Output& o) {
  return solids::hex8StableTimeStep(hp, o.char_length, restWaveSpeed(mat, o),
                                    -std::numeric_limits<double>::min(), mat.bulk_wave_ratio);
}

// The bulk modulus (Pa) of a material at small strain: the penalty stiffness rule uses it.
double bulkModulus(const solids::MaterialParams& p) {
  return p.lambda0 + 2.0 / 3.0 * p.mu0;
}

}  // namespace

bool hasSolids(const Spec& spec) {
  return !spec.solids.empty() || !spec.node_sets.empty() || !spec.ties.empty() ||
         !spec.contacts.empty() || !spec.fluid_cavities.empty();
}

// ---------------------------------------------------------------------------- stage 1 ------
Spec expandSolids(const Spec& in, SolidPrep& prep) {
  Spec out = in;
  const size_t ns = in.solids.size();
  prep = SolidPrep{};
  prep.node_base.resize(ns);
  prep.reference.resize(ns);
  prep.gauss.resize(ns);
  prep.dt_factor.resize(ns);
  prep.mass.assign(ns, 0.0);
  prep.added_mass.assign(ns, 0.0);
  const std::vector<int> root = shareNodes(out.solids);
  for (size_t i = 0; i < ns; ++i) {
    const SolidSpec& s = out.solids[i];  // a part on shared nodes: its mesh on the owner's nodes
    if (s.name.empty()) throwInputError(s.loc, "solid", "", "has no name");
    if (!prep.solid_index.emplace(s.name, static_cast<int>(i)).second)
      throwInputError(s.loc, "solid", s.name, "name is used twice");
    const solids::HexMesh& mesh = s.mesh;
    const size_t ne = mesh.numElements(), nn = mesh.numNodes();
    if (ne == 0) throwInputError(s.loc, "solid", s.name, "has no elements");
    const bool sr = s.params.formulation == solids::Hex8Formulation::SelectiveReduced;
    auto& ref = prep.reference[i];
    auto& gauss = prep.gauss[i];
    ref.resize(ne);
    gauss.resize(sr ? ne : 0);
    for (size_t e = 0; e < ne; ++e) {
      double X[8][3];
      mesh.elementCoords(e, X);
      solids::hex8Precompute(X, ref[e], sr ? &gauss[e] : nullptr);  // validated by the mesh readers
    }
    std::vector<double> node_mass(nn, 0.0);
    for (size_t e = 0; e < ne; ++e) {
      double me[8];
      solids::hex8LumpedMass(ref[e], s.material.density, me);
      for (size_t I = 0; I < 8; ++I)
        node_mass[static_cast<size_t>(mesh.connectivity[e][I])] += me[I];
      prep.mass[i] += s.material.density * ref[e].volume;
    }
    if (s.mass_scaling_dt) {
      // Selective mass scaling: the elements whose step (x dt_safety) is below the target get the
      // mass that brings them to it (kernel rule hex8MassScalingAddedMass), spread like their mass.
      const double target = *s.mass_scaling_dt / in.simulation.dt_safety;
      const auto outs = referenceOutputs(s, ref, gauss);
      auto& fac = prep.dt_factor[i];
      fac.assign(ne, 1.0);
      for (size_t e = 0; e < ne; ++e) {
        // the wave modulus that makes the kernel's step formula read L / sqrt(modulus / rho0)
        const double c = restWaveSpeed(s.material, outs[e]);
        const double k = outs[e].char_length / (c * compressionStep(s.params, s.material, outs[e]));
        const double wave = s.material.density * c * c * k * k;
        const double added = solids::hex8MassScalingAddedMass(
            outs[e].char_length, wave, ref[e].volume, s.material.density, target);
        if (added <= 0.0) continue;
        const double me = s.material.density * ref[e].volume;
        fac[e] = std::sqrt((me + added) / me);
        prep.added_mass[i] += added;
        for (size_t I = 0; I < 8; ++I)
          node_mass[static_cast<size_t>(mesh.connectivity[e][I])] +=
              added * ref[e].node_volume[I] / ref[e].volume;
      }
    }
    if (root[i] >= 0) {
      // shared nodes: this part's mass joins the owner's nodes
      const int base = prep.node_base[static_cast<size_t>(root[i])];
      prep.node_base[i] = base;
      for (size_t n = 0; n < nn; ++n) out.nodes[static_cast<size_t>(base) + n].mass += node_mass[n];
      continue;
    }
    prep.node_base[i] = static_cast<int>(out.nodes.size());
    for (size_t n = 0; n < nn; ++n) {
      NodeSpec ns_;
      ns_.name = fmt::format("{}.{}", s.name, mesh.node_ids[n]);
      ns_.loc = n < mesh.node_locs.size() ? mesh.node_locs[n] : s.loc;
      ns_.mass = node_mass[n];
      ns_.position = meshNode(mesh, n);
      ns_.velocity = s.velocity;
      out.nodes.push_back(std::move(ns_));
    }
  }

  // --- node sets ---------------------------------------------------------------------------
  prep.set_nodes.resize(in.node_sets.size());
  for (size_t k = 0; k < in.node_sets.size(); ++k) {
    const NodeSetSpec& set = in.node_sets[k];
    if (set.name.empty()) throwInputError(set.loc, "node set", "", "has no name");
    if (!prep.set_index.emplace(set.name, static_cast<int>(k)).second)
      throwInputError(set.loc, "node set", set.name, "name is used twice");
    std::vector<size_t> which;
    if (!set.solid.empty()) {
      auto it = prep.solid_index.find(set.solid);
      if (it == prep.solid_index.end())
        throwInputError(set.loc, "node set", set.name,
                        fmt::format("solid '{}' is unknown", set.solid), {},
                        "the name of a [[solid]]");
      which.push_back(static_cast<size_t>(it->second));
    } else {
      if (ns == 0) throwInputError(set.loc, "node set", set.name, "the scenario has no [[solid]]");
      for (size_t i = 0; i < ns; ++i) which.push_back(i);
    }
    auto& nodes = prep.set_nodes[k];
    for (size_t si : which) {
      const solids::HexMesh& mesh = out.solids[si].mesh;
      const double tol = set.tolerance > 0 ? set.tolerance : 1e-6 * bboxDiagonal(mesh);
      std::vector<char> pick(mesh.numNodes(), set.has_ids ? 0 : 1);
      if (set.has_ids) {
        std::unordered_map<long, size_t> index;
        for (size_t n = 0; n < mesh.numNodes(); ++n) index.emplace(mesh.node_ids[n], n);
        for (long id : set.ids) {
          auto it = index.find(id);
          if (it == index.end())
            throwInputError(set.loc, "node set", set.name,
                            fmt::format("solid '{}' has no node {}", out.solids[si].name, id));
          pick[it->second] = 1;
        }
      }
      const std::vector<char> skin = set.skin ? skinNodes(mesh) : std::vector<char>();
      for (size_t n = 0; n < mesh.numNodes(); ++n) {
        if (!pick[n]) continue;
        const Vec3 p = meshNode(mesh, n);
        bool ok = true;
        if (set.box)
          ok = ok && ((p.array() >= (*set.box)[0].array() - tol).all() &&
                      (p.array() <= (*set.box)[1].array() + tol).all());
        for (const auto& pl : set.planes) ok = ok && std::abs((p - pl.point).dot(pl.normal)) <= tol;
        if (set.skin) ok = ok && skin[n];
        if (ok) nodes.push_back(prep.node_base[si] + static_cast<int>(n));
      }
    }
    if (nodes.empty())
      throwInputError(set.loc, "node set", set.name, "selects no node", {},
                      "a selection that matches nodes of the solid(s) (coordinates in m unless "
                      "length_unit is given)");
  }
  auto setOf = [&](const std::string& name) -> const std::vector<int>* {
    auto it = prep.set_index.find(name);
    return it == prep.set_index.end() ? nullptr : &prep.set_nodes[static_cast<size_t>(it->second)];
  };

  // --- ties ------------------------------------------------------------------------------------
  std::set<std::string> bodies;
  for (const auto& b : in.bodies) bodies.insert(b.name);
  for (const TieSpec& t : in.ties) {
    const auto* nodes = setOf(t.nodes);
    if (!nodes)
      throwInputError(t.loc, "tie", t.name, fmt::format("node set '{}' is unknown", t.nodes), {},
                      "the name of a [[node_set]]");
    if (!bodies.count(t.body))
      throwInputError(t.loc, "tie", t.name, fmt::format("body '{}' is unknown", t.body), {},
                      "the name of a [[body]]");
    for (int n : *nodes) {
      NodeSpec& node = out.nodes[static_cast<size_t>(n)];
      if (!node.tied_body.empty() && node.tied_body != t.body)
        throwInputError(
            t.loc, "tie", t.name,
            fmt::format("node '{}' is already tied to body '{}'", node.name, node.tied_body));
      node.tied_body = t.body;
    }
  }

  // --- rigid contact surfaces: vertices become massless nodes on their body (or fixed) ----------
  prep.surface_base.assign(in.contacts.size(), -1);
  for (size_t c = 0; c < in.contacts.size(); ++c) {
    const ContactSpec& cs = in.contacts[c];
    if (cs.master != ContactSpec::Master::Surface) continue;
    const BodySpec* body = nullptr;
    if (cs.body != "ground") {
      for (const auto& b : in.bodies)
        if (b.name == cs.body) body = &b;
      if (!body)
        throwInputError(cs.master_loc, "contact", cs.name,
                        fmt::format("master body '{}' is unknown", cs.body), {},
                        "the name of a [[body]] or \"ground\"");
    }
    prep.surface_base[c] = static_cast<int>(out.nodes.size());
    for (size_t v = 0; v < cs.vertices.size(); ++v) {
      NodeSpec ns_;
      ns_.name = fmt::format("{}.v{}", cs.name, v);
      ns_.loc = cs.master_loc;
      ns_.mass = 0.0;
      if (body) {
        ns_.position = body->position + body->orientation.normalized() * cs.vertices[v];
        ns_.tied_body = body->name;
      } else {
        ns_.position = cs.vertices[v];
        ns_.fixed = true;
      }
      out.nodes.push_back(std::move(ns_));
    }
  }

  // --- fluid cavities: resolve and check the surfaces, lump the fluid mass ----------------------
  std::unordered_map<std::string, int> node_index;
  if (!in.fluid_cavities.empty())
    for (size_t n = 0; n < out.nodes.size(); ++n)
      node_index.emplace(out.nodes[n].name, static_cast<int>(n));
  std::set<std::string> cavity_names;
  for (const FluidCavitySpec& fc : in.fluid_cavities) {
    if (fc.name.empty()) throwInputError(fc.loc, "fluid cavity", "", "has no name");
    if (!cavity_names.insert(fc.name).second)
      throwInputError(fc.loc, "fluid cavity", fc.name, "name is used twice");
    std::vector<int> nodes;              // spec-node indices
    std::unordered_map<int, int> local;  // spec-node index -> local
    solids::CavitySurface surf;
    for (size_t f = 0; f < fc.faces.size(); ++f) {
      const SourceLoc& floc = f < fc.face_locs.size() ? fc.face_locs[f] : fc.loc;
      std::vector<int> face;
      for (const std::string& name : fc.faces[f]) {
        auto it = node_index.find(name);
        if (it == node_index.end())
          throwInputError(floc, "fluid cavity", fc.name,
                          fmt::format("face {} names node '{}', which does not exist", f + 1, name),
                          {}, "a [[node]] name or \"<solid>.<node id>\"");
        auto [lt, added] = local.emplace(it->second, static_cast<int>(nodes.size()));
        if (added) nodes.push_back(it->second);
        face.push_back(lt->second);
      }
      surf.addFace(face);
    }
    if (const auto defect = solids::checkClosedSurface(surf)) {
      auto name = [&](int l) {
        return out.nodes[static_cast<size_t>(nodes[static_cast<size_t>(l)])].name;
      };
      const std::string msg = defect->describe(name);
      const size_t f = static_cast<size_t>(defect->face);
      throwInputError(f < fc.face_locs.size() ? fc.face_locs[f] : fc.loc, "fluid cavity", fc.name,
                      fmt::format("face {} {}", f + 1, msg), {},
                      "a closed surface: every edge shared by two faces that run it in opposite "
                      "directions (nodes counter-clockwise seen from outside)");
    }
    std::vector<Vec3> x(nodes.size());
    for (size_t l = 0; l < nodes.size(); ++l)
      x[l] = out.nodes[static_cast<size_t>(nodes[l])].position;
    const double V0 = solids::cavityVolume(surf, x);
    if (!(V0 > 0))
      throwInputError(fc.loc, "fluid cavity", fc.name,
                      fmt::format("encloses a volume of {:.6g} m^3 at t0", V0), {},
                      "faces whose nodes run counter-clockwise seen from outside (a positive "
                      "volume); reverse every face's node order");
    // fluid mass by area: each face's share to its nodes in equal parts
    const std::vector<double> share = solids::cavityNodeAreas(surf, x);
    double area = 0;
    for (double a : share) area += a;
    for (size_t l = 0; l < nodes.size(); ++l)
      out.nodes[static_cast<size_t>(nodes[l])].mass += fc.density * V0 * share[l] / area;
    prep.cavity_nodes.push_back(std::move(nodes));
    prep.cavity_surface.push_back(std::move(surf));
    prep.cavity_V0.push_back(V0);
  }

  // --- motions and loads on node sets ----------------------------------------------------------
  out.motions.clear();
  for (const MotionSpec& ms : in.motions) {
    const auto* nodes = setOf(ms.target);
    if (!nodes) {
      out.motions.push_back(ms);
      continue;
    }
    for (int n : *nodes) {
      MotionSpec one = ms;
      one.target = out.nodes[static_cast<size_t>(n)].name;
      one.name = ms.name.empty() ? ms.target : ms.name;
      out.motions.push_back(std::move(one));
    }
  }
  out.loads.clear();
  for (const LoadSpec& ls : in.loads) {
    const auto* nodes = setOf(ls.target);
    if (!nodes) {
      out.loads.push_back(ls);
      continue;
    }
    if (ls.moment)
      throwInputError(ls.loc, "load", ls.name,
                      "a moment cannot act on a node set (nodes carry no moment)");
    if (ls.frame == MotionFrame::Body)
      throwInputError(ls.loc, "load", ls.name,
                      "frame = \"body\" needs a body target, not a node set");
    double total = 0;
    for (int n : *nodes) total += out.nodes[static_cast<size_t>(n)].mass;
    for (int n : *nodes) {
      double w = 1.0;
      if (ls.distribution == "mass")
        w = total > 0 ? out.nodes[static_cast<size_t>(n)].mass / total
                      : 1.0 / static_cast<double>(nodes->size());
      else if (ls.distribution == "equal")
        w = 1.0 / static_cast<double>(nodes->size());
      LoadSpec one = ls;
      one.target = out.nodes[static_cast<size_t>(n)].name;
      for (auto& comp : one.component) comp.scale *= w;
      out.loads.push_back(std::move(one));
    }
  }
  return out;
}

// ---------------------------------------------------------------------------- stage 2 ------
void compileSolids(CompileContext& ctx, SolidPrep& prep) {
  const Spec& spec = ctx.spec;
  Model& m = ctx.m;
  SolidsTable& T = m.solids;
  const size_t n_nodes = m.nodes.size();

  for (size_t i = 0; i < spec.solids.size(); ++i)
    ctx.names.add(spec.solids[i].name, spec.solids[i].loc, "solid",
                  EntityRef{EntityKind::Solid, static_cast<int>(i)});
  for (size_t k = 0; k < spec.node_sets.size(); ++k)
    ctx.names.add(spec.node_sets[k].name, spec.node_sets[k].loc, "node set",
                  EntityRef{EntityKind::NodeSet, static_cast<int>(k)});
  for (size_t c = 0; c < spec.contacts.size(); ++c)
    ctx.names.add(spec.contacts[c].name, spec.contacts[c].loc, "contact",
                  EntityRef{EntityKind::Contact, static_cast<int>(c)});

  // contact masses: a tied node stands for its body
  T.contact_mass.assign(n_nodes, 0.0);
  for (size_t n = 0; n < n_nodes; ++n) {
    const int b = m.nodes.tied_body[n];
    T.contact_mass[n] = b >= 0 ? m.bodies.mass[static_cast<size_t>(b)] : m.nodes.mass[n];
  }

  // --- element blocks ------------------------------------------------------------------------
  for (size_t i = 0; i < spec.solids.size(); ++i) {
    const SolidSpec& s = spec.solids[i];
    SolidBlock b;
    b.name = s.name;
    b.loc = s.loc;
    b.material_kind = s.material_kind;
    b.params = s.params;
    b.material = s.material;
    b.connectivity = s.mesh.connectivity;
    b.reference = std::move(prep.reference[i]);
    b.gauss = std::move(prep.gauss[i]);
    if (s.axes.size() == s.mesh.numElements())
      b.axes = s.axes;  // per element (a builder's annulus: fibres follow the wall)
    else if (!s.axes.empty())
      b.axes.assign(s.mesh.numElements(), s.axes[0]);
    b.element_ids = s.mesh.element_ids;
    b.node_ids = s.mesh.node_ids;
    b.element_locs = s.mesh.element_locs;
    b.node_base = prep.node_base[i];
    b.node_count = static_cast<std::int32_t>(s.mesh.numNodes());
    b.dt_factor = std::move(prep.dt_factor[i]);
    b.mass = prep.mass[i];
    b.added_mass = prep.added_mass[i];
    b.mass_scaling_dt = s.mass_scaling_dt.value_or(0.0);
    b.mass_scaling_dynamic = s.mass_scaling_dt.has_value() && s.mass_scaling_dynamic;
    // per-element outputs: mass scaling, stress channels and the VTK series (von Mises per
    // hexahedron)
    b.per_element = !b.dt_factor.empty() || spec.output.vtk || spec.output.report;
    b.work_from_forces = s.material.n_prony > 0;
    b.history_per_element = solids::hex8HistorySize(b.params, b.material);
    const auto outs = referenceOutputs(s, b.reference, b.gauss);
    b.dt0 = kInf;
    for (size_t e = 0; e < outs.size(); ++e) {
      const double dt = compressionStep(b.params, b.material, outs[e]) *
                        (b.dt_factor.empty() ? 1.0 : b.dt_factor[e]);
      if (dt < b.dt0) {
        b.dt0 = dt;
        b.dt0_element = static_cast<int>(e);
      }
    }
    T.added_mass += b.added_mass;
    T.blocks.push_back(std::move(b));
  }

  // --- contacts --------------------------------------------------------------------------------
  // penalty stiffness of each skin node of a solid: its share (1/4) of the SOFT=0 stiffness of
  // every skin face it belongs to
  std::map<int, std::vector<double>> node_k;  // solid -> (node_count) N/m, scale 1
  auto skinStiffness = [&](int si) -> const std::vector<double>& {
    auto it = node_k.find(si);
    if (it != node_k.end()) return it->second;
    const SolidSpec& s = spec.solids[static_cast<size_t>(si)];
    const auto faces = solids::boundaryFaces(s.mesh);
    std::vector<std::array<int, 4>> segs;
    std::vector<double> k;
    const double K = bulkModulus(s.material);
    contact::segmentsFromSkin(s.mesh, faces, std::span<const double>(&K, 1), 1.0, segs, k);
    std::vector<double> kn(s.mesh.numNodes(), 0.0);
    for (size_t f = 0; f < segs.size(); ++f)
      for (int n : segs[f]) kn[static_cast<size_t>(n)] += 0.25 * k[f];
    return node_k.emplace(si, std::move(kn)).first->second;
  };
  auto solidOfNode = [&](int node) -> int {
    for (size_t i = 0; i < T.blocks.size(); ++i)
      if (node >= T.blocks[i].node_base && node < T.blocks[i].node_base + T.blocks[i].node_count)
        return static_cast<int>(i);
    return -1;
  };
  for (size_t c = 0; c < spec.contacts.size(); ++c) {
    const ContactSpec& cs = spec.contacts[c];
    ContactInterface ci;
    ci.name = cs.name;
    ci.loc = cs.loc;
    // slaves
    if (auto it = prep.set_index.find(cs.slave); it != prep.set_index.end()) {
      ci.slaves = prep.set_nodes[static_cast<size_t>(it->second)];
    } else if (auto jt = prep.solid_index.find(cs.slave); jt != prep.solid_index.end()) {
      const auto skin = skinNodes(spec.solids[static_cast<size_t>(jt->second)].mesh);
      for (size_t n = 0; n < skin.size(); ++n)
        if (skin[n])
          ci.slaves.push_back(prep.node_base[static_cast<size_t>(jt->second)] +
                              static_cast<int>(n));
    } else {
      throwInputError(cs.slave_loc, "contact", cs.name,
                      fmt::format("slave '{}' is not a node set or solid", cs.slave), {},
                      "the name of a [[node_set]] or a [[solid]] (its skin nodes)");
    }
    // law
    contact::PenaltyParams& p = ci.params;
    p.damping_ratio = cs.damping;
    if (cs.stiffness == ContactSpec::Stiffness::Curve) {
      const int idx = ctx.curve(cs.curve, cs.stiffness_loc, "contact", cs.name, "penalty curve",
                                units::Quantity::Force);
      const LoadCurve& curve = m.curves[static_cast<size_t>(idx)];
      if (curve.yMaxAbs() <= 0 || curve.value(0.0) < 0)
        throwInputError(cs.stiffness_loc, "contact", cs.name,
                        fmt::format("penalty curve '{}' must give a force >= 0", cs.curve));
      T.contact_curves.push_back(curve);
      ci.curve = static_cast<int>(T.contact_curves.size()) - 1;
      p.normal_law = contact::NormalLaw::Curve;
      ci.k_max = curve.maxAbsSlope();
    } else if (cs.stiffness == ContactSpec::Stiffness::Value) {
      p.stiffness = cs.stiffness_value;
    }
    if (cs.mu_static > 0 || cs.mu_dynamic > 0) {
      p.friction =
          cs.tanh_friction ? contact::FrictionLaw::Tanh : contact::FrictionLaw::ElasticSpring;
      p.mu_static = cs.mu_static;
      p.mu_dynamic = cs.mu_dynamic;
      p.decay = cs.decay;
      p.tangential_stiffness = cs.tangential_stiffness;
      p.tanh_velocity = cs.tanh_velocity;
      if (p.friction == contact::FrictionLaw::ElasticSpring &&
          p.normal_law == contact::NormalLaw::Curve && p.tangential_stiffness <= 0)
        p.tangential_stiffness =
            ci.k_max;  // the spring law needs a stiffness; the curve's largest slope
    }
    // master
    auto bodyFrame = [&](const std::string& body) {
      ci.body = ctx.body(body, cs.master_loc, "contact", cs.name, true);
    };
    switch (cs.master) {
      case ContactSpec::Master::Solid: {
        auto it = prep.solid_index.find(cs.master_solid);
        if (it == prep.solid_index.end())
          throwInputError(cs.master_loc, "contact", cs.name,
                          fmt::format("master solid '{}' is unknown", cs.master_solid), {},
                          "the name of a [[solid]]");
        const int si = it->second;
        const SolidSpec& s = spec.solids[static_cast<size_t>(si)];
        ci.master = ContactInterface::Master::Segments;
        const auto faces = solids::boundaryFaces(s.mesh);
        const double K = bulkModulus(s.material);
        contact::segmentsFromSkin(s.mesh, faces, std::span<const double>(&K, 1),
                                  cs.stiffness == ContactSpec::Stiffness::Scale ? cs.scale : 1.0,
                                  ci.surface.segments, ci.surface.segment_stiffness);
        for (auto& seg : ci.surface.segments)
          for (int& n : seg) n += prep.node_base[static_cast<size_t>(si)];
        if (cs.stiffness != ContactSpec::Stiffness::Scale) ci.surface.segment_stiffness.clear();
        break;
      }
      case ContactSpec::Master::Surface: {
        bodyFrame(cs.body);
        ci.master = ContactInterface::Master::Segments;
        const int base = prep.surface_base[c];
        for (const auto& t : cs.triangles)
          ci.surface.segments.push_back({base + t[0], base + t[1], base + t[2], -1});
        break;
      }
      case ContactSpec::Master::Plane:
      case ContactSpec::Master::Ellipsoid: {
        bodyFrame(cs.body);
        ci.master = cs.master == ContactSpec::Master::Plane ? ContactInterface::Master::Plane
                                                            : ContactInterface::Master::Ellipsoid;
        Vec3 point = cs.point, normal = cs.normal;
        Mat3 rot = cs.orientation.normalized().toRotationMatrix();
        if (ci.body >= 0) {
          // user body frame -> principal frame at the composite CG
          const BodySpec& bs = spec.bodies[static_cast<size_t>(ci.body)];
          const Quat qu = bs.orientation.normalized();
          const Quat q0 = m.bodies.q0[static_cast<size_t>(ci.body)];
          point = q0.conjugate() *
                  (bs.position + qu * cs.point - m.bodies.x0[static_cast<size_t>(ci.body)]);
          normal = q0.conjugate() * (qu * cs.normal);
          rot = (q0.conjugate() * qu).toRotationMatrix() * rot;
        }
        ci.point = point;
        ci.normal = normal.normalized();
        ci.rotation = rot;
        ci.semi_axes = cs.semi_axes;
        break;
      }
    }
    // per-slave stiffness for analytic masters; one stiffness for rigid triangulated surfaces
    if (ci.master != ContactInterface::Master::Segments ||
        cs.master == ContactSpec::Master::Surface) {
      if (cs.stiffness == ContactSpec::Stiffness::Scale) {
        ci.slave_stiffness.resize(ci.slaves.size());
        for (size_t k = 0; k < ci.slaves.size(); ++k) {
          const int node = ci.slaves[k];
          const int si = solidOfNode(node);
          const double kn =
              si >= 0
                  ? skinStiffness(
                        si)[static_cast<size_t>(node - T.blocks[static_cast<size_t>(si)].node_base)]
                  : 0.0;
          if (!(kn > 0))
            throwInputError(cs.stiffness_loc, "contact", cs.name,
                            fmt::format("slave node '{}' is not on the skin of a solid: the scale "
                                        "rule has no element to take the stiffness from",
                                        m.nodes.name[static_cast<size_t>(node)]),
                            {}, "penalty = { stiffness = ... } or { curve = ... }");
          ci.slave_stiffness[k] = cs.scale * kn;
        }
        if (cs.master == ContactSpec::Master::Surface) {
          p.stiffness = *std::max_element(ci.slave_stiffness.begin(), ci.slave_stiffness.end());
          ci.slave_stiffness.clear();
        }
      } else if (cs.stiffness == ContactSpec::Stiffness::Value) {
        if (cs.master != ContactSpec::Master::Surface)
          ci.slave_stiffness.assign(ci.slaves.size(), cs.stiffness_value);
      }
    }
    // interface data of segment masters
    if (ci.master == ContactInterface::Master::Segments) {
      ci.surface.slave_nodes = ci.slaves;
      ci.surface.params = p;
      ci.surface.release_depth = cs.release_depth;
      ci.surface.schedule.interval = cs.search_interval;
      double size = 0;
      for (const auto& seg : ci.surface.segments) {
        const Vec3 a = m.nodes.x0[static_cast<size_t>(seg[0])],
                   b = m.nodes.x0[static_cast<size_t>(seg[1])],
                   cc = m.nodes.x0[static_cast<size_t>(seg[2])];
        size += std::sqrt((seg[3] < 0 ? 0.5 : 1.0) * (b - a).cross(cc - a).norm());
      }
      size /= static_cast<double>(std::max<size_t>(1, ci.surface.segments.size()));
      ci.surface.schedule.margin = cs.search_margin.value_or(0.1 * size);
    }
    // largest penalty tangent and the stable step of each slave's penalty spring
    if (p.normal_law == contact::NormalLaw::Linear) {
      ci.k_max = p.stiffness;
      for (double k : ci.slave_stiffness) ci.k_max = std::max(ci.k_max, k);
      for (double k : ci.surface.segment_stiffness) ci.k_max = std::max(ci.k_max, k);
    }
    double master_mass = kInf;  // smallest master mass a penalty spring reacts on
    if (ci.master == ContactInterface::Master::Segments) {
      for (const auto& seg : ci.surface.segments)
        for (int n : seg)
          if (n >= 0 && m.nodes.tied_body[static_cast<size_t>(n)] < 0 &&
              !m.nodes.fixed[static_cast<size_t>(n)])
            master_mass = std::min(master_mass, m.nodes.mass[static_cast<size_t>(n)]);
    }
    if (ci.body >= 0 && !m.bodies.fixed[static_cast<size_t>(ci.body)])
      master_mass = std::min(master_mass, m.bodies.mass[static_cast<size_t>(ci.body)]);
    ci.dt0 = kInf;
    for (size_t k = 0; k < ci.slaves.size(); ++k) {
      const size_t n = static_cast<size_t>(ci.slaves[k]);
      if (m.nodes.fixed[n] || m.node_motion[n] >= 0) continue;
      const double ms = T.contact_mass[n];
      if (!(ms > 0)) continue;
      const double meff = std::isfinite(master_mass) ? ms * master_mass / (ms + master_mass) : ms;
      const double kk = !ci.slave_stiffness.empty() ? ci.slave_stiffness[k] : ci.k_max;
      if (!(kk > 0)) continue;
      const double dt = contact::penaltyStableTimeStep(kk, meff, p.damping_ratio);
      if (dt < ci.dt0) {
        ci.dt0 = dt;
        ci.dt0_what = fmt::format("contact '{}' (penalty of node '{}')", ci.name, m.nodes.name[n]);
      }
    }
    ci.involved = ci.slaves;
    for (const auto& seg : ci.surface.segments)
      for (int n : seg)
        if (n >= 0) ci.involved.push_back(n);
    std::sort(ci.involved.begin(), ci.involved.end());
    ci.involved.erase(std::unique(ci.involved.begin(), ci.involved.end()), ci.involved.end());
    T.contacts.push_back(std::move(ci));
  }
  T.relinkCurves();

  // --- fluid cavities ----------------------------------------------------------------------------
  for (size_t k = 0; k < spec.fluid_cavities.size(); ++k) {
    const FluidCavitySpec& fs = spec.fluid_cavities[k];
    ctx.names.add(fs.name, fs.loc, "fluid cavity",
                  EntityRef{EntityKind::FluidCavity, static_cast<int>(k)});
    FluidCavity c;
    c.name = fs.name;
    c.loc = fs.loc;
    c.surface = std::move(prep.cavity_surface[k]);
    c.nodes = std::move(prep.cavity_nodes[k]);
    c.bulk_modulus = fs.bulk_modulus;
    c.V0 = prep.cavity_V0[k];
    c.fluid_mass = fs.density * c.V0;
    // how each node moves: free, not at all, or with a moving rigid body
    for (int n : c.nodes) {
      const size_t ni = static_cast<size_t>(n);
      const int b = m.nodes.tied_body[ni];
      int slot = -1;
      if (m.nodes.fixed[ni] || m.node_motion[ni] >= 0) {
        slot = -2;
      } else if (b >= 0) {
        const size_t bi = static_cast<size_t>(b);
        if (m.bodies.fixed[bi] || m.body_motion[bi] >= 0 || m.body_three_point[bi] >= 0) {
          slot = -2;
        } else {
          const auto it = std::find(c.rigid_bodies.begin(), c.rigid_bodies.end(), b);
          slot = static_cast<int>(it - c.rigid_bodies.begin());
          if (it == c.rigid_bodies.end()) c.rigid_bodies.push_back(b);
        }
      }
      c.rigid_slot.push_back(slot);
    }
    // stable step at t0
    std::vector<Vec3> x(c.nodes.size()), g(c.nodes.size());
    for (size_t l = 0; l < c.nodes.size(); ++l) x[l] = m.nodes.x0[static_cast<size_t>(c.nodes[l])];
    solids::cavityVolume(c.surface, x, g);
    std::vector<Mat3> R0(m.bodies.size());
    for (size_t b = 0; b < m.bodies.size(); ++b) R0[b] = m.bodies.q0[b].toRotationMatrix();
    std::vector<Vec3> rf(c.rigid_bodies.size()), rt(c.rigid_bodies.size());
    c.dt0 = solids::fluidCavityStableStep(
        c.bulk_modulus, c.V0,
        forces::cavityMobility(m, c, g, m.nodes.x0, m.nodes.inv_mass, m.bodies.x0, R0, rf, rt));
    T.cavities.push_back(std::move(c));
  }
}

// ------------------------------------------------------------------------------ channels ------
units::Quantity compileSolidChannel(const ChannelSpec& c, Model& m, const NameTable& names,
                                    CompiledChannel& cc) {
  using Q = units::Quantity;
  const EntityRef* e = names.find(c.element);
  if (c.kind == ChannelKind::FluidCavity) {
    if (!e || e->kind != EntityKind::FluidCavity)
      throwInputError(c.loc, "channel", c.name,
                      fmt::format("fluid cavity '{}' is unknown", c.element), {},
                      fmt::format("the name of a [[fluid_cavity]]{}", names.suggest(c.element)));
    static const std::vector<std::pair<std::string, Q>> q = {{"pressure", Q::Pressure},
                                                             {"volume", Q::Volume},
                                                             {"relative_volume", Q::Dimensionless},
                                                             {"energy", Q::Energy},
                                                             {"time_step", Q::Time}};
    cc.element_index = e->index;
    for (size_t k = 0; k < q.size(); ++k)
      if (q[k].first == c.quantity) {
        cc.element_quantity = static_cast<int>(k);
        return q[k].second;
      }
    std::string list;
    for (const auto& [n, k] : q) list += (list.empty() ? "" : ", ") + n;
    throwInputError(c.loc, "channel", c.name,
                    fmt::format("a fluid cavity has no quantity '{}'", c.quantity), {}, list);
  }
  if (c.kind == ChannelKind::Contact) {
    if (!e || e->kind != EntityKind::Contact)
      throwInputError(c.loc, "channel", c.name, fmt::format("contact '{}' is unknown", c.element),
                      {}, fmt::format("the name of a [[contact]]{}", names.suggest(c.element)));
    static const std::vector<std::pair<std::string, Q>> q = {{"force", Q::Force},
                                                             {"normal_force", Q::Force},
                                                             {"penetration", Q::Length},
                                                             {"energy", Q::Energy},
                                                             {"friction_dissipation", Q::Energy},
                                                             {"damping_dissipation", Q::Energy},
                                                             {"active_nodes", Q::Dimensionless},
                                                             {"work", Q::Energy},
                                                             {"energy_error", Q::Energy}};
    cc.element_index = e->index;
    for (size_t k = 0; k < q.size(); ++k)
      if (q[k].first == c.quantity) {
        cc.element_quantity = static_cast<int>(k);
        if (k == 0) {
          if (c.component == "x")
            cc.component = 0;
          else if (c.component == "y")
            cc.component = 1;
          else if (c.component == "z")
            cc.component = 2;
          else if (c.component == "magnitude")
            cc.component = 3;
          else
            throwInputError(c.loc, "channel", c.name,
                            fmt::format("unknown component '{}'", c.component), {},
                            "x, y, z or magnitude");
        } else if (c.component != "magnitude") {
          throwInputError(c.loc, "channel", c.name,
                          fmt::format("contact quantity '{}' has no component", c.quantity));
        }
        return q[k].second;
      }
    std::string list;
    for (const auto& [n, k] : q) list += (list.empty() ? "" : ", ") + n;
    throwInputError(c.loc, "channel", c.name,
                    fmt::format("a contact has no quantity '{}'", c.quantity), {}, list);
  }
  // solid
  if (!e || e->kind != EntityKind::Solid)
    throwInputError(c.loc, "channel", c.name, fmt::format("solid '{}' is unknown", c.element), {},
                    fmt::format("the name of a [[solid]]{}", names.suggest(c.element)));
  SolidBlock& b = m.solids.blocks[static_cast<size_t>(e->index)];
  cc.element_index = e->index;
  static const std::vector<std::pair<std::string, Q>> per_element = {
      {"von_mises", Q::Pressure},
      {"sxx", Q::Pressure},
      {"syy", Q::Pressure},
      {"szz", Q::Pressure},
      {"sxy", Q::Pressure},
      {"syz", Q::Pressure},
      {"szx", Q::Pressure},
      {"pressure", Q::Pressure},
      {"relative_volume", Q::Dimensionless},
      {"strain_energy", Q::Energy},
      {"hourglass_energy", Q::Energy},
      {"time_step", Q::Time}};
  static const std::vector<std::pair<std::string, Q>> totals = {
      {"strain_energy", Q::Energy},
      {"hourglass_energy", Q::Energy},
      {"internal_energy", Q::Energy},
      {"hourglass_dissipation", Q::Energy},
      {"bulk_viscosity_dissipation", Q::Energy},
      {"dissipated", Q::Energy},
      {"kinetic_energy", Q::Energy},
      {"time_step", Q::Time},
      {"velocity", Q::Velocity},
      {"displacement", Q::Length},
      {"added_mass", Q::Mass}};  // kg added during the run (dynamic mass scaling)
  const auto& list = c.element_id ? per_element : totals;
  if (c.element_id) {
    const auto it = std::find(b.element_ids.begin(), b.element_ids.end(), *c.element_id);
    if (it == b.element_ids.end())
      throwInputError(c.loc, "channel", c.name,
                      fmt::format("solid '{}' has no element {}", b.name, *c.element_id));
    cc.sub_index = static_cast<std::int32_t>(it - b.element_ids.begin());
    b.per_element = true;
  }
  for (size_t k = 0; k < list.size(); ++k)
    if (list[k].first == c.quantity) {
      cc.element_quantity = static_cast<int>(k);
      const bool vector =
          !c.element_id && (c.quantity == "velocity" || c.quantity == "displacement");
      if (vector) {
        // mass-weighted mean of the block's nodes (the centre-of-mass motion, LS-DYNA matsum's
        // rigid-body velocity)
        static const std::vector<std::string> comps = {"x", "y", "z", "magnitude"};
        const auto it = std::find(comps.begin(), comps.end(),
                                  c.component.empty() ? std::string("magnitude") : c.component);
        if (it == comps.end())
          throwInputError(c.loc, "channel", c.name,
                          fmt::format("unknown component '{}'", c.component), {},
                          "x, y, z or magnitude");
        cc.component = static_cast<int>(it - comps.begin());
      } else if (!c.component.empty()) {
        throwInputError(c.loc, "channel", c.name,
                        fmt::format("solid quantity '{}' has no component", c.quantity));
      }
      return list[k].second;
    }
  std::string names_list;
  for (const auto& [n, k] : list) names_list += (names_list.empty() ? "" : ", ") + n;
  throwInputError(c.loc, "channel", c.name,
                  fmt::format("a solid {} has no quantity '{}'",
                              c.element_id ? "element" : "(without 'element')", c.quantity),
                  {}, names_list);
}

// --------------------------------------------------------------------------------- state ------
void initSolidsState(const Model& m, State& s) {
  const SolidsTable& T = m.solids;
  s.solids = SolidsState{};
  s.solids.blocks.resize(T.blocks.size());
  for (size_t b = 0; b < T.blocks.size(); ++b) {
    const SolidBlock& B = T.blocks[b];
    SolidBlockState& bs = s.solids.blocks[b];
    bs.history.assign(B.connectivity.size() * B.history_per_element, 0.0);
    if (B.per_element) bs.per_element.resize(B.connectivity.size());
    if (B.work_from_forces) {
      bs.f.assign(3 * static_cast<size_t>(B.node_count), 0.0);
      bs.f_prev.assign(3 * static_cast<size_t>(B.node_count), 0.0);
    }
    bs.dt = B.dt0;
    bs.dt_element = B.dt0_element;
    bs.dt_factor = B.dt_factor;
  }
  // groups of blocks over disjoint node ranges (overlapping ranges merge), for the threads
  std::vector<std::int32_t> order(T.blocks.size());
  for (size_t b = 0; b < order.size(); ++b) order[b] = static_cast<std::int32_t>(b);
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return T.blocks[static_cast<size_t>(a)].node_base < T.blocks[static_cast<size_t>(b)].node_base;
  });
  std::int64_t group_end = -1;
  for (const std::int32_t b : order) {
    const SolidBlock& B = T.blocks[static_cast<size_t>(b)];
    if (s.solids.block_groups.empty() || B.node_base >= group_end)
      s.solids.block_groups.emplace_back();
    s.solids.block_groups.back().push_back(b);
    group_end = std::max<std::int64_t>(group_end, std::int64_t{B.node_base} + B.node_count);
  }
  for (auto& g : s.solids.block_groups) std::sort(g.begin(), g.end());  // block order inside
  if (m.sim.threads > 1 && s.solids.block_groups.size() > 1)
    s.solids.pool = std::make_shared<ThreadPool>(m.sim.threads);
  s.solids.contacts.resize(T.contacts.size());
  for (size_t c = 0; c < T.contacts.size(); ++c) {
    ContactState& cs = s.solids.contacts[c];
    cs.points.assign(T.contacts[c].slaves.size(), contact::ContactPointState{});
    if (T.contacts[c].master == ContactInterface::Master::Segments)
      cs.f_all.assign(3 * m.nodes.size(), 0.0);
    cs.f_prev.assign(3 * T.contacts[c].involved.size(), 0.0);
    cs.dt = T.contacts[c].dt0;
  }
  s.solids.cavities.resize(T.cavities.size());
  for (size_t k = 0; k < T.cavities.size(); ++k) {
    FluidCavityState& cs = s.solids.cavities[k];
    cs.volume = cs.min_volume = T.cavities[k].V0;
    cs.x.assign(T.cavities[k].nodes.size(), Vec3::Zero());
    cs.gradient.assign(T.cavities[k].nodes.size(), Vec3::Zero());
    cs.rigid_force.assign(T.cavities[k].rigid_bodies.size(), Vec3::Zero());
    cs.rigid_torque.assign(T.cavities[k].rigid_bodies.size(), Vec3::Zero());
    cs.dt = T.cavities[k].dt0;
  }
  s.solids.refreshStep();
}

}  // namespace necksim
