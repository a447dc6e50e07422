// The forward-mode Jacobian of a Program (differentiate.hpp) against the
// program itself: d tau / dq and d tau / dqd of inverse_dynamics equal central
// finite differences of the evaluated tau, and d tau / dqdd equals the mass
// matrix of the same derivation, on the chin-up model and a random 3D tree.
#include "cse.hpp"
#include "differentiate.hpp"
#include "evaluator.hpp"
#include "model_io.hpp"
#include "newton_euler.hpp"
#include "paths.hpp"
#include "program.hpp"
#include "sym_model.hpp"
#include "test_models.hpp"
#include "test_state.hpp"
#include "tolerances.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

std::vector<GiNaC::ex> as_ex(const std::vector<GiNaC::realsymbol>& s) { return {s.begin(), s.end()}; }

long flops(const mbgen::Program& program, const std::vector<GiNaC::ex>& entries) {
  std::vector<mbgen::Output> outputs;
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (!entries[i].is_zero()) outputs.push_back({fmt::format("x[{}]", i), entries[i]});
  const mbgen::OpCount ops = mbgen::count_ops(program, outputs);
  return ops.adds + ops.muls + ops.divs;
}

/// The Jacobians of inverse_dynamics and the numbers the issue asks for.
struct Sizes {
  std::size_t temporaries_before = 0, temporaries_added = 0;
  std::size_t added_q = 0, added_qd = 0, added_qdd = 0;  ///< by each Jacobian, in that order
  long tau_flops = 0, dtau_dq_flops = 0, dtau_dqd_flops = 0;
  double worst_fd = 0, worst_mass = 0;  ///< largest relative differences seen
};

Sizes expect_jacobians_match(const mbgen::Model& model, unsigned seed) {
  const mbgen::SymModel sm(model, mbgen::ParamMode::kNumeric);
  mbgen::Program program;
  const mbgen::Dynamics dyn = mbgen::derive_dynamics(sm, program);
  Sizes sizes;
  sizes.temporaries_before = program.temps().size();
  const std::vector<GiNaC::ex> dq = mbgen::jacobian(program, dyn.inverse_dynamics, as_ex(sm.q));
  sizes.added_q = program.temps().size() - sizes.temporaries_before;
  const std::vector<GiNaC::ex> dqd = mbgen::jacobian(program, dyn.inverse_dynamics, as_ex(sm.qd));
  sizes.added_qd = program.temps().size() - sizes.temporaries_before - sizes.added_q;
  const std::vector<GiNaC::ex> dqdd = mbgen::jacobian(program, dyn.inverse_dynamics, as_ex(sm.qdd));
  sizes.added_qdd = program.temps().size() - sizes.temporaries_before - sizes.added_q - sizes.added_qd;
  sizes.temporaries_added = program.temps().size() - sizes.temporaries_before;
  sizes.tau_flops = flops(program, dyn.inverse_dynamics);
  sizes.dtau_dq_flops = flops(program, dq);
  sizes.dtau_dqd_flops = flops(program, dqd);

  // one compiled program per quantity, inputs (q, qd, qdd)
  const int n = sm.dof();
  const auto un = static_cast<std::size_t>(n);
  std::vector<GiNaC::ex> inputs = as_ex(sm.q);
  for (const auto& s : sm.qd) inputs.emplace_back(s);
  for (const auto& s : sm.qdd) inputs.emplace_back(s);
  mbgen::CompiledProgram tau(program, inputs, dyn.inverse_dynamics);
  mbgen::CompiledProgram j_q(program, inputs, dq), j_qd(program, inputs, dqd), j_qdd(program, inputs, dqdd);
  mbgen::CompiledProgram mass(program, inputs, dyn.mass_matrix);

  std::mt19937 rng(seed);
  for (int trial = 0; trial < 3; ++trial) {
    const mbgen::test::State s = mbgen::test::random_state(rng, n, 2.0);
    std::vector<double> x = s.q;
    x.insert(x.end(), s.qd.begin(), s.qd.end());
    x.insert(x.end(), s.qdd.begin(), s.qdd.end());
    // central differences in q (block 0) and qd (block 1), one column per coordinate
    const std::vector<double>* analytic[2] = {nullptr, nullptr};
    const std::vector<double> at_q = j_q.run(x), at_qd = j_qd.run(x);
    analytic[0] = &at_q;
    analytic[1] = &at_qd;
    for (std::size_t block = 0; block < 2; ++block) {
      for (std::size_t k = 0; k < un; ++k) {
        const std::size_t at = block * un + k;
        const double h = mbgen::tol::kJacobianFdStep * (1.0 + std::abs(x[at]));
        std::vector<double> xp = x, xm = x;
        xp[at] += h;
        xm[at] -= h;
        const std::vector<double> tp = tau.run(xp), tm = tau.run(xm);
        for (std::size_t i = 0; i < un; ++i) {
          const double fd = (tp[i] - tm[i]) / (2.0 * h);
          const double j = (*analytic[block])[i * un + k];
          sizes.worst_fd = std::max(sizes.worst_fd, std::abs(j - fd) / (1.0 + std::abs(fd)));
          EXPECT_LE(std::abs(j - fd), mbgen::tol::kJacobianFd * (1.0 + std::abs(fd)))
              << (block == 0 ? "dtau/dq(" : "dtau/dqd(") << i << "," << k << ") = " << j << ", fd " << fd;
        }
      }
    }
    // tau is linear in qdd with the mass matrix as its coefficients
    const std::vector<double> at_qdd = j_qdd.run(x), m = mass.run(x);
    for (std::size_t e = 0; e < un * un; ++e) {
      sizes.worst_mass = std::max(sizes.worst_mass, std::abs(at_qdd[e] - m[e]) / (1.0 + std::abs(m[e])));
      EXPECT_NEAR(at_qdd[e], m[e], mbgen::tol::kSymbolicVsReference * (1.0 + std::abs(m[e])))
          << "dtau/dqdd(" << e / un << "," << e % un << ")";
    }
  }
  return sizes;
}

