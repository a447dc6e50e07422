// SymModel::with_axes_along_z turns each body's frame so that its joint axis is z: the
// joint-space dynamics must not change (the generator derives them in whichever frames cost
// fewer operations), the turned joints must be e_z with orthonormal origin rotations, and
// axis-aligned models must keep their structural zeros.
#include "evaluator.hpp"
#include "newton_euler.hpp"
#include "program.hpp"
#include "sym_model.hpp"
#include "test_models.hpp"
#include "tolerances.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using mbgen::Model;
using mbgen::test::random_tree;

double value(const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double(); }

// M, V, G, V + G and tau of both models at random states, in one Program each
void expect_same_dynamics(const Model& model, mbgen::ParamMode mode, unsigned seed) {
  const mbgen::SymModel sm(model, mode);
  const mbgen::SymModel turned = sm.with_axes_along_z();
  mbgen::Program own_program, turned_program;
  const mbgen::Dynamics own = mbgen::derive_dynamics(sm, own_program);
  const mbgen::Dynamics along_z = mbgen::derive_dynamics(turned, turned_program);
  const auto n = static_cast<std::size_t>(sm.dof());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 4; ++trial) {
    mbgen::ValueMap values;
    for (std::size_t k = 0; k < n; ++k) {
      values[sm.q[k]] = u(rng);
      values[sm.qd[k]] = u(rng);
      values[sm.qdd[k]] = u(rng);
    }
    for (const mbgen::ParamInfo& p : sm.params) values[p.symbol] = p.value;
    const auto compare = [&](const std::vector<GiNaC::ex>& a, const std::vector<GiNaC::ex>& b, const char* what) {
      const std::vector<double> x = mbgen::evaluate(own_program, a, values), y = mbgen::evaluate(turned_program, b, values);
      ASSERT_EQ(x.size(), y.size());
      for (std::size_t i = 0; i < x.size(); ++i)
        EXPECT_NEAR(y[i], x[i], mbgen::tol::kSymbolicVsReference * (1 + std::abs(x[i]))) << what << " entry " << i;
    };
    compare(own.mass_matrix, along_z.mass_matrix, "M");
    compare(own.coriolis, along_z.coriolis, "V");
    compare(own.gravity, along_z.gravity, "G");
    compare(own.bias, along_z.bias, "V + G");
    compare(own.inverse_dynamics, along_z.inverse_dynamics, "tau");
  }
}

TEST(AxesAlongZ, SameDynamicsOnRandomTrees) {
  for (unsigned seed = 60; seed <= 63; ++seed)
    expect_same_dynamics(random_tree(seed, 6, 0.4), mbgen::ParamMode::kNumeric, seed);
}

TEST(AxesAlongZ, SameDynamicsWithSymbolicParameters) {
  // the turned CoMs, inertias and joint origins are linear in the model's parameter symbols
  expect_same_dynamics(random_tree(64, 5, 0.4), mbgen::ParamMode::kSymbolic, 64);
}

TEST(AxesAlongZ, EveryJointAxisIsZAndEveryRotationOrthonormal) {
  const Model model = random_tree(65, 7, 0.4);
  const mbgen::SymModel turned = mbgen::SymModel(model, mbgen::ParamMode::kNumeric).with_axes_along_z();
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const mbgen::SymJoint& sj = turned.joints[j];
    if (model.joints[j].coordinate >= 0) {
      EXPECT_TRUE(sj.axis[0].is_zero() && sj.axis[1].is_zero() && (sj.axis[2] - 1).is_zero()) << "joint " << j;
    }
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b) {
        double dot = 0;
        for (std::size_t k = 0; k < 3; ++k) dot += value(sj.rotation[k][a]) * value(sj.rotation[k][b]);
        EXPECT_NEAR(dot, a == b ? 1.0 : 0.0, mbgen::tol::kRoundoff) << "joint " << j << " columns " << a << ", " << b;
      }
  }
}

TEST(AxesAlongZ, AxisAlignedFramesStayStructurallySparse) {
  // a chain whose joints turn about x, y and -z in turn, with axis-aligned origins: the turns
  // are signed permutations, so every rotation entry is 0 or +-1 exactly and no CoM or origin
  // component that was zero becomes non-zero
  Model model = mbgen::test::root_only("aligned");
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ(),
                                  Eigen::Vector3d::UnitY()};
  for (int i = 0; i < 4; ++i)
    mbgen::test::add_body(model, i, mbgen::JointType::kRevolute, {0.3, 0, 0}, {0, 0, i % 2 ? M_PI / 2 : 0.0}, axes[i],
                          1.0 + i, {0.1, 0, 0}, Eigen::Matrix3d::Identity() * 0.01 * (1 + i));
  const mbgen::SymModel sm(model, mbgen::ParamMode::kNumeric);
  const mbgen::SymModel turned = sm.with_axes_along_z();
  int zeros_before = 0, zeros_after = 0;
  for (std::size_t j = 0; j < model.joints.size(); ++j)
    for (std::size_t a = 0; a < 3; ++a) {
      for (std::size_t b = 0; b < 3; ++b) {
        const GiNaC::ex& e = turned.joints[j].rotation[a][b];
        EXPECT_TRUE(e.is_zero() || (e - 1).is_zero() || (e + 1).is_zero()) << "joint " << j << " entry " << a << b << ": " << e;
      }
      zeros_before += sm.joints[j].xyz[a].is_zero() + sm.bodies[j + 1].com[a].is_zero();
      zeros_after += turned.joints[j].xyz[a].is_zero() + turned.bodies[j + 1].com[a].is_zero();
    }
  EXPECT_EQ(zeros_after, zeros_before);
  expect_same_dynamics(model, mbgen::ParamMode::kNumeric, 66);
}

}  // namespace
