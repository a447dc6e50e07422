// Pelvis residuals (generated winter_free_pelvis dynamics): the header against the
// numeric Newton-Euler, the free coordinates' generalized forces against whole-body
// Newton-Euler and against route 1's hip load with Newton-Euler on the 1/2 HAT, on a
// motion of the model itself and on Winter's stride, and the leg's loads against route 1.
#include "gait_fbd.hpp"
#include "gait_pelvis.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "tolerances.hpp"
#include "winter_data.hpp"

#include <mbgen/rnea.hpp>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>

namespace {

namespace gait = mbgen::gait;
namespace pelvis = mbgen::models::winter_free_pelvis;
using gait::PelvisState;
using gait::PelvisVector;
using mbgen::tol::kExact;
using mbgen::tol::kExactTol;

int body(const char* name) {
  for (int b = 0; b < pelvis::kBodies; ++b)
    if (std::string(pelvis::kBodyNames[static_cast<std::size_t>(b)]) == name) return b;
  throw std::out_of_range(name);
}
// route 1's chain order [foot, shank, thigh], then the 1/2 HAT
const std::array<int, gait::kNumSegments> kChainBodies = {body("foot"), body("shank"), body("thigh")};
const int kHat = body("half_hat");

mbgen::Model model() { return mbgen::load_model(mbgen::test::model_path("winter_free_pelvis.yaml")); }

// |a - b| against the scale of b (at least 1 N or N m)
double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

// q(t) = a + b sin(w t + phi) for every coordinate: a walking-like pose (1/2 HAT upright,
// hip flexed, knee bent), phantoms of a few mm, so that every term is exercised
PelvisState synthetic_state(double t) {
  constexpr double kW = 2.0 * M_PI / 1.1;
  const PelvisVector a =
      (PelvisVector() << 0.9, 1.05, 1.55, 0.003, -0.002, 0.2, 0.002, -0.001, -0.4, 0.001, 0.003, 1.4).finished();
  const PelvisVector b =
      (PelvisVector() << 0.3, 0.02, 0.05, 0.002, 0.003, 0.4, 0.004, 0.003, 0.5, 0.002, 0.004, 0.3).finished();
  const PelvisVector phi =
      (PelvisVector() << 0.0, 1.0, 0.3, 2.2, 0.4, 0.6, 2.0, 0.5, 0.7, 1.5, 2.5, 1.1).finished();
  PelvisState x;
  for (int i = 0; i < pelvis::kDof; ++i) {
    const double s = std::sin(kW * t + phi[i]), c = std::cos(kW * t + phi[i]);
    x.q[i] = a[i] + b[i] * s;
    x.qd[i] = b[i] * kW * c;
    x.qdd[i] = -b[i] * kW * kW * s;
  }
  return x;
}

// The header's coordinates, joints and parameters are the model file's, in the order
// gait_pelvis.cpp assumes (its p.origin indices are coordinate indices).
TEST(GaitPelvisModel, HeaderIsTheModelFile) {
  const mbgen::Model m = model();
  ASSERT_EQ(m.dof(), pelvis::kDof);
  ASSERT_EQ(m.joints.size(), static_cast<std::size_t>(pelvis::kDof));
  const pelvis::Parameters<> p = pelvis::default_parameters();
  for (int j = 0; j < pelvis::kDof; ++j) {
    const auto k = static_cast<std::size_t>(j);
    EXPECT_EQ(m.joints[k].name, pelvis::kJointNames[k]);
    EXPECT_EQ(m.joints[k].coordinate, j);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p.origin[k][static_cast<std::size_t>(c)], m.joints[k].origin_xyz[c]);
  }
  const std::vector<std::string> names = m.coordinate_names();
  EXPECT_EQ(names[0], "pelvis_tx");
  EXPECT_EQ(names[1], "pelvis_ty");
  EXPECT_EQ(names[2], "pelvis_rz");
}

