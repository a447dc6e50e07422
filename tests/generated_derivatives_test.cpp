// The emitted inverse_dynamics_derivatives and forward_dynamics_derivatives against two
// independent methods applied to the emitted inverse_dynamics and forward_dynamics of the
// same header: Ridders-extrapolated central differences (step chosen per entry) and
// forward-mode Eigen::AutoDiffScalar; plus d tau / d qdd by AutoDiff = mass_matrix,
// dqdd_dtau M = I, the returned qdd = forward_dynamics, and the symbolic-parameter header
// against the numeric one. On every shipped model, on random 3D trees of
// shared/tools/random-urdf.py (prismatic joints, branches, shuffled joint order) and on the
// 24-dof planar chain whose forward dynamics is emitted as loops.
#include "derivative_checks.hpp"
#include "tolerances.hpp"

#include "arm2.hpp"
#include "arm3d.hpp"
#include "chain24.hpp"
#include "chain3_constrained.hpp"
#include "chinup14.hpp"
#include "chinup14_sym.hpp"
#include "leg3.hpp"
#include "tree5.hpp"
#include "tree7.hpp"
#include "tree7_sym.hpp"
#include "tree9.hpp"
#include "winter_leg.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <string>

namespace {

using mbgen::test::relative_to_scale;

// the symbolic headers at the parameters they were generated with
const auto& chinup14_sym_parameters() {
  static const auto p = mbgen::models::chinup14_sym::default_parameters();
  return p;
}
const auto& winter_leg_parameters() {
  static const auto p = mbgen::models::winter_leg::default_parameters();
  return p;
}
const auto& tree7_sym_parameters() {
  static const auto p = mbgen::models::tree7_sym::default_parameters();
  return p;
}
const auto& chain24_parameters() {
  static const auto p = mbgen::models::chain24::default_parameters();
  return p;
}

MBGEN_TEST_HEADER(arm2, mbgen::models::arm2, );
MBGEN_TEST_HEADER(arm3d, mbgen::models::arm3d, );
MBGEN_TEST_HEADER(leg3, mbgen::models::leg3, );
MBGEN_TEST_HEADER(chinup14, mbgen::models::chinup14, );
MBGEN_TEST_HEADER(chinup14_sym, mbgen::models::chinup14_sym, , chinup14_sym_parameters());
MBGEN_TEST_HEADER(winter_leg, mbgen::models::winter_leg, , winter_leg_parameters());
MBGEN_TEST_HEADER(chain3_constrained, mbgen::models::chain3_constrained, );
MBGEN_TEST_HEADER(tree5, mbgen::models::tree5, );
MBGEN_TEST_HEADER(tree7, mbgen::models::tree7, );
MBGEN_TEST_HEADER(tree7_sym, mbgen::models::tree7_sym, , tree7_sym_parameters());
MBGEN_TEST_HEADER(tree9, mbgen::models::tree9, );
MBGEN_TEST_HEADER(chain24, mbgen::models::chain24, , chain24_parameters());

using Headers = ::testing::Types<arm2, arm3d, leg3, chinup14, chinup14_sym, winter_leg, chain3_constrained, tree5,
                                 tree7, tree7_sym, tree9, chain24>;

struct HeaderName {
  template <class H>
  static std::string GetName(int) {
    return H::kName;
  }
};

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

TYPED_TEST_SUITE(GeneratedDerivatives, Headers, HeaderName);

TYPED_TEST(GeneratedDerivatives, InverseDynamicsMatchCentralDifferences) {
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
    const double eq = relative_to_scale(d.dtau_dq, by_q), eqd = relative_to_scale(d.dtau_dqd, by_qd);
    EXPECT_LE(eq, mbgen::tol::kDerivativeVsCentralDifferences) << "dtau_dq\n" << d.dtau_dq << "\nvs\n" << by_q;
    EXPECT_LE(eqd, mbgen::tol::kDerivativeVsCentralDifferences) << "dtau_dqd\n" << d.dtau_dqd << "\nvs\n" << by_qd;
    worst = std::max({worst, eq, eqd});
  }
  TestFixture::record("id_derivatives_vs_central_differences", worst);
}

