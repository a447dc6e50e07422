#include "number.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace mbgen {

std::optional<double> to_number(std::string_view text) {
  if (text.empty()) return std::nullopt;
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || stop != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

double parse_number(std::string_view text, std::string_view field) {
  const std::optional<double> v = to_number(text);
  if (!v) throw NumberError(fmt::format("{}: '{}' is not a finite number", field, text));
  return *v;
}

}  // namespace mbgen
