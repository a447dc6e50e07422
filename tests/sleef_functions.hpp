// chinup14 generated with MBGEN_USE_SLEEF and compiled with -mavx2 (sleef_functions.cpp),
// behind plain-array functions: Eigen's fixed-size types are aligned differently with
// AVX, so no Eigen object crosses between that file and the others.
#pragma once

#include <cstddef>

namespace mbgen::test::sleef {

inline constexpr int kDof = 14;

void mass_matrix(const double* q, double* m);  ///< m: 14 x 14, column-major
void inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau);
void forward_dynamics(const double* q, const double* qd, const double* tau, double* qdd);
void kane_b(const double* q, const double* qd, double* b);  ///< b: 14 x 14, column-major
std::size_t bodies();                                        ///< chinup14_sleef::kBodies
void com_positions(const double* q, double* x);            ///< x: 3 per body

/// chinup14_sleef::detail::sincos<double, n> for n = 1 ... 9 (false for other n).
bool sincos(std::size_t n, const double* angle, double* s, double* c);

}  // namespace mbgen::test::sleef
