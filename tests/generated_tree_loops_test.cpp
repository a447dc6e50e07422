// The large-tree forms (tree_loops.hpp: M, Kane's a, tau, bias, V, G, the forward dynamics'
// M and V + G, the inverse dynamics of the inertial parameters and the directional
// derivative as numeric loops over the tree), which the random 7-dof tree gets with
// `--dynamics loop` (tree7_loop, tree7_sym_loop), against the straight-line functions of
// the same model (tree7, tree7_sym: the symbolic CRBA and Newton-Euler passes) at seeded
// random states, also with changed parameters; and the documented operation counts
// against what one call does.
#include "counting_scalar.hpp"
#include "test_state.hpp"
#include "tolerances.hpp"

#include "tree7.hpp"
#include "tree7_loop.hpp"
#include "tree7_sym.hpp"
#include "tree7_sym_loop.hpp"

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

namespace loop = mbgen::models::tree7_loop;
namespace unrolled = mbgen::models::tree7;
constexpr int kN = loop::kDof;
using Vec = Eigen::Matrix<double, kN, 1>;
using Pi = Eigen::Matrix<double, loop::kInertialParameters, 1>;

static_assert(kN == unrolled::kDof && loop::kInertialParameters == unrolled::kInertialParameters);

template <class A, class B>
double relative(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

struct States {
  std::vector<Vec> q, qd, qdd, tau;
};

States random_states(unsigned seed, int count) {
  std::mt19937 rng(seed);
  States s;
  for (int k = 0; k < count; ++k) {
    const mbgen::test::State x = mbgen::test::random_state(rng, kN, 2.0);
    const mbgen::test::State y = mbgen::test::random_state(rng, kN, 5.0);
    s.q.push_back(Eigen::Map<const Vec>(x.q.data()));
    s.qd.push_back(Eigen::Map<const Vec>(x.qd.data()));
    s.qdd.push_back(Eigen::Map<const Vec>(x.qdd.data()));
    s.tau.push_back(Eigen::Map<const Vec>(y.q.data()));
  }
  return s;
}

TEST(GeneratedTreeLoops, DynamicsMatchStraightLine) {
  const States s = random_states(71, 20);
  for (std::size_t k = 0; k < s.q.size(); ++k) {
    const Vec &q = s.q[k], &qd = s.qd[k], &qdd = s.qdd[k], &tau = s.tau[k];
    const std::string at = "state " + std::to_string(k);
    EXPECT_LT(relative(loop::inverse_dynamics(q, qd, qdd), unrolled::inverse_dynamics(q, qd, qdd)), mbgen::tol::kRoundoff) << at;
    EXPECT_LT(relative(loop::bias(q, qd), unrolled::bias(q, qd)), mbgen::tol::kRoundoff) << at;
    EXPECT_LT(relative(loop::coriolis(q, qd), unrolled::coriolis(q, qd)), mbgen::tol::kRoundoff) << at;
    EXPECT_LT(relative(loop::gravity(q), unrolled::gravity(q)), mbgen::tol::kRoundoff) << at;
    EXPECT_LT(relative(loop::mass_matrix(q), unrolled::mass_matrix(q)), mbgen::tol::kRoundoff) << at;
    EXPECT_LT(relative(loop::kane_a(q), unrolled::kane_a(q)), mbgen::tol::kRoundoff) << at;
    EXPECT_LT(relative(loop::forward_dynamics(q, qd, tau), unrolled::forward_dynamics(q, qd, tau)),
              mbgen::tol::kForwardDynamics) << at;
    const auto a = loop::forward_dynamics_derivatives(q, qd, tau);
    const auto b = unrolled::forward_dynamics_derivatives(q, qd, tau);
    EXPECT_LT(relative(a.qdd, b.qdd), mbgen::tol::kForwardDynamics) << at;
    EXPECT_LT(relative(a.dqdd_dq, b.dqdd_dq), mbgen::tol::kForwardDynamics) << at;
    EXPECT_LT(relative(a.dqdd_dqd, b.dqdd_dqd), mbgen::tol::kForwardDynamics) << at;
    EXPECT_LT(relative(a.dqdd_dtau, b.dqdd_dtau), mbgen::tol::kForwardDynamics) << at;
    EXPECT_LT(relative(loop::inverse_dynamics_directional(q, qd, qdd, tau, qdd),
                       unrolled::inverse_dynamics_directional(q, qd, qdd, tau, qdd)),
              mbgen::tol::kRoundoff) << at;
  }
}

// other parameters than the model's: every body's block scaled and shifted (still linear in pi)
TEST(GeneratedTreeLoops, InverseDynamicsOfParametersMatchesStraightLine) {
  const States s = random_states(72, 10);
  const Pi changed = 0.7 * unrolled::inertial_parameters() + Pi::Constant(0.05);
  for (std::size_t k = 0; k < s.q.size(); ++k) {
    const Vec &q = s.q[k], &qd = s.qd[k], &qdd = s.qdd[k];
    EXPECT_LT(relative(loop::inverse_dynamics_from_parameters(q, qd, qdd, loop::inertial_parameters()),
                       unrolled::inverse_dynamics(q, qd, qdd)),
              mbgen::tol::kRoundoff) << k;
    EXPECT_LT(relative(loop::inverse_dynamics_from_parameters(q, qd, qdd, changed),
                       unrolled::inverse_dynamics_from_parameters(q, qd, qdd, changed)),
              mbgen::tol::kRoundoff) << k;
  }
}

// symbolic parameters: the loops' straight-line inputs read them (a body's mass and
// inertia, a joint's origin changed) exactly as the unrolled functions do
TEST(GeneratedTreeLoops, SymbolicParametersMatchStraightLine) {
  namespace sl = mbgen::models::tree7_sym_loop;
  namespace su = mbgen::models::tree7_sym;
  auto pl = sl::default_parameters();
  auto pu = su::default_parameters();
  for (auto* p : {&pl.mass, &pu.mass}) (*p)[2] *= 1.5;
  for (auto* p : {&pl.inertia, &pu.inertia}) (*p)[3][0] *= 0.8;
  for (auto* p : {&pl.origin, &pu.origin}) (*p)[1][2] += 0.1;
  const States s = random_states(73, 10);
  for (std::size_t k = 0; k < s.q.size(); ++k) {
    const Vec &q = s.q[k], &qd = s.qd[k], &qdd = s.qdd[k], &tau = s.tau[k];
    EXPECT_LT(relative(sl::inverse_dynamics(q, qd, qdd, pl), su::inverse_dynamics(q, qd, qdd, pu)), mbgen::tol::kRoundoff);
    EXPECT_LT(relative(sl::mass_matrix(q, pl), su::mass_matrix(q, pu)), mbgen::tol::kRoundoff);
    EXPECT_LT(relative(sl::gravity(q, pl), su::gravity(q, pu)), mbgen::tol::kRoundoff);
    EXPECT_LT(relative(sl::forward_dynamics(q, qd, tau, pl), su::forward_dynamics(q, qd, tau, pu)),
              mbgen::tol::kForwardDynamics);
    EXPECT_LT(relative(sl::inverse_dynamics_from_parameters(q, qd, qdd, sl::inertial_parameters(pl), pl),
                       su::inverse_dynamics(q, qd, qdd, pu)),
              mbgen::tol::kRoundoff);
  }
}

namespace fs = std::filesystem;

// The "Operations:" line of `function` in tree7_loop/`file`.hpp: add, mul, div, trig
std::array<long, 4> documented_ops(const std::string& file, const std::string& function) {
  std::ifstream in(fs::path(MBGEN_BINARY_DIR) / "tests" / "mbgen_models" / "mbgen_tree7_loop" / "tree7_loop" /
                   (file + ".hpp"));
  std::stringstream text;
  text << in.rdbuf();
  const std::string header = text.str();
  std::smatch doc;
  const std::regex re(R"(Operations: (\d+) add, (\d+) mul, (\d+) div, (\d+) trig, 0 sqrt in all[^\n]*\n(?:///[^\n]*\n)*template <[^\n]*\n[^\n]* )" +
                      function + R"(\()");
  EXPECT_TRUE(std::regex_search(header, doc, re)) << function;
  if (doc.empty()) return {-1, -1, -1, -1};
  return {std::stol(doc[1]), std::stol(doc[2]), std::stol(doc[3]), std::stol(doc[4])};
}

void expect_counted(const std::array<long, 4>& documented, const std::string& function) {
  EXPECT_EQ(g_ops.add, documented[0]) << function;
  EXPECT_EQ(g_ops.mul, documented[1]) << function;
  EXPECT_EQ(g_ops.div, documented[2]) << function;
  EXPECT_EQ(g_ops.trig, documented[3]) << function;
}

// The documented counts are exact: the straight-line inputs as the emitter printed them
// plus the loops as counted for this tree, against one call with a counting scalar.
TEST(GeneratedTreeLoops, OperationCountsAreExact) {
  using C = Eigen::Matrix<Counted, kN, 1>;
  C q, qd, qdd, tau;
  for (int k = 0; k < kN; ++k) {
    q[k] = Counted(0.3 * k - 1.0);
    qd[k] = Counted(0.5 - 0.1 * k);
    qdd[k] = Counted(0.2 * k);
    tau[k] = Counted(1.0);
  }
  g_ops = {};
  static_cast<void>(loop::inverse_dynamics(q, qd, qdd));
  expect_counted(documented_ops("inverse_dynamics", "inverse_dynamics"), "inverse_dynamics");
  g_ops = {};
  static_cast<void>(loop::gravity(q));
  expect_counted(documented_ops("gravity", "gravity"), "gravity");
  g_ops = {};
  static_cast<void>(loop::mass_matrix(q));
  expect_counted(documented_ops("mass_matrix", "mass_matrix"), "mass_matrix");
  g_ops = {};
  const C qdd_fd = loop::forward_dynamics(q, qd, tau);
  ASSERT_TRUE(std::isfinite(qdd_fd[0].v));
  expect_counted(documented_ops("forward_dynamics", "forward_dynamics"), "forward_dynamics");
  Eigen::Matrix<Counted, loop::kInertialParameters, 1> pi;
  for (int k = 0; k < loop::kInertialParameters; ++k) pi[k] = Counted(loop::inertial_parameters()[k]);
  g_ops = {};
  static_cast<void>(loop::inverse_dynamics_from_parameters(q, qd, qdd, pi));
  expect_counted(documented_ops("regressor", "inverse_dynamics_from_parameters"), "inverse_dynamics_from_parameters");
}

}  // namespace
