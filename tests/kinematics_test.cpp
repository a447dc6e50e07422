// World-frame kinematics: poses equal the Lagrange-Euler homogeneous
// transforms, and every velocity and acceleration is the time derivative of
// the quantity below it along a smooth motion q(t) = q0 + v t + a t^2 / 2,
// checked by central differences; the point Jacobian times qd is the velocity
// of the point.
#include "evaluator.hpp"
#include "kinematics.hpp"
#include "lagrange.hpp"
#include "newton_euler.hpp"
#include "program.hpp"
#include "sym_model.hpp"
#include "test_models.hpp"
#include "test_state.hpp"
#include "tolerances.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <random>

namespace {

using GiNaC::ex;
using mbgen::Model;
using mbgen::test::State;

// Layout of one body's outputs in the flattened list.
constexpr int kRotation = 0, kOrigin = 9, kCom = 12, kOmega = 15, kVelOrigin = 18, kVelCom = 21, kAlpha = 24,
              kAccOrigin = 27, kAccCom = 30, kPoint = 33, kPerBody = 36;

void push(std::vector<ex>& out, const mbgen::sym::Vec3& v) { out.insert(out.end(), v.begin(), v.end()); }

Eigen::Vector3d vec(const std::vector<double>& x, std::size_t at) { return {x[at], x[at + 1], x[at + 2]}; }

Eigen::Matrix3d mat(const std::vector<double>& x, std::size_t at) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = x[at + static_cast<std::size_t>(3 * i + j)];
  return m;
}

void expect_near(const Eigen::Vector3d& got, const Eigen::Vector3d& want, double tol, const std::string& what) {
  for (int r = 0; r < 3; ++r) EXPECT_NEAR(got[r], want[r], tol * (1 + std::abs(want[r]))) << what << "[" << r << "]";
}

