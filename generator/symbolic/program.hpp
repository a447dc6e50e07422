// A straight-line program under construction: the symbolic derivations bind
// every non-trivial intermediate quantity (a rotation entry, a velocity
// component, a composite inertia) to a temporary symbol, so expressions stay
// small and shared instead of growing by substitution. Identical definitions
// are bound to the same temporary (hash-consing), which is the first level of
// common-subexpression elimination; the emitter does the second (emit_cpp).
#pragma once

#include "sym_vec.hpp"

#include <ginac/ginac.h>

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace mbgen {

/// Thrown by Program when a derivation needs more temporaries than allowed.
class ExpressionLimitError : public std::length_error {
 public:
  using std::length_error::length_error;
};

/// Thrown by Program when its `interrupted` check returns true.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Default cap on Program temporaries: the 14-body chin-up model needs a few
/// thousand, so this only stops derivations that would exhaust memory.
inline constexpr std::size_t kDefaultMaxTemporaries = 200000;

class Program {
 public:
  struct Temp {
    GiNaC::realsymbol symbol;
    GiNaC::ex definition;
    std::string fixed_name;  ///< emitted under this name (e.g. "s3"), else renumbered
  };

  /// Returns e itself when it is trivial (a number, a symbol, or a number times
  /// a symbol), otherwise a temporary bound to e. A numeric factor is pulled
  /// out first, so -(a*b) and a*b share one temporary; a sum whose negation is
  /// bound already shares that temporary too.
  GiNaC::ex let(const GiNaC::ex& e);
  sym::Vec3 let(const sym::Vec3& v);
  sym::Mat3 let(const sym::Mat3& m);

  /// A temporary with a fixed emitted name, e.g. sin(q3) as "s3".
  GiNaC::ex let_named(const std::string& name, const GiNaC::ex& definition);

  const std::vector<Temp>& temps() const { return temps_; }

  /// Caps the number of temporaries (ExpressionLimitError beyond it) and sets
  /// a check polled while deriving (Interrupted when it returns true).
  void set_max_temporaries(std::size_t n) { max_temporaries_ = n; }
  void set_interrupt_check(std::function<bool()> check) { interrupted_ = std::move(check); }

  /// Index of a temporary in temps(), or -1 when s is not one.
  int index_of(const GiNaC::ex& s) const;

  /// needed_by(outputs)[i]: whether temps()[i] is used, directly or through
  /// other temporaries, by any of `outputs`.
  std::vector<bool> needed_by(const std::vector<GiNaC::ex>& outputs) const;

 private:
  GiNaC::ex separate_sums(const GiNaC::ex& e);
  void check_budget() const;

  std::size_t max_temporaries_ = kDefaultMaxTemporaries;
  std::function<bool()> interrupted_;
  std::vector<Temp> temps_;
  GiNaC::exhashmap<int> by_definition_;
  GiNaC::exhashmap<int> by_symbol_;
};

/// \brief `outputs` with input symbols replaced by expressions, e.g. qdd by the
/// temporaries of a forward-dynamics solve. Every temporary of `program` that the
/// outputs need and that reads a replaced symbol, directly or through other
/// temporaries, is bound again with the replacement (in program order, so the new
/// temporaries share subexpressions as the old ones did); the others are kept.
/// \param program: the program `outputs` are expressed over; receives the new temporaries
/// \param outputs: expressions over inputs and temporaries of `program`
/// \param replacements: input symbol -> expression over inputs and existing temporaries
/// \return the outputs after replacement, in order
/// \throw std::invalid_argument if a key of `replacements` is a temporary or not a symbol
std::vector<GiNaC::ex> substitute(Program& program, const std::vector<GiNaC::ex>& outputs,
                                  const GiNaC::exmap& replacements);

/// True for a number, a symbol, or a number times a symbol.
bool is_trivial(const GiNaC::ex& e);

}  // namespace mbgen
