// mbgen runtime: the rigid-body tree that every part of mbgen works on.
//
// A Model is what the loaders (YAML, URDF) produce after validation, what the
// generator derives symbolic dynamics from, and what the numeric reference
// algorithms in the runtime evaluate. Plain data, Eigen and the standard library
// only, so generated code, tests and user programs can all include it.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace mbgen {

enum class JointType { kRevolute, kPrismatic, kFixed };

/// A rigid body. Its frame is the frame of the joint that carries it (URDF
/// convention: the child link frame coincides with the joint frame).
struct Body {
  std::string name;
  double mass = 0.0;                                      ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          ///< centre of mass in the body frame, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      ///< about the CoM, body-frame axes, kg m^2
  int parent_joint = -1;                                  ///< index into Model::joints, -1 for the root
};

/// A joint between a parent and a child body.
struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent = -1;  ///< index into Model::bodies
  int child = -1;   ///< index into Model::bodies
  /// Pose of the child frame in the parent frame at q = 0: translation xyz (m)
  /// and fixed-axis roll-pitch-yaw (rad), exactly as a URDF <origin>.
  Eigen::Vector3d origin_xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d origin_rpy = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit vector in the child frame
  int coordinate = -1;  ///< index into q for a movable joint, -1 for a fixed one
};

/// A mimic joint (URDF <mimic>): its position follows another joint's,
/// \f$q_{joint} = multiplier \cdot q_{mimicked} + offset\f$, so its velocity and
/// acceleration are multiplier times the mimicked joint's. The mimicked joint may be a
/// mimic itself (a chain); the loaders reject cycles.
struct Mimic {
  int joint = -1;     ///< index into Model::joints: the joint that follows
  int mimicked = -1;  ///< index into Model::joints: the joint it follows, as the file names it
  double multiplier = 1.0;
  double offset = 0.0;  ///< rad or m
};

/// A validated tree of rigid bodies.
///
/// Invariants established by the loaders (model_io):
/// - bodies[0] is the root, welded to the world; world frame = root frame;
/// - joints are in topological order: a joint's parent body is the root or the
///   child of an earlier joint; every other body is the child of exactly one joint;
/// - coordinates[k] is the joint of generalized coordinate q[k] (the model's
///   declared order, for URDF the movable joints in document order), and
///   joints[coordinates[k]].coordinate == k;
/// - a mimic joint (mimics) keeps its coordinate here: q is the full set, and
///   functions of the reduced system (mbgen generate) take the others only.
struct Model {
  std::string name;         ///< identifier (file stem unless the file says otherwise)
  std::string source_path;  ///< file it was read from, for messages only
  std::vector<Body> bodies;
  std::vector<Joint> joints;
  std::vector<int> coordinates;
  std::vector<Mimic> mimics;  ///< in document order; empty for most models
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< m/s^2 in the world frame

  int dof() const { return static_cast<int>(coordinates.size()); }

  /// The joint of generalized coordinate k (q order).
  const Joint& coordinate_joint(int k) const {
    return joints[static_cast<std::size_t>(coordinates[static_cast<std::size_t>(k)])];
  }

  /// Names of the generalized coordinates in q order (the movable joints' names).
  std::vector<std::string> coordinate_names() const {
    std::vector<std::string> names;
    names.reserve(coordinates.size());
    for (int j : coordinates) names.push_back(joints[static_cast<std::size_t>(j)].name);
    return names;
  }

  double total_mass() const {
    double m = 0.0;
    for (const Body& b : bodies) m += b.mass;
    return m;
  }
};

/// Rotation matrix of a URDF rpy triple: R = Rz(yaw) * Ry(pitch) * Rx(roll),
/// computed in the triple's scalar type.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> rpy_to_matrix(const Eigen::Matrix<Scalar, 3, 1>& rpy) {
  using Axis = Eigen::Matrix<Scalar, 3, 1>;
  return (Eigen::AngleAxis<Scalar>(rpy.z(), Axis::UnitZ()) * Eigen::AngleAxis<Scalar>(rpy.y(), Axis::UnitY()) *
          Eigen::AngleAxis<Scalar>(rpy.x(), Axis::UnitX()))
      .toRotationMatrix();
}

/// rpy_to_matrix in double (also for a braced triple).
inline Eigen::Matrix3d rpy_to_matrix(const Eigen::Vector3d& rpy) { return rpy_to_matrix<double>(rpy); }

}  // namespace mbgen
