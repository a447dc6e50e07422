// C++ emission of straight-line programs: a deterministic printer (operands
// sorted by a canonical key, never by GiNaC's run-dependent order), a second
// common-subexpression pass over everything one function needs, and operation
// counts for the banner.
#pragma once

#include "program.hpp"

#include <ginac/ginac.h>

#include <memory>
#include <string>
#include <vector>

namespace mbgen {

struct OpCount {
  long adds = 0;  ///< additions and subtractions
  long muls = 0;
  long divs = 0;
  long trig = 0;  ///< sin and cos calls
  long sqrts = 0;
  long total() const { return adds + muls + divs + trig + sqrts; }
  OpCount& operator+=(const OpCount& o);
};

/// One output of a function: the C++ lvalue to assign and its expression.
struct Output {
  std::string lvalue;  ///< e.g. "M(0, 1)" or "tau[3]"
  GiNaC::ex value;
};

struct EmittedBody {
  std::string code;  ///< statements, indented by two spaces, one per line
  OpCount ops;
  bool uses(const std::string& input) const;  ///< whether "q", "qd", "qdd", "tau", "t", "p" appear
  std::vector<std::string> inputs_used;
};

/// The canonical keys of a program's expression nodes, computed once and shared
/// by every emit_body call on the same program (a key depends only on the node
/// and on the numbering of the program's temporaries, which appending keeps).
/// Use one cache per Program; it keeps the nodes it has seen alive.
class EmitCache {
 public:
  EmitCache();
  ~EmitCache();
  EmitCache(const EmitCache&) = delete;
  EmitCache& operator=(const EmitCache&) = delete;
  struct Nodes;
  std::unique_ptr<Nodes> nodes;
};

/// Emits the statements computing `outputs` from the temporaries of `program`
/// they depend on. Temporaries are `const S tN`, numbered in emission order;
/// sin/cos temporaries keep their names (s3, c3). Inputs are the program's
/// free symbols: q[k], qd[k], qdd[k] and tau[k] printed as q(k), qd(k), qdd(k), tau(k) (any Eigen
/// vector expression has them), the time t by name and parameters p.* as S(p.*).
/// `cache`, if given, must have been used with this program only; the output is
/// the same with or without it.
EmittedBody emit_body(const Program& program, const std::vector<Output>& outputs, EmitCache* cache = nullptr);

/// A double as a C++ literal that reads back to the same value and always has
/// a '.' or an exponent ("2.0", "0.1", "1e-05").
std::string format_double(double v);

}  // namespace mbgen
