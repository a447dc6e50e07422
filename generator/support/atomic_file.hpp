// Writing files so that readers see either the old contents or the new ones,
// never a part: every file mbgen writes (headers, CSV, gnuplot scripts) goes
// through here.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mbgen {

struct FileText {
  std::filesystem::path path;
  std::string text;
};

/// \brief Writes every file to a new temporary beside it (created exclusively,
/// no symlink followed), then renames them all into place, creating folders as
/// needed. On any failure, or when `check` (called after each temporary) throws,
/// the temporaries are removed and the exception propagates: a failed write
/// leaves the previous files as they were (a failed rename midway leaves the
/// files renamed so far).
/// \throw std::runtime_error naming the path on an I/O failure
void write_files_atomic(const std::vector<FileText>& files, const std::function<void()>& check = {});

/// write_files_atomic of one file.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

}  // namespace mbgen
