// Constraint terms and constrained solvers: B = dPhi/dq and Bdot qd by finite
// differences (numeric runtime and symbolic Program alike), symbolic against
// numeric, the orthogonal-complement and augmented methods against each other
// and against the equations they solve, and clear failures for a rank-deficient B.
#include "constraints.hpp"
#include "evaluator.hpp"
#include "kinematics.hpp"
#include "newton_euler.hpp"
#include "program.hpp"
#include "sym_model.hpp"
#include "test_models.hpp"
#include "tolerances.hpp"

#include <mbgen/constrained.hpp>
#include <mbgen/constraint_set.hpp>
#include <mbgen/rnea.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace {

using mbgen::ConstraintRow;
using mbgen::ConstraintSet;
using mbgen::RowKind;

ConstraintRow point_row(RowKind kind, int body, const Eigen::Vector3d& point, const Eigen::Vector3d& dir,
                        std::vector<double> target, bool body_fixed = false) {
  ConstraintRow r;
  r.label = "row";
  r.kind = kind;
  r.body = body;
  r.point = point;
  r.direction = dir.normalized();
  r.body_fixed_direction = body_fixed;
  r.target.coefficients = std::move(target);
  return r;
}

ConstraintRow weight_row(RowKind kind, std::vector<std::pair<int, double>> w, std::vector<double> target) {
  ConstraintRow r;
  r.label = "row";
  r.kind = kind;
  r.weights = std::move(w);
  r.target.coefficients = std::move(target);
  return r;
}

/// One row of every kind on a random 3D tree (rheonomic targets included).
ConstraintSet every_kind(const mbgen::Model& model) {
  const int last = static_cast<int>(model.bodies.size()) - 1;
  ConstraintSet set;
  set.rows.push_back(point_row(RowKind::kPointProjection, last, {0.1, -0.2, 0.3}, {1, 2, -1}, {0.2, 0.5, -0.3}));
  set.rows.push_back(point_row(RowKind::kPointProjection, last / 2 + 1, {0.0, 0.2, 0.1}, {0, 0, 1}, {0.1}));
  set.rows.push_back(weight_row(RowKind::kCoordinates, {{0, 1.0}, {1, -0.5}}, {0.0, 0.1, 0.2, 0.3}));
  set.rows.push_back(point_row(RowKind::kPointVelocity, last, {0.2, 0.1, 0.0}, {0, 1, 1}, {0.3, 1.0}, true));
  set.rows.push_back(point_row(RowKind::kPointVelocity, last - 1, {0.0, 0.0, 0.2}, {1, 0, 0}, {0.0}));
  set.rows.push_back(weight_row(RowKind::kRates, {{0, 1.0}, {2, 1.0}}, {0.5, -0.2}));
  return set;
}

TEST(Polynomial, ValueAndDerivatives) {
  // s = 1 + 2 t - 3 t^2 + 4 t^3: s(2) = 1 + 4 - 12 + 32, s' = 2 - 6 t + 12 t^2, s'' = -6 + 24 t
  const mbgen::Polynomial p{{1, 2, -3, 4}};
  EXPECT_DOUBLE_EQ(p(2.0), 25.0);
  EXPECT_DOUBLE_EQ(p.derivative(2.0, 1), 38.0);
  EXPECT_DOUBLE_EQ(p.derivative(2.0, 2), 42.0);
  EXPECT_DOUBLE_EQ(p.derivative(2.0, 4), 0.0);
  EXPECT_FALSE(p.constant());
  EXPECT_TRUE(mbgen::Polynomial{{0.5}}.constant());
  EXPECT_DOUBLE_EQ(mbgen::Polynomial{}(3.0), 0.0);
}