TYPED_TEST(GeneratedDerivatives, ForwardDynamicsMatchCentralDifferences) {
  using H = TypeParam;
  using V = typename TestFixture::V;
  constexpr int N = H::kDof;
  double worst = 0.0;
  for (const auto& s : TestFixture::states()) {
    const V tau = H::id(s.q, s.qd, s.qdd);  // so that qdd = FD(q, qd, tau) is the state's qdd
    const auto d = H::fd_derivatives(s.q, s.qd, tau);
    const double h = mbgen::tol::kRiddersFirstStep;
    const auto by_q = mbgen::test::ridders_jacobian<N, N>([&](const V& x) { return V(H::fd(x, s.qd, tau)); }, s.q, h);
    const auto by_qd = mbgen::test::ridders_jacobian<N, N>([&](const V& x) { return V(H::fd(s.q, x, tau)); }, s.qd, h);
    const auto by_tau = mbgen::test::ridders_jacobian<N, N>([&](const V& x) { return V(H::fd(s.q, s.qd, x)); }, tau, h);
    const double eq = relative_to_scale(d.dqdd_dq, by_q), eqd = relative_to_scale(d.dqdd_dqd, by_qd),
                 etau = relative_to_scale(d.dqdd_dtau, by_tau);
    EXPECT_LE(eq, mbgen::tol::kDerivativeVsCentralDifferences) << "dqdd_dq\n" << d.dqdd_dq << "\nvs\n" << by_q;
    EXPECT_LE(eqd, mbgen::tol::kDerivativeVsCentralDifferences) << "dqdd_dqd\n" << d.dqdd_dqd << "\nvs\n" << by_qd;
    EXPECT_LE(etau, mbgen::tol::kDerivativeVsCentralDifferences) << "dqdd_dtau\n" << d.dqdd_dtau << "\nvs\n" << by_tau;
    worst = std::max({worst, eq, eqd, etau});
  }
  TestFixture::record("fd_derivatives_vs_central_differences", worst);
}

// AutoDiff through inverse_dynamics with q, qd, qdd seeded at once (3 N directions);
// its derivative by qdd is the mass matrix
TYPED_TEST(GeneratedDerivatives, InverseDynamicsMatchAutoDiff) {
  using H = TypeParam;
  constexpr int N = H::kDof, K = 3 * N;
  double worst = 0.0, worst_mass = 0.0;
  for (const auto& s : TestFixture::states()) {
    const auto d = H::id_derivatives(s.q, s.qd, s.qdd);
    const auto y = H::id(mbgen::test::seeded<K>(s.q, 0), mbgen::test::seeded<K>(s.qd, N),
                         mbgen::test::seeded<K>(s.qdd, 2 * N));
    const auto by_q = mbgen::test::derivative_block<N>(y, 0), by_qd = mbgen::test::derivative_block<N>(y, N),
               by_qdd = mbgen::test::derivative_block<N>(y, 2 * N);
    const double eq = relative_to_scale(d.dtau_dq, by_q), eqd = relative_to_scale(d.dtau_dqd, by_qd),
                 em = relative_to_scale(H::mass(s.q), by_qdd);
    EXPECT_LE(eq, mbgen::tol::kDerivativeVsAutoDiff) << "dtau_dq\n" << d.dtau_dq << "\nvs\n" << by_q;
    EXPECT_LE(eqd, mbgen::tol::kDerivativeVsAutoDiff) << "dtau_dqd\n" << d.dtau_dqd << "\nvs\n" << by_qd;
    EXPECT_LE(em, mbgen::tol::kDerivativeVsAutoDiff) << "mass_matrix vs d tau / d qdd";
    worst = std::max({worst, eq, eqd});
    worst_mass = std::max(worst_mass, em);
  }
  TestFixture::record("id_derivatives_vs_autodiff", worst);
  TestFixture::record("mass_matrix_vs_autodiff", worst_mass);
}

