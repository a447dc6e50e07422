// Direct collocation (collocation.hpp) against closed forms: the LQ cubic of the
// double integrator (second-order convergence), the Euler-Lagrange optimum of a
// linearised pendulum; the constraints at the solution; a passive joint of the
// generated arm2 checked with the numeric RNEA; each with the exact and the
// limited-memory Hessian, which must agree; the planner's Jacobian and gradient
// against central differences of its own functions, its exact Hessian against
// central differences of its exact Lagrangian gradient; errors.
#include <mbgen/collocation.hpp>
#include <mbgen/rnea.hpp>

#include "model_io.hpp"
#include "paths.hpp"
#include "test_models.hpp"
#include "tolerances.hpp"

#include "arm2.hpp"
#include "arm3d.hpp"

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

constexpr CollocationHessian kBothHessians[] = {CollocationHessian::kExact, CollocationHessian::kLimitedMemory};

// tau = A qdd + D qd + K q: linear dynamics, so every derivative is a constant matrix.
struct LinearDynamics {
  Eigen::MatrixXd a, d, k;
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
    return a * qdd + d * qd + k * q;
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd&) const { return a; }
  void inverse_dynamics_derivatives(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                    Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_dqd) const {
    dtau_dq = k;
    dtau_dqd = d;
  }
  // linear dynamics: every second derivative is zero
  Eigen::MatrixXd inverse_dynamics_hessian(const Eigen::VectorXd& q, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                           const Eigen::VectorXd&) const {
    return Eigen::MatrixXd::Zero(3 * q.size(), 3 * q.size());
  }
};

// An adapter without inverse_dynamics_hessian, as written before the exact Hessian.
template <class Dynamics>
struct WithoutHessian {
  Dynamics dynamics;
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
    return dynamics.inverse_dynamics(q, qd, qdd);
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const { return dynamics.mass_matrix(q); }
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_dqd) const {
    dynamics.inverse_dynamics_derivatives(q, qd, qdd, dtau_dq, dtau_dqd);
  }
};
static_assert(mbgen::kHasInverseDynamicsHessian<LinearDynamics>);
static_assert(!mbgen::kHasInverseDynamicsHessian<WithoutHessian<LinearDynamics>>);

LinearDynamics double_integrator(int n) {
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(n, n);
  return {Eigen::MatrixXd::Identity(n, n), zero, zero};
}

namespace arm2 = mbgen::models::arm2;

// The generated arm2 header as a planner adapter, with its emitted derivatives.
struct Arm2Dynamics {
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
    return arm2::inverse_dynamics(q, qd, qdd);
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const { return arm2::mass_matrix(q); }
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_dqd) const {
    const auto d = arm2::inverse_dynamics_derivatives(q, qd, qdd);
    dtau_dq = d.dtau_dq;
    dtau_dqd = d.dtau_dqd;
  }
  Eigen::MatrixXd inverse_dynamics_hessian(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Eigen::VectorXd& qdd, const Eigen::VectorXd& lambda) const {
    return mbgen::autodiff_inverse_dynamics_hessian<arm2::kDof>(
        [](const auto& a, const auto& b, const auto& c) { return arm2::inverse_dynamics_derivatives(a, b, c); },
        [](const auto& a) { return arm2::mass_matrix(a); }, q, qd, qdd, lambda);
  }
};

namespace arm3d = mbgen::models::arm3d;

// The generated 4-dof 3D arm, whose Hessian has no structural zeros inside its blocks
// (arm2's tau does not depend on the shoulder angle).
struct Arm3dDynamics {
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
    return arm3d::inverse_dynamics(q, qd, qdd);
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const { return arm3d::mass_matrix(q); }
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_dqd) const {
    const auto d = arm3d::inverse_dynamics_derivatives(q, qd, qdd);
    dtau_dq = d.dtau_dq;
    dtau_dqd = d.dtau_dqd;
  }
  Eigen::MatrixXd inverse_dynamics_hessian(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Eigen::VectorXd& qdd, const Eigen::VectorXd& lambda) const {
    return mbgen::autodiff_inverse_dynamics_hessian<arm3d::kDof>(
        [](const auto& a, const auto& b, const auto& c) { return arm3d::inverse_dynamics_derivatives(a, b, c); },
        [](const auto& a) { return arm3d::mass_matrix(a); }, q, qd, qdd, lambda);
  }
};

