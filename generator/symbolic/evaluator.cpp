#include "evaluator.hpp"

#include <cmath>
#include <stdexcept>

namespace mbgen {

using GiNaC::ex;
using GiNaC::is_a;

CompiledProgram::CompiledProgram(const Program& program, const std::vector<ex>& inputs, const std::vector<ex>& outputs)
    : n_inputs_(inputs.size()), registers_(inputs.size(), 0.0) {
  for (std::size_t i = 0; i < inputs.size(); ++i) symbol_register_[inputs[i]] = static_cast<int>(i);
  // the temporaries the outputs need, in program (= dependency) order
  const std::vector<bool> needed = program.needed_by(outputs);
  for (std::size_t i = 0; i < needed.size(); ++i)
    if (needed[i]) symbol_register_[program.temps()[i].symbol] = compile(program.temps()[i].definition);
  for (const ex& e : outputs) outputs_.push_back(compile(e));
}

int CompiledProgram::constant(double v) {
  registers_.push_back(v);
  return static_cast<int>(registers_.size()) - 1;
}

int CompiledProgram::emit(Op op, int a, int b, double exponent) {
  registers_.push_back(0.0);
  const int dst = static_cast<int>(registers_.size()) - 1;
  code_.push_back({op, dst, a, b, exponent});
  return dst;
}

int CompiledProgram::compile(const ex& e) {
  if (is_a<GiNaC::numeric>(e)) return constant(GiNaC::ex_to<GiNaC::numeric>(e).to_double());
  if (is_a<GiNaC::symbol>(e)) {
    auto found = symbol_register_.find(e);
    if (found == symbol_register_.end())
      throw std::invalid_argument("evaluator: no value for symbol " + GiNaC::ex_to<GiNaC::symbol>(e).get_name());
    return found->second;
  }
  const GiNaC::basic* node = &GiNaC::ex_to<GiNaC::basic>(e);
  auto hit = memo_.find(node);
  if (hit != memo_.end()) return hit->second;
  int r = -1;
  if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
    const Op op = is_a<GiNaC::add>(e) ? Op::kAdd : Op::kMul;
    for (const ex& t : e) {
      const int x = compile(t);
      r = r < 0 ? x : emit(op, r, x);
    }
  } else if (is_a<GiNaC::power>(e)) {
    if (!is_a<GiNaC::numeric>(e.op(1))) throw std::invalid_argument("evaluator: symbolic exponent");
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
    const int base = compile(e.op(0));
    if (n.is_equal(2)) r = emit(Op::kMul, base, base);
    else if (n.is_equal(GiNaC::numeric(1, 2))) r = emit(Op::kSqrt, base, base);
    else r = emit(Op::kPow, base, base, n.to_double());
  } else if (is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    const int a = compile(e.op(0));
    if (name == "sin") r = emit(Op::kSin, a, a);
    else if (name == "cos") r = emit(Op::kCos, a, a);
    else throw std::invalid_argument("evaluator: unsupported function " + name);
  } else {
    throw std::invalid_argument("evaluator: unsupported expression class");
  }
  memo_.emplace(node, r);
  memo_keep_.emplace_back(e, r);
  return r;
}

std::vector<double> CompiledProgram::run(const std::vector<double>& inputs) {
  if (inputs.size() != n_inputs_) throw std::invalid_argument("evaluator: wrong number of inputs");
  double* reg = registers_.data();
  for (std::size_t i = 0; i < n_inputs_; ++i) reg[i] = inputs[i];
  for (const Instr& in : code_) {
    const double a = reg[in.a], b = reg[in.b];
    switch (in.op) {
      case Op::kAdd: reg[in.dst] = a + b; break;
      case Op::kMul: reg[in.dst] = a * b; break;
      case Op::kSin: reg[in.dst] = std::sin(a); break;
      case Op::kCos: reg[in.dst] = std::cos(a); break;
      case Op::kSqrt: reg[in.dst] = std::sqrt(a); break;
      case Op::kPow: reg[in.dst] = std::pow(a, in.exponent); break;
    }
  }
  std::vector<double> out;
  out.reserve(outputs_.size());
  for (int r : outputs_) out.push_back(reg[r]);
  return out;
}

std::vector<double> evaluate(const Program& program, const std::vector<ex>& outputs, const ValueMap& values) {
  std::vector<ex> inputs;
  std::vector<double> x;
  inputs.reserve(values.size());
  x.reserve(values.size());
  for (const auto& [symbol, value] : values) {
    inputs.push_back(symbol);
    x.push_back(value);
  }
  return CompiledProgram(program, inputs, outputs).run(x);
}

double evaluate(const ex& e, const ValueMap& values) { return evaluate(Program{}, {e}, values).front(); }

}  // namespace mbgen
