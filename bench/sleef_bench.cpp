// Compiled with -mavx2 and MBGEN_USE_SLEEF (bench/CMakeLists.txt).
#include "sleef_bench.hpp"

#include "chinup14_sleef.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <cstring>
#include <memory>
#include <vector>

#if !defined(__AVX2__) || !defined(MBGEN_USE_SLEEF)
#error "sleef_bench.cpp must be built with -mavx2 and MBGEN_USE_SLEEF"
#endif

namespace mbgen::bench::sleef {
namespace {

namespace gen = mbgen::models::chinup14_sleef;
static_assert(gen::kDof == kDof);
using Vec = Eigen::Matrix<double, kDof, 1>;
using Mat = Eigen::Matrix<double, kDof, kDof>;

Vec in(const double* v) { return Eigen::Map<const Vec>(v); }

struct States {
  std::vector<Vec> q, qd, qdd, tau;
};

template <class Fn>
void add(const char* name, std::shared_ptr<const States> s, Fn fn) {
  benchmark::RegisterBenchmark(name, [s, fn](benchmark::State& st) {
    std::size_t i = 0;
    for (auto _ : st) {
      benchmark::DoNotOptimize(fn(*s, i));
      i = i + 1 == s->q.size() ? 0 : i + 1;
    }
  });
}

}  // namespace

void evaluate(const char* quantity, const double* q, const double* qd, const double* x, double* out) {
  if (std::strcmp(quantity, "ID") == 0) Eigen::Map<Vec>{out} = gen::inverse_dynamics(in(q), in(qd), in(x));
  if (std::strcmp(quantity, "M") == 0) Eigen::Map<Mat>{out} = gen::mass_matrix(in(q));
  if (std::strcmp(quantity, "FD") == 0) Eigen::Map<Vec>{out} = gen::forward_dynamics(in(q), in(qd), in(x));
}

void register_benchmarks(std::size_t states, const double* q, const double* qd, const double* qdd,
                         const double* tau) {
  auto s = std::make_shared<States>();
  for (std::size_t i = 0; i < states; ++i) {
    s->q.push_back(in(q + i * kDof));
    s->qd.push_back(in(qd + i * kDof));
    s->qdd.push_back(in(qdd + i * kDof));
    s->tau.push_back(in(tau + i * kDof));
  }
  add("ID/chinup14/mbgen_sleef", s,
      [](const States& x, std::size_t i) { return gen::inverse_dynamics(x.q[i], x.qd[i], x.qdd[i]); });
  add("M/chinup14/mbgen_sleef", s, [](const States& x, std::size_t i) { return gen::mass_matrix(x.q[i]); });
  add("FD/chinup14/mbgen_sleef", s,
      [](const States& x, std::size_t i) { return gen::forward_dynamics(x.q[i], x.qd[i], x.tau[i]); });
}

}  // namespace mbgen::bench::sleef
