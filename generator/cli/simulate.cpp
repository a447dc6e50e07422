// `mbgen simulate MODEL`: forward dynamics of a model, free or under a
// constraints file, with applied torques from a CSV; writes a CSV of the run
// and PNG charts.
#include "cli.hpp"

#include "constraint_io.hpp"
#include "csv.hpp"
#include "mimic.hpp"
#include "number.hpp"
#include "model_io.hpp"
#include "plot.hpp"
#include "torque_table.hpp"

#include <mbgen/simulate.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

namespace mbgen::cli {

namespace {

constexpr double kMaxSamples = 1e6;

struct SimulateOptions {
  std::string model, constraints, torques, out;
  double t_end = NAN;
  double dt = 0.01;
  std::vector<std::string> q0, qd0;
  std::string method = "complement";
  double alpha = Baumgarte{}.alpha, beta = Baumgarte{}.beta;
  double rtol = SimulationOptions{}.rel_tol, atol = SimulationOptions{}.abs_tol;
  bool no_project = false;
};

void check_finite(double v, const std::string& what, bool positive) {
  if (!std::isfinite(v) || (positive && !(v > 0.0)))
    throw UsageError(fmt::format("{}: {} is not a finite{} number", what, v, positive ? " positive" : ""));
}

// a mimic joint's state follows the joint it mimics: giving it is an error
void check_not_mimic(const Model& model, const MimicReduction& r, std::size_t k, const std::string& where) {
  const std::vector<std::string> names = model.coordinate_names();
  if (r.followed(k) != k)
    throw UsageError(fmt::format("{}: '{}' is a mimic joint: its state follows '{}' ({} * q {})", where, names[k],
                                 names[r.followed(k)], r.factor[k], plus_offset(r.offset[k])));
}

// NAME=VALUE pairs onto `x`, in SI units
void apply(const std::vector<std::string>& pairs, const char* option, const Model& model, const MimicReduction& r,
           Eigen::VectorXd& x) {
  const std::vector<std::string> names = model.coordinate_names();
  for (const std::string& p : pairs) {
    const std::size_t eq = p.find('=');
    const auto it = std::find(names.begin(), names.end(), p.substr(0, eq));
    if (eq == std::string::npos || it == names.end())
      throw UsageError(fmt::format("{} '{}': expected NAME=VALUE with NAME a coordinate of {}", option, p, model.name));
    check_not_mimic(model, r, static_cast<std::size_t>(it - names.begin()), fmt::format("{} '{}'", option, p));
    const std::optional<double> v = to_number(std::string_view(p).substr(eq + 1));
    if (!v) throw UsageError(fmt::format("{} '{}': the value is not a finite number", option, p));
    x[it - names.begin()] = *v;
  }
}

Eigen::VectorXd from_file(const std::map<std::string, double>& values, const Model& model, const MimicReduction& r,
                          const std::string& where) {
  const std::vector<std::string> names = model.coordinate_names();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(model.dof());
  for (const auto& [name, v] : values) {
    const auto k = static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
    check_not_mimic(model, r, k, where);
    x[static_cast<Eigen::Index>(k)] = v;
  }
  return x;
}

// the constraints file's rows and one coupling row per mimic joint (mimic.hpp)
ConstraintSet with_mimic_rows(ConstraintSet set, const Model& model) {
  for (ConstraintRow& row : mimic_coupling_rows(model)) {
    if (std::any_of(set.rows.begin(), set.rows.end(), [&row](const ConstraintRow& r) { return r.label == row.label; }))
      throw UsageError(fmt::format("{}: the row name '{}' is taken by the coupling of mimic joint '{}'", set.source_path,
                                   row.label, row.label.substr(0, row.label.size() - 6)));
    set.rows.push_back(std::move(row));
  }
  return set;
}

void write_outputs(const std::filesystem::path& dir, const Model& model, const ConstraintSet& set,
                   const SimulationResult& run) {
  std::vector<CsvColumn> cols;
  auto column = [&](const std::string& name, auto get) {
    std::vector<double> v;
    for (const SimulationSample& s : run.samples) v.push_back(get(s));
    cols.push_back({name, v});
  };
  column("t", [](const SimulationSample& s) { return s.t; });
  const std::vector<std::string> names = model.coordinate_names();
  for (const char* what : {"q", "qd", "qdd", "tau"}) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto i = static_cast<Eigen::Index>(k);
      const std::string w = what;
      column(w + "_" + names[k], [&](const SimulationSample& s) {
        return w == "q" ? s.q[i] : w == "qd" ? s.qd[i] : w == "qdd" ? s.qdd[i] : s.tau[i];
      });
    }
  }
  for (int r = 0; r < set.size(); ++r)
    column("lambda_" + set.rows[static_cast<std::size_t>(r)].label, [&](const SimulationSample& s) { return s.lambda[r]; });
  column("phi_norm", [](const SimulationSample& s) { return s.phi_norm; });
  column("velocity_residual", [](const SimulationSample& s) { return s.velocity_residual; });
  column("constraint_power", [](const SimulationSample& s) { return s.constraint_power; });
  column("kinetic", [](const SimulationSample& s) { return s.kinetic; });
  column("potential", [](const SimulationSample& s) { return s.potential; });
  column("energy", [](const SimulationSample& s) { return s.kinetic + s.potential; });
  const std::filesystem::path csv = dir / "simulation.csv";
  write_csv(csv, cols);

