// The compact symbolic derivation used for emission: recursive Newton-Euler
// (inverse dynamics, V, G) in body frames and the composite-rigid-body
// algorithm (M) in world axes, every intermediate bound to a temporary of a Program. Tests prove
// that its M, V, G equal the Lagrange-Euler reference (lagrange.hpp).
#pragma once

#include "joint_frames.hpp"
#include "program.hpp"
#include "sym_model.hpp"

#include <vector>

namespace mbgen {

/// tau = M(q) qdd + V(q, qd) + G(q); matrices row-major.
struct Dynamics {
  int n = 0;
  std::vector<GiNaC::ex> mass_matrix;       ///< n*n
  std::vector<GiNaC::ex> coriolis;          ///< V, n
  std::vector<GiNaC::ex> gravity;           ///< G, n
  std::vector<GiNaC::ex> bias;              ///< V + G in one pass, n
  std::vector<GiNaC::ex> inverse_dynamics;  ///< tau, n
};

/// A body's inertial parameters about its frame origin, in body axes: the form in
/// which the dynamics are linear (mass m, first moment h = m c, inertia I_O).
struct OriginInertia {
  GiNaC::ex mass;
  sym::Vec3 first_moment;
  sym::Mat3 inertia;
};

/// The model's bodies in origin form: \f$h = m c\f$, \f$I_O = I_C + m(c^T c\,E - c c^T)\f$.
std::vector<OriginInertia> origin_inertia(const SymModel& model);

/// Recursive Newton-Euler with the given velocity and acceleration terms
/// switched on or off (off = structurally zero, not a zero value).
/// \param inertia: the bodies' inertial parameters, one per body; the model's own
/// (origin_inertia) when null
std::vector<GiNaC::ex> newton_euler(const SymModel& model, const std::vector<JointFrame>& frames,
                                    Program& program, bool with_qd, bool with_qdd, bool with_gravity,
                                    const std::vector<OriginInertia>* inertia = nullptr);

/// \brief Composite-rigid-body mass matrix in world axes.
/// Each subtree's composite inertia is summed once in world axes about the world
/// origin; with the joint motion \f$S_i = (\omega_i, v_i)\f$ (revolute: \f$(a_i, p_i \times a_i)\f$,
/// prismatic: \f$(0, a_i)\f$) and the subtree momentum \f$(f_j, n_j) = I_j S_j\f$,
/// \f$M_{ij} = \omega_i \cdot n_j + v_i \cdot f_j\f$ for i on the path from j to the root:
/// at most 6 products per entry, 2 on parallel hinge axes, but O(n) world kinematics first.
/// \return M, row-major n*n
std::vector<GiNaC::ex> composite_rigid_body_world(const SymModel& model, const std::vector<JointFrame>& frames,
                                                  Program& program);

/// \brief Composite-rigid-body mass matrix in body frames: composite inertias built
/// from the leaves in each parent's frame, and each column's spatial force carried
/// to the root through one joint transform per entry (~8 flops per entry on planar
/// chains, no world kinematics).
/// \return M, row-major n*n
std::vector<GiNaC::ex> composite_rigid_body_local(const SymModel& model, const std::vector<JointFrame>& frames,
                                                  Program& program);

/// \brief The mass matrix from whichever of the two above emits fewer floating-point
/// operations for this model (the world form on long chains, the local one on small
/// 3D trees); ties go to the world form. Both are in `program` afterwards.
/// \return M, row-major n*n
std::vector<GiNaC::ex> composite_rigid_body(const SymModel& model, const std::vector<JointFrame>& frames,
                                            Program& program);

Dynamics derive_dynamics(const SymModel& model, Program& program);

}  // namespace mbgen
