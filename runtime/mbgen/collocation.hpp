// mbgen runtime: trajectory optimisation by direct collocation on Ipopt.
//
// The optimal control problem
//   minimise   int_{t1}^{t2} L(q, qd, qdd, tau) dt
//   subject to tau = ID(q, qd, qdd)               (the dynamics, implicit form: no M^-1)
//              q(t1), qd(t1), q(t2), qd(t2) given (boundary states)
//              q_lo <= q <= q_hi, |tau_i| <= tau_max_i, tau_i = 0 for passive i
// is transcribed by trapezoidal collocation on N equal intervals of length
// h = (t2 - t1) / N. The variables are q, qd, qdd and tau at the N + 1 nodes
// t_k = t1 + k h; the constraints are the dynamics at every node and the
// trapezoidal defects of every interval,
//   q_{k+1}  - q_k  - h/2 (qd_k  + qd_{k+1})  = 0,
//   qd_{k+1} - qd_k - h/2 (qdd_k + qdd_{k+1}) = 0,
// and the cost is integrated by the trapezoid rule on the same nodes. The
// method is second order: states, controls and cost converge as O(h^2).
//
// Derivatives. The constraint Jacobian is exact and sparse: the defects are
// linear, and the dynamics rows of node k hold dtau/dq, dtau/dqd and
// dtau/dqdd = M(q_k) from the model, and -I for tau_k. The planner never
// differences anything. The Hessian of the Lagrangian
//   sigma grad^2 f + sum_k grad^2 (lambda_k^T ID(q_k, qd_k, qdd_k))
// (lambda_k: the multipliers of node k's dynamics rows; the defects are linear and
// add nothing) is either exact (CollocationHessian::kExact: the cost's analytic
// second derivatives and the adapter's inverse_dynamics_hessian) or Ipopt's
// limited-memory quasi-Newton (BFGS) approximation (kLimitedMemory,
// `hessian_approximation limited-memory`), restricted to the variables that enter
// nonlinearly. The exact Hessian's sparsity follows from the structure and holds for
// every model: node k's block couples only node k's variables, and in x = (q, qd, qdd)
//   d2(lambda^T tau)/dqdd dqdd = 0 and d2(lambda^T tau)/dqdd dqd = 0,
// since dtau/dqdd = M(q) depends on q only, while the (q, q), (qd, q), (qd, qd) and
// (qdd, q) blocks are dense in general (the Coriolis terms are quadratic in qd, M
// depends on q). The cost adds qdd_i qdd_i (acceleration cost or r > 0), tau_i tau_i
// (torque cost, W_i > 0) and tau_i tau_i, tau_i qd_i, qd_i qd_i (energy cost);
// tau enters nothing else. Zeros of one model inside those blocks are not exploited
// (chinup14's tau does not depend on its bar slides' q, whose rows are zero): the
// planner sees the adapter's values, not its expressions. Ipopt's scaling is ours:
// tau and the dynamics rows by each coordinate's largest |tau| in the initial
// guess, the cost by its initial value, so that both Hessians see O(1) curvature
// in every block.
//
// The model enters through a dynamics adapter (any class with these const
// members; n = number of coordinates):
//   Eigen::VectorXd inverse_dynamics(q, qd, qdd)           tau, n
//   Eigen::MatrixXd mass_matrix(q)                         M, n x n
//   void inverse_dynamics_derivatives(q, qd, qdd, dtau_dq, dtau_dqd)   n x n each
// and, for the exact Hessian, optionally
//   Eigen::MatrixXd inverse_dynamics_hessian(q, qd, qdd, lambda)  3n x 3n
// the Hessian of lambda^T tau in x = (q, qd, qdd), of which the planner reads the
// lower triangle; all arguments Eigen::VectorXd of size n. Without that member the
// planner uses the limited-memory Hessian (CollocationHessian::kAuto).
// autodiff_inverse_dynamics_derivatives below gives the first derivatives of any
// inverse dynamics written for a generic scalar (the generated headers'
// inverse_dynamics) by forward-mode automatic differentiation, and
// autodiff_inverse_dynamics_hessian the Hessian of lambda^T tau from scalar-generic
// first derivatives and mass matrix (the generated headers'
// inverse_dynamics_derivatives and mass_matrix) in the same way.
//
// Like rnea.hpp, this header uses dynamic-size Eigen types (STYLE.md item 5 cannot
// hold: n and N are only known at run time). It needs Ipopt (Debian
// coinor-libipopt-dev; in this tree the CMake target mbgen::collocation).
#pragma once

#include <mbgen/lq_planner.hpp>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace mbgen {

/// The integrand L of the collocation cost.
enum class CollocationCost {
  kAcceleration,  ///< \f$ \tfrac12 \ddot q^T \ddot q \f$: the LQ plan's cost with R = I (lq_planner.hpp)
  kTorque,        ///< \f$ \tau^T W \tau \f$, W diagonal (CollocationOptions::torque_weight)
  kEnergy,        ///< \f$ \sum_i \sqrt{(\tau_i \dot q_i)^2 + \varepsilon^2} \f$, a smooth \f$ \sum_i |P_i| \f$
};

/// The Hessian of the Lagrangian that Ipopt is given (see the top of this file).
enum class CollocationHessian {
  kAuto,           ///< kExact when the dynamics adapter has inverse_dynamics_hessian, else kLimitedMemory
  kExact,          ///< exact second derivatives (the adapter must have inverse_dynamics_hessian)
  kLimitedMemory,  ///< Ipopt's limited-memory quasi-Newton (BFGS) approximation
};

