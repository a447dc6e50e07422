// Wall and CPU time and Ipopt iterations of the chin-up by direct collocation (the problem
// of `mbgen chinup --method collocation`, subject C, default preset) with three
// sources of the dynamics' derivatives in the same run: the emitted
// inverse_dynamics_derivatives, automatic differentiation through the emitted
// inverse_dynamics, and central finite differences of the emitted functions; each
// with the exact Hessian of the Lagrangian (the emitted and autodiff adapters: automatic
// differentiation of the emitted derivatives; finite differences: central differences
// of their own differenced gradient) and with Ipopt's limited-memory approximation.
//   collocation_bench [--hessian exact|limited-memory] [--derivatives emitted|autodiff|differences]
//                     [--problem grip|torque|energy|energy-split ...] [--ipopt NAME=VALUE ...] [N ...]
// (default: both Hessians, all three derivatives, problems grip (torque cost, hand passive)
// and torque; energy: the energy cost in the smooth form, eps = 1 W; energy-split: in the
// split form; N = 50 100; --ipopt sets an option of Ipopt, an integer, a
// number or a string by the look of VALUE, e.g. mu_strategy=adaptive)
#include "chinup_collocation.hpp"
#include "chinup_hessian.hpp"
#include "model_io.hpp"

#include <mbgen/parameters.hpp>

#include "chinup14_sym.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <string>
#include <vector>

namespace {

namespace dyn = mbgen::models::chinup14_sym;
using Clock = std::chrono::steady_clock;

// wall time spent in the adapters' derivative members (Jacobian and Hessian values)
struct EvaluationTimes {
  double jacobian = 0.0, hessian = 0.0;
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// inverse_dynamics and mass_matrix of the emitted header with one subject's parameters
struct Emitted {
  dyn::Parameters<double> p;
  EvaluationTimes* times = nullptr;
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
    return dyn::inverse_dynamics(q, qd, qdd, p);
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const { return dyn::mass_matrix(q, p); }
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dq, Eigen::MatrixXd& dqd) const {
    const auto start = Clock::now();
    const auto d = dyn::inverse_dynamics_derivatives(q, qd, qdd, p);
    dq = d.dtau_dq;
    dqd = d.dtau_dqd;
    times->jacobian += seconds_since(start);
  }
  Eigen::MatrixXd inverse_dynamics_hessian(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Eigen::VectorXd& qdd, const Eigen::VectorXd& lambda) const {
    const auto start = Clock::now();
    Eigen::MatrixXd h = mbgen::chinup::inverse_dynamics_hessian(p, q, qd, qdd, lambda);
    times->hessian += seconds_since(start);
    return h;
  }
};

struct AutoDiff : Emitted {
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dq, Eigen::MatrixXd& dqd) const {
    const auto start = Clock::now();
    mbgen::autodiff_inverse_dynamics_derivatives<dyn::kDof>(
        [this](const auto& a, const auto& b, const auto& c) { return dyn::inverse_dynamics(a, b, c, p); }, q, qd, qdd,
        dq, dqd);
    times->jacobian += seconds_since(start);
  }
};

