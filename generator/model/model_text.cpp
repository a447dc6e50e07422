#include "model_text.hpp"

#include "model_io.hpp"
#include "number.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace mbgen {

std::string read_model_text(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw ModelError(path, 0, "", "no such file");
  if (!std::filesystem::is_regular_file(st)) throw ModelError(path, 0, "", "not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw ModelError(path, 0, "", "cannot read the file size: " + ec.message());
  if (size > static_cast<std::uintmax_t>(kMaxFileBytes))
    throw ModelError(path, 0, "", fmt::format("file is {} bytes, more than the limit of 16 MiB", size));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path, 0, "", "cannot open the file for reading");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) throw ModelError(path, 0, "", "read error");
  check_model_text(text, path);
  return text;
}

void check_model_text(const std::string& text, const std::string& path) {
  if (text.size() > static_cast<std::size_t>(kMaxFileBytes))
    throw ModelError(path, 0, "", fmt::format("file is {} bytes, more than the limit of 16 MiB", text.size()));
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw ModelError(path, 0, "", "file is empty");
}

std::optional<double> parse_real(std::string_view text) {
  constexpr std::string_view kSpace = " \t\r\n";
  const std::size_t first = text.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return std::nullopt;
  std::string_view word = text.substr(first, text.find_last_not_of(kSpace) + 1 - first);
  // XML Schema's and YAML's floats may carry an explicit '+'
  if (word.size() > 1 && word[0] == '+' && word[1] != '-' && word[1] != '+') word.remove_prefix(1);
  const std::optional<double> v = to_number(word);
  if (!v || std::abs(*v) > kMaxAbsValue) return std::nullopt;
  return v;
}

std::string file_stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace mbgen
