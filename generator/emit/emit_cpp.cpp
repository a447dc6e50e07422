#include "emit_cpp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace mbgen {

using GiNaC::ex;
using GiNaC::is_a;

bool EmittedBody::uses(const std::string& input) const {
  return std::find(inputs_used.begin(), inputs_used.end(), input) != inputs_used.end();
}

namespace {

enum class Prec { kAdd = 0, kMul = 1, kAtom = 2 };

struct Printed {
  std::string text;
  Prec prec;
};

class Printer {
 public:
  explicit Printer(Cse& cse) : cse_(cse), program_(cse.program()) {}

  EmittedBody run(const std::vector<Output>& outputs) {
    const std::vector<bool>& needed = cse_.needed();
    emit_sincos_block(needed);
    for (std::size_t i = 0; i < needed.size(); ++i) {
      if (!needed[i]) continue;
      const Program::Temp& t = program_.temps()[i];
      if (temp_names_.count(t.symbol)) continue;  // in the sincos block
      const std::string text = print(t.definition).text;
      const std::string name = t.fixed_name.empty() ? fmt::format("t{}", next_temp_++) : t.fixed_name;
      temp_names_.emplace(t.symbol, name);
      body_.code += fmt::format("  const S {} = {};\n", name, text);
    }
    for (const Output& o : outputs) body_.code += fmt::format("  {} = {};\n", o.lvalue, print(o.value).text);
    for (const char* input : {"q", "qd", "qdd", "tau", "dq", "dqd", "pi", "t", "p"})
      if (inputs_.count(input)) body_.inputs_used.emplace_back(input);
    body_.ops = cse_.ops();
    return body_;
  }

 private:
  // Named sin/cos temporaries (s3 = sin(q[3]), c3 = cos(q[3])) depend on nothing but
  // their angle; where a function needs both of two or more angles they are computed
  // first, together, by detail::sincos (model_info.hpp: SLEEF's vectorised sincos
  // when MBGEN_USE_SLEEF is defined).
  void emit_sincos_block(const std::vector<bool>& needed) {
    struct Pair {
      std::size_t sin = SIZE_MAX, cos = SIZE_MAX;
    };
    std::vector<std::pair<ex, Pair>> angles;  // in program order of first use
    for (std::size_t i = 0; i < needed.size(); ++i) {
      const Program::Temp& t = program_.temps()[i];
      if (!needed[i] || t.fixed_name.empty() || !is_a<GiNaC::function>(t.definition)) continue;
      const std::string f = GiNaC::ex_to<GiNaC::function>(t.definition).get_name();
      if (f != "sin" && f != "cos") continue;
      const ex& angle = t.definition.op(0);
      auto at = std::find_if(angles.begin(), angles.end(), [&](const auto& a) { return a.first.is_equal(angle); });
      if (at == angles.end()) at = angles.insert(angles.end(), {angle, Pair{}});
      (f == "sin" ? at->second.sin : at->second.cos) = i;
    }
    angles.erase(std::remove_if(angles.begin(), angles.end(),
                                [](const auto& a) { return a.second.sin == SIZE_MAX || a.second.cos == SIZE_MAX; }),
                 angles.end());
    if (angles.size() < 2) return;
    std::string list;
    for (const auto& a : angles) list += (list.empty() ? "" : ", ") + print(a.first).text;
    body_.code += fmt::format("  const auto trig = detail::sincos<S, {}>({{{}}});\n", angles.size(), list);
    for (std::size_t k = 0; k < angles.size(); ++k)
      for (const auto& [which, index] : {std::pair{"sin", angles[k].second.sin}, std::pair{"cos", angles[k].second.cos}}) {
        const Program::Temp& t = program_.temps()[index];
        temp_names_.emplace(t.symbol, t.fixed_name);
        body_.code += fmt::format("  const S {} = trig.{}[{}];\n", t.fixed_name, which, k);
      }
  }

