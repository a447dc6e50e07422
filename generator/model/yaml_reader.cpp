#include "yaml_reader.hpp"

#include "model_builder.hpp"

#include <fmt/format.h>

#include <set>

namespace mbgen {

int YamlReader::line(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

void YamlReader::fail(const YAML::Node& at, const std::string& element, const std::string& message) const {
  throw ModelError(file_, line(at), element, message);
}

void YamlReader::check_map(const YAML::Node& node, const std::string& element,
                           std::initializer_list<const char*> allowed) const {
  if (!node.IsMap()) fail(node, element, "expected a map of keys");
  std::set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) fail(it->first, element, "map keys must be plain names");
    const std::string key = it->first.Scalar();
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(it->first, element, fmt::format("unknown key '{}' (allowed: {})", key, list));
    }
    if (!seen.insert(key).second) fail(it->first, element, fmt::format("duplicate key '{}'", key));
  }
}

void YamlReader::check_name_map(const YAML::Node& node, const std::string& element) const {
  if (!node.IsMap()) fail(node, element, "expected a map of names");
  std::set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar() || it->first.Scalar().empty()) fail(it->first, element, "map keys must be plain names");
    if (!seen.insert(it->first.Scalar()).second)
      fail(it->first, element, fmt::format("duplicate key '{}'", it->first.Scalar()));
  }
}

void YamlReader::check_seq(const YAML::Node& node, const std::string& element, const std::string& what) const {
  if (!node.IsSequence()) fail(node, element, fmt::format("'{}' must be a list", what));
}

double YamlReader::number(const YAML::Node& node, const std::string& element, const std::string& what) const {
  if (!node.IsScalar()) fail(node, element, fmt::format("'{}' must be a number", what));
  const std::optional<double> v = parse_real(node.Scalar());
  if (!v)
    fail(node, element,
         fmt::format("'{}': '{}' is not a finite number of magnitude at most 1e9", what, node.Scalar()));
  return *v;
}

double YamlReader::real(const YAML::Node& map, const char* key, const std::string& element) const {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) fail(map, element, fmt::format("missing key '{}'", key));
  return number(n, element, key);
}

std::optional<double> YamlReader::optional_real(const YAML::Node& map, const char* key,
                                                const std::string& element) const {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return std::nullopt;
  return number(n, element, key);
}

std::string YamlReader::text(const YAML::Node& map, const char* key, const std::string& element) const {
  const std::optional<std::string> s = optional_text(map, key, element);
  if (!s) fail(map, element, fmt::format("missing key '{}'", key));
  return *s;
}

std::optional<std::string> YamlReader::optional_text(const YAML::Node& map, const char* key,
                                                     const std::string& element) const {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return std::nullopt;
  if (!n.IsScalar() || n.Scalar().empty()) fail(n, element, fmt::format("'{}' must be a non-empty name", key));
  return n.Scalar();
}

Eigen::Vector3d YamlReader::vec3(const YAML::Node& node, const std::string& element, const std::string& what) const {
  if (!node.IsSequence() || node.size() != 3) fail(node, element, fmt::format("'{}' must be a list [x, y, z]", what));
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) v(static_cast<Eigen::Index>(i)) = number(node[i], element, what);
  return v;
}

}  // namespace mbgen
