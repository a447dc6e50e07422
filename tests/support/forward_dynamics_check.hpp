// The emitted forward_dynamics (either form) against the runtime's numeric forward
// dynamics (RNEA + CRBA + Eigen LLT) at seeded random states: shared by
// generated_forward_dynamics_test and generated_forward_dynamics_loop_test.
#pragma once

#include "model_io.hpp"
#include "test_state.hpp"
#include "tolerances.hpp"

#include <mbgen/forward_dynamics.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <string>

namespace mbgen::test {

/// Loads `path` (a model of N dof) and compares fd(q, qd, tau) with mbgen::forward_dynamics
/// at 20 states, q and qd in [-2, 2] and tau in [-10, 10], relative to 1 + |qdd|_inf;
/// `also(model, q, qd, trial)` runs further checks at each state. The worst relative
/// error is recorded as the test property "<label>_worst_relative_error".
template <int N, class Fd, class Also>
void expect_forward_dynamics_matches_runtime(const std::string& path, const std::string& label, Fd fd,
                                             unsigned seed, Also also) {
  using Vec = Eigen::Matrix<double, N, 1>;
  const mbgen::Model model = mbgen::load_model(path);
  ASSERT_EQ(model.dof(), N);
  std::mt19937 rng(seed);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const State s = random_state(rng, N, 2.0);
    const Vec q = Eigen::Map<const Vec>(s.q.data()), qd = Eigen::Map<const Vec>(s.qd.data()),
              tau = 5.0 * Eigen::Map<const Vec>(s.qdd.data());
    const auto ref = mbgen::forward_dynamics(model, q, qd, tau);
    ASSERT_TRUE(ref.ok()) << label << ": " << mbgen::describe(ref.status);
    const Vec qdd = fd(q, qd, tau);
    const double err = (qdd - ref.qdd).template lpNorm<Eigen::Infinity>() / (1.0 + ref.qdd.template lpNorm<Eigen::Infinity>());
    worst = std::max(worst, err);
    EXPECT_LT(err, mbgen::tol::kForwardDynamics) << label << " trial " << trial;
    also(model, q, qd, trial);
  }
  std::ostringstream text;
  text << std::scientific << worst;
  testing::Test::RecordProperty(label + "_worst_relative_error", text.str());
}

}  // namespace mbgen::test
