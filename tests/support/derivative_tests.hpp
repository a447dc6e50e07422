// The checks of the emitted inverse_dynamics_derivatives and forward_dynamics_derivatives,
// as a gtest type-parameterised suite over MBGEN_TEST_HEADER types (derivative_checks.hpp),
// instantiated by generated_derivatives*_test.cpp with the models of each (split so that
// no translation unit instantiates too many of the large emitted functions):
// - InverseDynamicsMatchCentralDifferences, ForwardDynamicsMatchCentralDifferences: the
//   emitted partials against Ridders-extrapolated central differences of the emitted
//   inverse_dynamics / forward_dynamics (step chosen per entry), relative to the matrix scale;
// - InverseDynamicsMatchAutoDiff, ForwardDynamicsMatchAutoDiff: against forward-mode
//   Eigen::AutoDiffScalar through the same functions; d tau / d qdd by AutoDiff = mass_matrix;
// - MassInverseAndAccelerations: dqdd_dtau M = I and qdd = forward_dynamics.
// At seeded random states, q, qd, qdd in [-2, 2], tau = inverse_dynamics(q, qd, qdd).
// Each TU includes this inside its own anonymous namespace use (the suite is file-local).
#pragma once

#include "derivative_checks.hpp"
#include "tolerances.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

template <class H>
class GeneratedDerivatives : public ::testing::Test {
 protected:
  static constexpr int N = H::kDof;
  using V = mbgen::test::Vec<N>;
  using State = mbgen::test::VecState<N>;
  static constexpr int kStates = 4;  // seeded random states per check

  // q, qd, qdd in [-2, 2], the same for every check of one model
  static std::vector<State> states() {
    std::mt19937 rng(20261217u + static_cast<unsigned>(N));
    std::vector<State> s;
    for (int i = 0; i < kStates; ++i) s.push_back(mbgen::test::random_vec_state<N>(rng, 2.0));
    return s;
  }

  static void record(const std::string& what, double worst) {
    std::ostringstream text;
    text << std::scientific << worst;
    RecordProperty(std::string(H::kName) + "_" + what, text.str());
  }
};

TYPED_TEST_SUITE_P(GeneratedDerivatives);

TYPED_TEST_P(GeneratedDerivatives, InverseDynamicsMatchCentralDifferences) {
  using H = TypeParam;
  using V = typename TestFixture::V;
  constexpr int N = H::kDof;
  double worst = 0.0;
  for (const auto& s : TestFixture::states()) {
    const auto d = H::id_derivatives(s.q, s.qd, s.qdd);
    const auto by_q = mbgen::test::ridders_jacobian<N, N>([&](const V& x) { return V(H::id(x, s.qd, s.qdd)); }, s.q,
                                                          mbgen::tol::kRiddersFirstStep);
    const auto by_qd = mbgen::test::ridders_jacobian<N, N>([&](const V& x) { return V(H::id(s.q, x, s.qdd)); }, s.qd,
                                                           mbgen::tol::kRiddersFirstStep);
    const double eq = mbgen::test::relative_to_scale(d.dtau_dq, by_q), eqd = mbgen::test::relative_to_scale(d.dtau_dqd, by_qd);
    EXPECT_LE(eq, mbgen::tol::kDerivativeVsCentralDifferences) << "dtau_dq\n" << d.dtau_dq << "\nvs\n" << by_q;
    EXPECT_LE(eqd, mbgen::tol::kDerivativeVsCentralDifferences) << "dtau_dqd\n" << d.dtau_dqd << "\nvs\n" << by_qd;
    worst = std::max({worst, eq, eqd});
  }
  TestFixture::record("id_derivatives_vs_central_differences", worst);
}

