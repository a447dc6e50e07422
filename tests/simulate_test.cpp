// Forward simulation: a free 14-DOF tree conserves T + U; the report's
// constrained chain keeps |Phi| small, satisfies the equations of motion at
// every sample, the constraint forces do the prescribed-motion work, and the
// two constrained methods agree along the run.
#include "constraint_io.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "test_models.hpp"
#include "tolerances.hpp"

#include <mbgen/simulate.hpp>

#include <gtest/gtest.h>

namespace {

using mbgen::test::model_path;

double energy(const mbgen::SimulationSample& s) { return s.kinetic + s.potential; }

/// Largest |E(t) - E(0)| / (|T(0)| + |U(0) - U_min|)-like scale: relative to the
/// energy that moves, max(|T|) over the run, since U's zero is arbitrary.
double relative_energy_drift(const mbgen::SimulationResult& run) {
  double scale = 0.0, drift = 0.0;
  for (const auto& s : run.samples) scale = std::max(scale, std::abs(s.kinetic));
  for (const auto& s : run.samples) drift = std::max(drift, std::abs(energy(s) - energy(run.samples.front())));
  return drift / scale;
}

mbgen::SimulationResult free_chinup(double t_end) {
  const mbgen::Model model = mbgen::load_model(model_path("chinup14.yaml"));
  EXPECT_EQ(model.dof(), 14);
  mbgen::test::Rng rng(14);
  mbgen::SimulationOptions o;
  o.t_end = t_end;
  o.output_step = 0.05;
  o.abs_tol = o.rel_tol = 1e-12;
  const Eigen::VectorXd q0 = rng.vector(14, -0.5, 0.5), qd0 = rng.vector(14, -1, 1);
  return mbgen::simulate(model, {}, q0, qd0, o);
}

// The 10 s run: about 0.6 s of wall time (bench/simulate_bench), so
// it runs in every CI build.
TEST(Simulate, FreeChinupConservesEnergyFor10s) {
  const mbgen::SimulationResult run = free_chinup(10.0);
  double moved = 0.0;
  for (const auto& s : run.samples) moved = std::max(moved, (s.q - run.samples.front().q).norm());
  EXPECT_GT(moved, 0.5);  // a real motion, not a tree at rest
  const double drift = relative_energy_drift(run);
  EXPECT_LE(drift, mbgen::tol::kEnergyDrift);
  std::cout << "chinup14, 10 s, tau = 0: relative energy drift " << drift << ", max |q - q0| " << moved << "\n";
}

struct Chain {
  mbgen::Model model;
  mbgen::ConstraintFile file;
  Eigen::VectorXd q0, qd0;
};

Chain report_chain() {
  Chain c;
  c.model = mbgen::load_model(model_path("chain3_constrained.yaml"));
  c.file = mbgen::load_constraints(model_path("chain3_line.constraints.yaml"), c.model);
  c.q0 = Eigen::VectorXd(3);
  c.qd0 = Eigen::VectorXd(3);
  const std::vector<std::string> names = c.model.coordinate_names();
  for (int i = 0; i < 3; ++i) {
    c.q0[i] = c.file.q0.at(names[static_cast<std::size_t>(i)]);
    c.qd0[i] = c.file.qd0.at(names[static_cast<std::size_t>(i)]);
  }
  return c;
}

/// The checks every constrained run must pass, sample by sample.
void expect_consistent_run(const mbgen::Model& model, const mbgen::ConstraintSet& set,
                           const mbgen::SimulationResult& run) {
  for (const mbgen::SimulationSample& s : run.samples) {
    EXPECT_LE(s.phi_norm, mbgen::tol::kConstraintResidual) << "t = " << s.t;
    EXPECT_LE(s.velocity_residual, mbgen::tol::kConstraintResidual) << "t = " << s.t;
    // M qdd + V + G = tau + B^T lambda
    const mbgen::ConstraintTerms k = mbgen::constraint_terms(model, set, s.q, s.qd, s.t);
    const Eigen::VectorXd lhs = mbgen::inverse_dynamics(model, s.q, s.qd, s.qdd);
    const Eigen::VectorXd rhs = s.tau + k.B.transpose() * s.lambda;
    EXPECT_LE((lhs - rhs).norm(), mbgen::tol::kEquationsOfMotion * (1 + rhs.norm())) << "t = " << s.t;
    // the two methods at the same state
    const Eigen::VectorXd f = s.tau - mbgen::inverse_dynamics(model, s.q, s.qd, Eigen::VectorXd::Zero(model.dof()));
    const Eigen::VectorXd gamma = mbgen::constraint_rhs(k.B, s.qd, k.bias, k.phi, k.phi_t, k.phi_tt, {});
    const Eigen::MatrixXd M = mbgen::mass_matrix(model, s.q);
    const auto a = mbgen::solve_orthogonal_complement(M, f, k.B, gamma);
    const auto b = mbgen::solve_augmented(M, f, k.B, gamma);
    ASSERT_TRUE(a.ok() && b.ok()) << a.message << b.message;
    EXPECT_LE((a.qdd - b.qdd).lpNorm<Eigen::Infinity>(), mbgen::tol::kMethodAgreement * (1 + b.qdd.norm()));
    EXPECT_LE((a.lambda - b.lambda).lpNorm<Eigen::Infinity>(), mbgen::tol::kMethodAgreement * (1 + b.lambda.norm()));
  }
}

TEST(Simulate, ReportChainFollowsTheLineAtConstantSpeed) {
  const Chain c = report_chain();
  mbgen::SimulationOptions o;
  o.t_end = 0.6;
  o.output_step = 0.002;
  for (const auto method : {mbgen::ConstrainedMethod::kOrthogonalComplement, mbgen::ConstrainedMethod::kAugmented}) {
    o.method = method;
    const mbgen::SimulationResult run = mbgen::simulate(c.model, c.file.constraints, c.q0, c.qd0, o);
    EXPECT_LT(run.initial_correction, mbgen::tol::kConstraintResidual);
    expect_consistent_run(c.model, c.file.constraints, run);
    double phi_max = 0.0;
    for (const auto& s : run.samples) phi_max = std::max(phi_max, s.phi_norm);
    // the end point is where eqs 34, 35 put it
    const auto& last = run.samples.back();
    const mbgen::PointMotion p = mbgen::point_motion(c.model, last.q, last.qd, 3, {0.1, 0, 0});
    EXPECT_NEAR(p.position.x(), 0.5, mbgen::tol::kConstraintResidual);
    EXPECT_NEAR(p.position.y(), -0.6 + 2.0 * 0.6, mbgen::tol::kConstraintResidual);
    EXPECT_NEAR(p.velocity.y(), 2.0, mbgen::tol::kConstraintResidual);
    // power of the constraint forces = the prescribed-motion power: lambda^T B qd
    // = -lambda^T Phi_t = lambda_speed * 2 m/s, and with tau = 0 it is dE/dt;
    // E(t) - E(0) against the trapezoid integral of that power
    double work = 0.0, worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < run.samples.size(); ++i) {
      const auto& s = run.samples[i];
      EXPECT_NEAR(s.constraint_power, 2.0 * s.lambda[1], mbgen::tol::kEquationsOfMotion * (1 + std::abs(s.constraint_power)));
      if (i > 0) work += 0.5 * (s.t - run.samples[i - 1].t) * (s.constraint_power + run.samples[i - 1].constraint_power);
      worst = std::max(worst, std::abs(energy(s) - energy(run.samples.front()) - work));
      scale = std::max(scale, std::abs(work));
    }
    EXPECT_LE(worst, mbgen::tol::kWorkTrapezoid * scale);
    std::cout << "chain3 line + speed (" << (method == mbgen::ConstrainedMethod::kAugmented ? "augmented" : "complement")
              << "): max |Phi| " << phi_max << ", work-energy mismatch " << worst << " J of " << scale << " J\n";
  }
}

