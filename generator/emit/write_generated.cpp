// Output side of `mbgen generate`: the banner hash and the all-or-nothing
// writing of the emitted headers under --out.
#include "generate.hpp"

#include "atomic_file.hpp"

#include <fmt/format.h>
#include <openssl/evp.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace mbgen {

std::string sha256_hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 failed");
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

void write_generated(const std::filesystem::path& out_dir, const std::vector<GeneratedFile>& files,
                     const std::function<bool()>& interrupted) {
  namespace fs = std::filesystem;
  fs::path root = fs::weakly_canonical(out_dir);
  if (root.filename().empty()) root = root.parent_path();  // "out/" has an empty last element
  for (const GeneratedFile& f : files) {
    const fs::path target = fs::weakly_canonical(root / f.relative_path);
    const auto [end, unused] = std::mismatch(root.begin(), root.end(), target.begin());
    if (end != root.end() || f.relative_path.is_absolute() || f.relative_path.empty())
      throw std::invalid_argument("refusing to write outside --out: " + f.relative_path.string());
  }
  // every file to a temporary first, so that an interruption or a failed
  // write leaves the previous headers untouched
  std::vector<FileText> texts;
  texts.reserve(files.size());
  for (const GeneratedFile& f : files) texts.push_back({root / f.relative_path, f.content});
  write_files_atomic(texts, [&interrupted] {
    if (interrupted && interrupted()) throw Interrupted("interrupted");
  });
}

}  // namespace mbgen
