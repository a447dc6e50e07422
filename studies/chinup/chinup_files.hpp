// The files a chin-up run owns in its output folder: which they are, the list a run
// leaves (chinup_files.txt), and removing an earlier run's before a new one writes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mbgen::chinup {

/// The names of the files a run writes into OUT for `subject` (with the
/// sweep's when `sweep`), the list file chinup_files.txt included.
std::vector<std::string> owned_files(const std::string& subject, bool sweep);

/// Removes from `out` the files an earlier run wrote there: those named in
/// OUT/chinup_files.txt (plain chinup_* names only) and owned_files(subject,
/// true). Nothing else in `out` is touched.
void remove_previous_run(const std::filesystem::path& out, const std::string& subject);

/// OUT/chinup_files.txt: the names of owned_files(subject, sweep) that exist,
/// one a line, for remove_previous_run of the next run.
void write_file_list(const std::filesystem::path& out, const std::string& subject, bool sweep);

}  // namespace mbgen::chinup
