// The chin-up by direct collocation (runtime/mbgen/collocation.hpp) on the
// generated chinup14_sym dynamics, from the LQ plan of the same boundary states,
// and the quantities that compare the two plans.
#pragma once

#include "chinup_study.hpp"

#include <mbgen/collocation.hpp>

#include <functional>
#include <vector>

namespace mbgen::chinup {

/// What `mbgen chinup --method collocation` solves, SI.
struct CollocationSettings {
  CollocationCost cost = CollocationCost::kTorque;
  int intervals = 50;            ///< N; N + 1 nodes
  std::vector<int> passive;      ///< coordinates with tau = 0 (0-based)
  Eigen::VectorXd tau_limit;     ///< n entries, +inf where none; empty: none
  /// Each hinge stays within [min(q1, q2) - margin, max(q1, q2) + margin] (rad); the
  /// slides (the bar) between their boundary values, i.e. the hands stay on the bar.
  double range_margin = 30.0 * M_PI / 180.0;
  double regularization = 10.0;  ///< CollocationOptions::acceleration_regularization
  /// CollocationOptions::energy_form; the study's default is the split form (bench/RESULTS.notes.md)
  CollocationEnergyForm energy_form = CollocationEnergyForm::kSplit;
  double power_smoothing = 1.0;  ///< CollocationOptions::power_smoothing, W
  CollocationHessian hessian = CollocationHessian::kExact;  ///< CollocationOptions::hessian
  std::function<bool(const CollocationProgress&)> progress{};
};

/// A collocation plan as a chin-up Result (rows: the nodes), with the solver's account.
struct CollocationRun {
  Result result;  ///< energies.lq_cost: 1/2 int qdd^T qdd dt by the trapezoid rule on the nodes
  CollocationResult solution;
  double seconds = 0.0;  ///< wall time of the solve
};

/// The planner's problem for these settings: bounds, the hinges' torque weight 1
/// and the slides' 0 (their tau is the bar's reaction force), the costs' options.
CollocationOptions collocation_options(const Model& model, const Boundary& boundary, const CollocationSettings& settings);

/// Plans the chin-up by collocation (collocation_options). The torque cost weighs the hinges (W = 1) and
/// not the bar slides, whose tau is the bar's reaction force. Initial guess: the LQ
/// plan (plan(boundary)) at the nodes.
/// \throws CollocationError when Ipopt does not converge
CollocationRun run_collocation(const Model& model, const Boundary& boundary, const CollocationSettings& settings);

/// \f$ \int \sum_{hinges} \tau_i^2 dt \f$ of a trajectory by the trapezoid rule, N^2 m^2 s.
double torque_squared_integral(const Model& model, const Trajectory& trajectory);

}  // namespace mbgen::chinup
