// mbgen_add_model SEPARATE (tests/CMakeLists.txt): random_tree7 generated again as
// tree7_separate and, with symbolic parameters, tree7_sym_separate, and arm3d with
// an element of every constraint kind as arm3d_every_kind_separate. Their double
// instances are compiled in <target>_instances, and MBGEN_SEPARATE_<ID> is defined
// here, so the calls below with Eigen::Matrix<double, kDof, 1> arguments are calls
// into that library: this file compiling and linking is the first check. They are
// the code of the ordinary headers of the same models (tree7, tree7_sym,
// arm3d_every_kind), which this file instantiates itself, compiled with the same
// flags, so every result is the same bit for bit.
#include "arm3d_every_kind.hpp"
#include "arm3d_every_kind_separate.hpp"
#include "tree7.hpp"
#include "tree7_separate.hpp"
#include "tree7_sym.hpp"
#include "tree7_sym_separate.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstring>
#include <random>

#ifndef MBGEN_SEPARATE_TREE7_SEPARATE
#error "mbgen_add_model SEPARATE defines MBGEN_SEPARATE_<ID> for the targets that link it"
#endif

namespace {

namespace separate = mbgen::models::tree7_separate;
namespace ordinary = mbgen::models::tree7;
namespace sym_separate = mbgen::models::tree7_sym_separate;
namespace sym_ordinary = mbgen::models::tree7_sym;
namespace every_separate = mbgen::models::arm3d_every_kind_separate;
namespace every_ordinary = mbgen::models::arm3d_every_kind;

template <class Derived>
bool same_bits(const Eigen::MatrixBase<Derived>& a, const Eigen::MatrixBase<Derived>& b) {
  const auto bytes = sizeof(typename Derived::Scalar) * static_cast<std::size_t>(a.size());
  return std::memcmp(a.derived().data(), b.derived().data(), bytes) == 0;
}

template <class T, std::size_t N>
bool same_bits(const std::array<T, N>& a, const std::array<T, N>& b) {
  for (std::size_t k = 0; k < N; ++k)
    if (!same_bits(a[k], b[k])) return false;
  return true;
}

template <class S>
bool same_bits(const separate::InverseDynamicsDerivatives<S>& a, const ordinary::InverseDynamicsDerivatives<S>& b) {
  return same_bits(a.dtau_dq, b.dtau_dq) && same_bits(a.dtau_dqd, b.dtau_dqd);
}

template <class S>
bool same_bits(const separate::ForwardDynamicsDerivatives<S>& a, const ordinary::ForwardDynamicsDerivatives<S>& b) {
  return same_bits(a.qdd, b.qdd) && same_bits(a.dqdd_dq, b.dqdd_dq) && same_bits(a.dqdd_dqd, b.dqdd_dqd) &&
         same_bits(a.dqdd_dtau, b.dqdd_dtau);
}

template <int N>
struct States {
  using Vec = Eigen::Matrix<double, N, 1>;
  Vec q, qd, qdd, dq, dqd;
};

template <int N>
States<N> random_states(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const auto draw = [&] { return States<N>::Vec::NullaryExpr([&] { return u(rng); }).eval(); };
  return {draw(), draw(), draw(), draw(), draw()};
}

TEST(GeneratedSeparate, InstancesGiveTheBitsOfTheHeader) {
  static_assert(separate::kDof == ordinary::kDof && separate::kInertialParameters == ordinary::kInertialParameters);
  std::mt19937 rng(20261222);
  for (int trial = 0; trial < 3; ++trial) {
    const States<separate::kDof> s = random_states<separate::kDof>(rng);
    const Eigen::Matrix<double, separate::kInertialParameters, 1> pi = separate::inertial_parameters();
    const Eigen::Matrix<double, separate::kDof, 1> tau = ordinary::inverse_dynamics(s.q, s.qd, s.qdd);
    EXPECT_TRUE(same_bits(pi, ordinary::inertial_parameters()));
    EXPECT_TRUE(same_bits(separate::mass_matrix(s.q), ordinary::mass_matrix(s.q)));
    EXPECT_TRUE(same_bits(separate::coriolis(s.q, s.qd), ordinary::coriolis(s.q, s.qd)));
    EXPECT_TRUE(same_bits(separate::gravity(s.q), ordinary::gravity(s.q)));
    EXPECT_TRUE(same_bits(separate::inverse_dynamics(s.q, s.qd, s.qdd), tau));
    EXPECT_TRUE(same_bits(separate::forward_dynamics(s.q, s.qd, tau), ordinary::forward_dynamics(s.q, s.qd, tau)));
    EXPECT_TRUE(same_bits(separate::kane_b(s.q, s.qd), ordinary::kane_b(s.q, s.qd)));
    EXPECT_TRUE(same_bits(separate::body_poses(s.q), ordinary::body_poses(s.q)));
    EXPECT_TRUE(same_bits(separate::com_jacobians(s.q), ordinary::com_jacobians(s.q)));
    EXPECT_TRUE(same_bits(separate::inverse_dynamics_directional(s.q, s.qd, s.qdd, s.dq, s.dqd),
                          ordinary::inverse_dynamics_directional(s.q, s.qd, s.qdd, s.dq, s.dqd)));
    EXPECT_TRUE(same_bits(separate::inverse_dynamics_from_parameters(s.q, s.qd, s.qdd, pi),
                          ordinary::inverse_dynamics_from_parameters(s.q, s.qd, s.qdd, pi)));
    EXPECT_TRUE(same_bits(separate::regressor(s.q, s.qd, s.qdd), ordinary::regressor(s.q, s.qd, s.qdd)));
    EXPECT_TRUE(same_bits(separate::inverse_dynamics_derivatives(s.q, s.qd, s.qdd),
                          ordinary::inverse_dynamics_derivatives(s.q, s.qd, s.qdd)));
    EXPECT_TRUE(same_bits(separate::forward_dynamics_derivatives(s.q, s.qd, tau),
                          ordinary::forward_dynamics_derivatives(s.q, s.qd, tau)));
  }
}

TEST(GeneratedSeparate, SymbolicParameterInstancesGiveTheBitsOfTheHeader) {
  static_assert(sym_separate::kDof == sym_ordinary::kDof);
  const sym_separate::Parameters<double> p_separate = sym_separate::default_parameters();
  const sym_ordinary::Parameters<double> p_ordinary = sym_ordinary::default_parameters();
  EXPECT_TRUE(same_bits(sym_separate::inertial_parameters(p_separate), sym_ordinary::inertial_parameters(p_ordinary)));
  std::mt19937 rng(20261223);
  for (int trial = 0; trial < 3; ++trial) {
    const States<sym_separate::kDof> s = random_states<sym_separate::kDof>(rng);
    EXPECT_TRUE(same_bits(sym_separate::mass_matrix(s.q, p_separate), sym_ordinary::mass_matrix(s.q, p_ordinary)));
    EXPECT_TRUE(same_bits(sym_separate::bias(s.q, s.qd, p_separate), sym_ordinary::bias(s.q, s.qd, p_ordinary)));
    EXPECT_TRUE(same_bits(sym_separate::inverse_dynamics(s.q, s.qd, s.qdd, p_separate),
                          sym_ordinary::inverse_dynamics(s.q, s.qd, s.qdd, p_ordinary)));
    EXPECT_TRUE(same_bits(sym_separate::regressor(s.q, s.qd, s.qdd, p_separate),
                          sym_ordinary::regressor(s.q, s.qd, s.qdd, p_ordinary)));
    EXPECT_TRUE(same_bits(sym_separate::com_positions(s.q, p_separate), sym_ordinary::com_positions(s.q, p_ordinary)));
  }
}

TEST(GeneratedSeparate, ConstraintInstancesGiveTheBitsOfTheHeader) {
  static_assert(every_separate::kConstraints == every_ordinary::kConstraints);
  std::mt19937 rng(20261224);
  for (int trial = 0; trial < 3; ++trial) {
    const States<every_separate::kDof> s = random_states<every_separate::kDof>(rng);
    const double t = 0.25 * trial;
    EXPECT_TRUE(same_bits(every_separate::constraint_phi(s.q, t), every_ordinary::constraint_phi(s.q, t)));
    EXPECT_TRUE(same_bits(every_separate::constraint_jacobian(s.q), every_ordinary::constraint_jacobian(s.q)));
    EXPECT_TRUE(same_bits(every_separate::constraint_bias(s.q, s.qd), every_ordinary::constraint_bias(s.q, s.qd)));
    EXPECT_TRUE(same_bits(every_separate::constraint_phi_t(t), every_ordinary::constraint_phi_t(t)));
    EXPECT_TRUE(same_bits(every_separate::constraint_phi_tt(t), every_ordinary::constraint_phi_tt(t)));
  }
}

}  // namespace
