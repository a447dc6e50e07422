// Kane's equations in the matrix form of Amirouche (gait report, "Equations
// of Motion", eqs 21-30, Appendices 1-2), reduced to the generalized
// coordinates q of the model.
//
// The report works with 9x9 matrices over x = (three rotations per body) and
// the gimbal matrix [W] with {y} = [W]^T {xd}; only the entries of x that are
// joint coordinates survive, and [Vw_k] = [W][V_k] is the partial velocity per
// unit xd. Here that reduction is done up front: for body k and coordinate i,
//   omega_{k,i}  angular velocity of k per unit qd_i      (rows of [omega_k])
//   V_{k,i}      velocity of k's CoM per unit qd_i        (rows of [Vw_k])
// and their time derivatives, all in world axes (the report's N frame), so
//   omega_k = sum_i omega_{k,i} qd_i,   v_k = sum_i V_{k,i} qd_i.
// With I_k the world-axes inertia about the CoM and Omega_k = [omega_k x]:
//   a_ij = sum_k m_k V_{k,i}.V_{k,j}    + omega_{k,i}.(I_k omega_{k,j})     (eq 24)
//   b_ij = sum_k m_k V_{k,i}.Vd_{k,j}   + omega_{k,i}.(I_k omegad_{k,j})    (eq 26)
//   c_ij = sum_k omega_{k,i}.(Omega_k I_k omega_{k,j})                      (eq 27)
//   f_i  = sum_k V_{k,i}.(m_k g)                  (eq 29, gravity only, M_k = 0)
// Sign convention: Kane's equations F + F* = 0 with the generalized inertia
// force F* = -(a qdd + b qd + c qd) and the generalized active force F = f + tau
// give
//   a qdd + (b + c) qd = f + tau,
// tau the joint forces (torque about / force along each joint axis, as in
// newton_euler.hpp). Hence a = M, (b + c) qd = V and f = -G there.
#pragma once

#include "kinematics.hpp"
#include "program.hpp"
#include "sym_model.hpp"

#include <vector>

namespace mbgen {

/// Partial angular velocities and partial CoM velocities, world frame, with
/// their time derivatives; indexed [body][coordinate], zero where q_i does not
/// move body k (and omega, omegad zero for prismatic coordinates).
struct PartialVelocities {
  std::vector<std::vector<sym::Vec3>> omega;      ///< omega_{k,i}(q)
  std::vector<std::vector<sym::Vec3>> omega_dot;  ///< d/dt omega_{k,i}(q, qd)
  std::vector<std::vector<sym::Vec3>> v;          ///< V_{k,i}(q)
  std::vector<std::vector<sym::Vec3>> v_dot;      ///< d/dt V_{k,i}(q, qd)
};

/// \brief Partial velocities by kinematic recursion (no differentiation).
/// \param kinematics: derive_kinematics(..., KinematicsOrder::kVelocity) or higher
/// For a revolute coordinate i of joint j with world axis e and child origin o:
/// \f$\omega_{k,i} = e\f$, \f$\dot\omega_{k,i} = \omega_p \times e\f$ (p the joint's parent body),
/// \f$V_{k,i} = e \times (x_k - o)\f$,
/// \f$\dot V_{k,i} = \dot e \times (x_k - o) + e \times (v_k - v_o)\f$;
/// for a prismatic one \f$V_{k,i} = e\f$ and \f$\dot V_{k,i} = \omega_p \times e\f$.
/// \return the partial velocities of every body, nb x n
PartialVelocities partial_velocities(const SymModel& model, const Kinematics& kinematics, Program& program);

/// Kane's equations a qdd + (b + c) qd = f + tau; matrices n x n row-major.
struct Kane {
  int n = 0;
  std::vector<GiNaC::ex> a;  ///< generalized mass matrix, n*n, symmetric, of q
  std::vector<GiNaC::ex> b;  ///< from the derivatives of the partial velocities, n*n, of (q, qd)
  std::vector<GiNaC::ex> c;  ///< gyroscopic term, n*n, of (q, qd)
  std::vector<GiNaC::ex> f;  ///< generalized active force of gravity, n, of q
};

/// A movable coordinate on the path from the root to a body, with its joint.
struct PathCoordinate {
  std::size_t coordinate;
  std::size_t joint;
  bool revolute;
};

/// The movable coordinates on the path from the root to `body`, root first.
std::vector<PathCoordinate> path_coordinates(const Model& model, int body);

/// \brief R I R^T, bound entry by entry (symmetric, so six temporaries).
/// R I is bound first: a sum multiplied by a rotation entry would be normalised by
/// GiNaC's run-dependent unit and content (program.hpp), and so would the emitted code.
sym::Mat3 world_inertia(const sym::Mat3& r, const sym::Mat3& inertia, Program& program);

/// Kane's matrices of a model with `dof` coordinates, every entry zero.
Kane zero_kane(int dof);

/// \brief Kane's matrices, each entry in O(1) from moments accumulated over subtrees.
/// \param kinematics: derive_kinematics(..., KinematicsOrder::kVelocity) or higher
/// The partial velocities of coordinate i are affine in a body's CoM position x_k and
/// velocity v_k over the subtree S_i that q_i moves: \f$\omega_{k,i} = P_i\f$,
/// \f$V_{k,i} = P_i \times x_k + Q_i\f$, \f$\dot\omega_{k,i} = A_i\f$,
/// \f$\dot V_{k,i} = A_i \times x_k + B_i \times v_k + C_i\f$ (revolute about e through o:
/// P = B = e, Q = o x e, A = de/dt, C = o x A + v_o x e; prismatic: P = A = B = 0, Q = e, C = de/dt).
/// So each sum over bodies of eqs 24-29 is a contraction with the subtree's moments about the
/// world origin (m, sum m x, sum m v, the inertia Theta, sum m x v^T, sum [omega]x I), summed
/// once from the leaves up; for i, j on one path the bodies moved by both are the deeper one's
/// subtree. Equal to kane_equations_per_body (reference/kane_per_body.hpp) to rounding; n^2 entries, O(n) moments.
/// \return a, b, c (n x n) and f (n) as in the file comment, Program-bound
Kane kane_equations(const SymModel& model, const Kinematics& kinematics, Program& program);

/// \brief Kane's method from scratch: joint frames, world kinematics to
/// velocity level, then kane_equations.
/// \param model: symbolic model, any tree with revolute, prismatic and fixed joints
/// \param program: receives the temporaries
/// \return \f$a\ddot q + (b + c)\dot q = f + \tau\f$
Kane derive_kane(const SymModel& model, Program& program);

}  // namespace mbgen
