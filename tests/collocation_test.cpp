// Direct collocation (collocation.hpp) against closed forms: the LQ cubic of the
// double integrator (second-order convergence), the Euler-Lagrange optimum of a
// linearised pendulum; the constraints at the solution; a passive joint of the
// generated arm2 checked with the numeric RNEA; each with the exact and the
// limited-memory Hessian, which must agree; the planner's Jacobian and gradient
// against central differences of its own functions; the split energy form's layout, and
// its optimum against the absolute work and the smooth form's optima; progress, Ipopt's
// failures, errors.
// The Hessians' own tests are in collocation_hessian_test.cpp.
#include <mbgen/collocation.hpp>
#include <mbgen/energy.hpp>
#include <mbgen/rnea.hpp>

#include "collocation_adapters.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "test_models.hpp"
#include "tolerances.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using mbgen::CollocationCost;
using mbgen::CollocationHessian;
using mbgen::CollocationOptions;
using mbgen::CollocationResult;
using namespace mbgen::test;  // the adapters of collocation_adapters.hpp
namespace arm2 = mbgen::models::arm2;
namespace arm3d = mbgen::models::arm3d;

constexpr CollocationHessian kBothHessians[] = {CollocationHessian::kExact, CollocationHessian::kLimitedMemory};

// Cost acceleration on the double integrator is the LQ problem, whose optimum is
// the cubic of LqPlan. The trapezoid rule integrates the cubic's quadratic qd with
// an error h^3/12 |q'''| per interval, T h^2/12 max|q'''| in all; the planner's q
// must lie within T h^2 max|q'''| of the cubic (12 times that sum), and the error
// must fall by 2^2 = 4 when N doubles (3.5 to 4.5: order 2 within 0.2). The cost
// converges to the LQ optimum J* at the same order. Both Hessians.
TEST(Collocation, DoubleIntegratorConvergesToTheLqCubicAtSecondOrder) {
  mbgen::test::Rng rng(17);
  const int n = 3;
  CollocationOptions o;
  o.t1 = 0.2;
  o.t2 = 1.7;
  o.q1 = rng.vector(n, -1, 1);
  o.qd1 = rng.vector(n, -1, 1);
  o.q2 = rng.vector(n, -1, 1);
  o.qd2 = rng.vector(n, -1, 1);
  o.cost = CollocationCost::kAcceleration;
  Eigen::VectorXd x1(2 * n), x2(2 * n);
  x1 << o.q1, o.qd1;
  x2 << o.q2, o.qd2;
  const mbgen::LqPlan lq(o.t1, o.t2, x1, x2);
  const double span = o.t2 - o.t1;
  // q''' = beta, constant: the derivative of the linear qdd
  const double jerk = max_abs((lq.qdd(o.t2) - lq.qdd(o.t1)) / span);

  const LinearDynamics dynamics = double_integrator(n);
  for (const CollocationHessian hessian : kBothHessians) {
    SCOPED_TRACE(mbgen::collocation_hessian_name(hessian));
    o.hessian = hessian;
    std::vector<double> q_error, cost_error;
    for (const int intervals : {20, 40, 80}) {
      o.intervals = intervals;
      const CollocationResult r = mbgen::plan_collocation(dynamics, o);
      EXPECT_EQ(r.status, "Solve_Succeeded");
      EXPECT_EQ(r.hessian, hessian);
      double e = 0.0;
      for (Eigen::Index k = 0; k < r.t.size(); ++k) e = std::max(e, max_abs(r.q.row(k).transpose() - lq.q(r.t[k])));
      const double h = span / intervals;
      EXPECT_LT(e, span * h * h * jerk) << intervals;
      q_error.push_back(e);
      cost_error.push_back(std::abs(r.objective - lq.cost()));
      EXPECT_LT(r.constraint_violation, mbgen::tol::kCollocationConstraint);
      EXPECT_LT(recomputed_violation(dynamics, r), mbgen::tol::kCollocationConstraint);
    }
    for (std::size_t i = 0; i + 1 < q_error.size(); ++i) {
      EXPECT_GT(q_error[i] / q_error[i + 1], mbgen::tol::kSecondOrderRatioLow) << i;
      EXPECT_LT(q_error[i] / q_error[i + 1], mbgen::tol::kSecondOrderRatioHigh) << i;
      EXPECT_GT(cost_error[i] / cost_error[i + 1], mbgen::tol::kSecondOrderRatioLow) << i;
      EXPECT_LT(cost_error[i] / cost_error[i + 1], mbgen::tol::kSecondOrderRatioHigh) << i;
    }
  }
}