TYPED_TEST_P(GeneratedDerivatives, ForwardDynamicsMatchCentralDifferences) {
  using H = TypeParam;
  using V = typename TestFixture::V;
  constexpr int N = H::kDof;
  double worst = 0.0;
  for (const auto& s : TestFixture::states()) {
    const V tau = H::id(s.q, s.qd, s.qdd);  // so that qdd = FD(q, qd, tau) is the state's qdd
    const auto d = H::fd_derivatives(s.q, s.qd, tau);
    const double step = mbgen::tol::kRiddersFirstStep;
    const auto by_q = mbgen::test::ridders_jacobian<N, N>([&](const V& x) { return V(H::fd(x, s.qd, tau)); }, s.q, step);
    const auto by_qd = mbgen::test::ridders_jacobian<N, N>([&](const V& x) { return V(H::fd(s.q, x, tau)); }, s.qd, step);
    const auto by_tau = mbgen::test::ridders_jacobian<N, N>([&](const V& x) { return V(H::fd(s.q, s.qd, x)); }, tau, step);
    const double eq = mbgen::test::relative_to_scale(d.dqdd_dq, by_q), eqd = mbgen::test::relative_to_scale(d.dqdd_dqd, by_qd),
                 etau = mbgen::test::relative_to_scale(d.dqdd_dtau, by_tau);
    EXPECT_LE(eq, mbgen::tol::kDerivativeVsCentralDifferences) << "dqdd_dq\n" << d.dqdd_dq << "\nvs\n" << by_q;
    EXPECT_LE(eqd, mbgen::tol::kDerivativeVsCentralDifferences) << "dqdd_dqd\n" << d.dqdd_dqd << "\nvs\n" << by_qd;
    EXPECT_LE(etau, mbgen::tol::kDerivativeVsCentralDifferences) << "dqdd_dtau\n" << d.dqdd_dtau << "\nvs\n" << by_tau;
    worst = std::max({worst, eq, eqd, etau});
  }
  TestFixture::record("fd_derivatives_vs_central_differences", worst);
}

// AutoDiff through inverse_dynamics, seeding q, qd and qdd in turn (N directions each:
// one AutoDiff type per model, and the loop form's packed M stays within Eigen's stack
// limit); the derivative by qdd is the mass matrix
TYPED_TEST_P(GeneratedDerivatives, InverseDynamicsMatchAutoDiff) {
  using H = TypeParam;
  using V = typename TestFixture::V;
  constexpr int N = H::kDof;
  using Ad = mbgen::test::Ad<N>;
  using AdV = Eigen::Matrix<Ad, N, 1>;
  double worst = 0.0, worst_mass = 0.0;
  for (const auto& s : TestFixture::states()) {
    const auto d = H::id_derivatives(s.q, s.qd, s.qdd);
    const AdV q = s.q.template cast<Ad>(), qd = s.qd.template cast<Ad>(), qdd = s.qdd.template cast<Ad>();
    const AdV by_q = H::id(mbgen::test::seeded<N>(s.q, 0), qd, qdd);
    const AdV by_qd = H::id(q, mbgen::test::seeded<N>(s.qd, 0), qdd);
    const AdV by_qdd = H::id(q, qd, mbgen::test::seeded<N>(s.qdd, 0));
    const double eq = mbgen::test::relative_to_scale(d.dtau_dq, mbgen::test::derivative_block<N>(by_q, 0)),
                 eqd = mbgen::test::relative_to_scale(d.dtau_dqd, mbgen::test::derivative_block<N>(by_qd, 0)),
                 em = mbgen::test::relative_to_scale(H::mass(s.q), mbgen::test::derivative_block<N>(by_qdd, 0));
    EXPECT_LE(eq, mbgen::tol::kDerivativeVsAutoDiff) << "dtau_dq\n" << d.dtau_dq;
    EXPECT_LE(eqd, mbgen::tol::kDerivativeVsAutoDiff) << "dtau_dqd\n" << d.dtau_dqd;
    EXPECT_LE(em, mbgen::tol::kDerivativeVsAutoDiff) << "mass_matrix vs d tau / d qdd";
    const V tau = H::id(s.q, s.qd, s.qdd);
    EXPECT_LE(mbgen::test::relative_to_scale(mbgen::test::values(by_q), tau), mbgen::tol::kAutoDiffValue) << "AutoDiff's value";
    worst = std::max({worst, eq, eqd});
    worst_mass = std::max(worst_mass, em);
  }
  TestFixture::record("id_derivatives_vs_autodiff", worst);
  TestFixture::record("mass_matrix_vs_autodiff", worst_mass);
}

