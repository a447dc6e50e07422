// Constraints file (models/constraints.md) -> ConstraintFile.
#include "constraint_io.hpp"

#include "model_builder.hpp"
#include "yaml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace mbgen {

namespace {

constexpr std::size_t kMaxElements = 1000;
constexpr std::size_t kMaxPolynomialTerms = 10;
constexpr double kMinDirectionNorm = 1e-9;

class ConstraintReader {
 public:
  ConstraintReader(const std::string& file, const Model& model) : r_(file), model_(model) {}

  ConstraintFile read(const YAML::Node& root) {
    if (root.IsNull()) throw ModelError(r_.file(), 0, "", "file is empty (no YAML content)");
    r_.check_map(root, "top level", {"model", "initial", "constraints"});
    ConstraintFile out;
    out.constraints.source_path = r_.file();
    if (const auto name = r_.optional_text(root, "model", "top level"); name && *name != model_.name)
      r_.fail(root["model"], "model", fmt::format("file is for model '{}', not '{}'", *name, model_.name));
    if (root["initial"].IsDefined()) read_initial(root["initial"], out);
    const YAML::Node list = root["constraints"];
    if (!list.IsDefined()) r_.fail(root, "top level", "missing key 'constraints'");
    r_.check_seq(list, "constraints", "constraints");
    if (list.size() > kMaxElements) r_.fail(list, "constraints", fmt::format("more than {} constraints", kMaxElements));
    std::set<std::string> names;
    for (const YAML::Node& c : list) {
      const std::string element = element_name(c, names);
      read_element(c, element, out.constraints);
    }
    return out;
  }

 private:
  void read_initial(const YAML::Node& node, ConstraintFile& out) const {
    r_.check_map(node, "initial", {"q", "qd"});
    for (const char* key : {"q", "qd"}) {
      const YAML::Node values = node[key];
      if (!values.IsDefined()) continue;
      const std::string element = fmt::format("initial.{}", key);
      r_.check_name_map(values, element);
      for (auto it = values.begin(); it != values.end(); ++it) {
        coordinate(it->first, element);
        (std::string(key) == "q" ? out.q0 : out.qd0)[it->first.Scalar()] =
            r_.number(it->second, element, it->first.Scalar());
      }
    }
  }

  std::string element_name(const YAML::Node& c, std::set<std::string>& names) const {
    if (!c.IsMap()) r_.fail(c, "constraints", "each constraint must be a map with 'name' and 'type'");
    const std::string name = r_.text(c, "name", "constraints");
    if (!names.insert(name).second) r_.fail(c["name"], "constraint " + name, "duplicate constraint name");
    return "constraint " + name;
  }

  void read_element(const YAML::Node& c, const std::string& element, ConstraintSet& set) const {
    const std::string name = c["name"].Scalar();
    const std::string type = r_.text(c, "type", element);
    ConstraintRow row;
    row.label = name;
    if (type == "point_on_plane") {
      r_.check_map(c, element, {"name", "type", "body", "point", "normal", "offset"});
      point(c, element, row);
      row.kind = RowKind::kPointProjection;
      row.direction = unit(c, "normal", element);
      row.target = time_function(c, "offset", element, true);
      set.rows.push_back(row);
    } else if (type == "point_on_line" || type == "fixed_point") {
      const bool line = type == "point_on_line";
      if (line) r_.check_map(c, element, {"name", "type", "body", "point", "origin", "direction"});
      else r_.check_map(c, element, {"name", "type", "body", "point", "origin"});
      point(c, element, row);
      row.kind = RowKind::kPointProjection;
      if (!c["origin"].IsDefined()) r_.fail(c, element, "missing key 'origin'");
      const Eigen::Vector3d origin = r_.vec3(c["origin"], element, "origin");
      std::vector<std::pair<std::string, Eigen::Vector3d>> normals;
      if (line) {
        // two unit normals of the line: n1 across the axis least aligned with d, n2 = d x n1
        const Eigen::Vector3d d = unit(c, "direction", element);
        Eigen::Index least = 0;
        d.cwiseAbs().minCoeff(&least);
        const Eigen::Vector3d n1 = d.cross(Eigen::Vector3d::Unit(least)).normalized();
        normals = {{".n1", n1}, {".n2", d.cross(n1)}};
      } else {
        normals = {{".x", Eigen::Vector3d::UnitX()}, {".y", Eigen::Vector3d::UnitY()}, {".z", Eigen::Vector3d::UnitZ()}};
      }
      for (const auto& [suffix, n] : normals) {
        ConstraintRow r = row;
        r.label = name + suffix;
        r.direction = n;
        r.target.coefficients = {n.dot(origin)};
        set.rows.push_back(r);
      }
    } else if (type == "coupling") {
      // q_coordinate - ratio q_to = offset
      r_.check_map(c, element, {"name", "type", "coordinate", "to", "ratio", "offset"});
      row.kind = RowKind::kCoordinates;
      const int i = coordinate(required(c, "coordinate", element), element);
      const int j = coordinate(required(c, "to", element), element);
      if (i == j) r_.fail(c["to"], element, "a coordinate cannot be coupled to itself");
      row.weights = {{i, 1.0}, {j, -r_.real(c, "ratio", element)}};
      row.target.coefficients = {r_.optional_real(c, "offset", element).value_or(0.0)};
      set.rows.push_back(row);
    } else if (type == "prescribed") {
      r_.check_map(c, element, {"name", "type", "coordinate", "position"});
      row.kind = RowKind::kCoordinates;
      row.weights = {{coordinate(required(c, "coordinate", element), element), 1.0}};
      row.target = time_function(c, "position", element, true);
      set.rows.push_back(row);
    } else if (type == "velocity") {
      read_velocity(c, element, row);
      set.rows.push_back(row);
    } else {
      r_.fail(c["type"], element,
              fmt::format("unknown type '{}' (allowed: point_on_plane, point_on_line, fixed_point, coupling, "
                          "prescribed, velocity)",
                          type));
    }
  }

