// The emitted forward_dynamics (M and V + G in one body, then an unrolled
// L^T D L solve) and bias of every shipped model against the runtime's numeric
// forward dynamics (RNEA + CRBA + Eigen LLT) at seeded random states.
#include "forward_dynamics_check.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "test_state.hpp"
#include "tolerances.hpp"

#include <mbgen/forward_dynamics.hpp>
#include <mbgen/parameters.hpp>

#include "arm2.hpp"
#include "arm3d.hpp"
#include "chinup14.hpp"
#include "chinup14_sym.hpp"
#include "leg3.hpp"
#include "winter_leg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;
const fs::path& kModels = mbgen::test::kModelsDir;

// `fd(q, qd, tau)` and `bias(q, qd)` from the header
template <int N, class Fd, class Bias>
void expect_matches_runtime(const std::string& file, Fd fd, Bias bias, unsigned seed) {
  mbgen::test::expect_forward_dynamics_matches_runtime<N>(
      (kModels / file).string(), file, fd, seed,
      [&](const mbgen::Model& model, const auto& q, const auto& qd, int trial) {
        const Eigen::VectorXd h = mbgen::inverse_dynamics(model, q, qd, Eigen::VectorXd::Zero(N));
        EXPECT_LT((bias(q, qd) - h).template lpNorm<Eigen::Infinity>(),
                  mbgen::tol::kSymbolicVsReference * (1.0 + h.template lpNorm<Eigen::Infinity>()))
            << file << " bias, trial " << trial;
      });
}

#define MBGEN_FD(ns)                                                                      \
  [](const auto& q, const auto& qd, const auto& tau) { return ns::forward_dynamics(q, qd, tau); }, \
      [](const auto& q, const auto& qd) { return ns::bias(q, qd); }

TEST(GeneratedForwardDynamics, Arm2) { expect_matches_runtime<2>("arm2.yaml", MBGEN_FD(mbgen::models::arm2), 1); }
TEST(GeneratedForwardDynamics, Arm3d) { expect_matches_runtime<4>("arm3d.urdf", MBGEN_FD(mbgen::models::arm3d), 2); }
TEST(GeneratedForwardDynamics, Leg3) { expect_matches_runtime<3>("leg3.yaml", MBGEN_FD(mbgen::models::leg3), 3); }
TEST(GeneratedForwardDynamics, Chinup14) {
  expect_matches_runtime<14>("chinup14.yaml", MBGEN_FD(mbgen::models::chinup14), 4);
}

TEST(GeneratedForwardDynamics, SymbolicParameterHeaders) {
  namespace sym = mbgen::models::chinup14_sym;
  namespace leg = mbgen::models::winter_leg;
  const auto p = sym::default_parameters();
  expect_matches_runtime<14>(
      "chinup14.yaml", [&p](const auto& q, const auto& qd, const auto& tau) { return sym::forward_dynamics(q, qd, tau, p); },
      [&p](const auto& q, const auto& qd) { return sym::bias(q, qd, p); }, 5);
  const auto pl = leg::default_parameters();
  expect_matches_runtime<leg::kDof>(
      "winter_leg.yaml", [&pl](const auto& q, const auto& qd, const auto& tau) { return leg::forward_dynamics(q, qd, tau, pl); },
      [&pl](const auto& q, const auto& qd) { return leg::bias(q, qd, pl); }, 6);
}

// A mass matrix that is not positive definite cannot come from a valid model,
// but the documented answer is all NaN, never finite garbage: with a body's
// inertia negated through the symbolic parameters a pivot turns negative.
TEST(GeneratedForwardDynamics, NonPositivePivotGivesNaN) {
  namespace sym = mbgen::models::chinup14_sym;
  auto p = sym::default_parameters();
  for (auto& m : p.mass) m = -m;
  for (auto& i : p.inertia)
    for (auto& x : i) x = -x;
  const Eigen::Matrix<double, 14, 1> z = Eigen::Matrix<double, 14, 1>::Zero();
  const Eigen::Matrix<double, 14, 1> qdd = sym::forward_dynamics(z, z, z, p);
  for (int k = 0; k < 14; ++k) EXPECT_TRUE(std::isnan(qdd[k])) << k;
}

}  // namespace
