// Forward dynamics qdd = M(q)^-1 (tau - V(q, qd) - G(q)) through a Cholesky
// factorisation of M, for a Model (numeric RNEA and CRBA) or for a generated
// model's functions. A mass matrix that is not symmetric positive definite, or
// so ill-conditioned that the solve is meaningless, is reported in the status;
// the accelerations are then zero, never NaN.
#pragma once

#include "model.hpp"
#include "rnea.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cmath>
#include <limits>

namespace mbgen {

/// Outcome of a forward-dynamics solve.
enum class ForwardDynamicsStatus {
  kOk,                  ///< qdd is the solution
  kNonFiniteInput,      ///< q, qd or tau holds a NaN or an infinity
  kNonFiniteMass,       ///< M(q) or V + G evaluated to a NaN or an infinity
  kNotPositiveDefinite, ///< M(q) is not symmetric positive definite (Cholesky failed)
  kSingular,            ///< M(q) is positive definite but its reciprocal condition is below kMinRcond
};

/// Short English description of a status, for messages.
inline const char* describe(ForwardDynamicsStatus s) {
  switch (s) {
    case ForwardDynamicsStatus::kOk: return "ok";
    case ForwardDynamicsStatus::kNonFiniteInput: return "q, qd or tau is not finite";
    case ForwardDynamicsStatus::kNonFiniteMass: return "M(q) or V + G is not finite";
    case ForwardDynamicsStatus::kNotPositiveDefinite: return "M(q) is not symmetric positive definite";
    case ForwardDynamicsStatus::kSingular: return "M(q) is numerically singular";
  }
  return "unknown status";
}

/// Reciprocal condition number (1-norm estimate) below which M counts as singular:
/// the solve would lose all but a few of the 16 significant digits.
inline constexpr double kMinRcond = 1e-13;

/// Joint accelerations and how they were obtained.
template <int N>
struct ForwardDynamicsResult {
  ForwardDynamicsStatus status = ForwardDynamicsStatus::kOk;
  Eigen::Matrix<double, N, 1> qdd;  ///< NQ; zero unless status is kOk
  double rcond = 0.0;               ///< estimated reciprocal condition number of M (0 when not factorised)
  bool ok() const { return status == ForwardDynamicsStatus::kOk; }
};

namespace detail {

template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!std::isfinite(m(i, j))) return false;
  return true;
}

}  // namespace detail

/// \brief Solves \f$ M \ddot q = \tau - h \f$ with \f$ h = V + G \f$ by Cholesky (LLT).
/// \param M: mass matrix, NQ x NQ (only its lower triangle is read after a symmetry check)
/// \param h: bias forces V + G, NQ
/// \param tau: joint forces and torques, NQ
/// \return qdd with kOk, or zero accelerations and the reason M could not be used
template <int N>
ForwardDynamicsResult<N> solve_forward_dynamics(const Eigen::Matrix<double, N, N>& M,
                                                const Eigen::Matrix<double, N, 1>& h,
                                                const Eigen::Matrix<double, N, 1>& tau) {
  ForwardDynamicsResult<N> r;
  r.qdd = Eigen::Matrix<double, N, 1>::Zero(tau.size());
  if (!detail::all_finite(tau)) {
    r.status = ForwardDynamicsStatus::kNonFiniteInput;
    return r;
  }
  if (!detail::all_finite(M) || !detail::all_finite(h)) {
    r.status = ForwardDynamicsStatus::kNonFiniteMass;
    return r;
  }
  // symmetric up to rounding: a generated or CRBA M is symmetric by construction
  const double scale = M.cwiseAbs().maxCoeff();
  if (scale == 0.0 || (M - M.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    r.status = scale == 0.0 ? ForwardDynamicsStatus::kSingular : ForwardDynamicsStatus::kNotPositiveDefinite;
    return r;
  }
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(M);
  if (llt.info() != Eigen::Success) {
    r.status = ForwardDynamicsStatus::kNotPositiveDefinite;
    return r;
  }
  r.rcond = llt.rcond();
  if (!(r.rcond >= kMinRcond)) {
    r.status = ForwardDynamicsStatus::kSingular;
    return r;
  }
  r.qdd = llt.solve(tau - h);
  if (!detail::all_finite(r.qdd)) {
    r.qdd.setZero();
    r.status = ForwardDynamicsStatus::kSingular;
  }
  return r;
}

/// \brief Forward dynamics of a Model, \f$ \ddot q = M(q)^{-1}(\tau - V(q,\dot q) - G(q)) \f$,
/// with M from the composite-rigid-body algorithm and V + G from RNEA.
/// \param model: the rigid-body tree
/// \param q: joint positions, NQ
/// \param qd: joint velocities, NQ
/// \param tau: joint forces (N) and torques (N m), NQ
/// \return qdd, NQ, with a status (see ForwardDynamicsStatus)
inline ForwardDynamicsResult<Eigen::Dynamic> forward_dynamics(const Model& model, const Eigen::VectorXd& q,
                                                              const Eigen::VectorXd& qd, const Eigen::VectorXd& tau) {
  if (!detail::all_finite(q) || !detail::all_finite(qd) || !detail::all_finite(tau)) {
    ForwardDynamicsResult<Eigen::Dynamic> r;
    r.status = ForwardDynamicsStatus::kNonFiniteInput;
    r.qdd = Eigen::VectorXd::Zero(model.dof());
    return r;
  }
  const Eigen::MatrixXd M = mass_matrix(model, q);
  const Eigen::VectorXd h = inverse_dynamics(model, q, qd, Eigen::VectorXd::Zero(model.dof()));
  return solve_forward_dynamics<Eigen::Dynamic>(M, h, tau);
}

/// \brief Forward dynamics of a generated model (numeric parameters), its function templates
/// passed as generic lambdas: `forward_dynamics([](const auto& q) { return arm2::mass_matrix(q); },
/// [](const auto& q, const auto& qd, const auto& qdd) { return arm2::inverse_dynamics(q, qd, qdd); }, q, qd, tau)`
/// with arm2 = models::arm2.
/// \param mass_matrix: callable q -> M(q), NQ x NQ
/// \param inverse_dynamics: callable (q, qd, qdd) -> tau; evaluated at qdd = 0 it gives V + G
/// \param q: joint positions, NQ
/// \param qd: joint velocities, NQ
/// \param tau: joint forces and torques, NQ
/// \return qdd, NQ, with a status (see ForwardDynamicsStatus)
template <int N, typename MassMatrixFn, typename InverseDynamicsFn>
ForwardDynamicsResult<N> forward_dynamics(const MassMatrixFn& mass_matrix, const InverseDynamicsFn& inverse_dynamics,
                                          const Eigen::Matrix<double, N, 1>& q, const Eigen::Matrix<double, N, 1>& qd,
                                          const Eigen::Matrix<double, N, 1>& tau) {
  if (!detail::all_finite(q) || !detail::all_finite(qd) || !detail::all_finite(tau)) {
    ForwardDynamicsResult<N> r;
    r.status = ForwardDynamicsStatus::kNonFiniteInput;
    r.qdd.setZero();
    return r;
  }
  const Eigen::Matrix<double, N, N> M = mass_matrix(q);
  const Eigen::Matrix<double, N, 1> h = inverse_dynamics(q, qd, Eigen::Matrix<double, N, 1>::Zero());
  return solve_forward_dynamics<N>(M, h, tau);
}

}  // namespace mbgen
