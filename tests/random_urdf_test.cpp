// The URDF loader accepts every random valid tree of shared/tools/random-urdf.py
// (branches, shuffled document order, prismatic and fixed joints).
#include "cli_runner.hpp"
#include "model_io.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

const std::string kScript = MBGEN_SOURCE_DIR "/../shared/tools/random-urdf.py";

// movable joint names in document order, read with a regex (not tinyxml2)
std::vector<std::string> movable_in_document_order(const std::string& text) {
  const std::regex joint(R"re(<joint name="([^"]+)" type="(revolute|continuous|prismatic)")re");
  std::vector<std::string> names;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), joint); it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1]);
  return names;
}

TEST(RandomUrdf, LoaderAcceptsTwentySeeds) {
  if (!std::ifstream(kScript).good()) GTEST_SKIP() << "no " << kScript;
  for (int seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const int dof = 2 + seed % 9;
    const std::string out = std::string(MBGEN_BINARY_DIR "/random_urdf_") + std::to_string(seed) + ".urdf";
    const std::string cmd = "python3 '" + kScript + "' --seed " + std::to_string(seed) + " --dof " +
                            std::to_string(dof) + " --branches " + std::to_string(seed % 4) +
                            " --shuffle --prismatic-fraction 0.3 --fixed-fraction 0.3 --states 0" +
                            (seed % 5 == 0 ? " --planar" : "") + " --out '" + out + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    mbgen::Model m;
    ASSERT_NO_THROW(m = mbgen::load_model(out)) << cmd;
    EXPECT_EQ(m.dof(), dof);
    EXPECT_EQ(m.coordinate_names(), movable_in_document_order(text.str()));
    EXPECT_EQ(m.bodies[0].name, "base_link");
    EXPECT_EQ(m.joints.size() + 1, m.bodies.size());
  }
}

// the largest tree mbgen generates (64 dof, 3D, branched) still generates with every
// function: the derivative functions of a tree this large are loops (the derivative
// recursion over the tree, the regressor over the parameter form), not unrolled n^2 programs
TEST(RandomUrdf, LargestTreeGeneratesEveryFunction) {
  if (!std::ifstream(kScript).good()) GTEST_SKIP() << "no " << kScript;
  const auto dir = mbgen::test::scratch("random_urdf_64");
  const std::string urdf = (dir / "tree64.urdf").string();
  const std::string cmd = "python3 '" + kScript + "' --seed 7 --dof 64 --branches 4 --prismatic-fraction 0.1 --states 0 --out '" +
                          urdf + "' > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const mbgen::test::Outcome r =
      mbgen::test::run_generator(dir, "generate '" + urdf + "' --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string derivatives = mbgen::test::slurp(dir / "out" / "tree64" / "derivatives.hpp");
  EXPECT_NE(derivatives.find("static constexpr int kParent[kDof]"), std::string::npos);
  EXPECT_NE(derivatives.find("products per entry) as loops over the tree"), std::string::npos);
  const std::string regressor = mbgen::test::slurp(dir / "out" / "tree64" / "regressor.hpp");
  EXPECT_NE(regressor.find("std::array<Eigen::Matrix<typename DerivedQ::Scalar, kDof, 10>, kMovingBodyCount> regressor("),
            std::string::npos);
}

}  // namespace
