// Route 2 (generated winter_leg dynamics): exact agreement with route 1 on a motion
// built from the model itself, hand-solvable statics, the moment transfer, the
// CoM-matched coordinates, and acceptance against Winter's Table A.5.
#include "gait_fbd.hpp"
#include "gait_generated.hpp"
#include "paths.hpp"
#include "tolerances.hpp"
#include "winter_data.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <utility>

namespace {

namespace gait = mbgen::gait;
namespace leg = mbgen::models::winter_leg;
using gait::LegState;
using gait::LegVector;
using mbgen::tol::kExactTol;

int body(const char* name) {
  for (int b = 0; b < leg::kBodies; ++b)
    if (std::string(leg::kBodyNames[static_cast<std::size_t>(b)]) == name) return b;
  throw std::out_of_range(name);
}
// chain order of route 1: [foot, shank, thigh]
const std::array<int, gait::kNumSegments> kChainBodies = {body("foot"), body("shank"), body("thigh")};

// q(t) = a + b sin(w t + phi) for every coordinate, phantoms included (a few mm),
// so the generated kinematics have non-zero joint-centre motion too
LegState synthetic_state(double t) {
  constexpr double kW = 2.0 * M_PI / 1.1;
  const LegVector a = (LegVector() << 0.8, 0.9, -1.7, 0.002, -0.001, -0.4, 0.001, 0.003, 1.4).finished();
  const LegVector b = (LegVector() << 0.3, 0.02, 0.4, 0.004, 0.003, 0.5, 0.002, 0.004, 0.3).finished();
  const LegVector phi = (LegVector() << 0.0, 1.0, 0.3, 2.0, 0.5, 0.7, 1.5, 2.5, 1.1).finished();
  LegState x;
  for (int i = 0; i < leg::kDof; ++i) {
    const double s = std::sin(kW * t + phi[i]), c = std::cos(kW * t + phi[i]);
    x.q[i] = a[i] + b[i] * s;
    x.qd[i] = b[i] * kW * c;
    x.qdd[i] = -b[i] * kW * kW * s;
  }
  return x;
}

// route 1's input from the model's own emitted kinematics
gait::ChainFrame chain_frame(const LegState& x, const leg::Parameters<>& p, const gait::Load& external) {
  const auto poses = leg::body_poses(x.q, p);
  const auto com = leg::com_positions(x.q, p);
  const auto acc = leg::com_accelerations(x.q, x.qd, x.qdd, p);
  const auto alpha = leg::angular_accelerations(x.q, x.qd, x.qdd, p);
  gait::ChainFrame f;
  for (int k = 0; k < gait::kNumSegments; ++k) {
    const auto b = static_cast<std::size_t>(kChainBodies[static_cast<std::size_t>(k)]);
    f.segments[static_cast<std::size_t>(k)] = {com[b].head<2>(), acc[b].head<2>(), alpha[b].z(),
                                               poses[b].topRightCorner<2, 1>()};
  }
  f.external = external;
  return f;
}

std::array<gait::SegmentParams, gait::kNumSegments> segment_params(const leg::Parameters<>& p) {
  std::array<gait::SegmentParams, gait::kNumSegments> s;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto b = static_cast<std::size_t>(kChainBodies[k]);
    s[k] = {p.mass[b], p.inertia[b][2]};
  }
  return s;
}

void expect_loads_near(const gait::ChainLoads& a, const gait::ChainLoads& b, double tol, const std::string& what) {
  for (int j = 0; j < gait::kNumSegments; ++j) {
    const auto k = static_cast<std::size_t>(j);
    EXPECT_NEAR(a[k].F.x(), b[k].F.x(), tol) << what << " " << gait::kJointNames[k] << " Fx";
    EXPECT_NEAR(a[k].F.y(), b[k].F.y(), tol) << what << " " << gait::kJointNames[k] << " Fy";
    EXPECT_NEAR(a[k].M, b[k].M, tol) << what << " " << gait::kJointNames[k] << " M";
  }
}

