#include "chinup_collocation.hpp"
#include "chinup_hessian.hpp"

#include <mbgen/energy.hpp>
#include <mbgen/parameters.hpp>
#include <mbgen/rnea.hpp>

#include "chinup14_sym.hpp"

#include <fmt/format.h>

#include <chrono>
#include <limits>

namespace mbgen::chinup {

namespace dyn = mbgen::models::chinup14_sym;

namespace {

// chinup14_sym with one subject's parameters as the planner's dynamics adapter
class Chinup14Dynamics {
 public:
  explicit Chinup14Dynamics(const Model& model) : p_(parameters_from_model<dyn::Parameters>(model)) {}
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd) const {
    return dyn::inverse_dynamics(q, qd, qdd, p_);
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const { return dyn::mass_matrix(q, p_); }
  // the emitted partial derivatives of the inverse dynamics
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_dqd) const {
    const auto d = dyn::inverse_dynamics_derivatives(q, qd, qdd, p_);
    dtau_dq = d.dtau_dq;
    dtau_dqd = d.dtau_dqd;
  }
  // the Hessian of lambda^T tau by automatic differentiation of the emitted derivatives
  Eigen::MatrixXd inverse_dynamics_hessian(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Eigen::VectorXd& qdd, const Eigen::VectorXd& lambda) const {
    return chinup::inverse_dynamics_hessian(p_, q, qd, qdd, lambda);
  }

 private:
  dyn::Parameters<double> p_;
};

bool is_hinge(const Model& m, int k) { return m.coordinate_joint(k).type == JointType::kRevolute; }

}  // namespace

double torque_squared_integral(const Model& model, const Trajectory& tr) {
  Eigen::VectorXd integrand = Eigen::VectorXd::Zero(tr.t.size());
  for (int k = 0; k < model.dof(); ++k)
    if (is_hinge(model, k)) integrand += tr.tau.col(k).cwiseAbs2();
  double sum = 0.0;
  for (Eigen::Index i = 0; i + 1 < tr.t.size(); ++i) sum += 0.5 * (tr.t[i + 1] - tr.t[i]) * (integrand[i] + integrand[i + 1]);
  return sum;
}

CollocationOptions collocation_options(const Model& model, const Boundary& b, const CollocationSettings& s) {
  const int n = model.dof();
  CollocationOptions o;
  o.t1 = b.t1;
  o.t2 = b.t2;
  o.intervals = s.intervals;
  o.q1 = b.q1;
  o.qd1 = b.qd1;
  o.q2 = b.q2;
  o.qd2 = b.qd2;
  o.cost = s.cost;
  o.passive = s.passive;
  o.tau_limit = s.tau_limit;
  o.acceleration_regularization = s.regularization;
  o.energy_form = s.energy_form;
  o.power_smoothing = s.power_smoothing;
  o.hessian = s.hessian;
  o.progress = s.progress;
  o.q_lower.resize(n);
  o.q_upper.resize(n);
  o.torque_weight.resize(n);
  for (int k = 0; k < n; ++k) {
    const double margin = is_hinge(model, k) ? s.range_margin : 0.0;
    o.q_lower[k] = std::min(b.q1[k], b.q2[k]) - margin;
    o.q_upper[k] = std::max(b.q1[k], b.q2[k]) + margin;
    o.torque_weight[k] = is_hinge(model, k) ? 1.0 : 0.0;
  }
  return o;
}

CollocationRun run_collocation(const Model& model, const Boundary& b, const CollocationSettings& s) {
  if (model.dof() != dyn::kDof) throw std::invalid_argument("chinup: the model does not have chinup14's coordinates");
  const Chinup14Dynamics dynamics(model);
  const CollocationOptions o = collocation_options(model, b, s);
  const CollocationGuess guess = sample_guess(plan(b), o);

  CollocationRun run;
  const auto start = std::chrono::steady_clock::now();
  run.solution = plan_collocation(dynamics, o, &guess);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Trajectory& tr = run.result.trajectory;
  tr.t = run.solution.t;
  tr.q = run.solution.q;
  tr.qd = run.solution.qd;
  tr.qdd = run.solution.qdd;
  tr.tau = run.solution.tau;
  tr.power = joint_powers(tr.tau, tr.qd);
  Energies& e = run.result.energies;
  e.absolute = absolute_work(tr.t, tr.tau, tr.qd);
  e.positive = positive_work(tr.t, tr.tau, tr.qd);
  double j = 0.0;
  for (Eigen::Index i = 0; i + 1 < tr.t.size(); ++i)
    j += 0.25 * (tr.t[i + 1] - tr.t[i]) * (tr.qdd.row(i).squaredNorm() + tr.qdd.row(i + 1).squaredNorm());
  e.lq_cost = j;
  e.delta_u = potential_energy(model, b.q2) - potential_energy(model, b.q1);
  return run;
}

}  // namespace mbgen::chinup