// AutoDiff through forward_dynamics with q, qd, tau seeded at once
TYPED_TEST(GeneratedDerivatives, ForwardDynamicsMatchAutoDiff) {
  using H = TypeParam;
  using V = typename TestFixture::V;
  constexpr int N = H::kDof, K = 3 * N;
  double worst = 0.0;
  for (const auto& s : TestFixture::states()) {
    const V tau = H::id(s.q, s.qd, s.qdd);
    const auto d = H::fd_derivatives(s.q, s.qd, tau);
    const auto y = H::fd(mbgen::test::seeded<K>(s.q, 0), mbgen::test::seeded<K>(s.qd, N),
                         mbgen::test::seeded<K>(tau, 2 * N));
    const auto by_q = mbgen::test::derivative_block<N>(y, 0), by_qd = mbgen::test::derivative_block<N>(y, N),
               by_tau = mbgen::test::derivative_block<N>(y, 2 * N);
    const double eq = relative_to_scale(d.dqdd_dq, by_q), eqd = relative_to_scale(d.dqdd_dqd, by_qd),
                 etau = relative_to_scale(d.dqdd_dtau, by_tau);
    EXPECT_LE(eq, mbgen::tol::kForwardDerivativeVsAutoDiff) << "dqdd_dq\n" << d.dqdd_dq << "\nvs\n" << by_q;
    EXPECT_LE(eqd, mbgen::tol::kForwardDerivativeVsAutoDiff) << "dqdd_dqd\n" << d.dqdd_dqd << "\nvs\n" << by_qd;
    EXPECT_LE(etau, mbgen::tol::kForwardDerivativeVsAutoDiff) << "dqdd_dtau\n" << d.dqdd_dtau << "\nvs\n" << by_tau;
    worst = std::max({worst, eq, eqd, etau});
  }
  TestFixture::record("fd_derivatives_vs_autodiff", worst);
}

// dqdd_dtau is M^-1 and qdd is forward_dynamics
TYPED_TEST(GeneratedDerivatives, MassInverseAndAccelerations) {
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
    EXPECT_LE(eqdd, mbgen::tol::kSameForwardDynamics) << "qdd\n" << d.qdd.transpose() << "\nvs\n" << qdd.transpose();
    worst_inverse = std::max(worst_inverse, ei);
    worst_qdd = std::max(worst_qdd, eqdd);
  }
  TestFixture::record("dqdd_dtau_times_mass_minus_identity", worst_inverse);
  TestFixture::record("qdd_vs_forward_dynamics", worst_qdd);
}

// The symbolic-parameter header at its default parameters computes what the numeric
// header of the same model does (derived from the same model file, so equal but for
// round-off in the constants the numeric header folds).
TEST(GeneratedDerivativesSymbolic, AgreeWithNumericHeader) {
  std::mt19937 rng(16);
  double worst = 0.0;
  for (int trial = 0; trial < 8; ++trial) {
    const auto s = mbgen::test::random_vec_state<14>(rng, 2.0);
    const auto num = chinup14::id_derivatives(s.q, s.qd, s.qdd);
    const auto sym = chinup14_sym::id_derivatives(s.q, s.qd, s.qdd);
    const double eq = relative_to_scale(sym.dtau_dq, num.dtau_dq), eqd = relative_to_scale(sym.dtau_dqd, num.dtau_dqd);
    EXPECT_LE(eq, mbgen::tol::kSymbolicVsReference) << "dtau_dq";
    EXPECT_LE(eqd, mbgen::tol::kSymbolicVsReference) << "dtau_dqd";
    const mbgen::test::Vec<14> tau = chinup14::id(s.q, s.qd, s.qdd);
    const auto fnum = chinup14::fd_derivatives(s.q, s.qd, tau);
    const auto fsym = chinup14_sym::fd_derivatives(s.q, s.qd, tau);
    const double e[] = {relative_to_scale(fsym.qdd, fnum.qdd), relative_to_scale(fsym.dqdd_dq, fnum.dqdd_dq),
                        relative_to_scale(fsym.dqdd_dqd, fnum.dqdd_dqd),
                        relative_to_scale(fsym.dqdd_dtau, fnum.dqdd_dtau)};
    for (double x : e) EXPECT_LE(x, mbgen::tol::kForwardDerivativeVsAutoDiff) << "forward_dynamics_derivatives";
    worst = std::max({worst, eq, eqd, e[0], e[1], e[2], e[3]});
  }
  std::ostringstream text;
  text << std::scientific << worst;
  RecordProperty("worst_relative_difference", text.str());
}

}  // namespace
