// The exact Hessian of the collocation Lagrangian (collocation_transcription.hpp) against
// central differences of its exact gradient, the AutoDiff Hessian of the dynamics' symmetry,
// and the choice of Hessian by the adapter.
#include <mbgen/collocation.hpp>

#include "collocation_adapters.hpp"
#include "test_models.hpp"
#include "tolerances.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

using mbgen::CollocationCost;
using mbgen::CollocationHessian;
using mbgen::CollocationOptions;
using mbgen::CollocationResult;
using namespace mbgen::test;  // the adapters of collocation_adapters.hpp
namespace arm2 = mbgen::models::arm2;
namespace arm3d = mbgen::models::arm3d;

// A random point of a transcription with random multipliers (every cost, the energy cost
// in both forms, one torque weight 0): the exact Hessian of the Lagrangian sigma f + lambda^T g against central
// differences of its exact gradient sigma grad f + J^T lambda (both checked above against
// differences of f and g), column by column, the lower triangle mirrored. Every
// entry outside the structure must be zero: the dense comparison covers them.
template <class Dynamics>
void expect_hessian_matches_central_differences(int dof, unsigned seed) {
  const Dynamics dynamics;
  mbgen::test::Rng rng(seed);
  CollocationOptions o = rest_to_rest(rng.vector(dof, -1, 1), rng.vector(dof, -1, 1), 0.1, 0.9, 3);
  o.acceleration_regularization = 0.3;
  o.torque_weight = rng.vector(dof, 0.5, 2);
  o.torque_weight[dof - 1] = 0.0;  // no (tau, tau) entry for it
  for (const CostAndForm& cost : kEveryCost) {
    SCOPED_TRACE("cost " + cost_name(cost));
    o.cost = cost.cost;
    o.energy_form = cost.energy_form;
    const mbgen::CollocationTranscription<Dynamics> problem(dynamics, o);
    const int nv = problem.variable_count(), nc = problem.constraint_count();
    const Eigen::VectorXd x = rng.vector(nv, -2, 2), lambda = rng.vector(nc, -3, 3);
    const double sigma = rng.uniform(0.5, 2);
    const auto lagrangian_gradient = [&](const Eigen::VectorXd& at) {
      Eigen::VectorXd grad(nv);
      problem.gradient(at.data(), grad.data());
      grad *= sigma;
      const auto jac = problem.jacobian_triplets(at.data());
      for (std::size_t e = 0; e < jac.values.size(); ++e) grad[jac.cols[e]] += lambda[jac.rows[e]] * jac.values[e];
      return grad;
    };
    const auto h = problem.hessian_triplets(x.data(), sigma, lambda.data());
    ASSERT_EQ(h.values.size(), static_cast<std::size_t>(problem.hessian_nonzeros()));
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(nv, nv);
    std::set<std::pair<int, int>> seen;
    for (std::size_t e = 0; e < h.values.size(); ++e) {
      const int r = h.rows[e], c = h.cols[e];
      EXPECT_GE(r, c) << "entry " << e << " is not in the lower triangle";
      EXPECT_EQ(r / problem.node_variables(), c / problem.node_variables()) << "entry " << e << " couples two nodes";
      EXPECT_TRUE(seen.emplace(r, c).second) << "entry (" << r << ", " << c << ") twice";
      dense(r, c) = h.values[e];
      dense(c, r) = h.values[e];
    }
    for (int j = 0; j < nv; ++j) {
      const double step = mbgen::tol::kHessianFdStep * (1.0 + std::abs(x[j]));
      Eigen::VectorXd xp = x, xm = x;
      xp[j] += step;
      xm[j] -= step;
      const Eigen::VectorXd fd = (lagrangian_gradient(xp) - lagrangian_gradient(xm)) / (2 * step);
      for (int i = 0; i < nv; ++i)
        EXPECT_LT(std::abs(dense(i, j) - fd[i]), mbgen::tol::kHessianFd * (1.0 + std::abs(fd[i])))
            << "row " << i << " column " << j << ": " << dense(i, j) << " against " << fd[i];
    }
  }
}

TEST(Collocation, ExactHessianMatchesCentralDifferencesOfTheLagrangianGradient) {
  expect_hessian_matches_central_differences<Arm2Dynamics>(arm2::kDof, 7);
  expect_hessian_matches_central_differences<Arm3dDynamics>(arm3d::kDof, 8);
}

// autodiff_inverse_dynamics_hessian computes both triangles of its (q, q), (qd, qd) and
// (q, qd) blocks; they must agree. Its (qdd, qd) and (qdd, qdd) blocks are zero.
TEST(Collocation, AutoDiffInverseDynamicsHessianIsSymmetric) {
  mbgen::test::Rng rng(9);
  const Arm3dDynamics dynamics;
  const int n = arm3d::kDof;
  for (int trial = 0; trial < 8; ++trial) {
    const Eigen::MatrixXd h = dynamics.inverse_dynamics_hessian(rng.vector(n, -3, 3), rng.vector(n, -2, 2),
                                                                rng.vector(n, -5, 5), rng.vector(n, -2, 2));
    ASSERT_EQ(h.rows(), 3 * n);
    ASSERT_EQ(h.cols(), 3 * n);
    const Eigen::MatrixXd q_qd = h.topLeftCorner(2 * n, 2 * n);
    EXPECT_GT(max_abs(q_qd), 0.1) << "trial " << trial;
    EXPECT_LT(max_abs(q_qd - q_qd.transpose()), mbgen::tol::kHessianSymmetry * max_abs(q_qd)) << "trial " << trial;
    EXPECT_GT(max_abs(h.block(2 * n, 0, n, n)), 0.1) << "trial " << trial;  // dM/dq
    EXPECT_EQ(max_abs(h.block(2 * n, n, n, 2 * n)), 0.0) << "trial " << trial;
  }
}

// kAuto: exact with an adapter that has inverse_dynamics_hessian, limited-memory without;
// kExact without one is an error that says what is missing.
TEST(Collocation, HessianChoiceFollowsTheAdapter) {
  const LinearDynamics with = double_integrator(2);
  const WithoutHessian<LinearDynamics> without{with};
  CollocationOptions o = rest_to_rest(Eigen::Vector2d(0, 1), Eigen::Vector2d(1, -1), 0.0, 1.0, 10);
  o.cost = CollocationCost::kTorque;
  ASSERT_EQ(o.hessian, CollocationHessian::kAuto);
  const CollocationResult exact = mbgen::plan_collocation(with, o);
  const CollocationResult quasi_newton = mbgen::plan_collocation(without, o);
  EXPECT_EQ(exact.hessian, CollocationHessian::kExact);
  EXPECT_EQ(quasi_newton.hessian, CollocationHessian::kLimitedMemory);
  EXPECT_NEAR(exact.objective, quasi_newton.objective, mbgen::tol::kCollocationHessiansCost * exact.objective);
  o.hessian = CollocationHessian::kExact;
  try {
    mbgen::plan_collocation(without, o);
    ADD_FAILURE() << "kExact accepted without inverse_dynamics_hessian";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("inverse_dynamics_hessian"), std::string::npos) << e.what();
  }
}



}  // namespace
