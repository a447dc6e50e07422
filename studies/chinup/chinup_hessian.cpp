#include "chinup_hessian.hpp"

#include <mbgen/collocation.hpp>

namespace mbgen::chinup {

namespace dyn = mbgen::models::chinup14_sym;

Eigen::MatrixXd inverse_dynamics_hessian(const dyn::Parameters<double>& p, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                         const Eigen::VectorXd& lambda) {
  return autodiff_inverse_dynamics_hessian<dyn::kDof>(
      [&p](const auto& a, const auto& b, const auto& c) { return dyn::inverse_dynamics_derivatives(a, b, c, p); },
      [&p](const auto& a) { return dyn::mass_matrix(a, p); }, q, qd, qdd, lambda);
}

}  // namespace mbgen::chinup