void record(const std::string& model, const Sizes& s) {
  ::testing::Test::RecordProperty(model + "_temporaries", std::to_string(s.temporaries_before));
  ::testing::Test::RecordProperty(model + "_jacobian_temporaries_added", std::to_string(s.temporaries_added));
  ::testing::Test::RecordProperty(model + "_tau_flops", std::to_string(s.tau_flops));
  ::testing::Test::RecordProperty(model + "_dtau_dq_flops", std::to_string(s.dtau_dq_flops));
  ::testing::Test::RecordProperty(model + "_dtau_dqd_flops", std::to_string(s.dtau_dqd_flops));
  std::cout << model << ": " << s.temporaries_before << " temporaries, the three Jacobians add "
            << s.temporaries_added << " (dq " << s.added_q << ", dqd " << s.added_qd << ", dqdd " << s.added_qdd
            << "); flops tau " << s.tau_flops << ", dtau/dq " << s.dtau_dq_flops
            << ", dtau/dqd " << s.dtau_dqd_flops << "; worst relative difference from finite differences "
            << s.worst_fd << ", from M " << s.worst_mass << "\n";
}

TEST(Differentiate, InverseDynamicsJacobiansOfChinup) {
  const mbgen::Model model = mbgen::load_model((mbgen::test::kModelsDir / "chinup14.yaml").string());
  record("chinup14", expect_jacobians_match(model, 16));
}

TEST(Differentiate, InverseDynamicsJacobiansOfRandomTree) {
  const mbgen::Model model = mbgen::load_model((mbgen::test::kTestModelsDir / "random_tree28.urdf").string());
  record("tree28", expect_jacobians_match(model, 28));
}

TEST(Differentiate, InverseDynamicsJacobiansOfSmallTrees) {
  for (unsigned seed = 60; seed <= 62; ++seed) expect_jacobians_match(mbgen::test::random_tree(seed, 6, 0.4), seed);
}

// a quantity that does not depend on x_j has an exactly zero entry and adds no temporary
TEST(Differentiate, StructuralZerosAddNothing) {
  const mbgen::Model model = mbgen::test::random_tree(70, 5, 0.4);  // SymModel keeps a pointer to it
  const mbgen::SymModel sm(model, mbgen::ParamMode::kNumeric);
  mbgen::Program program;
  const mbgen::Dynamics dyn = mbgen::derive_dynamics(sm, program);
  const std::size_t before = program.temps().size();
  const std::vector<GiNaC::ex> dg = mbgen::jacobian(program, dyn.gravity, as_ex(sm.qd));
  EXPECT_EQ(program.temps().size(), before);
  for (const GiNaC::ex& e : dg) EXPECT_TRUE(e.is_zero());
  const std::vector<GiNaC::ex> dm = mbgen::jacobian(program, dyn.mass_matrix, as_ex(sm.qdd));
  EXPECT_EQ(program.temps().size(), before);
  for (const GiNaC::ex& e : dm) EXPECT_TRUE(e.is_zero());
}

TEST(Differentiate, RejectsTemporariesAndRepeats) {
  const mbgen::Model model = mbgen::test::random_tree(71, 3, 0.0);
  const mbgen::SymModel sm(model, mbgen::ParamMode::kNumeric);
  mbgen::Program program;
  const mbgen::Dynamics dyn = mbgen::derive_dynamics(sm, program);
  ASSERT_FALSE(program.temps().empty());
  const GiNaC::ex t = program.temps().front().symbol;
  EXPECT_THROW(mbgen::jacobian(program, dyn.inverse_dynamics, {t}), std::invalid_argument);
  EXPECT_THROW(mbgen::jacobian(program, dyn.inverse_dynamics, {sm.q[0], sm.q[0]}), std::invalid_argument);
  EXPECT_THROW(mbgen::jacobian(program, dyn.inverse_dynamics, {sm.q[0] + sm.q[1]}), std::invalid_argument);
}

}  // namespace
