// mbgen runtime: the options, initial guess and result of direct collocation
// (collocation_transcription.hpp: the method; collocation.hpp: plan_collocation).
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mbgen {


/// The integrand L of the collocation cost.
enum class CollocationCost {
  kAcceleration,  ///< \f$ \tfrac12 \ddot q^T \ddot q \f$: the LQ plan's cost with R = I (lq_planner.hpp)
  kTorque,        ///< \f$ \tau^T W \tau \f$, W diagonal (CollocationOptions::torque_weight)
  kEnergy,        ///< \f$ \sum_i |P_i| \f$, \f$ P_i = \tau_i \dot q_i \f$, in the form CollocationOptions::energy_form
};

/// How the energy cost's \f$ |P_i| \f$ enters the nonlinear program (CollocationCost::kEnergy).
enum class CollocationEnergyForm {
  /// \f$ \sqrt{P_i^2 + \varepsilon^2} \f$ (\f$ \varepsilon \f$: CollocationOptions::power_smoothing):
  /// no extra variables, but the integrand's curvature \f$ \varepsilon^2 / s^3 \f$ spikes
  /// where P_i changes sign
  kSmooth,
  /// exact: per node and coordinate two more variables \f$ p^+_i, p^-_i \ge 0 \f$ and one more
  /// equality row \f$ \tau_i \dot q_i - p^+_i + p^-_i = 0 \f$, the integrand \f$ p^+_i + p^-_i \f$
  /// (linear). At an optimum one of the two is 0, so the cost is \f$ \int \sum_i |P_i| dt \f$ by
  /// the trapezoid rule, with no smoothing.
  kSplit,
};

/// "smooth" or "split".
inline const char* collocation_energy_form_name(CollocationEnergyForm f) {
  switch (f) {
    case CollocationEnergyForm::kSmooth: return "smooth";
    case CollocationEnergyForm::kSplit: return "split";
  }
  return "unknown";
}

/// The Hessian of the Lagrangian that Ipopt is given (collocation_transcription.hpp).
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
  /// The form of kEnergy's \f$ |P_i| \f$. kSmooth, the default, keeps the variables and rows of
  /// the other costs; kSplit adds 2 n variables and n rows per node (collocation_transcription.hpp).
  CollocationEnergyForm energy_form = CollocationEnergyForm::kSmooth;
  /// \f$ \varepsilon \f$ of kEnergy in the form kSmooth, W (kSplit has none). Each joint's
  /// integrand exceeds |P_i| by at most \f$ \varepsilon \f$ (by \f$ \varepsilon \f$ where
  /// P_i = 0), so the cost overstates \f$ \int \sum |P_i| dt \f$ by at most
  /// \f$ n \varepsilon (t_2 - t_1) \f$; 1 W is small against human joint powers (tens to
  /// hundreds of W) and keeps the integrand's curvature \f$ \dot q^2 / \varepsilon \f$
  /// moderate for the quasi-Newton Hessian.
  double power_smoothing = 1.0;
  /// The Hessian of the Lagrangian. kAuto is kExact for adapters with inverse_dynamics_hessian:
  /// on the chin-up's torque cost it needs 50 iterations where the quasi-Newton Hessian needs
  /// 894 (N = 50), a twentieth of the CPU time. On the smooth energy cost Ipopt did not
  /// converge with it (its curvature spikes where a power changes sign); kLimitedMemory did
  /// (bench/RESULTS.md). On the split energy cost both converge, in 37 and 38 iterations
  /// (chin-up, N = 50; bench/RESULTS.notes.md).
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
  /// max |g| over dynamics (N m, N), defects (rad, m, rad/s, m/s) and the split form's power rows (W)
  double constraint_violation = 0.0;
  int iterations = 0;
  std::string status;               ///< Ipopt's ApplicationReturnStatus name
  CollocationHessian hessian = CollocationHessian::kExact;  ///< the one used: kExact or kLimitedMemory
  /// CollocationEnergyForm::kSplit: \f$ p^+ \f$ and \f$ p^- \f$ at the nodes, (N + 1) x n each, W,
  /// with tau qd = p+ - p- to rounding (CollocationTranscription::with_exact_power_split);
  /// other costs and forms: empty.
  Eigen::MatrixXd power_positive, power_negative;
};

}  // namespace mbgen
