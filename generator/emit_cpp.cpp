#include "emit_cpp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace mbgen {

using GiNaC::ex;
using GiNaC::is_a;

OpCount& OpCount::operator+=(const OpCount& o) {
  adds += o.adds;
  muls += o.muls;
  divs += o.divs;
  trig += o.trig;
  sqrts += o.sqrts;
  return *this;
}

bool EmittedBody::uses(const std::string& input) const {
  return std::find(inputs_used.begin(), inputs_used.end(), input) != inputs_used.end();
}

std::string format_double(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("emit: non-finite constant");
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

namespace {

enum class Prec { kAdd = 0, kMul = 1, kAtom = 2 };

struct Printed {
  std::string text;
  Prec prec;
};

// Nodes are identified by address; the ex is kept alive so operands that
// GiNaC builds on the fly are not freed and their addresses reused.
template <class T>
using NodeMap = std::unordered_map<const GiNaC::basic*, std::pair<ex, T>>;

const GiNaC::basic* node(const ex& e) { return &GiNaC::ex_to<GiNaC::basic>(e); }

class Emitter {
 public:
  explicit Emitter(const Program& program) : program_(program) {}

  EmittedBody run(const std::vector<Output>& outputs) {
    // which temporaries the outputs need, in program (= dependency) order
    std::vector<bool> needed(program_.temps().size(), false);
    for (const Output& o : outputs) mark(o.value, needed);
    for (std::size_t i = needed.size(); i-- > 0;)
      if (needed[i]) mark(program_.temps()[i].definition, needed);

    // canonical keys, and how often each composite node occurs
    for (std::size_t i = 0; i < needed.size(); ++i)
      if (needed[i]) count(program_.temps()[i].definition);
    for (const Output& o : outputs) count(o.value);

    for (std::size_t i = 0; i < needed.size(); ++i) {
      if (!needed[i]) continue;
      const Program::Temp& t = program_.temps()[i];
      const std::string text = print(t.definition).text;
      const std::string name = t.fixed_name.empty() ? fmt::format("t{}", next_temp_++) : t.fixed_name;
      temp_names_.emplace(t.symbol, name);
      body_.code += fmt::format("  const S {} = {};\n", name, text);
    }
    for (const Output& o : outputs) body_.code += fmt::format("  {} = {};\n", o.lvalue, print(o.value).text);
    for (const char* input : {"q", "qd", "qdd", "tau", "p"})
      if (inputs_.count(input)) body_.inputs_used.emplace_back(input);
    return body_;
  }

 private:
  void mark(const ex& e, std::vector<bool>& needed) {
    if (is_a<GiNaC::symbol>(e)) {
      const int i = program_.index_of(e);
      if (i >= 0) needed[static_cast<std::size_t>(i)] = true;
      return;
    }
    for (const ex& op : e) mark(op, needed);
  }

  static bool composite(const ex& e) {
    return is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e) || is_a<GiNaC::power>(e) || is_a<GiNaC::function>(e);
  }

  // Canonical key: a print of the node with temporaries named by program index
  // and operands sorted, independent of GiNaC's internal order.
  const std::string& key(const ex& e) {
    auto hit = keys_.find(node(e));
    if (hit != keys_.end()) return hit->second.second;
    std::string k;
    if (is_a<GiNaC::numeric>(e)) {
      k = ex_to_string(e);
    } else if (is_a<GiNaC::symbol>(e)) {
      const int i = program_.index_of(e);
      k = i >= 0 ? fmt::format("#{}", i) : GiNaC::ex_to<GiNaC::symbol>(e).get_name();
    } else {
      std::vector<std::string> parts;
      for (const ex& op : e) parts.push_back(key(op));
      if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) std::sort(parts.begin(), parts.end());
      const char* tag = is_a<GiNaC::add>(e) ? "+" : is_a<GiNaC::mul>(e) ? "*" : is_a<GiNaC::power>(e) ? "^" : nullptr;
      std::string head = tag ? tag : GiNaC::ex_to<GiNaC::function>(e).get_name();
      k = head + "(";
      for (std::size_t i = 0; i < parts.size(); ++i) k += (i ? "," : "") + parts[i];
      k += ")";
    }
    return keys_.emplace(node(e), std::make_pair(e, std::move(k))).first->second.second;
  }

  static std::string ex_to_string(const ex& e) {
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
    return format_double(n.to_double());
  }

  void count(const ex& e) {
    if (!composite(e)) return;
    const std::string& k = key(e);
    if (++occurrences_[k] > 1) return;  // children already counted once
    for (const ex& op : e) count(op);
  }

  Printed print(const ex& e) {
    if (is_a<GiNaC::numeric>(e)) {
      const double v = GiNaC::ex_to<GiNaC::numeric>(e).to_double();
      std::string text = "S(" + format_double(v) + ")";
      return {text, Prec::kAtom};
    }
    if (is_a<GiNaC::symbol>(e)) return print_symbol(e);
    const std::string& k = key(e);
    auto shared = shared_names_.find(k);
    if (shared != shared_names_.end()) return {shared->second, Prec::kAtom};
    Printed p = print_composite(e);
    if (occurrences_[k] > 1) {
      const std::string name = fmt::format("t{}", next_temp_++);
      body_.code += fmt::format("  const S {} = {};\n", name, p.text);
      shared_names_.emplace(k, name);
      return {name, Prec::kAtom};
    }
    return p;
  }

  Printed print_symbol(const ex& e) {
    auto found = temp_names_.find(e);
    if (found != temp_names_.end()) return {found->second, Prec::kAtom};
    const std::string name = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
    if (program_.index_of(e) >= 0) throw std::logic_error("emit: temporary used before definition: " + name);
    const std::string input = name.substr(0, name.find_first_of(".["));
    if (input != "q" && input != "qd" && input != "qdd" && input != "tau" && input != "p")
      throw std::invalid_argument("emit: unknown symbol " + name);
    inputs_.insert(input);
    if (input == "p") return {"S(" + name + ")", Prec::kAtom};
    return {name, Prec::kAtom};
  }

  static std::string wrap(const Printed& p, Prec needed) {
    return p.prec < needed ? "(" + p.text + ")" : p.text;
  }

  // operands sorted by canonical key: the output order is fixed by content
  std::vector<ex> sorted_operands(const ex& e) {
    std::vector<ex> ops(e.begin(), e.end());
    std::sort(ops.begin(), ops.end(), [this](const ex& a, const ex& b) { return key(a) < key(b); });
    return ops;
  }

  Printed print_composite(const ex& e) {
    if (is_a<GiNaC::add>(e)) return print_add(e);
    if (is_a<GiNaC::mul>(e)) return print_mul(e);
    if (is_a<GiNaC::power>(e)) return print_power(e);
    const std::string fname = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (fname != "sin" && fname != "cos") throw std::invalid_argument("emit: unsupported function " + fname);
    ++body_.ops.trig;
    return {fname + "(" + print(e.op(0)).text + ")", Prec::kAtom};
  }

  // a term's sign and magnitude, so sums print as a - b rather than a + -1*b
  static bool negative_term(const ex& t) {
    if (is_a<GiNaC::numeric>(t)) return GiNaC::ex_to<GiNaC::numeric>(t).is_negative();
    if (is_a<GiNaC::mul>(t)) {
      const ex c = t.op(t.nops() - 1);
      return is_a<GiNaC::numeric>(c) && GiNaC::ex_to<GiNaC::numeric>(c).is_negative();
    }
    return false;
  }

  Printed print_add(const ex& e) {
    std::string text;
    bool first = true;
    for (const ex& t : sorted_operands(e)) {
      const bool neg = negative_term(t);
      const Printed p = print(neg ? ex(-t) : t);
      if (first) text = neg ? "-" + wrap(p, Prec::kMul) : p.text;
      else text += (neg ? " - " : " + ") + wrap(p, Prec::kMul);
      if (!first) ++body_.ops.adds;
      first = false;
    }
    return {text, Prec::kAdd};
  }

  Printed print_mul(const ex& e) {
    GiNaC::numeric coeff = 1;
    std::vector<std::string> num, den;
    for (const ex& f : sorted_operands(e)) {
      if (is_a<GiNaC::numeric>(f)) {
        coeff *= GiNaC::ex_to<GiNaC::numeric>(f);
      } else if (is_a<GiNaC::power>(f) && is_a<GiNaC::numeric>(f.op(1)) &&
                 GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative()) {
        den.push_back(wrap(print(GiNaC::pow(f.op(0), -f.op(1))), Prec::kAtom));
      } else {
        num.push_back(wrap(print(f), Prec::kMul));
      }
    }
    const bool negative = coeff.is_negative();
    if (negative) coeff = -coeff;
    if (!coeff.is_equal(1) || num.empty()) num.insert(num.begin(), "S(" + format_double(coeff.to_double()) + ")");
    std::string text;
    for (std::size_t i = 0; i < num.size(); ++i) text += (i ? " * " : "") + num[i];
    body_.ops.muls += static_cast<long>(num.size()) - 1;
    if (!den.empty()) {
      std::string d;
      for (std::size_t i = 0; i < den.size(); ++i) d += (i ? " * " : "") + den[i];
      body_.ops.muls += static_cast<long>(den.size()) - 1;
      ++body_.ops.divs;
      text += " / " + (den.size() > 1 ? "(" + d + ")" : d);
    }
    if (negative) text = "-" + (num.size() > 1 || !den.empty() ? text : text);
    return {text, Prec::kMul};
  }

  Printed print_power(const ex& e) {
    const ex& base = e.op(0);
    const ex& x = e.op(1);
    if (!is_a<GiNaC::numeric>(x)) throw std::invalid_argument("emit: symbolic exponent");
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(x);
    if (n.is_integer() && n.is_positive() && n.to_long() <= 4) {
      const std::string b = wrap(print(base), Prec::kAtom);
      std::string text = b;
      for (long i = 1; i < n.to_long(); ++i) text += " * " + b;
      body_.ops.muls += n.to_long() - 1;
      return {text, Prec::kMul};
    }
    if (n.is_equal(GiNaC::numeric(1, 2))) {
      ++body_.ops.sqrts;
      return {"sqrt(" + print(base).text + ")", Prec::kAtom};
    }
    if (n.is_integer() && n.is_negative()) {
      ++body_.ops.divs;
      return {"S(1.0) / " + wrap(print(GiNaC::pow(base, -x)), Prec::kAtom), Prec::kMul};
    }
    throw std::invalid_argument("emit: unsupported power");
  }

  const Program& program_;
  EmittedBody body_;
  int next_temp_ = 0;
  NodeMap<std::string> keys_;
  std::map<std::string, int> occurrences_;
  std::map<std::string, std::string> shared_names_;
  GiNaC::exhashmap<std::string> temp_names_;
  std::set<std::string> inputs_;
};

}  // namespace

EmittedBody emit_body(const Program& program, const std::vector<Output>& outputs) {
  return Emitter(program).run(outputs);
}

}  // namespace mbgen
