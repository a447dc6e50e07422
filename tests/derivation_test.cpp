// The emitted derivation (recursive Newton-Euler + composite rigid body) must
// equal the Lagrange-Euler reference of the chin-up paper, on trees with
// revolute and prismatic joints and arbitrary axes, in both parameter modes.
#include "evaluator.hpp"
#include "forward_dynamics.hpp"
#include "lagrange.hpp"
#include "newton_euler.hpp"
#include "program.hpp"
#include "sym_model.hpp"
#include "test_models.hpp"
#include "tolerances.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using mbgen::Model;
using mbgen::test::random_tree;

void expect_same_dynamics(const Model& model, mbgen::ParamMode mode, unsigned seed) {
  const mbgen::SymModel sm(model, mode);
  mbgen::Program program;
  const mbgen::Dynamics ne = mbgen::derive_dynamics(sm, program);
  // The reference keeps the parameters symbolic and the other numbers as
  // floats (see SymModel): an independent route to the same numbers.
  const mbgen::SymModel ref(model, mbgen::ParamMode::kSymbolic, true);
  const mbgen::LagrangeEuler le = mbgen::derive_lagrange_euler(ref);
  const auto n = static_cast<std::size_t>(sm.dof());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 5; ++trial) {
    mbgen::ValueMap values;
    for (std::size_t k = 0; k < n; ++k) {
      values[sm.q[k]] = values[ref.q[k]] = u(rng);
      values[sm.qd[k]] = values[ref.qd[k]] = u(rng);
      values[sm.qdd[k]] = values[ref.qdd[k]] = u(rng);
    }
    for (const mbgen::ParamInfo& p : sm.params) values[p.symbol] = p.value;
    for (const mbgen::ParamInfo& p : ref.params) values[p.symbol] = p.value;
    const std::vector<double> m_ne = mbgen::evaluate(program, ne.mass_matrix, values);
    const std::vector<double> v_ne = mbgen::evaluate(program, ne.coriolis, values);
    const std::vector<double> g_ne = mbgen::evaluate(program, ne.gravity, values);
    const std::vector<double> tau_ne = mbgen::evaluate(program, ne.inverse_dynamics, values);
    const std::vector<double> h_ne = mbgen::evaluate(program, ne.bias, values);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < n; ++k) {
        const double ref = mbgen::evaluate(le.mass_matrix[i * n + k], values);
        EXPECT_NEAR(m_ne[i * n + k], ref, mbgen::tol::kSymbolicVsReference * (1 + std::abs(ref)))
            << "M(" << i << "," << k << ")";
      }
      const double v_ref = mbgen::evaluate(le.coriolis[i], values);
      const double g_ref = mbgen::evaluate(le.gravity[i], values);
      EXPECT_NEAR(v_ne[i], v_ref, mbgen::tol::kSymbolicVsReference * (1 + std::abs(v_ref))) << "V " << i;
      EXPECT_NEAR(g_ne[i], g_ref, mbgen::tol::kSymbolicVsReference * (1 + std::abs(g_ref))) << "G " << i;
      EXPECT_NEAR(h_ne[i], v_ref + g_ref, mbgen::tol::kSymbolicVsReference * (1 + std::abs(v_ref + g_ref))) << "V + G " << i;
      double tau_ref = v_ref + g_ref;
      for (std::size_t k = 0; k < n; ++k) tau_ref += m_ne[i * n + k] * values[sm.qdd[k]];
      EXPECT_NEAR(tau_ne[i], tau_ref, mbgen::tol::kSymbolicVsReference * (1 + std::abs(tau_ref))) << "tau " << i;
    }
  }
}

TEST(Derivation, NewtonEulerEqualsLagrangeEulerOnChains) {
  for (unsigned seed = 1; seed <= 3; ++seed) expect_same_dynamics(random_tree(seed, 4, 0.0), mbgen::ParamMode::kNumeric, seed);
}

