// Compiled once per generated header (bench/CMakeLists.txt): MBGEN_BENCH_SLEEF_MODEL is the model
// (chinup14, tree44, humanoid44), MBGEN_BENCH_SLEEF_ID the name it was generated under
// (namespace mbgen::models::<id>, and the function sleef::<id>() below), MBGEN_BENCH_SLEEF_HEADER
// "<id>.hpp": <model>_sleef with MBGEN_USE_SLEEF and -mavx2, <model>_avx2 with -mavx2 alone,
// <model>_tu with neither (the default code, only in a translation unit of its own).
#include "sleef_bench.hpp"

#include MBGEN_BENCH_SLEEF_HEADER

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#if defined(MBGEN_USE_SLEEF) && !defined(__AVX2__)
#error "sleef_bench.cpp needs -mavx2 with MBGEN_USE_SLEEF (without it the macro changes nothing)"
#endif

#define MBGEN_BENCH_QUOTE(m) #m
#define MBGEN_BENCH_STRING(m) MBGEN_BENCH_QUOTE(m)

namespace mbgen::bench::sleef {
namespace {

namespace gen = mbgen::models::MBGEN_BENCH_SLEEF_ID;
constexpr const char* kId = MBGEN_BENCH_STRING(MBGEN_BENCH_SLEEF_MODEL);
#if defined(MBGEN_USE_SLEEF)
constexpr const char* kVariant = "mbgen_sleef";
#elif defined(__AVX2__)
constexpr const char* kVariant = "mbgen_avx2";
#else
constexpr const char* kVariant = "mbgen_tu";
#endif
constexpr int kDof = gen::kDof;
using Vec = Eigen::Matrix<double, kDof, 1>;
using Mat = Eigen::Matrix<double, kDof, kDof>;

Vec in(const double* v) { return Eigen::Map<const Vec>(v); }

struct States {
  std::vector<Vec> q, qd, qdd, tau;
};

template <class Fn>
void add(const std::string& quantity, std::shared_ptr<const States> s, Fn fn) {
  const std::string name = quantity + "/" + kId + "/" + kVariant;
  benchmark::RegisterBenchmark(name.c_str(), [s, fn](benchmark::State& st) {
    std::size_t i = 0;
    for (auto _ : st) {
      benchmark::DoNotOptimize(fn(*s, i));
      i = i + 1 == s->q.size() ? 0 : i + 1;
    }
  });
}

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
  add("ID", s, [](const States& x, std::size_t i) { return gen::inverse_dynamics(x.q[i], x.qd[i], x.qdd[i]); });
  add("M", s, [](const States& x, std::size_t i) { return gen::mass_matrix(x.q[i]); });
  add("FD", s, [](const States& x, std::size_t i) { return gen::forward_dynamics(x.q[i], x.qd[i], x.tau[i]); });
}

}  // namespace

Functions MBGEN_BENCH_SLEEF_ID() { return {kId, kVariant, kDof, evaluate, register_benchmarks}; }

}  // namespace mbgen::bench::sleef
