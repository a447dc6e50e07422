#include "model_io.hpp"

#include "model_builder.hpp"
#include "model_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace mbgen {

namespace {
std::string format_model_error(const std::string& file, int line, const std::string& element,
                               const std::string& message) {
  std::string where = file;
  if (line > 0) where += fmt::format(":{}", line);
  if (element.empty()) return fmt::format("{}: {}", where, message);
  return fmt::format("{}: {}: {}", where, element, message);
}
}  // namespace

ModelError::ModelError(std::string file, int line, std::string element, const std::string& message)
    : std::runtime_error(format_model_error(file, line, element, message)),
      file_(std::move(file)),
      line_(line),
      element_(std::move(element)),
      message_(message) {}


Model load_model(const std::string& path, const LoadOptions& options) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".yaml" || ext == ".yml") return load_yaml_model(path, options);
  if (ext == ".urdf") return load_urdf_model(path, options);
  throw ModelError(path, 0, "", "unknown model file extension (expected .yaml, .yml or .urdf)");
}

}  // namespace mbgen
