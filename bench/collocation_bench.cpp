// Wall time and Ipopt iterations of the chin-up by direct collocation (the problem
// of `mbgen chinup --method collocation`, subject C, default preset) with three
// sources of the dynamics' derivatives in the same run: the emitted
// inverse_dynamics_derivatives, automatic differentiation through the emitted
// inverse_dynamics, and central finite differences of the emitted functions; each
// with the exact Hessian of the Lagrangian (the emitted and autodiff adapters: automatic
// differentiation of the emitted derivatives; finite differences: central differences
// of their own differenced gradient) and with Ipopt's limited-memory approximation.
//   collocation_bench [--hessian exact|limited-memory] [N ...]   (default: both; 50 100)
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
  const std::string label = fmt::format("{} / {}", name, mbgen::collocation_hessian_name(o.hessian));
  try {
    const mbgen::CollocationResult r = mbgen::plan_collocation(dynamics, o, &guess);
    const double s = seconds_since(start);
    fmt::print("  {:<38} {:8.2f} s wall {:>5} iterations  objective {:.6e}  max |g| {:.1e}  {}"
               "  (derivatives {:.2f} s, Hessian {:.2f} s)\n",
               label, s, r.iterations, r.objective, r.constraint_violation, r.status, times.jacobian, times.hessian);
  } catch (const mbgen::CollocationError& e) {
    fmt::print("  {:<38} {:8.2f} s wall {:>5} iterations  {}\n", label, seconds_since(start), e.iterations(),
               e.status());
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
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--hessian" && i + 1 < argc) {
      const std::string h = argv[++i];
      if (h != "exact" && h != "limited-memory") {
        fmt::print(stderr, "collocation_bench: --hessian {}: expected exact or limited-memory\n", h);
        return 2;
      }
      hessians = {h == "exact" ? mbgen::CollocationHessian::kExact : mbgen::CollocationHessian::kLimitedMemory};
    } else {
      sizes.push_back(std::atoi(a.c_str()));
    }
  }
  if (sizes.empty()) sizes = {50, 100};
  const Emitted emitted{mbgen::parameters_from_model<dyn::Parameters>(model)};
  const AutoDiff autodiff{emitted};
  const FiniteDifference differences{emitted};
  for (const char* cost : {"torque, hand passive", "torque"}) {
    for (const int n : sizes) {
      mbgen::chinup::CollocationSettings s;
      s.intervals = n;
      if (std::string(cost) != "torque") s.passive = {2};  // hand
      mbgen::CollocationOptions o = mbgen::chinup::collocation_options(model, boundary, s);
      const mbgen::CollocationGuess guess = mbgen::sample_guess(mbgen::chinup::plan(boundary), o);
      fmt::print("chinup14, cost {}, N = {}, from the LQ plan:\n", cost, n);
      for (const mbgen::CollocationHessian h : hessians) {
        o.hessian = h;
        time_solve("emitted", emitted, o, guess);
        time_solve("autodiff", autodiff, o, guess);
        time_solve("finite differences", differences, o, guess);
      }
    }
  }
}
