// Seeded random states and their binding to the symbols of a SymModel, shared
// by the derivation tests.
#pragma once

#include "evaluator.hpp"
#include "program.hpp"
#include "sym_model.hpp"

#include <random>
#include <vector>

namespace mbgen::test {

struct State {
  std::vector<double> q, qd, qdd;
};

/// Every entry uniform in [-range, range].
inline State random_state(std::mt19937& rng, int n, double range) {
  std::uniform_real_distribution<double> u(-range, range);
  State s;
  for (int k = 0; k < n; ++k) {
    s.q.push_back(u(rng));
    s.qd.push_back(u(rng));
    s.qdd.push_back(u(rng));
  }
  return s;
}

/// The state on the smooth motion q(t) = q0 + v t + a t^2 / 2 with q0, v, a
/// the q, qd, qdd of `s`: at time t, qd(t) = v + a t and qdd(t) = a.
inline State along_motion(const State& s, double t) {
  State r = s;
  for (std::size_t k = 0; k < s.q.size(); ++k) {
    r.q[k] = s.q[k] + s.qd[k] * t + 0.5 * s.qdd[k] * t * t;
    r.qd[k] = s.qd[k] + s.qdd[k] * t;
  }
  return r;
}

/// Binds the state and the model's parameter values into `values`.
inline void bind(const SymModel& model, const State& s, ValueMap& values) {
  for (std::size_t k = 0; k < s.q.size(); ++k) {
    values[model.q[k]] = s.q[k];
    values[model.qd[k]] = s.qd[k];
    values[model.qdd[k]] = s.qdd[k];
  }
  for (const ParamInfo& p : model.params) values[p.symbol] = p.value;
}

}  // namespace mbgen::test
