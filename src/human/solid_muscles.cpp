#include "human/solid_muscles.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "io/csv_table.hpp"

namespace necksim::human {
namespace {

namespace fs = std::filesystem;

std::string underscored(std::string s) {
  std::replace(s.begin(), s.end(), ' ', '_');
  return s;
}

}  // namespace

std::string solidMuscleName(const std::string& group, const std::string& side) {
  return "muscle_" + underscored(group) + "_" + side;
}

SolidMuscleParams readSolidMuscleParams(const fs::path& csv) {
  const io::CsvTable t = io::CsvTable::read(csv.string());
  std::map<std::string, size_t> row;
  for (size_t r = 0; r < t.rows(); ++r) row[t.text(r, "parameter")] = r;
  auto get = [&](const char* name, double lo, bool lo_open) {
    auto it = row.find(name);
    if (it == row.end())
      throwInputError(SourceLoc{csv.string(), 0, 0}, "solid muscle parameter", name, "is missing");
    const double v = t.number(it->second, "value");
    if (!std::isfinite(v) || v < lo || (lo_open && v == lo))
      throwInputError(t.loc(it->second), "solid muscle parameter", name, "is out of range",
                      fmt::format("{}", v),
                      lo_open ? fmt::format("> {}", lo) : fmt::format(">= {}", lo));
    return v;
  };
  SolidMuscleParams p;
  p.specific_tension = get("specific_tension", 0.0, true);
  p.density = get("density", 0.0, true);
  p.shear = get("shear_modulus", 0.0, true);
  p.bulk = get("bulk_modulus", 0.0, true);
  p.element_length = get("element_length", 0.0, true);
  p.mass_scaling_dt = get("mass_scaling_dt", 0.0, false);
  auto f = row.find("formulation");
  if (f != row.end()) {
    p.formulation = t.text(f->second, "value");
    if (p.formulation != "selective_reduced" && p.formulation != "one_point")
      throwInputError(t.loc(f->second), "solid muscle parameter", "formulation",
                      "is not a hexahedron formulation", p.formulation,
                      "selective_reduced or one_point");
  }
  return p;
}

PrismFaces appendPrism(solids::HexMesh& mesh, const Vec3& a, const Vec3& b, double area,
                       int n_along, long part, const Vec3& side_hint) {
  const Vec3 d = b - a;
  const double L = d.norm();
  if (!(L > 0.0) || !(area > 0.0) || n_along < 1)
    throwInputError(SourceLoc{"<solid muscle prism>", 0, 0}, "prism", "",
                    "needs distinct end points, a positive area and at least one element",
                    fmt::format("L = {} m, A = {} m^2, n = {}", L, area, n_along));
  const Vec3 t = d / L;
  // first section axis: the hint normal to the axis (fall back to global y, then x)
  Vec3 u = side_hint - side_hint.dot(t) * t;
  if (u.norm() < 1e-3 * std::max(side_hint.norm(), 1e-300)) u = Vec3::UnitY() - t.y() * t;
  if (u.norm() < 1e-3) u = Vec3::UnitX() - t.x() * t;
  u.normalize();
  const Vec3 v = t.cross(u);  // (u, v, t) right-handed
  const double h = 0.5 * std::sqrt(area);
  long next_node = 1, next_elem = 1;
  if (!mesh.node_ids.empty())
    next_node = *std::max_element(mesh.node_ids.begin(), mesh.node_ids.end()) + 1;
  if (!mesh.element_ids.empty())
    next_elem = *std::max_element(mesh.element_ids.begin(), mesh.element_ids.end()) + 1;
  const int first = static_cast<int>(mesh.node_ids.size());
  // section corners counter-clockwise about t: (-,-), (+,-), (+,+), (-,+) in (u, v)
  const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
  for (int k = 0; k <= n_along; ++k) {
    const Vec3 c = a + d * (static_cast<double>(k) / n_along);
    for (int q = 0; q < 4; ++q) {
      const Vec3 x = c + h * (su[q] * u + sv[q] * v);
      mesh.node_ids.push_back(next_node++);
      mesh.coords.insert(mesh.coords.end(), {x.x(), x.y(), x.z()});
    }
  }
  for (int k = 0; k < n_along; ++k) {
    const int b0 = first + 4 * k, b1 = first + 4 * (k + 1);
    mesh.element_ids.push_back(next_elem++);
    mesh.part_ids.push_back(part);
    mesh.connectivity.push_back({b0, b0 + 1, b0 + 2, b0 + 3, b1, b1 + 1, b1 + 2, b1 + 3});
  }
  PrismFaces f;
  for (int q = 0; q < 4; ++q) {
    f.start[static_cast<size_t>(q)] = first + q;
    f.end[static_cast<size_t>(q)] = first + 4 * n_along + q;
  }
  return f;
}

void buildSolidMuscles(const HeadNeckOptions& opt, const std::vector<MusclePathPoints>& muscles,
                       Spec& spec) {
  const SolidMuscleParams par =
      readSolidMuscleParams(opt.data_dir / "solid_muscles" / "parameters.csv");
  // F_max of every Hill muscle (the PCSA is F_max / specific tension)
  const io::CsvTable tab = io::CsvTable::read((opt.data_dir / "muscles.csv").string());
  std::map<std::string, double> fmax;
  for (size_t r = 0; r < tab.rows(); ++r) fmax[tab.text(r, "id")] = tab.number(r, "fmax_N");

  solids::MaterialParams mat;
  mat.kind = solids::MaterialKind::NeoHookean;
  mat.density = par.density;
  mat.shear = par.shear;
  mat.bulk = par.bulk;
  const SourceLoc mat_loc{(opt.data_dir / "solid_muscles" / "parameters.csv").string(), 0, 0};
  solids::finalizeMaterial(mat, mat_loc, "solid muscle");
  solids::Hex8Params hp;
  hp.formulation = par.formulation == "one_point" ? solids::Hex8Formulation::OnePoint
                                                  : solids::Hex8Formulation::SelectiveReduced;

  // one solid per group and side, in the order the groups first appear
  std::vector<std::string> order;
  std::map<std::string, std::vector<const MusclePathPoints*>> by_solid;
  for (const auto& m : muscles) {
    const std::string name = solidMuscleName(m.group, m.side);
    if (!by_solid.count(name)) order.push_back(name);
    by_solid[name].push_back(&m);
  }
  std::set<std::string> bodies;
  for (const auto& b : spec.bodies) bodies.insert(b.name);

  for (const auto& name : order) {
    SolidSpec s;
    s.name = name;
    s.loc = opt.loc;
    s.material = mat;
    s.material_kind = "neo_hookean";
    s.material_loc = mat_loc;
    s.params = hp;
    if (par.mass_scaling_dt > 0) {
      s.mass_scaling_dt = par.mass_scaling_dt;
      s.mass_scaling_loc = mat_loc;
    }
    std::map<std::string, std::vector<long>> tied;  // body -> node ids
    long part = 0;
    for (const MusclePathPoints* m : by_solid[name]) {
      ++part;  // one part per Hill muscle element, in table order within the group and side
      auto f = fmax.find(m->id);
      if (f == fmax.end()) throwInputError(opt.loc, "solid muscle", m->id, "is not in muscles.csv");
      const double area = f->second / par.specific_tension;
      for (size_t k = 0; k + 1 < m->points.size(); ++k) {
        const auto& [ba, pa] = m->points[k];
        const auto& [bb, pb] = m->points[k + 1];
        for (const auto* body : {&ba, &bb})
          if (!bodies.count(*body))
            throwInputError(
                opt.loc, "solid muscle", m->id,
                fmt::format("attaches to body '{}', which the model does not have", *body));
        const double L = (pb - pa).norm();
        if (L < 1e-6) continue;  // coincident path points: no piece
        const int n = std::max(1, static_cast<int>(std::ceil(L / par.element_length - 1e-9)));
        const PrismFaces faces = appendPrism(s.mesh, pa, pb, area, n, part);
        for (int i : faces.start) tied[ba].push_back(s.mesh.node_ids[static_cast<size_t>(i)]);
        for (int i : faces.end) tied[bb].push_back(s.mesh.node_ids[static_cast<size_t>(i)]);
      }
    }
    if (s.mesh.numElements() == 0)
      throwInputError(opt.loc, "solid muscle", name, "has no piece of positive length");
    solids::validateHexMesh(s.mesh, opt.loc);
    spec.solids.push_back(std::move(s));
    for (auto& [body, ids] : tied) {
      NodeSetSpec ns;
      ns.name = name + "_on_" + body;
      ns.loc = opt.loc;
      ns.solid = name;
      ns.ids = ids;
      ns.has_ids = true;
      spec.node_sets.push_back(std::move(ns));
      TieSpec tie;
      tie.name = "tie_" + name + "_" + body;
      tie.loc = opt.loc;
      tie.nodes = name + "_on_" + body;
      tie.body = body;
      spec.ties.push_back(std::move(tie));
    }
  }
}

}  // namespace necksim::human