TEST(Derivation, NewtonEulerEqualsLagrangeEulerOnTrees) {
  for (unsigned seed = 10; seed <= 12; ++seed) expect_same_dynamics(random_tree(seed, 5, 0.4), mbgen::ParamMode::kNumeric, seed);
}

TEST(Derivation, SymbolicParametersGiveTheSameDynamics) {
  expect_same_dynamics(random_tree(21, 4, 0.4), mbgen::ParamMode::kSymbolic, 21);
}

// composite_rigid_body emits whichever form is cheaper, so check each against the other
// (the reference comparison above sees only the chosen one)
TEST(Derivation, WorldAndLocalMassMatricesAgree) {
  for (unsigned seed = 40; seed <= 43; ++seed) {
    const Model model = random_tree(seed, 7, seed % 2 ? 0.4 : 0.0);
    for (const mbgen::ParamMode mode : {mbgen::ParamMode::kNumeric, mbgen::ParamMode::kSymbolic}) {
      const mbgen::SymModel sm(model, mode);
      mbgen::Program program;
      const std::vector<mbgen::JointFrame> frames = mbgen::joint_frames(sm, program);
      const std::vector<GiNaC::ex> world = mbgen::composite_rigid_body_world(sm, frames, program);
      const std::vector<GiNaC::ex> local = mbgen::composite_rigid_body_local(sm, frames, program);
      std::mt19937 rng(seed);
      std::uniform_real_distribution<double> u(-2.0, 2.0);
      mbgen::ValueMap values;
      for (const GiNaC::realsymbol& q : sm.q) values[q] = u(rng);
      for (const mbgen::ParamInfo& p : sm.params) values[p.symbol] = p.value;
      const std::vector<double> a = mbgen::evaluate(program, world, values), b = mbgen::evaluate(program, local, values);
      for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR(a[i], b[i], mbgen::tol::kSymbolicVsReference * (1 + std::abs(b[i]))) << "seed " << seed << " entry " << i;
    }
  }
}

// The emitted L^T D L solve: M qdd + V + G = tau, on trees with fixed and prismatic joints.
TEST(Derivation, ForwardDynamicsSolvesTheEquationsOfMotion) {
  for (unsigned seed = 30; seed <= 33; ++seed) {
    const Model model = random_tree(seed, 6, seed % 2 ? 0.4 : 0.0);
    const mbgen::SymModel sm(model, mbgen::ParamMode::kNumeric);
    mbgen::Program program;
    const mbgen::Dynamics d = mbgen::derive_dynamics(sm, program);
    const auto n = static_cast<std::size_t>(sm.dof());
    std::vector<GiNaC::ex> tau;
    for (std::size_t k = 0; k < n; ++k) tau.push_back(GiNaC::realsymbol("tau[" + std::to_string(k) + "]"));
    const mbgen::ForwardDynamicsSolve fd = mbgen::ltdl_forward_dynamics(sm, d.mass_matrix, d.bias, tau, program);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    mbgen::ValueMap values;
    for (std::size_t k = 0; k < n; ++k) {
      values[sm.q[k]] = u(rng);
      values[sm.qd[k]] = u(rng);
      values[sm.qdd[k]] = 0.0;  // Program::evaluate runs every temporary, inverse dynamics' too
      values[tau[k]] = 5.0 * u(rng);
    }
    const std::vector<double> m = mbgen::evaluate(program, d.mass_matrix, values);
    const std::vector<double> h = mbgen::evaluate(program, d.bias, values);
    const std::vector<double> qdd = mbgen::evaluate(program, fd.qdd, values);
    const std::vector<double> pivot = mbgen::evaluate(program, fd.pivot, values);
    for (std::size_t i = 0; i < n; ++i) {
      double lhs = h[i];
      for (std::size_t k = 0; k < n; ++k) lhs += m[i * n + k] * qdd[k];
      EXPECT_NEAR(lhs, values[tau[i]], mbgen::tol::kForwardDynamics * (1 + std::abs(values[tau[i]])))
          << "seed " << seed << " row " << i;
      EXPECT_GT(pivot[i], 0.0);
    }
  }
}

}  // namespace
