// The Hessian of lambda^T tau for the chin-up's collocation planner, in a file of
// its own: instantiating the emitted derivatives on automatic-differentiation
// scalars takes minutes to compile, so the rest of the planner does not wait for it.
#pragma once

#include "chinup14_sym.hpp"

#include <Eigen/Dense>

namespace mbgen::chinup {

/// \brief \f$ \partial^2 (\lambda^T \tau) / \partial x^2 \f$, x = (q, qd, qdd), of chinup14_sym
/// with parameters p, by mbgen::autodiff_inverse_dynamics_hessian through the emitted
/// inverse_dynamics_derivatives and mass_matrix (exact to rounding).
/// \param q, qd, qdd: the state and accelerations, 14 each
/// \param lambda: the weights of the 14 entries of tau
/// \return 42 x 42, row and column blocks q, qd, qdd
Eigen::MatrixXd inverse_dynamics_hessian(const models::chinup14_sym::Parameters<double>& p, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                         const Eigen::VectorXd& lambda);

}  // namespace mbgen::chinup
