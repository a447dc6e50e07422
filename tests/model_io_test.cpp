// Loading the shipped models and the URDF/YAML conventions, by cross-checks:
// URDF vs an equivalent YAML file, hand-derived values, the documented example.
#include "model_io.hpp"
#include "model_text.hpp"
#include "paths.hpp"
#include "tolerances.hpp"

#include <mbgen/rnea.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace {

using mbgen::JointType;
using mbgen::LoadOptions;
using mbgen::Model;
using mbgen::tol::kPrintedDigits;
using mbgen::tol::kRoundoff;
using mbgen::tol::kTwelveDigits;

using mbgen::test::model_path;
const std::string kFixtures = mbgen::test::kTestModelsDir.string() + "/";

TEST(LoadModel, UrdfAndEquivalentYamlGiveTheSameModel) {
  const Model u = mbgen::load_model(model_path("arm3d.urdf"));
  const Model y = mbgen::load_model(kFixtures + "arm3d.yaml");
  EXPECT_EQ(u.name, "arm3d");
  ASSERT_EQ(u.bodies.size(), y.bodies.size());
  ASSERT_EQ(u.joints.size(), y.joints.size());
  EXPECT_EQ(u.coordinates, y.coordinates);
  EXPECT_EQ(u.gravity, y.gravity);
  for (std::size_t i = 0; i < u.bodies.size(); ++i) {
    SCOPED_TRACE(u.bodies[i].name);
    EXPECT_EQ(u.bodies[i].name, y.bodies[i].name);
    EXPECT_EQ(u.bodies[i].parent_joint, y.bodies[i].parent_joint);
    EXPECT_DOUBLE_EQ(u.bodies[i].mass, y.bodies[i].mass);
    EXPECT_EQ(u.bodies[i].com, y.bodies[i].com);
    // the YAML tensors were rotated by a separate script and printed to 17 digits
    EXPECT_LE((u.bodies[i].inertia - y.bodies[i].inertia).norm(), kPrintedDigits);
  }
  for (std::size_t k = 0; k < u.joints.size(); ++k) {
    const mbgen::Joint &a = u.joints[k], &b = y.joints[k];
    SCOPED_TRACE(a.name);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.parent, b.parent);
    EXPECT_EQ(a.child, b.child);
    EXPECT_EQ(a.coordinate, b.coordinate);
    EXPECT_EQ(a.origin_xyz, b.origin_xyz);
    EXPECT_EQ(a.origin_rpy, b.origin_rpy);
    EXPECT_LE((a.axis - b.axis).norm(), kRoundoff);
  }
  EXPECT_EQ(u.coordinate_names(), (std::vector<std::string>{"yaw", "pitch", "extend", "twist"}));
}

TEST(LoadModel, UrdfConventions) {
  const Model m = mbgen::load_model(kFixtures + "urdf_conventions.urdf");
  // root first, joints in tree order, q in document order
  EXPECT_EQ(m.bodies[0].name, "world");
  ASSERT_EQ(m.joints.size(), 3u);
  EXPECT_EQ(m.joints[0].name, "mount");
  EXPECT_EQ(m.joints[1].name, "shoulder");
  EXPECT_EQ(m.joints[2].name, "elbow");
  EXPECT_EQ(m.coordinate_names(), (std::vector<std::string>{"elbow", "shoulder"}));
  for (int k = 0; k < m.dof(); ++k) EXPECT_EQ(m.joints[static_cast<std::size_t>(m.coordinates[static_cast<std::size_t>(k)])].coordinate, k);
  EXPECT_EQ(m.joints[1].type, JointType::kRevolute);  // continuous
  EXPECT_EQ(m.joints[1].axis, Eigen::Vector3d::UnitX());  // URDF default
  EXPECT_LE((m.joints[2].axis - Eigen::Vector3d(0.0, 0.6, 0.8)).norm(), kRoundoff);
  EXPECT_EQ(m.joints[0].coordinate, -1);
  EXPECT_EQ(m.bodies[1].mass, 0.0);
  EXPECT_EQ(m.bodies[1].inertia, Eigen::Matrix3d::Zero());
  EXPECT_EQ(m.gravity, Eigen::Vector3d(0.0, 0.0, -9.81));
}

TEST(LoadModel, GravityOptionOverridesBothFormats) {
  LoadOptions o;
  o.gravity = Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_EQ(mbgen::load_model(model_path("arm3d.urdf"), o).gravity, *o.gravity);
  EXPECT_EQ(mbgen::load_model(model_path("arm2.yaml"), o).gravity, *o.gravity);
  EXPECT_EQ(mbgen::load_model(model_path("arm2.yaml")).gravity, Eigen::Vector3d(0.0, -9.81, 0.0));
}

TEST(LoadModel, UnknownExtensionIsAnError) {
  EXPECT_THROW(mbgen::load_model(MBGEN_SOURCE_DIR "/CMakeLists.txt"), mbgen::ModelError);
}

