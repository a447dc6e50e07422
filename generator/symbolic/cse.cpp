#include "cse.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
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

std::string format_double(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("emit: non-finite constant");
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

bool negative_term(const ex& t) {
  if (is_a<GiNaC::numeric>(t)) return GiNaC::ex_to<GiNaC::numeric>(t).is_negative();
  if (is_a<GiNaC::mul>(t)) {
    const ex c = t.op(t.nops() - 1);
    return is_a<GiNaC::numeric>(c) && GiNaC::ex_to<GiNaC::numeric>(c).is_negative();
  }
  return false;
}

struct CseCache::Nodes {
  std::unordered_map<const GiNaC::basic*, NodeInfo> by_node;
  std::unordered_map<std::string, int> ids;  // interned keys
};

CseCache::CseCache() : nodes(std::make_unique<Nodes>()) {}
CseCache::~CseCache() = default;

namespace {

const GiNaC::basic* node(const ex& e) { return &GiNaC::ex_to<GiNaC::basic>(e); }

NodeKind kind_of(const ex& e) {
  if (is_a<GiNaC::numeric>(e)) return NodeKind::kNumeric;
  if (is_a<GiNaC::symbol>(e)) return NodeKind::kSymbol;
  if (is_a<GiNaC::add>(e)) return NodeKind::kAdd;
  if (is_a<GiNaC::mul>(e)) return NodeKind::kMul;
  if (is_a<GiNaC::power>(e)) return NodeKind::kPower;
  if (is_a<GiNaC::function>(e)) return NodeKind::kFunction;
  throw std::invalid_argument("emit: unsupported expression node");
}

bool composite(NodeKind k) { return k != NodeKind::kNumeric && k != NodeKind::kSymbol; }

std::vector<ex> values_of(const std::vector<Output>& outputs) {
  std::vector<ex> values;
  values.reserve(outputs.size());
  for (const Output& o : outputs) values.push_back(o.value);
  return values;
}

bool negative_power(const ex& f) {
  return is_a<GiNaC::power>(f) && is_a<GiNaC::numeric>(f.op(1)) && GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative();
}

}  // namespace

Cse::Cse(const Program& program, const std::vector<Output>& outputs, CseCache* cache)
    : program_(program),
      outputs_(outputs),
      own_cache_(cache ? nullptr : std::make_unique<CseCache>()),
      nodes_(cache ? *cache->nodes : *own_cache_->nodes),
      needed_(program.needed_by(values_of(outputs))) {
  // canonical keys, and how often each composite node occurs
  for (std::size_t i = 0; i < needed_.size(); ++i)
    if (needed_[i]) count(program_.temps()[i].definition);
  for (const Output& o : outputs_) count(o.value);
}

Cse::~Cse() = default;

// Canonical key: a print of the node with temporaries named by program index
// and operands sorted, independent of GiNaC's internal order.
const NodeInfo& Cse::info(const ex& e) {
  auto hit = nodes_.by_node.find(node(e));
  if (hit != nodes_.by_node.end()) return hit->second;
  const NodeKind kind = kind_of(e);
  std::string k;
  if (kind == NodeKind::kNumeric) {
    k = format_double(GiNaC::ex_to<GiNaC::numeric>(e).to_double());
  } else if (kind == NodeKind::kSymbol) {
    const int i = program_.index_of(e);
    k = i >= 0 ? fmt::format("#{}", i) : GiNaC::ex_to<GiNaC::symbol>(e).get_name();
  } else {
    std::vector<const std::string*> parts;
    parts.reserve(e.nops());
    for (const ex& op : e) parts.push_back(&info(op).key);
    if (kind == NodeKind::kAdd || kind == NodeKind::kMul)
      std::sort(parts.begin(), parts.end(), [](const std::string* a, const std::string* b) { return *a < *b; });
    k = kind == NodeKind::kAdd   ? "+"
        : kind == NodeKind::kMul ? "*"
        : kind == NodeKind::kPower ? "^"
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

void Cse::count(const ex& e) {
  const NodeInfo& n = info(e);
  if (!composite(n.kind)) return;
  if (++occurrences(n.id) > 1) return;  // children already counted once
  for (const ex& op : e) count(op);
}

int& Cse::occurrences(int id) {
  if (static_cast<std::size_t>(id) >= occurrences_.size()) occurrences_.resize(nodes_.ids.size() + 1024, 0);
  return occurrences_[static_cast<std::size_t>(id)];
}

bool Cse::shared(const NodeInfo& n) { return composite(n.kind) && occurrences(n.id) > 1; }

std::vector<ex> Cse::sorted_operands(const ex& e) {
  std::vector<std::pair<const std::string*, ex>> keyed;
  keyed.reserve(e.nops());
  for (const ex& op : e) keyed.emplace_back(&key(op), op);
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return *a.first < *b.first; });
  std::vector<ex> ops;
  ops.reserve(keyed.size());
  for (auto& k : keyed) ops.push_back(std::move(k.second));
  return ops;
}

// The operations of printing e where `done` marks the shared nodes computed
// already: a sum of k terms is k - 1 additions (a negative term is printed as
// a subtraction of its magnitude), a product multiplies its factors and a
// coefficient other than +-1 and divides once by the product of its negative
// powers, x^n for 1 < n <= kMaxProductPower is n - 1 products, x^(1/2) a sqrt,
// x^-n one division, sin and cos one call each.
OpCount Cse::tally(const ex& e, std::vector<bool>& done) {
  OpCount ops;
  const NodeInfo& n = info(e);
  if (!composite(n.kind)) return ops;
  const bool is_shared = shared(n);
  const auto id = static_cast<std::size_t>(n.id);
  if (is_shared && id < done.size() && done[id]) return ops;
  switch (n.kind) {
    case NodeKind::kAdd:
      for (const ex& t : e) ops += tally(negative_term(t) ? ex(-t) : t, done);
      ops.adds += static_cast<long>(e.nops()) - 1;
      break;
    case NodeKind::kMul: {
      GiNaC::numeric coeff = 1;
      long num = 0, den = 0;
      for (const ex& f : e) {
        if (is_a<GiNaC::numeric>(f)) {
          coeff *= GiNaC::ex_to<GiNaC::numeric>(f);
        } else if (negative_power(f)) {
          ++den;
          ops += tally(GiNaC::pow(f.op(0), -f.op(1)), done);
        } else {
          ++num;
          ops += tally(f, done);
        }
      }
      if (!abs(coeff).is_equal(1) || num == 0) ++num;
      ops.muls += num - 1;
      if (den > 0) {
        ops.muls += den - 1;
        ++ops.divs;
      }
      break;
    }
    case NodeKind::kPower: {
      const ex& base = e.op(0);
      const ex& x = e.op(1);
      if (!is_a<GiNaC::numeric>(x)) throw std::invalid_argument("emit: symbolic exponent");
      const GiNaC::numeric p = GiNaC::ex_to<GiNaC::numeric>(x);
      if (p.is_integer() && p.is_positive() && p.to_long() <= kMaxProductPower) {
        ops += tally(base, done);
        ops.muls += p.to_long() - 1;
      } else if (p.is_equal(GiNaC::numeric(1, 2))) {
        ops += tally(base, done);
        ++ops.sqrts;
      } else if (p.is_integer() && p.is_negative()) {
        ops += tally(GiNaC::pow(base, -x), done);
        ++ops.divs;
      } else {
        throw std::invalid_argument("emit: unsupported power");
      }
      break;
    }
    case NodeKind::kFunction: {
      const std::string f = GiNaC::ex_to<GiNaC::function>(e).get_name();
      if (f != "sin" && f != "cos") throw std::invalid_argument("emit: unsupported function " + f);
      ops += tally(e.op(0), done);
      ++ops.trig;
      break;
    }
    default:
      break;
  }
  if (is_shared) {
    if (id >= done.size()) done.resize(nodes_.ids.size() + 1024, false);
    done[id] = true;
  }
  return ops;
}

OpCount Cse::ops() {
  std::vector<bool> done;
  OpCount total;
  for (std::size_t i = 0; i < needed_.size(); ++i)
    if (needed_[i]) total += tally(program_.temps()[i].definition, done);
  for (const Output& o : outputs_) total += tally(o.value, done);
  return total;
}

OpCount count_ops(const Program& program, const std::vector<Output>& outputs, CseCache* cache) {
  return Cse(program, outputs, cache).ops();
}

long count_flops(const Program& program, const std::vector<GiNaC::ex>& entries) {
  std::vector<Output> outputs;
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (!entries[i].is_zero()) outputs.push_back({std::to_string(i), entries[i]});
  const OpCount ops = count_ops(program, outputs);
  return ops.adds + ops.muls + ops.divs;
}

}  // namespace mbgen
