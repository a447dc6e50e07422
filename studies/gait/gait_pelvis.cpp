#include "gait_pelvis.hpp"

#include <mbgen/jacobian.hpp>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace mbgen::gait {
namespace {

// q indices of winter_free_pelvis (models/winter_free_pelvis.yaml `coordinates`); its joints
// come in the same order, so these also index p.origin
enum Coord { kTx, kTy, kRz, kHipX, kHipY, kHip, kKneeX, kKneeY, kKnee, kAnkleX, kAnkleY, kAnkle };

constexpr int body_index(std::string_view name) {
  for (int b = 0; b < pelvis::kBodies; ++b)
    if (name == pelvis::kBodyNames[static_cast<std::size_t>(b)]) return b;
  return -1;
}
constexpr int coordinate_index(std::string_view name) {
  for (int j = 0; j < pelvis::kDof; ++j)
    if (name == pelvis::kJointNames[static_cast<std::size_t>(j)]) return j;
  return -1;
}
constexpr int kHatBody = body_index("half_hat");
constexpr int kThighBody = body_index("thigh");
constexpr int kShankBody = body_index("shank");
constexpr int kFootBody = body_index("foot");
static_assert(kHatBody > 0 && kThighBody > 0 && kShankBody > 0 && kFootBody > 0,
              "winter_free_pelvis body names changed");
static_assert(coordinate_index("pelvis_tx") == kTx && coordinate_index("pelvis_ty") == kTy &&
                  coordinate_index("pelvis_rz") == kRz && coordinate_index("hip_x") == kHipX &&
                  coordinate_index("hip") == kHip && coordinate_index("knee_x") == kKneeX &&
                  coordinate_index("knee") == kKnee && coordinate_index("ankle_x") == kAnkleX &&
                  coordinate_index("ankle") == kAnkle,
              "winter_free_pelvis coordinates changed");

Eigen::Vector2d com_offset(const pelvis::Parameters<>& p, int body) {
  const auto& c = p.com[static_cast<std::size_t>(body)];
  return {c[0], c[1]};
}

Eigen::Matrix2d planar_rotation(const Eigen::Matrix4d& pose) { return pose.topLeftCorner<2, 2>(); }

}  // namespace

PelvisState free_pelvis_state(const FrameKinematics& k, const pelvis::Parameters<>& p) {
  const AngleMotion& foot = k.segment[0];
  const AngleMotion& shank = k.segment[1];
  const AngleMotion& thigh = k.segment[2];
  const AngleMotion& hat = k.hat;
  // body origins whose CoMs follow Table A.3: 1/2 HAT at theta_HAT, leg bodies at theta - pi
  const PointMotion o_hat = body_origin(k.hat_com, hat.theta, hat.omega, hat.alpha, com_offset(p, kHatBody));
  const std::array<int, kNumSegments> leg_bodies = {kFootBody, kShankBody, kThighBody};
  std::array<PointMotion, kNumSegments> o;
  for (std::size_t s = 0; s < o.size(); ++s) {
    const AngleMotion& a = k.segment[s];
    o[s] = body_origin(k.com[s], a.theta - M_PI, a.omega, a.alpha, com_offset(p, leg_bodies[s]));
  }
  PelvisState x;
  x.q.segment<2>(kTx) = o_hat.p;
  x.qd.segment<2>(kTx) = o_hat.v;
  x.qdd.segment<2>(kTx) = o_hat.a;
  x.q[kRz] = hat.theta;
  x.qd[kRz] = hat.omega;
  x.qdd[kRz] = hat.alpha;
  // relative angles: hip = theta_thigh - theta_HAT (the hip origin's 180 deg turn makes the
  // thigh's world angle theta_thigh - pi), knee and ankle as winter_leg
  set_relative_angle(x, kHip, thigh, hat);
  set_relative_angle(x, kKnee, shank, thigh);
  set_relative_angle(x, kAnkle, foot, shank);
  // phantoms: thigh origin relative to the 1/2 HAT's hip point, knee and ankle as winter_leg
  const auto& hip_origin = p.origin[kHipX];
  if (hip_origin[1] != 0.0 || hip_origin[2] != 0.0) {
    throw std::invalid_argument("winter_free_pelvis: the hip must lie on the 1/2 HAT's x axis (origin of hip_x)");
  }
  const Phantom hip = phantom(o[2], o_hat, hat.theta, hat.omega, hat.alpha, hip_origin[0]);
  const Phantom knee = phantom(o[1], o[2], thigh.theta - M_PI, thigh.omega, thigh.alpha, p.origin[kKneeX][0]);
  const Phantom ankle = phantom(o[0], o[1], shank.theta - M_PI, shank.omega, shank.alpha, p.origin[kAnkleX][0]);
  const std::array<std::pair<int, const Phantom*>, 3> phantoms = {{{kHipX, &hip}, {kKneeX, &knee}, {kAnkleX, &ankle}}};
  for (const auto& ph : phantoms) {
    x.q.segment<2>(ph.first) = ph.second->d;
    x.qd.segment<2>(ph.first) = ph.second->dd;
    x.qdd.segment<2>(ph.first) = ph.second->ddd;
  }
  return x;
}

