// The analytical derivative recursion in world axes (rnea_derivatives.hpp) against
// forward-mode differentiation of the Newton-Euler program (differentiate.hpp,
// itself checked against finite differences in differentiate_test): the two
// derivations share nothing but the model, so equal numbers at random states
// check the recursion's formulas, case by case (ancestor rows, descendant rows,
// unrelated branches, prismatic and fixed joints, planar and 3D models).
#include "cse.hpp"
#include "differentiate.hpp"
#include "dynamics_derivatives.hpp"
#include "evaluator.hpp"
#include "joint_frames.hpp"
#include "model_io.hpp"
#include "newton_euler.hpp"
#include "paths.hpp"
#include "program.hpp"
#include "rnea_derivatives.hpp"
#include "sym_model.hpp"
#include "test_models.hpp"
#include "test_state.hpp"
#include "tolerances.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

std::vector<GiNaC::ex> as_ex(const std::vector<GiNaC::realsymbol>& s) { return {s.begin(), s.end()}; }

std::vector<GiNaC::ex> both(const mbgen::InverseDynamicsPartials& p) {
  std::vector<GiNaC::ex> r = p.dtau_dq;
  r.insert(r.end(), p.dtau_dqd.begin(), p.dtau_dqd.end());
  return r;
}

void expect_recursion_matches_forward_mode(const std::string& name, const mbgen::Model& model, unsigned seed) {
  SCOPED_TRACE(name);
  const mbgen::SymModel sm(model, mbgen::ParamMode::kNumeric);
  mbgen::Program program;
  const mbgen::Dynamics dyn = mbgen::derive_dynamics(sm, program);
  const mbgen::InverseDynamicsPartials forward{mbgen::jacobian(program, dyn.inverse_dynamics, as_ex(sm.q)),
                                               mbgen::jacobian(program, dyn.inverse_dynamics, as_ex(sm.qd))};
  const mbgen::InverseDynamicsPartials world =
      mbgen::rnea_partials_world(sm, mbgen::joint_frames(sm, program), program);
  // the recursion leaves an entry out only where row and column do not share a path
  // to the root: forward mode must find no dependence there either
  const std::vector<GiNaC::ex> f = both(forward), w = both(world);
  for (std::size_t e = 0; e < f.size(); ++e)
    EXPECT_TRUE(!w[e].is_zero() || f[e].is_zero()) << "entry " << e << " is left out by the recursion";

  const auto n = static_cast<std::size_t>(sm.dof());
  std::vector<GiNaC::ex> inputs = as_ex(sm.q);
  for (const auto& s : sm.qd) inputs.emplace_back(s);
  for (const auto& s : sm.qdd) inputs.emplace_back(s);
  mbgen::CompiledProgram by_forward(program, inputs, f), by_world(program, inputs, w);
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 3; ++trial) {
    const mbgen::test::State s = mbgen::test::random_state(rng, static_cast<int>(n), 2.0);
    std::vector<double> x = s.q;
    x.insert(x.end(), s.qd.begin(), s.qd.end());
    x.insert(x.end(), s.qdd.begin(), s.qdd.end());
    const std::vector<double> a = by_forward.run(x), b = by_world.run(x);
    // each matrix against its own largest entry: both are exact, they differ by rounding
    for (std::size_t block = 0; block < 2; ++block) {
      double scale = 0;
      for (std::size_t e = 0; e < n * n; ++e) scale = std::max(scale, std::abs(a[block * n * n + e]));
      for (std::size_t e = 0; e < n * n; ++e)
        EXPECT_NEAR(b[block * n * n + e], a[block * n * n + e], mbgen::tol::kSymbolicVsReference * (1.0 + scale))
            << (block == 0 ? "dtau/dq(" : "dtau/dqd(") << e / n << "," << e % n << ")";
    }
  }
  std::cout << name << ": flops of d tau/dq and d tau/dqd, forward mode " << mbgen::count_flops(program, f)
            << ", world recursion " << mbgen::count_flops(program, w) << " (inverse dynamics "
            << mbgen::count_flops(program, dyn.inverse_dynamics) << ")\n";
}

TEST(RneaDerivatives, ShippedModels) {
  for (const char* file : {"chinup14.yaml", "arm2.yaml", "arm3d.urdf", "leg3.yaml", "winter_leg.yaml"})
    expect_recursion_matches_forward_mode(file, mbgen::load_model(mbgen::test::model_path(file)), 11);
}

// random-urdf.py trees: prismatic and fixed joints, branches, shuffled coordinates;
// a floating base (six 1-dof joints) and a planar free pelvis; the benchmarks' 7-dof arm
TEST(RneaDerivatives, TreesFloatingBasesAndTheArm) {
  for (const char* file : {"random_tree5.urdf", "random_tree6.urdf", "random_tree7.urdf", "floating_base.urdf",
                           "free2d_walker.yaml", "random_tree28.urdf"})
    expect_recursion_matches_forward_mode(file, mbgen::load_model((mbgen::test::kTestModelsDir / file).string()), 12);
  expect_recursion_matches_forward_mode(
      "arm7.urdf", mbgen::load_model((mbgen::test::kSourceDir / "bench" / "models" / "arm7.urdf").string()), 13);
}

TEST(RneaDerivatives, SeededRandomTrees) {
  for (unsigned seed = 80; seed <= 83; ++seed)
    expect_recursion_matches_forward_mode("random tree " + std::to_string(seed), mbgen::test::random_tree(seed, 7, 0.4),
                                          seed);
}

// the emitted headers say which form they hold: the random 5-dof tree gets the recursion
// (it costs fewer flops there than forward mode) unrolled, and the 7-dof one as loops over the
// tree with --derivatives loop
TEST(RneaDerivatives, HeadersStateTheirForm) {
  const std::filesystem::path models = std::filesystem::path(MBGEN_BINARY_DIR) / "tests" / "mbgen_models";
  const std::string unrolled = mbgen::test::slurp(models / "mbgen_tree5" / "tree5" / "derivatives.hpp");
  EXPECT_NE(unrolled.find("analytical Newton-Euler derivative recursion in world axes"), std::string::npos);
  const std::string loop = mbgen::test::slurp(models / "mbgen_tree7_loop" / "tree7_loop" / "derivatives.hpp");
  EXPECT_NE(unrolled.find("per entry), unrolled."), std::string::npos);
  EXPECT_NE(loop.find("products per entry) as loops over the tree"), std::string::npos);
  EXPECT_EQ(loop.find("per entry), unrolled."), std::string::npos);
  EXPECT_NE(loop.find("derivatives loop"), std::string::npos);  // the option, in the banner
}

}  // namespace
