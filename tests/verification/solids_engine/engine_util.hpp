#pragma once
// Helpers for the engine-level solids/contact tests: models from scenario text or files, runs,
// channel lookup, node ids of the box generator.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dynamics/integrator.hpp"
#include "io/scenario_reader.hpp"
#include "model/compile.hpp"
#include "run/runner.hpp"
#include "support/scenario.hpp"

namespace necksim::test {

/// Channel values by name (ASSERT-style failure when absent).
inline const std::vector<double>& channel(const Model& m, const RunResult& r,
                                          const std::string& name) {
  const int i = channelIndex(m, name);
  if (i < 0) throw std::runtime_error("no channel " + name);
  return r.values[static_cast<size_t>(i)];
}

/// The message of the InputError that compiling the scenario text throws, or "(no error)".
inline std::string errorOf(const std::string& toml) {
  try {
    modelFromToml(toml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

/// Engine node index of node `id` of solid `solid` ("<solid>.<id>").
inline size_t solidNode(const Model& m, const std::string& solid, long id) {
  const std::string name = solid + "." + std::to_string(id);
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes.name[i] == name) return i;
  throw std::runtime_error("no node " + name);
}

/// Node id of grid point (i, j, k) of a box mesh with nx x ny elements in x and y.
inline long boxNodeId(int nx, int ny, int i, int j, int k) {
  return 1 + i + (nx + 1) * (j + (ny + 1) * k);
}

/// Example scenario path.
inline std::string example(const std::string& name) {
  return sourceDir() + "/examples/" + name + ".toml";
}

}  // namespace necksim::test
