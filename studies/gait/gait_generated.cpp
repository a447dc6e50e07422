#include "gait_generated.hpp"

#include "model_io.hpp"

#include <mbgen/jacobian.hpp>
#include <mbgen/parameters.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace mbgen::gait {
namespace {

// q indices of winter_leg (models/winter_leg.yaml `coordinates`)
enum Coord { kHipX, kHipY, kThigh, kKneeX, kKneeY, kKnee, kAnkleX, kAnkleY, kAnkle };

constexpr int body_index(const char* name) {
  for (int b = 0; b < leg::kBodies; ++b) {
    const char* a = leg::kBodyNames[static_cast<std::size_t>(b)];
    int i = 0;
    while (a[i] != '\0' && a[i] == name[i]) ++i;
    if (a[i] == name[i]) return b;
  }
  return -1;
}
constexpr int kThighBody = body_index("thigh");
constexpr int kShankBody = body_index("shank");
constexpr int kFootBody = body_index("foot");
static_assert(kThighBody > 0 && kShankBody > 0 && kFootBody > 0, "winter_leg body names changed");

// the rotation of a body's frame in the x-y plane, from its generated pose
Eigen::Matrix2d planar_rotation(const Eigen::Matrix4d& pose) { return pose.topLeftCorner<2, 2>(); }

}  // namespace

Phantom phantom(const PointMotion& joint, const PointMotion& base, double phi, double omega, double alpha,
                double length) {
  const Eigen::Vector2d e(std::cos(phi), std::sin(phi)), n(-std::sin(phi), std::cos(phi));
  // w = joint - (base + L e), in the world
  const Eigen::Vector2d w = joint.p - base.p - length * e;
  const Eigen::Vector2d wd = joint.v - base.v - length * omega * n;
  const Eigen::Vector2d wdd = joint.a - base.a - length * (alpha * n - omega * omega * e);
  // d = (e.w, n.w); e' = omega n, n' = -omega e
  Phantom p;
  p.d = {e.dot(w), n.dot(w)};
  p.dd = {e.dot(wd) + omega * n.dot(w), n.dot(wd) - omega * e.dot(w)};
  p.ddd = {e.dot(wdd) + 2.0 * omega * n.dot(wd) + alpha * n.dot(w) - omega * omega * e.dot(w),
           n.dot(wdd) - 2.0 * omega * e.dot(wd) - alpha * e.dot(w) - omega * omega * n.dot(w)};
  return p;
}

PointMotion body_origin(const PointMotion& com, double phi, double omega, double alpha, const Eigen::Vector2d& offset) {
  const Eigen::Vector2d r = Eigen::Rotation2Dd(phi) * offset;  // origin -> CoM, world
  const Eigen::Vector2d jr(-r.y(), r.x());                       // z x r
  return {com.p - r, com.v - omega * jr, com.a - alpha * jr + omega * omega * r};
}

ComOffsets com_offsets(const leg::Parameters<>& p) {
  ComOffsets c;
  const std::array<int, kNumSegments> bodies = {kFootBody, kShankBody, kThighBody};
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto& com = p.com[static_cast<std::size_t>(bodies[k])];
    c[k] = {com[0], com[1]};
  }
  return c;
}

LegState winter_leg_state(const FrameKinematics& k, const leg::Parameters<>& p, JointCentres centres) {
  return winter_leg_state(k, p, centres, com_offsets(p));
}

LegState winter_leg_state(const FrameKinematics& k, const leg::Parameters<>& p, JointCentres centres,
                          const ComOffsets& data_com) {
  const AngleMotion& foot = k.segment[0];
  const AngleMotion& shank = k.segment[1];
  const AngleMotion& thigh = k.segment[2];
  // the points the model's ankle, knee and hip follow
  std::array<PointMotion, kNumSegments> joint = k.joint;
  if (centres == JointCentres::kComs) {
    for (std::size_t s = 0; s < joint.size(); ++s) {
      const AngleMotion& a = k.segment[s];
      joint[s] = body_origin(k.com[s], a.theta - M_PI, a.omega, a.alpha, data_com[s]);
    }
  }
  LegState x;
  const PointMotion& hip = joint[2];
  x.q.segment<2>(kHipX) = hip.p;
  x.qd.segment<2>(kHipX) = hip.v;
  x.qdd.segment<2>(kHipX) = hip.a;
  // absolute thigh angle (body x axis = hip -> knee = theta_thigh - pi), relative knee and ankle
  x.q[kThigh] = thigh.theta - M_PI;
  x.qd[kThigh] = thigh.omega;
  x.qdd[kThigh] = thigh.alpha;
  set_relative_angle(x, kKnee, shank, thigh);
  set_relative_angle(x, kAnkle, foot, shank);
  if (centres == JointCentres::kFixedLengths) return x;

  // phantoms: knee relative to hip + L_thigh e, ankle relative to knee + L_shank e
  const double l_thigh = p.origin[kKneeX][0], l_shank = p.origin[kAnkleX][0];
  const Phantom knee = phantom(joint[1], hip, thigh.theta - M_PI, thigh.omega, thigh.alpha, l_thigh);
  const Phantom ankle = phantom(joint[0], joint[1], shank.theta - M_PI, shank.omega, shank.alpha, l_shank);
  x.q.segment<2>(kKneeX) = knee.d;
  x.qd.segment<2>(kKneeX) = knee.dd;
  x.qdd.segment<2>(kKneeX) = knee.ddd;
  x.q.segment<2>(kAnkleX) = ankle.d;
  x.qd.segment<2>(kAnkleX) = ankle.dd;
  x.qdd.segment<2>(kAnkleX) = ankle.ddd;
  return x;
}

