// Forward dynamics (mbgen/forward_dynamics.hpp): qdd solves M qdd + V + G = tau
// for a Model and for the generated arm2, and a singular, indefinite or
// non-finite mass matrix is a status, never NaN accelerations.
#include <mbgen/forward_dynamics.hpp>

#include "test_models.hpp"
#include "tolerances.hpp"

#include "arm2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using mbgen::ForwardDynamicsStatus;

TEST(ForwardDynamics, ModelInvertsInverseDynamics) {
  const mbgen::Model model = mbgen::test::random_tree(7, 6);
  const int n = model.dof();
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  const Eigen::VectorXd qd = Eigen::VectorXd::LinSpaced(n, 0.5, -0.5);
  const Eigen::VectorXd qdd = Eigen::VectorXd::LinSpaced(n, 2.0, -1.0);
  const Eigen::VectorXd tau = mbgen::inverse_dynamics(model, q, qd, qdd);
  const auto r = mbgen::forward_dynamics(model, q, qd, tau);
  ASSERT_TRUE(r.ok()) << mbgen::describe(r.status);
  EXPECT_GT(r.rcond, mbgen::kMinRcond);
  // M is well conditioned here, so the solve keeps close to all digits
  EXPECT_LT((r.qdd - qdd).norm(), mbgen::tol::kExactTol * (1.0 + qdd.norm()));
}

TEST(ForwardDynamics, GeneratedInvertsInverseDynamics) {
  namespace arm2 = mbgen::models::arm2;
  using Vec = Eigen::Matrix<double, arm2::kDof, 1>;
  const auto mass_matrix = [](const auto& q) { return arm2::mass_matrix(q); };
  const auto inverse_dynamics = [](const auto& q, const auto& qd, const auto& qdd) {
    return arm2::inverse_dynamics(q, qd, qdd);
  };
  const Vec q(0.3, -0.7), qd(1.0, 0.5), qdd(-2.0, 3.0);
  const Vec tau = arm2::inverse_dynamics(q, qd, qdd);
  const auto r = mbgen::forward_dynamics(mass_matrix, inverse_dynamics, q, qd, tau);
  ASSERT_TRUE(r.ok()) << mbgen::describe(r.status);
  EXPECT_LT((r.qdd - qdd).norm(), mbgen::tol::kExactTol);
}

TEST(ForwardDynamics, NonFiniteInputIsReported) {
  namespace arm2 = mbgen::models::arm2;
  using Vec = Eigen::Matrix<double, arm2::kDof, 1>;
  const auto mass_matrix = [](const auto& q) { return arm2::mass_matrix(q); };
  const auto inverse_dynamics = [](const auto& q, const auto& qd, const auto& qdd) {
    return arm2::inverse_dynamics(q, qd, qdd);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const Vec& bad : {Vec(nan, 0.0), Vec(0.0, inf)}) {
    const Vec zero = Vec::Zero();
    for (const auto& r : {mbgen::forward_dynamics(mass_matrix, inverse_dynamics, bad, zero, zero),
                          mbgen::forward_dynamics(mass_matrix, inverse_dynamics, zero, bad, zero),
                          mbgen::forward_dynamics(mass_matrix, inverse_dynamics, zero, zero, bad)}) {
      EXPECT_EQ(r.status, ForwardDynamicsStatus::kNonFiniteInput);
      EXPECT_TRUE(r.qdd.allFinite());
    }
  }
  const mbgen::Model model = mbgen::test::random_tree(3, 3);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(model.dof(), nan);
  const auto r = mbgen::forward_dynamics(model, q, Eigen::VectorXd::Zero(model.dof()), Eigen::VectorXd::Zero(model.dof()));
  EXPECT_EQ(r.status, ForwardDynamicsStatus::kNonFiniteInput);
  EXPECT_TRUE(r.qdd.allFinite());
}

TEST(ForwardDynamics, BadMassMatricesAreReported) {
  using Mat = Eigen::Matrix2d;
  using Vec = Eigen::Vector2d;
  const Vec zero = Vec::Zero(), tau(1.0, 1.0);
  struct Case {
    Mat M;
    ForwardDynamicsStatus status;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Case cases[] = {
      {(Mat() << 1.0, 0.0, 0.0, -1.0).finished(), ForwardDynamicsStatus::kNotPositiveDefinite},  // indefinite
      {(Mat() << 1.0, 1.0, 1.0, 1.0).finished(), ForwardDynamicsStatus::kNotPositiveDefinite},   // singular, pivot 0
      {(Mat() << 1.0, 1.0, 1.0, 1.0 + 1e-15).finished(), ForwardDynamicsStatus::kSingular},      // rcond ~ 1e-16
      {(Mat() << 1.0, 0.5, 0.0, 1.0).finished(), ForwardDynamicsStatus::kNotPositiveDefinite},   // not symmetric
      {Mat::Zero(), ForwardDynamicsStatus::kSingular},                                           // a massless model
      {(Mat() << nan, 0.0, 0.0, 1.0).finished(), ForwardDynamicsStatus::kNonFiniteMass}};
  for (const Case& c : cases) {
    const auto r = mbgen::solve_forward_dynamics<2>(c.M, zero, tau);
    EXPECT_EQ(r.status, c.status) << c.M << "\n" << mbgen::describe(r.status);
    EXPECT_EQ(r.qdd, zero) << c.M;
  }
}

}  // namespace
