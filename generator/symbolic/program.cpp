#include "program.hpp"

#include <cmath>
#include <stdexcept>

namespace mbgen {

using GiNaC::ex;
using GiNaC::is_a;

bool is_trivial(const ex& e) {
  if (is_a<GiNaC::numeric>(e) || is_a<GiNaC::symbol>(e)) return true;
  if (is_a<GiNaC::mul>(e) && e.nops() == 2) {
    const bool num0 = is_a<GiNaC::numeric>(e.op(0)), num1 = is_a<GiNaC::numeric>(e.op(1));
    const bool sym0 = is_a<GiNaC::symbol>(e.op(0)), sym1 = is_a<GiNaC::symbol>(e.op(1));
    return (num0 && sym1) || (num1 && sym0);
  }
  return false;
}

// A sum inside a product is bound first: GiNaC normalises such a sum by its
// integer content, which for exact binary rationals gives huge coefficients
// (and run-dependent ones). So no product ever holds a sum.
ex Program::separate_sums(const ex& e) {
  if (is_a<GiNaC::add>(e)) {
    GiNaC::exvector terms;
    for (const ex& t : e) terms.push_back(separate_sums(t));
    return GiNaC::add(terms);
  }
  if (is_a<GiNaC::mul>(e) || is_a<GiNaC::power>(e)) {
    bool changed = false;
    GiNaC::exvector factors;
    for (const ex& f : e) {
      factors.push_back(is_a<GiNaC::add>(f) ? let(f) : separate_sums(f));
      changed = changed || !factors.back().is_equal(f);
    }
    if (!changed) return e;
    if (is_a<GiNaC::power>(e)) return GiNaC::pow(factors[0], factors[1]);
    return GiNaC::mul(factors);
  }
  return e;
}

ex Program::let(const ex& input) {
  if (is_trivial(input)) return input;
  const ex e = separate_sums(input);
  if (is_trivial(e)) return e;
  // pull out a numeric factor: c * rest -> c * let(rest)
  if (is_a<GiNaC::mul>(e)) {
    const ex coeff = e.op(e.nops() - 1);  // GiNaC keeps the overall coefficient last
    if (is_a<GiNaC::numeric>(coeff) && !coeff.is_equal(1)) return coeff * let(e / coeff);
  }
  auto found = by_definition_.find(e);
  if (found != by_definition_.end()) return temps_[static_cast<std::size_t>(found->second)].symbol;
  // a sum whose negation is bound already (-s1 c2 - c1 s2 beside s1 c2 + c1 s2, as
  // in composed rotations) shares that temporary
  if (is_a<GiNaC::add>(e)) {
    auto negated = by_definition_.find(-e);
    if (negated != by_definition_.end()) return -temps_[static_cast<std::size_t>(negated->second)].symbol;
  }
  check_budget();
  GiNaC::realsymbol s;
  const int index = static_cast<int>(temps_.size());
  temps_.push_back({s, e, ""});
  by_definition_.emplace(e, index);
  by_symbol_.emplace(s, index);
  return s;
}

sym::Vec3 Program::let(const sym::Vec3& v) { return {let(v[0]), let(v[1]), let(v[2])}; }

sym::Mat3 Program::let(const sym::Mat3& m) { return {let(m[0]), let(m[1]), let(m[2])}; }

ex Program::let_named(const std::string& name, const ex& definition) {
  auto found = by_definition_.find(definition);
  if (found != by_definition_.end()) return temps_[static_cast<std::size_t>(found->second)].symbol;
  check_budget();
  GiNaC::realsymbol s(name);
  const int index = static_cast<int>(temps_.size());
  temps_.push_back({s, definition, name});
  by_definition_.emplace(definition, index);
  by_symbol_.emplace(s, index);
  return s;
}

void Program::check_budget() const {
  if (temps_.size() >= max_temporaries_)
    throw ExpressionLimitError("the derivation needs more than " + std::to_string(max_temporaries_) + " temporaries");
  // polled every 64 temporaries: cheap, and well under a millisecond apart
  if (interrupted_ && temps_.size() % 64 == 0 && interrupted_()) throw Interrupted("interrupted");
}

int Program::index_of(const ex& s) const {
  auto found = by_symbol_.find(s);
  return found == by_symbol_.end() ? -1 : found->second;
}

namespace {

void mark(const Program& program, const ex& e, std::vector<bool>& needed) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const int i = program.index_of(e);
    if (i >= 0) needed[static_cast<std::size_t>(i)] = true;
    return;
  }
  for (const ex& op : e) mark(program, op, needed);
}

}  // namespace

std::vector<bool> Program::needed_by(const std::vector<ex>& outputs) const {
  std::vector<bool> needed(temps_.size(), false);
  for (const ex& e : outputs) mark(*this, e, needed);
  for (std::size_t i = needed.size(); i-- > 0;)
    if (needed[i]) mark(*this, temps_[i].definition, needed);
  return needed;
}

namespace {

// whether e reads a symbol of `replaced`
bool reads_any(const ex& e, const GiNaC::exmap& replaced) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (is_a<GiNaC::symbol>(*it) && replaced.count(*it)) return true;
  return false;
}

}  // namespace

std::vector<ex> substitute(Program& program, const std::vector<ex>& outputs, const GiNaC::exmap& replacements) {
  for (const auto& [key, value] : replacements)
    if (!is_a<GiNaC::symbol>(key) || program.index_of(key) >= 0)
      throw std::invalid_argument("substitute: a replaced input is not an input symbol");
  GiNaC::exmap replaced = replacements;  // grows by every temporary bound again
  const std::vector<bool> needed = program.needed_by(outputs);
  for (std::size_t i = 0; i < needed.size(); ++i) {
    if (!needed[i]) continue;
    // copies: let() appends to temps() and may move it
    const ex definition = program.temps()[i].definition;
    if (!reads_any(definition, replaced)) continue;
    const ex symbol = program.temps()[i].symbol;
    replaced[symbol] = program.let(definition.subs(replaced, GiNaC::subs_options::no_pattern));
  }
  std::vector<ex> result;
  result.reserve(outputs.size());
  for (const ex& y : outputs) result.push_back(y.subs(replaced, GiNaC::subs_options::no_pattern));
  return result;
}

}  // namespace mbgen
