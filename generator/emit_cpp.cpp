#include "emit_cpp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// Positive integer powers print as products up to this exponent: the
// kinematics needs squares, a constraints file's time polynomial up to t^9.
constexpr long kMaxProductPower = 9;

struct Printed {
  std::string text;
  Prec prec;
};

enum class Kind { kNumeric, kSymbol, kAdd, kMul, kPower, kFunction };

// What the emitter knows of one node: its kind and canonical key, the key's
// interned id (equal keys, equal ids) and the ex, kept alive so that operands
// GiNaC builds on the fly are not freed and their addresses reused.
struct NodeInfo {
  ex keep;
  Kind kind;
  std::string key;
  int id;
};

const GiNaC::basic* node(const ex& e) { return &GiNaC::ex_to<GiNaC::basic>(e); }

Kind kind_of(const ex& e) {
  if (is_a<GiNaC::numeric>(e)) return Kind::kNumeric;
  if (is_a<GiNaC::symbol>(e)) return Kind::kSymbol;
  if (is_a<GiNaC::add>(e)) return Kind::kAdd;
  if (is_a<GiNaC::mul>(e)) return Kind::kMul;
  if (is_a<GiNaC::power>(e)) return Kind::kPower;
  if (is_a<GiNaC::function>(e)) return Kind::kFunction;
  throw std::invalid_argument("emit: unsupported expression node");
}

}  // namespace

struct EmitCache::Nodes {
  std::unordered_map<const GiNaC::basic*, NodeInfo> by_node;
  std::unordered_map<std::string, int> ids;  // interned keys
};

EmitCache::EmitCache() : nodes(std::make_unique<Nodes>()) {}
EmitCache::~EmitCache() = default;

namespace {

class Emitter {
 public:
  Emitter(const Program& program, EmitCache::Nodes& nodes) : program_(program), nodes_(nodes) {}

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
    for (const char* input : {"q", "qd", "qdd", "tau", "t", "p"})
      if (inputs_.count(input)) body_.inputs_used.emplace_back(input);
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
        ++body_.ops.trig;
      }
  }

  void mark(const ex& e, std::vector<bool>& needed) {
    if (is_a<GiNaC::symbol>(e)) {
      const int i = program_.index_of(e);
      if (i >= 0) needed[static_cast<std::size_t>(i)] = true;
      return;
    }
    for (const ex& op : e) mark(op, needed);
  }

  static bool composite(Kind k) { return k != Kind::kNumeric && k != Kind::kSymbol; }

  // Canonical key: a print of the node with temporaries named by program index
  // and operands sorted, independent of GiNaC's internal order.
  const NodeInfo& info(const ex& e) {
    auto hit = nodes_.by_node.find(node(e));
    if (hit != nodes_.by_node.end()) return hit->second;
    const Kind kind = kind_of(e);
    std::string k;
    if (kind == Kind::kNumeric) {
      k = ex_to_string(e);
    } else if (kind == Kind::kSymbol) {
      const int i = program_.index_of(e);
      k = i >= 0 ? fmt::format("#{}", i) : GiNaC::ex_to<GiNaC::symbol>(e).get_name();
    } else {
      std::vector<const std::string*> parts;
      parts.reserve(e.nops());
      for (const ex& op : e) parts.push_back(&info(op).key);
      if (kind == Kind::kAdd || kind == Kind::kMul)
        std::sort(parts.begin(), parts.end(), [](const std::string* a, const std::string* b) { return *a < *b; });
      k = kind == Kind::kAdd ? "+" : kind == Kind::kMul ? "*" : kind == Kind::kPower ? "^"
                                                                 : GiNaC::ex_to<GiNaC::function>(e).get_name();
      k += "(";
      for (std::size_t i = 0; i < parts.size(); ++i) {
        if (i) k += ",";
        k += *parts[i];
      }
      k += ")";
    }
    const int id = nodes_.ids.emplace(k, static_cast<int>(nodes_.ids.size())).first->second;
    return nodes_.by_node.emplace(node(e), NodeInfo{e, kind, std::move(k), id}).first->second;
  }

  const std::string& key(const ex& e) { return info(e).key; }

  static std::string ex_to_string(const ex& e) {
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
    return format_double(n.to_double());
  }

  void count(const ex& e) {
    const NodeInfo& n = info(e);
    if (!composite(n.kind)) return;
    if (++occurrences(n.id) > 1) return;  // children already counted once
    for (const ex& op : e) count(op);
  }

  int& occurrences(int id) {
    if (static_cast<std::size_t>(id) >= occurrences_.size()) occurrences_.resize(nodes_.ids.size() + 1024, 0);
    return occurrences_[static_cast<std::size_t>(id)];
  }

  Printed print(const ex& e) {
    const NodeInfo& n = info(e);
    if (n.kind == Kind::kNumeric) {
      const double v = GiNaC::ex_to<GiNaC::numeric>(e).to_double();
      std::string text = "S(" + format_double(v) + ")";
      return {text, Prec::kAtom};
    }
    if (n.kind == Kind::kSymbol) return print_symbol(e);
    auto shared = shared_names_.find(n.id);
    if (shared != shared_names_.end()) return {shared->second, Prec::kAtom};
    Printed p = print_composite(e, n.kind);
    if (occurrences(n.id) > 1) {
      const std::string name = fmt::format("t{}", next_temp_++);
      body_.code += fmt::format("  const S {} = {};\n", name, p.text);
      shared_names_.emplace(n.id, name);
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
    if (input != "q" && input != "qd" && input != "qdd" && input != "tau" && input != "t" && input != "p")
      throw std::invalid_argument("emit: unknown symbol " + name);
    inputs_.insert(input);
    if (input == "p") return {"S(" + name + ")", Prec::kAtom};
    if (input == "t") return {name, Prec::kAtom};
    // q[k] as q(k): coefficient access that any Eigen vector expression has
    return {input + "(" + name.substr(input.size() + 1, name.size() - input.size() - 2) + ")", Prec::kAtom};
  }

  static std::string wrap(const Printed& p, Prec needed) {
    return p.prec < needed ? "(" + p.text + ")" : p.text;
  }

  // operands sorted by canonical key: the output order is fixed by content
  std::vector<ex> sorted_operands(const ex& e) {
    std::vector<std::pair<const std::string*, ex>> keyed;
    keyed.reserve(e.nops());
    for (const ex& op : e) keyed.emplace_back(&key(op), op);
    std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return *a.first < *b.first; });
    std::vector<ex> ops;
    ops.reserve(keyed.size());
    for (auto& k : keyed) ops.push_back(std::move(k.second));
    return ops;
  }

  Printed print_composite(const ex& e, Kind kind) {
    if (kind == Kind::kAdd) return print_add(e);
    if (kind == Kind::kMul) return print_mul(e);
    if (kind == Kind::kPower) return print_power(e);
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
    if (n.is_integer() && n.is_positive() && n.to_long() <= kMaxProductPower) {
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
  EmitCache::Nodes& nodes_;
  EmittedBody body_;
  int next_temp_ = 0;
  std::vector<int> occurrences_;                        // by interned key id, this function only
  std::unordered_map<int, std::string> shared_names_;  // by interned key id
  GiNaC::exhashmap<std::string> temp_names_;
  std::set<std::string> inputs_;
};

}  // namespace

EmittedBody emit_body(const Program& program, const std::vector<Output>& outputs, EmitCache* cache) {
  if (cache) return Emitter(program, *cache->nodes).run(outputs);
  EmitCache local;
  return Emitter(program, *local.nodes).run(outputs);
}

}  // namespace mbgen
