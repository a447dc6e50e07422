// Scaling a body from de Leva (1996) to a subject: mass, centre of mass,
// inertia and landmark positions of one or several consecutive table segments
// merged into one rigid body.
#pragma once

#include "anthropometry.hpp"

#include <Eigen/Dense>

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mbgen {

/// Measured values of one body that replace the scaled ones.
struct SegmentOverride {
  std::optional<double> length;  ///< m, from `from` to `to` (parts keep their proportions)
  std::optional<double> mass;    ///< kg, the whole body (all parts, both sides)
};

struct Subject {
  std::string name;
  double height = 0.0;  ///< m
  double mass = 0.0;    ///< kg
  Sex sex = Sex::kMale;
  std::map<std::string, SegmentOverride> overrides;  ///< by body name
};

/// A body made of de Leva segments laid end to end along one straight line.
struct SegmentSpec {
  std::vector<std::string> parts;  ///< de Leva segment names, in order from `from` to `to`
  std::string from;                ///< landmark at the body frame origin
  std::string to;                  ///< landmark at the far end
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();           ///< unit, body frame, from -> to
  Eigen::Vector3d medio_lateral = Eigen::Vector3d::Zero();  ///< unit, perpendicular to axis
  int count = 1;  ///< 2: a left/right pair moving together (mass and inertia doubled)
};

struct ScaledSegment {
  double length = 0.0;  ///< m
  double mass = 0.0;    ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< body frame, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the CoM, body axes
  std::map<std::string, Eigen::Vector3d> landmarks;   ///< every chain endpoint, body frame
};

/// Thrown by scale_segment; the loader adds file and line.
class SegmentError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Length L = table length x height / sample stature; mass = % x body mass;
/// CoM on the axis at the table's fraction of L; inertia m r^2 with the radii
/// about the antero-posterior (sagittal), medio-lateral (transverse) and long
/// (longitudinal) axes; parts combined by the parallel-axis theorem.
ScaledSegment scale_segment(const SegmentSpec& spec, const Subject& subject,
                            const std::optional<SegmentOverride>& measured);

/// The row of `segment` for `sex` whose endpoints are {a, b} in either order,
/// or nullptr.
const DeLevaRow* find_deleva_row(const std::string& segment, Sex sex, const std::string& a,
                                 const std::string& b);

}  // namespace mbgen
