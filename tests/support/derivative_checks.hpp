// Independent references for the emitted derivatives and regressor: a uniform view
// of one generated header (numeric or --params symbolic), Ridders-extrapolated central
// differences of a vector function, forward-mode AutoDiff Jacobians, the inertial
// parameters computed from a Model, and the relative error measures the tests use.
// Shared by generated_derivatives_test and generated_regressor_test.
#pragma once

#include <mbgen/model.hpp>

#include <unsupported/Eigen/AutoDiff>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace mbgen::test {

// One generated header seen through static functions, so the checks are written once:
// NAME::id/fd take Eigen vectors of any scalar (double or AutoDiffScalar), the rest
// double. FILE is the model file the header was generated from, relative to the source
// folder. The variadic tail is the trailing Parameters argument of a symbolic header
// (", params") or empty (numeric header).
#define MBGEN_TEST_HEADER(NAME, NS, FILE, ...)                                                        \
  struct NAME {                                                                                       \
    static constexpr const char* kName = #NAME;                                                      \
    [[maybe_unused]] static constexpr const char* kModelFile = FILE;                                                   \
    static constexpr int kDof = NS::kDof;                                                             \
    [[maybe_unused]] static constexpr int kParameters = NS::kInertialParameters;                                       \
    using Vec = Eigen::Matrix<double, kDof, 1>;                                                       \
    template <class V>                                                                                \
    static auto id(const V& q, const V& qd, const V& qdd) {                                           \
      return NS::inverse_dynamics(q, qd, qdd __VA_ARGS__);                                            \
    }                                                                                                 \
    template <class V>                                                                                \
    static auto fd(const V& q, const V& qd, const V& tau) {                                           \
      return NS::forward_dynamics(q, qd, tau __VA_ARGS__);                                            \
    }                                                                                                 \
    static auto mass(const Vec& q) { return NS::mass_matrix(q __VA_ARGS__); }                          \
    static auto id_derivatives(const Vec& q, const Vec& qd, const Vec& qdd) {                         \
      return NS::inverse_dynamics_derivatives(q, qd, qdd __VA_ARGS__);                                \
    }                                                                                                 \
    static auto fd_derivatives(const Vec& q, const Vec& qd, const Vec& tau) {                         \
      return NS::forward_dynamics_derivatives(q, qd, tau __VA_ARGS__);                                \
    }                                                                                                 \
    static auto regressor(const Vec& q, const Vec& qd, const Vec& qdd) {                              \
      return NS::regressor(q, qd, qdd __VA_ARGS__);                                                   \
    }                                                                                                 \
    static auto inertial_parameters() {                                                               \
      return [](int, const auto&... p) { return NS::inertial_parameters(p...); }(0 __VA_ARGS__);     \
    }                                                                                                 \
    [[maybe_unused]] static constexpr const auto& kMovingBodies = NS::kMovingBodies;                                   \
    [[maybe_unused]] static constexpr const auto& kBodyNames = NS::kBodyNames;                                         \
  }

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;
template <int R, int C>
using Mat = Eigen::Matrix<double, R, C>;

/// |a_ij - b_ij| / max(|b_ij|, max_kl |b_kl|) at its largest: the error of every entry
/// relative to the scale of the reference matrix b (its largest entry), so small entries
/// are not held to more digits than the matrix carries. 0 for two zero matrices.
template <class A, class B>
double relative_to_scale(const A& a, const B& b) {
  const double scale = b.cwiseAbs().maxCoeff();
  double worst = 0.0;
  for (Eigen::Index i = 0; i < b.rows(); ++i)
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      const double d = std::abs(a(i, j) - b(i, j));
      if (d == 0.0) continue;
      const double e = d / std::max(std::abs(b(i, j)), scale);
      worst = std::max(worst, std::isfinite(e) ? e : std::numeric_limits<double>::infinity());
    }
  return worst;
}

/// \brief Central differences of f at x along coordinate k, extrapolated by Ridders' method
/// (Numerical Recipes 3rd ed. section 5.7, dfridr) and chosen per output entry: the step h
/// shrinks from h0 by 1.4 per round, each round's difference (f(x + h e_k) - f(x - h e_k)) / 2h
/// is extrapolated towards h -> 0 in a Neville tableau, and every entry keeps the value with the
/// smallest error estimate (the change between neighbouring tableau entries), freezing once
/// round-off makes its tableau grow again.
/// \param f: Vec<N> -> Vec<M>, \param x: the point, N, \param k: the coordinate
/// \param h0: the first (largest) step
/// \return the derivative column, M
template <int M, int N, class F>
Vec<M> ridders_column(F f, const Vec<N>& x, int k, double h0) {
  constexpr int kRounds = 10;
  constexpr double kShrink = 1.4, kShrink2 = kShrink * kShrink, kSafe = 2.0;
  std::array<std::array<Vec<M>, kRounds>, kRounds> a;  // a[j][i]: order j, round i
  const auto central = [&](double h) {
    Vec<N> xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    return Vec<M>((f(xp) - f(xm)) / (2.0 * h));
  };
  Vec<M> best, err;
  err.setConstant(std::numeric_limits<double>::infinity());
  Eigen::Array<bool, M, 1> frozen = Eigen::Array<bool, M, 1>::Constant(false);
  double h = h0;
  a[0][0] = central(h);
  best = a[0][0];
  for (int i = 1; i < kRounds && !frozen.all(); ++i) {
    h /= kShrink;
    a[0][i] = central(h);
    double fac = kShrink2;
    for (int j = 1; j <= i; ++j) {
      a[j][i] = (a[j - 1][i] * fac - a[j - 1][i - 1]) / (fac - 1.0);
      fac *= kShrink2;
      for (int r = 0; r < M; ++r) {
        if (frozen[r]) continue;
        const double e = std::max(std::abs(a[j][i][r] - a[j - 1][i][r]), std::abs(a[j][i][r] - a[j - 1][i - 1][r]));
        if (e <= err[r]) {
          err[r] = e;
          best[r] = a[j][i][r];
        }
      }
    }
    for (int r = 0; r < M; ++r)
      if (!frozen[r] && std::abs(a[i][i][r] - a[i - 1][i - 1][r]) >= kSafe * err[r]) frozen[r] = true;
  }
  return best;
}

