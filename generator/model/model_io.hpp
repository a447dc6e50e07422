// Loading and validating model files (YAML and URDF) into an mbgen::Model.
#pragma once

#include <mbgen/model.hpp>

#include <optional>
#include <stdexcept>
#include <string>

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

struct LoadOptions {
  std::optional<Eigen::Vector3d> gravity;  ///< overrides the file's gravity (URDF default 0 0 -9.81)
  std::string subject;                     ///< YAML: subject to scale from ("" = the file's default)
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
/// inertia positive definite and triangle inequality, unit axes, finite values,
/// sizes). Throws ModelError naming the element. Used by both loaders.
void validate_model(const Model& model);

}  // namespace mbgen
