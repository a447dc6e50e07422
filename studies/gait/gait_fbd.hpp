// Route 1 of `mbgen gait`: planar inverse dynamics by free-body diagrams
// (Newton-Euler, segment by segment from the foot up), in Winter's convention.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace mbgen::gait {

/// Gravity used by Winter's Table A.5 (swing-phase foot: Ry = m (a_y + g) holds with 9.81).
inline constexpr double kGravity = 9.81;

/// Number of segments and joints in the leg chain: foot/ankle, leg/knee, thigh/hip.
inline constexpr int kNumSegments = 3;

/// \brief Inertial parameters of one planar segment.
struct SegmentParams {
  double m = 0.0;      ///< mass (kg)
  double I_com = 0.0;  ///< moment of inertia about the CoM, out of plane (kg m^2)
};

/// \brief Kinematics of one segment at one instant (world frame, x forward, y up).
struct SegmentMotion {
  Eigen::Vector2d com = Eigen::Vector2d::Zero();      ///< CoM position (m)
  Eigen::Vector2d com_acc = Eigen::Vector2d::Zero();  ///< CoM acceleration (m/s^2)
  double alpha = 0.0;                                 ///< angular acceleration, CCW (rad/s^2)
  Eigen::Vector2d proximal = Eigen::Vector2d::Zero(); ///< proximal joint centre (m)
};

/// \brief A force with its moment, applied to a segment at a point.
struct Load {
  Eigen::Vector2d F = Eigen::Vector2d::Zero();      ///< force (N)
  double M = 0.0;                                   ///< free moment, CCW (N m)
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  ///< where F acts (m)
};

/// \brief The load at a joint, acting on the distal segment at its proximal joint.
struct JointLoad {
  Eigen::Vector2d F = Eigen::Vector2d::Zero();  ///< reaction force (N)
  double M = 0.0;                               ///< joint moment, CCW (N m)
};

/// \brief One instant of the chain: segments from distal (foot) to proximal (thigh),
/// and the external load on the most distal segment (GRF at the COP, or zero).
struct ChainFrame {
  std::array<SegmentMotion, kNumSegments> segments;
  Load external;
};

/// The three joint loads of a frame: [ankle, knee, hip].
using ChainLoads = std::array<JointLoad, kNumSegments>;

/// \brief The z component of the planar cross product \f$a \times b = a_x b_y - a_y b_x\f$.
inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// \brief Newton-Euler for one segment: the load at its proximal joint.
///
/// With \f$R\f$, \f$M\f$ acting at the proximal joint \f$p\f$ and the distal load
/// \f$(F_d, M_d)\f$ at \f$d\f$:
/// \f$R = m(a + g\hat y) - F_d\f$ and
/// \f$M = I\alpha - M_d - (d - c)\times F_d - (p - c)\times R\f$ (moments about the CoM c).
/// \param params: mass and CoM inertia.
/// \param motion: CoM position and acceleration, angular acceleration, proximal joint.
/// \param distal: every load on the segment other than gravity and the proximal joint.
/// \param g: gravitational acceleration (m/s^2), acting along -y.
JointLoad segment_proximal_load(const SegmentParams& params, const SegmentMotion& motion,
                                const Load& distal, double g = kGravity);

/// \brief Inverse dynamics of the chain, from the distal segment up: each joint load on the
/// distal segment is applied, negated, to the next segment at the same joint.
/// \param params: [foot, leg, thigh].
/// \param frame: motion of each segment and the external load on the foot.
/// \return [ankle, knee, hip] loads on the foot, leg and thigh at their proximal joints.
ChainLoads chain_inverse_dynamics(const std::array<SegmentParams, kNumSegments>& params,
                                  const ChainFrame& frame, double g = kGravity);

/// \brief RMS and maximum absolute value of a set of errors.
struct ErrorStats {
  int n = 0;
  double rms = 0.0;
  double max_abs = 0.0;
};

/// \brief RMS and max |e| over the selected entries of `e` (`pick[i]` true); n = 0 gives zeros.
ErrorStats error_stats(const std::vector<double>& e, const std::vector<bool>& pick);

}  // namespace mbgen::gait
