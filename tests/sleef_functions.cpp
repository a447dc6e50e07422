// Compiled with -mavx2 and MBGEN_USE_SLEEF (tests/CMakeLists.txt): the SLEEF path of
// detail::sincos is the one instantiated here.
#include "sleef_functions.hpp"

#include "chinup14_sleef.hpp"

#include <Eigen/Core>

#include <utility>

#if !defined(__AVX2__) || !defined(MBGEN_USE_SLEEF)
#error "sleef_functions.cpp must be built with -mavx2 and MBGEN_USE_SLEEF"
#endif

namespace mbgen::test::sleef {
namespace {

namespace gen = mbgen::models::chinup14_sleef;
static_assert(gen::kDof == kDof);
using Vec = Eigen::Matrix<double, kDof, 1>;
using Mat = Eigen::Matrix<double, kDof, kDof>;

Vec in(const double* v) { return Eigen::Map<const Vec>(v); }

template <std::size_t N>
void sincos_n(const double* angle, double* s, double* c) {
  std::array<double, N> a;
  for (std::size_t k = 0; k < N; ++k) a[k] = angle[k];
  const auto r = gen::detail::sincos<double, N>(a);
  for (std::size_t k = 0; k < N; ++k) {
    s[k] = r.sin[k];
    c[k] = r.cos[k];
  }
}

template <std::size_t... N>
bool sincos_any(std::size_t n, const double* angle, double* s, double* c, std::index_sequence<N...>) {
  return ((n == N + 1 ? (sincos_n<N + 1>(angle, s, c), true) : false) || ...);
}

}  // namespace

void mass_matrix(const double* q, double* m) { Eigen::Map<Mat>{m} = gen::mass_matrix(in(q)); }

void inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau) {
  Eigen::Map<Vec>{tau} = gen::inverse_dynamics(in(q), in(qd), in(qdd));
}

void forward_dynamics(const double* q, const double* qd, const double* tau, double* qdd) {
  Eigen::Map<Vec>{qdd} = gen::forward_dynamics(in(q), in(qd), in(tau));
}

void kane_b(const double* q, const double* qd, double* b) { Eigen::Map<Mat>{b} = gen::kane_b(in(q), in(qd)); }

std::size_t bodies() { return gen::kBodies; }

void com_positions(const double* q, double* x) {
  const auto com = gen::com_positions(in(q));
  for (std::size_t k = 0; k < com.size(); ++k)
    for (int r = 0; r < 3; ++r) x[3 * k + static_cast<std::size_t>(r)] = com[k][r];
}

bool sincos(std::size_t n, const double* angle, double* s, double* c) {
  return sincos_any(n, angle, s, c, std::make_index_sequence<9>{});
}

}  // namespace mbgen::test::sleef
