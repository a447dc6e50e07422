// Each joint's child frame in its parent frame as a function of q: the first
// step of every derivation (Newton-Euler, CRBA, world kinematics, Kane).
#pragma once

#include "program.hpp"
#include "sym_model.hpp"

#include <vector>

namespace mbgen {

/// Pose of each joint's child frame in its parent frame as a function of q.
struct JointFrame {
  sym::Mat3 rotation;     ///< child axes in the parent frame
  sym::Vec3 translation;  ///< child origin in the parent frame
};

/// sin/cos of each revolute coordinate are bound once as s<k>, c<k>.
std::vector<JointFrame> joint_frames(const SymModel& model, Program& program);

}  // namespace mbgen
