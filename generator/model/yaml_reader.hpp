// Checked access to a yaml-cpp tree: every read names the file, the line and
// the element, and every map is checked for unknown and duplicate keys.
#pragma once

#include "model_io.hpp"

#include <Eigen/Dense>
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>

namespace mbgen {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  /// 1-based line of a node, 0 when it has none (absent keys).
  static int line(const YAML::Node& node);

  [[noreturn]] void fail(const YAML::Node& at, const std::string& element, const std::string& message) const;

  /// `node` must be a map whose keys are unique scalars from `allowed`.
  void check_map(const YAML::Node& node, const std::string& element,
                 std::initializer_list<const char*> allowed) const;
  /// `node` must be a map with unique scalar keys of any name.
  void check_name_map(const YAML::Node& node, const std::string& element) const;
  /// `node` must be a sequence.
  void check_seq(const YAML::Node& node, const std::string& element, const std::string& what) const;

  /// map[key] as a number / string; `fail` when absent (required) or malformed.
  double real(const YAML::Node& map, const char* key, const std::string& element) const;
  std::optional<double> optional_real(const YAML::Node& map, const char* key, const std::string& element) const;
  std::string text(const YAML::Node& map, const char* key, const std::string& element) const;
  std::optional<std::string> optional_text(const YAML::Node& map, const char* key,
                                           const std::string& element) const;
  /// A node holding [x, y, z].
  Eigen::Vector3d vec3(const YAML::Node& node, const std::string& element, const std::string& what) const;
  double number(const YAML::Node& node, const std::string& element, const std::string& what) const;

 private:
  std::string file_;
};

}  // namespace mbgen
