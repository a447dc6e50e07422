#include "atomic_file.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace mbgen {

namespace {

// Creates `path` (which must not exist: O_EXCL, and no symlink is followed)
// and writes the bytes; false on any failure, with errno set.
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
  const int saved = errno;
  const bool closed = ::close(fd) == 0;
  if (done != text.size()) errno = saved ? saved : EIO;
  return closed && done == text.size();
}

}  // namespace

void write_files_atomic(const std::vector<FileText>& files, const std::function<void()>& check) {
  namespace fs = std::filesystem;
  std::vector<fs::path> temporaries;
  const auto discard = [&] {
    std::error_code ignored;
    for (const fs::path& t : temporaries) fs::remove(t, ignored);
  };
  try {
    for (const FileText& f : files) {
      std::error_code ec;
      if (f.path.has_parent_path()) fs::create_directories(f.path.parent_path(), ec);
      fs::path tmp = f.path;
      tmp += fmt::format(".tmp{}", static_cast<long>(::getpid()));
      if (ec || !write_new_file(tmp, f.text)) {
        const std::string why = ec ? ec.message() : std::string(std::strerror(errno));
        fs::remove(tmp, ec);
        throw std::runtime_error(fmt::format("{}: cannot write: {}", tmp.string(), why));
      }
      temporaries.push_back(tmp);
      if (check) check();
    }
  } catch (...) {
    discard();
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    fs::rename(temporaries[i], files[i].path, ec);
    if (ec) {
      temporaries.erase(temporaries.begin(), temporaries.begin() + static_cast<std::ptrdiff_t>(i));
      discard();
      throw std::runtime_error(fmt::format("{}: cannot rename into place: {}", files[i].path.string(), ec.message()));
    }
  }
}

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  write_files_atomic({FileText{path, text}});
}

}  // namespace mbgen