// AutoDiff through forward_dynamics, seeding q, qd and tau in turn
TYPED_TEST_P(GeneratedDerivatives, ForwardDynamicsMatchAutoDiff) {
  using H = TypeParam;
  using V = typename TestFixture::V;
  constexpr int N = H::kDof;
  using Ad = mbgen::test::Ad<N>;
  using AdV = Eigen::Matrix<Ad, N, 1>;
  double worst = 0.0, worst_accelerations = 0.0;
  for (const auto& s : TestFixture::states()) {
    const V tau = H::id(s.q, s.qd, s.qdd);
    const auto d = H::fd_derivatives(s.q, s.qd, tau);
    const AdV q = s.q.template cast<Ad>(), qd = s.qd.template cast<Ad>(), t = tau.template cast<Ad>();
    const AdV by_q = H::fd(mbgen::test::seeded<N>(s.q, 0), qd, t);
    const AdV by_qd = H::fd(q, mbgen::test::seeded<N>(s.qd, 0), t);
    const AdV by_tau = H::fd(q, qd, mbgen::test::seeded<N>(tau, 0));
    // compared normwise through M (see kForwardDerivativeVsAutoDiff): |M (a - b)| / (|M| |b|)
    const auto m = H::mass(s.q);
    const double m_norm = m.cwiseAbs().rowwise().sum().maxCoeff();
    const auto in_forces = [&m, m_norm](const auto& a, const auto& b) {
      return (m * (a - b)).cwiseAbs().maxCoeff() / (m_norm * std::max(b.cwiseAbs().maxCoeff(), 1e-300));
    };
    const auto ad_q = mbgen::test::derivative_block<N>(by_q, 0), ad_qd = mbgen::test::derivative_block<N>(by_qd, 0),
               ad_tau = mbgen::test::derivative_block<N>(by_tau, 0);
    const double eq = in_forces(d.dqdd_dq, ad_q), eqd = in_forces(d.dqdd_dqd, ad_qd), etau = in_forces(d.dqdd_dtau, ad_tau);
    EXPECT_LE(eq, mbgen::tol::kForwardDerivativeVsAutoDiff) << "dqdd_dq\n" << d.dqdd_dq;
    EXPECT_LE(eqd, mbgen::tol::kForwardDerivativeVsAutoDiff) << "dqdd_dqd\n" << d.dqdd_dqd;
    EXPECT_LE(etau, mbgen::tol::kForwardDerivativeVsAutoDiff) << "dqdd_dtau\n" << d.dqdd_dtau;
    worst = std::max({worst, eq, eqd, etau});
    worst_accelerations = std::max({worst_accelerations, mbgen::test::relative_to_scale(d.dqdd_dq, ad_q),
                                    mbgen::test::relative_to_scale(d.dqdd_dqd, ad_qd),
                                    mbgen::test::relative_to_scale(d.dqdd_dtau, ad_tau)});
  }
  TestFixture::record("fd_derivatives_vs_autodiff", worst);
  TestFixture::record("fd_derivatives_vs_autodiff_in_accelerations", worst_accelerations);
}

// dqdd_dtau is M^-1 and qdd is forward_dynamics
TYPED_TEST_P(GeneratedDerivatives, MassInverseAndAccelerations) {
  using H = TypeParam;
  using V = typename TestFixture::V;
  constexpr int N = H::kDof;
  double worst_inverse = 0.0, worst_qdd = 0.0;
  for (const auto& s : TestFixture::states()) {
    const V tau = H::id(s.q, s.qd, s.qdd);
    const auto d = H::fd_derivatives(s.q, s.qd, tau);
    const mbgen::test::Mat<N, N> identity = mbgen::test::Mat<N, N>::Identity();
    const double ei = (d.dqdd_dtau * H::mass(s.q) - identity).cwiseAbs().maxCoeff();
    const V qdd = H::fd(s.q, s.qd, tau);
    const double eqdd = (d.qdd - qdd).cwiseAbs().maxCoeff() / (1.0 + qdd.cwiseAbs().maxCoeff());
    EXPECT_LE(ei, mbgen::tol::kMassInverse) << "dqdd_dtau M - I";
    // forward_dynamics_derivatives factors the derivative recursion's own M and V + G where
    // that is cheaper (3D arms, chinup14), forward_dynamics the dynamics': two backward-stable
    // computations (bitwise equal where both use the same)
    EXPECT_LE(eqdd, mbgen::tol::kForwardDynamics) << "qdd\n" << d.qdd.transpose() << "\nvs\n" << qdd.transpose();
    worst_inverse = std::max(worst_inverse, ei);
    worst_qdd = std::max(worst_qdd, eqdd);
  }
  TestFixture::record("dqdd_dtau_times_mass_minus_identity", worst_inverse);
  TestFixture::record("qdd_vs_forward_dynamics", worst_qdd);
}

REGISTER_TYPED_TEST_SUITE_P(GeneratedDerivatives, InverseDynamicsMatchCentralDifferences,
                            ForwardDynamicsMatchCentralDifferences, InverseDynamicsMatchAutoDiff,
                            ForwardDynamicsMatchAutoDiff, MassInverseAndAccelerations);

/// gtest's name for a typed test: the header's name.
struct HeaderName {
  template <class H>
  static std::string GetName(int) {
    return H::kName;
  }
};

}  // namespace
