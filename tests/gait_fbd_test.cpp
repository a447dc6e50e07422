// Route 1 (free-body diagrams): hand-solved statics, exact balance on a synthetic
// analytic motion, power balance, and acceptance against Winter's Table A.5.
#include "gait_fbd.hpp"
#include "paths.hpp"
#include "tolerances.hpp"
#include "winter_data.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using mbgen::gait::ChainFrame;
using mbgen::gait::ChainLoads;
using mbgen::gait::cross2;
using mbgen::gait::kGravity;
using mbgen::gait::kNumSegments;
using mbgen::gait::SegmentParams;
using mbgen::tol::kExactTol;
using Eigen::Vector2d;

// (a) Standing still, no ground contact: each joint carries the weight of the
// segments below it, and its moment cancels their gravity torque. For a point mass
// m at c hanging from joint p, moment balance about p gives
//   M + (c - p) x (0, -m g) = 0  =>  M = m g (c_x - p_x),
// i.e. mass x g x horizontal lever arm, CCW positive when the mass is forward.
TEST(GaitFbdStatic, MomentsAreGravityTorquesOfDistalSegments) {
  const std::array<SegmentParams, kNumSegments> params = {{{1.0, 0.003}, {3.0, 0.04}, {6.0, 0.06}}};
  ChainFrame f;  // zero accelerations and zero external load by default
  f.segments[0].com = {0.10, 0.05};   // foot CoM 0.10 m ahead of the ankle
  f.segments[0].proximal = {0.0, 0.08};
  f.segments[1].com = {0.05, 0.30};   // leg leaning forward
  f.segments[1].proximal = {0.12, 0.50};
  f.segments[2].com = {0.20, 0.70};
  f.segments[2].proximal = {0.25, 0.90};
  const ChainLoads l = mbgen::gait::chain_inverse_dynamics(params, f);

  const double g = kGravity;
  // ankle: foot lever 0.10 - 0 = 0.10 m
  EXPECT_NEAR(l[0].M, 1.0 * g * 0.10, kExactTol);
  // knee (x = 0.12): foot lever -0.02 m, leg lever -0.07 m
  EXPECT_NEAR(l[1].M, 1.0 * g * (-0.02) + 3.0 * g * (-0.07), kExactTol);
  // hip (x = 0.25): levers -0.15, -0.20, -0.05 m
  EXPECT_NEAR(l[2].M, 1.0 * g * (-0.15) + 3.0 * g * (-0.20) + 6.0 * g * (-0.05), kExactTol);
  // forces: the weight below each joint, pointing up on the distal segment
  EXPECT_NEAR(l[0].F.y(), 1.0 * g, kExactTol);
  EXPECT_NEAR(l[1].F.y(), 4.0 * g, kExactTol);
  EXPECT_NEAR(l[2].F.y(), 10.0 * g, kExactTol);
  for (const auto& j : l) EXPECT_EQ(j.F.x(), 0.0);
}

// A point's position, velocity and acceleration.
struct PointKin {
  Vector2d p, v, a;
};

// Synthetic gait-like motion of a pinned 3-segment planar leg, analytic in t.
// Angles are Winter's: theta of the distal->proximal vector u = (cos, sin), so a
// point at distance d from the proximal end is q = proximal - d u, and
//   q'' = proximal'' - d (alpha n - omega^2 u),  n = (-sin, cos).
struct SyntheticLeg {
  static constexpr double kW = 2.0 * M_PI / 1.1;  // stride frequency (rad/s)
  std::array<double, kNumSegments> length = {0.20, 0.42, 0.40};  // foot (ankle-toe), leg, thigh
  std::array<double, kNumSegments> com_frac = {0.5, 0.433, 0.433};
  std::array<SegmentParams, kNumSegments> params = {{{0.8, 0.0028}, {2.7, 0.035}, {5.7, 0.054}}};

