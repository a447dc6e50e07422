// C++ emission of straight-line programs: a deterministic printer (operands
// sorted by a canonical key, never by GiNaC's run-dependent order) over the
// common-subexpression analysis of everything one function needs
// (symbolic/cse.hpp), with that analysis's operation counts for the banner.
#pragma once

#include "cse.hpp"
#include "program.hpp"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace mbgen {

struct EmittedBody {
  std::string code;  ///< statements, indented by two spaces, one per line
  OpCount ops;
  bool uses(const std::string& input) const;  ///< whether "q", "qd", "qdd", "tau", "dq", "dqd", "pi", "t", "p" appear
  std::vector<std::string> inputs_used;
};

/// Model names are arbitrary text: as a C++ string literal, quotes, backslashes and
/// bytes outside printable ASCII become escapes (octal, which stops after three
/// digits), so no name can end the literal or the line.
std::string string_literal(const std::string& text);

/// Emits the statements computing `outputs` from the temporaries of `program`
/// they depend on. Temporaries are `const S tN`, numbered in emission order;
/// sin/cos temporaries keep their names (s3, c3). Inputs are the program's
/// free symbols: q[k], qd[k], qdd[k] and tau[k] printed as q(k), qd(k), qdd(k), tau(k) (any Eigen
/// vector expression has them), the time t by name and parameters p.* as S(p.*).
/// `cache`, if given, must have been used with this program only; the output is
/// the same with or without it.
EmittedBody emit_body(const Program& program, const std::vector<Output>& outputs, CseCache* cache = nullptr);

}  // namespace mbgen
