// Common subexpressions of a straight-line program, as the emitted code will
// share them: which temporaries a set of outputs needs, a canonical key of every
// expression node (a print with operands sorted and temporaries named by program
// index, so it never depends on GiNaC's run-dependent term order), how often each
// composite node occurs, and the floating-point operations that remain once every
// node occurring more than once is computed once. The C++ printer (emit/emit_cpp)
// prints from this analysis; derivations use count_ops to choose between forms.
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
  std::string lvalue;  ///< e.g. "M(0, 1)" or "tau(3)"
  GiNaC::ex value;
};

/// The canonical keys of a program's expression nodes, computed once and shared
/// by every analysis of the same program (a key depends only on the node and on
/// the numbering of the program's temporaries, which appending keeps). Use one
/// cache per Program; it keeps the nodes it has seen alive.
class CseCache {
 public:
  CseCache();
  ~CseCache();
  CseCache(const CseCache&) = delete;
  CseCache& operator=(const CseCache&) = delete;
  struct Nodes;
  std::unique_ptr<Nodes> nodes;
};

enum class NodeKind { kNumeric, kSymbol, kAdd, kMul, kPower, kFunction };

/// What the analysis knows of one node: its kind and canonical key, the key's
/// interned id (equal keys, equal ids) and the ex, kept alive so that operands
/// GiNaC builds on the fly are not freed and their addresses reused.
struct NodeInfo {
  GiNaC::ex keep;
  NodeKind kind;
  std::string key;
  int id;
};

/// The common-subexpression structure of one function: the outputs and the
/// temporaries of `program` they depend on.
class Cse {
 public:
  /// `cache`, if given, must have been used with this program only; results are
  /// the same with or without it.
  Cse(const Program& program, const std::vector<Output>& outputs, CseCache* cache = nullptr);
  ~Cse();
  Cse(const Cse&) = delete;
  Cse& operator=(const Cse&) = delete;

  const Program& program() const { return program_; }
  /// needed()[i]: whether program().temps()[i] is used by the outputs.
  const std::vector<bool>& needed() const { return needed_; }
  const NodeInfo& info(const GiNaC::ex& e);
  const std::string& key(const GiNaC::ex& e) { return info(e).key; }
  /// Whether a composite node occurs more than once, so that it is computed once.
  bool shared(const NodeInfo& n);
  /// Operands of a sum or product in canonical-key order.
  std::vector<GiNaC::ex> sorted_operands(const GiNaC::ex& e);
  /// Operations of the function: every needed temporary and output once, every
  /// shared node once. Exactly what the printer's code performs.
  OpCount ops();

 private:
  void count(const GiNaC::ex& e);
  int& occurrences(int id);
  OpCount tally(const GiNaC::ex& e, std::vector<bool>& done);

  const Program& program_;
  std::vector<Output> outputs_;
  std::unique_ptr<CseCache> own_cache_;
  CseCache::Nodes& nodes_;
  std::vector<bool> needed_;
  std::vector<int> occurrences_;  // by interned key id, this function only
};

/// Operations of the code that computes `outputs` (Cse::ops), without printing it.
OpCount count_ops(const Program& program, const std::vector<Output>& outputs, CseCache* cache = nullptr);

/// Additions, multiplications and divisions of the code that computes the non-zero
/// `entries` together: how derivations compare two forms of the same quantity.
long count_flops(const Program& program, const std::vector<GiNaC::ex>& entries);

/// Sign of a term of a sum as printed: a negative number, or a product whose
/// numeric factor is negative (printed as a subtraction).
bool negative_term(const GiNaC::ex& t);

/// A double as a C++ literal that reads back to the same value and always has
/// a '.' or an exponent ("2.0", "0.1", "1e-05").
std::string format_double(double v);

/// Positive integer powers print as products up to this exponent: the
/// kinematics needs squares, a constraints file's time polynomial up to t^9.
inline constexpr long kMaxProductPower = 9;

}  // namespace mbgen