  // segment angle, rate, acceleration: a + b sin(w t + phi)
  static std::array<double, 3> angle(int k, double t) {
    constexpr double a[] = {0.3, 1.3, 1.6}, b[] = {0.3, 0.5, 0.4}, phi[] = {1.1, 0.7, 0.0};
    const double s = std::sin(kW * t + phi[k]), c = std::cos(kW * t + phi[k]);
    return {a[k] + b[k] * s, b[k] * kW * c, -b[k] * kW * kW * s};
  }
  static PointKin hip(double t) {
    const double w2 = 2.0 * kW;
    return {{1.2 * t + 0.01 * std::sin(w2 * t), 0.9 + 0.02 * std::cos(w2 * t)},
            {1.2 + 0.01 * w2 * std::cos(w2 * t), -0.02 * w2 * std::sin(w2 * t)},
            {-0.01 * w2 * w2 * std::sin(w2 * t), -0.02 * w2 * w2 * std::cos(w2 * t)}};
  }
  // the point at distance d from `base` along -u(theta_k)
  static PointKin along(const PointKin& base, int k, double d, double t) {
    const auto [th, om, al] = angle(k, t);
    const Vector2d u(std::cos(th), std::sin(th)), n(-std::sin(th), std::cos(th));
    return {base.p - d * u, base.v - d * om * n, base.a - d * (al * n - om * om * u)};
  }
  // proximal joints [ankle, knee, hip] and CoMs [foot, leg, thigh]
  std::array<PointKin, kNumSegments> joints(double t) const {
    const PointKin h = hip(t);
    const PointKin k = along(h, 2, length[2], t);
    return {along(k, 1, length[1], t), k, h};
  }
  std::array<PointKin, kNumSegments> coms(double t) const {
    const auto j = joints(t);
    std::array<PointKin, kNumSegments> c;
    for (int s = 0; s < kNumSegments; ++s) c[s] = along(j[s], s, com_frac[s] * length[s], t);
    return c;
  }
  PointKin toe(double t) const { return along(joints(t)[0], 0, length[0], t); }

  // external load on the foot: a ground-like force at the toe plus a free moment
  static mbgen::gait::Load external(const Vector2d& at) { return {{45.0, 520.0}, 1.5, at}; }

  ChainFrame frame(double t) const {
    ChainFrame f;
    const auto j = joints(t);
    const auto c = coms(t);
    for (int s = 0; s < kNumSegments; ++s) {
      f.segments[s] = {c[s].p, c[s].a, angle(s, t)[2], j[s].p};
    }
    f.external = external(toe(t).p);
    return f;
  }
};

// the analytic accelerations really are second derivatives of the positions
TEST(GaitFbdSynthetic, AnalyticAccelerationsMatchFiniteDifferences) {
  const SyntheticLeg leg;
  const double h = 1e-4;
  for (double t = 0.0; t < 1.1; t += 0.137) {
    const auto c0 = leg.coms(t - h), c1 = leg.coms(t), c2 = leg.coms(t + h);
    for (int s = 0; s < kNumSegments; ++s) {
      const Vector2d fd = (c2[s].p - 2.0 * c1[s].p + c0[s].p) / (h * h);
      EXPECT_LT((fd - c1[s].a).norm(), mbgen::tol::kFiniteDiffTol) << "segment " << s << " t " << t;
      EXPECT_LT(((c2[s].p - c0[s].p) / (2 * h) - c1[s].v).norm(), mbgen::tol::kFiniteDiffTol);
    }
  }
}

// (b) Each joint load balances the whole sub-chain below it, computed in one go
// rather than segment by segment:
//   F_k = sum_{i<=k} m_i (a_i + g y) - F_ext
//   M_k = sum_{i<=k} [I_i alpha_i + (c_i - p_k) x m_i (a_i + g y)] - M_ext - (P - p_k) x F_ext
TEST(GaitFbdSynthetic, JointLoadsBalanceTheSubChainBelow) {
  const SyntheticLeg leg;
  for (double t = 0.0; t < 1.1; t += 0.05) {
    const ChainFrame f = leg.frame(t);
    const ChainLoads l = mbgen::gait::chain_inverse_dynamics(leg.params, f);
    for (int k = 0; k < kNumSegments; ++k) {
      const Vector2d pk = f.segments[k].proximal;
      Vector2d force = -f.external.F;
      double moment = -f.external.M - cross2(f.external.point - pk, f.external.F);
      for (int i = 0; i <= k; ++i) {
        const auto& s = f.segments[i];
        const Vector2d ma = leg.params[i].m * (s.com_acc + Vector2d(0.0, kGravity));
        force += ma;
        moment += leg.params[i].I_com * s.alpha + cross2(s.com - pk, ma);
      }
      EXPECT_NEAR((l[k].F - force).norm(), 0.0, kExactTol) << "joint " << k << " t " << t;
      EXPECT_NEAR(l[k].M, moment, kExactTol) << "joint " << k << " t " << t;
    }
  }
}