LegVector foot_load_generalized_force(const LegVector& q, const leg::Parameters<>& p, const Load& load) {
  return load_generalized_force(leg::body_poses(q, p), leg::com_positions(q, p), leg::com_jacobians(q, p),
                                leg::angular_jacobians(q, p), kFootBody, load);
}

ChainLoads joint_loads_from_tau(const LegVector& q, const LegVector& tau, const leg::Parameters<>& p) {
  const auto poses = leg::body_poses(q, p);
  ChainLoads l;
  l[0] = {planar_rotation(poses[kShankBody]) * tau.segment<2>(kAnkleX), tau[kAnkle]};
  l[1] = {planar_rotation(poses[kThighBody]) * tau.segment<2>(kKneeX), tau[kKnee]};
  l[2] = {tau.segment<2>(kHipX), tau[kThigh]};
  return l;
}

ChainLoads generated_joint_loads(const LegState& x, const Load& external, const leg::Parameters<>& p) {
  const LegVector tau = leg::inverse_dynamics(x.q, x.qd, x.qdd, p) - foot_load_generalized_force(x.q, p, external);
  return joint_loads_from_tau(x.q, tau, p);
}

std::array<Eigen::Vector2d, kNumSegments> model_joint_centres(const LegVector& q, const leg::Parameters<>& p) {
  const auto poses = leg::body_poses(q, p);
  return {poses[kFootBody].topRightCorner<2, 1>(), poses[kShankBody].topRightCorner<2, 1>(),
          poses[kThighBody].topRightCorner<2, 1>()};
}

ChainLoads moments_about(const ChainLoads& loads, const std::array<Eigen::Vector2d, kNumSegments>& from,
                         const std::array<Eigen::Vector2d, kNumSegments>& centre) {
  ChainLoads out = loads;
  for (std::size_t j = 0; j < out.size(); ++j) out[j].M += cross2(from[j] - centre[j], loads[j].F);
  return out;
}

std::vector<ChainLoads> run_generated(const WinterStride& s, const leg::Parameters<>& p, JointCentres centres) {
  return run_generated(s, p, centres, com_offsets(p));
}

std::vector<ChainLoads> run_generated(const WinterStride& s, const leg::Parameters<>& p, JointCentres centres,
                                      const ComOffsets& data_com) {
  std::vector<ChainLoads> loads;
  loads.reserve(s.kinematics.size());
  for (std::size_t i = 0; i < s.kinematics.size(); ++i) {
    const FrameKinematics& k = s.kinematics[i];
    const LegState x = winter_leg_state(k, p, centres, data_com);
    const ChainLoads at_model = generated_joint_loads(x, s.chain[i].external, p);
    // Winter takes the moments about the markers
    loads.push_back(moments_about(at_model, model_joint_centres(x.q, p), {k.joint[0].p, k.joint[1].p, k.joint[2].p}));
  }
  return loads;
}

leg::Parameters<> load_leg_parameters(const std::string& path) {
  const Model model = load_model(path);
  bool same = model.bodies.size() == leg::kBodyNames.size() && model.coordinate_names().size() == leg::kJointNames.size();
  for (std::size_t b = 0; same && b < model.bodies.size(); ++b) same = model.bodies[b].name == leg::kBodyNames[b];
  const auto coords = model.coordinate_names();
  for (std::size_t j = 0; same && j < coords.size(); ++j) same = coords[j] == leg::kJointNames[j];
  if (!same) {
    throw std::invalid_argument(path + ": not a winter_leg model (bodies and coordinates must be those of "
                                "models/winter_leg.yaml, in the same order)");
  }
  return parameters_from_model<leg::Parameters>(model);
}

std::array<PeakLoad, kNumSegments> peak_loads(const std::vector<ChainLoads>& loads, const std::vector<int>& frame,
                                              const std::vector<bool>& pick) {
  std::array<PeakLoad, kNumSegments> peaks;
  for (int j = 0; j < kNumSegments; ++j) {
    PeakLoad& pk = peaks[static_cast<std::size_t>(j)];
    for (std::size_t i = 0; i < loads.size(); ++i) {
      if (!pick[i]) continue;
      const JointLoad& l = loads[i][static_cast<std::size_t>(j)];
      if (pk.force_frame == 0 || l.F.norm() > pk.F.norm()) pk = {frame[i], l.F, pk.moment_frame, pk.M};
      if (pk.moment_frame == 0 || std::abs(l.M) > std::abs(pk.M)) {
        pk.moment_frame = frame[i];
        pk.M = l.M;
      }
    }
  }
  return peaks;
}

}  // namespace mbgen::gait
