// Turning the bodies and joints read from a file into a Model: name lookup,
// tree topology (one root, no cycles, topological joint order) and the order of
// the generalized coordinates. Shared by the YAML and URDF loaders.
#pragma once

#include "model_io.hpp"
#include "model_text.hpp"

#include <mbgen/model.hpp>

#include <optional>
#include <string>
#include <vector>

namespace mbgen {

/// Hard limits on what a model file may hold (absurd sizes are errors, not hangs).
inline constexpr std::size_t kMaxBodies = 10000;

/// Where each element of a Model came from, for error messages.
struct SourceMap {
  std::string file;
  std::string body_word = "body";  ///< "link" for URDF
  std::vector<int> body_lines;     ///< per Model::bodies entry, 0 = unknown
  std::vector<int> joint_lines;    ///< per Model::joints entry, 0 = unknown

  int body_line(std::size_t i) const { return i < body_lines.size() ? body_lines[i] : 0; }
  int joint_line(std::size_t i) const { return i < joint_lines.size() ? joint_lines[i] : 0; }
  std::string body_element(const std::string& name) const { return body_word + " '" + name + "'"; }
  static std::string joint_element(const std::string& name) { return "joint '" + name + "'"; }
};

struct RawBody {
  Body body;  ///< parent_joint is filled in by build_model
  int line = 0;
};

struct RawJoint {
  Joint joint;  ///< parent, child and coordinate are filled in by build_model
  std::string parent;
  std::string child;
  int line = 0;
};

struct RawCoordinate {
  std::string joint;
  int line = 0;
};

/// A model as read from a file, before topology is resolved.
struct RawModel {
  std::string name;
  std::string file;
  std::string body_word = "body";
  std::vector<RawBody> bodies;
  std::vector<RawJoint> joints;
  /// Declared q order; empty optional = the movable joints in document order.
  std::optional<std::vector<RawCoordinate>> coordinates;
  int coordinates_line = 0;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
};

/// Resolves names and topology, orders joints topologically (document order
/// wherever that is already topological), puts the root first and the other
/// bodies in the order of their joints, then runs validate_model.
/// Throws ModelError with file, line and element.
Model build_model(const RawModel& raw);

/// validate_model with source lines for the messages.
void validate_model(const Model& model, const SourceMap& source);

}  // namespace mbgen