// The linearised pendulum tau = a qdd + k q (a = m l^2, k = m g l) with the torque
// cost int tau^2 dt from rest at q0 to rest at qf. Euler-Lagrange for the integrand
// F(q, q'') = (a q'' + k q)^2: F_q + (F_q'')'' = 2 k tau + 2 a tau'' = 0, so
// tau = A cos(w t) + B sin(w t) with w^2 = k / a, and a (q'' + w^2 q) = tau gives
// q = C cos(w t) + D sin(w t) + (A t sin(w t) - B t cos(w t)) / (2 a w)
// (the resonant particular solutions). The four boundary values fix A, B, C, D
// (a 4 x 4 solve), and J* = A^2 (T/2 + sin(2wT)/(4w)) + B^2 (T/2 - sin(2wT)/(4w))
// + A B (1 - cos(2wT)) / (2w). The planner's error is c2 h^2 + c3 h^3 + O(h^4), the
// h^3 term from the end nodes (where qdd is only first-order accurate), so two
// Richardson steps over N = 40, 80, 160 must match J* and q* to the 1e-6,
// with either Hessian.
TEST(Collocation, LinearisedPendulumMatchesTheEulerLagrangeOptimum) {
  const double m = 1.3, l = 0.7, g = 9.81, a = m * l * l, k = m * g * l, w = std::sqrt(k / a);
  const double t_end = 0.9, q0 = -0.4, qf = 0.8;
  const auto basis = [&](double t) {  // rows: q(t) and q'(t) of the four unknowns A, B, C, D
    const double c = std::cos(w * t), s = std::sin(w * t);
    Eigen::Matrix<double, 2, 4> b;
    b << t * s / (2 * a * w), -t * c / (2 * a * w), c, s,
        (s + w * t * c) / (2 * a * w), -(c - w * t * s) / (2 * a * w), -w * s, w * c;
    return b;
  };
  Eigen::Matrix4d system;
  system << basis(0.0), basis(t_end);
  const Eigen::Vector4d coef = system.partialPivLu().solve(Eigen::Vector4d(q0, 0.0, qf, 0.0));
  const double big_a = coef[0], big_b = coef[1], s2 = std::sin(2 * w * t_end), c2 = std::cos(2 * w * t_end);
  const double j_star = big_a * big_a * (t_end / 2 + s2 / (4 * w)) + big_b * big_b * (t_end / 2 - s2 / (4 * w)) +
                        big_a * big_b * (1 - c2) / (2 * w);

  const LinearDynamics pendulum{Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Zero(1, 1),
                                Eigen::MatrixXd::Constant(1, 1, k)};
  CollocationOptions o = rest_to_rest(Eigen::VectorXd::Constant(1, q0), Eigen::VectorXd::Constant(1, qf), 0.0, t_end, 40);
  o.cost = CollocationCost::kTorque;
  o.tolerance = 1e-12;
  // eliminate the h^2 term, then the h^3 term
  const auto extrapolate = [](double coarse, double middle, double fine) {
    return (8.0 * (4.0 * fine - middle) / 3.0 - (4.0 * middle - coarse) / 3.0) / 7.0;
  };
  for (const CollocationHessian hessian : kBothHessians) {
    SCOPED_TRACE(mbgen::collocation_hessian_name(hessian));
    o.hessian = hessian;
    std::vector<CollocationResult> r;
    for (const int intervals : {40, 80, 160}) {
      o.intervals = intervals;
      r.push_back(mbgen::plan_collocation(pendulum, o));
      EXPECT_LT(r.back().constraint_violation, mbgen::tol::kCollocationConstraint);
      EXPECT_LT(recomputed_violation(pendulum, r.back()), mbgen::tol::kCollocationConstraint);
    }
    EXPECT_NEAR(extrapolate(r[0].objective, r[1].objective, r[2].objective), j_star,
                mbgen::tol::kCollocationKnownOptimum);
    EXPECT_GT(std::abs(r[2].objective - j_star), 100 * mbgen::tol::kCollocationKnownOptimum);  // extrapolation matters
    for (Eigen::Index i = 0; i < r[0].t.size(); ++i) {
      const double q_star = (basis(r[0].t[i]).row(0) * coef)(0);
      EXPECT_NEAR(extrapolate(r[0].q(i, 0), r[1].q(2 * i, 0), r[2].q(4 * i, 0)), q_star,
                  mbgen::tol::kCollocationKnownOptimum)
          << "node " << i;
    }
  }
}