/// "exact" or "limited-memory" (kAuto: "auto").
inline const char* collocation_hessian_name(CollocationHessian h) {
  switch (h) {
    case CollocationHessian::kAuto: return "auto";
    case CollocationHessian::kExact: return "exact";
    case CollocationHessian::kLimitedMemory: return "limited-memory";
  }
  return "unknown";
}

/// One Ipopt iteration, for CollocationOptions::progress.
struct CollocationProgress {
  int iteration = 0;
  double objective = 0.0;            ///< the cost at the iterate
  double infeasibility = 0.0;        ///< Ipopt's inf_pr: max |constraint| of the problem as Ipopt scales it
  double dual_infeasibility = 0.0;   ///< Ipopt's inf_du
  double barrier = 0.0;              ///< Ipopt's mu
};

/// \brief The problem and the solver settings.
///
/// Sizes: n = q1.size(); every per-coordinate vector has n entries or is empty.
struct CollocationOptions {
  double t1 = 0.0;  ///< start time, s
  double t2 = 1.0;  ///< end time, s, t2 > t1
  int intervals = 50;  ///< N >= 1; N + 1 nodes
  Eigen::VectorXd q1, qd1, q2, qd2;  ///< boundary states at t1 and t2, n each
  Eigen::VectorXd q_lower, q_upper;  ///< joint-position bounds at every node, n; empty: none (-inf/+inf entries allowed)
  Eigen::VectorXd tau_limit;         ///< \f$ |\tau_i| \le \f$ tau_limit_i at every node, n, > 0; empty or +inf: none
  std::vector<int> passive;          ///< coordinates whose tau is 0 at every node (0-based)
  CollocationCost cost = CollocationCost::kTorque;
  Eigen::VectorXd torque_weight;     ///< W's diagonal for kTorque, n, >= 0; empty: all 1
  /// r >= 0: kTorque and kEnergy add \f$ \tfrac{r}{2} \ddot q^T \ddot q \f$ to L. Both costs
  /// have spurious discrete optima that oscillate from node to node (the trapezoid rule
  /// then misstates the work done, so small torques seem to lift the body); a small r
  /// rules them out and changes a smooth optimum little. 0: none.
  double acceleration_regularization = 0.0;
  /// \f$ \varepsilon \f$ of kEnergy, W. Each joint's integrand exceeds |P_i| by at most
  /// \f$ \varepsilon \f$ (by \f$ \varepsilon \f$ where P_i = 0), so the cost overstates
  /// \f$ \int \sum |P_i| dt \f$ by at most \f$ n \varepsilon (t_2 - t_1) \f$; 1 W is small
  /// against human joint powers (tens to hundreds of W) and keeps the integrand's curvature
  /// \f$ \dot q^2 / \varepsilon \f$ moderate for the quasi-Newton Hessian.
  double power_smoothing = 1.0;
  /// The Hessian of the Lagrangian. kAuto is kExact for adapters with inverse_dynamics_hessian:
  /// on the chin-up's torque cost it needs 47 iterations where the quasi-Newton Hessian needs
  /// 510 (N = 50), a seventeenth of the CPU time. On the energy cost Ipopt did not converge with
  /// it (its curvature spikes where a power changes sign); kLimitedMemory did (bench/RESULTS.md).
  CollocationHessian hessian = CollocationHessian::kAuto;
  double tolerance = 1e-8;             ///< Ipopt `tol` (scaled KKT error)
  /// Ipopt `constr_viol_tol` and `acceptable_constr_viol_tol`. Ipopt 3.11 appears to test it
  /// on its scaled problem (dynamics rows divided by each coordinate's largest |tau| in the
  /// guess, see CollocationNlp::get_scaling_parameters): CollocationResult::constraint_violation,
  /// unscaled, can exceed it by that factor (seen 5.8e-7 N m on the chin-up, bar forces ~700 N).
  /// Part of such an excess is Ipopt's final projection onto the original bounds
  /// (`honor_original_bounds`, after the solve with bounds relaxed by `bound_relax_factor`):
  /// with `honor_original_bounds no` chin-up runs that ended at ~1e-6 met 1e-12.
  double constraint_tolerance = 1e-9;
  int max_iterations = 3000;           ///< Ipopt `max_iter`
  int print_level = 0;                 ///< Ipopt `print_level` (0: Ipopt prints nothing, its banner included)
  /// Further Ipopt options by name, set after the ones above (so they can override them).
  std::map<std::string, std::string> ipopt_strings{};
  std::map<std::string, double> ipopt_numbers{};
  std::map<std::string, int> ipopt_integers{};
  /// Called after every Ipopt iteration; return false to stop (status User_Requested_Stop).
  std::function<bool(const CollocationProgress&)> progress{};
};

/// \brief Values at the N + 1 nodes (rows) for each coordinate (columns).
///
/// As an initial guess tau may be left empty: it is then ID(q, qd, qdd) at each node.
struct CollocationGuess {
  Eigen::MatrixXd q, qd, qdd, tau;  ///< (N + 1) x n each
};

/// The solution.
struct CollocationResult {
  Eigen::VectorXd t;                ///< node times, N + 1, s
  Eigen::MatrixXd q, qd, qdd, tau;  ///< (N + 1) x n each
  double objective = 0.0;           ///< the trapezoid-rule cost
  double constraint_violation = 0.0;  ///< max |g| over dynamics (N m, N) and defects (rad, m, rad/s, m/s)
  int iterations = 0;
  std::string status;               ///< Ipopt's ApplicationReturnStatus name
  CollocationHessian hessian = CollocationHessian::kExact;  ///< the one used: kExact or kLimitedMemory
};

