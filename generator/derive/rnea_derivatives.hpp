// The partial derivatives of the inverse dynamics by the analytical recursion of
// Newton-Euler in world axes: every spatial quantity of the subtree below a joint
// turns with that joint, so its derivative by q_k is a cross product with the
// joint's motion S_k, and each entry of d tau / dq and d tau / dqd reduces to one or
// two dot products of 6-vectors prepared once per joint. O(n) spatial algebra plus
// O(n^2) dot products, against O(n) sweeps of the whole Newton-Euler program for the
// forward-mode derivative (dynamics_derivatives.hpp); which is cheaper depends on the
// model, so the emitter counts both.
#pragma once

#include "dynamics_derivatives.hpp"
#include "joint_frames.hpp"
#include "program.hpp"
#include "sym_model.hpp"

#include <vector>

namespace mbgen {

/// \brief d tau / dq and d tau / dqd of tau(q, qd, qdd) by the world-axes recursion.
///
/// Spatial vectors about the world origin: motion (omega, v) with v the velocity of
/// the body point at the origin, force (f, n) with n about the origin. Per joint k
/// (parent body p, child subtree C(k)) with motion S_k:
/// \f$\dot S_k = V_p \times S_k\f$, \f$\ddot\Psi_k = A_p \times S_k + V_p \times \dot S_k\f$
/// (\f$A_0 = (0, -g)\f$), composite force F_k, composite inertia \f$I^C_k\f$ and the
/// composite of the bodies' \f$L_b x = -I_b (V_b \times x) + x \times^* (I_b V_b) + V_b \times^* (I_b x)\f$,
/// which depends on the angular part \f$\xi\f$ of x only:
/// \f$L_b x = (2\,\xi \times p_b,\ \xi \times J_b\omega_b + [\omega_b]_\times J_b \xi - J_b [\omega_b]_\times \xi
///  - 2 [h_b]_\times [v_b]_\times \xi)\f$ (p_b the body's momentum, h_b its first moment).
/// Then for row j and column k,
///   j an ancestor of k or k itself: \f$\partial\tau_j/\partial q_k = S_j^T (S_k \times^* F_k + I^C_k \ddot\Psi_k + L^C_k \dot S_k)\f$,
///   \f$\partial\tau_j/\partial\dot q_k = S_j^T (2 I^C_k \dot S_k + L^C_k S_k)\f$;
///   j below k: \f$\partial\tau_j/\partial q_k = (I^C_j S_j)^T \ddot\Psi_k + (L^{C\,T}_j S_j)^T \dot S_k\f$,
///   \f$\partial\tau_j/\partial\dot q_k = (I^C_j S_j)^T 2 \dot S_k + (L^{C\,T}_j S_j)^T S_k\f$;
///   otherwise 0.
/// \param frames: joint_frames(model, program)
/// \return the partials, over the symbols model.q, qd, qdd
InverseDynamicsPartials rnea_partials_world(const SymModel& model, const std::vector<JointFrame>& frames,
                                            Program& program);

}  // namespace mbgen
