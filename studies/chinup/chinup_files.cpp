#include "chinup_files.hpp"

#include "atomic_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace mbgen::chinup {

namespace fs = std::filesystem;

namespace {

const char* const kFileList = "chinup_files.txt";

// a name an earlier run may have written: plain, in OUT, with the study's prefix
bool is_study_name(const std::string& name) {
  return name.rfind("chinup_", 0) == 0 && name.find('/') == std::string::npos && name != "." && name != "..";
}

}  // namespace

std::vector<std::string> owned_files(const std::string& subject, bool sweep) {
  std::vector<std::string> names{fmt::format("chinup_{}.csv", subject), fmt::format("chinup_{}_joints.csv", subject),
                                 fmt::format("chinup_{}_stick.dat", subject), "chinup_summary.csv", kFileList};
  names.push_back(fmt::format("chinup_{}_compare.csv", subject));
  for (const char* fig : {"angles", "bar_force", "moments", "powers", "stick", "compare_moments", "compare_powers"})
    for (const char* ext : {"png", "gp"}) names.push_back(fmt::format("chinup_{}_{}.{}", subject, fig, ext));
  if (sweep)
    for (const char* f : {"chinup_sweep.csv", "chinup_sweep.png", "chinup_sweep.gp"}) names.push_back(f);
  return names;
}

void remove_previous_run(const fs::path& out, const std::string& subject) {
  std::vector<std::string> names = owned_files(subject, true);
  std::ifstream list(out / kFileList);
  for (std::string line; std::getline(list, line);)
    if (is_study_name(line)) names.push_back(line);
  list.close();
  for (const std::string& n : names) {
    std::error_code ec;
    const fs::path p = out / n;
    if (fs::is_directory(fs::symlink_status(p, ec))) continue;
    fs::remove(p, ec);
    if (ec) throw std::runtime_error(fmt::format("cannot remove {}: {}", p.string(), ec.message()));
  }
}

void write_file_list(const fs::path& out, const std::string& subject, bool sweep) {
  std::string text;
  for (const std::string& n : owned_files(subject, sweep))
    if (n == kFileList || fs::exists(out / n)) text += n + "\n";
  write_file_atomic(out / kFileList, text);
}

}  // namespace mbgen::chinup
