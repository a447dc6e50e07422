// Route 2 of `mbgen gait`: inverse dynamics through the generated model of
// models/winter_leg.yaml, tau = M qdd + V + G - J^T F, with the GRF applied at
// the COP through the foot's point Jacobian. The header is `--params symbolic`,
// so the same compiled code serves the human leg and a prosthetic one.
#pragma once

#include "gait_fbd.hpp"
#include "winter_data.hpp"
#include "winter_leg.hpp"

#include <mbgen/jacobian.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace mbgen::gait {

namespace leg = mbgen::models::winter_leg;

/// A vector over the coordinates of winter_leg: hip_x, hip_y, thigh, knee_x,
/// knee_y, knee, ankle_x, ankle_y, ankle.
using LegVector = Eigen::Matrix<double, leg::kDof, 1>;

/// \brief The state of winter_leg at one instant.
struct LegState {
  LegVector q = LegVector::Zero(), qd = LegVector::Zero(), qdd = LegVector::Zero();
};

/// \brief How route 2 chooses the hip translation and the phantom translations from the data.
enum class JointCentres {
  kComs,          ///< body frames placed so that each body's CoM follows Winter's Table A.3 CoM
  kMarkers,       ///< joint centres on Winter's hip, knee and ankle markers (Table A.2)
  kFixedLengths,  ///< hip on its marker, phantoms locked at 0: the model's fixed thigh and shank lengths
};

/// \brief Where Winter's tabulated CoM sits in each body's axes (m), [foot, shank, thigh].
using ComOffsets = std::array<Eigen::Vector2d, kNumSegments>;

/// \brief A phantom translation d (m, in the parent segment's axes) with its first two
/// time derivatives.
struct Phantom {
  Eigen::Vector2d d, dd, ddd;
};

/// \brief The phantom translation between a moving point `joint` and the rigid-chain point
/// \f$b + L e(\phi)\f$ of the parent segment (`base` b, at angle phi, L = `length` along its x):
/// with \f$w = \mathrm{joint} - b - L e\f$, \f$d = R^T w\f$,
/// \f$\dot d = R^T(\dot w - \omega\times w)\f$ and
/// \f$\ddot d = R^T(\ddot w - 2\omega\times\dot w - \alpha\times w + \omega^2 w)\f$.
/// \param phi, omega, alpha: the parent's world angle (rad), rate and acceleration.
Phantom phantom(const PointMotion& joint, const PointMotion& base, double phi, double omega, double alpha,
                double length);

/// \brief Sets coordinate k of a state (q, qd, qdd) to the angle of segment `distal`
/// relative to segment `proximal`, with its rate and acceleration.
template <class State>
void set_relative_angle(State& x, int k, const AngleMotion& distal, const AngleMotion& proximal) {
  x.q[k] = distal.theta - proximal.theta;
  x.qd[k] = distal.omega - proximal.omega;
  x.qdd[k] = distal.alpha - proximal.alpha;
}

/// \brief The origin of a body at world angle phi whose CoM, `offset` in body axes, moves as
/// `com`: \f$o = c - r\f$, \f$\dot o = \dot c - \omega\times r\f$,
/// \f$\ddot o = \ddot c - \alpha\times r + \omega^2 r\f$, \f$r = R(\phi)\,\mathrm{offset}\f$.
PointMotion body_origin(const PointMotion& com, double phi, double omega, double alpha, const Eigen::Vector2d& offset);

/// \brief The CoM offsets (x, y of `com`) of the foot, shank and thigh in `p`.
ComOffsets com_offsets(const leg::Parameters<>& p);

/// \brief q, qd, qdd of winter_leg for one frame of Winter's data.
///
/// Angles: q_thigh = theta_thigh - pi (absolute), q_knee = theta_leg - theta_thigh,
/// q_ankle = theta_foot - theta_leg; rates and accelerations likewise (Table A.3).
/// The translations put the model's hip, knee and ankle (the origins of thigh, shank
/// and foot) on three moving points o_k: for kComs, the body origins whose CoM is
/// Winter's, \f$o = c - r\f$, \f$\dot o = \dot c - \omega\times r\f$,
/// \f$\ddot o = \ddot c - \alpha\times r + \omega^2 r\f$ with \f$r = R(\phi)\,\mathrm{com}\f$
/// and c the Table A.3 CoM with its tabulated derivatives; for kMarkers, the greater
/// trochanter, knee and ankle markers with their Table A.2 derivatives. Hip translation:
/// o_thigh. Phantoms: o_shank (o_foot) minus the rigid-chain point o_thigh + L_thigh e
/// (o_shank + L_shank e), \f$d = R^T w\f$ in thigh (shank) axes, with
/// \f$\dot d = R^T(\dot w - \omega\times w)\f$ and
/// \f$\ddot d = R^T(\ddot w - 2\omega\times\dot w - \alpha\times w + \omega^2 w)\f$.
/// kFixedLengths: the hip marker, phantoms 0.
/// \param k: the frame's segment angles, CoMs and joint markers.
/// \param p: model parameters (the thigh and shank lengths are the knee_x and ankle_x origins).
/// \param data_com: for kComs, where Winter's CoM sits in each body (com_offsets(p) for
///        the human leg; the human leg's also for a prosthetic one, whose own CoM differs).
LegState winter_leg_state(const FrameKinematics& k, const leg::Parameters<>& p, JointCentres centres,
                          const ComOffsets& data_com);

