#include "io/toml_reader.hpp"

#include <sstream>

namespace necksim::io {

SourceLoc TomlContext::locOf(const toml::node& n) const {
  auto it = overrides.find(&n);
  if (it != overrides.end()) return it->second;
  const auto& src = n.source();
  return SourceLoc{src.path ? std::string(*src.path) : file, static_cast<int>(src.begin.line),
                   static_cast<int>(src.begin.column)};
}

SourceLoc TomlContext::locOf(const toml::key& k) const {
  const auto& src = k.source();
  return SourceLoc{src.path ? std::string(*src.path) : file, static_cast<int>(src.begin.line),
                   static_cast<int>(src.begin.column)};
}

std::filesystem::path TomlContext::resolvePath(const toml::node& n,
                                               const std::string& value) const {
  std::filesystem::path p(value);
  // lexically normal, so that reports and summaries show "data/x" rather than "scenarios/../data/x"
  if (p.is_absolute()) return p.lexically_normal();
  if (overrides.count(&n)) return (std::filesystem::current_path() / p).lexically_normal();
  return (base_dir / p).lexically_normal();
}

std::string Range::str() const {
  auto fmtv = [](double v) {
    return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : fmt::format("{}", v);
  };
  if (std::isinf(min) && std::isinf(max)) return "a finite number";
  if (std::isinf(max)) return fmt::format("{} {}", min_open ? ">" : ">=", fmtv(min));
  if (std::isinf(min)) return fmt::format("{} {}", max_open ? "<" : "<=", fmtv(max));
  return fmt::format("{}{}, {}{}", min_open ? "(" : "[", fmtv(min), fmtv(max),
                     max_open ? ")" : "]");
}

std::string_view tomlType(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "number";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::array:
      return "array";
    case toml::node_type::table:
      return "table";
    default:
      return "date/time";
  }
}

std::string tomlValueStr(const toml::node& n) {
  std::ostringstream os;
  if (n.is_string())
    os << '"' << n.as_string()->get() << '"';
  else if (n.is_array())
    os << *n.as_array();
  else if (n.is_table())
    os << "{...}";
  else if (n.is_integer())
    os << n.as_integer()->get();
  else if (n.is_floating_point())
    os << n.as_floating_point()->get();
  else if (n.is_boolean())
    os << (n.as_boolean()->get() ? "true" : "false");
  else
    os << tomlType(n);
  std::string s = os.str();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

TableReader::TableReader(const toml::table& t, const TomlContext& ctx, std::string kind,
                         std::string name)
    : t_(t), ctx_(ctx), kind_(std::move(kind)), name_(std::move(name)) {}

SourceLoc TableReader::loc() const {
  return ctx_.locOf(t_);
}

SourceLoc TableReader::locOf(std::string_view key) const {
  const toml::node* n = t_.get(key);
  return n ? ctx_.locOf(*n) : loc();
}

void TableReader::fail(std::string_view key, std::string_view what, std::string_view got,
                       std::string_view expected) const {
  throwInputError(locOf(key), kind_, name_, fmt::format("'{}' {}", key, what), got, expected);
}

void TableReader::failAt(const toml::node& n, std::string_view what, std::string_view got,
                         std::string_view expected) const {
  throwInputError(ctx_.locOf(n), kind_, name_, what, got, expected);
}

const toml::node* TableReader::node(std::string_view key) {
  used_.emplace(key);
  return t_.get(key);
}

std::optional<double> TableReader::optNumber(std::string_view key, Range r) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  double v;
  if (n->is_integer())
    v = static_cast<double>(n->as_integer()->get());
  else if (n->is_floating_point())
    v = n->as_floating_point()->get();
  else
    fail(key, "must be a number", fmt::format("{} {}", tomlType(*n), tomlValueStr(*n)), r.str());
  if (!r.contains(v)) fail(key, "is out of range", fmt::format("{}", v), r.str());
  return v;
}

double TableReader::number(std::string_view key, Range r) {
  if (!has(key))
    throwInputError(loc(), kind_, name_, fmt::format("missing required key '{}'", key), {},
                    r.str());
  return *optNumber(key, r);
}

long TableReader::integer(std::string_view key, long def, long min, long max) {
  const toml::node* n = node(key);
  if (!n) return def;
  if (!n->is_integer())
    fail(key, "must be an integer", fmt::format("{} {}", tomlType(*n), tomlValueStr(*n)));
  const long v = static_cast<long>(n->as_integer()->get());
  if (v < min || v > max)
    fail(key, "is out of range", fmt::format("{}", v), fmt::format("[{}, {}]", min, max));
  return v;
}

std::optional<std::string> TableReader::optString(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_string())
    fail(key, "must be a string", fmt::format("{} {}", tomlType(*n), tomlValueStr(*n)));
  return n->as_string()->get();
}

std::string TableReader::string(std::string_view key) {
  if (!has(key))
    throwInputError(loc(), kind_, name_, fmt::format("missing required key '{}'", key));
  return *optString(key);
}

