// chinup14, tree44 and humanoid44 generated with MBGEN_USE_SLEEF (SLEEF's vectorised sin/cos)
// and compiled with -mavx2 from sleef_bench.cpp, once per model. Plain arrays at this boundary:
// with AVX, Eigen's fixed-size types are aligned differently, so no Eigen object crosses it.
#pragma once

#include <cstddef>

namespace mbgen::bench::sleef {

/// One model's SLEEF build.
struct Functions {
  const char* id;  ///< the model as in "ID/<id>/mbgen_sleef"
  int dof;
  /// "ID", "M" (column-major) or "FD" at one state: ID(q, qd, x = qdd), M(q), FD(q, qd, x = tau).
  void (*evaluate)(const char* quantity, const double* q, const double* qd, const double* x, double* out);
  /// Registers "ID/<id>/mbgen_sleef", "M/..." and "FD/..." cycling through `states` states
  /// (q, qd, qdd, tau: dof values per state, one state after another).
  void (*register_benchmarks)(std::size_t states, const double* q, const double* qd, const double* qdd,
                              const double* tau);
};

Functions chinup14();
Functions tree44();
Functions humanoid44();

}  // namespace mbgen::bench::sleef
