// Floating and planar joints (URDF floating / planar, YAML free / free2d): written out
// as one-coordinate joints between massless bodies. Checked against the same trees with
// the joints written out by hand, against the documented pose convention computed here
// independently, and the generated headers against the numeric Newton-Euler.
#include "floating_base.hpp"
#include "free2d_walker.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "tolerances.hpp"

#include <mbgen/rnea.hpp>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace {

using mbgen::test::kTestModelsDir;
namespace tol = mbgen::tol;

mbgen::Model load(const std::string& file) { return mbgen::load_model((kTestModelsDir / file).string()); }

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

// M and tau of two models with the same coordinates agree at seeded random states
void expect_same_dynamics(const mbgen::Model& a, const mbgen::Model& b) {
  ASSERT_EQ(a.dof(), b.dof());
  ASSERT_EQ(a.coordinate_names(), b.coordinate_names());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(a.dof()), qd(a.dof()), qdd(a.dof());
    for (int k = 0; k < a.dof(); ++k) {
      q[k] = 2.0 * u(rng);
      qd[k] = u(rng);
      qdd[k] = u(rng);
    }
    EXPECT_LT(relative(mbgen::mass_matrix(a, q), mbgen::mass_matrix(b, q)), tol::kExact);
    EXPECT_LT(relative(mbgen::inverse_dynamics(a, q, qd, qdd), mbgen::inverse_dynamics(b, q, qd, qdd)), tol::kExact);
  }
}

TEST(MultiDofJoint, FloatingIsTheSixJointsWrittenOut) {
  const mbgen::Model m = load("floating_base.urdf");
  EXPECT_EQ(m.dof(), 8);
  const std::vector<std::string> first{"base_tx", "base_ty", "base_tz", "base_rx", "base_ry", "base_rz"};
  const std::vector<std::string> names = m.coordinate_names();
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 6), first);
  expect_same_dynamics(m, load("floating_base_explicit.urdf"));
}

TEST(MultiDofJoint, FloatingPoseConvention) {
  // torso frame = origin * translation (parent axes after the origin) * Rx(rx) Ry(ry) Rz(rz)
  const mbgen::Model m = load("floating_base.urdf");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dof());
  q.head<6>() << 0.3, -0.2, 0.5, 0.7, -0.4, 1.1;
  const auto poses = mbgen::body_poses(m, q);
  std::size_t torso = 0;
  for (std::size_t b = 0; b < m.bodies.size(); ++b)
    if (m.bodies[b].name == "torso") torso = b;
  const Eigen::Matrix3d origin = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d position = Eigen::Vector3d(0.1, 0.2, 1.0) + origin * Eigen::Vector3d(0.3, -0.2, 0.5);
  const Eigen::Matrix3d rotation = origin * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                                   Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                                   Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((poses[torso].translation() - position).norm(), tol::kExact);
  EXPECT_LT((poses[torso].linear() - rotation).cwiseAbs().maxCoeff(), tol::kExact);
}

TEST(MultiDofJoint, Free2dIsTheThreeJointsWrittenOut) {
  const mbgen::Model m = load("free2d_walker.yaml");
  EXPECT_EQ(m.dof(), 7);
  EXPECT_EQ(m.coordinate_names().front(), "pelvis_tx");
  EXPECT_EQ(m.coordinate_names()[1], "pelvis_tz");
  EXPECT_EQ(m.coordinate_names()[2], "pelvis_ry");
  expect_same_dynamics(m, load("free2d_walker_explicit.yaml"));
}

// a generated header's ID, M and FD against the numeric Newton-Euler at seeded states;
// id, mass and fd are the header's functions, N its kDof
template <int N, class Id, class Mass, class Fd>
void expect_header_matches(const mbgen::Model& m, const Id& id, const Mass& mass, const Fd& fd) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::Matrix<double, N, 1> q, qd, qdd;
    for (int k = 0; k < N; ++k) {
      q[k] = 2.0 * u(rng);
      qd[k] = u(rng);
      qdd[k] = u(rng);
    }
    const Eigen::VectorXd tau = mbgen::inverse_dynamics(m, Eigen::VectorXd(q), Eigen::VectorXd(qd), Eigen::VectorXd(qdd));
    EXPECT_LT(relative(id(q, qd, qdd), tau), tol::kExact);
    EXPECT_LT(relative(mass(q), mbgen::mass_matrix(m, Eigen::VectorXd(q))), tol::kExact);
    EXPECT_LT(relative(fd(q, qd, Eigen::Matrix<double, N, 1>(tau)), qdd), tol::kForwardDynamics);
  }
}

TEST(MultiDofJoint, GeneratedHeadersMatchNewtonEuler) {
  {
    namespace g = mbgen::models::floating_base;
    expect_header_matches<g::kDof>(
        load("floating_base.urdf"), [](const auto& q, const auto& qd, const auto& qdd) { return g::inverse_dynamics(q, qd, qdd); },
        [](const auto& q) { return g::mass_matrix(q); },
        [](const auto& q, const auto& qd, const auto& tau) { return g::forward_dynamics(q, qd, tau); });
  }
  {
    namespace g = mbgen::models::free2d_walker;
    expect_header_matches<g::kDof>(
        load("free2d_walker.yaml"), [](const auto& q, const auto& qd, const auto& qdd) { return g::inverse_dynamics(q, qd, qdd); },
        [](const auto& q) { return g::mass_matrix(q); },
        [](const auto& q, const auto& qd, const auto& tau) { return g::forward_dynamics(q, qd, tau); });
  }
}

TEST(MultiDofJoint, BadInput) {
  const std::string planar_skew = R"(<robot name="p"><link name="a"/><link name="b"><inertial><mass value="1"/>
    <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="j" type="planar"><parent link="a"/><child link="b"/><axis xyz="0 0.6 0.8"/></joint></robot>)";
  try {
    mbgen::load_urdf_model_text(planar_skew, "planar_skew.urdf");
    FAIL() << "a planar joint with a skew axis was accepted";
  } catch (const mbgen::ModelError& e) {
    EXPECT_EQ(e.element(), "joint 'j'");
    EXPECT_NE(std::string(e.what()).find("x, y or z"), std::string::npos) << e.what();
  }
  const std::string free_axis = "bodies:\n  - name: a\n  - name: b\n    mass: 1\n    inertia: {ixx: 1, iyy: 1, izz: 1}\n"
                                "joints:\n  - {name: j, type: free, parent: a, child: b, axis: [0, 0, 1]}\n";
  try {
    mbgen::load_yaml_model_text(free_axis, "free_axis.yaml");
    FAIL() << "a free joint with an axis was accepted";
  } catch (const mbgen::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no axis"), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0);
  }
}

}  // namespace
