// The emitted constraint terms (`mbgen generate --constraints`) against the
// numeric ones of runtime/mbgen/constraint_set.hpp: the shipped
// generated/chain3_constrained (the report's chain with its line constraint)
// and arm3d with an element of every kind, generated at build time
// (arm3d_every_kind, tests/CMakeLists.txt). At seeded random states Phi, B,
// Bdot qd, Phi_t and Phi_tt agree to round-off; B, Bdot qd and the time terms
// are also the central differences of the emitted Phi, B qd and Phi_t; and the
// constrained solvers fed by the emitted functions give the qdd and lambda of
// the numeric route.
#include "constraint_io.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "test_models.hpp"
#include "tolerances.hpp"

#include "arm3d_every_kind.hpp"
#include "chain3_constrained.hpp"

#include <mbgen/constrained.hpp>
#include <mbgen/constraint_set.hpp>
#include <mbgen/simulate.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <type_traits>

namespace {

namespace chain3 = mbgen::models::chain3_constrained;
namespace every = mbgen::models::arm3d_every_kind;

const std::string kSource = mbgen::test::kSourceDir.string();

/// The emitted constraint functions of one model, instantiated for double.
template <int N, int M>
struct Emitted {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Rows = Eigen::Matrix<double, M, 1>;
  Rows (*phi)(const Vec&, const double&);
  Eigen::Matrix<double, M, N> (*jacobian)(const Vec&);
  Rows (*bias)(const Vec&, const Vec&);
  Rows (*phi_t)(const double&);
  Rows (*phi_tt)(const double&);
  std::array<const char*, M> names;
  std::array<bool, M> holonomic;
};

const Emitted<chain3::kDof, chain3::kConstraints> kChain3{
    [](const auto& q, const double& t) { return chain3::constraint_phi(q, t); },
    [](const auto& q) { return chain3::constraint_jacobian(q); },
    [](const auto& q, const auto& qd) { return chain3::constraint_bias(q, qd); },
    &chain3::constraint_phi_t<double>, &chain3::constraint_phi_tt<double>, chain3::kConstraintNames,
    chain3::kConstraintHolonomic};

const Emitted<every::kDof, every::kConstraints> kEvery{
    [](const auto& q, const double& t) { return every::constraint_phi(q, t); },
    [](const auto& q) { return every::constraint_jacobian(q); },
    [](const auto& q, const auto& qd) { return every::constraint_bias(q, qd); },
    &every::constraint_phi_t<double>, &every::constraint_phi_tt<double>, every::kConstraintNames,
    every::kConstraintHolonomic};

struct Loaded {
  mbgen::Model model;
  mbgen::ConstraintFile file;
};

Loaded load(const std::string& model, const std::string& constraints) {
  Loaded l{mbgen::load_model(kSource + "/" + model), {}};
  l.file = mbgen::load_constraints(kSource + "/" + constraints, l.model);
  return l;
}

/// Largest |a - b| / (1 + |b|) over the entries.
double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.size() == 0) return 0.0;
  return ((a - b).array().abs() / (1.0 + b.array().abs())).maxCoeff();
}

/// Rows and labels as in the constraints file, then the five terms at random
/// states against constraint_terms; the worst relative difference per term.
template <int N, int M>
void expect_numeric_terms(const Emitted<N, M>& e, const Loaded& l, unsigned seed) {
  const mbgen::ConstraintSet& set = l.file.constraints;
  ASSERT_EQ(l.model.dof(), N);
  ASSERT_EQ(set.size(), M);
  for (int r = 0; r < M; ++r) {
    const mbgen::ConstraintRow& row = set.rows[static_cast<std::size_t>(r)];
    EXPECT_EQ(e.names[static_cast<std::size_t>(r)], row.label);
    EXPECT_EQ(e.holonomic[static_cast<std::size_t>(r)], row.holonomic()) << row.label;
  }
  mbgen::test::Rng rng(seed);
  std::array<double, 5> worst{};
  const char* const kTerms[5] = {"phi", "B", "Bdot qd", "phi_t", "phi_tt"};
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = rng.vector(N, -2, 2), qd = rng.vector(N, -2, 2);
    const double t = rng.uniform(-1, 2);
    const typename Emitted<N, M>::Vec qv(q), qdv(qd);
    const mbgen::ConstraintTerms k = mbgen::constraint_terms(l.model, set, q, qd, t);
    const std::array<double, 5> d{relative_difference(e.phi(qv, t), k.phi), relative_difference(e.jacobian(qv), k.B),
                                  relative_difference(e.bias(qv, qdv), k.bias),
                                  relative_difference(e.phi_t(t), k.phi_t), relative_difference(e.phi_tt(t), k.phi_tt)};
    for (std::size_t i = 0; i < d.size(); ++i) worst[i] = std::max(worst[i], d[i]);
  }
  std::string measured;
  for (std::size_t i = 0; i < worst.size(); ++i) {
    EXPECT_LT(worst[i], mbgen::tol::kSymbolicVsReference) << kTerms[i];
    std::ostringstream text;
    text << (i ? ", " : "") << kTerms[i] << " " << std::setprecision(2) << worst[i];
    measured += text.str();
  }
  std::cout << l.model.name << ": emitted vs numeric, worst relative difference: " << measured << "\n";
  ::testing::Test::RecordProperty("worst_relative_difference", measured);
}