TEST(ConstraintTerms, JacobianBiasAndTimeTermsMatchFiniteDifferences) {
  const mbgen::Model model = mbgen::test::random_tree(11, 6);
  const ConstraintSet set = every_kind(model);
  mbgen::test::Rng rng(5);
  const int n = model.dof();
  const double h = mbgen::tol::kFdStep;
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = rng.vector(n, -1, 1), qd = rng.vector(n, -1, 1);
    const double t = rng.uniform(0, 1);
    const mbgen::ConstraintTerms k = mbgen::constraint_terms(model, set, q, qd, t);
    auto terms = [&](const Eigen::VectorXd& qq, double tt) { return mbgen::constraint_terms(model, set, qq, qd, tt); };
    for (int r = 0; r < set.size(); ++r) {
      if (!k.holonomic[static_cast<std::size_t>(r)]) continue;
      for (int i = 0; i < n; ++i) {
        const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i) * h;
        const double fd = (terms(q + e, t).phi[r] - terms(q - e, t).phi[r]) / (2 * h);
        EXPECT_NEAR(k.B(r, i), fd, mbgen::tol::kFiniteDiff) << "row " << r << " B(:," << i << ")";
      }
      const double phi_t = (terms(q, t + h).phi[r] - terms(q, t - h).phi[r]) / (2 * h);
      EXPECT_NEAR(k.phi_t[r], phi_t, mbgen::tol::kFiniteDiff) << "row " << r;
      const double phi_tt = (terms(q, t + h).phi_t[r] - terms(q, t - h).phi_t[r]) / (2 * h);
      EXPECT_NEAR(k.phi_tt[r], phi_tt, mbgen::tol::kFiniteDiff) << "row " << r;
    }
    // along q(s) = q + qd s (qdd = 0): d/ds [B(q(s)) qd] = Bdot qd
    const Eigen::VectorXd fd_bias = (terms(q + h * qd, t).B * qd - terms(q - h * qd, t).B * qd) / (2 * h);
    for (int r = 0; r < set.size(); ++r) EXPECT_NEAR(k.bias[r], fd_bias[r], mbgen::tol::kFiniteDiff) << "row " << r;
  }
}

TEST(ConstraintTerms, PointMotionMatchesTheReference) {
  const mbgen::Model model = mbgen::test::random_tree(3, 7);
  mbgen::test::Rng rng(9);
  const Eigen::VectorXd q = rng.vector(model.dof(), -1, 1), qd = rng.vector(model.dof(), -1, 1);
  const int body = static_cast<int>(model.bodies.size()) - 1;
  const Eigen::Vector3d p(0.1, 0.2, -0.1);
  const mbgen::PointMotion m = mbgen::point_motion(model, q, qd, body, p);
  const Eigen::Vector3d x = mbgen::body_poses(model, q)[static_cast<std::size_t>(body)] * p;
  EXPECT_LT((m.position - x).norm(), mbgen::tol::kExact);
  EXPECT_LT((m.velocity - m.jacobian * qd).norm(), mbgen::tol::kExact * (1 + m.velocity.norm()));
}

