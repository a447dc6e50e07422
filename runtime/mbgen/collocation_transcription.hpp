// mbgen runtime: the direct-collocation transcription of an optimal control problem
// (collocation.hpp solves it with Ipopt).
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
// The energy cost in the split form (CollocationEnergyForm::kSplit) adds at every
// node the variables p+ and p- (n each, >= 0) and the rows
//   tau_i qd_i - p+_i + p-_i = 0,
// with the integrand sum_i (p+_i + p-_i), linear. Where both p+_i and p-_i are > 0,
// lowering both by the same amount keeps the row and lowers the cost, so at an optimum
// one of them is 0 and the integrand is sum_i |tau_i qd_i| exactly: the cost is the
// absolute work, with no smoothing and no kink in any function Ipopt sees (the kink of
// |P| has moved into the bounds p+- >= 0).
//
// Derivatives. The constraint Jacobian is exact and sparse: the defects are
// linear, and the dynamics rows of node k hold dtau/dq, dtau/dqd and
// dtau/dqdd = M(q_k) from the model, and -I for tau_k. The planner never
// differences anything. The Hessian of the Lagrangian
//   sigma grad^2 f + sum_k grad^2 (lambda_k^T ID(q_k, qd_k, qdd_k))
// (lambda_k: the multipliers of node k's dynamics rows; the defects are linear and
// add nothing; the split form's power rows add their multiplier at (tau_i, qd_i)) is
// either exact (CollocationHessian::kExact: the cost's analytic second derivatives
// and the adapter's inverse_dynamics_hessian) or Ipopt's limited-memory quasi-Newton
// (BFGS) approximation (kLimitedMemory, `hessian_approximation limited-memory`),
// restricted to the variables that enter nonlinearly. The exact Hessian's sparsity
// follows from the structure and holds for every model: node k's block couples only
// node k's variables, and in x = (q, qd, qdd)
//   d2(lambda^T tau)/dqdd dqdd = 0 and d2(lambda^T tau)/dqdd dqd = 0,
// since dtau/dqdd = M(q) depends on q only, while the (q, q), (qd, q), (qd, qd) and
// (qdd, q) blocks are dense in general (the Coriolis terms are quadratic in qd, M
// depends on q). The cost adds qdd_i qdd_i (acceleration cost or r > 0), tau_i tau_i
// (torque cost, W_i > 0) and tau_i tau_i, tau_i qd_i, qd_i qd_i (smooth energy cost),
// the split form's power rows tau_i qd_i; tau enters nothing else, and p+ and p- enter
// only linearly. Zeros of one model inside those blocks are not exploited
// (chinup14's tau does not depend on its bar slides' q, whose rows are zero): the
// planner sees the adapter's values, not its expressions. Ipopt's scaling is ours:
// tau and the dynamics rows by each coordinate's largest |tau| in the initial
// guess, p+, p- and the power rows by its largest |tau qd|, the cost by its initial
// value, so that both Hessians see O(1) curvature in every block.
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
// autodiff_inverse_dynamics_derivatives (autodiff_dynamics.hpp) gives the first derivatives of any
// inverse dynamics written for a generic scalar (the generated headers'
// inverse_dynamics) by forward-mode automatic differentiation, and
// autodiff_inverse_dynamics_hessian the Hessian of lambda^T tau from scalar-generic
// first derivatives and mass matrix (the generated headers'
// inverse_dynamics_derivatives and mass_matrix) in the same way.
//
// Like rnea.hpp, this header uses dynamic-size Eigen types (STYLE.md item 5 cannot
// hold: n and N are only known at run time).
#pragma once