/// \brief winter_leg_state with Winter's CoMs at the model's own (data_com = com_offsets(p)).
LegState winter_leg_state(const FrameKinematics& k, const leg::Parameters<>& p, JointCentres centres);

/// \brief Generalized force of a planar load on one body of a generated model, from its
/// per-body arrays (m::body_poses, com_positions, com_jacobians, angular_jacobians at q):
/// \f$Q = J_p^T F + J_\omega^T M\f$, J_p the Jacobian of the load point fixed in the body.
/// \param load: force (N) at a world point and a free moment (N m) about z.
template <int N, std::size_t B>
Eigen::Matrix<double, N, 1> load_generalized_force(const std::array<Eigen::Matrix4d, B>& poses,
                                                   const std::array<Eigen::Vector3d, B>& coms,
                                                   const std::array<Eigen::Matrix<double, 3, N>, B>& com_jacobians,
                                                   const std::array<Eigen::Matrix<double, 3, N>, B>& angular_jacobians,
                                                   int body, const Load& load) {
  // the load point as a point fixed in the body at this instant
  const Eigen::Matrix4d& t = poses.at(static_cast<std::size_t>(body));
  const Eigen::Vector3d world(load.point.x(), load.point.y(), 0.0);
  const Eigen::Vector3d local = t.topLeftCorner<3, 3>().transpose() * (world - t.topRightCorner<3, 1>());
  const Eigen::Matrix<double, 3, N> jp = point_jacobian(poses, coms, com_jacobians, angular_jacobians, body, local);
  return jp.transpose() * Eigen::Vector3d(load.F.x(), load.F.y(), 0.0) +
         angular_jacobians[static_cast<std::size_t>(body)].transpose() * Eigen::Vector3d(0.0, 0.0, load.M);
}

/// \brief Generalized force of a load on the foot: \f$Q = J_p^T F + J_\omega^T M\f$.
/// \param load: force (N) at a world point and a free moment (N m).
LegVector foot_load_generalized_force(const LegVector& q, const leg::Parameters<>& p, const Load& load);

/// \brief Joint loads in Winter's convention from the generalized forces tau (N, N m):
/// hip = (tau_hip_x, tau_hip_y, tau_thigh); knee = R_thigh (tau_knee_x, tau_knee_y), tau_knee;
/// ankle = R_shank (tau_ankle_x, tau_ankle_y), tau_ankle. Each acts on the distal part.
ChainLoads joint_loads_from_tau(const LegVector& q, const LegVector& tau, const leg::Parameters<>& p);

/// \brief Route 2 at one instant: \f$\tau = M\ddot q + V + G - Q_{ext}\f$ from the
/// generated inverse_dynamics, turned into [ankle, knee, hip] loads about the model's
/// joints (the origins of foot, shank and thigh).
ChainLoads generated_joint_loads(const LegState& x, const Load& external, const leg::Parameters<>& p);

/// \brief The model's ankle, knee and hip: the world origins of foot, shank and thigh (m).
std::array<Eigen::Vector2d, kNumSegments> model_joint_centres(const LegVector& q, const leg::Parameters<>& p);

/// \brief The same loads with each moment taken about `centre` instead of `from`:
/// \f$M_c = M + (o - c)\times F\f$ with o = from, c = centre, F unchanged (the load on the
/// distal segment is F at o with M, or equivalently F at c with M_c).
/// \param from: where the loads' moments are taken now, [ankle, knee, hip] (m).
/// \param centre: where they are wanted, e.g. Winter's markers (m).
ChainLoads moments_about(const ChainLoads& loads, const std::array<Eigen::Vector2d, kNumSegments>& from,
                         const std::array<Eigen::Vector2d, kNumSegments>& centre);

/// \brief Route 2 over the stride: one ChainLoads per frame, moments about Winter's joint
/// centres (the markers), as Table A.5 and route 1 take them.
/// \param data_com: as for winter_leg_state (used by kComs only).
std::vector<ChainLoads> run_generated(const WinterStride& s, const leg::Parameters<>& p, JointCentres centres,
                                      const ComOffsets& data_com);

/// \brief run_generated with Winter's CoMs at the model's own (data_com = com_offsets(p)).
std::vector<ChainLoads> run_generated(const WinterStride& s, const leg::Parameters<>& p,
                                      JointCentres centres = JointCentres::kComs);

/// \brief Parameters of a winter_leg-shaped model file (e.g. the prosthetic leg).
/// \throw ModelError on a bad file; std::invalid_argument if its bodies or joints
///        differ from winter_leg's (names, order).
leg::Parameters<> load_leg_parameters(const std::string& path);

/// \brief The largest load at one joint over a set of frames.
struct PeakLoad {
  int force_frame = 0;   ///< frame of max |F|
  Eigen::Vector2d F = Eigen::Vector2d::Zero();  ///< F at that frame (N)
  int moment_frame = 0;  ///< frame of max |M|
  double M = 0.0;        ///< M at that frame (N m)
};

/// \brief Per joint [ankle, knee, hip], the frames of max |F| and max |M| among `pick`.
std::array<PeakLoad, kNumSegments> peak_loads(const std::vector<ChainLoads>& loads, const std::vector<int>& frame,
                                              const std::vector<bool>& pick);

}  // namespace mbgen::gait
