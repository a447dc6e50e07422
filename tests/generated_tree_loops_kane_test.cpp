// The loop forms of com_jacobians, angular_jacobians, kane_b and kane_c (tree_loops_kane.hpp:
// large trees get them by their compile cost), generated for the random 7-dof tree
// (tests/models/random_tree7.urdf: prismatic and fixed joints, shuffled document order)
// with `--dynamics loop`, against the unrolled functions of the same model at seeded
// random states; Kane's (b + c) qd against the Newton-Euler coriolis; and the documented
// operation counts against what one call does.
#include "counting_scalar.hpp"
#include "paths.hpp"
#include "tolerances.hpp"

#include "tree7.hpp"
#include "tree7_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <regex>
#include <string>

using mbgen::test::Counted;
using mbgen::test::g_ops;
using mbgen::test::Ops;

namespace {

namespace loop = mbgen::models::tree7_loop;
namespace unrolled = mbgen::models::tree7;
constexpr int kN = 7;
using Vec = Eigen::Matrix<double, kN, 1>;

// |a - b|_inf / (1 + |b|_inf)
template <class A, class B>
double relative(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

void random_state(std::mt19937& rng, Vec& q, Vec& qd) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int k = 0; k < kN; ++k) {
    q[k] = u(rng);
    qd[k] = u(rng);
  }
}

TEST(GeneratedTreeLoopsKane, KaneMatchesUnrolled) {
  std::mt19937 rng(71);
  for (int s = 0; s < 20; ++s) {
    Vec q, qd;
    random_state(rng, q, qd);
    EXPECT_LT(relative(loop::kane_b(q, qd), unrolled::kane_b(q, qd)), mbgen::tol::kSymbolicVsReference) << "state " << s;
    EXPECT_LT(relative(loop::kane_c(q, qd), unrolled::kane_c(q, qd)), mbgen::tol::kSymbolicVsReference) << "state " << s;
  }
}

TEST(GeneratedTreeLoopsKane, JacobiansMatchUnrolled) {
  static_assert(loop::kBodies == unrolled::kBodies, "one model");
  std::mt19937 rng(72);
  for (int s = 0; s < 20; ++s) {
    Vec q, qd;
    random_state(rng, q, qd);
    const auto j = loop::com_jacobians(q), j_ref = unrolled::com_jacobians(q);
    const auto w = loop::angular_jacobians(q), w_ref = unrolled::angular_jacobians(q);
    for (int k = 0; k < loop::kBodies; ++k) {
      EXPECT_LT(relative(j[k], j_ref[k]), mbgen::tol::kSymbolicVsReference) << loop::kBodyNames[k] << ", state " << s;
      EXPECT_LT(relative(w[k], w_ref[k]), mbgen::tol::kSymbolicVsReference) << loop::kBodyNames[k] << ", state " << s;
    }
  }
}

// a qdd + (b + c) qd = f + tau with a = M and f = -G (kane.hpp): (b + c) qd is V
TEST(GeneratedTreeLoopsKane, VelocityTermIsCoriolis) {
  std::mt19937 rng(73);
  for (int s = 0; s < 20; ++s) {
    Vec q, qd;
    random_state(rng, q, qd);
    const Vec v = (loop::kane_b(q, qd) + loop::kane_c(q, qd)) * qd;
    EXPECT_LT(relative(v, unrolled::coriolis(q, qd)), mbgen::tol::kSymbolicVsReference) << "state " << s;
  }
}

// The "Operations: ... in all" line documented for `function` in `file` of the header.
Ops documented_ops(const std::string& file, const std::string& function) {
  const std::string header = mbgen::test::slurp(std::filesystem::path(MBGEN_BINARY_DIR) / "tests" / "mbgen_models" /
                                                 "mbgen_tree7_loop" / "tree7_loop" / file);
  const std::size_t definition = header.find(" " + function + "(const Eigen::MatrixBase");
  const std::size_t line = header.rfind("/// Operations: ", definition);
  std::smatch doc;
  const std::string block = header.substr(line == std::string::npos ? 0 : line, 200);
  if (definition == std::string::npos || line == std::string::npos ||
      !std::regex_search(block, doc, std::regex(R"(Operations: (\d+) add, (\d+) mul, (\d+) div, (\d+) trig, 0 sqrt)")))
    return {-1, -1, -1, -1};
  return {std::stol(doc[1]), std::stol(doc[2]), std::stol(doc[3]), std::stol(doc[4])};
}

void expect_counted(const Ops& doc, const std::string& function) {
  EXPECT_EQ(g_ops.add, doc.add) << function;
  EXPECT_EQ(g_ops.mul, doc.mul) << function;
  EXPECT_EQ(g_ops.div, doc.div) << function;
  EXPECT_EQ(g_ops.trig, doc.trig) << function;
}

// The documented counts are exact: the straight-line part as the emitter printed it plus
// the loops counted for this tree, against what one call does.
TEST(GeneratedTreeLoopsKane, OperationCountsAreExact) {
  Eigen::Matrix<Counted, kN, 1> q, qd;
  for (int k = 0; k < kN; ++k) {
    q[k] = Counted(0.3 * k - 1.0);
    qd[k] = Counted(0.5 - 0.2 * k);
  }
  const Ops b = documented_ops("kane.hpp", "kane_b"), c = documented_ops("kane.hpp", "kane_c");
  const Ops j = documented_ops("kinematics.hpp", "com_jacobians"), w = documented_ops("kinematics.hpp", "angular_jacobians");
  g_ops = {};
  static_cast<void>(loop::kane_b(q, qd));
  expect_counted(b, "kane_b");
  g_ops = {};
  static_cast<void>(loop::kane_c(q, qd));
  expect_counted(c, "kane_c");
  g_ops = {};
  static_cast<void>(loop::com_jacobians(q));
  expect_counted(j, "com_jacobians");
  g_ops = {};
  static_cast<void>(loop::angular_jacobians(q));
  expect_counted(w, "angular_jacobians");
}

}  // namespace
