#include "differentiate.hpp"

#include <algorithm>
#include <stdexcept>

namespace mbgen {

using GiNaC::ex;

namespace {

/// A symbol read by one definition and how it depends on the x_j.
struct Dependency {
  int order;          // wrt position for an input, wrt.size() + index for a temporary
  ex symbol;
  int wrt_position;   // -1 for a temporary
  int temp_index;     // -1 for an input
};

class Differentiator {
 public:
  /// The Jacobian by `wrt`: input j has the unit rate in direction j.
  Differentiator(Program& program, const std::vector<ex>& wrt) : program_(program), n_(wrt.size()) {
    for (std::size_t j = 0; j < wrt.size(); ++j) {
      check_input(wrt[j]);
      if (!wrt_position_.emplace(wrt[j], static_cast<int>(j)).second)
        throw std::invalid_argument("jacobian: a differentiation variable is repeated");
      std::vector<ex> unit(n_, ex(0));
      unit[j] = 1;
      seed_.push_back(unit);
    }
  }

  /// One direction: each input of `seeds` has the given rate.
  Differentiator(Program& program, const std::vector<std::pair<ex, ex>>& seeds) : program_(program), n_(1) {
    for (const auto& [input, rate] : seeds) {
      check_input(input);
      if (!wrt_position_.emplace(input, static_cast<int>(seed_.size())).second)
        throw std::invalid_argument("directional_derivative: an input is seeded twice");
      seed_.push_back({rate});
    }
  }

  /// Derivatives of every temporary that `outputs` need, in program order.
  void differentiate_temporaries(const std::vector<ex>& outputs) {
    const std::vector<bool> needed = program_.needed_by(outputs);
    derivatives_.assign(needed.size(), {});
    for (std::size_t i = 0; i < needed.size(); ++i) {
      if (!needed[i]) continue;
      // a copy: binding derivatives appends to temps() and may move it
      const ex definition = program_.temps()[i].definition;
      derivatives_[i] = chain_rule(definition);
    }
  }

  /// (d e / d x_j) for every j, each bound; empty when all are structurally zero.
  std::vector<ex> chain_rule(const ex& e) {
    const std::vector<Dependency> deps = dependencies(e);
    if (deps.empty()) return {};
    std::vector<ex> partials(deps.size());
    std::vector<bool> have_partial(deps.size(), false);
    std::vector<ex> result(n_, ex(0));
    bool any = false;
    for (std::size_t j = 0; j < n_; ++j) {
      GiNaC::exvector terms;
      for (std::size_t d = 0; d < deps.size(); ++d) {
        const Dependency& dep = deps[d];
        ex inner;
        if (dep.wrt_position >= 0) {
          inner = seed_[static_cast<std::size_t>(dep.wrt_position)][j];
          if (inner.is_zero()) continue;
        } else {
          inner = derivatives_[static_cast<std::size_t>(dep.temp_index)][j];
          if (inner.is_zero()) continue;
        }
        if (!have_partial[d]) {
          partials[d] = program_.let(e.diff(GiNaC::ex_to<GiNaC::symbol>(dep.symbol)));
          have_partial[d] = true;
        }
        if (partials[d].is_zero()) continue;
        terms.push_back(partials[d] * inner);
      }
      if (terms.empty()) continue;
      result[j] = program_.let(GiNaC::add(terms));
      any = any || !result[j].is_zero();
    }
    if (!any) return {};
    return result;
  }

 private:
  void check_input(const ex& x) const {
    if (!GiNaC::is_a<GiNaC::symbol>(x)) throw std::invalid_argument("jacobian: a differentiation variable is not a symbol");
    if (program_.index_of(x) >= 0)
      throw std::invalid_argument("jacobian: cannot differentiate with respect to a temporary");
  }

  /// The symbols of `e` that can depend on some x_j (the x_j themselves and
  /// temporaries with a derivative), in a fixed order: wrt order, then program order.
  std::vector<Dependency> dependencies(const ex& e) const {
    std::vector<Dependency> deps;
    GiNaC::exset seen;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
      if (!GiNaC::is_a<GiNaC::symbol>(*it) || !seen.insert(*it).second) continue;
      const auto w = wrt_position_.find(*it);
      if (w != wrt_position_.end()) {
        deps.push_back({w->second, *it, w->second, -1});
        continue;
      }
      const int t = program_.index_of(*it);
      if (t < 0 || static_cast<std::size_t>(t) >= derivatives_.size()) continue;
      if (derivatives_[static_cast<std::size_t>(t)].empty()) continue;
      deps.push_back({static_cast<int>(n_) + t, *it, -1, t});
    }
    std::sort(deps.begin(), deps.end(), [](const Dependency& a, const Dependency& b) { return a.order < b.order; });
    return deps;
  }

  Program& program_;
  std::size_t n_;
  GiNaC::exhashmap<int> wrt_position_;
  std::vector<std::vector<ex>> seed_;          // by input position: its rate in each direction
  std::vector<std::vector<ex>> derivatives_;  // by temporary; empty = zero for every x_j
};

}  // namespace

std::vector<ex> jacobian(Program& program, const std::vector<ex>& outputs, const std::vector<ex>& wrt) {
  Differentiator d(program, wrt);
  d.differentiate_temporaries(outputs);
  std::vector<ex> j;
  j.reserve(outputs.size() * wrt.size());
  for (const ex& y : outputs) {
    const std::vector<ex> row = d.chain_rule(y);
    if (row.empty())
      j.insert(j.end(), wrt.size(), ex(0));
    else
      j.insert(j.end(), row.begin(), row.end());
  }
  return j;
}

std::vector<ex> directional_derivative(Program& program, const std::vector<ex>& outputs,
                                       const std::vector<std::pair<ex, ex>>& seeds) {
  Differentiator d(program, seeds);
  d.differentiate_temporaries(outputs);
  std::vector<ex> r;
  r.reserve(outputs.size());
  for (const ex& y : outputs) {
    const std::vector<ex> row = d.chain_rule(y);
    r.push_back(row.empty() ? ex(0) : row[0]);
  }
  return r;
}

}  // namespace mbgen