// Route 1 (Newton-Euler by hand, segment by segment) and route 2 (generated
// M qdd + V + G - J^T F, reactions from the phantom sliders) are two derivations of
// the same balance: on a noise-free motion of the model they agree to round-off.
TEST(GaitGeneratedSynthetic, Route2EqualsRoute1WithExternalLoad) {
  for (const char* model : {"winter_leg.yaml", "winter_leg_prosthetic.yaml"}) {
    const leg::Parameters<> p = gait::load_leg_parameters(mbgen::test::model_path(model));
    for (double t = 0.0; t < 1.1; t += 0.137) {
      const LegState x = synthetic_state(t);
      // a ground-like force and free moment at a point fixed in the foot (its CoM plus an offset)
      const auto poses = leg::body_poses(x.q, p);
      const Eigen::Vector4d at = poses[static_cast<std::size_t>(kChainBodies[0])] * Eigen::Vector4d(0.09, -0.04, 0, 1);
      const gait::Load external{{45.0, 520.0}, 1.5, at.head<2>()};
      const gait::ChainLoads route2 = gait::generated_joint_loads(x, external, p);
      const gait::ChainLoads route1 = gait::chain_inverse_dynamics(segment_params(p), chain_frame(x, p, external));
      expect_loads_near(route2, route1, kExactTol, fmt::format("{} t={}", model, t));
    }
  }
}

// Standing still, no contact: each joint carries the weight below it, and its moment
// is the gravity torque of the distal segments, M = sum m g (c_x - p_x) (CCW +,
// mass ahead of the joint), as in gait_fbd_test's hand-solved case.
TEST(GaitGeneratedStatic, MomentsAreGravityTorques) {
  const leg::Parameters<> p = leg::default_parameters();
  LegState x = synthetic_state(0.3);
  x.qd.setZero();
  x.qdd.setZero();
  const auto poses = leg::body_poses(x.q, p);
  const auto com = leg::com_positions(x.q, p);
  const gait::ChainLoads l = gait::generated_joint_loads(x, gait::Load{}, p);
  const double g = gait::kGravity;
  for (int j = 0; j < gait::kNumSegments; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const double px = poses[static_cast<std::size_t>(kChainBodies[k])](0, 3);
    double weight = 0.0, torque = 0.0;
    for (std::size_t s = 0; s <= k; ++s) {
      const auto b = static_cast<std::size_t>(kChainBodies[s]);
      weight += p.mass[b] * g;
      torque += p.mass[b] * g * (com[b].x() - px);
    }
    EXPECT_NEAR(l[k].M, torque, kExactTol) << gait::kJointNames[k];
    EXPECT_NEAR(l[k].F.y(), weight, kExactTol) << gait::kJointNames[k];
    EXPECT_NEAR(l[k].F.x(), 0.0, kExactTol) << gait::kJointNames[k];
  }
}

// The phantoms put the model's knee and ankle on Winter's markers.
TEST(GaitGeneratedWinter, PhantomsPlaceJointCentresOnMarkers) {
  const gait::WinterStride s = gait::load_winter(mbgen::test::kWinterDir.string());
  const leg::Parameters<> p = leg::default_parameters();
  for (std::size_t i = 0; i < s.frame.size(); i += 7) {
    const LegState x = gait::winter_leg_state(s.kinematics[i], p, gait::JointCentres::kMarkers);
    const auto poses = leg::body_poses(x.q, p);
    for (std::size_t k = 0; k < gait::kNumSegments; ++k) {
      const Eigen::Vector2d model = poses[static_cast<std::size_t>(kChainBodies[k])].topRightCorner<2, 1>();
      EXPECT_LT((model - s.kinematics[i].joint[k].p).norm(), kExactTol) << i << " " << k;
    }
  }
}

