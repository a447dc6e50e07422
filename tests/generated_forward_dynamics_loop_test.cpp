// The loop form of the emitted forward_dynamics (templates/forward_dynamics_loop.in),
// which models above kMaxUnrolledUpdates get, against the runtime's numeric forward
// dynamics (RNEA + CRBA + Eigen LLT) at seeded random states, and its all-NaN answer
// when a pivot is not positive.
#include "counting_scalar.hpp"
#include "forward_dynamics_check.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "test_state.hpp"
#include "tolerances.hpp"

#include <mbgen/forward_dynamics.hpp>

#include "chain24/forward_dynamics.hpp"
#include "tree28/forward_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>

using mbgen::test::Counted;
using mbgen::test::g_ops;

namespace {

namespace fs = std::filesystem;
const fs::path& kTestModels = mbgen::test::kTestModelsDir;

// `fd(q, qd, tau)` from the header
template <int N, class Fd>
void expect_matches_runtime(const std::string& file, Fd fd, unsigned seed) {
  mbgen::test::expect_forward_dynamics_matches_runtime<N>((kTestModels / file).string(), file, fd, seed,
                                                          [](const mbgen::Model&, const auto&, const auto&, int) {});
}

TEST(GeneratedForwardDynamicsLoop, PlanarChainMatchesRuntime) {
  namespace m = mbgen::models::chain24;
  const auto p = m::default_parameters();
  expect_matches_runtime<24>(
      "planar_chain24.urdf", [&p](const auto& q, const auto& qd, const auto& tau) { return m::forward_dynamics(q, qd, tau, p); },
      11);
}

// shuffled document order: q is not in tree order, so this checks the permutation too
TEST(GeneratedForwardDynamicsLoop, RandomTreeMatchesRuntime) {
  namespace m = mbgen::models::tree28;
  expect_matches_runtime<28>(
      "random_tree28.urdf", [](const auto& q, const auto& qd, const auto& tau) { return m::forward_dynamics(q, qd, tau); },
      12);
}

// The documented count is exact: the straight-line part as the emitter printed it plus
// the loops counted for this tree, against what one call does at a state where every
// pivot is positive (so the factorisation runs to the end).
TEST(GeneratedForwardDynamicsLoop, OperationCountIsExact) {
  namespace m = mbgen::models::tree28;
  std::ifstream in(fs::path(MBGEN_BINARY_DIR) / "tests" / "mbgen_models" / "mbgen_tree28" / "tree28" /
                   "forward_dynamics.hpp");
  std::stringstream text;
  text << in.rdbuf();
  std::smatch doc;
  const std::string header = text.str();
  ASSERT_TRUE(std::regex_search(header, doc, std::regex(R"(Operations: (\d+) add, (\d+) mul, (\d+) div, (\d+) trig, 0 sqrt in all)")));
  Eigen::Matrix<Counted, 28, 1> q, qd, tau;
  for (int k = 0; k < 28; ++k) {
    q[k] = Counted(0.1 * k - 1.0);
    qd[k] = Counted(0.5 - 0.03 * k);
    tau[k] = Counted(1.0);
  }
  g_ops = {};
  const Eigen::Matrix<Counted, 28, 1> qdd = m::forward_dynamics(q, qd, tau);
  ASSERT_TRUE(std::isfinite(qdd[0].v));
  EXPECT_EQ(g_ops.add, std::stol(doc[1]));
  EXPECT_EQ(g_ops.mul, std::stol(doc[2]));
  EXPECT_EQ(g_ops.div, std::stol(doc[3]));
  EXPECT_EQ(g_ops.trig, std::stol(doc[4]));
}

// As for the unrolled form (generated_forward_dynamics_test): every pivot negative,
// and then only the last one factored (the root's), after the others were positive.
TEST(GeneratedForwardDynamicsLoop, NonPositivePivotGivesNaN) {
  namespace m = mbgen::models::chain24;
  const Eigen::Matrix<double, 24, 1> z = Eigen::Matrix<double, 24, 1>::Zero();
  auto p = m::default_parameters();
  for (auto& mass : p.mass) mass = -mass;
  for (auto& i : p.inertia)
    for (auto& x : i) x = -x;
  Eigen::Matrix<double, 24, 1> qdd = m::forward_dynamics(z, z, z, p);
  for (int k = 0; k < 24; ++k) EXPECT_TRUE(std::isnan(qdd[k])) << "all negated, " << k;
  // link1 moves with q1 alone in this planar chain, so its inertia about the hinge
  // (the y axis) adds to M(0, 0) only: a large negative one makes the root's pivot negative
  std::size_t link1 = 0;
  while (link1 < m::kBodyNames.size() && std::string(m::kBodyNames[link1]) != "link1") ++link1;
  ASSERT_LT(link1, m::kBodyNames.size());
  p = m::default_parameters();
  p.inertia[link1][1] = -1e3;  // Iyy
  qdd = m::forward_dynamics(z, z, z, p);
  for (int k = 0; k < 24; ++k) EXPECT_TRUE(std::isnan(qdd[k])) << "root pivot, " << k;
}

}  // namespace