// arm2 (gravity along -y, both hinges about +z) hanging at rest, q = (-90 deg, 0), to a
// rest with the upper arm 30 deg further round and the forearm still hanging (so the
// passive elbow carries no gravity moment at either end). Only the shoulder acts.
// Both Hessians, which must find the same plan.
TEST(Collocation, PassiveElbowOfArm2HasNoMomentAndObeysTheNumericDynamics) {
  const double d = M_PI / 180.0;
  CollocationOptions o = rest_to_rest(Eigen::Vector2d(-90 * d, 0.0), Eigen::Vector2d(-60 * d, -30 * d), 0.0, 1.5, 30);
  o.cost = CollocationCost::kTorque;
  o.passive = {1};
  const Arm2Dynamics dynamics;
  const mbgen::Model model = mbgen::load_model(mbgen::test::model_path("arm2.yaml"));
  std::vector<CollocationResult> plans;
  for (const CollocationHessian hessian : kBothHessians) {
    SCOPED_TRACE(mbgen::collocation_hessian_name(hessian));
    o.hessian = hessian;
    const CollocationResult r = mbgen::plan_collocation(dynamics, o);
    EXPECT_EQ(r.hessian, hessian);
    EXPECT_LT(max_abs(r.tau.col(1)), mbgen::tol::kCollocationConstraint);
    EXPECT_GT(max_abs(r.tau.col(0)), 1.0);  // the shoulder does the work
    EXPECT_LT(r.constraint_violation, mbgen::tol::kCollocationConstraint);
    for (Eigen::Index k = 0; k < r.t.size(); ++k) {
      const Eigen::VectorXd tau = mbgen::inverse_dynamics(model, Eigen::VectorXd(r.q.row(k).transpose()),
                                                          Eigen::VectorXd(r.qd.row(k).transpose()),
                                                          Eigen::VectorXd(r.qdd.row(k).transpose()));
      EXPECT_LT(max_abs(tau - r.tau.row(k).transpose()), mbgen::tol::kCollocationRnea) << "node " << k;
    }
    plans.push_back(r);
  }
  EXPECT_LT(max_abs(plans[0].q - plans[1].q), mbgen::tol::kCollocationHessiansAgree * (1.0 + max_abs(plans[1].q)));
  EXPECT_LT(max_abs(plans[0].tau - plans[1].tau), mbgen::tol::kCollocationHessiansAgree * (1.0 + max_abs(plans[1].tau)));
  EXPECT_NEAR(plans[0].objective, plans[1].objective, mbgen::tol::kCollocationHessiansCost * plans[1].objective);
}