/// \brief Ipopt did not solve the problem.
class CollocationError : public std::runtime_error {
 public:
  CollocationError(const std::string& message, std::string status, int iterations, CollocationGuess last = {})
      : std::runtime_error(message), status_(std::move(status)), iterations_(iterations), last_(std::move(last)) {}
  /// Ipopt's ApplicationReturnStatus name, e.g. "Maximum_Iterations_Exceeded".
  const std::string& status() const { return status_; }
  int iterations() const { return iterations_; }
  /// The iterate Ipopt stopped at (empty when it stopped before the first).
  const CollocationGuess& last_iterate() const { return last_; }

 private:
  std::string status_;
  int iterations_;
  CollocationGuess last_;
};

/// The name of an Ipopt ApplicationReturnStatus, as spelled in IpReturnCodes_inc.h.
inline std::string ipopt_status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown status " + std::to_string(static_cast<int>(s));
}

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

namespace detail {

template <class Dynamics, class = void>
struct HasInverseDynamicsHessian : std::false_type {};

template <class Dynamics>
struct HasInverseDynamicsHessian<
    Dynamics, std::void_t<decltype(std::declval<const Dynamics&>().inverse_dynamics_hessian(
                  std::declval<const Eigen::VectorXd&>(), std::declval<const Eigen::VectorXd&>(),
                  std::declval<const Eigen::VectorXd&>(), std::declval<const Eigen::VectorXd&>()))>> : std::true_type {};

}  // namespace detail

/// True when the dynamics adapter has inverse_dynamics_hessian(q, qd, qdd, lambda).
template <class Dynamics>
inline constexpr bool kHasInverseDynamicsHessian = detail::HasInverseDynamicsHessian<Dynamics>::value;

/// \brief The trapezoidal transcription as a nonlinear program in plain Eigen terms:
/// variables, bounds, cost, constraints and their exact derivatives.
///
/// Variables, node-major: node k holds [q_k, qd_k, qdd_k, tau_k] at 4 n k.
/// Constraints, node-major: node k holds its dynamics ID(q_k, qd_k, qdd_k) - tau_k at rows
/// 3 n k .. 3 n k + n - 1, then (k < N) the q and qd defects of interval [t_k, t_{k+1}].
/// plan_collocation hands this to Ipopt; it is public so that it can be tested.
template <class Dynamics>
class CollocationTranscription {
 public:
  /// Triplets of the constraint Jacobian, in the order of jacobian_structure.
  struct Jacobian {
    std::vector<int> rows, cols;
    std::vector<double> values;
  };

  /// \throws std::invalid_argument on inconsistent sizes, times, bounds or weights
  CollocationTranscription(const Dynamics& dynamics, const CollocationOptions& options)
      : dynamics_(dynamics), o_(options) {
    check_options();
    n_ = static_cast<int>(o_.q1.size());
    h_ = (o_.t2 - o_.t1) / o_.intervals;
  }

  int dof() const { return n_; }
  int intervals() const { return o_.intervals; }
  int variable_count() const { return 4 * n_ * (o_.intervals + 1); }
  int constraint_count() const { return 3 * n_ * o_.intervals + n_; }
  int jacobian_nonzeros() const { return (o_.intervals + 1) * (3 * n_ * n_ + n_) + 8 * n_ * o_.intervals; }
  const CollocationOptions& options() const { return o_; }

  /// Time of node k, s (t2 exactly at k = N).
  double node_time(int k) const { return k == o_.intervals ? o_.t2 : o_.t1 + h_ * k; }

  /// Index of q_k(i), qd_k(i), qdd_k(i), tau_k(i) in the variables: block b = 0, 1, 2, 3.
  int index(int k, int block, int i) const { return 4 * n_ * k + block * n_ + i; }

