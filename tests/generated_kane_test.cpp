// The emitted Kane functions of the shipped models, compiled, against the
// emitted Newton-Euler/CRBA functions of the same header (a = M,
// (b + c) qd = V, f = -G) and against the in-process Kane derivation run
// through CompiledProgram.
#include "evaluator.hpp"
#include "kane.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "test_state.hpp"
#include "tolerances.hpp"

#include <mbgen/parameters.hpp>

#include "arm2.hpp"
#include "arm3d.hpp"
#include "chinup14.hpp"
#include "chinup14_sym.hpp"
#include "leg3.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <random>

namespace {

namespace fs = std::filesystem;
using mbgen::test::State;

const fs::path& kModels = mbgen::test::kModelsDir;

template <int N>
struct KaneFns {
  using Q = Eigen::Matrix<double, N, 1>;
  using M = Eigen::Matrix<double, N, N>;
  std::function<M(const Q&)> a;
  std::function<M(const Q&, const Q&)> b, c;
  std::function<Q(const Q&)> f;
  std::function<M(const Q&)> mass_matrix;
  std::function<Q(const Q&, const Q&)> coriolis;
  std::function<Q(const Q&)> gravity;
};

// each as a generic lambda: a function template has no address without its arguments
#define MBGEN_KANE(ns)                                                                                  \
  KaneFns<ns::kDof> {                                                                                   \
    [](const auto& q) { return ns::kane_a(q); },                                                        \
        [](const auto& q, const auto& qd) { return ns::kane_b(q, qd); },                                \
        [](const auto& q, const auto& qd) { return ns::kane_c(q, qd); },                                \
        [](const auto& q) { return ns::kane_f(q); },                                                    \
        [](const auto& q) { return ns::mass_matrix(q); },                                               \
        [](const auto& q, const auto& qd) { return ns::coriolis(q, qd); },                              \
        [](const auto& q) { return ns::gravity(q); }                                                    \
  }

template <int N>
Eigen::Matrix<double, N, 1> vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(v.data());
}

template <int N>
void expect_kane(const mbgen::Model& model, const KaneFns<N>& fn, unsigned seed, int states) {
  ASSERT_EQ(model.dof(), N);
  // the in-process derivation, compiled to a flat program: inputs q, qd
  const mbgen::SymModel sm(model, mbgen::ParamMode::kNumeric);
  mbgen::Program program;
  const mbgen::Kane kane = mbgen::derive_kane(sm, program);
  std::vector<GiNaC::ex> inputs, outputs;
  for (int i = 0; i < N; ++i) inputs.push_back(sm.q[static_cast<std::size_t>(i)]);
  for (int i = 0; i < N; ++i) inputs.push_back(sm.qd[static_cast<std::size_t>(i)]);
  for (const auto* part : {&kane.a, &kane.b, &kane.c, &kane.f}) outputs.insert(outputs.end(), part->begin(), part->end());
  mbgen::CompiledProgram compiled(program, inputs, outputs);

  std::mt19937 rng(seed);
  for (int trial = 0; trial < states; ++trial) {
    const State s = mbgen::test::random_state(rng, N, 2.0);
    const auto q = vec<N>(s.q), qd = vec<N>(s.qd);
    const Eigen::Matrix<double, N, N> a = fn.a(q), b = fn.b(q, qd), c = fn.c(q, qd), m = fn.mass_matrix(q);
    const Eigen::Matrix<double, N, 1> f = fn.f(q), v = fn.coriolis(q, qd), g = fn.gravity(q);
    const double scale = 1.0 + m.norm() + v.norm() + g.norm();
    const double tol = mbgen::tol::kSymbolicVsReference * scale;
    EXPECT_LT((a - m).norm(), tol) << model.name << " a = M";
    EXPECT_LT(((b + c) * qd - v).norm(), tol) << model.name << " (b + c) qd = V";
    EXPECT_LT((f + g).norm(), tol) << model.name << " f = -G";

    std::vector<double> in = s.q;
    in.insert(in.end(), s.qd.begin(), s.qd.end());
    const std::vector<double> r = compiled.run(in);
    const auto nn = static_cast<std::size_t>(N * N);
    const auto mat = [&r](std::size_t at) { return Eigen::Map<const Eigen::Matrix<double, N, N, Eigen::RowMajor>>(&r[at]); };
    EXPECT_LT((a - mat(0)).norm(), tol) << model.name << " a vs derivation";
    EXPECT_LT((b - mat(nn)).norm(), tol) << model.name << " b vs derivation";
    EXPECT_LT((c - mat(2 * nn)).norm(), tol) << model.name << " c vs derivation";
    EXPECT_LT((f - Eigen::Map<const Eigen::Matrix<double, N, 1>>(&r[3 * nn])).norm(), tol) << model.name << " f";
  }
}

mbgen::Model load(const char* file, const char* subject = "") {
  mbgen::LoadOptions options;
  options.subject = subject;
  return mbgen::load_model((kModels / file).string(), options);
}

TEST(GeneratedKane, Arm2) { expect_kane(load("arm2.yaml"), MBGEN_KANE(mbgen::models::arm2), 31, 10); }
TEST(GeneratedKane, Arm3dUrdf) { expect_kane(load("arm3d.urdf"), MBGEN_KANE(mbgen::models::arm3d), 32, 10); }
TEST(GeneratedKane, Leg3) { expect_kane(load("leg3.yaml"), MBGEN_KANE(mbgen::models::leg3), 33, 10); }
TEST(GeneratedKane, Chinup14) { expect_kane(load("chinup14.yaml"), MBGEN_KANE(mbgen::models::chinup14), 34, 4); }

// The symbolic-parameter header with subject B's parameters is subject B's Kane.
TEST(GeneratedKane, SymbolicHeaderOtherSubject) {
  namespace m = mbgen::models::chinup14_sym;
  const mbgen::Model model = load("chinup14.yaml", "B");
  const m::Parameters<> p = mbgen::parameters_from_model<m::Parameters>(model);
  using Q = Eigen::Matrix<double, m::kDof, 1>;
  const KaneFns<m::kDof> fn{[&p](const Q& q) { return m::kane_a(q, p); },
                            [&p](const Q& q, const Q& qd) { return m::kane_b(q, qd, p); },
                            [&p](const Q& q, const Q& qd) { return m::kane_c(q, qd, p); },
                            [&p](const Q& q) { return m::kane_f(q, p); },
                            [&p](const Q& q) { return m::mass_matrix(q, p); },
                            [&p](const Q& q, const Q& qd) { return m::coriolis(q, qd, p); },
                            [&p](const Q& q) { return m::gravity(q, p); }};
  expect_kane(model, fn, 35, 3);
}

// Kane's c is the gyroscopic term: zero for planar models, not for the 3D arm.
TEST(GeneratedKane, GyroscopicTermOnlyIn3d) {
  std::mt19937 rng(36);
  const State s = mbgen::test::random_state(rng, 4, 2.0);
  EXPECT_GT(mbgen::models::arm3d::kane_c(vec<4>(s.q), vec<4>(s.qd)).norm(), 1e-6);
  const State l = mbgen::test::random_state(rng, 3, 2.0);
  EXPECT_EQ(mbgen::models::leg3::kane_c(vec<3>(l.q), vec<3>(l.qd)).norm(), 0.0);
}

}  // namespace
