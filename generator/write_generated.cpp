// Output side of `mbgen generate`: the banner hash and the all-or-nothing
// writing of the emitted headers under --out.
#include "generate.hpp"

#include <fmt/format.h>
#include <openssl/evp.h>

#include <fcntl.h>
#include <unistd.h>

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

namespace {

// Creates `path` (which must not exist: O_EXCL, and no symlink is followed)
// and writes the bytes; false on any failure.
bool write_new_file(const std::filesystem::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  std::size_t done = 0;
  while (done < text.size()) {
    const ::ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  return ::close(fd) == 0 && done == text.size();
}

}  // namespace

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
  std::vector<fs::path> temporaries;
  const auto discard = [&] {
    std::error_code ignored;
    for (const fs::path& t : temporaries) fs::remove(t, ignored);
  };
  for (const GeneratedFile& f : files) {
    const fs::path target = root / f.relative_path;
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    fs::path tmp = target;
    tmp += fmt::format(".tmp{}", static_cast<long>(::getpid()));
    if (ec || !write_new_file(tmp, f.content)) {
      const std::string why = ec ? ec.message() : std::string(std::strerror(errno));
      fs::remove(tmp, ec);
      discard();
      throw std::runtime_error(fmt::format("{}: cannot write: {}", tmp.string(), why));
    }
    temporaries.push_back(tmp);
    if (interrupted && interrupted()) {
      discard();
      throw Interrupted("interrupted");
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    fs::rename(temporaries[i], root / files[i].relative_path, ec);
    if (ec) {
      temporaries.erase(temporaries.begin(), temporaries.begin() + static_cast<std::ptrdiff_t>(i));
      discard();
      throw std::runtime_error(
          fmt::format("{}: cannot rename into place: {}", (root / files[i].relative_path).string(), ec.message()));
    }
  }
}

}  // namespace mbgen
