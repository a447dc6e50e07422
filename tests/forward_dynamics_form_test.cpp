// The generator's choice between the unrolled and the loop forward dynamics
// (forward_dynamics_form), the tree order it factorises in, and the headers it
// wrote: every shipped model unrolled, the big test models as loops.
#include "forward_dynamics.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "test_models.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using mbgen::test::slurp;

namespace fs = std::filesystem;
using mbgen::ForwardDynamicsForm;
const fs::path& kSource = mbgen::test::kSourceDir;


TEST(ForwardDynamicsForm, ChainUpdateCountIsBinomial) {
  // a chain of n: sum over k of sum over i < k of (i + 1) = C(n + 1, 3)
  for (const int n : {1, 2, 5, 20, 24}) {
    const long expected = static_cast<long>(n + 1) * n * (n - 1) / 6;
    EXPECT_EQ(mbgen::ltdl_update_count(mbgen::coordinate_tree(mbgen::test::planar_chain(1, n))), expected) << n;
  }
}

TEST(ForwardDynamicsForm, RuleSplitsChainsAfterTwentyDof) {
  // kMaxUnrolledUpdates is C(21, 3): the update count of a 20-dof chain
  EXPECT_EQ(mbgen::forward_dynamics_form(mbgen::test::planar_chain(1, 20)), ForwardDynamicsForm::kUnrolled);
  EXPECT_EQ(mbgen::forward_dynamics_form(mbgen::test::planar_chain(1, 21)), ForwardDynamicsForm::kLoop);
  // branching lowers the count: 40 bodies, each hung from a random earlier one, stay unrolled
  EXPECT_EQ(mbgen::forward_dynamics_form(mbgen::test::random_tree(3, 40, 1.0, 0.0, 0.0)), ForwardDynamicsForm::kUnrolled);
}

TEST(ForwardDynamicsForm, ShippedModelsUnrolledBigModelsLoop) {
  for (const char* file : {"arm2.yaml", "arm3d.urdf", "leg3.yaml", "chinup14.yaml", "winter_leg.yaml",
                           "chain3_constrained.yaml"})
    EXPECT_EQ(mbgen::forward_dynamics_form(mbgen::load_model((kSource / "models" / file).string())),
              ForwardDynamicsForm::kUnrolled)
        << file;
  for (const char* file : {"planar_chain24.urdf", "random_tree28.urdf"})
    EXPECT_EQ(mbgen::forward_dynamics_form(mbgen::load_model((kSource / "tests" / "models" / file).string())),
              ForwardDynamicsForm::kLoop)
        << file;
  // and the headers say so: the loop template's packed rows, or the unrolled pivots
  const std::string loop = slurp(fs::path(MBGEN_BINARY_DIR) / "tests" / "mbgen_models" / "mbgen_tree28" / "tree28" /
                                 "forward_dynamics.hpp");
  EXPECT_NE(loop.find("kRowStart"), std::string::npos);
  const std::string unrolled = slurp(kSource / "generated" / "chinup14" / "forward_dynamics.hpp");
  EXPECT_EQ(unrolled.find("kRowStart"), std::string::npos);
  EXPECT_NE(unrolled.find("pivot[13] = "), std::string::npos);
}

// the shuffled random tree: q is in document order, not parents first
TEST(ForwardDynamicsForm, TreeOrderPutsParentsFirst) {
  const mbgen::Model model = mbgen::load_model((kSource / "tests" / "models" / "random_tree28.urdf").string());
  const mbgen::CoordinateTree tree = mbgen::coordinate_tree(model);
  const std::size_t n = tree.coordinate.size();
  ASSERT_EQ(n, 28u);
  std::vector<int> position(n, -1);
  bool identity = true;
  for (std::size_t i = 0; i < n; ++i) {
    position[static_cast<std::size_t>(tree.coordinate[i])] = static_cast<int>(i);
    identity = identity && tree.coordinate[i] == static_cast<int>(i);
    EXPECT_LT(tree.parent[i], static_cast<int>(i));
  }
  EXPECT_FALSE(identity);  // else this test would not test the permutation
  for (const int pos : position) EXPECT_GE(pos, 0);  // a permutation
  // lambda against the model: the nearest movable joint above, through fixed ones
  for (std::size_t i = 0; i < n; ++i) {
    const mbgen::Joint& joint = model.joints[static_cast<std::size_t>(model.coordinates[static_cast<std::size_t>(tree.coordinate[i])])];
    int expected = -1;
    for (int b = joint.parent; b != 0 && expected < 0;) {
      const mbgen::Joint& up = model.joints[static_cast<std::size_t>(model.bodies[static_cast<std::size_t>(b)].parent_joint)];
      if (up.coordinate >= 0) expected = position[static_cast<std::size_t>(up.coordinate)];
      b = up.parent;
    }
    EXPECT_EQ(tree.parent[i], expected) << i;
  }
  // each packed row is the position, then its ancestors nearest first
  ASSERT_EQ(tree.row_start.size(), n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    int j = static_cast<int>(i);
    for (auto t = static_cast<std::size_t>(tree.row_start[i]); t < static_cast<std::size_t>(tree.row_start[i + 1]); ++t) {
      EXPECT_EQ(tree.row[t], j);
      j = j < 0 ? j : tree.parent[static_cast<std::size_t>(j)];
    }
    EXPECT_EQ(j, -1) << i;
  }
}

}  // namespace