  // either rates: {NAME: c, ...} or a point velocity along a direction
  void read_velocity(const YAML::Node& c, const std::string& element, ConstraintRow& row) const {
    r_.check_map(c, element, {"name", "type", "rates", "body", "point", "direction", "frame", "value"});
    if (c["rates"].IsDefined()) {
      for (const char* key : {"body", "point", "direction", "frame"})
        if (c[key].IsDefined()) r_.fail(c[key], element, fmt::format("'{}' does not go with 'rates'", key));
      row.kind = RowKind::kRates;
      const YAML::Node rates = c["rates"];
      r_.check_name_map(rates, element + " rates");
      if (rates.size() == 0) r_.fail(rates, element, "'rates' names no coordinate");
      for (auto it = rates.begin(); it != rates.end(); ++it)
        row.weights.emplace_back(coordinate(it->first, element), r_.number(it->second, element, it->first.Scalar()));
    } else {
      row.kind = RowKind::kPointVelocity;
      point(c, element, row);
      row.direction = unit(c, "direction", element);
      const std::string frame = r_.optional_text(c, "frame", element).value_or("world");
      if (frame != "world" && frame != "body")
        r_.fail(c["frame"], element, fmt::format("frame '{}': expected 'world' or 'body'", frame));
      row.body_fixed_direction = frame == "body";
    }
    row.target = time_function(c, "value", element, false);
  }

  YAML::Node required(const YAML::Node& c, const char* key, const std::string& element) const {
    if (!c[key].IsDefined()) r_.fail(c, element, fmt::format("missing key '{}'", key));
    return c[key];
  }

  void point(const YAML::Node& c, const std::string& element, ConstraintRow& row) const {
    const YAML::Node body = required(c, "body", element);
    if (!body.IsScalar()) r_.fail(body, element, "'body' must be a body name");
    const auto it = std::find_if(model_.bodies.begin(), model_.bodies.end(),
                                 [&](const Body& b) { return b.name == body.Scalar(); });
    if (it == model_.bodies.end())
      r_.fail(body, element, fmt::format("unknown body '{}' in model '{}'", body.Scalar(), model_.name));
    row.body = static_cast<int>(it - model_.bodies.begin());
    row.point = c["point"].IsDefined() ? r_.vec3(c["point"], element, "point") : Eigen::Vector3d::Zero();
  }

  int coordinate(const YAML::Node& node, const std::string& element) const {
    if (!node.IsScalar()) r_.fail(node, element, "expected a coordinate name");
    const std::vector<std::string> names = model_.coordinate_names();
    const auto it = std::find(names.begin(), names.end(), node.Scalar());
    if (it == names.end()) {
      std::string known;
      for (const std::string& s : names) known += (known.empty() ? "" : ", ") + s;
      r_.fail(node, element, fmt::format("unknown coordinate '{}' (model '{}' has: {})", node.Scalar(), model_.name, known));
    }
    return static_cast<int>(it - names.begin());
  }

  Eigen::Vector3d unit(const YAML::Node& c, const char* key, const std::string& element) const {
    const YAML::Node node = required(c, key, element);
    const Eigen::Vector3d v = r_.vec3(node, element, key);
    if (v.norm() < kMinDirectionNorm) r_.fail(node, element, fmt::format("'{}' must not be zero", key));
    return v.normalized();
  }

  // a number (constant), {polynomial: [c0, c1, ...]} or {start: s0, speed: v}
  Polynomial time_function(const YAML::Node& c, const char* key, const std::string& element, bool needed) const {
    const YAML::Node node = c[key];
    Polynomial p;
    if (!node.IsDefined()) {
      if (needed) r_.fail(c, element, fmt::format("missing key '{}'", key));
      return p;
    }
    if (node.IsScalar()) {
      p.coefficients = {r_.number(node, element, key)};
      return p;
    }
    const std::string what = element + " " + key;
    if (!node.IsMap()) r_.fail(node, element, fmt::format("'{}' must be a number, {{polynomial: [...]}} or {{start, speed}}", key));
    if (node["polynomial"].IsDefined()) {
      r_.check_map(node, what, {"polynomial"});
      const YAML::Node list = node["polynomial"];
      r_.check_seq(list, what, "polynomial");
      if (list.size() == 0 || list.size() > kMaxPolynomialTerms)
        r_.fail(list, what, fmt::format("'polynomial' needs 1 to {} coefficients", kMaxPolynomialTerms));
      for (const YAML::Node& v : list) p.coefficients.push_back(r_.number(v, what, "polynomial"));
    } else {
      r_.check_map(node, what, {"start", "speed"});
      p.coefficients = {r_.real(node, "start", what), r_.real(node, "speed", what)};
    }
    return p;
  }

  YamlReader r_;
  const Model& model_;
};

}  // namespace

ConstraintFile load_constraints(const std::string& path, const Model& model) {
  const std::string text = read_model_text(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ModelError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
  }
  try {
    return ConstraintReader(path, model).read(root);
  } catch (const YAML::Exception& e) {
    throw ModelError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "malformed YAML structure: " + e.msg);
  }
}

}  // namespace mbgen