// every partial, M included, by central differences of the emitted inverse_dynamics;
// the Hessian of lambda^T tau by central differences of its gradient
// (dtau/dq^T lambda, dtau/dqd^T lambda, M^T lambda), itself differenced
struct FiniteDifference : Emitted {
  static constexpr double kStep = 1e-6;
  // second derivatives from first differences: round-off eps |tau| / (kStep kHessianStep)
  // ~ 2e-6 |tau| against truncation kHessianStep^2 |d4 tau| ~ 1e-8 |d4 tau|
  static constexpr double kHessianStep = 1e-4;
  Eigen::MatrixXd column_differences(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                     int which) const {
    Eigen::MatrixXd d(dyn::kDof, dyn::kDof);
    for (int j = 0; j < dyn::kDof; ++j) {
      Eigen::VectorXd x[3] = {q, qd, qdd}, y[3] = {q, qd, qdd};
      const double h = kStep * (1.0 + std::abs(x[which][j]));
      x[which][j] += h;
      y[which][j] -= h;
      d.col(j) = (inverse_dynamics(x[0], x[1], x[2]) - inverse_dynamics(y[0], y[1], y[2])) / (2.0 * h);
    }
    return d;
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dyn::kDof);
    return column_differences(q, zero, zero, 2);
  }
  void differences(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, Eigen::MatrixXd& dq,
                   Eigen::MatrixXd& dqd) const {
    dq = column_differences(q, qd, qdd, 0);
    dqd = column_differences(q, qd, qdd, 1);
  }
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dq, Eigen::MatrixXd& dqd) const {
    const auto start = Clock::now();
    differences(q, qd, qdd, dq, dqd);
    times->jacobian += seconds_since(start);
  }
  Eigen::MatrixXd inverse_dynamics_hessian(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Eigen::VectorXd& qdd, const Eigen::VectorXd& lambda) const {
    const auto start = Clock::now();
    constexpr int n = dyn::kDof;
    const auto gradient = [&](const Eigen::VectorXd (&x)[3]) {
      Eigen::MatrixXd dq, dqd;
      differences(x[0], x[1], x[2], dq, dqd);
      Eigen::VectorXd g(3 * n);
      g << dq.transpose() * lambda, dqd.transpose() * lambda, mass_matrix(x[0]).transpose() * lambda;
      return g;
    };
    Eigen::MatrixXd h(3 * n, 3 * n);
    for (int b = 0; b < 3; ++b)
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd x[3] = {q, qd, qdd}, y[3] = {q, qd, qdd};
        const double step = kHessianStep * (1.0 + std::abs(x[b][j]));
        x[b][j] += step;
        y[b][j] -= step;
        h.col(b * n + j) = (gradient(x) - gradient(y)) / (2.0 * step);
      }
    times->hessian += seconds_since(start);
    return 0.5 * (h + h.transpose());
  }
};

