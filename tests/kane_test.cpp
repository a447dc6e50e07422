// Kane's method in Amirouche's matrix form must give the same equations of
// motion as the Lagrange-Euler reference and the Newton-Euler/CRBA route:
// a = M, (b + c) qd = V, f = -G and a qdd + (b + c) qd - f = tau, on random
// trees and on the gait report's planar leg, in both parameter modes. Its
// partial velocities rebuild the body velocities and their derivatives are the
// time derivatives along a smooth motion.
#include "evaluator.hpp"
#include "kane.hpp"
#include "kane_per_body.hpp"
#include "kinematics.hpp"
#include "lagrange.hpp"
#include "newton_euler.hpp"
#include "program.hpp"
#include "sym_model.hpp"
#include "test_models.hpp"
#include "test_state.hpp"
#include "tolerances.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using GiNaC::ex;
using mbgen::Model;
using mbgen::test::State;

void expect_rel(double got, double want, const std::string& what) {
  EXPECT_NEAR(got, want, mbgen::tol::kSymbolicVsReference * (1 + std::abs(want))) << what;
}

void expect_kane_equals_reference(const Model& model, mbgen::ParamMode mode, unsigned seed) {
  const mbgen::SymModel sm(model, mode);
  mbgen::Program program;
  const mbgen::Kane kane = mbgen::derive_kane(sm, program);
  const mbgen::Dynamics ne = mbgen::derive_dynamics(sm, program);
  // the reference: parameters symbolic, other numbers floats (see SymModel)
  const mbgen::SymModel ref(model, mbgen::ParamMode::kSymbolic, true);
  const mbgen::LagrangeEuler le = mbgen::derive_lagrange_euler(ref);
  const auto n = static_cast<std::size_t>(sm.dof());
  ASSERT_EQ(kane.n, sm.dof());
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 3; ++trial) {
    const State s = mbgen::test::random_state(rng, sm.dof(), 2.0);
    mbgen::ValueMap values;
    mbgen::test::bind(sm, s, values);
    mbgen::test::bind(ref, s, values);
    const std::vector<double> a = mbgen::evaluate(program, kane.a, values), b = mbgen::evaluate(program, kane.b, values),
                              c = mbgen::evaluate(program, kane.c, values), f = mbgen::evaluate(program, kane.f, values);
    const std::vector<double> m_ne = mbgen::evaluate(program, ne.mass_matrix, values),
                              v_ne = mbgen::evaluate(program, ne.coriolis, values),
                              g_ne = mbgen::evaluate(program, ne.gravity, values),
                              tau_ne = mbgen::evaluate(program, ne.inverse_dynamics, values);
    for (std::size_t i = 0; i < n; ++i) {
      double bias = 0, tau = -f[i];
      for (std::size_t j = 0; j < n; ++j) {
        const std::string at = "(" + std::to_string(i) + "," + std::to_string(j) + ")";
        expect_rel(a[i * n + j], mbgen::evaluate(le.mass_matrix[i * n + j], values), "a = M_LE " + at);
        expect_rel(a[i * n + j], m_ne[i * n + j], "a = M_CRBA " + at);
        bias += (b[i * n + j] + c[i * n + j]) * s.qd[j];
        tau += a[i * n + j] * s.qdd[j];
      }
      tau += bias;
      const std::string at = "(" + std::to_string(i) + ")";
      expect_rel(bias, mbgen::evaluate(le.coriolis[i], values), "(b+c) qd = V_LE " + at);
      expect_rel(bias, v_ne[i], "(b+c) qd = V_NE " + at);
      expect_rel(f[i], -mbgen::evaluate(le.gravity[i], values), "f = -G_LE " + at);
      expect_rel(f[i], -g_ne[i], "f = -G_NE " + at);
      expect_rel(tau, tau_ne[i], "a qdd + (b+c) qd - f = tau " + at);
    }
  }
}

TEST(Kane, EqualsReferenceOnChains) {
  for (unsigned seed = 1; seed <= 3; ++seed)
    expect_kane_equals_reference(mbgen::test::random_tree(seed, 4, 0.0), mbgen::ParamMode::kNumeric, seed);
}