// The generated inverse dynamics and mass matrix against the runtime's numeric
// Newton-Euler on the model file, at seeded random states.
TEST(GaitPelvisModel, GeneratedHeaderMatchesNewtonEuler) {
  const mbgen::Model m = model();
  const pelvis::Parameters<> p = pelvis::default_parameters();
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    PelvisVector q, qd, qdd;
    for (int k = 0; k < pelvis::kDof; ++k) {
      q[k] = 2.0 * u(rng);
      qd[k] = u(rng);
      qdd[k] = u(rng);
    }
    const Eigen::VectorXd tau = mbgen::inverse_dynamics(m, Eigen::VectorXd(q), Eigen::VectorXd(qd), Eigen::VectorXd(qdd));
    EXPECT_LT(relative(pelvis::inverse_dynamics(q, qd, qdd, p), tau), kExact) << trial;
    EXPECT_LT(relative(pelvis::mass_matrix(q, p), mbgen::mass_matrix(m, Eigen::VectorXd(q))), kExact) << trial;
  }
}

// Whole-body Newton-Euler, by hand from the model's own kinematics: the free coordinates'
// generalized forces are the net force and the moment about the 1/2 HAT origin O that
// the root must supply, (F, M) = sum_b (m_b (a_b + g y), I_b alpha_b + (c_b - O) x
// m_b (a_b + g y)) - (F_ext, M_ext + (x_ext - O) x F_ext). Standing still, this is the
// weight and its torque about O, the hand-solvable case.
TEST(GaitPelvisSynthetic, ResidualIsWholeBodyNewtonEuler) {
  const pelvis::Parameters<> p = pelvis::default_parameters();
  for (const bool still : {false, true}) {
    for (double t = 0.0; t < 1.1; t += 0.137) {
      PelvisState x = synthetic_state(t);
      if (still) {
        x.qd.setZero();
        x.qdd.setZero();
      }
      const auto poses = pelvis::body_poses(x.q, p);
      const auto com = pelvis::com_positions(x.q, p);
      const auto acc = pelvis::com_accelerations(x.q, x.qd, x.qdd, p);
      const auto alpha = pelvis::angular_accelerations(x.q, x.qd, x.qdd, p);
      // a ground-like load at a point fixed in the foot
      const Eigen::Vector4d at = poses[static_cast<std::size_t>(kChainBodies[0])] * Eigen::Vector4d(0.09, -0.04, 0, 1);
      const gait::Load external = still ? gait::Load{} : gait::Load{{45.0, 520.0}, 1.5, at.head<2>()};
      const Eigen::Vector2d o = gait::free_pelvis_origin(x.q, p);
      Eigen::Vector2d force = -external.F;
      double moment = -external.M - gait::cross2(external.point - o, external.F);
      for (int b = 0; b < pelvis::kBodies; ++b) {
        const auto k = static_cast<std::size_t>(b);
        const Eigen::Vector2d f = p.mass[k] * (acc[k].head<2>() + Eigen::Vector2d(0.0, gait::kGravity));
        force += f;
        moment += p.inertia[k][2] * alpha[k].z() + gait::cross2(com[k].head<2>() - o, f);
      }
      const gait::JointLoad r = gait::generated_pelvis_residual(x, external, p);
      const std::string what = fmt::format("t={} still={}", t, still);
      EXPECT_NEAR(r.F.x(), force.x(), kExactTol) << what;
      EXPECT_NEAR(r.F.y(), force.y(), kExactTol) << what;
      EXPECT_NEAR(r.M, moment, kExactTol) << what;
      if (still) {
        double weight = 0.0;
        for (double mass : p.mass) weight += mass * gait::kGravity;
        EXPECT_NEAR(r.F.y(), weight, kExactTol) << what;
        EXPECT_NEAR(r.F.x(), 0.0, kExactTol) << what;
      }
    }
  }
}

