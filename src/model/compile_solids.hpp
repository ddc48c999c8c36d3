#pragma once
// Compiling the continuum part of a Spec (hexahedral solids, node sets, ties, contacts).
//
// Two stages, because solid nodes are ordinary engine nodes:
//  1. expandSolids() (before the nodes and bodies are compiled): every mesh node becomes a
//     NodeSpec "<solid>.<node id>" with the lumped mass of its elements (plus mass scaling);
//     tied node sets get their body (so compile() adds their mass and inertia to it); the
//     vertices of rigid contact surfaces become massless nodes tied to their body; [[motion]]s
//     and [[load]]s whose target is a node set are expanded to one per node; fluid cavities'
//     surfaces are resolved and checked (closed, outward) and their fluid mass joins the nodes.
//  2. compileSolids() (after the discrete elements): element blocks, contact interfaces, fluid
//     cavities, names.
#include <map>
#include <string>
#include <vector>

#include "model/compile_context.hpp"
#include "model/spec.hpp"
#include "model/state.hpp"
#include "solids/fluid_cavity.hpp"

namespace necksim {

/// What stage 1 derives and stage 2 uses.
struct SolidPrep {
  std::vector<int> node_base;  // per solid: spec-node index of its first node
  std::vector<std::vector<solids::Hex8Reference>> reference;
  std::vector<std::vector<solids::Hex8GaussReference>> gauss;
  std::vector<std::vector<double>> dt_factor;  // per solid: empty, or per element (mass scaling)
  std::vector<double> mass, added_mass;        // per solid, kg
  std::vector<std::vector<int>> set_nodes;     // per node set: spec-node indices
  std::map<std::string, int> solid_index, set_index;
  std::vector<int> surface_base;  // per contact: first vertex node (Surface), else -1
  // per fluid cavity: its nodes (spec-node indices), faces over them, volume at t0 (m^3)
  std::vector<std::vector<int>> cavity_nodes;
  std::vector<solids::CavitySurface> cavity_surface;
  std::vector<double> cavity_V0;
};

/// Whether the Spec has anything for this module.
bool hasSolids(const Spec& spec);

/// Stage 1: a copy of `spec` with the solid nodes and the node-set expansions.
Spec expandSolids(const Spec& spec, SolidPrep& prep);

/// Stage 2: fills ctx.m.solids and registers the solid, node-set and contact names.
void compileSolids(CompileContext& ctx, SolidPrep& prep);

/// Compiles a `kind = "solid"` or `kind = "contact"` channel (called by compileChannels);
/// returns the quantity of its value.
units::Quantity compileSolidChannel(const ChannelSpec& c, Model& m, const NameTable& names,
                                    CompiledChannel& cc);

/// Sizes the solids' part of a State (called by makeState).
void initSolidsState(const Model& m, State& s);

}  // namespace necksim
