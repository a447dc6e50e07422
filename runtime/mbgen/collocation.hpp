// mbgen runtime: trajectory optimisation by direct collocation on Ipopt:
// plan_collocation, the Ipopt adapter of the transcription and its errors. The method,
// its derivatives and Hessians are described in collocation_transcription.hpp, the
// options in collocation_options.hpp; autodiff_dynamics.hpp gives an adapter's
// derivatives by automatic differentiation. It needs Ipopt (Debian coinor-libipopt-dev;
// in this tree the CMake target mbgen::collocation).
#pragma once

#include <mbgen/autodiff_dynamics.hpp>
#include <mbgen/collocation_options.hpp>
#include <mbgen/collocation_transcription.hpp>
#include <mbgen/lq_planner.hpp>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mbgen {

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
  // (at least 1), the split form's p+, p- and power rows by its largest |tau qd| (at
  // least 1), the cost by its value at the start: all O(1) for the quasi-Newton Hessian
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n, Ipopt::Number* x_scaling,
                              bool& use_g_scaling, Ipopt::Index m, Ipopt::Number* g_scaling) override {
    const int dof = p_.dof();
    Eigen::VectorXd tau_scale = Eigen::VectorXd::Ones(dof), power_scale = Eigen::VectorXd::Ones(dof);
    for (int k = 0; k <= p_.intervals(); ++k)
      for (int i = 0; i < dof; ++i) {
        const double tau = start_[p_.index(k, 3, i)], qd = start_[p_.index(k, 1, i)];
        tau_scale[i] = std::max(tau_scale[i], std::abs(tau));
        power_scale[i] = std::max(power_scale[i], std::abs(tau * qd));
      }
    obj_scaling = 1.0 / std::max(1.0, std::abs(p_.objective(start_.data())));
    use_x_scaling = use_g_scaling = true;
    std::fill(x_scaling, x_scaling + n, 1.0);
    std::fill(g_scaling, g_scaling + m, 1.0);
    for (int k = 0; k <= p_.intervals(); ++k)
      for (int i = 0; i < dof; ++i) {
        x_scaling[p_.index(k, 3, i)] = 1.0 / tau_scale[i];
        g_scaling[p_.dynamics_row(k) + i] = 1.0 / tau_scale[i];
        if (!p_.split()) continue;
        x_scaling[p_.index(k, 4, i)] = x_scaling[p_.index(k, 5, i)] = 1.0 / power_scale[i];
        g_scaling[p_.dynamics_row(k) + dof + i] = 1.0 / power_scale[i];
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

/// \brief Plans a motion by trapezoidal direct collocation (collocation_transcription.hpp).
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
  // MUMPS's workspace: 100 % above its estimate (ICNTL(14)) instead of Ipopt's 1000 %. MUMPS
  // allocates its real array afresh in every factorisation; at 1000 % that array is 44 MB for
  // the passive-grip chin-up at N = 50, above glibc's largest mmap threshold (32 MiB), so each
  // factorisation mapped fresh pages and faulted them in: 23.5 ms per factorisation against
  // 11.7 ms at 100 % (the same factorisations, iterations and optimum; bench/RESULTS.notes.md); it
  // stays below the threshold up to N = 200 at least (measured), larger problems pass it again,
  // where glibc's MALLOC_MMAP_THRESHOLD_ and MALLOC_TRIM_THRESHOLD_ in the environment help.
  // When the estimate is short (delayed pivots), MUMPS stops with -9 and Ipopt doubles the
  // percentage and factorises again, so a small value costs a factorisation, never the solve.
  opt.SetIntegerValue("mumps_mem_percent", 100);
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
  const Eigen::VectorXd x = problem.with_exact_power_split(nlp->solution());
  const CollocationGuess nodes = problem.unpack(x);
  r.q = nodes.q;
  r.qd = nodes.qd;
  r.qdd = nodes.qdd;
  r.tau = nodes.tau;
  if (problem.split()) {
    r.power_positive = problem.node_values(x, 4);
    r.power_negative = problem.node_values(x, 5);
  }
  r.t.resize(options.intervals + 1);
  for (int k = 0; k <= options.intervals; ++k) r.t[k] = problem.node_time(k);
  r.objective = problem.objective(x.data());
  Eigen::VectorXd g(problem.constraint_count());
  problem.constraints(x.data(), g.data());
  r.constraint_violation = g.cwiseAbs().maxCoeff();
  r.iterations = iterations;
  r.status = name;
  r.hessian = problem.exact_hessian() ? CollocationHessian::kExact : CollocationHessian::kLimitedMemory;
  return r;
}

}  // namespace mbgen
