// Test helper: composite Gauss-Legendre quadrature, nodes from the Golub-Welsch
// eigenvalue problem (no tabulated constants).
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <functional>

namespace mbgen::test {

/// Nodes (on [-1, 1]) and weights of the p-point Gauss-Legendre rule.
struct GaussLegendre {
  Eigen::VectorXd nodes, weights;
  explicit GaussLegendre(int p) {
    // symmetric Jacobi matrix of the Legendre recurrence, beta_k = k / sqrt(4 k^2 - 1)
    Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(p, p);
    for (int k = 1; k < p; ++k) jacobi(k, k - 1) = jacobi(k - 1, k) = k / std::sqrt(4.0 * k * k - 1.0);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jacobi);
    nodes = eig.eigenvalues();
    weights = 2.0 * eig.eigenvectors().row(0).transpose().array().square();
  }
};

/// \f$ \int_a^b f(t) dt \f$ by the p-point rule on `panels` equal panels
/// (exact for polynomials of degree 2p - 1 on each panel).
inline double integrate(const std::function<double(double)>& f, double a, double b, int panels = 64, int p = 8) {
  const GaussLegendre rule(p);
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int i = 0; i < panels; ++i) {
    const double mid = a + (i + 0.5) * h;
    for (int k = 0; k < p; ++k) sum += 0.5 * h * rule.weights[k] * f(mid + 0.5 * h * rule.nodes[k]);
  }
  return sum;
}

}  // namespace mbgen::test