// Route 1 (Newton-Euler segment by segment from the foot up, then on the 1/2 HAT with
// the hip load) against the generated residual, on the model's own motion: two
// derivations of one balance, equal to round-off; and the leg loads from the phantoms
// against route 1's.
TEST(GaitPelvisSynthetic, ResidualEqualsRoute1HipLoadOnTheHat) {
  const pelvis::Parameters<> p = pelvis::default_parameters();
  std::array<gait::SegmentParams, gait::kNumSegments> params;
  for (std::size_t k = 0; k < params.size(); ++k) {
    const auto b = static_cast<std::size_t>(kChainBodies[k]);
    params[k] = {p.mass[b], p.inertia[b][2]};
  }
  const auto h = static_cast<std::size_t>(kHat);
  const gait::SegmentParams hat{p.mass[h], p.inertia[h][2]};
  for (double t = 0.0; t < 1.1; t += 0.137) {
    const PelvisState x = synthetic_state(t);
    const auto poses = pelvis::body_poses(x.q, p);
    const auto com = pelvis::com_positions(x.q, p);
    const auto acc = pelvis::com_accelerations(x.q, x.qd, x.qdd, p);
    const auto alpha = pelvis::angular_accelerations(x.q, x.qd, x.qdd, p);
    const Eigen::Vector4d at = poses[static_cast<std::size_t>(kChainBodies[0])] * Eigen::Vector4d(0.09, -0.04, 0, 1);
    const gait::Load external{{45.0, 520.0}, 1.5, at.head<2>()};
    gait::ChainFrame f;
    for (std::size_t k = 0; k < gait::kNumSegments; ++k) {
      const auto b = static_cast<std::size_t>(kChainBodies[k]);
      f.segments[k] = {com[b].head<2>(), acc[b].head<2>(), alpha[b].z(), poses[b].topRightCorner<2, 1>()};
    }
    f.external = external;
    const gait::ChainLoads route1 = gait::chain_inverse_dynamics(params, f);
    const gait::PointMotion hat_com{com[h].head<2>(), Eigen::Vector2d::Zero(), acc[h].head<2>()};
    const gait::JointLoad check = gait::residual_from_hip_load(hat, hat_com, alpha[h].z(), route1[2],
                                                               f.segments[2].proximal, gait::free_pelvis_origin(x.q, p));
    const gait::JointLoad r = gait::generated_pelvis_residual(x, external, p);
    const std::string what = fmt::format("t={}", t);
    EXPECT_NEAR(r.F.x(), check.F.x(), kExactTol) << what;
    EXPECT_NEAR(r.F.y(), check.F.y(), kExactTol) << what;
    EXPECT_NEAR(r.M, check.M, kExactTol) << what;
    const gait::ChainLoads legs = gait::free_pelvis_joint_loads(x.q, gait::free_pelvis_tau(x, external, p), p);
    for (std::size_t j = 0; j < gait::kNumSegments; ++j) {
      EXPECT_NEAR(legs[j].F.x(), route1[j].F.x(), kExactTol) << what << " " << gait::kJointNames[j];
      EXPECT_NEAR(legs[j].F.y(), route1[j].F.y(), kExactTol) << what << " " << gait::kJointNames[j];
      EXPECT_NEAR(legs[j].M, route1[j].M, kExactTol) << what << " " << gait::kJointNames[j];
    }
  }
}

// Driven by Winter's stride, every CoM of the model follows Table A.3 (position and
// acceleration) and every angle its theta and alpha: the residual sees route 1's inputs.
TEST(GaitPelvisWinter, ModelFollowsTableA3) {
  const gait::WinterStride s = gait::load_winter(mbgen::test::kWinterDir);
  const pelvis::Parameters<> p = pelvis::default_parameters();
  const auto h = static_cast<std::size_t>(kHat);
  for (std::size_t i = 0; i < s.frame.size(); ++i) {
    const gait::FrameKinematics& k = s.kinematics[i];
    const PelvisState x = gait::free_pelvis_state(k, p);
    const auto com = pelvis::com_positions(x.q, p);
    const auto acc = pelvis::com_accelerations(x.q, x.qd, x.qdd, p);
    const auto alpha = pelvis::angular_accelerations(x.q, x.qd, x.qdd, p);
    const auto poses = pelvis::body_poses(x.q, p);
    EXPECT_LT((com[h].head<2>() - k.hat_com.p).norm(), kExactTol) << i;
    EXPECT_LT((acc[h].head<2>() - k.hat_com.a).norm(), kExactTol) << i;
    EXPECT_NEAR(alpha[h].z(), k.hat.alpha, kExactTol) << i;
    EXPECT_NEAR(std::atan2(poses[h](1, 0), poses[h](0, 0)), std::remainder(k.hat.theta, 2.0 * M_PI), kExactTol) << i;
    for (std::size_t seg = 0; seg < gait::kNumSegments; ++seg) {
      const auto b = static_cast<std::size_t>(kChainBodies[seg]);
      EXPECT_LT((com[b].head<2>() - k.com[seg].p).norm(), kExactTol) << i << " " << seg;
      EXPECT_LT((acc[b].head<2>() - k.com[seg].a).norm(), kExactTol) << i << " " << seg;
      EXPECT_NEAR(alpha[b].z(), k.segment[seg].alpha, kExactTol) << i << " " << seg;
      const double world = std::atan2(poses[b](1, 0), poses[b](0, 0));
      EXPECT_NEAR(std::remainder(world - (k.segment[seg].theta - M_PI), 2.0 * M_PI), 0.0, kExactTol) << i << " " << seg;
    }
  }
}