/// B = dPhi/dq (holonomic rows), Bdot qd = d/ds [B(q + s qd) qd], Phi_t = dPhi/dt
/// (holonomic rows) and Phi_tt = dPhi_t/dt, all by central differences of the
/// emitted functions themselves.
template <int N, int M>
void expect_derivatives(const Emitted<N, M>& e, unsigned seed) {
  using Vec = typename Emitted<N, M>::Vec;
  mbgen::test::Rng rng(seed);
  const double h = mbgen::tol::kFdStep, tol = mbgen::tol::kFiniteDiff;
  double worst_bias = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    const Vec q(rng.vector(N, -2, 2)), qd(rng.vector(N, -2, 2));
    const double t = rng.uniform(-1, 2);
    const Eigen::Matrix<double, M, N> B = e.jacobian(q);
    const Eigen::Matrix<double, M, 1> bias = e.bias(q, qd), phi_t = e.phi_t(t), phi_tt = e.phi_tt(t);
    const Eigen::Matrix<double, M, 1> fd_bias = (e.jacobian(q + h * qd) * qd - e.jacobian(q - h * qd) * qd) / (2 * h);
    const Eigen::Matrix<double, M, 1> fd_phi_t = (e.phi(q, t + h) - e.phi(q, t - h)) / (2 * h);
    const Eigen::Matrix<double, M, 1> fd_phi_tt = (e.phi_t(t + h) - e.phi_t(t - h)) / (2 * h);
    for (int r = 0; r < M; ++r) {
      EXPECT_NEAR(bias[r], fd_bias[r], tol * (1 + std::abs(bias[r]))) << e.names[static_cast<std::size_t>(r)];
      worst_bias = std::max(worst_bias, std::abs(bias[r] - fd_bias[r]) / (1 + std::abs(bias[r])));
      EXPECT_NEAR(phi_tt[r], fd_phi_tt[r], tol * (1 + std::abs(phi_tt[r]))) << e.names[static_cast<std::size_t>(r)];
      if (!e.holonomic[static_cast<std::size_t>(r)]) continue;
      EXPECT_NEAR(phi_t[r], fd_phi_t[r], tol * (1 + std::abs(phi_t[r]))) << e.names[static_cast<std::size_t>(r)];
      for (int i = 0; i < N; ++i) {
        const Vec step = Vec::Unit(i) * h;
        const double fd = (e.phi(q + step, t)[r] - e.phi(q - step, t)[r]) / (2 * h);
        EXPECT_NEAR(B(r, i), fd, tol * (1 + std::abs(B(r, i)))) << e.names[static_cast<std::size_t>(r)] << ", q" << i;
      }
    }
  }
  std::cout << "Bdot qd vs central difference of B qd along qd: worst relative difference " << worst_bias << "\n";
}

TEST(GeneratedConstraints, Chain3MatchesTheNumericTerms) {
  static_assert(chain3::kConstraints == 2);
  expect_numeric_terms(kChain3, load("models/chain3_constrained.yaml", "models/chain3_line.constraints.yaml"), 1);
}

