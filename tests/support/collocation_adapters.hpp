// Dynamics adapters and helpers shared by the collocation tests (collocation.hpp):
// linear dynamics with constant derivatives, an adapter without inverse_dynamics_hessian,
// the generated arm2 and arm3d headers with their emitted derivatives (and arm2 with
// AutoDiff ones), the violation of a solution recomputed from its nodes, rest-to-rest options,
// the list of costs (the energy cost in both forms) that the derivative tests run through.
#pragma once

#include <mbgen/collocation.hpp>

#include "arm2.hpp"
#include "arm3d.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <string>

namespace mbgen::test {

using mbgen::CollocationCost;
using mbgen::CollocationEnergyForm;
using mbgen::CollocationOptions;
using mbgen::CollocationResult;

// A cost and, for the energy cost, its form.
struct CostAndForm {
  CollocationCost cost;
  CollocationEnergyForm energy_form = CollocationEnergyForm::kSmooth;
};

// Every cost, the energy cost in both forms; the split form last, so that the draws of a
// seeded loop over them are those of the costs before it was added.
inline constexpr CostAndForm kEveryCost[] = {{CollocationCost::kAcceleration},
                                             {CollocationCost::kTorque},
                                             {CollocationCost::kEnergy, CollocationEnergyForm::kSmooth},
                                             {CollocationCost::kEnergy, CollocationEnergyForm::kSplit}};

inline std::string cost_name(const CostAndForm& c) {
  switch (c.cost) {
    case CollocationCost::kAcceleration: return "acceleration";
    case CollocationCost::kTorque: return "torque";
    case CollocationCost::kEnergy: return std::string("energy, ") + mbgen::collocation_energy_form_name(c.energy_form);
  }
  return "unknown";
}

// tau = A qdd + D qd + K q: linear dynamics, so every derivative is a constant matrix.
struct LinearDynamics {
  Eigen::MatrixXd a, d, k;
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
    return a * qdd + d * qd + k * q;
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd&) const { return a; }
  void inverse_dynamics_derivatives(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                    Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_dqd) const {
    dtau_dq = k;
    dtau_dqd = d;
  }
  // linear dynamics: every second derivative is zero
  Eigen::MatrixXd inverse_dynamics_hessian(const Eigen::VectorXd& q, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                           const Eigen::VectorXd&) const {
    return Eigen::MatrixXd::Zero(3 * q.size(), 3 * q.size());
  }
};

// An adapter without inverse_dynamics_hessian, as written before the exact Hessian.
template <class Dynamics>
struct WithoutHessian {
  Dynamics dynamics;
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
    return dynamics.inverse_dynamics(q, qd, qdd);
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const { return dynamics.mass_matrix(q); }
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_dqd) const {
    dynamics.inverse_dynamics_derivatives(q, qd, qdd, dtau_dq, dtau_dqd);
  }
};
static_assert(mbgen::kHasInverseDynamicsHessian<LinearDynamics>);
static_assert(!mbgen::kHasInverseDynamicsHessian<WithoutHessian<LinearDynamics>>);

inline LinearDynamics double_integrator(int n) {
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(n, n);
  return {Eigen::MatrixXd::Identity(n, n), zero, zero};
}

namespace arm2 = mbgen::models::arm2;

// The generated arm2 header as a planner adapter, with its emitted derivatives.
struct Arm2Dynamics {
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
    return arm2::inverse_dynamics(q, qd, qdd);
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const { return arm2::mass_matrix(q); }
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_dqd) const {
    const auto d = arm2::inverse_dynamics_derivatives(q, qd, qdd);
    dtau_dq = d.dtau_dq;
    dtau_dqd = d.dtau_dqd;
  }
  Eigen::MatrixXd inverse_dynamics_hessian(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Eigen::VectorXd& qdd, const Eigen::VectorXd& lambda) const {
    return mbgen::autodiff_inverse_dynamics_hessian<arm2::kDof>(
        [](const auto& a, const auto& b, const auto& c) { return arm2::inverse_dynamics_derivatives(a, b, c); },
        [](const auto& a) { return arm2::mass_matrix(a); }, q, qd, qdd, lambda);
  }
};

namespace arm3d = mbgen::models::arm3d;

// The generated 4-dof 3D arm, whose Hessian has no structural zeros inside its blocks
// (arm2's tau does not depend on the shoulder angle).
struct Arm3dDynamics {
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
    return arm3d::inverse_dynamics(q, qd, qdd);
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const { return arm3d::mass_matrix(q); }
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_dqd) const {
    const auto d = arm3d::inverse_dynamics_derivatives(q, qd, qdd);
    dtau_dq = d.dtau_dq;
    dtau_dqd = d.dtau_dqd;
  }
  Eigen::MatrixXd inverse_dynamics_hessian(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Eigen::VectorXd& qdd, const Eigen::VectorXd& lambda) const {
    return mbgen::autodiff_inverse_dynamics_hessian<arm3d::kDof>(
        [](const auto& a, const auto& b, const auto& c) { return arm3d::inverse_dynamics_derivatives(a, b, c); },
        [](const auto& a) { return arm3d::mass_matrix(a); }, q, qd, qdd, lambda);
  }
};

// The same with the derivatives by automatic differentiation through the emitted
// inverse_dynamics (autodiff_inverse_dynamics_derivatives).
struct Arm2AutoDiffDynamics : Arm2Dynamics {
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_dqd) const {
    mbgen::autodiff_inverse_dynamics_derivatives<arm2::kDof>(
        [](const auto& a, const auto& b, const auto& c) { return arm2::inverse_dynamics(a, b, c); }, q, qd, qdd, dtau_dq,
        dtau_dqd);
  }
};

inline double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// The defects and the dynamics of a solution, recomputed here from its node values.
template <class Dynamics>
double recomputed_violation(const Dynamics& dynamics, const CollocationResult& r) {
  double worst = 0.0;
  const Eigen::Index nodes = r.t.size();
  for (Eigen::Index k = 0; k < nodes; ++k) {
    const Eigen::VectorXd tau = dynamics.inverse_dynamics(r.q.row(k).transpose(), r.qd.row(k).transpose(),
                                                          r.qdd.row(k).transpose());
    worst = std::max(worst, max_abs(tau - r.tau.row(k).transpose()));
    if (k + 1 == nodes) break;
    const double h = r.t[k + 1] - r.t[k];
    worst = std::max(worst, max_abs(r.q.row(k + 1) - r.q.row(k) - 0.5 * h * (r.qd.row(k) + r.qd.row(k + 1))));
    worst = std::max(worst, max_abs(r.qd.row(k + 1) - r.qd.row(k) - 0.5 * h * (r.qdd.row(k) + r.qdd.row(k + 1))));
  }
  return worst;
}

inline CollocationOptions rest_to_rest(const Eigen::VectorXd& q1, const Eigen::VectorXd& q2, double t1, double t2, int n) {
  CollocationOptions o;
  o.t1 = t1;
  o.t2 = t2;
  o.intervals = n;
  o.q1 = q1;
  o.q2 = q2;
  o.qd1 = o.qd2 = Eigen::VectorXd::Zero(q1.size());
  return o;
}

}  // namespace mbgen::test