// arm2: values stated in the task, and the CoM at q = 0 and q = (pi/2, -pi/2) by hand
TEST(ShippedModels, Arm2ByHand) {
  const Model m = mbgen::load_model(model_path("arm2.yaml"));
  EXPECT_EQ(m.coordinate_names(), (std::vector<std::string>{"shoulder", "elbow"}));
  ASSERT_EQ(m.bodies.size(), 3u);
  EXPECT_EQ(m.bodies[1].inertia(2, 2), 0.2);
  EXPECT_EQ(m.bodies[2].inertia(2, 2), 0.1);
  EXPECT_DOUBLE_EQ(m.total_mass(), 3.5);
  // q = 0: both links along x; link2's CoM at 1.0 + 0.35
  Eigen::Vector3d com = mbgen::whole_body_com(m, mbgen::body_poses(m, Eigen::Vector2d::Zero()));
  EXPECT_NEAR(com.x(), (2.0 * 0.45 + 1.5 * 1.35) / 3.5, kRoundoff);
  EXPECT_NEAR(com.y(), 0.0, kRoundoff);
  // shoulder +90 deg: link1 along +y; elbow -90 deg: link2 back along +x from (0, 1)
  com = mbgen::whole_body_com(m, mbgen::body_poses(m, Eigen::Vector2d(M_PI / 2, -M_PI / 2)));
  EXPECT_NEAR(com.x(), 1.5 * 0.35 / 3.5, kRoundoff);
  EXPECT_NEAR(com.y(), (2.0 * 0.45 + 1.5 * 1.0) / 3.5, kRoundoff);
}

TEST(ShippedModels, Leg3RodInertia) {
  const Model m = mbgen::load_model(model_path("leg3.yaml"));
  EXPECT_EQ(m.coordinate_names(), (std::vector<std::string>{"hip", "knee", "ankle"}));
  EXPECT_EQ(m.gravity, Eigen::Vector3d(0.0, -9.81, 0.0));
  const double length[] = {0.4222, 0.434, 0.2581}, mass[] = {10.7894, 3.5113, 0.9417};
  for (int s = 0; s < 3; ++s) {
    const mbgen::Body& b = m.bodies[static_cast<std::size_t>(s + 1)];
    SCOPED_TRACE(b.name);
    EXPECT_EQ(b.mass, mass[s]);
    EXPECT_NEAR(b.com.x(), length[s] / 2, kRoundoff);
    EXPECT_NEAR(b.inertia(2, 2) / (mass[s] * length[s] * length[s] / 12), 1.0, kTwelveDigits);
    EXPECT_EQ(m.joints[static_cast<std::size_t>(s)].axis, Eigen::Vector3d::UnitZ());
    if (s > 0) {
      EXPECT_EQ(m.joints[static_cast<std::size_t>(s)].origin_xyz, Eigen::Vector3d(length[s - 1], 0, 0));
    }
  }
}

// The example in models/README.md is a valid model; measured lengths win.
TEST(ShippedModels, ReadmeExampleLoads) {
  std::ifstream in(model_path("README.md"));
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::size_t section = s.find("### A complete example");
  ASSERT_NE(section, std::string::npos);
  const std::size_t begin = s.find("```yaml\n", section) + 8, end = s.find("```", begin);
  const std::string path = MBGEN_BINARY_DIR "/readme_example.yaml";
  std::ofstream(path) << s.substr(begin, end - begin);
  const Model tall = mbgen::load_model(path);
  EXPECT_EQ(tall.name, "swing_arm");
  EXPECT_EQ(tall.coordinate_names(), (std::vector<std::string>{"elbow", "shoulder"}));
  LoadOptions o;
  o.subject = "short";
  const Model shorter = mbgen::load_model(path, o);
  const mbgen::Joint& grip = shorter.joints[2];
  ASSERT_EQ(grip.name, "grip");
  EXPECT_NEAR(grip.origin_xyz.z(), -0.24 - 0.05, kRoundoff);  // measured forearm + offset
  EXPECT_NEAR(shorter.joints[0].origin_rpy.y(), 10.0 * M_PI / 180.0, kRoundoff);
  o.subject = "nobody";
  EXPECT_THROW(mbgen::load_model(path, o), mbgen::ModelError);
}

TEST(ValidateModel, RejectsHandBuiltInconsistencies) {
  Model m = mbgen::load_model(model_path("arm2.yaml"));
  EXPECT_NO_THROW(mbgen::validate_model(m));
  Model asym = m;
  asym.bodies[1].inertia(0, 1) = 0.01;  // I(1,0) stays 0
  EXPECT_THROW(mbgen::validate_model(asym), mbgen::ModelError);
  Model unordered = m;
  std::swap(unordered.joints[0], unordered.joints[1]);
  EXPECT_THROW(mbgen::validate_model(unordered), mbgen::ModelError);
  Model bad_q = m;
  bad_q.coordinates = {0, 0};
  EXPECT_THROW(mbgen::validate_model(bad_q), mbgen::ModelError);
  Model bad_axis = m;
  bad_axis.joints[0].axis = Eigen::Vector3d(0.0, 0.0, 2.0);
  EXPECT_THROW(mbgen::validate_model(bad_axis), mbgen::ModelError);
  Model nan = m;
  nan.gravity.x() = std::nan("");
  EXPECT_THROW(mbgen::validate_model(nan), mbgen::ModelError);
}

}  // namespace

// Model files spell numbers as XML Schema and YAML do: blanks around an
// attribute and an explicit '+' are allowed, nothing else beyond the one parser.
TEST(ModelText, NumbersOfModelFiles) {
  EXPECT_EQ(mbgen::parse_real("0.25"), 0.25);
  EXPECT_EQ(mbgen::parse_real("  -1.5e2 \n"), -150.0);
  EXPECT_EQ(mbgen::parse_real("+0.5"), 0.5);
  EXPECT_EQ(mbgen::parse_real(".5"), 0.5);
  for (const char* bad : {"", " ", "+", "++1", "+-1", "1,5", "0x10", "inf", "nan", "1e999", "2e9", "1 2", "one"})
    EXPECT_FALSE(mbgen::parse_real(bad).has_value()) << "'" << bad << "'";
}