  /// \brief Variable bounds (Ipopt's convention: +-2e19 is none), variable_count() each.
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
    constexpr double kNone = 2e19;
    const int nv = variable_count();
    lower = Eigen::VectorXd::Constant(nv, -kNone);
    upper = Eigen::VectorXd::Constant(nv, kNone);
    for (int k = 0; k <= o_.intervals; ++k) {
      for (int i = 0; i < n_; ++i) {
        if (o_.q_lower.size() && std::isfinite(o_.q_lower[i])) lower[index(k, 0, i)] = o_.q_lower[i];
        if (o_.q_upper.size() && std::isfinite(o_.q_upper[i])) upper[index(k, 0, i)] = o_.q_upper[i];
        if (o_.tau_limit.size() && std::isfinite(o_.tau_limit[i])) {
          lower[index(k, 3, i)] = -o_.tau_limit[i];
          upper[index(k, 3, i)] = o_.tau_limit[i];
        }
      }
      for (const int i : o_.passive) lower[index(k, 3, i)] = upper[index(k, 3, i)] = 0.0;
    }
    // boundary states: fixed variables
    for (int i = 0; i < n_; ++i) {
      lower[index(0, 0, i)] = upper[index(0, 0, i)] = o_.q1[i];
      lower[index(0, 1, i)] = upper[index(0, 1, i)] = o_.qd1[i];
      lower[index(o_.intervals, 0, i)] = upper[index(o_.intervals, 0, i)] = o_.q2[i];
      lower[index(o_.intervals, 1, i)] = upper[index(o_.intervals, 1, i)] = o_.qd2[i];
    }
  }

  /// \brief Node values stacked into the variables; an empty guess.tau is ID(q, qd, qdd).
  /// \throws std::invalid_argument on sizes other than (N + 1) x n
  Eigen::VectorXd pack(const CollocationGuess& guess) const {
    const Eigen::Index rows = o_.intervals + 1;
    for (const Eigen::MatrixXd* m : {&guess.q, &guess.qd, &guess.qdd})
      if (m->rows() != rows || m->cols() != n_) throw std::invalid_argument(size_message("the guess's q, qd and qdd"));
    if (guess.tau.size() && (guess.tau.rows() != rows || guess.tau.cols() != n_))
      throw std::invalid_argument(size_message("the guess's tau"));
    Eigen::VectorXd x(variable_count());
    for (int k = 0; k <= o_.intervals; ++k) {
      x.segment(index(k, 0, 0), n_) = guess.q.row(k).transpose();
      x.segment(index(k, 1, 0), n_) = guess.qd.row(k).transpose();
      x.segment(index(k, 2, 0), n_) = guess.qdd.row(k).transpose();
      x.segment(index(k, 3, 0), n_) =
          guess.tau.size() ? Eigen::VectorXd(guess.tau.row(k).transpose())
                           : dynamics_.inverse_dynamics(node(x.data(), k, 0), node(x.data(), k, 1), node(x.data(), k, 2));
    }
    return x;
  }

  /// \brief The variables as node values (rows: nodes).
  CollocationGuess unpack(const Eigen::VectorXd& x) const {
    CollocationGuess g;
    Eigen::MatrixXd* blocks[] = {&g.q, &g.qd, &g.qdd, &g.tau};
    for (int b = 0; b < 4; ++b) {
      blocks[b]->resize(o_.intervals + 1, n_);
      for (int k = 0; k <= o_.intervals; ++k) blocks[b]->row(k) = x.segment(index(k, b, 0), n_).transpose();
    }
    return g;
  }

  /// \brief The trapezoid-rule cost \f$ \sum_k w_k L_k \f$, \f$ w_0 = w_N = h/2 \f$, else h.
  double objective(const double* x) const {
    double f = 0.0;
    for (int k = 0; k <= o_.intervals; ++k) {
      double l = 0.0;
      for (int i = 0; i < n_; ++i) {
        const double qd = x[index(k, 1, i)], qdd = x[index(k, 2, i)], tau = x[index(k, 3, i)];
        switch (o_.cost) {
          case CollocationCost::kAcceleration: l += 0.5 * qdd * qdd; break;
          case CollocationCost::kTorque: l += weight(i) * tau * tau; break;
          case CollocationCost::kEnergy: l += std::hypot(tau * qd, o_.power_smoothing); break;
        }
        if (o_.cost != CollocationCost::kAcceleration) l += 0.5 * o_.acceleration_regularization * qdd * qdd;
      }
      f += quadrature_weight(k) * l;
    }
    return f;
  }

  /// \brief Gradient of objective, variable_count() entries into `grad`.
  void gradient(const double* x, double* grad) const {
    std::fill(grad, grad + variable_count(), 0.0);
    for (int k = 0; k <= o_.intervals; ++k) {
      const double w = quadrature_weight(k);
      for (int i = 0; i < n_; ++i) {
        const double qd = x[index(k, 1, i)], qdd = x[index(k, 2, i)], tau = x[index(k, 3, i)];
        switch (o_.cost) {
          case CollocationCost::kAcceleration: grad[index(k, 2, i)] = w * qdd; break;
          case CollocationCost::kTorque: grad[index(k, 3, i)] = 2.0 * w * weight(i) * tau; break;
          case CollocationCost::kEnergy: {
            // d/dp sqrt(p^2 + eps^2) = p / sqrt(p^2 + eps^2), p = tau qd
            const double p = tau * qd, s = std::hypot(p, o_.power_smoothing);
            grad[index(k, 1, i)] = w * p * tau / s;
            grad[index(k, 3, i)] = w * p * qd / s;
            break;
          }
        }
        if (o_.cost != CollocationCost::kAcceleration) grad[index(k, 2, i)] = w * o_.acceleration_regularization * qdd;
      }
    }
  }

  /// \brief The constraints (all = 0), constraint_count() entries into `g`.
  void constraints(const double* x, double* g) const {
    const int nn = o_.intervals;
    for (int k = 0; k <= nn; ++k) {
      const int row = 3 * n_ * k;
      const Eigen::VectorXd tau = dynamics_.inverse_dynamics(node(x, k, 0), node(x, k, 1), node(x, k, 2));
      if (tau.size() != n_) throw std::invalid_argument(size_message("the dynamics' inverse_dynamics"));
      for (int i = 0; i < n_; ++i) g[row + i] = tau[i] - x[index(k, 3, i)];
      if (k == nn) break;
      for (int i = 0; i < n_; ++i) {
        g[row + n_ + i] = x[index(k + 1, 0, i)] - x[index(k, 0, i)] - 0.5 * h_ * (x[index(k, 1, i)] + x[index(k + 1, 1, i)]);
        g[row + 2 * n_ + i] =
            x[index(k + 1, 1, i)] - x[index(k, 1, i)] - 0.5 * h_ * (x[index(k, 2, i)] + x[index(k + 1, 2, i)]);
      }
    }
  }

  /// \brief Row and column of each Jacobian nonzero (jacobian_nonzeros() each).
  void jacobian_structure(int* rows, int* cols) const { jacobian(nullptr, rows, cols, nullptr); }

  /// \brief The Jacobian's values at x, in the order of jacobian_structure.
  void jacobian_values(const double* x, double* values) const { jacobian(x, nullptr, nullptr, values); }

  /// \brief Both at once, as triplets.
  Jacobian jacobian_triplets(const double* x) const {
    Jacobian j;
    j.rows.resize(static_cast<std::size_t>(jacobian_nonzeros()));
    j.cols.resize(j.rows.size());
    j.values.resize(j.rows.size());
    jacobian(x, j.rows.data(), j.cols.data(), j.values.data());
    return j;
  }

  /// True when Ipopt gets the exact Hessian (options().hessian, kAuto resolved).
  bool exact_hessian() const {
    return o_.hessian == CollocationHessian::kExact ||
           (o_.hessian == CollocationHessian::kAuto && kHasInverseDynamicsHessian<Dynamics>);
  }

  /// Entries of the lower triangle of the Hessian of the Lagrangian that can be non-zero
  /// (see the top of this file), node_hessian_pattern() per node.
  int hessian_nonzeros() const { return (o_.intervals + 1) * static_cast<int>(node_hessian_pattern().size()); }

  /// \brief Row and column (row >= column) of each Hessian nonzero (hessian_nonzeros() each).
  void hessian_structure(int* rows, int* cols) const { hessian(nullptr, 0.0, nullptr, rows, cols, nullptr); }

  /// \brief The lower triangle of the Hessian of the Lagrangian
  /// \f$ \sigma \nabla^2 f + \sum_r \lambda_r \nabla^2 g_r \f$ at x, in the order of hessian_structure.
  /// \param sigma: the cost's factor (Ipopt's obj_factor)
  /// \param lambda: the constraints' multipliers, constraint_count()
  /// \throws std::invalid_argument when the adapter has no inverse_dynamics_hessian
  void hessian_values(const double* x, double sigma, const double* lambda, double* values) const {
    hessian(x, sigma, lambda, nullptr, nullptr, values);
  }

  /// \brief Both at once, as triplets (lower triangle).
  Jacobian hessian_triplets(const double* x, double sigma, const double* lambda) const {
    Jacobian h;
    h.rows.resize(static_cast<std::size_t>(hessian_nonzeros()));
    h.cols.resize(h.rows.size());
    h.values.resize(h.rows.size());
    hessian(x, sigma, lambda, h.rows.data(), h.cols.data(), h.values.data());
    return h;
  }

  /// The variables q, qd, qdd (and tau for the torque and energy costs) enter the
  /// Lagrangian nonlinearly; the quasi-Newton Hessian approximates only those.
  std::vector<int> nonlinear_variables() const {
    const int blocks = o_.cost == CollocationCost::kAcceleration ? 3 : 4;
    std::vector<int> v;
    for (int k = 0; k <= o_.intervals; ++k)
      for (int b = 0; b < blocks; ++b)
        for (int i = 0; i < n_; ++i) v.push_back(index(k, b, i));
    return v;
  }

 private:
  Eigen::VectorXd node(const double* x, int k, int block) const {
    return Eigen::Map<const Eigen::VectorXd>(x + index(k, block, 0), n_);
  }

  double quadrature_weight(int k) const { return k == 0 || k == o_.intervals ? 0.5 * h_ : h_; }
  double weight(int i) const { return o_.torque_weight.size() ? o_.torque_weight[i] : 1.0; }

  std::string size_message(const std::string& what) const {
    return "mbgen::CollocationTranscription: " + what + " must have " + std::to_string(o_.intervals + 1) + " x " +
           std::to_string(n_) + " (nodes x coordinates) or " + std::to_string(n_) + " entries";
  }

  // one loop for the structure and the values, so that their orders agree
  void jacobian(const double* x, int* rows, int* cols, double* values) const {
    std::size_t e = 0;
    const auto put = [&](int r, int c, double v) {
      if (rows) {
        rows[e] = r;
        cols[e] = c;
      }
      if (values) values[e] = v;
      ++e;
    };
    Eigen::MatrixXd dq, dqd, m;
    const int nn = o_.intervals;
    for (int k = 0; k <= nn; ++k) {
      const int row = 3 * n_ * k;
      // dynamics: [dtau/dq, dtau/dqd, M(q), -I] in the rows of node k
      if (x) {
        const Eigen::VectorXd q = node(x, k, 0), qd = node(x, k, 1), qdd = node(x, k, 2);
        dynamics_.inverse_dynamics_derivatives(q, qd, qdd, dq, dqd);
        m = dynamics_.mass_matrix(q);
        if (dq.rows() != n_ || dq.cols() != n_ || dqd.rows() != n_ || dqd.cols() != n_ || m.rows() != n_ ||
            m.cols() != n_)
          throw std::invalid_argument(size_message("the dynamics' derivatives and mass matrix"));
      }
      for (int i = 0; i < n_; ++i) {
        for (int j = 0; j < n_; ++j) put(row + i, index(k, 0, j), x ? dq(i, j) : 0.0);
        for (int j = 0; j < n_; ++j) put(row + i, index(k, 1, j), x ? dqd(i, j) : 0.0);
        for (int j = 0; j < n_; ++j) put(row + i, index(k, 2, j), x ? m(i, j) : 0.0);
        put(row + i, index(k, 3, i), -1.0);
      }
      if (k == nn) break;
      // defects of interval k: linear, constant coefficients
      for (int i = 0; i < n_; ++i) {
        for (int b = 0; b < 2; ++b) {
          const int r = row + n_ + b * n_ + i;
          put(r, index(k, b, i), -1.0);
          put(r, index(k, b + 1, i), -0.5 * h_);
          put(r, index(k + 1, b, i), 1.0);
          put(r, index(k + 1, b + 1, i), -0.5 * h_);
        }
      }
    }
  }

  // (row, column), row >= column, of one node's Hessian entries that can be non-zero, in
  // local indices b n + i (block b: 0 q, 1 qd, 2 qdd, 3 tau; coordinate i), row-major
  std::vector<std::pair<int, int>> node_hessian_pattern() const {
    const bool qdd_cost = o_.cost == CollocationCost::kAcceleration || o_.acceleration_regularization > 0.0;
    std::vector<std::pair<int, int>> pattern;
    for (int r = 0; r < 3 * n_; ++r) {
      const int rb = r / n_;
      for (int c = 0; c <= r; ++c) {
        const int cb = c / n_;
        // the dynamics: (q, q), (qd, q), (qd, qd), (qdd, q); (qdd, qd) and (qdd, qdd) are zero
        const bool dynamics = rb < 2 || cb == 0;
        if (dynamics || (qdd_cost && r == c)) pattern.emplace_back(r, c);
      }
    }
    for (int i = 0; i < n_; ++i) {
      const int tau = 3 * n_ + i;
      if (o_.cost == CollocationCost::kEnergy) pattern.emplace_back(tau, n_ + i);  // (tau_i, qd_i)
      if (o_.cost == CollocationCost::kEnergy || (o_.cost == CollocationCost::kTorque && weight(i) != 0.0))
        pattern.emplace_back(tau, tau);
    }
    return pattern;
  }

  // one loop for the structure and the values, so that their orders agree
  void hessian(const double* x, double sigma, const double* lambda, int* rows, int* cols, double* values) const {
    const std::vector<std::pair<int, int>> pattern = node_hessian_pattern();
    const int nn = o_.intervals, block = 4 * n_;
    Eigen::MatrixXd local(block, block);
    std::size_t e = 0;
    for (int k = 0; k <= nn; ++k) {
      if (values) {
        local.setZero();
        // the dynamics of node k, weighted by its multipliers
        const Eigen::VectorXd q = node(x, k, 0), qd = node(x, k, 1), qdd = node(x, k, 2);
        const Eigen::VectorXd lambda_k = Eigen::Map<const Eigen::VectorXd>(lambda + 3 * n_ * k, n_);
        if constexpr (kHasInverseDynamicsHessian<Dynamics>) {
          const Eigen::MatrixXd d = dynamics_.inverse_dynamics_hessian(q, qd, qdd, lambda_k);
          if (d.rows() != 3 * n_ || d.cols() != 3 * n_)
            throw std::invalid_argument("mbgen::CollocationTranscription: the dynamics' inverse_dynamics_hessian must be " +
                                        std::to_string(3 * n_) + " x " + std::to_string(3 * n_));
          local.topLeftCorner(3 * n_, 3 * n_) = d;
        } else {
          throw std::invalid_argument(
              "mbgen::CollocationTranscription: the exact Hessian needs the dynamics adapter's "
              "inverse_dynamics_hessian(q, qd, qdd, lambda) (see collocation.hpp)");
        }
        // the cost, sigma w_k d2 L_k / dx2
        const double w = sigma * quadrature_weight(k);
        for (int i = 0; i < n_; ++i) {
          const int v = n_ + i, a = 2 * n_ + i, t = 3 * n_ + i;  // qd_i, qdd_i, tau_i
          switch (o_.cost) {
            case CollocationCost::kAcceleration: local(a, a) += w; break;
            case CollocationCost::kTorque: local(t, t) += 2.0 * w * weight(i); break;
            case CollocationCost::kEnergy: {
              // L_i = sqrt(p^2 + eps^2), p = tau qd: L'' = eps^2 / s^3, L' = p / s, and
              // d2L/dtau dqd = L'' p + L' = p (p^2 + 2 eps^2) / s^3
              const double tau = x[index(k, 3, i)];
              const double p = tau * qd[i], eps = o_.power_smoothing, s = std::hypot(p, eps), s3 = s * s * s;
              local(v, v) += w * eps * eps / s3 * tau * tau;
              local(t, t) += w * eps * eps / s3 * qd[i] * qd[i];
              local(t, v) += w * p * (p * p + 2.0 * eps * eps) / s3;
              break;
            }
          }
          if (o_.cost != CollocationCost::kAcceleration) local(a, a) += w * o_.acceleration_regularization;
        }
      }
      const int base = 4 * n_ * k;
      for (const auto& rc : pattern) {
        if (rows) {
          rows[e] = base + rc.first;
          cols[e] = base + rc.second;
        }
        if (values) values[e] = local(rc.first, rc.second);
        ++e;
      }
    }
  }

  void check_options() const {
    const auto fail = [](const std::string& m) { throw std::invalid_argument("mbgen::plan_collocation: " + m); };
    if (!std::isfinite(o_.t1) || !std::isfinite(o_.t2) || !(o_.t2 > o_.t1)) fail("need finite times with t2 > t1");
    if (o_.intervals < 1) fail("need at least 1 interval, got " + std::to_string(o_.intervals));
    const Eigen::Index n = o_.q1.size();
    if (n == 0) fail("the boundary state q1 is empty");
    for (const Eigen::VectorXd* v : {&o_.qd1, &o_.q2, &o_.qd2})
      if (v->size() != n) fail("the boundary states must all have " + std::to_string(n) + " entries");
    if (!o_.q1.allFinite() || !o_.qd1.allFinite() || !o_.q2.allFinite() || !o_.qd2.allFinite())
      fail("the boundary states must be finite");
    for (const Eigen::VectorXd* v : {&o_.q_lower, &o_.q_upper, &o_.tau_limit, &o_.torque_weight})
      if (v->size() != 0 && v->size() != n) fail("bounds, limits and weights must have " + std::to_string(n) + " entries or none");
    for (Eigen::Index i = 0; i < n; ++i) {
      const double lo = o_.q_lower.size() ? o_.q_lower[i] : -std::numeric_limits<double>::infinity();
      const double hi = o_.q_upper.size() ? o_.q_upper[i] : std::numeric_limits<double>::infinity();
      if (std::isnan(lo) || std::isnan(hi) || !(lo <= hi)) fail("coordinate " + std::to_string(i) + ": need q_lower <= q_upper");
      for (const double b : {o_.q1[i], o_.q2[i]})
        if (b < lo || b > hi) fail("coordinate " + std::to_string(i) + ": a boundary position lies outside [q_lower, q_upper]");
      if (o_.tau_limit.size() && !(o_.tau_limit[i] > 0.0)) fail("coordinate " + std::to_string(i) + ": tau_limit must be > 0");
      if (o_.torque_weight.size() && !(o_.torque_weight[i] >= 0.0 && std::isfinite(o_.torque_weight[i])))
        fail("coordinate " + std::to_string(i) + ": torque_weight must be finite and >= 0");
    }
    for (const int i : o_.passive)
      if (i < 0 || i >= n) fail("passive coordinate " + std::to_string(i) + " is not in [0, " + std::to_string(n) + ")");
    if (o_.cost == CollocationCost::kEnergy && !(o_.power_smoothing > 0.0 && std::isfinite(o_.power_smoothing)))
      fail("power_smoothing must be finite and > 0");
    if (!(o_.acceleration_regularization >= 0.0 && std::isfinite(o_.acceleration_regularization)))
      fail("acceleration_regularization must be finite and >= 0");
    if (o_.hessian == CollocationHessian::kExact && !kHasInverseDynamicsHessian<Dynamics>)
      fail("the exact Hessian (CollocationHessian::kExact) needs the dynamics adapter's "
           "inverse_dynamics_hessian(q, qd, qdd, lambda) (see collocation.hpp); use kAuto or kLimitedMemory");
    if (!(o_.tolerance > 0.0) || !(o_.constraint_tolerance > 0.0) || o_.max_iterations < 0)
      fail("tolerances must be > 0 and max_iterations >= 0");
  }

  const Dynamics& dynamics_;
  CollocationOptions o_;
  int n_ = 0;
  double h_ = 0.0;
};