// A random point of arm2's transcription (every cost, the energy cost in both forms): the
// planner's Jacobian entries and cost gradient against central differences of its own
// constraints and cost.
template <class Dynamics>
void expect_derivatives_match_central_differences(unsigned seed) {
  const Dynamics dynamics;
  mbgen::test::Rng rng(seed);
  CollocationOptions o = rest_to_rest(rng.vector(2, -1, 1), rng.vector(2, -1, 1), 0.1, 0.9, 4);
  o.acceleration_regularization = 0.3;
  o.torque_weight = Eigen::Vector2d(0.7, 1.9);
  for (const CostAndForm& cost : kEveryCost) {
    SCOPED_TRACE("cost " + cost_name(cost));
    o.cost = cost.cost;
    o.energy_form = cost.energy_form;
    const mbgen::CollocationTranscription<Dynamics> problem(dynamics, o);
    const int nv = problem.variable_count(), nc = problem.constraint_count();
    const Eigen::VectorXd x = rng.vector(nv, -2, 2);
    const auto jac = problem.jacobian_triplets(x.data());
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(nc, nv);
    for (std::size_t e = 0; e < jac.values.size(); ++e) dense(jac.rows[e], jac.cols[e]) += jac.values[e];
    Eigen::VectorXd grad(nv);
    problem.gradient(x.data(), grad.data());
    for (int j = 0; j < nv; ++j) {
      const double step = mbgen::tol::kJacobianFdStep * (1.0 + std::abs(x[j]));
      Eigen::VectorXd xp = x, xm = x, gp(nc), gm(nc);
      xp[j] += step;
      xm[j] -= step;
      problem.constraints(xp.data(), gp.data());
      problem.constraints(xm.data(), gm.data());
      const Eigen::VectorXd fd = (gp - gm) / (2 * step);
      for (int i = 0; i < nc; ++i)
        EXPECT_LT(std::abs(dense(i, j) - fd[i]), mbgen::tol::kJacobianFd * (1.0 + std::abs(fd[i])))
            << "row " << i << " column " << j;
      const double fd_grad = (problem.objective(xp.data()) - problem.objective(xm.data())) / (2 * step);
      EXPECT_LT(std::abs(grad[j] - fd_grad), mbgen::tol::kJacobianFd * (1.0 + std::abs(fd_grad)))
          << "gradient " << j;
    }
  }
}

TEST(Collocation, JacobianAndGradientMatchCentralDifferences) {
  expect_derivatives_match_central_differences<Arm2Dynamics>(5);
}

TEST(Collocation, AutoDiffDerivativesGiveTheSameCheckedJacobian) {
  expect_derivatives_match_central_differences<Arm2AutoDiffDynamics>(6);
}

// The split energy form on arm2 (N = 4, random guess): 2 n more variables (p+, p-, >= 0,
// no upper bound) and n more rows per node, the power rows met exactly by pack's
// p+- = max(+-tau qd, 0); p+- enter linearly, so the quasi-Newton Hessian leaves them out;
// power_smoothing plays no part.
TEST(Collocation, SplitEnergyFormAddsThePowersAndTheirRows) {
  mbgen::test::Rng rng(23);
  const Arm2Dynamics dynamics;
  const int n = arm2::kDof, nodes = 5;
  CollocationOptions o = rest_to_rest(rng.vector(n, -1, 1), rng.vector(n, -1, 1), 0.0, 1.0, nodes - 1);
  o.cost = CollocationCost::kEnergy;
  const mbgen::CollocationTranscription<Arm2Dynamics> smooth(dynamics, o);
  o.energy_form = mbgen::CollocationEnergyForm::kSplit;
  o.power_smoothing = 0.0;
  const mbgen::CollocationTranscription<Arm2Dynamics> split(dynamics, o);
  ASSERT_TRUE(split.split());
  EXPECT_FALSE(smooth.split());
  EXPECT_EQ(split.node_variables(), 6 * n);
  EXPECT_EQ(split.variable_count(), smooth.variable_count() + 2 * n * nodes);
  EXPECT_EQ(split.constraint_count(), smooth.constraint_count() + n * nodes);
  EXPECT_EQ(split.nonlinear_variables().size(), smooth.nonlinear_variables().size());

  mbgen::CollocationGuess guess{rng.vector(nodes * n, -1, 1).reshaped(nodes, n),
                                rng.vector(nodes * n, -2, 2).reshaped(nodes, n),
                                rng.vector(nodes * n, -5, 5).reshaped(nodes, n), Eigen::MatrixXd()};
  const Eigen::VectorXd x = split.pack(guess);
  Eigen::VectorXd g(split.constraint_count()), lower, upper;
  split.constraints(x.data(), g.data());
  split.bounds(lower, upper);
  const mbgen::CollocationGuess back = split.unpack(x);
  EXPECT_EQ(back.q, guess.q);
  for (int k = 0; k < nodes; ++k)
    for (int i = 0; i < n; ++i) {
      const double p = back.tau(k, i) * back.qd(k, i);
      const int plus = split.index(k, 4, i), minus = split.index(k, 5, i);
      EXPECT_EQ(x[plus] - x[minus], p) << "node " << k;
      EXPECT_EQ(std::min(x[plus], x[minus]), 0.0) << "node " << k;
      EXPECT_EQ(g[split.dynamics_row(k) + i], 0.0) << "node " << k;       // tau = ID
      EXPECT_EQ(g[split.dynamics_row(k) + n + i], 0.0) << "node " << k;   // power row
      EXPECT_EQ(lower[plus], 0.0);
      EXPECT_EQ(lower[minus], 0.0);
      EXPECT_GT(upper[plus], 1e19);
      EXPECT_GT(upper[minus], 1e19);
    }
}

