// Pelvis residuals of `mbgen gait`: the generated inverse dynamics of
// models/winter_free_pelvis.yaml (the 1/2 HAT on a planar free joint, the right leg
// at its hip) driven by Winter's measured kinematics and ground reaction. The
// generalized forces on the three free coordinates are the force and moment that the
// unmodelled rest of the body must apply to the 1/2 HAT; route 1's check is
// Newton-Euler on the 1/2 HAT with route 1's hip load.
//
// Why the two agree. The free joint's coordinates move the whole model rigidly (the
// other joints are relative): a change of pelvis_tx (pelvis_ty) translates every body
// along x (y), one of pelvis_rz turns every body about the 1/2 HAT origin O (its CoM).
// By virtual work their generalized forces are therefore the net force and the moment
// about O that the root joint must supply for the whole model:
//   (Fx, Fy) = sum_b m_b (a_b + g y) - F_grf,
//   Mz       = sum_b [ I_b alpha_b + (c_b - O) x m_b (a_b + g y) ] - (cop - O) x F_grf.
// The joint loads between the segments cancel in these sums, so the same numbers come
// from the 1/2 HAT alone with the hip load as its only other load. Route 1 gives that
// load on the thigh, (F_hip, M_hip) at the hip marker p_hip; the thigh pushes back on
// the 1/2 HAT with (-F_hip, -M_hip) there. Newton-Euler on the 1/2 HAT (mass m, I about
// its CoM c = O, acceleration a, angular acceleration alpha):
//   F_res - F_hip - m g y = m a            =>  F_res = m (a + g y) + F_hip,
//   M_res - M_hip + (p_hip - c) x (-F_hip) = I alpha
//                                          =>  M_res = I alpha + M_hip + (p_hip - c) x F_hip,
// which is segment_proximal_load with the distal load (-F_hip, -M_hip) at p_hip and the
// "proximal joint" at c. With every CoM and angle following Table A.3 in both, the two
// are equal to rounding at every frame, whatever the data's noise.
#pragma once

#include "gait_fbd.hpp"
#include "gait_generated.hpp"
#include "winter_data.hpp"
#include "winter_free_pelvis.hpp"

#include <array>
#include <vector>

namespace mbgen::gait {

namespace pelvis = mbgen::models::winter_free_pelvis;

/// A vector over the coordinates of winter_free_pelvis: pelvis_tx, pelvis_ty, pelvis_rz,
/// hip_x, hip_y, hip, knee_x, knee_y, knee, ankle_x, ankle_y, ankle.
using PelvisVector = Eigen::Matrix<double, pelvis::kDof, 1>;

/// \brief The state of winter_free_pelvis at one instant.
struct PelvisState {
  PelvisVector q = PelvisVector::Zero(), qd = PelvisVector::Zero(), qdd = PelvisVector::Zero();
};

/// \brief q, qd, qdd of winter_free_pelvis for one frame of Winter's data.
///
/// Free coordinates: the 1/2 HAT body's origin placed so that its CoM is Winter's
/// Table A.3(d) CoM (the origin itself when the model's CoM offset is 0, as shipped),
/// and pelvis_rz = theta_HAT with its omega and alpha. Hip angle theta_thigh - theta_HAT;
/// knee and ankle as winter_leg_state. The phantoms as winter_leg_state's kComs: each leg
/// body's origin o = c - R(phi) com follows its Table A.3 CoM, and the hip phantom is the
/// thigh's origin relative to the 1/2 HAT's rigid hip point (origin of hip_x), in 1/2 HAT axes.
/// \param k: the frame's segment angles and CoMs (leg and 1/2 HAT).
/// \param p: model parameters (CoM offsets, hip, thigh and shank origins).
PelvisState free_pelvis_state(const FrameKinematics& k, const pelvis::Parameters<>& p);

/// \brief Generalized force of a load on the foot: \f$Q = J_p^T F + J_\omega^T M\f$.
/// \param load: force (N) at a world point and a free moment (N m).
PelvisVector pelvis_foot_load_generalized_force(const PelvisVector& q, const pelvis::Parameters<>& p, const Load& load);

/// \brief All generalized forces of winter_free_pelvis: \f$\tau = M\ddot q + V + G - Q_{ext}\f$
/// (generated inverse_dynamics, the load through the foot's point Jacobian).
PelvisVector free_pelvis_tau(const PelvisState& x, const Load& external, const pelvis::Parameters<>& p);

/// \brief The generated residual: \f$\tau = M\ddot q + V + G - Q_{ext}\f$ on pelvis_tx,
/// pelvis_ty, pelvis_rz: (Fx, Fy) in world axes (N) and Mz about the 1/2 HAT origin
/// (N m, CCW), applied to the 1/2 HAT by the rest of the body.
JointLoad generated_pelvis_residual(const PelvisState& x, const Load& external, const pelvis::Parameters<>& p);

/// \brief The joint loads of winter_free_pelvis from its generalized forces (each on the distal
/// part, moments about the model's joints): hip = R_HAT (tau_hip_x, tau_hip_y), tau_hip;
/// knee and ankle as joint_loads_from_tau.
ChainLoads free_pelvis_joint_loads(const PelvisVector& q, const PelvisVector& tau, const pelvis::Parameters<>& p);

/// \brief The model's ankle, knee and hip: the world origins of foot, shank and thigh (m).
std::array<Eigen::Vector2d, kNumSegments> free_pelvis_joint_centres(const PelvisVector& q, const pelvis::Parameters<>& p);

/// \brief World origin of the 1/2 HAT body (the point the residual moment is taken about, m).
Eigen::Vector2d free_pelvis_origin(const PelvisVector& q, const pelvis::Parameters<>& p);

/// \brief Route 1's check: Newton-Euler on the 1/2 HAT with the hip load of route 1,
/// \f$F = m(a + g\hat y) + F_{hip}\f$, \f$M_O = I\alpha + M_{hip} + (p_{hip} - c)\times F_{hip}
/// - (O - c)\times F\f$ (the relation in this file's header).
/// \param hat: mass and CoM inertia of the 1/2 HAT.
/// \param com: the 1/2 HAT's CoM position and acceleration (m, m/s^2).
/// \param alpha: its angular acceleration (rad/s^2).
/// \param hip: route 1's load on the thigh at the hip (N, N m).
/// \param hip_point: where that load acts (Winter's hip marker, m).
/// \param about: the point O the residual moment is taken about (m).
JointLoad residual_from_hip_load(const SegmentParams& hat, const PointMotion& com, double alpha, const JointLoad& hip,
                                 const Eigen::Vector2d& hip_point, const Eigen::Vector2d& about);

/// \brief The pelvis residuals over the stride, one entry per frame.
struct PelvisResiduals {
  std::vector<JointLoad> generated;  ///< tau on pelvis_tx, pelvis_ty, pelvis_rz
  std::vector<JointLoad> route1;     ///< residual_from_hip_load with route 1's hip load
  std::vector<Eigen::Vector2d> about;  ///< the point O of both moments (the 1/2 HAT CoM)
  std::vector<ChainLoads> legs;      ///< the model's hip, knee, ankle loads, moments about the markers
};

/// \brief Pelvis residuals from Winter's kinematics and force plate, generated and route 1.
/// \param route1: route 1's [ankle, knee, hip] loads per frame (chain_inverse_dynamics).
PelvisResiduals run_pelvis_residuals(const WinterStride& s, const std::vector<ChainLoads>& route1,
                                     const pelvis::Parameters<>& p);

}  // namespace mbgen::gait
