#include "resources.hpp"

#include <cstdlib>
#include <string>
#include <system_error>
#include <vector>

namespace mbgen {

namespace {

bool holds_templates(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_directory(dir / "templates", ec);
}

}  // namespace

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("MBGEN_DATA_DIR"); env && *env) {
    if (!holds_templates(env)) throw ResourceError(std::string("MBGEN_DATA_DIR=") + env + ": no templates/ folder there");
    return env;
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw ResourceError("cannot locate the mbgen executable (/proc/self/exe): " + ec.message() +
                              "; set MBGEN_DATA_DIR to the folder holding templates/, models/ and data/");
  const std::filesystem::path bin = exe.parent_path();
  const std::vector<std::filesystem::path> tried = {bin.parent_path() / "share" / "mbgen", bin / "share" / "mbgen"};
  for (const auto& dir : tried)
    if (holds_templates(dir)) return dir;
  std::string list;
  for (const auto& dir : tried) list += (list.empty() ? "" : ", ") + dir.string();
  throw ResourceError("mbgen's data folder not found (looked in " + list +
                      "); set MBGEN_DATA_DIR to the folder holding templates/, models/ and data/");
}

}  // namespace mbgen