  auto chart = [&](const std::string& file, const std::string& title, const std::string& y_label,
                   const std::vector<std::string>& ys) {
    PlotSpec spec{csv, dir / file, title, "t (s)", y_label, {}};
    for (const std::string& y : ys) spec.series.push_back({"t", y, y});
    plot_png(spec);
  };
  std::vector<std::string> qs, lambdas;
  for (const std::string& n : names) qs.push_back("q_" + n);
  for (const ConstraintRow& r : set.rows) lambdas.push_back("lambda_" + r.label);
  chart("q.png", model.name + ": joint positions", "q (rad or m)", qs);
  chart("energy.png", model.name + ": energy", "J", {"kinetic", "potential", "energy"});
  if (!lambdas.empty()) {
    chart("lambda.png", model.name + ": constraint forces", "lambda (N or N m)", lambdas);
    chart("residuals.png", model.name + ": constraint residuals", "|Phi| (m, rad), |B qd + Phi_t| (per s)",
          {"phi_norm", "velocity_residual"});
  }
}

int run_simulate(const SimulateOptions& o) {
  check_out_dir(o.out);
  // every input is checked before anything is written
  check_finite(o.t_end, "--t", true);
  check_finite(o.dt, "--dt", true);
  check_finite(o.alpha, "--alpha", false);
  check_finite(o.beta, "--beta", false);
  if (o.alpha < 0.0 || o.beta < 0.0) throw UsageError("--alpha, --beta: Baumgarte parameters must not be negative");
  check_finite(o.rtol, "--rtol", true);
  check_finite(o.atol, "--atol", true);
  if (o.t_end / o.dt > kMaxSamples) throw UsageError(fmt::format("--t / --dt: more than {} samples", kMaxSamples));
  if (o.method != "complement" && o.method != "augmented")
    throw UsageError(fmt::format("--method '{}': expected 'complement' or 'augmented'", o.method));
  const Model model = load_model(o.model);
  // the numeric dynamics are the full tree's: a mimic joint is a coordinate held to the
  // joint it follows by a coupling row, its initial state set from that joint's
  const MimicReduction reduction = mimic_reduction(model);
  ConstraintFile file;
  if (!o.constraints.empty()) file = load_constraints(o.constraints, model);
  const std::string initial = fmt::format("{}: initial", o.constraints);
  Eigen::VectorXd q0 = from_file(file.q0, model, reduction, initial + " q");
  Eigen::VectorXd qd0 = from_file(file.qd0, model, reduction, initial + " qd");
  apply(o.q0, "--q0", model, reduction, q0);
  apply(o.qd0, "--qd0", model, reduction, qd0);
  follow_mimics(reduction, q0, true);
  follow_mimics(reduction, qd0, false);
  SimulationOptions sim;
  sim.t_end = o.t_end;
  sim.output_step = o.dt;
  sim.method = o.method == "augmented" ? ConstrainedMethod::kAugmented : ConstrainedMethod::kOrthogonalComplement;
  sim.baumgarte = {o.alpha, o.beta};
  sim.rel_tol = o.rtol;
  sim.abs_tol = o.atol;
  sim.project = !o.no_project;
  std::shared_ptr<TorqueTable> torques;
  if (!o.torques.empty()) {
    torques = std::make_shared<TorqueTable>(TorqueTable::read(o.torques, model));
    if (torques->t_first() > sim.t0 || torques->t_last() < sim.t_end)
      throw UsageError(fmt::format("--torques: the table covers t = {} to {} s, the run needs {} to {} s",
                                   torques->t_first(), torques->t_last(), sim.t0, sim.t_end));
    sim.torque = [torques](double t) { return torques->at(t); };
  }
  const ConstraintSet set = with_mimic_rows(file.constraints, model);
  try {
    // a consistent, solvable initial state is part of the input
    const ConstrainedDynamics dynamics(model, set, sim);
    const Eigen::VectorXd q = dynamics.project_positions(q0, sim.t0);
    dynamics.sample(q, dynamics.project_velocities(q, qd0, sim.t0), sim.t0);
  } catch (const SimulationError& e) {
    throw UsageError(fmt::format("initial state: {}", e.what()));
  }

  const auto start = std::chrono::steady_clock::now();
  double next_report = 0.0;
  sim.progress = [&](double t) {
    if (t + 1e-12 < next_report && t < sim.t_end) return;
    std::cerr << fmt::format("mbgen simulate: t = {:.3f} / {:.3f} s\n", t, sim.t_end);
    next_report = t + sim.t_end / 10.0;
  };
  const SimulationResult run = simulate(model, set, q0, qd0, sim);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::filesystem::create_directories(o.out);
  write_outputs(o.out, model, set, run);

  double phi_max = 0.0, vel_max = 0.0;
  for (const SimulationSample& s : run.samples) {
    phi_max = std::max(phi_max, s.phi_norm);
    vel_max = std::max(vel_max, s.velocity_residual);
  }
  const double e0 = run.samples.front().kinetic + run.samples.front().potential;
  const double e1 = run.samples.back().kinetic + run.samples.back().potential;
  const std::string mimics =
      model.mimics.empty() ? "" : fmt::format(" ({} of them the couplings of mimic joints)", model.mimics.size());
  std::cout << fmt::format("model {}: {} coordinates, {} constraint rows{}, {} samples\n", model.name, model.dof(),
                           set.size(), mimics, run.samples.size());
  std::cout << fmt::format("initial state correction {:.3e}\n", run.initial_correction);
  std::cout << fmt::format("max |Phi| {:.3e}, max |B qd + Phi_t| {:.3e}\n", phi_max, vel_max);
  std::cout << fmt::format("energy T+U: {:.10g} J -> {:.10g} J\n", e0, e1);
  std::cerr << fmt::format("mbgen simulate: {} right-hand sides in {:.3f} s; wrote {}/simulation.csv\n",
                           run.rhs_evaluations, seconds, o.out);
  return kExitOk;
}

}  // namespace

