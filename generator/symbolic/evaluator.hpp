// A compact numeric evaluator for a Program: the temporaries that some outputs
// need are compiled once into a flat list of register instructions, which then
// run per sample without touching GiNaC. For tools that evaluate a model known
// only at run time (mbgen kinematics); compiled generated headers stay the fast path.
#pragma once

#include "program.hpp"

#include <ginac/ginac.h>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace mbgen {

class CompiledProgram {
 public:
  /// \brief Compiles `outputs` over the temporaries of `program`.
  /// \param inputs: the free symbols, in the order run() takes their values
  /// \param outputs: expressions over inputs and temporaries of `program`
  /// \throw std::invalid_argument for a symbol that is neither an input nor a
  ///        temporary, or an expression the evaluator does not know (+, *, ^ by a number, sin, cos)
  CompiledProgram(const Program& program, const std::vector<GiNaC::ex>& inputs, const std::vector<GiNaC::ex>& outputs);

  /// \brief Evaluates every output.
  /// \param inputs: one value per input symbol, in constructor order
  /// \return one value per output
  std::vector<double> run(const std::vector<double>& inputs);

  std::size_t instructions() const { return code_.size(); }

 private:
  enum class Op : std::uint8_t { kAdd, kMul, kSin, kCos, kSqrt, kPow };
  struct Instr {
    Op op;
    std::int32_t dst, a, b;
    double exponent;
  };

  int compile(const GiNaC::ex& e);
  int emit(Op op, int a, int b, double exponent = 0.0);
  int constant(double v);

  std::size_t n_inputs_ = 0;
  std::vector<Instr> code_;
  std::vector<double> registers_;  // inputs, then constants and results
  std::vector<int> outputs_;
  GiNaC::exhashmap<int> symbol_register_;
  std::vector<std::pair<GiNaC::ex, int>> memo_keep_;  // keeps memoised nodes alive
  std::unordered_map<const GiNaC::basic*, int> memo_;
};

using ValueMap = std::unordered_map<GiNaC::ex, double, std::hash<GiNaC::ex>, std::equal_to<GiNaC::ex>>;

/// \brief Values of `outputs`, expressions over the temporaries of `program`, for the
/// input values `values` (q, qd, ... symbol by symbol). For tests and checks: one
/// CompiledProgram per call.
/// \throw std::invalid_argument naming a symbol that has no value
std::vector<double> evaluate(const Program& program, const std::vector<GiNaC::ex>& outputs, const ValueMap& values);

/// \brief Value of an expression with every symbol looked up in `values` (knows +, *,
/// ^, sin, cos, sqrt and numbers; anything else is an error).
double evaluate(const GiNaC::ex& e, const ValueMap& values);

}  // namespace mbgen
