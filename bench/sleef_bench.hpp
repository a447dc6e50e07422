// chinup14, tree44 and humanoid44 generated with MBGEN_USE_SLEEF (SLEEF's vectorised sin/cos)
// and compiled with -mavx2 from sleef_bench.cpp, once per model; and, as the controls that
// separate SLEEF's sin/cos from what -mavx2 and a small translation unit do to the rest of the
// code, tree44 and humanoid44 generated without it under their own names and compiled from the
// same file with -mavx2 and with the default flags.
// Plain arrays at this boundary: with AVX, Eigen's fixed-size types are aligned differently,
// so no Eigen object crosses it.
#pragma once

#include <cstddef>

namespace mbgen::bench::sleef {

/// One model's build in sleef_bench.cpp.
struct Functions {
  const char* id;       ///< the model as in "ID/<id>/<variant>"
  const char* variant;  ///< "mbgen_sleef" (MBGEN_USE_SLEEF), "mbgen_avx2" (-mavx2 alone), "mbgen_tu" (neither)
  int dof;
  /// "ID", "M" (column-major) or "FD" at one state: ID(q, qd, x = qdd), M(q), FD(q, qd, x = tau).
  void (*evaluate)(const char* quantity, const double* q, const double* qd, const double* x, double* out);
  /// Registers "ID/<id>/<variant>", "M/..." and "FD/..." cycling through `states` states
  /// (q, qd, qdd, tau: dof values per state, one state after another).
  void (*register_benchmarks)(std::size_t states, const double* q, const double* qd, const double* qdd,
                              const double* tau);
};

Functions chinup14_sleef();
Functions tree44_sleef();
Functions humanoid44_sleef();
Functions tree44_avx2();
Functions humanoid44_avx2();
Functions tree44_tu();
Functions humanoid44_tu();

}  // namespace mbgen::bench::sleef