namespace detail {

// The transcription as Ipopt's TNLP; keeps the last iterate Ipopt finalised.
template <class Dynamics>
class CollocationNlp : public Ipopt::TNLP {
 public:
  CollocationNlp(const CollocationTranscription<Dynamics>& problem, Eigen::VectorXd start)
      : p_(problem), start_(std::move(start)) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = p_.variable_count();
    m = p_.constraint_count();
    nnz_jac = p_.jacobian_nonzeros();
    nnz_h = p_.exact_hessian() ? p_.hessian_nonzeros() : 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    Eigen::VectorXd lo, hi;
    p_.bounds(lo, hi);
    Eigen::Map<Eigen::VectorXd>(x_l, n) = lo;
    Eigen::Map<Eigen::VectorXd>(x_u, n) = hi;
    std::fill(g_l, g_l + m, 0.0);
    std::fill(g_u, g_u + m, 0.0);
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    Eigen::Map<Eigen::VectorXd>(x, n) = start_;
    return true;
  }

  // tau and the dynamics rows scaled by each coordinate's largest |tau| in the start
  // (at least 1), the cost by its value at the start: all O(1) for the quasi-Newton Hessian
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n, Ipopt::Number* x_scaling,
                              bool& use_g_scaling, Ipopt::Index m, Ipopt::Number* g_scaling) override {
    const int dof = p_.dof();
    Eigen::VectorXd tau_scale = Eigen::VectorXd::Ones(dof);
    for (int k = 0; k <= p_.intervals(); ++k)
      for (int i = 0; i < dof; ++i) tau_scale[i] = std::max(tau_scale[i], std::abs(start_[p_.index(k, 3, i)]));
    obj_scaling = 1.0 / std::max(1.0, std::abs(p_.objective(start_.data())));
    use_x_scaling = use_g_scaling = true;
    std::fill(x_scaling, x_scaling + n, 1.0);
    std::fill(g_scaling, g_scaling + m, 1.0);
    for (int k = 0; k <= p_.intervals(); ++k)
      for (int i = 0; i < dof; ++i) {
        x_scaling[p_.index(k, 3, i)] = 1.0 / tau_scale[i];
        g_scaling[3 * dof * k + i] = 1.0 / tau_scale[i];
      }
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = p_.objective(x);
    return std::isfinite(f);
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    p_.gradient(x, grad);
    return Eigen::Map<const Eigen::VectorXd>(grad, n).allFinite();
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    p_.constraints(x, g);
    return Eigen::Map<const Eigen::VectorXd>(g, m).allFinite();
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      p_.jacobian_structure(rows, cols);
      return true;
    }
    p_.jacobian_values(x, values);
    return Eigen::Map<const Eigen::VectorXd>(values, nele).allFinite();
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number* lambda, bool, Ipopt::Index nele, Ipopt::Index* rows, Ipopt::Index* cols,
              Ipopt::Number* values) override {
    if (values == nullptr) {
      p_.hessian_structure(rows, cols);
      return true;
    }
    p_.hessian_values(x, obj_factor, lambda, values);
    return Eigen::Map<const Eigen::VectorXd>(values, nele).allFinite();
  }

  // only the limited-memory Hessian uses the list (-1: all variables)
  Ipopt::Index get_number_of_nonlinear_variables() override {
    if (p_.exact_hessian()) return -1;
    nonlinear_ = p_.nonlinear_variables();
    return static_cast<Ipopt::Index>(nonlinear_.size());
  }

  bool get_list_of_nonlinear_variables(Ipopt::Index count, Ipopt::Index* positions) override {
    std::copy(nonlinear_.begin(), nonlinear_.begin() + count, positions);
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj, Ipopt::Number inf_pr,
                             Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    last_ = {iter, obj, inf_pr, inf_du, mu};
    return p_.options().progress ? p_.options().progress(last_) : true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number obj, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    objective_ = obj;
  }

  const Eigen::VectorXd& solution() const { return solution_; }
  double objective() const { return objective_; }
  const CollocationProgress& last_iteration() const { return last_; }

 private:
  const CollocationTranscription<Dynamics>& p_;
  Eigen::VectorXd start_, solution_;
  double objective_ = 0.0;
  std::vector<int> nonlinear_;
  CollocationProgress last_;
};

}  // namespace detail

