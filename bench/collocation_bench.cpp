// Wall time and Ipopt iterations of the chin-up by direct collocation (the problem
// of `mbgen chinup --method collocation`, subject C, default preset) with three
// sources of the dynamics' derivatives in the same run: the emitted
// inverse_dynamics_derivatives, automatic differentiation through the emitted
// inverse_dynamics, and central finite differences of the emitted functions.
//   collocation_bench [N ...]      (default: 50 100)
#include "chinup_collocation.hpp"
#include "model_io.hpp"

#include <mbgen/parameters.hpp>

#include "chinup14_sym.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

namespace dyn = mbgen::models::chinup14_sym;

// inverse_dynamics and mass_matrix of the emitted header with one subject's parameters
struct Emitted {
  dyn::Parameters<double> p;
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
    return dyn::inverse_dynamics(q, qd, qdd, p);
  }
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const { return dyn::mass_matrix(q, p); }
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dq, Eigen::MatrixXd& dqd) const {
    const auto d = dyn::inverse_dynamics_derivatives(q, qd, qdd, p);
    dq = d.dtau_dq;
    dqd = d.dtau_dqd;
  }
};

struct AutoDiff : Emitted {
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dq, Eigen::MatrixXd& dqd) const {
    mbgen::autodiff_inverse_dynamics_derivatives<dyn::kDof>(
        [this](const auto& a, const auto& b, const auto& c) { return dyn::inverse_dynamics(a, b, c, p); }, q, qd, qdd,
        dq, dqd);
  }
};

// every partial, M included, by central differences of the emitted inverse_dynamics
struct FiniteDifference : Emitted {
  static constexpr double kStep = 1e-6;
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
  void inverse_dynamics_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    Eigen::MatrixXd& dq, Eigen::MatrixXd& dqd) const {
    dq = column_differences(q, qd, qdd, 0);
    dqd = column_differences(q, qd, qdd, 1);
  }
};

template <class Dynamics>
void time_solve(const char* name, const Dynamics& dynamics, const mbgen::CollocationOptions& o,
                const mbgen::CollocationGuess& guess) {
  const auto start = std::chrono::steady_clock::now();
  try {
    const mbgen::CollocationResult r = mbgen::plan_collocation(dynamics, o, &guess);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print("  {:<18} {:8.2f} s wall {:>6} iterations  objective {:.6e}  max |g| {:.1e}  {}\n", name, s,
               r.iterations, r.objective, r.constraint_violation, r.status);
  } catch (const mbgen::CollocationError& e) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print("  {:<18} {:8.2f} s wall {:>6} iterations  {}\n", name, s, e.iterations(), e.status());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = std::string(MBGEN_SOURCE_DIR) + "/models/chinup14.yaml";
  const mbgen::Model model = mbgen::load_model(path);
  const mbgen::chinup::Boundary boundary = mbgen::chinup::read_boundary(path, model);
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {50, 100};
  Emitted emitted{mbgen::parameters_from_model<dyn::Parameters>(model)};
  const AutoDiff autodiff{emitted};
  const FiniteDifference differences{emitted};
  for (const char* cost : {"torque, hand passive", "torque"}) {
    for (const int n : sizes) {
      mbgen::chinup::CollocationSettings s;
      s.intervals = n;
      if (std::string(cost) != "torque") s.passive = {2};  // hand
      const mbgen::CollocationOptions o = mbgen::chinup::collocation_options(model, boundary, s);
      const mbgen::CollocationGuess guess = mbgen::sample_guess(mbgen::chinup::plan(boundary), o);
      fmt::print("chinup14, cost {}, N = {}, from the LQ plan:\n", cost, n);
      time_solve("emitted", emitted, o, guess);
      time_solve("autodiff", autodiff, o, guess);
      time_solve("finite differences", differences, o, guess);
    }
  }
}