TEST(SymbolicConstraints, MatchFiniteDifferencesAndTheNumericTerms) {
  const mbgen::Model model = mbgen::test::random_tree(21, 5);
  const ConstraintSet set = every_kind(model);
  const mbgen::SymModel sm(model, mbgen::ParamMode::kNumeric);
  mbgen::Program program;
  const auto frames = mbgen::joint_frames(sm, program);
  const mbgen::Kinematics kin = mbgen::derive_kinematics(sm, frames, program, mbgen::KinematicsOrder::kVelocity);
  const GiNaC::realsymbol t("t");
  const mbgen::SymConstraints c = mbgen::derive_constraints(sm, kin, program, set, t);
  const int n = model.dof(), m = set.size();
  ASSERT_EQ(c.jacobian.size(), static_cast<std::size_t>(m * n));

  std::vector<GiNaC::ex> out;
  for (const auto* v : {&c.phi, &c.jacobian, &c.bias, &c.phi_t, &c.phi_tt}) out.insert(out.end(), v->begin(), v->end());
  auto eval = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double tt) {
    mbgen::ValueMap values;
    for (int i = 0; i < n; ++i) {
      values[sm.q[static_cast<std::size_t>(i)]] = q[i];
      values[sm.qd[static_cast<std::size_t>(i)]] = qd[i];
    }
    values[t] = tt;
    return mbgen::evaluate(program, out, values);
  };
  const std::size_t at_b = static_cast<std::size_t>(m), at_bias = at_b + static_cast<std::size_t>(m * n),
                    at_t = at_bias + static_cast<std::size_t>(m), at_tt = at_t + static_cast<std::size_t>(m);

  mbgen::test::Rng rng(4);
  const Eigen::VectorXd q = rng.vector(n, -1, 1), qd = rng.vector(n, -1, 1);
  const double t0 = 0.4, h = mbgen::tol::kFdStep;
  const std::vector<double> x = eval(q, qd, t0);
  const mbgen::ConstraintTerms k = mbgen::constraint_terms(model, set, q, qd, t0);
  for (int r = 0; r < m; ++r) {
    const auto ru = static_cast<std::size_t>(r);
    EXPECT_NEAR(x[ru], k.phi[r], mbgen::tol::kSymbolicVsReference * (1 + std::abs(k.phi[r]))) << "phi " << r;
    EXPECT_NEAR(x[at_bias + ru], k.bias[r], mbgen::tol::kSymbolicVsReference * (1 + std::abs(k.bias[r]))) << r;
    EXPECT_NEAR(x[at_t + ru], k.phi_t[r], mbgen::tol::kSymbolicVsReference) << "phi_t " << r;
    EXPECT_NEAR(x[at_tt + ru], k.phi_tt[r], mbgen::tol::kSymbolicVsReference) << "phi_tt " << r;
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(x[at_b + ru * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)], k.B(r, i),
                  mbgen::tol::kSymbolicVsReference * (1 + std::abs(k.B(r, i))))
          << "B " << r << "," << i;
  }
  // the symbolic B and Bdot qd are the derivatives of the symbolic Phi and B qd
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i) * h;
    const std::vector<double> xp = eval(q + e, qd, t0), xm = eval(q - e, qd, t0);
    for (int r = 0; r < m; ++r) {
      if (!set.rows[static_cast<std::size_t>(r)].holonomic()) continue;
      const auto ru = static_cast<std::size_t>(r);
      EXPECT_NEAR(x[at_b + ru * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)],
                  (xp[ru] - xm[ru]) / (2 * h), mbgen::tol::kFiniteDiff);
    }
  }
  const std::vector<double> xp = eval(q + h * qd, qd, t0), xm = eval(q - h * qd, qd, t0);
  for (int r = 0; r < m; ++r) {
    double bp = 0, bm = 0;
    for (int i = 0; i < n; ++i) {
      const std::size_t at = at_b + static_cast<std::size_t>(r * n + i);
      bp += xp[at] * qd[i];
      bm += xm[at] * qd[i];
    }
    EXPECT_NEAR(x[at_bias + static_cast<std::size_t>(r)], (bp - bm) / (2 * h), mbgen::tol::kFiniteDiff) << r;
  }
}

/// M of a random tree, f and a random full-rank B with m rows.
struct System {
  Eigen::MatrixXd M, B;
  Eigen::VectorXd f, gamma;
};

System random_system(unsigned seed, int m) {
  const mbgen::Model model = mbgen::test::random_tree(seed, 8);
  mbgen::test::Rng rng(seed);
  const int n = model.dof();
  System s;
  s.M = mbgen::mass_matrix(model, rng.vector(n, -1, 1));
  s.f = rng.vector(n, -10, 10);
  s.B = Eigen::MatrixXd(m, n);
  for (int r = 0; r < m; ++r) s.B.row(r) = rng.vector(n, -1, 1).transpose();
  s.gamma = rng.vector(m, -2, 2);
  return s;
}