// The double integrator from rest at 0 to rest at 1 in 1 s (N = 30, r = 0.1): it speeds up
// and slows down, so its power changes sign. The split form's optimum (both Hessians) meets
// the constraints and costs the absolute work recomputed from its nodes plus the
// regularization. The smooth integrand lies between |P| and |P| + eps, so on the same nodes
// the smooth optimum J(eps) lies between the split optimum J* and J* + n eps T: it must,
// and approach J* as eps goes from 0.1 to 0.01 (the gap falls about tenfold).
TEST(Collocation, SplitEnergyOptimumIsTheAbsoluteWorkAndTheLimitOfTheSmoothOnes) {
  const LinearDynamics dynamics = double_integrator(1);
  CollocationOptions o =
      rest_to_rest(Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 1.0), 0.0, 1.0, 30);
  o.cost = CollocationCost::kEnergy;
  o.acceleration_regularization = 0.1;
  o.tolerance = 1e-10;
  o.energy_form = mbgen::CollocationEnergyForm::kSplit;
  const auto regularization = [&](const CollocationResult& r) {
    const Eigen::VectorXd l = 0.5 * o.acceleration_regularization * r.qdd.rowwise().squaredNorm();
    double sum = 0.0;
    for (Eigen::Index k = 0; k + 1 < r.t.size(); ++k) sum += 0.5 * (r.t[k + 1] - r.t[k]) * (l[k] + l[k + 1]);
    return sum;
  };
  std::vector<CollocationResult> plans;
  for (const CollocationHessian hessian : kBothHessians) {
    SCOPED_TRACE(mbgen::collocation_hessian_name(hessian));
    o.hessian = hessian;
    const CollocationResult r = mbgen::plan_collocation(dynamics, o);
    EXPECT_EQ(r.status, "Solve_Succeeded");
    EXPECT_LT(r.constraint_violation, mbgen::tol::kCollocationConstraint);
    EXPECT_LT(recomputed_violation(dynamics, r), mbgen::tol::kCollocationConstraint);
    const Eigen::MatrixXd power = r.tau.cwiseProduct(r.qd);
    EXPECT_GT(power.maxCoeff(), 0.1);
    EXPECT_LT(power.minCoeff(), -0.1);
    ASSERT_EQ(r.power_positive.rows(), r.t.size());
    EXPECT_GE(r.power_positive.minCoeff(), 0.0);
    EXPECT_GE(r.power_negative.minCoeff(), 0.0);
    EXPECT_LT(max_abs(r.power_positive - r.power_negative - power), mbgen::tol::kCollocationConstraint);
    const double work = mbgen::absolute_work(r.t, r.tau, r.qd);
    EXPECT_NEAR(r.objective - regularization(r), work, mbgen::tol::kCollocationSplitWork * work);
    plans.push_back(r);
  }
  EXPECT_NEAR(plans[0].objective, plans[1].objective, mbgen::tol::kCollocationHessiansCost * plans[1].objective);

  const double j_star = plans[0].objective, span = o.t2 - o.t1;
  o.energy_form = mbgen::CollocationEnergyForm::kSmooth;
  o.hessian = CollocationHessian::kExact;
  std::vector<double> gap;
  for (const double eps : {0.1, 0.01}) {
    SCOPED_TRACE("eps " + std::to_string(eps));
    o.power_smoothing = eps;
    const CollocationResult r = mbgen::plan_collocation(dynamics, o);
    EXPECT_TRUE(r.power_positive.size() == 0 && r.power_negative.size() == 0);
    gap.push_back(r.objective - j_star);
    EXPECT_GT(gap.back(), -mbgen::tol::kCollocationHessiansCost * j_star);
    EXPECT_LT(gap.back(), eps * span);  // n = 1
  }
  EXPECT_LT(gap[1], 0.2 * gap[0]);
}