TEST(Kane, EqualsReferenceOnTrees) {
  for (unsigned seed = 10; seed <= 12; ++seed)
    expect_kane_equals_reference(mbgen::test::random_tree(seed, 5, 0.4), mbgen::ParamMode::kNumeric, seed);
}

TEST(Kane, SymbolicParametersGiveTheSameEquations) {
  expect_kane_equals_reference(mbgen::test::random_tree(21, 4, 0.4), mbgen::ParamMode::kSymbolic, 21);
}

TEST(Kane, PlanarLegEqualsReference) {
  expect_kane_equals_reference(mbgen::test::planar_leg(), mbgen::ParamMode::kNumeric, 31);
  expect_kane_equals_reference(mbgen::test::planar_leg(), mbgen::ParamMode::kSymbolic, 32);
}

// The foot alone about the ankle is a slender rod about its end: a_33 = m l^2/12
// + m (l/2)^2 = m l^2 / 3 in every configuration (the ankle axis is the last).
TEST(Kane, PlanarLegFootInertiaAboutTheAnkle) {
  const Model leg = mbgen::test::planar_leg();
  const mbgen::SymModel sm(leg, mbgen::ParamMode::kNumeric);
  mbgen::Program program;
  const mbgen::Kane kane = mbgen::derive_kane(sm, program);
  const double m = leg.bodies[3].mass, l = 2 * leg.bodies[3].com.x();  // CoM at mid-length
  std::mt19937 rng(41);
  mbgen::ValueMap values;
  mbgen::test::bind(sm, mbgen::test::random_state(rng, 3, 2.0), values);
  EXPECT_NEAR(mbgen::evaluate(program, {kane.a[8]}, values)[0], m * l * l / 3, mbgen::tol::kSymbolicVsReference);
}

// kane_equations (subtree moments, O(1) per entry) and the report's per-body sums
// (eqs 24-29) give the same a, b, c and f entry by entry, b and c separately.
void expect_moments_equal_per_body_sums(const Model& model, mbgen::ParamMode mode, unsigned seed) {
  const mbgen::SymModel sm(model, mode);
  mbgen::Program program;
  const auto frames = mbgen::joint_frames(sm, program);
  const mbgen::Kinematics kin = mbgen::derive_kinematics(sm, frames, program, mbgen::KinematicsOrder::kVelocity);
  const mbgen::Kane fast = mbgen::kane_equations(sm, kin, program);
  const mbgen::Kane ref = mbgen::kane_equations_per_body(sm, kin, mbgen::partial_velocities(sm, kin, program), program);
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 3; ++trial) {
    mbgen::ValueMap values;
    mbgen::test::bind(sm, mbgen::test::random_state(rng, sm.dof(), 2.0), values);
    const std::pair<const char*, const std::vector<ex>*> pairs[][2] = {
        {{"a", &fast.a}, {"a", &ref.a}}, {{"b", &fast.b}, {"b", &ref.b}},
        {{"c", &fast.c}, {"c", &ref.c}}, {{"f", &fast.f}, {"f", &ref.f}}};
    for (const auto& pair : pairs) {
      const std::vector<double> got = mbgen::evaluate(program, *pair[0].second, values),
                                want = mbgen::evaluate(program, *pair[1].second, values);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t i = 0; i < got.size(); ++i)
        expect_rel(got[i], want[i], std::string(pair[0].first) + "[" + std::to_string(i) + "]");
    }
  }
}

TEST(Kane, SubtreeMomentsEqualTheSumsOverBodies) {
  for (unsigned seed = 60; seed <= 63; ++seed)
    expect_moments_equal_per_body_sums(mbgen::test::random_tree(seed, 8, 0.4), mbgen::ParamMode::kNumeric, seed);
  expect_moments_equal_per_body_sums(mbgen::test::random_tree(64, 8, 0.0), mbgen::ParamMode::kNumeric, 64);
  expect_moments_equal_per_body_sums(mbgen::test::random_tree(65, 6, 0.4), mbgen::ParamMode::kSymbolic, 65);
  expect_moments_equal_per_body_sums(mbgen::test::planar_leg(), mbgen::ParamMode::kSymbolic, 66);
}