TEST(GeneratedConstraints, EveryKindMatchesTheNumericTerms) {
  static_assert(every::kConstraints == 11);
  expect_numeric_terms(kEvery, load("models/arm3d.urdf", "tests/models/arm3d_every_kind.constraints.yaml"), 2);
}

TEST(GeneratedConstraints, Chain3TermsAreDerivativesOfEachOther) { expect_derivatives(kChain3, 3); }

TEST(GeneratedConstraints, EveryKindTermsAreDerivativesOfEachOther) { expect_derivatives(kEvery, 4); }

TEST(GeneratedConstraints, Chain3SolversFedByTheEmittedFunctionsMatchTheNumericRoute) {
  // near the constraints file's initial state, where B has full rank
  const Loaded l = load("models/chain3_constrained.yaml", "models/chain3_line.constraints.yaml");
  using Vec = Eigen::Matrix<double, chain3::kDof, 1>;
  const Vec q0(l.file.q0.at("hip"), l.file.q0.at("knee"), l.file.q0.at("ankle"));
  mbgen::test::Rng rng(5);
  double worst = 0.0;
  for (const auto method : {mbgen::ConstrainedMethod::kOrthogonalComplement, mbgen::ConstrainedMethod::kAugmented}) {
    for (int trial = 0; trial < 10; ++trial) {
      const Vec q = q0 + Vec(rng.vector(chain3::kDof, -0.2, 0.2)), qd(rng.vector(chain3::kDof, -3, 3));
      const Vec tau(rng.vector(chain3::kDof, -20, 20));
      const double t = rng.uniform(0, 0.6);
      mbgen::SimulationOptions options;
      options.method = method;
      options.torque = [&](double) -> Eigen::VectorXd { return tau; };
      const mbgen::ConstrainedSolution numeric =
          mbgen::ConstrainedDynamics(l.model, l.file.constraints, options).accelerations(q, qd, t);

      // the emitted route: generated M, V, G and constraint terms into the runtime's solvers
      const Eigen::Matrix<double, chain3::kConstraints, chain3::kDof> B = chain3::constraint_jacobian(q);
      const Eigen::VectorXd gamma =
          mbgen::constraint_rhs(B, qd, chain3::constraint_bias(q, qd), chain3::constraint_phi(q, t),
                                chain3::constraint_phi_t(t), chain3::constraint_phi_tt(t), options.baumgarte);
      const Vec f = tau - chain3::coriolis(q, qd) - chain3::gravity(q);
      const mbgen::ConstrainedSolution emitted = mbgen::solve_constrained(method, chain3::mass_matrix(q), f, B, gamma);
      ASSERT_TRUE(emitted.ok()) << emitted.message;
      const double d = std::max(relative_difference(emitted.qdd, numeric.qdd),
                                relative_difference(emitted.lambda, numeric.lambda));
      EXPECT_LT(d, mbgen::tol::kEmittedVsNumericSolve) << "trial " << trial;
      worst = std::max(worst, d);
    }
  }
  std::cout << "chain3: qdd and lambda, emitted vs numeric route, worst relative difference " << worst << "\n";
}

// t is converted to S, never deduced from: an integer time must not make S = int
// (which would truncate every constant); S comes from q, or is double.
TEST(GeneratedConstraints, IntegerTimeDoesNotChangeTheScalarType) {
  static_assert(std::is_same_v<decltype(every::constraint_phi_t(1)), Eigen::Matrix<double, every::kConstraints, 1>>);
  static_assert(std::is_same_v<decltype(every::constraint_phi_tt(1)), Eigen::Matrix<double, every::kConstraints, 1>>);
  const Eigen::Matrix<double, every::kDof, 1> q = Eigen::Matrix<double, every::kDof, 1>::Constant(0.3);
  static_assert(std::is_same_v<decltype(every::constraint_phi(q, 1)), Eigen::Matrix<double, every::kConstraints, 1>>);
  EXPECT_EQ(every::constraint_phi_t(1), every::constraint_phi_t(1.0));
  EXPECT_EQ(every::constraint_phi_tt(1), every::constraint_phi_tt(1.0));
  EXPECT_EQ(every::constraint_phi(q, 1), every::constraint_phi(q, 1.0));
  EXPECT_GT(every::constraint_phi_tt(1.0).norm(), 0.0) << "the file's time polynomials must reach phi_tt";
}

}  // namespace