// Power balance (a different principle from force balance): with pinned joints,
//   dE/dt = P_ext + F_hip . v_hip + M_hip w_thigh + M_ankle (w_foot - w_leg) + M_knee (w_leg - w_thigh),
// where E = sum (m v^2/2 + I w^2/2 + m g y) and M_k acts on the distal segment k.
TEST(GaitFbdSynthetic, PowerBalanceOfTheChain) {
  const SyntheticLeg leg;
  for (double t = 0.0; t < 1.1; t += 0.05) {
    const ChainFrame f = leg.frame(t);
    const ChainLoads l = mbgen::gait::chain_inverse_dynamics(leg.params, f);
    const auto c = leg.coms(t);
    std::array<double, kNumSegments> w{};
    double dE = 0.0;
    for (int s = 0; s < kNumSegments; ++s) {
      const auto [th, om, al] = SyntheticLeg::angle(s, t);
      w[s] = om;
      dE += leg.params[s].m * (c[s].v.dot(c[s].a) + kGravity * c[s].v.y()) + leg.params[s].I_com * om * al;
    }
    const double p_ext = f.external.F.dot(leg.toe(t).v) + f.external.M * w[0];
    const double p_hip = l[2].F.dot(SyntheticLeg::hip(t).v) + l[2].M * w[2];
    const double p_joints = l[0].M * (w[0] - w[1]) + l[1].M * (w[1] - w[2]);
    EXPECT_NEAR(dE, p_ext + p_hip + p_joints, kExactTol) << "t " << t;
  }
}

TEST(GaitFbd, ErrorStatsOverSelectedFrames) {
  const auto s = mbgen::gait::error_stats({3.0, -4.0, 100.0}, {true, true, false});
  EXPECT_EQ(s.n, 2);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(12.5));  // sqrt((9 + 16) / 2)
  EXPECT_EQ(s.max_abs, 4.0);
  EXPECT_EQ(mbgen::gait::error_stats({1.0}, {false}).rms, 0.0);
}

// (c) Acceptance: route 1 on Winter's data reproduces his Table A.5 over frames 1-96.
TEST(GaitFbdWinter, ReproducesTableA5) {
  const auto s = mbgen::gait::load_winter(mbgen::test::kWinterDir.string());
  ASSERT_EQ(s.frame.size(), 106u);
  EXPECT_EQ(mbgen::gait::comparison_phase(28), "stance");
  EXPECT_EQ(mbgen::gait::comparison_phase(70), "swing");
  EXPECT_EQ(mbgen::gait::comparison_phase(97), "");
  for (const char* phase : {"stance", "swing"}) {
    std::vector<bool> pick(s.frame.size());
    for (std::size_t i = 0; i < pick.size(); ++i) pick[i] = mbgen::gait::comparison_phase(s.frame[i]) == phase;
    for (int j = 0; j < kNumSegments; ++j) {
      std::vector<double> ex, ey, em;
      for (std::size_t i = 0; i < s.frame.size(); ++i) {
        const auto l = mbgen::gait::chain_inverse_dynamics(s.params, s.chain[i])[j];
        ex.push_back(l.F.x() - s.winter[i][j].F.x());
        ey.push_back(l.F.y() - s.winter[i][j].F.y());
        em.push_back(l.M - s.winter[i][j].M);
      }
      const std::string what = std::string(mbgen::gait::kJointNames[j]) + " " + phase;
      EXPECT_LE(mbgen::gait::error_stats(em, pick).rms, mbgen::tol::kWinterMomentRms) << what;
      EXPECT_LE(mbgen::gait::error_stats(ex, pick).rms, mbgen::tol::kWinterForceRms) << what;
      EXPECT_LE(mbgen::gait::error_stats(ey, pick).rms, mbgen::tol::kWinterForceRms) << what;
    }
  }
}

}  // namespace