// omega_k = sum_i omega_{k,i} qd_i and v_k = sum_i V_{k,i} qd_i; the derivatives
// of omega_{k,i} and V_{k,i} by central differences along q(t) = q0 + v t + a t^2/2.
void expect_consistent_partials(const Model& model, mbgen::ParamMode mode, unsigned seed) {
  const mbgen::SymModel sm(model, mode);
  mbgen::Program program;
  const auto frames = mbgen::joint_frames(sm, program);
  const mbgen::Kinematics kin = mbgen::derive_kinematics(sm, frames, program, mbgen::KinematicsOrder::kVelocity);
  const mbgen::PartialVelocities pv = mbgen::partial_velocities(sm, kin, program);
  const std::size_t nb = model.bodies.size();
  const auto n = static_cast<std::size_t>(sm.dof());
  // per body: omega, v, then per coordinate omega_i, omegad_i, V_i, Vd_i
  const std::size_t per_body = 6 + 12 * n;
  std::vector<ex> out;
  for (std::size_t k = 0; k < nb; ++k) {
    for (int r = 0; r < 3; ++r) {
      ex w = 0, v = 0;
      for (std::size_t i = 0; i < n; ++i) {
        w += pv.omega[k][i][r] * sm.qd[i];
        v += pv.v[k][i][r] * sm.qd[i];
      }
      out.push_back(w - kin.velocity[k].angular[r]);
      out.push_back(v - kin.velocity[k].com[r]);
    }
    for (std::size_t i = 0; i < n; ++i)
      for (const auto* p : {&pv.omega, &pv.omega_dot, &pv.v, &pv.v_dot})
        out.insert(out.end(), (*p)[k][i].begin(), (*p)[k][i].end());
  }
  const double h = mbgen::tol::kFiniteDiffStep, tol = mbgen::tol::kFirstDerivativeFd;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 3; ++trial) {
    const State s = mbgen::test::random_state(rng, sm.dof(), 1.0);
    mbgen::ValueMap v0, vp, vm;
    mbgen::test::bind(sm, s, v0);
    mbgen::test::bind(sm, mbgen::test::along_motion(s, h), vp);
    mbgen::test::bind(sm, mbgen::test::along_motion(s, -h), vm);
    const std::vector<double> x0 = mbgen::evaluate(program, out, v0), xp = mbgen::evaluate(program, out, vp),
                              xm = mbgen::evaluate(program, out, vm);
    for (std::size_t k = 0; k < nb; ++k) {
      const std::size_t o = k * per_body;
      for (std::size_t r = 0; r < 6; ++r) EXPECT_NEAR(x0[o + r], 0.0, mbgen::tol::kSymbolicVsReference) << k;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t which : {0, 6}) {  // omega_i -> omegad_i, V_i -> Vd_i
          for (std::size_t r = 0; r < 3; ++r) {
            const std::size_t at = o + 6 + 12 * i + which + r;
            const double fd = (xp[at] - xm[at]) / (2 * h), want = x0[at + 3];
            EXPECT_NEAR(fd, want, tol * (1 + std::abs(want))) << "body " << k << " coordinate " << i;
          }
        }
    }
  }
}

TEST(Kane, PartialVelocitiesAreConsistentOnTrees) {
  for (unsigned seed = 50; seed <= 52; ++seed)
    expect_consistent_partials(mbgen::test::random_tree(seed, 7, 0.4), mbgen::ParamMode::kNumeric, seed);
  expect_consistent_partials(mbgen::test::random_tree(53, 5, 0.0), mbgen::ParamMode::kSymbolic, 53);
  expect_consistent_partials(mbgen::test::planar_leg(), mbgen::ParamMode::kNumeric, 54);
}

}  // namespace