TEST(Collocation, ProgressIsReportedAndCanStopTheSolve) {
  const LinearDynamics dynamics = double_integrator(2);
  CollocationOptions o = rest_to_rest(Eigen::Vector2d(0, 1), Eigen::Vector2d(1, -1), 0.0, 1.0, 10);
  o.cost = CollocationCost::kTorque;
  std::vector<int> seen;
  o.progress = [&](const mbgen::CollocationProgress& p) {
    seen.push_back(p.iteration);
    return p.iteration < 1;
  };
  try {
    mbgen::plan_collocation(dynamics, o);
    ADD_FAILURE() << "the callback's false did not stop Ipopt";
  } catch (const mbgen::CollocationError& e) {
    EXPECT_EQ(e.status(), "User_Requested_Stop");
    EXPECT_NE(std::string(e.what()).find("User_Requested_Stop"), std::string::npos) << e.what();
    EXPECT_EQ(e.last_iterate().q.rows(), 11);
  }
  EXPECT_EQ(seen, (std::vector<int>{0, 1}));
}

TEST(Collocation, IpoptFailureCarriesItsStatus) {
  const LinearDynamics dynamics = double_integrator(2);
  CollocationOptions o = rest_to_rest(Eigen::Vector2d(0, 1), Eigen::Vector2d(1, -1), 0.0, 1.0, 10);
  o.cost = CollocationCost::kTorque;
  o.max_iterations = 0;
  try {
    mbgen::plan_collocation(dynamics, o);
    ADD_FAILURE() << "no error with max_iterations = 0";
  } catch (const mbgen::CollocationError& e) {
    EXPECT_EQ(e.status(), "Maximum_Iterations_Exceeded");
    EXPECT_NE(std::string(e.what()).find("Maximum_Iterations_Exceeded"), std::string::npos) << e.what();
  }
}

TEST(Collocation, BadOptionsAreRejected) {
  const LinearDynamics dynamics = double_integrator(2);
  const CollocationOptions good = rest_to_rest(Eigen::Vector2d(0, 1), Eigen::Vector2d(1, -1), 0.0, 1.0, 10);
  const auto expect_rejected = [&](CollocationOptions o, const std::string& message) {
    try {
      mbgen::plan_collocation(dynamics, o);
      ADD_FAILURE() << "accepted: " << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  CollocationOptions o = good;
  o.t2 = o.t1;
  expect_rejected(o, "t2 > t1");
  o = good;
  o.intervals = 0;
  expect_rejected(o, "at least 1 interval");
  o = good;
  o.qd2 = Eigen::VectorXd::Zero(3);
  expect_rejected(o, "boundary states must all have 2 entries");
  o = good;
  o.passive = {2};
  expect_rejected(o, "passive coordinate 2");
  o = good;
  o.q_lower = Eigen::Vector2d(0.5, -2);
  o.q_upper = Eigen::Vector2d(2, 2);
  expect_rejected(o, "coordinate 0: a boundary position lies outside");
  o = good;
  o.tau_limit = Eigen::Vector2d(1, 0);
  expect_rejected(o, "coordinate 1: tau_limit must be > 0");
  o = good;
  o.cost = CollocationCost::kEnergy;
  o.power_smoothing = 0.0;
  expect_rejected(o, "power_smoothing");
  o = good;
  o.ipopt_strings["no_such_option"] = "x";
  expect_rejected(o, "Ipopt option no_such_option");
}

}  // namespace
