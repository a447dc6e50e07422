// Where the tests find the project's files, and reading one whole.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mbgen::test {

inline const std::filesystem::path kSourceDir{MBGEN_SOURCE_DIR};
inline const std::filesystem::path kModelsDir = kSourceDir / "models";           ///< the shipped models
inline const std::filesystem::path kTestModelsDir = kSourceDir / "tests" / "models";  ///< test fixtures
inline const std::filesystem::path kWinterDir = kSourceDir / "data" / "winter";  ///< Winter's walking data

/// models/NAME as a string, for load_model and command lines.
inline std::string model_path(const std::string& name) { return (kModelsDir / name).string(); }

/// The whole file as bytes ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace mbgen::test
