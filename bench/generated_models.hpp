// The generated dynamics under benchmark, one struct per header, so the
// benchmark code can be written once as templates. Shipped models come from
// generated/, planar chains from `mbgen generate` run at build time.
#pragma once

#include "arm3d.hpp"
#include "chain16.hpp"
#include "chain2.hpp"
#include "chain32.hpp"
#include "chain4.hpp"
#include "chain8.hpp"
#include "chinup14.hpp"
#include "chinup14_sym.hpp"
#include "leg3.hpp"
#include "tree44.hpp"
#include "humanoid44.hpp"
#include "humanoid44_snap.hpp"

#include <Eigen/Core>

namespace mbgen::bench {

// Wraps the dynamics functions of a numeric header in namespace mbgen::models::ID.
#define MBGEN_BENCH_NUMERIC_MODEL(ID)                                                                  \
  struct Generated_##ID {                                                                              \
    static constexpr int kDof = mbgen::models::ID::kDof;                                               \
    using Vec = Eigen::Matrix<double, kDof, 1>;                                                        \
    using Mat = Eigen::Matrix<double, kDof, kDof>;                                                     \
    static Vec inverse_dynamics(const Vec& q, const Vec& qd, const Vec& qdd) {                         \
      return mbgen::models::ID::inverse_dynamics(q, qd, qdd);                                  \
    }                                                                                                  \
    static Mat mass_matrix(const Vec& q) { return mbgen::models::ID::mass_matrix(q); }         \
    static Vec coriolis(const Vec& q, const Vec& qd) { return mbgen::models::ID::coriolis(q, qd); } \
    static Vec gravity(const Vec& q) { return mbgen::models::ID::gravity(q); }                 \
    static Vec bias(const Vec& q, const Vec& qd) { return mbgen::models::ID::bias(q, qd); }    \
    static Vec forward_dynamics(const Vec& q, const Vec& qd, const Vec& tau) {                         \
      return mbgen::models::ID::forward_dynamics(q, qd, tau);                                  \
    }                                                                                                  \
  }

MBGEN_BENCH_NUMERIC_MODEL(leg3);
MBGEN_BENCH_NUMERIC_MODEL(arm3d);
MBGEN_BENCH_NUMERIC_MODEL(chinup14);
MBGEN_BENCH_NUMERIC_MODEL(chain2);
MBGEN_BENCH_NUMERIC_MODEL(chain4);
MBGEN_BENCH_NUMERIC_MODEL(chain8);
MBGEN_BENCH_NUMERIC_MODEL(chain16);
MBGEN_BENCH_NUMERIC_MODEL(chain32);
MBGEN_BENCH_NUMERIC_MODEL(tree44);
MBGEN_BENCH_NUMERIC_MODEL(humanoid44);
MBGEN_BENCH_NUMERIC_MODEL(humanoid44_snap);

#undef MBGEN_BENCH_NUMERIC_MODEL

/// chinup14 with its parameters read at run time (params symbolic).
struct Generated_chinup14_sym {
  static constexpr int kDof = mbgen::models::chinup14_sym::kDof;
  using Vec = Eigen::Matrix<double, kDof, 1>;
  using Mat = Eigen::Matrix<double, kDof, kDof>;
  static inline mbgen::models::chinup14_sym::Parameters<> params{};  ///< set from the Model before timing
  static Vec inverse_dynamics(const Vec& q, const Vec& qd, const Vec& qdd) {
    return mbgen::models::chinup14_sym::inverse_dynamics(q, qd, qdd, params);
  }
  static Mat mass_matrix(const Vec& q) { return mbgen::models::chinup14_sym::mass_matrix(q, params); }
  static Vec coriolis(const Vec& q, const Vec& qd) {
    return mbgen::models::chinup14_sym::coriolis(q, qd, params);
  }
  static Vec gravity(const Vec& q) { return mbgen::models::chinup14_sym::gravity(q, params); }
  static Vec bias(const Vec& q, const Vec& qd) { return mbgen::models::chinup14_sym::bias(q, qd, params); }
  static Vec forward_dynamics(const Vec& q, const Vec& qd, const Vec& tau) {
    return mbgen::models::chinup14_sym::forward_dynamics(q, qd, tau, params);
  }
};

}  // namespace mbgen::bench