TEST(Simulate, ScleronomicConstraintIsWorkless) {
  // only the line x = 0.5: the chain swings with its end on the line, T + U constant
  Chain c = report_chain();
  c.file.constraints.rows.resize(1);
  ASSERT_TRUE(c.file.constraints.workless());
  mbgen::SimulationOptions o;
  o.t_end = 2.0;
  o.output_step = 0.01;
  const mbgen::SimulationResult run = mbgen::simulate(c.model, c.file.constraints, c.q0, c.qd0, o);
  expect_consistent_run(c.model, c.file.constraints, run);
  for (const auto& s : run.samples)
    EXPECT_LE(std::abs(s.constraint_power), mbgen::tol::kEquationsOfMotion * (1 + s.lambda.norm() * s.qd.norm()));
  EXPECT_LE(relative_energy_drift(run), mbgen::tol::kEnergyDrift);
}

TEST(Simulate, PrescribedCoordinateAndVelocityRowFixTheMotion) {
  // m = n = 3: the line, the report's eq. 33 (hip + knee + ankle rates = 0) and
  // a prescribed knee angle; B is square and the motion fully prescribed
  Chain c = report_chain();
  mbgen::ConstraintSet& set = c.file.constraints;
  set.rows.resize(1);
  mbgen::ConstraintRow rates;
  rates.label = "foot_level";
  rates.kind = mbgen::RowKind::kRates;
  rates.weights = {{0, 1.0}, {1, 1.0}, {2, 1.0}};
  set.rows.push_back(rates);
  mbgen::ConstraintRow knee;
  knee.label = "knee";
  knee.kind = mbgen::RowKind::kCoordinates;
  knee.weights = {{1, 1.0}};
  knee.target.coefficients = {c.q0[1], 0.5, -0.4};
  set.rows.push_back(knee);
  mbgen::SimulationOptions o;
  o.t_end = 0.5;
  o.output_step = 0.01;
  const mbgen::SimulationResult run = mbgen::simulate(c.model, set, c.q0, Eigen::VectorXd::Zero(3), o);
  expect_consistent_run(c.model, set, run);
  for (const auto& s : run.samples) {
    EXPECT_NEAR(s.q[1], knee.target(s.t), mbgen::tol::kConstraintResidual);
    EXPECT_NEAR(s.qd.sum(), 0.0, mbgen::tol::kConstraintResidual);
  }
}

