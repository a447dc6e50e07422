// The reference derivation: Lagrange-Euler equations with 4x4 homogeneous
// transforms and pseudo-inertia matrices, as in the chin-up paper (eqs 1-2,
// Appendix A; Fu, Gonzalez & Lee 1987, ch. 3):
//
//   M_ik = sum_j Tr(U_jk J_j U_ji^T)
//   V_i  = sum_j sum_k sum_m Tr(U_jkm J_j U_ji^T) qd_k qd_m
//   G_i  = -sum_j m_j g^T U_ji r_j
//
// with 0A_j the pose of body j, U_ji = d 0A_j / d q_i, U_jik = d U_ji / d q_k,
// J_j the pseudo-inertia of body j about its frame origin, r_j its homogeneous
// CoM and g = (gx, gy, gz, 0). The sums run over the bodies j whose path to the
// root passes through the joints involved, so it works for trees. O(n^4) and
// large: it is the proof of correctness, not what is emitted (newton_euler).
#pragma once

#include "sym_model.hpp"

#include <vector>

namespace mbgen {

struct LagrangeEuler {
  int n = 0;
  std::vector<GiNaC::ex> mass_matrix;  ///< n*n row-major
  std::vector<GiNaC::ex> coriolis;     ///< V
  std::vector<GiNaC::ex> gravity;      ///< G
};

/// The four homogeneous-transform types of the paper: rotation about an axis,
/// translation along an axis, constant offset S_i, identity. Joint j's link
/// transform is S_j times the rotation/translation of its coordinate.
GiNaC::matrix link_transform(const SymModel& model, std::size_t joint);

/// Pose 0A_b of every body, in terms of sin(q), cos(q) and q.
std::vector<GiNaC::matrix> body_poses(const SymModel& model);

/// Pseudo-inertia J = integral of (r 1)(r 1)^T dm of a body about its origin.
GiNaC::matrix pseudo_inertia(const SymBody& body);

LagrangeEuler derive_lagrange_euler(const SymModel& model);

}  // namespace mbgen
