// mbgen runtime: first and second derivatives of an inverse dynamics written for a
// generic scalar (the generated headers' functions) by forward-mode automatic
// differentiation with fixed-size Eigen::AutoDiffScalar: what a dynamics adapter of
// collocation.hpp needs when a header does not emit them.
#pragma once

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

namespace mbgen {

/// \brief dtau/dq and dtau/dqd of an inverse dynamics by forward-mode automatic
/// differentiation (Eigen::AutoDiffScalar, 2N fixed-size directions).
///
/// For generated headers that do not emit the derivatives themselves.
/// \tparam N: number of coordinates (the header's kDof)
/// \param id: callable id(q, qd, qdd) on Eigen vectors of N entries of any scalar,
///        returning tau (N entries), e.g. a lambda calling the header's inverse_dynamics
/// \param q, qd, qdd: the state and accelerations, N each
/// \param dtau_dq, dtau_dqd: set to \f$ \partial\tau/\partial q \f$, \f$ \partial\tau/\partial\dot q \f$, N x N
template <int N, class Id>
void autodiff_inverse_dynamics_derivatives(const Id& id, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Eigen::VectorXd& qdd, Eigen::MatrixXd& dtau_dq,
                                           Eigen::MatrixXd& dtau_dqd) {
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 2 * N, 1>>;
  using AdVector = Eigen::Matrix<Ad, N, 1>;
  AdVector aq, aqd, aqdd;
  for (int i = 0; i < N; ++i) {
    aq[i] = Ad(q[i], 2 * N, i);
    aqd[i] = Ad(qd[i], 2 * N, N + i);
    aqdd[i] = Ad(qdd[i]);  // derivatives zero
  }
  const AdVector tau = id(aq, aqd, aqdd);
  dtau_dq.resize(N, N);
  dtau_dqd.resize(N, N);
  for (int i = 0; i < N; ++i) {
    dtau_dq.row(i) = tau[i].derivatives().template head<N>().transpose();
    dtau_dqd.row(i) = tau[i].derivatives().template tail<N>().transpose();
  }
}

/// \brief The Hessian of \f$ \lambda^T \tau(q, \dot q, \ddot q) \f$ in \f$ x = (q, \dot q, \ddot q) \f$
/// by forward-mode automatic differentiation (Eigen::AutoDiffScalar, 2N fixed-size
/// directions in q and qd) of the first derivatives: the gradient of \f$ \lambda^T \tau \f$ is
/// \f$ g = ((\partial\tau/\partial q)^T \lambda, (\partial\tau/\partial\dot q)^T \lambda, M(q)^T \lambda) \f$
/// and the Hessian is \f$ \partial g / \partial x \f$.
///
/// Only q and qd need directions: g does not depend on qdd except through
/// \f$ (\partial\tau/\partial q)^T \lambda \f$, whose qdd columns are the transpose of the
/// (qdd, q) block because tau is linear in qdd with coefficient M(q) (the adapter's
/// contract: d tau / d qdd = mass_matrix(q)). So the (q, q), (q, qd), (qd, q), (qd, qd)
/// and (qdd, q) blocks are computed, each symmetric pair separately (they agree to
/// rounding, which a test checks), the (q, qdd) block is the (qdd, q) block transposed
/// and the (qd, qdd), (qdd, qd) and (qdd, qdd) blocks are zero.
/// \tparam N: number of coordinates (the header's kDof)
/// \param derivatives: callable derivatives(q, qd, qdd) on Eigen vectors of N entries of any
///        scalar, returning an object with N x N members dtau_dq and dtau_dqd of that scalar,
///        e.g. a lambda calling the header's inverse_dynamics_derivatives
/// \param mass_matrix: callable mass_matrix(q) on the same vectors, returning M (N x N),
///        e.g. a lambda calling the header's mass_matrix
/// \param q, qd, qdd: the state and accelerations, N each
/// \param lambda: the weights (multipliers) of the N entries of tau
/// \return \f$ \partial^2 (\lambda^T \tau) / \partial x^2 \f$, 3N x 3N, row and column
///         blocks q, qd, qdd
template <int N, class Derivatives, class MassMatrix>
Eigen::MatrixXd autodiff_inverse_dynamics_hessian(const Derivatives& derivatives, const MassMatrix& mass_matrix,
                                                  const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                  const Eigen::VectorXd& qdd, const Eigen::VectorXd& lambda) {
  using Direction = Eigen::Matrix<double, 2 * N, 1>;
  using Ad = Eigen::AutoDiffScalar<Direction>;
  using AdVector = Eigen::Matrix<Ad, N, 1>;
  AdVector aq, aqd, aqdd;
  for (int i = 0; i < N; ++i) {
    aq[i] = Ad(q[i], 2 * N, i);
    aqd[i] = Ad(qd[i], 2 * N, N + i);
    aqdd[i] = Ad(qdd[i]);  // derivatives zero
  }
  const auto d = derivatives(aq, aqd, aqdd);
  const Eigen::Matrix<Ad, N, N> m = mass_matrix(aq);
  Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(3 * N, 3 * N);
  for (int j = 0; j < N; ++j) {
    // d/d(q, qd) of the j-th entries of the three parts of g
    Direction by_q = Direction::Zero(), by_qd = Direction::Zero(), by_qdd = Direction::Zero();
    for (int i = 0; i < N; ++i) {
      by_q += lambda[i] * d.dtau_dq(i, j).derivatives();
      by_qd += lambda[i] * d.dtau_dqd(i, j).derivatives();
      by_qdd += lambda[i] * m(i, j).derivatives();
    }
    hessian.row(j).head(2 * N) = by_q.transpose();
    hessian.row(N + j).head(2 * N) = by_qd.transpose();
    hessian.row(2 * N + j).head(N) = by_qdd.template head<N>().transpose();  // its qd part is zero: M(q)
  }
  hessian.block(0, 2 * N, N, N) = hessian.block(2 * N, 0, N, N).transpose();
  return hessian;
}

}  // namespace mbgen