TEST(Simulate, ARankDeficientConstraintSetStopsWithAClearError) {
  Chain c = report_chain();
  c.file.constraints.rows.push_back(c.file.constraints.rows[0]);  // the line twice
  mbgen::SimulationOptions o;
  o.t_end = 0.1;
  try {
    mbgen::simulate(c.model, c.file.constraints, c.q0, c.qd0, o);
    FAIL() << "no error";
  } catch (const mbgen::SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("rank 2 < 3"), std::string::npos) << e.what();
  }
}

TEST(Simulate, AppliedTorqueDoesItsWork) {
  // free chain, tau(t) = a constant hip torque ramping in: E(T) - E(0) = int tau^T qd dt
  const Chain c = report_chain();
  mbgen::SimulationOptions o;
  o.t_end = 1.0;
  o.output_step = 0.001;
  o.torque = [](double t) { return Eigen::Vector3d(5.0 * t, -1.0, 0.2); };
  const mbgen::SimulationResult run = mbgen::simulate(c.model, {}, c.q0, c.qd0, o);
  double work = 0.0;
  for (std::size_t i = 1; i < run.samples.size(); ++i) {
    const auto& a = run.samples[i - 1];
    const auto& b = run.samples[i];
    work += 0.5 * (b.t - a.t) * (a.tau.dot(a.qd) + b.tau.dot(b.qd));
  }
  const double delta = energy(run.samples.back()) - energy(run.samples.front());
  EXPECT_NEAR(delta, work, mbgen::tol::kWorkTrapezoid * (1 + std::abs(work)));
}

}  // namespace
