// Loading and validating model files (YAML and URDF) into an mbgen::Model.
#pragma once

#include <mbgen/model.hpp>

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mbgen {

/// A problem with a model file. what() reads "FILE:LINE: ELEMENT: MESSAGE"
/// (":LINE" omitted when the line is unknown, "ELEMENT: " when there is none).
class ModelError : public std::runtime_error {
 public:
  ModelError(std::string file, int line, std::string element, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  ///< 1-based, 0 when unknown
  const std::string& element() const { return element_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string element_;
  std::string message_;
};

/// What validation does with an inertia tensor that no rigid body can have (not
/// symmetric, not positive definite, breaking the triangle inequality, or zero with a
/// positive mass on a body with its own joint) on a body that moves.
enum class InertiaPolicy {
  kStrict,   ///< an error that lists every such body
  kLenient,  ///< accepted with one warning per body, if M(q) stays positive definite
};

struct ValidationOptions {
  InertiaPolicy inertia = InertiaPolicy::kStrict;
  /// receives each warning line (file:line: element: message); ignored when empty
  std::function<void(const std::string&)> warning;
};

struct LoadOptions {
  std::optional<Eigen::Vector3d> gravity;  ///< overrides the file's gravity (URDF default 0 0 -9.81)
  std::string subject;                     ///< YAML: subject to scale from ("" = the file's default)
  ValidationOptions validation;
  /// When positive: every joint-origin rpy angle within this many radians of a multiple
  /// of 90 deg is set to that multiple (vendor files write 1.5708 or 1.570796 for pi/2,
  /// which are not quite right angles and cost the rotations their zeros)
  double snap_angles = 0.0;
  /// receives one line saying how many angles were snapped; ignored when empty
  std::function<void(const std::string&)> note;
};

/// Reads, builds and validates a model; dispatches on the extension
/// (.yaml/.yml or .urdf). Throws ModelError on any problem.
Model load_model(const std::string& path, const LoadOptions& options = {});

Model load_yaml_model(const std::string& path, const LoadOptions& options = {});
Model load_urdf_model(const std::string& path, const LoadOptions& options = {});

/// The loaders on a model already in memory; `path` names it in messages and
/// gives the model name (its stem). The same size limit applies as for files.
Model load_yaml_model_text(const std::string& text, const std::string& path, const LoadOptions& options = {});
Model load_urdf_model_text(const std::string& text, const std::string& path, const LoadOptions& options = {});

/// Checks the invariants documented on mbgen::Model plus the physics (masses,
/// inertia positive definite and triangle inequality on bodies that move, unit axes,
/// finite values, sizes). Throws ModelError naming the element. Used by both loaders.
void validate_model(const Model& model, const ValidationOptions& options = {});

/// Per body, whether it moves: a movable joint lies between it and the root (the
/// root, and bodies welded to it through fixed joints, do not move, and their inertia
/// enters no equation of a fixed-base model).
std::vector<bool> moving_body_mask(const Model& model);

}  // namespace mbgen