std::string TableReader::choice(std::string_view key, const std::vector<std::string>& allowed,
                                std::optional<std::string> def) {
  std::optional<std::string> v = optString(key);
  std::string list;
  for (const auto& a : allowed) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", a);
  if (!v) {
    if (!def)
      throwInputError(loc(), kind_, name_, fmt::format("missing required key '{}'", key), {}, list);
    return *def;
  }
  for (const auto& a : allowed)
    if (a == *v) return *v;
  fail(key, "has an unknown value", fmt::format("\"{}\"", *v), fmt::format("one of {}", list));
}

bool TableReader::boolean(std::string_view key, bool def) {
  const toml::node* n = node(key);
  if (!n) return def;
  if (!n->is_boolean())
    fail(key, "must be true or false", fmt::format("{} {}", tomlType(*n), tomlValueStr(*n)));
  return n->as_boolean()->get();
}

std::vector<double> TableReader::numbers(std::string_view key, size_t min_count) {
  const toml::node* n = node(key);
  if (!n) return {};
  const toml::array* a = n->as_array();
  if (!a)
    fail(key, "must be an array of numbers", fmt::format("{} {}", tomlType(*n), tomlValueStr(*n)));
  std::vector<double> out;
  for (const auto& e : *a) {
    if (e.is_integer())
      out.push_back(static_cast<double>(e.as_integer()->get()));
    else if (e.is_floating_point())
      out.push_back(e.as_floating_point()->get());
    else
      failAt(e, fmt::format("'{}' must contain only numbers", key),
             fmt::format("{} {}", tomlType(e), tomlValueStr(e)));
    if (!std::isfinite(out.back()))
      failAt(e, fmt::format("'{}' contains a non-finite number", key));
  }
  if (out.size() < min_count)
    fail(key, "has too few numbers", fmt::format("{}", out.size()),
         fmt::format("at least {}", min_count));
  return out;
}

std::optional<Vec3> TableReader::optVec3(std::string_view key) {
  if (!has(key)) {
    used_.emplace(key);
    return std::nullopt;
  }
  const std::vector<double> v = numbers(key);
  if (v.size() != 3)
    fail(key, "must have 3 numbers", fmt::format("{} numbers", v.size()), "[x, y, z]");
  return Vec3(v[0], v[1], v[2]);
}

Vec3 TableReader::vec3(std::string_view key) {
  if (!has(key))
    throwInputError(loc(), kind_, name_, fmt::format("missing required key '{}'", key), {},
                    "[x, y, z]");
  return *optVec3(key);
}

std::vector<std::string> TableReader::strings(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) return {};
  const toml::array* a = n->as_array();
  if (!a)
    fail(key, "must be an array of strings", fmt::format("{} {}", tomlType(*n), tomlValueStr(*n)));
  std::vector<std::string> out;
  for (const auto& e : *a) {
    if (!e.is_string())
      failAt(e, fmt::format("'{}' must contain only strings", key),
             fmt::format("{} {}", tomlType(e), tomlValueStr(e)));
    out.push_back(e.as_string()->get());
  }
  return out;
}

std::optional<std::filesystem::path> TableReader::optPath(std::string_view key) {
  const toml::node* n = t_.get(key);
  std::optional<std::string> s = optString(key);
  if (!s) return std::nullopt;
  return ctx_.resolvePath(*n, *s);
}

const toml::table* TableReader::table(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) return nullptr;
  if (!n->is_table())
    fail(key, "must be a table", fmt::format("{} {}", tomlType(*n), tomlValueStr(*n)),
         "{ key = value, ... }");
  return n->as_table();
}

std::vector<const toml::table*> TableReader::tables(std::string_view key) {
  const toml::node* n = node(key);
  std::vector<const toml::table*> out;
  if (!n) return out;
  if (n->is_table()) {
    out.push_back(n->as_table());
    return out;
  }
  const toml::array* a = n->as_array();
  if (!a)
    fail(key, "must be an array of tables", fmt::format("{} {}", tomlType(*n), tomlValueStr(*n)),
         fmt::format("[[{}]] sections", key));
  for (const auto& e : *a) {
    if (!e.is_table())
      failAt(e, fmt::format("'{}' must contain only tables", key),
             fmt::format("{} {}", tomlType(e), tomlValueStr(e)));
    out.push_back(e.as_table());
  }
  return out;
}

void TableReader::finish() {
  for (const auto& [k, v] : t_) {
    if (used_.count(k.str())) continue;
    std::string list;
    for (const auto& u : used_) list += fmt::format("{}{}", list.empty() ? "" : ", ", u);
    // a key added by --set has no position in the file: point at the override instead
    const SourceLoc kl = k.source().begin.line > 0 ? ctx_.locOf(k) : ctx_.locOf(v);
    throwInputError(kl, kind_, name_, fmt::format("unknown key '{}'", k.str()), {},
                    list.empty() ? std::string("no keys here") : fmt::format("one of: {}", list));
  }
}

}  // namespace necksim::io