void expect_consistent_kinematics(const Model& model, mbgen::ParamMode mode, unsigned seed) {
  const mbgen::SymModel sm(model, mode);
  mbgen::Program program;
  const auto frames = mbgen::joint_frames(sm, program);
  const mbgen::Kinematics kin =
      mbgen::derive_kinematics(sm, frames, program, mbgen::KinematicsOrder::kAcceleration);
  const std::size_t nb = model.bodies.size();
  const auto n = static_cast<std::size_t>(sm.dof());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);

  // per body: pose, velocities, accelerations, a random point and its Jacobian
  std::vector<ex> out;
  std::vector<Eigen::Vector3d> points;
  for (std::size_t b = 0; b < nb; ++b) {
    for (const auto& row : kin.pose[b].rotation) push(out, row);
    push(out, kin.pose[b].origin);
    push(out, kin.pose[b].com);
    for (const mbgen::BodyMotion* m : {&kin.velocity[b], &kin.acceleration[b]}) {
      push(out, m->angular);
      push(out, m->origin);
      push(out, m->com);
    }
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    points.push_back(p);
    const mbgen::sym::Vec3 sp{mbgen::exact(p[0]), mbgen::exact(p[1]), mbgen::exact(p[2])};
    push(out, mbgen::sym::Vec3{0, 0, 0});  // slot filled below from J qd
    const std::vector<ex> jac = mbgen::point_jacobian(sm, kin, program, static_cast<int>(b), sp);
    for (std::size_t r = 0; r < 3; ++r) {
      ex jqd = 0;
      for (std::size_t i = 0; i < n; ++i) jqd += jac[r * n + i] * sm.qd[i];
      out[b * kPerBody + kPoint + r] = jqd;
    }
  }
  const std::vector<GiNaC::matrix> reference_pose = mbgen::body_poses(sm);

  const double h = mbgen::tol::kFiniteDiffStep, tol = mbgen::tol::kFirstDerivativeFd;
  for (int trial = 0; trial < 3; ++trial) {
    const State s = mbgen::test::random_state(rng, sm.dof(), 1.0);
    mbgen::ValueMap v0, vp, vm;
    mbgen::test::bind(sm, s, v0);
    mbgen::test::bind(sm, mbgen::test::along_motion(s, h), vp);
    mbgen::test::bind(sm, mbgen::test::along_motion(s, -h), vm);
    const std::vector<double> x0 = mbgen::evaluate(program, out, v0), xp = mbgen::evaluate(program, out, vp),
                              xm = mbgen::evaluate(program, out, vm);
    for (std::size_t b = 0; b < nb; ++b) {
      const std::string name = model.bodies[b].name;
      const std::size_t o = b * kPerBody;
      auto rate = [&](int at) { return Eigen::Vector3d((vec(xp, o + at) - vec(xm, o + at)) / (2 * h)); };
      // pose = the Lagrange-Euler transform 0A_b
      for (unsigned i = 0; i < 3; ++i) {
        for (unsigned j = 0; j < 3; ++j) {
          const double want = mbgen::evaluate(reference_pose[b](i, j), v0);
          EXPECT_NEAR(x0[o + kRotation + 3 * i + j], want, mbgen::tol::kSymbolicVsReference) << name << " R";
        }
        const double want = mbgen::evaluate(reference_pose[b](i, 3), v0);
        EXPECT_NEAR(x0[o + kOrigin + i], want, mbgen::tol::kSymbolicVsReference * (1 + std::abs(want))) << name;
      }
      // omega from dR/dt R^T = [omega x]
      const Eigen::Matrix3d w = (mat(xp, o + kRotation) - mat(xm, o + kRotation)) / (2 * h) *
                                mat(x0, o + kRotation).transpose();
      const Eigen::Vector3d omega_fd(0.5 * (w(2, 1) - w(1, 2)), 0.5 * (w(0, 2) - w(2, 0)), 0.5 * (w(1, 0) - w(0, 1)));
      expect_near(vec(x0, o + kOmega), omega_fd, tol, name + " omega");
      expect_near(vec(x0, o + kVelOrigin), rate(kOrigin), tol, name + " origin velocity");
      expect_near(vec(x0, o + kVelCom), rate(kCom), tol, name + " CoM velocity");
      expect_near(vec(x0, o + kAlpha), rate(kOmega), tol, name + " alpha");
      expect_near(vec(x0, o + kAccOrigin), rate(kVelOrigin), tol, name + " origin acceleration");
      expect_near(vec(x0, o + kAccCom), rate(kVelCom), tol, name + " CoM acceleration");
      // the point: x = o + R p, differenced in double
      const auto point_at = [&](const std::vector<double>& x) {
        return Eigen::Vector3d(vec(x, o + kOrigin) + mat(x, o + kRotation) * points[b]);
      };
      expect_near(vec(x0, o + kPoint), (point_at(xp) - point_at(xm)) / (2 * h), tol, name + " J qd");
    }
  }
}

TEST(Kinematics, ChainsMatchFiniteDifferences) {
  for (unsigned seed = 1; seed <= 3; ++seed)
    expect_consistent_kinematics(mbgen::test::random_tree(seed, 5, 0.0), mbgen::ParamMode::kNumeric, seed);
}

TEST(Kinematics, TreesMatchFiniteDifferences) {
  for (unsigned seed = 10; seed <= 12; ++seed)
    expect_consistent_kinematics(mbgen::test::random_tree(seed, 7, 0.4), mbgen::ParamMode::kNumeric, seed);
}

TEST(Kinematics, SymbolicParametersMatchFiniteDifferences) {
  expect_consistent_kinematics(mbgen::test::random_tree(21, 5, 0.4), mbgen::ParamMode::kSymbolic, 21);
}

TEST(Kinematics, PlanarLegMatchesFiniteDifferences) {
  expect_consistent_kinematics(mbgen::test::planar_leg(), mbgen::ParamMode::kNumeric, 31);
  expect_consistent_kinematics(mbgen::test::planar_leg(), mbgen::ParamMode::kSymbolic, 32);
}

TEST(Kinematics, PathJointsRunFromTheRoot) {
  const Model m = mbgen::test::random_tree(3, 4, 0.0);  // chain, fixed joint after the second body
  EXPECT_EQ(mbgen::path_joints(m, 0), std::vector<int>{});
  EXPECT_EQ(mbgen::path_joints(m, 3), (std::vector<int>{0, 1, 2}));
}

}  // namespace