// The same with the derivatives by automatic differentiation through the emitted
// inverse_dynamics (autodiff_inverse_dynamics_derivatives).
struct Arm2AutoDiffDynamics : Arm2Dynamics {
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_dqd) const {
    mbgen::autodiff_inverse_dynamics_derivatives<arm2::kDof>(
        [](const auto& a, const auto& b, const auto& c) { return arm2::inverse_dynamics(a, b, c); }, q, qd, qdd, dtau_dq,
        dtau_dqd);
  }
};

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// The defects and the dynamics of a solution, recomputed here from its node values.
template <class Dynamics>
double recomputed_violation(const Dynamics& dynamics, const CollocationResult& r) {
  double worst = 0.0;
  const Eigen::Index nodes = r.t.size();
  for (Eigen::Index k = 0; k < nodes; ++k) {
    const Eigen::VectorXd tau = dynamics.inverse_dynamics(r.q.row(k).transpose(), r.qd.row(k).transpose(),
                                                          r.qdd.row(k).transpose());
    worst = std::max(worst, max_abs(tau - r.tau.row(k).transpose()));
    if (k + 1 == nodes) break;
    const double h = r.t[k + 1] - r.t[k];
    worst = std::max(worst, max_abs(r.q.row(k + 1) - r.q.row(k) - 0.5 * h * (r.qd.row(k) + r.qd.row(k + 1))));
    worst = std::max(worst, max_abs(r.qd.row(k + 1) - r.qd.row(k) - 0.5 * h * (r.qdd.row(k) + r.qdd.row(k + 1))));
  }
  return worst;
}

CollocationOptions rest_to_rest(const Eigen::VectorXd& q1, const Eigen::VectorXd& q2, double t1, double t2, int n) {
  CollocationOptions o;
  o.t1 = t1;
  o.t2 = t2;
  o.intervals = n;
  o.q1 = q1;
  o.q2 = q2;
  o.qd1 = o.qd2 = Eigen::VectorXd::Zero(q1.size());
  return o;
}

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

// A random point of arm2's transcription (every cost): the planner's Jacobian entries
// and cost gradient against central differences of its own constraints and cost.
template <class Dynamics>
void expect_derivatives_match_central_differences(unsigned seed) {
  const Dynamics dynamics;
  mbgen::test::Rng rng(seed);
  CollocationOptions o = rest_to_rest(rng.vector(2, -1, 1), rng.vector(2, -1, 1), 0.1, 0.9, 4);
  o.acceleration_regularization = 0.3;
  o.torque_weight = Eigen::Vector2d(0.7, 1.9);
  for (const CollocationCost cost : {CollocationCost::kAcceleration, CollocationCost::kTorque, CollocationCost::kEnergy}) {
    o.cost = cost;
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
          << "gradient " << j << " cost " << static_cast<int>(cost);
    }
  }
}

TEST(Collocation, JacobianAndGradientMatchCentralDifferences) {
  expect_derivatives_match_central_differences<Arm2Dynamics>(5);
}

TEST(Collocation, AutoDiffDerivativesGiveTheSameCheckedJacobian) {
  expect_derivatives_match_central_differences<Arm2AutoDiffDynamics>(6);
}

// A random point of a transcription with random multipliers (every cost, one torque
// weight 0): the exact Hessian of the Lagrangian sigma f + lambda^T g against central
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
  for (const CollocationCost cost : {CollocationCost::kAcceleration, CollocationCost::kTorque, CollocationCost::kEnergy}) {
    SCOPED_TRACE("cost " + std::to_string(static_cast<int>(cost)));
    o.cost = cost;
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
      EXPECT_EQ(r / (4 * dof), c / (4 * dof)) << "entry " << e << " couples two nodes";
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