  Printed print(const ex& e) {
    const NodeInfo& n = cse_.info(e);
    if (n.kind == NodeKind::kNumeric) {
      const double v = GiNaC::ex_to<GiNaC::numeric>(e).to_double();
      return {"S(" + format_double(v) + ")", Prec::kAtom};
    }
    if (n.kind == NodeKind::kSymbol) return print_symbol(e);
    auto shared = shared_names_.find(n.id);
    if (shared != shared_names_.end()) return {shared->second, Prec::kAtom};
    const int id = n.id;
    const bool is_shared = cse_.shared(n);
    Printed p = print_composite(e, n.kind);
    if (is_shared) {
      const std::string name = fmt::format("t{}", next_temp_++);
      body_.code += fmt::format("  const S {} = {};\n", name, p.text);
      shared_names_.emplace(id, name);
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
    static const std::set<std::string> kInputs{"q", "qd", "qdd", "tau", "dq", "dqd", "pi", "t", "p"};
    if (!kInputs.count(input)) throw std::invalid_argument("emit: unknown symbol " + name);
    inputs_.insert(input);
    if (input == "p") return {"S(" + name + ")", Prec::kAtom};
    if (input == "t") return {name, Prec::kAtom};
    // q[k] as q(k): coefficient access that any Eigen vector expression has
    return {input + "(" + name.substr(input.size() + 1, name.size() - input.size() - 2) + ")", Prec::kAtom};
  }

  static std::string wrap(const Printed& p, Prec needed) {
    return p.prec < needed ? "(" + p.text + ")" : p.text;
  }

  Printed print_composite(const ex& e, NodeKind kind) {
    if (kind == NodeKind::kAdd) return print_add(e);
    if (kind == NodeKind::kMul) return print_mul(e);
    if (kind == NodeKind::kPower) return print_power(e);
    const std::string fname = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (fname != "sin" && fname != "cos") throw std::invalid_argument("emit: unsupported function " + fname);
    return {fname + "(" + print(e.op(0)).text + ")", Prec::kAtom};
  }

  // sums print as a - b rather than a + -1*b
  Printed print_add(const ex& e) {
    std::string text;
    bool first = true;
    for (const ex& t : cse_.sorted_operands(e)) {
      const bool neg = negative_term(t);
      const Printed p = print(neg ? ex(-t) : t);
      if (first) text = neg ? "-" + wrap(p, Prec::kMul) : p.text;
      else text += (neg ? " - " : " + ") + wrap(p, Prec::kMul);
      first = false;
    }
    return {text, Prec::kAdd};
  }

  Printed print_mul(const ex& e) {
    GiNaC::numeric coeff = 1;
    std::vector<std::string> num, den;
    for (const ex& f : cse_.sorted_operands(e)) {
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
    if (!den.empty()) {
      std::string d;
      for (std::size_t i = 0; i < den.size(); ++i) d += (i ? " * " : "") + den[i];
      text += " / " + (den.size() > 1 ? "(" + d + ")" : d);
    }
    if (negative) text = "-" + text;
    return {text, Prec::kMul};
  }

  Printed print_power(const ex& e) {
    const ex& base = e.op(0);
    const ex& x = e.op(1);
    if (!is_a<GiNaC::numeric>(x)) throw std::invalid_argument("emit: symbolic exponent");
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(x);
    if (n.is_integer() && n.is_positive() && n.to_long() <= kMaxProductPower) {
      const std::string b = wrap(print(base), Prec::kAtom);
      std::string text = b;
      for (long i = 1; i < n.to_long(); ++i) text += " * " + b;
      return {text, Prec::kMul};
    }
    if (n.is_equal(GiNaC::numeric(1, 2))) return {"sqrt(" + print(base).text + ")", Prec::kAtom};
    if (n.is_integer() && n.is_negative()) return {"S(1.0) / " + wrap(print(GiNaC::pow(base, -x)), Prec::kAtom), Prec::kMul};
    throw std::invalid_argument("emit: unsupported power");
  }

  Cse& cse_;
  const Program& program_;
  EmittedBody body_;
  int next_temp_ = 0;
  std::unordered_map<int, std::string> shared_names_;  // by interned key id
  GiNaC::exhashmap<std::string> temp_names_;
  std::set<std::string> inputs_;
};

}  // namespace

std::string string_literal(const std::string& text) {
  std::string s = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') s += std::string("\\") + ch;
    else if (c < 0x20 || c >= 0x7f) s += fmt::format("\\{:03o}", c);
    else s += ch;
  }
  return s + "\"";
}

EmittedBody emit_body(const Program& program, const std::vector<Output>& outputs, CseCache* cache) {
  Cse cse(program, outputs, cache);
  return Printer(cse).run(outputs);
}

}  // namespace mbgen