template <class Dynamics>
void time_solve(const std::string& name, Dynamics dynamics, const mbgen::CollocationOptions& o,
                const mbgen::CollocationGuess& guess) {
  EvaluationTimes times;
  dynamics.times = &times;
  const auto start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  const auto cpu = [&] { return static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC; };
  const std::string label = fmt::format("{} / {}", name, mbgen::collocation_hessian_name(o.hessian));
  try {
    const mbgen::CollocationResult r = mbgen::plan_collocation(dynamics, o, &guess);
    const double s = seconds_since(start);
    fmt::print("  {:<38} {:7.2f} s wall {:7.2f} s CPU {:>5} iterations  objective {:.6e}  max |g| {:.1e}  {}"
               "  (derivatives {:.2f} s, Hessian {:.2f} s wall)\n",
               label, s, cpu(), r.iterations, r.objective, r.constraint_violation, r.status, times.jacobian,
               times.hessian);
  } catch (const mbgen::CollocationError& e) {
    fmt::print("  {:<38} {:7.2f} s wall {:7.2f} s CPU {:>5} iterations  {}\n", label, seconds_since(start), cpu(),
               e.iterations(), e.status());
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = std::string(MBGEN_SOURCE_DIR) + "/models/chinup14.yaml";
  const mbgen::Model model = mbgen::load_model(path);
  const mbgen::chinup::Boundary boundary = mbgen::chinup::read_boundary(path, model);
  std::vector<int> sizes;
  std::vector<mbgen::CollocationHessian> hessians = {mbgen::CollocationHessian::kExact,
                                                     mbgen::CollocationHessian::kLimitedMemory};
  std::string only;  // empty: all three derivatives
  std::vector<std::string> problems;
  std::map<std::string, std::string> ipopt;  // --ipopt options by type, as Ipopt wants them
  std::map<std::string, double> ipopt_numbers;
  std::map<std::string, int> ipopt_integers;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      fmt::print(
          "usage: collocation_bench [--hessian exact|limited-memory] [--derivatives emitted|autodiff|differences]\n"
          "                         [--problem grip|torque|energy|energy-split ...] [--ipopt NAME=VALUE ...] [N ...]\n"
          "The chin-up by direct collocation on N intervals (default 50 100), timed with each source of the\n"
          "dynamics' derivatives and each Hessian; see the comment at the top of bench/collocation_bench.cpp.\n");
      return 0;
    }
    if (a == "--ipopt" && i + 1 < argc) {
      const std::string item = argv[++i];
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos) {
        fmt::print(stderr, "collocation_bench: --ipopt {}: expected NAME=VALUE\n", item);
        return 2;
      }
      const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
      char* end = nullptr;
      const long integer = std::strtol(value.c_str(), &end, 10);
      if (!value.empty() && *end == '\0') {
        ipopt_integers[name] = static_cast<int>(integer);
        continue;
      }
      const double number = std::strtod(value.c_str(), &end);
      if (!value.empty() && *end == '\0')
        ipopt_numbers[name] = number;
      else
        ipopt[name] = value;
    } else if (a == "--problem" && i + 1 < argc) {
      const std::string p = argv[++i];
      if (p != "grip" && p != "torque" && p != "energy" && p != "energy-split") {
        fmt::print(stderr, "collocation_bench: --problem {}: expected grip, torque, energy or energy-split\n", p);
        return 2;
      }
      problems.push_back(p);
    } else if (a == "--derivatives" && i + 1 < argc) {
      only = argv[++i];
      if (only != "emitted" && only != "autodiff" && only != "differences") {
        fmt::print(stderr, "collocation_bench: --derivatives {}: expected emitted, autodiff or differences\n", only);
        return 2;
      }
    } else if (a == "--hessian" && i + 1 < argc) {
      const std::string h = argv[++i];
      if (h != "exact" && h != "limited-memory") {
        fmt::print(stderr, "collocation_bench: --hessian {}: expected exact or limited-memory\n", h);
        return 2;
      }
      hessians = {h == "exact" ? mbgen::CollocationHessian::kExact : mbgen::CollocationHessian::kLimitedMemory};
    } else {
      char* end = nullptr;
      const long n = std::strtol(a.c_str(), &end, 10);
      if (a.empty() || *end != '\0' || n < 1 || n > 10000) {
        fmt::print(stderr, "collocation_bench: '{}': expected an option (--help) or a number of intervals, 1 to 10000\n",
                   a);
        return 2;
      }
      sizes.push_back(static_cast<int>(n));
    }
  }
  if (sizes.empty()) sizes = {50, 100};
  const Emitted emitted{mbgen::parameters_from_model<dyn::Parameters>(model)};
  const AutoDiff autodiff{emitted};
  const FiniteDifference differences{emitted};
  if (problems.empty()) problems = {"grip", "torque"};
  for (const std::string& problem : problems) {
    const std::string cost = problem == "grip"           ? "torque, hand passive"
                             : problem == "energy"       ? "energy, smooth (1 W)"
                             : problem == "energy-split" ? "energy, split"
                                                         : problem;
    for (const int n : sizes) {
      mbgen::chinup::CollocationSettings s;
      s.intervals = n;
      if (problem == "grip") s.passive = {2};  // hand
      if (problem == "energy" || problem == "energy-split") s.cost = mbgen::CollocationCost::kEnergy;
      s.energy_form =
          problem == "energy-split" ? mbgen::CollocationEnergyForm::kSplit : mbgen::CollocationEnergyForm::kSmooth;
      mbgen::CollocationOptions o = mbgen::chinup::collocation_options(model, boundary, s);
      o.ipopt_strings = ipopt;
      o.ipopt_numbers = ipopt_numbers;
      o.ipopt_integers = ipopt_integers;
      const mbgen::CollocationGuess guess = mbgen::sample_guess(mbgen::chinup::plan(boundary), o);
      std::string set;
      for (const auto& option : ipopt) set += fmt::format(" {}={}", option.first, option.second);
      for (const auto& option : ipopt_numbers) set += fmt::format(" {}={}", option.first, option.second);
      for (const auto& option : ipopt_integers) set += fmt::format(" {}={}", option.first, option.second);
      fmt::print("chinup14, cost {}, N = {}, from the LQ plan{}{}:\n", cost, n, set.empty() ? "" : "; Ipopt", set);
      for (const mbgen::CollocationHessian h : hessians) {
        o.hessian = h;
        if (only.empty() || only == "emitted") time_solve("emitted", emitted, o, guess);
        if (only.empty() || only == "autodiff") time_solve("autodiff", autodiff, o, guess);
        if (only.empty() || only == "differences") time_solve("finite differences", differences, o, guess);
      }
    }
  }
}