TEST(ConstrainedSolvers, MethodsAgreeAndSolveTheirEquations) {
  for (int m : {0, 1, 3, 5}) {
    const System s = random_system(30 + static_cast<unsigned>(m), m);
    const int n = static_cast<int>(s.M.rows());
    ASSERT_LE(m, n);
    const mbgen::ConstrainedSolution a = mbgen::solve_orthogonal_complement(s.M, s.f, s.B, s.gamma);
    const mbgen::ConstrainedSolution b = mbgen::solve_augmented(s.M, s.f, s.B, s.gamma);
    ASSERT_TRUE(a.ok()) << a.message;
    ASSERT_TRUE(b.ok()) << b.message;
    EXPECT_EQ(a.rank, m);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(a.qdd[i], b.qdd[i], mbgen::tol::kMethodAgreement * (1 + std::abs(b.qdd[i])));
    for (int r = 0; r < m; ++r)
      EXPECT_NEAR(a.lambda[r], b.lambda[r], mbgen::tol::kMethodAgreement * (1 + std::abs(b.lambda[r])));
    // M qdd = f + B^T lambda, B qdd = gamma
    EXPECT_LT((s.M * a.qdd - s.f - s.B.transpose() * a.lambda).norm(), mbgen::tol::kMethodAgreement * (1 + s.f.norm()));
    EXPECT_LT((s.B * a.qdd - s.gamma).norm(), mbgen::tol::kMethodAgreement * (1 + s.gamma.norm()));
    const mbgen::OrthogonalComplement c = mbgen::orthogonal_complement(s.B);
    EXPECT_EQ(c.T.cols(), n - m);
    EXPECT_LT((s.B * c.T).norm(), mbgen::tol::kExact);
    EXPECT_LT((c.T.transpose() * c.T - Eigen::MatrixXd::Identity(n - m, n - m)).norm(), mbgen::tol::kExact);
  }
}

TEST(ConstrainedSolvers, RankDeficientBIsReported) {
  System s = random_system(40, 3);
  s.B.row(2) = 2.0 * s.B.row(0) - s.B.row(1);  // dependent rows
  for (const auto method : {mbgen::ConstrainedMethod::kOrthogonalComplement, mbgen::ConstrainedMethod::kAugmented}) {
    const mbgen::ConstrainedSolution r = mbgen::solve_constrained(method, s.M, s.f, s.B, s.gamma);
    EXPECT_EQ(r.status, mbgen::ConstrainedStatus::kRankDeficient);
    EXPECT_EQ(r.rank, 2);
    EXPECT_NE(r.message.find("rank 2 < 3"), std::string::npos) << r.message;
  }
  // more rows than coordinates
  const System big = random_system(41, 1);
  const Eigen::MatrixXd tall = Eigen::MatrixXd::Random(big.M.rows() + 1, big.M.rows());
  EXPECT_EQ(mbgen::solve_augmented(big.M, big.f, tall, Eigen::VectorXd::Zero(tall.rows())).status,
            mbgen::ConstrainedStatus::kRankDeficient);
  // NaN in, a status out (never a NaN result)
  System bad = random_system(42, 2);
  bad.f[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(mbgen::solve_orthogonal_complement(bad.M, bad.f, bad.B, bad.gamma).status,
            mbgen::ConstrainedStatus::kNonFinite);
  // a singular M
  System flat = random_system(43, 1);
  flat.M.setZero();
  EXPECT_EQ(mbgen::solve_augmented(flat.M, flat.f, flat.B, flat.gamma).status, mbgen::ConstrainedStatus::kSingular);
}

TEST(ConstrainedSolvers, FixedPointOnAPlanarChainIsRankDeficient) {
  // the z row of a fixed point is identically zero for a chain in the x-y plane
  const mbgen::Model model = mbgen::test::planar_chain(2, 4);
  ConstraintSet set;
  for (int axis = 0; axis < 3; ++axis)
    set.rows.push_back(point_row(RowKind::kPointProjection, 4, {0.2, 0, 0}, Eigen::Vector3d::Unit(axis), {0.0}));
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(4, 0.3), qd = Eigen::VectorXd::Zero(4);
  const mbgen::ConstraintTerms k = mbgen::constraint_terms(model, set, q, qd, 0.0);
  const mbgen::ConstrainedSolution r =
      mbgen::solve_orthogonal_complement(mbgen::mass_matrix(model, q), Eigen::VectorXd::Zero(4), k.B,
                                         Eigen::VectorXd::Zero(3));
  EXPECT_EQ(r.status, mbgen::ConstrainedStatus::kRankDeficient);
  EXPECT_EQ(r.rank, 2);
}

}  // namespace