/// The Jacobian of f at x by ridders_column, one column per coordinate; the first step of
/// column k is h * (1 + |x_k|).
template <int M, int N, class F>
Mat<M, N> ridders_jacobian(F f, const Vec<N>& x, double h) {
  Mat<M, N> j;
  for (int k = 0; k < N; ++k) j.col(k) = ridders_column<M, N>(f, x, k, h * (1.0 + std::abs(x[k])));
  return j;
}

/// A forward-mode AutoDiff scalar carrying K partial derivatives.
template <int K>
using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, K, 1>>;

/// x as AutoDiff scalars, entry i seeded with unit derivative direction offset + i of K.
template <int K, int N>
Eigen::Matrix<Ad<K>, N, 1> seeded(const Vec<N>& x, int offset) {
  Eigen::Matrix<Ad<K>, N, 1> r;
  for (int i = 0; i < N; ++i) r[i] = Ad<K>(x[i], K, offset + i);
  return r;
}

/// Columns first .. first + C - 1 of the derivatives of an AutoDiff vector y, as y.size() x C.
template <int C, class V>
Mat<V::RowsAtCompileTime, C> derivative_block(const V& y, int first) {
  Mat<V::RowsAtCompileTime, C> j;
  for (int i = 0; i < y.size(); ++i) j.row(i) = y[i].derivatives().template segment<C>(first).transpose();
  return j;
}

/// The values of an AutoDiff vector.
template <class V>
Vec<V::RowsAtCompileTime> values(const V& y) {
  Vec<V::RowsAtCompileTime> v;
  for (int i = 0; i < y.size(); ++i) v[i] = y[i].value();
  return v;
}

/// \brief The ten inertial parameters of one body as regressor() orders them, computed here
/// from mass, CoM and the inertia about the CoM: m, m c_x, m c_y, m c_z, then I_xx, I_xy, I_xz,
/// I_yy, I_yz, I_zz of I_O = I_C + m (c^T c E - c c^T) (parallel-axis theorem, body axes).
inline Vec<10> body_inertial_parameters(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& i_c) {
  const Eigen::Matrix3d i_o = i_c + m * (c.dot(c) * Eigen::Matrix3d::Identity() - c * c.transpose());
  Vec<10> pi;
  pi << m, m * c.x(), m * c.y(), m * c.z(), i_o(0, 0), i_o(0, 1), i_o(0, 2), i_o(1, 1), i_o(1, 2), i_o(2, 2);
  return pi;
}

/// The inertia matrix of a symbolic header's inertia entry {Ixx, Iyy, Izz, Ixy, Ixz, Iyz}.
inline Eigen::Matrix3d inertia_matrix(const std::array<double, 6>& i) {
  Eigen::Matrix3d r;
  r << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
  return r;
}

/// pi of a model's moving bodies (indices into model.bodies), ten per body.
template <int P, std::size_t B>
Vec<P> inertial_parameters_of(const Model& model, const std::array<int, B>& moving) {
  Vec<P> pi;
  for (std::size_t k = 0; k < B; ++k) {
    const Body& b = model.bodies[static_cast<std::size_t>(moving[k])];
    pi.template segment<10>(10 * static_cast<int>(k)) = body_inertial_parameters(b.mass, b.com, b.inertia);
  }
  return pi;
}

/// pi of a symbolic header's Parameters, by the same formula.
template <int P, std::size_t B, class Params>
Vec<P> inertial_parameters_of(const Params& p, const std::array<int, B>& moving) {
  Vec<P> pi;
  for (std::size_t k = 0; k < B; ++k) {
    const auto b = static_cast<std::size_t>(moving[k]);
    pi.template segment<10>(10 * static_cast<int>(k)) =
        body_inertial_parameters(p.mass[b], Eigen::Vector3d(p.com[b][0], p.com[b][1], p.com[b][2]),
                                 inertia_matrix(p.inertia[b]));
  }
  return pi;
}

/// A state of N coordinates: q, qd, qdd uniform in [-range, range].
template <int N>
struct VecState {
  Vec<N> q, qd, qdd;
};

template <int N>
VecState<N> random_vec_state(std::mt19937& rng, double range) {
  std::uniform_real_distribution<double> u(-range, range);
  VecState<N> s;
  for (int k = 0; k < N; ++k) {
    s.q[k] = u(rng);
    s.qd[k] = u(rng);
    s.qdd[k] = u(rng);
  }
  return s;
}

}  // namespace mbgen::test
