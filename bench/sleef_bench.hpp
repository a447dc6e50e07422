// chinup14 generated with MBGEN_USE_SLEEF (SLEEF's vectorised sin/cos) and compiled
// with -mavx2 in sleef_bench.cpp. Plain arrays at this boundary: with AVX, Eigen's
// fixed-size types are aligned differently, so no Eigen object crosses it.
#pragma once

#include <cstddef>

namespace mbgen::bench::sleef {

inline constexpr int kDof = 14;

/// "ID", "M" (column-major) or "FD" of chinup14_sleef at one state: ID(q, qd, x = qdd),
/// M(q), FD(q, qd, x = tau).
void evaluate(const char* quantity, const double* q, const double* qd, const double* x, double* out);

/// Registers "ID/chinup14/mbgen_sleef", "M/..." and "FD/..." cycling through `states`
/// states (q, qd, qdd, tau: kDof values per state, one state after another).
void register_benchmarks(std::size_t states, const double* q, const double* qd, const double* qdd,
                         const double* tau);

}  // namespace mbgen::bench::sleef
