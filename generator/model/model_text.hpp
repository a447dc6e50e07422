// Reading model files as text, with the limits every loader applies, and the
// numbers they contain (support/number.hpp, with a magnitude limit).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace mbgen {

inline constexpr long long kMaxFileBytes = 16LL * 1024 * 1024;
inline constexpr double kMaxAbsValue = 1e9;

/// The whole file as text. Throws ModelError if it is not a regular readable
/// file, is empty, or is larger than kMaxFileBytes.
std::string read_model_text(const std::string& path);

/// Throws ModelError if text is larger than kMaxFileBytes or blank.
void check_model_text(const std::string& text, const std::string& path);

/// File name without directory and extension ("models/arm2.yaml" -> "arm2").
std::string file_stem(const std::string& path);

/// A real number of a model file: to_number (support/number.hpp) of the text
/// without its surrounding blanks and an explicit leading '+' (both allowed in
/// XML attributes and YAML scalars), finite and at most kMaxAbsValue in
/// magnitude; nullopt otherwise.
std::optional<double> parse_real(std::string_view text);

}  // namespace mbgen