PelvisVector pelvis_foot_load_generalized_force(const PelvisVector& q, const pelvis::Parameters<>& p, const Load& load) {
  return load_generalized_force(pelvis::body_poses(q, p), pelvis::com_positions(q, p), pelvis::com_jacobians(q, p),
                                pelvis::angular_jacobians(q, p), kFootBody, load);
}

PelvisVector free_pelvis_tau(const PelvisState& x, const Load& external, const pelvis::Parameters<>& p) {
  return pelvis::inverse_dynamics(x.q, x.qd, x.qdd, p) - pelvis_foot_load_generalized_force(x.q, p, external);
}

JointLoad generated_pelvis_residual(const PelvisState& x, const Load& external, const pelvis::Parameters<>& p) {
  const PelvisVector tau = free_pelvis_tau(x, external, p);
  return {tau.segment<2>(kTx), tau[kRz]};
}

ChainLoads free_pelvis_joint_loads(const PelvisVector& q, const PelvisVector& tau, const pelvis::Parameters<>& p) {
  const auto poses = pelvis::body_poses(q, p);
  ChainLoads l;
  l[0] = {planar_rotation(poses[kShankBody]) * tau.segment<2>(kAnkleX), tau[kAnkle]};
  l[1] = {planar_rotation(poses[kThighBody]) * tau.segment<2>(kKneeX), tau[kKnee]};
  l[2] = {planar_rotation(poses[kHatBody]) * tau.segment<2>(kHipX), tau[kHip]};
  return l;
}

std::array<Eigen::Vector2d, kNumSegments> free_pelvis_joint_centres(const PelvisVector& q, const pelvis::Parameters<>& p) {
  const auto poses = pelvis::body_poses(q, p);
  return {poses[kFootBody].topRightCorner<2, 1>(), poses[kShankBody].topRightCorner<2, 1>(),
          poses[kThighBody].topRightCorner<2, 1>()};
}

Eigen::Vector2d free_pelvis_origin(const PelvisVector& q, const pelvis::Parameters<>& p) {
  return pelvis::body_poses(q, p)[kHatBody].topRightCorner<2, 1>();
}

JointLoad residual_from_hip_load(const SegmentParams& hat, const PointMotion& com, double alpha, const JointLoad& hip,
                                 const Eigen::Vector2d& hip_point, const Eigen::Vector2d& about) {
  // the thigh's load on the 1/2 HAT is the opposite of the 1/2 HAT's on the thigh
  const SegmentMotion motion{com.p, com.a, alpha, about};
  return segment_proximal_load(hat, motion, Load{-hip.F, -hip.M, hip_point});
}

PelvisResiduals run_pelvis_residuals(const WinterStride& s, const std::vector<ChainLoads>& route1,
                                     const pelvis::Parameters<>& p) {
  if (route1.size() != s.kinematics.size()) throw std::invalid_argument("run_pelvis_residuals: one route 1 load per frame");
  PelvisResiduals r;
  for (std::size_t i = 0; i < s.kinematics.size(); ++i) {
    const FrameKinematics& k = s.kinematics[i];
    const PelvisState x = free_pelvis_state(k, p);
    const PelvisVector tau = free_pelvis_tau(x, s.chain[i].external, p);
    r.generated.push_back({tau.segment<2>(kTx), tau[kRz]});
    const Eigen::Vector2d about = free_pelvis_origin(x.q, p);
    r.about.push_back(about);
    r.route1.push_back(residual_from_hip_load(s.hat_params, k.hat_com, k.hat.alpha, route1[i][2], k.joint[2].p, about));
    // the leg's joint loads of the same run, moments moved to Winter's markers as route 2's
    r.legs.push_back(moments_about(free_pelvis_joint_loads(x.q, tau, p), free_pelvis_joint_centres(x.q, p),
                                   {k.joint[0].p, k.joint[1].p, k.joint[2].p}));
  }
  return r;
}

}  // namespace mbgen::gait