/// \brief The guess sampled from a plan (LqPlan, SectionalPlan, ...: anything with
/// q(t), qd(t), qdd(t)) at the nodes of `options`; tau is left to the dynamics.
template <class Plan>
CollocationGuess sample_guess(const Plan& plan, const CollocationOptions& options) {
  const int rows = options.intervals + 1;
  const int n = static_cast<int>(options.q1.size());
  CollocationGuess g;
  g.q.resize(rows, n);
  g.qd.resize(rows, n);
  g.qdd.resize(rows, n);
  for (int k = 0; k < rows; ++k) {
    const double t =
        k == options.intervals ? options.t2 : options.t1 + (options.t2 - options.t1) * k / options.intervals;
    g.q.row(k) = plan.q(t).transpose();
    g.qd.row(k) = plan.qd(t).transpose();
    g.qdd.row(k) = plan.qdd(t).transpose();
  }
  return g;
}

/// \brief Plans a motion by trapezoidal direct collocation (see the top of this file).
/// \param dynamics: the model's adapter (inverse_dynamics, mass_matrix, inverse_dynamics_derivatives,
///        optionally inverse_dynamics_hessian)
/// \param options: problem and solver settings
/// \param guess: initial guess at the nodes; nullptr: the LQ plan (lq_planner.hpp) between
///        the boundary states, with tau = ID along it
/// \return the solution, with Ipopt's status Solve_Succeeded or Solved_To_Acceptable_Level
///         (the latter only with the constraints met to constraint_tolerance)
/// \throws std::invalid_argument on bad options or guess sizes
/// \throws CollocationError when Ipopt ends with any other status
template <class Dynamics>
CollocationResult plan_collocation(const Dynamics& dynamics, const CollocationOptions& options,
                                   const CollocationGuess* guess = nullptr) {
  const CollocationTranscription<Dynamics> problem(dynamics, options);
  const int n = problem.dof();
  Eigen::VectorXd start;
  if (guess) {
    start = problem.pack(*guess);
  } else {
    Eigen::VectorXd x1(2 * n), x2(2 * n);
    x1 << options.q1, options.qd1;
    x2 << options.q2, options.qd2;
    start = problem.pack(sample_guess(LqPlan(options.t1, options.t2, x1, x2), options));
  }

  // Ipopt owns the TNLP through its reference-counted pointer
  auto* nlp = new detail::CollocationNlp<Dynamics>(problem, start);
  const Ipopt::SmartPtr<Ipopt::TNLP> owner(nlp);
  const Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(true);  // the dynamics' own exceptions reach the caller
  Ipopt::OptionsList& opt = *app->Options();
  opt.SetIntegerValue("print_level", options.print_level);
  opt.SetStringValue("sb", "yes");  // no banner
  opt.SetStringValue("hessian_approximation", problem.exact_hessian() ? "exact" : "limited-memory");
  opt.SetStringValue("nlp_scaling_method", "user-scaling");  // CollocationNlp::get_scaling_parameters
  opt.SetNumericValue("tol", options.tolerance);
  opt.SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  opt.SetNumericValue("acceptable_constr_viol_tol", options.constraint_tolerance);
  opt.SetIntegerValue("max_iter", options.max_iterations);
  for (const auto& [name, value] : options.ipopt_strings)
    if (!opt.SetStringValue(name, value)) throw std::invalid_argument("mbgen::plan_collocation: Ipopt option " + name + " = " + value);
  for (const auto& [name, value] : options.ipopt_numbers)
    if (!opt.SetNumericValue(name, value)) throw std::invalid_argument("mbgen::plan_collocation: Ipopt option " + name);
  for (const auto& [name, value] : options.ipopt_integers)
    if (!opt.SetIntegerValue(name, value)) throw std::invalid_argument("mbgen::plan_collocation: Ipopt option " + name);
  std::istringstream no_option_file;  // never read ./ipopt.opt
  Ipopt::ApplicationReturnStatus status = app->Initialize(no_option_file);
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(owner);

  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  const int iterations = Ipopt::IsValid(stats) ? static_cast<int>(stats->IterationCount()) : 0;
  const std::string name = ipopt_status_name(status);
  if (status != Ipopt::Solve_Succeeded && status != Ipopt::Solved_To_Acceptable_Level) {
    const CollocationProgress& last = nlp->last_iteration();
    throw CollocationError("Ipopt stopped with " + name + " after " + std::to_string(iterations) +
                               " iterations (last objective " + std::to_string(last.objective) +
                               ", infeasibility " + std::to_string(last.infeasibility) + ")",
                           name, iterations,
                           nlp->solution().size() ? problem.unpack(nlp->solution()) : CollocationGuess{});
  }

  CollocationResult r;
  const CollocationGuess nodes = problem.unpack(nlp->solution());
  r.q = nodes.q;
  r.qd = nodes.qd;
  r.qdd = nodes.qdd;
  r.tau = nodes.tau;
  r.t.resize(options.intervals + 1);
  for (int k = 0; k <= options.intervals; ++k) r.t[k] = problem.node_time(k);
  r.objective = problem.objective(nlp->solution().data());
  Eigen::VectorXd g(problem.constraint_count());
  problem.constraints(nlp->solution().data(), g.data());
  r.constraint_violation = g.cwiseAbs().maxCoeff();
  r.iterations = iterations;
  r.status = name;
  r.hessian = problem.exact_hessian() ? CollocationHessian::kExact : CollocationHessian::kLimitedMemory;
  return r;
}

}  // namespace mbgen
