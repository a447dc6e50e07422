#include "templates.hpp"

#include "resources.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <unistd.h>

namespace mbgen {

std::string fill_template(const std::string& text, const std::map<std::string, std::string>& values,
                          const std::string& where) {
  std::string out;
  std::set<std::string> used;
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = text.find('@', pos);
    if (open == std::string::npos) break;
    const std::size_t close = text.find('@', open + 1);
    if (close == std::string::npos) throw TemplateError(where + ": unterminated placeholder");
    const std::string name = text.substr(open + 1, close - open - 1);
    const bool valid = !name.empty() && name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ_0123456789") == std::string::npos;
    if (!valid) throw TemplateError(fmt::format("{}: malformed placeholder '@{}@'", where, name));
    auto value = values.find(name);
    if (value == values.end()) throw TemplateError(fmt::format("{}: placeholder @{}@ has no value", where, name));
    out.append(text, pos, open - pos);
    out += value->second;
    used.insert(name);
    pos = close + 1;
  }
  out.append(text, pos, std::string::npos);
  for (const auto& [name, v] : values)
    if (!used.count(name)) throw TemplateError(fmt::format("{}: no placeholder @{}@ for the value given", where, name));
  return out;
}

std::filesystem::path default_template_dir() {
  if (const char* env = std::getenv("MBGEN_TEMPLATE_DIR"); env && *env) return env;
  return data_dir() / "templates";
}

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read {}", path.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace mbgen