// The check on the measured stride: the generated residual equals Newton-Euler on
// the 1/2 HAT with route 1's hip load at every frame, to 1e-9 of each quantity's scale over
// the stride; and the model's leg loads (moments at the markers) equal route 1's.
TEST(GaitPelvisWinter, ResidualEqualsRoute1AtEveryFrame) {
  const gait::WinterStride s = gait::load_winter(mbgen::test::kWinterDir);
  std::vector<gait::ChainLoads> route1;
  for (const gait::ChainFrame& f : s.chain) route1.push_back(gait::chain_inverse_dynamics(s.params, f));
  const gait::PelvisResiduals r = gait::run_pelvis_residuals(s, route1, pelvis::default_parameters());
  ASSERT_EQ(r.generated.size(), s.frame.size());
  std::array<double, 3> scale{};
  for (const gait::JointLoad& l : r.route1) {
    scale[0] = std::max(scale[0], std::abs(l.F.x()));
    scale[1] = std::max(scale[1], std::abs(l.F.y()));
    scale[2] = std::max(scale[2], std::abs(l.M));
  }
  // the residuals are loads of the size of the 1/2 HAT's weight and its moment arms, not round-off
  EXPECT_GT(scale[1], s.hat_params.m * gait::kGravity);
  for (std::size_t i = 0; i < s.frame.size(); ++i) {
    const gait::JointLoad& g = r.generated[i];
    const gait::JointLoad& c = r.route1[i];
    EXPECT_LE(std::abs(g.F.x() - c.F.x()), kExactTol * scale[0]) << "frame " << s.frame[i];
    EXPECT_LE(std::abs(g.F.y() - c.F.y()), kExactTol * scale[1]) << "frame " << s.frame[i];
    EXPECT_LE(std::abs(g.M - c.M), kExactTol * scale[2]) << "frame " << s.frame[i];
    EXPECT_LT((r.about[i] - s.kinematics[i].hat_com.p).norm(), kExactTol) << "frame " << s.frame[i];
    for (std::size_t j = 0; j < gait::kNumSegments; ++j) {
      EXPECT_NEAR(r.legs[i][j].F.x(), route1[i][j].F.x(), kExactTol) << s.frame[i] << " " << gait::kJointNames[j];
      EXPECT_NEAR(r.legs[i][j].F.y(), route1[i][j].F.y(), kExactTol) << s.frame[i] << " " << gait::kJointNames[j];
      EXPECT_NEAR(r.legs[i][j].M, route1[i][j].M, kExactTol) << s.frame[i] << " " << gait::kJointNames[j];
    }
  }
}

// A bad model (the hip off the 1/2 HAT's x axis) is refused, not turned into wrong numbers.
TEST(GaitPelvisModel, HipOffTheHatAxisIsRefused) {
  pelvis::Parameters<> p = pelvis::default_parameters();
  p.origin[3][1] = 0.01;  // hip_x
  const gait::WinterStride s = gait::load_winter(mbgen::test::kWinterDir);
  EXPECT_THROW(gait::free_pelvis_state(s.kinematics[0], p), std::invalid_argument);
}

}  // namespace
