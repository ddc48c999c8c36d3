#pragma once
// Reads a scenario TOML file (format_version 1) into a Spec. Command-line overrides
// (`--set KEY=VALUE`) are applied to the parsed document before the Spec is built, so they are
// validated like the file itself. See docs/scenario-format.md for every key.
#include <functional>
#include <string>
#include <vector>

#include "io/toml_reader.hpp"
#include "model/spec.hpp"

namespace necksim::io {

inline constexpr int kScenarioFormatVersion = 1;

/// A builder owns one top-level table of the scenario (e.g. [head_neck]) and adds entities to the
/// Spec from it. Builders are registered explicitly (registerBuilders), never by static init.
struct ScenarioBuilder {
  std::string table;  // top-level key
  std::function<void(TableReader&, Spec&)> build;
};
std::vector<ScenarioBuilder>& scenarioBuilders();
/// Registers a builder for `table` once (a second call for the same table does nothing).
void registerScenarioBuilder(const std::string& table,
                             std::function<void(TableReader&, Spec&)> build);

/// Parses `path` and applies `overrides` ("a.b.c=value") to the document; `ctx` receives the
/// file context (source positions of overridden values). For readers of special scenario kinds.
toml::table parseScenarioDocument(const std::string& path,
                                  const std::vector<std::string>& overrides, TomlContext& ctx);

/// Parses `path`, applies `overrides` ("a.b.c=value"), and builds the Spec.
Spec readScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// An orientation table `key` = {axis, angle_deg} | {quaternion} | {cardan_xyz_deg}; identity if
/// absent.
Quat readOrientation(TableReader& r, std::string_view key);

/// Builds a Spec from TOML text (tests); `name` is used as the file name in messages.
Spec readScenarioString(const std::string& text, const std::string& name,
                        const std::vector<std::string>& overrides = {});

}  // namespace necksim::io