void add_simulate_command(CLI::App& app, int& result) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Forward dynamics, free or constrained: CSV and PNG of q, qd, qdd, "
                                                 "lambda, residuals, energy");
  cmd->add_option("MODEL", o->model, "model file (.yaml, .yml or .urdf)")->required();
  cmd->add_option("--constraints", o->constraints, "constraints file (models/constraints.md)");
  cmd->add_option("--torques", o->torques, "CSV with columns t,tau_<coordinate>,... (linear interpolation)");
  cmd->add_option("--t", o->t_end, "end time in s (the run starts at 0)")->required();
  cmd->add_option("--dt", o->dt, "output step in s")->capture_default_str();
  cmd->add_option("--q0", o->q0, "initial position NAME=VALUE in rad or m (overrides the constraints file)");
  cmd->add_option("--qd0", o->qd0, "initial velocity NAME=VALUE in rad/s or m/s");
  cmd->add_option("--method", o->method, "complement (orthogonal complement) or augmented")->capture_default_str();
  cmd->add_option("--alpha", o->alpha, "Baumgarte damping, 1/s")->capture_default_str();
  cmd->add_option("--beta", o->beta, "Baumgarte stiffness, 1/s")->capture_default_str();
  cmd->add_option("--rtol", o->rtol, "integrator relative tolerance per step")->capture_default_str();
  cmd->add_option("--atol", o->atol, "integrator absolute tolerance per step")->capture_default_str();
  cmd->add_flag("--no-project", o->no_project, "no position/velocity projection after each output step");
  cmd->add_option("--out", o->out, "output folder")->required();
  cmd->callback([o, &result]() { result = report_errors([&] { return run_simulate(*o); }); });
}

}  // namespace mbgen::cli