#include <mbgen/collocation_options.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace mbgen {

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
/// Variables, node-major: node k holds [q_k, qd_k, qdd_k, tau_k] at 4 n k, in the split
/// energy form [q_k, qd_k, qdd_k, tau_k, p+_k, p-_k] at 6 n k (node_variables() per node).
/// Constraints, node-major: node k holds its dynamics ID(q_k, qd_k, qdd_k) - tau_k at rows
/// dynamics_row(k) .. dynamics_row(k) + n - 1, in the split form then its power rows
/// tau_k qd_k - p+_k + p-_k, then (k < N) the q and qd defects of interval [t_k, t_{k+1}];
/// dynamics_row(k) is 3 n k, in the split form 4 n k.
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
    node_variables_ = (split() ? 6 : 4) * n_;
    node_rows_ = (split() ? 4 : 3) * n_;
  }

  int dof() const { return n_; }
  int intervals() const { return o_.intervals; }
  /// True for the energy cost in the split form (variables p+ and p-, power rows).
  bool split() const { return o_.cost == CollocationCost::kEnergy && o_.energy_form == CollocationEnergyForm::kSplit; }
  /// Variables per node: 4 n, in the split form 6 n.
  int node_variables() const { return node_variables_; }
  int variable_count() const { return node_variables_ * (o_.intervals + 1); }
  /// N intervals of node_rows() (node, then defects) and the last node's own rows.
  int constraint_count() const { return node_rows_ * (o_.intervals + 1) - 2 * n_; }
  int jacobian_nonzeros() const {
    return (o_.intervals + 1) * (3 * n_ * n_ + n_ + (split() ? 4 * n_ : 0)) + 8 * n_ * o_.intervals;
  }
  const CollocationOptions& options() const { return o_; }

  /// First row of node k's dynamics (n rows); the split form's power rows follow at + n.
  int dynamics_row(int k) const { return node_rows_ * k; }

  /// Time of node k, s (t2 exactly at k = N).
  double node_time(int k) const { return k == o_.intervals ? o_.t2 : o_.t1 + h_ * k; }

  /// Index of q_k(i), qd_k(i), qdd_k(i), tau_k(i) in the variables: block b = 0, 1, 2, 3;
  /// in the split form p+_k(i), p-_k(i): b = 4, 5.
  int index(int k, int block, int i) const { return node_variables_ * k + block * n_ + i; }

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
      if (split())
        for (int i = 0; i < n_; ++i) lower[index(k, 4, i)] = lower[index(k, 5, i)] = 0.0;  // p+, p- >= 0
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
  /// In the split form p+ = max(tau qd, 0) and p- = max(-tau qd, 0), so that the power rows hold.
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
      if (!split()) continue;
      for (int i = 0; i < n_; ++i) {
        const double p = x[index(k, 3, i)] * x[index(k, 1, i)];
        x[index(k, 4, i)] = std::max(p, 0.0);
        x[index(k, 5, i)] = std::max(-p, 0.0);
      }
    }
    return x;
  }

  /// \brief x with the split form's power rows met exactly: p+ = max(P, 0) + c, p- = max(-P, 0) + c,
  /// P = tau qd, c = max(min(p+, p-), 0) from x (what the pair holds beyond |P|, kept so that the
  /// cost still shows it). Ipopt ends with p+- projected onto >= 0 (honor_original_bounds), which
  /// leaves a row off by up to its bound relaxation (bound_relax_factor 1e-8: seen 1.01e-8 W).
  /// Other forms: x unchanged.
  Eigen::VectorXd with_exact_power_split(const Eigen::VectorXd& x) const {
    Eigen::VectorXd y = x;
    if (!split()) return y;
    for (int k = 0; k <= o_.intervals; ++k)
      for (int i = 0; i < n_; ++i) {
        const double p = x[index(k, 3, i)] * x[index(k, 1, i)];
        const double c = std::max(std::min(x[index(k, 4, i)], x[index(k, 5, i)]), 0.0);
        y[index(k, 4, i)] = std::max(p, 0.0) + c;
        y[index(k, 5, i)] = std::max(-p, 0.0) + c;
      }
    return y;
  }

  /// \brief One block of the variables at every node: (N + 1) x n (block as in index()).
  Eigen::MatrixXd node_values(const Eigen::VectorXd& x, int block) const {
    Eigen::MatrixXd v(o_.intervals + 1, n_);
    for (int k = 0; k <= o_.intervals; ++k) v.row(k) = x.segment(index(k, block, 0), n_).transpose();
    return v;
  }

  /// \brief The variables as node values (rows: nodes); the split form's p+ and p- are node_values(x, 4), (x, 5).
  CollocationGuess unpack(const Eigen::VectorXd& x) const {
    return {node_values(x, 0), node_values(x, 1), node_values(x, 2), node_values(x, 3)};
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
          case CollocationCost::kEnergy:
            l += split() ? x[index(k, 4, i)] + x[index(k, 5, i)] : std::hypot(tau * qd, o_.power_smoothing);
            break;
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
            if (split()) {  // p+ + p-
              grad[index(k, 4, i)] = grad[index(k, 5, i)] = w;
              break;
            }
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
      int row = dynamics_row(k);
      const Eigen::VectorXd tau = dynamics_.inverse_dynamics(node(x, k, 0), node(x, k, 1), node(x, k, 2));
      if (tau.size() != n_) throw std::invalid_argument(size_message("the dynamics' inverse_dynamics"));
      for (int i = 0; i < n_; ++i) g[row + i] = tau[i] - x[index(k, 3, i)];
      if (split()) {
        row += n_;
        for (int i = 0; i < n_; ++i)
          g[row + i] = x[index(k, 3, i)] * x[index(k, 1, i)] - x[index(k, 4, i)] + x[index(k, 5, i)];
      }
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
  /// Lagrangian nonlinearly; the quasi-Newton Hessian approximates only those (the split
  /// form's p+ and p- enter linearly).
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
      int row = dynamics_row(k);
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
      // the split form's powers: tau_i qd_i - p+_i + p-_i
      if (split()) {
        row += n_;
        for (int i = 0; i < n_; ++i) {
          put(row + i, index(k, 1, i), x ? x[index(k, 3, i)] : 0.0);
          put(row + i, index(k, 3, i), x ? x[index(k, 1, i)] : 0.0);
          put(row + i, index(k, 4, i), -1.0);
          put(row + i, index(k, 5, i), 1.0);
        }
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
  // local indices b n + i (block b: 0 q, 1 qd, 2 qdd, 3 tau; coordinate i), row-major;
  // the split form's p+ and p- (blocks 4, 5) enter linearly and have none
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
      // (tau_i, qd_i): the smooth cost or the split form's power row
      if (o_.cost == CollocationCost::kEnergy) pattern.emplace_back(tau, n_ + i);
      const bool smooth_energy = o_.cost == CollocationCost::kEnergy && !split();
      if (smooth_energy || (o_.cost == CollocationCost::kTorque && weight(i) != 0.0)) pattern.emplace_back(tau, tau);
    }
    return pattern;
  }

  // one loop for the structure and the values, so that their orders agree
  void hessian(const double* x, double sigma, const double* lambda, int* rows, int* cols, double* values) const {
    const std::vector<std::pair<int, int>> pattern = node_hessian_pattern();
    const int nn = o_.intervals, block = 4 * n_;  // p+ and p- have no entries
    Eigen::MatrixXd local(block, block);
    std::size_t e = 0;
    for (int k = 0; k <= nn; ++k) {
      if (values) {
        local.setZero();
        // the dynamics of node k, weighted by its multipliers
        const Eigen::VectorXd q = node(x, k, 0), qd = node(x, k, 1), qdd = node(x, k, 2);
        const Eigen::VectorXd lambda_k = Eigen::Map<const Eigen::VectorXd>(lambda + dynamics_row(k), n_);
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
              if (split()) {  // the power row's multiplier times d2(tau_i qd_i)/dtau_i dqd_i = 1
                local(t, v) += lambda[dynamics_row(k) + n_ + i];
                break;
              }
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
      const int base = index(k, 0, 0);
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
    if (o_.cost == CollocationCost::kEnergy && o_.energy_form == CollocationEnergyForm::kSmooth &&
        !(o_.power_smoothing > 0.0 && std::isfinite(o_.power_smoothing)))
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
  int node_variables_ = 0, node_rows_ = 0;
};

}  // namespace mbgen
