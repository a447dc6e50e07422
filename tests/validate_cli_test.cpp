// `mbgen validate`, run as the real binary: exit codes, stdout, stderr.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

using CliRun = mbgen::test::Outcome;

CliRun run_mbgen(const std::string& args) {
  // one folder per test, so that ctest -j can run them side by side
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return mbgen::test::run_mbgen(mbgen::test::scratch("validate_cli_" + name), args);
}

using mbgen::test::model_path;

TEST(ValidateCli, ListsCoordinatesInOrder) {
  const CliRun r = run_mbgen("validate '" + model_path("chinup14.yaml") + "' --subject A");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const char* names[] = {"bar_x", "bar_z", "hand", "wrist", "elbow", "neck", "shoulder",
                         "waist", "hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"};
  std::size_t at = r.out.find("coordinates: 14\n");
  ASSERT_NE(at, std::string::npos) << r.out;
  for (int k = 0; k < 14; ++k) {
    const std::string line = "  q[" + std::to_string(k) + "] " + names[k] + "\n";
    const std::size_t next = r.out.find(line, at);
    ASSERT_NE(next, std::string::npos) << line << r.out;
    at = next;
  }
  EXPECT_NE(r.out.find("total mass: 69 kg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("whole-body com at q = 0"), std::string::npos);
  EXPECT_NE(r.out.find("shoulder         revolute  upper_arms -> upper_trunk"), std::string::npos) << r.out;
}

TEST(ValidateCli, EveryShippedModelIsValid) {
  for (const char* m : {"chinup14.yaml", "leg3.yaml", "arm2.yaml", "arm3d.urdf"}) {
    const CliRun r = run_mbgen("validate '" + model_path(m) + "'");
    EXPECT_EQ(r.code, 0) << m << ": " << r.err;
  }
  for (const char* s : {"A", "B", "C"}) {
    const CliRun r = run_mbgen(std::string("validate '") + model_path("chinup14.yaml") + "' --subject " + s);
    EXPECT_EQ(r.code, 0) << s << ": " << r.err;
  }
}

TEST(ValidateCli, GravityOption) {
  const CliRun r = run_mbgen("validate '" + model_path("arm3d.urdf") + "' --gravity 0 -9.81 0");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("gravity: [0, -9.81, 0]"), std::string::npos) << r.out;
}

TEST(ValidateCli, InvalidModelExitsTwoWithMessage) {
  const std::string bad = (mbgen::test::kTestModelsDir / "bad" / "two_parents.urdf").string();
  const CliRun r = run_mbgen("validate '" + bad + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.rfind("mbgen: error: " + bad + ":", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("joint 'j2'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("two parents"), std::string::npos) << r.err;
}

TEST(ValidateCli, UnknownSubjectAndMissingFileExitTwo) {
  CliRun r = run_mbgen("validate '" + model_path("chinup14.yaml") + "' --subject Z");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("mbgen: error: "), std::string::npos);
  EXPECT_NE(r.err.find("unknown subject 'Z'"), std::string::npos) << r.err;
  r = run_mbgen("validate /nonexistent/model.urdf");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "mbgen: error: /nonexistent/model.urdf: no such file\n");
}

TEST(ValidateCli, NonFiniteGravityIsRejectedByComponent) {
  struct Case {
    std::string args, message;
  } cases[] = {{"--gravity nan 0 -9.81", "mbgen: error: --gravity: component X is 'nan', not a finite number\n"},
               {"--gravity 0 inf -9.81", "mbgen: error: --gravity: component Y is 'inf', not a finite number\n"},
               {"--gravity 0 0 inf", "mbgen: error: --gravity: component Z is 'inf', not a finite number\n"}};
  for (const Case& c : cases)
    for (const char* verb : {"validate", "generate"}) {
      const std::string out = std::string(MBGEN_BINARY_DIR "/validate_cli_gravity_out");
      const CliRun r = run_mbgen(std::string(verb) + " '" + model_path("arm2.yaml") + "' " + c.args +
                                 (std::string(verb) == "generate" ? " --out '" + out + "'" : ""));
      EXPECT_EQ(r.code, 2) << verb << " " << c.args;
      EXPECT_EQ(r.err, c.message) << verb << " " << c.args;
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
}

TEST(ValidateCli, HelpAndUsageErrors) {
  CliRun r = run_mbgen("validate --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--subject"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--gravity"), std::string::npos) << r.out;
  r = run_mbgen("validate");
  EXPECT_EQ(r.code, 2);
  r = run_mbgen("validate '" + model_path("arm2.yaml") + "' --gravity 1 2");
  EXPECT_EQ(r.code, 2);
}

}  // namespace

// a mimic joint is no coordinate: validate lists the independent ones and the relation, warning about nothing
TEST(ValidateCli, MimicJointIsListedAsARelationNotACoordinate) {
  const std::filesystem::path dir = mbgen::test::scratch("mimic");
  const std::filesystem::path urdf = dir / "gripper.urdf";
  std::ofstream(urdf) << "<robot name=\"gripper\">\n"
                         "  <link name=\"base\"/>\n"
                         "  <link name=\"left\"><inertial><mass value=\"0.1\"/>"
                         "<inertia ixx=\"1e-4\" iyy=\"1e-4\" izz=\"1e-4\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
                         "  <link name=\"right\"><inertial><mass value=\"0.1\"/>"
                         "<inertia ixx=\"1e-4\" iyy=\"1e-4\" izz=\"1e-4\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
                         "  <joint name=\"finger_l\" type=\"prismatic\"><parent link=\"base\"/><child link=\"left\"/>"
                         "<axis xyz=\"0 1 0\"/><limit lower=\"0\" upper=\"0.04\" effort=\"1\" velocity=\"1\"/></joint>\n"
                         "  <joint name=\"finger_r\" type=\"prismatic\"><parent link=\"base\"/><child link=\"right\"/>"
                         "<axis xyz=\"0 -1 0\"/><limit lower=\"0\" upper=\"0.04\" effort=\"1\" velocity=\"1\"/>\n"
                         "    <mimic joint=\"finger_l\" multiplier=\"1\" offset=\"0\"/></joint>\n"
                         "</robot>\n";
  const CliRun r = run_mbgen("validate '" + urdf.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("coordinates: 1 (and 1 mimic joint)\n  q[0] finger_l\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mimic joints: 1\n  joint 'finger_r' = 1 * 'finger_l' + 0 (mimic)"), std::string::npos) << r.out;
}