// The moments are moved from the model's joint (the distal body's origin) to another
// point, here 5-15 mm off: route 1 with its joints at those points agrees to round-off,
// so moments_about has the sign of "load on the distal segment".
TEST(GaitGeneratedSynthetic, MomentsAboutOffsetCentresEqualRoute1) {
  const leg::Parameters<> p = leg::default_parameters();
  const std::array<Eigen::Vector2d, gait::kNumSegments> offset = {
      Eigen::Vector2d(0.012, -0.005), Eigen::Vector2d(-0.008, 0.015), Eigen::Vector2d(0.010, 0.007)};
  for (double t = 0.0; t < 1.1; t += 0.137) {
    const LegState x = synthetic_state(t);
    const auto poses = leg::body_poses(x.q, p);
    const Eigen::Vector4d at = poses[static_cast<std::size_t>(kChainBodies[0])] * Eigen::Vector4d(0.09, -0.04, 0, 1);
    const gait::Load external{{45.0, 520.0}, 1.5, at.head<2>()};
    const auto origin = gait::model_joint_centres(x.q, p);
    std::array<Eigen::Vector2d, gait::kNumSegments> centre;
    gait::ChainFrame f = chain_frame(x, p, external);
    for (std::size_t k = 0; k < centre.size(); ++k) {
      EXPECT_LT((origin[k] - f.segments[k].proximal).norm(), kExactTol) << k;
      centre[k] = origin[k] + offset[k];
      f.segments[k].proximal = centre[k];
    }
    const gait::ChainLoads route2 = gait::moments_about(gait::generated_joint_loads(x, external, p), origin, centre);
    expect_loads_near(route2, gait::chain_inverse_dynamics(segment_params(p), f), kExactTol, fmt::format("t={}", t));
  }
}

// In the CoM-matched mode the generated kinematics reproduce Table A.3 at every frame:
// each body's CoM position, velocity and acceleration, and its angle, rate and
// acceleration. With another CoM in the model (data_com from the human leg, as for
// the prosthetic), the body frames stay where the human leg's put them.
TEST(GaitGeneratedWinter, ComModeReproducesTableA3) {
  const gait::WinterStride s = gait::load_winter(mbgen::test::kWinterDir.string());
  const leg::Parameters<> p = leg::default_parameters();
  leg::Parameters<> moved = p;
  for (int b : kChainBodies) moved.com[static_cast<std::size_t>(b)][0] *= 1.2;
  for (std::size_t i = 0; i < s.frame.size(); ++i) {
    const gait::FrameKinematics& k = s.kinematics[i];
    const LegState x = gait::winter_leg_state(k, p, gait::JointCentres::kComs);
    const auto poses = leg::body_poses(x.q, p);
    const auto c = leg::com_positions(x.q, p);
    const auto v = leg::com_velocities(x.q, x.qd, p);
    const auto a = leg::com_accelerations(x.q, x.qd, x.qdd, p);
    const auto w = leg::angular_velocities(x.q, x.qd, p);
    const auto dw = leg::angular_accelerations(x.q, x.qd, x.qdd, p);
    for (std::size_t seg = 0; seg < gait::kNumSegments; ++seg) {
      const auto b = static_cast<std::size_t>(kChainBodies[seg]);
      const std::string at = fmt::format("frame {} {}", s.frame[i], gait::kSegmentNames[seg]);
      EXPECT_LT((c[b].head<2>() - k.com[seg].p).norm(), kExactTol) << at;
      EXPECT_LT((v[b].head<2>() - k.com[seg].v).norm(), kExactTol) << at;
      EXPECT_LT((a[b].head<2>() - k.com[seg].a).norm(), kExactTol) << at;
      const double phi = std::atan2(poses[b](1, 0), poses[b](0, 0));
      EXPECT_NEAR(std::remainder(phi - (k.segment[seg].theta - M_PI), 2.0 * M_PI), 0.0, kExactTol) << at;
      EXPECT_NEAR(w[b].z(), k.segment[seg].omega, kExactTol) << at;
      EXPECT_NEAR(dw[b].z(), k.segment[seg].alpha, kExactTol) << at;
    }
    const LegState y = gait::winter_leg_state(k, moved, gait::JointCentres::kComs, gait::com_offsets(p));
    const auto moved_poses = leg::body_poses(y.q, moved);
    for (std::size_t b = 0; b < poses.size(); ++b) EXPECT_LT((moved_poses[b] - poses[b]).norm(), kExactTol) << i << b;
  }
}

