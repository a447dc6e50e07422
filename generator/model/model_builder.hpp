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

/// A joint of several degrees of freedom, written out by build_model as a chain of
/// one-coordinate joints between massless bodies (every function, Kane's form, the
/// planners and the constraint solvers then work unchanged):
/// - kFloating (URDF floating, YAML free): translations along the parent's x, y, z (after
///   the joint origin), then body-fixed rotations about x, y', z'' (R = Rx Ry Rz);
///   coordinates <joint>_tx, _ty, _tz, _rx, _ry, _rz; singular where ry = +-90 deg
///   (rx and rz then turn about one axis).
/// - kPlanar (URDF planar, YAML free2d): the axis (x, y or z of the parent, either
///   sign) is the plane's normal; translations along the other two parent axes in
///   x, y, z order, then the rotation about the axis: for a y axis <joint>_tx, _tz, _ry.
enum class MultiDof { kNone, kFloating, kPlanar };

/// A <mimic> element: the joint's position is multiplier * q_joint + offset.
struct RawMimic {
  std::string joint;
  double multiplier = 1.0;
  double offset = 0.0;
  int line = 0;
};

struct RawJoint {
  Joint joint;  ///< parent, child and coordinate are filled in by build_model
  MultiDof multi = MultiDof::kNone;  ///< when set, joint.type is kFixed until written out
  std::string parent;
  std::string child;
  int line = 0;
  std::optional<RawMimic> mimic;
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

/// Sets every joint-origin rpy angle within `tolerance` (rad) of a multiple of pi/2 to
/// that multiple; returns how many were changed (those already exact are not counted).
int snap_right_angles(RawModel& raw, double tolerance);

/// Resolves names and topology, orders joints topologically (document order
/// wherever that is already topological), puts the root first and the other
/// bodies in the order of their joints, then runs validate_model.
/// Throws ModelError with file, line and element.
Model build_model(const RawModel& raw, const ValidationOptions& options = {});

/// validate_model with source lines for the messages.
void validate_model(const Model& model, const SourceMap& source, const ValidationOptions& options = {});

}  // namespace mbgen
