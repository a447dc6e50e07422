// Winter's one-stride walking data (Biomechanics and Motor Control of Human
// Movement, 4th ed., Appendix A), read from the CSVs in data/winter/.
#pragma once

#include "gait_fbd.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace mbgen::gait {

/// Frame interval: 105 intervals over 1.501 s (the printed times are rounded to 1 ms).
inline constexpr double kWinterDt = 1.501 / 105.0;
/// Frames with force-plate data; 97-106 are a second contact with GRF = 0.
inline constexpr int kLastForcePlateFrame = 96;
/// Stance on the force plate (heel contact at 28, toe-off at 70).
inline constexpr int kFirstStanceFrame = 28;
inline constexpr int kLastStanceFrame = 69;

/// Joint and segment names in chain order (distal first).
inline constexpr std::array<const char*, kNumSegments> kJointNames = {"ankle", "knee", "hip"};
inline constexpr std::array<const char*, kNumSegments> kSegmentNames = {"foot", "leg", "thigh"};

/// \brief A point's position, velocity and acceleration (m, m/s, m/s^2).
struct PointMotion {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
};

/// \brief A segment angle (Winter's theta, rad, CCW from +x, of the distal->proximal
/// vector), its rate and its acceleration (rad/s, rad/s^2).
struct AngleMotion {
  double theta = 0.0, omega = 0.0, alpha = 0.0;
};

/// \brief What route 2 reads per frame, each [foot/ankle, leg/knee, thigh/hip]: segment
/// angles and CoMs with their tabulated derivatives (Table A.3), and the joint-centre
/// markers with theirs (Table A.2); and, for the pelvis residuals, the 1/2 HAT's
/// angle (hip -> rib cage) and CoM (Table A.3(d)).
struct FrameKinematics {
  std::array<AngleMotion, kNumSegments> segment;
  std::array<PointMotion, kNumSegments> com;
  std::array<PointMotion, kNumSegments> joint;
  AngleMotion hat;
  PointMotion hat_com;
};

/// \brief The stride as routes 1 and 2 need it, one entry per frame.
struct WinterStride {
  std::vector<int> frame;            ///< source frame numbers, 1..106
  std::vector<std::string> phase;    ///< swing, stance or stance_no_forceplate
  std::vector<ChainFrame> chain;     ///< kinematics (A.3), joint centres (A.2), GRF at COP (A.5)
  std::vector<FrameKinematics> kinematics;  ///< angles, CoMs (A.3), joint markers (A.2), route 2
  std::vector<ChainLoads> winter;    ///< Winter's Table A.5 loads on foot@ankle, leg@knee, thigh@hip
  std::array<SegmentParams, kNumSegments> params;  ///< from subject_parameters.csv
  SegmentParams hat_params;          ///< the 1/2 HAT's, from subject_parameters.csv
  double body_mass = 0.0;
};

/// \brief Read the stride from `dir` (force_plate, kinematics_{foot,leg,thigh,half_hat},
/// markers_filtered, reactions_moments and subject_parameters CSVs).
/// Joint centres: ankle = lateral malleolus, knee = lateral femoral epicondyle,
/// hip = greater trochanter (filtered markers). The COP lies on the floor, y = 0.
/// \throw DataError naming file, line and column on a missing file or column, a bad
///        number, or files whose frame columns disagree.
WinterStride load_winter(const std::filesystem::path& dir);

/// \brief The comparison set a frame belongs to: "stance", "swing", or "" (no force plate).
std::string comparison_phase(int frame);

}  // namespace mbgen::gait