// With the model's CoMs on Table A.3's, route 2 has route 1's inputs (CoM and angular
// accelerations, joints at the markers after the moment transfer): the two agree to
// round-off at every frame of Winter's stride, for the human leg and, with the frames
// placed by the human leg's CoMs, for a lighter shank and foot (the prosthetic's kind
// of change: masses and inertias, CoMs kept).
TEST(GaitGeneratedWinter, ComModeEqualsRoute1) {
  const gait::WinterStride s = gait::load_winter(mbgen::test::kWinterDir.string());
  const leg::Parameters<> human = leg::default_parameters();
  const leg::Parameters<> light = [&] {
    leg::Parameters<> l = human;
    for (std::size_t seg = 0; seg < 2; ++seg) {  // foot and shank
      const auto b = static_cast<std::size_t>(kChainBodies[seg]);
      l.mass[b] *= 0.391;
      for (double& i : l.inertia[b]) i *= 0.391;
    }
    return l;
  }();
  for (const leg::Parameters<>* p : {&human, &light}) {
    const std::vector<gait::ChainLoads> route2 =
        gait::run_generated(s, *p, gait::JointCentres::kComs, gait::com_offsets(human));
    for (std::size_t i = 0; i < s.frame.size(); ++i) {
      const gait::ChainLoads route1 = gait::chain_inverse_dynamics(segment_params(*p), s.chain[i]);
      expect_loads_near(route2[i], route1, kExactTol,
                        fmt::format("{} frame {}", p == &human ? "human" : "light", s.frame[i]));
    }
  }
}

// Acceptance: route 2 against Winter's Table A.5, stance (28-69) and swing (1-27, 70-96),
// in the CoM-matched mode (the default). The marker and fixed-length modes are printed
// for comparison only: a rigid model on the markers cannot follow Winter's CoMs
// (data/winter/README.md gives their numbers).
TEST(GaitGeneratedWinter, WithinTargetsOfTableA5) {
  const gait::WinterStride s = gait::load_winter(mbgen::test::kWinterDir.string());
  const leg::Parameters<> p = leg::default_parameters();
  const std::array<std::pair<gait::JointCentres, const char*>, 3> modes = {
      {{gait::JointCentres::kComs, "com"}, {gait::JointCentres::kMarkers, "markers"},
       {gait::JointCentres::kFixedLengths, "fixed"}}};
  for (const auto& [centres, name] : modes) {
    const std::vector<gait::ChainLoads> loads = gait::run_generated(s, p, centres);
    for (const char* phase : {"stance", "swing"}) {
      std::vector<bool> pick(s.frame.size());
      for (std::size_t i = 0; i < pick.size(); ++i) pick[i] = gait::comparison_phase(s.frame[i]) == phase;
      for (std::size_t j = 0; j < gait::kNumSegments; ++j)
        for (int q = 0; q < 3; ++q) {
          std::vector<double> e;
          for (std::size_t i = 0; i < loads.size(); ++i) {
            const gait::JointLoad &a = loads[i][j], &w = s.winter[i][j];
            e.push_back(q == 0 ? a.F.x() - w.F.x() : q == 1 ? a.F.y() - w.F.y() : a.M - w.M);
          }
          const gait::ErrorStats st = gait::error_stats(e, pick);
          std::cout << fmt::format("route2 {:<7} {:<6} {:<6} {:<2} rms {:6.3f} max {:6.3f}\n", name, phase,
                                   gait::kJointNames[j], q == 0 ? "Fx" : q == 1 ? "Fy" : "M", st.rms, st.max_abs);
          if (centres != gait::JointCentres::kComs) continue;
          EXPECT_LE(st.rms, q == 2 ? mbgen::tol::kRoute2MomentRms : mbgen::tol::kRoute2ForceRms)
              << phase << " " << gait::kJointNames[j] << " " << q;
        }
    }
  }
}

}  // namespace
