// The one number parser of mbgen: model files, data files and command-line
// values all spell numbers the same way.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mbgen {

/// A value that is not a number where one is required; the message names the field.
class NumberError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// \brief The finite number that `text` spells out completely.
/// Accepts what std::from_chars reads in general format (an optional '-', digits,
/// a '.', an exponent), surrounded by nothing: no spaces, no leading '+', no hex,
/// no "inf" or "nan". nullopt for anything else, for an overflow and for a
/// non-finite value.
std::optional<double> to_number(std::string_view text);

/// \brief to_number, or NumberError "FIELD: 'TEXT' is not a finite number".
/// \param field: what the value is, e.g. "--t2" or "data.csv:4: column 'x'"
double parse_number(std::string_view text, std::string_view field);

}  // namespace mbgen
