// World-frame kinematics of every body of a tree, built recursively from the
// joint frames (joint_frames.hpp) with every intermediate bound to a temporary
// of a Program: poses as functions of q, velocities of (q, qd), accelerations
// of (q, qd, qdd), and the linear Jacobian of a point fixed in a body. The
// world frame is the root frame (Model invariants). Kane's method (kane.hpp)
// and, later, the emitted kinematics functions are built on these.
#pragma once

#include "joint_frames.hpp"
#include "program.hpp"
#include "sym_model.hpp"

#include <vector>

namespace mbgen {

/// Pose of a body in the world frame, a function of q.
struct BodyPose {
  sym::Mat3 rotation;  ///< body axes in the world frame: x_world = rotation * x_body + origin
  sym::Vec3 origin;    ///< body-frame origin
  sym::Vec3 com;       ///< centre of mass
};

/// Velocity (of q, qd) or acceleration (of q, qd, qdd) of a body, world frame.
struct BodyMotion {
  sym::Vec3 angular;  ///< angular velocity omega, or angular acceleration alpha
  sym::Vec3 origin;   ///< linear velocity / acceleration of the body-frame origin
  sym::Vec3 com;      ///< linear velocity / acceleration of the centre of mass
};

/// How far derive_kinematics goes: each level includes the ones before it.
enum class KinematicsOrder { kPose, kVelocity, kAcceleration };

struct Kinematics {
  std::vector<BodyPose> pose;              ///< per body
  std::vector<sym::Vec3> joint_axis;       ///< per joint: unit axis in the world frame, zero for a fixed joint
  std::vector<sym::Vec3> joint_offset;     ///< per joint: child origin minus parent origin, world frame
  std::vector<BodyMotion> velocity;        ///< per body; empty below kVelocity
  std::vector<BodyMotion> acceleration;    ///< per body; empty below kAcceleration
};

/// \brief World-frame kinematics of every body, by one pass from the root.
/// \param model: symbolic model (its q, qd, qdd are the inputs)
/// \param frames: joint_frames(model, program), one per joint
/// \param program: receives the temporaries
/// \param order: the highest time derivative wanted
/// Recursion over joint j from parent body p to child c, with axis e and offset r:
/// \f$R_c = R_p R_j(q)\f$, \f$o_c = o_p + r\f$,
/// \f$\omega_c = \omega_p + \dot q e\f$ (revolute),
/// \f$v_c = v_p + \omega_p \times r + \dot q e\f$ (prismatic),
/// \f$\alpha_c = \alpha_p + \ddot q e + \dot q\, \omega_p \times e\f$ (revolute),
/// \f$a_c = a_p + \alpha_p \times r + \omega_p \times (\omega_p \times r) + \ddot q e + 2 \dot q\, \omega_p \times e\f$
/// (prismatic); the CoM at \f$\rho = R c\f$ from the origin adds \f$\omega\times\rho\f$ and
/// \f$\alpha\times\rho + \omega\times(\omega\times\rho)\f$.
/// \return poses, axes, offsets and (as asked) velocities and accelerations
Kinematics derive_kinematics(const SymModel& model, const std::vector<JointFrame>& frames, Program& program,
                             KinematicsOrder order);

/// Joints on the path from the root to `body`, root side first.
std::vector<int> path_joints(const Model& model, int body);

/// Mass, first moment and inertia about the world origin, world axes, per body; entries
/// of the root (body 0) stay zero.
struct WorldInertia {
  std::vector<GiNaC::ex> mass;           ///< m, per body
  std::vector<sym::Vec3> first_moment;   ///< m c (c the CoM), or its sum over a subtree
  std::vector<sym::Mat3> inertia;        ///< R I R^T + m (c.c 1 - c c^T), or its sum; symmetric
};

/// \brief Each body's own mass, first moment and inertia about the world origin.
/// \param kinematics: from derive_kinematics (poses are enough)
WorldInertia body_inertia_world(const SymModel& model, const Kinematics& kinematics, Program& program);

/// \brief The same of every subtree (the body and everything below it), each body's own
/// computed once and summed from the leaves up (children come after their parents in
/// joint order).
/// \param kinematics: from derive_kinematics (poses are enough)
WorldInertia subtree_inertia_world(const SymModel& model, const Kinematics& kinematics, Program& program);

/// \brief World-frame linear Jacobian of a point fixed in a body.
/// \param kinematics: from derive_kinematics (poses and axes are enough)
/// \param body: index into Model::bodies
/// \param point: the point in the body frame, 3
/// Column i is \f$e_i \times (x - o_i)\f$ for a revolute coordinate on the path to the body,
/// \f$e_i\f$ for a prismatic one and zero otherwise (\f$o_i\f$ the origin of the joint's child frame).
/// \return J, 3 x n row-major, with \f$\dot x = J(q)\,\dot q\f$
std::vector<GiNaC::ex> point_jacobian(const SymModel& model, const Kinematics& kinematics, Program& program,
                                      int body, const sym::Vec3& point);

}  // namespace mbgen
