// The checked-in generated headers, compiled here, against the Lagrange-Euler
// reference derived in-process from the same model files; plus the identities
// that tie the emitted functions together, other scalar types, and the
// symbolic-parameter header serving several subjects.
#include "evaluator.hpp"
#include "lagrange.hpp"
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

#include <unsupported/Eigen/AutoDiff>

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <tuple>

namespace {

namespace fs = std::filesystem;
using mbgen::test::State;

const fs::path& kModels = mbgen::test::kModelsDir;

template <int N>
Eigen::Matrix<double, N, 1> vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(v.data());
}

// Every generated function against the L-E reference of the model at random
// states. `call` evaluates the header: (q, qd, qdd) -> {M, V, G, tau}.
template <int N, class Call>
void expect_matches_reference(const mbgen::Model& model, Call call, unsigned seed, int states) {
  ASSERT_EQ(model.dof(), N);
  const mbgen::SymModel ref(model, mbgen::ParamMode::kSymbolic, true);
  const mbgen::LagrangeEuler le = mbgen::derive_lagrange_euler(ref);
  std::mt19937 rng(seed);
  for (int trial = 0; trial < states; ++trial) {
    const State s = mbgen::test::random_state(rng, N, 2.0);
    mbgen::ValueMap values;
    mbgen::test::bind(ref, s, values);
    const auto [m, v, g, tau] = call(vec<N>(s.q), vec<N>(s.qd), vec<N>(s.qdd));
    const double scale = 1.0 + m.norm() + v.norm() + g.norm();
    for (int i = 0; i < N; ++i) {
      for (int k = 0; k < N; ++k)
        EXPECT_NEAR(m(i, k), mbgen::evaluate(le.mass_matrix[static_cast<std::size_t>(i * N + k)], values),
                    mbgen::tol::kSymbolicVsReference * scale)
            << model.name << " M(" << i << "," << k << ")";
      EXPECT_NEAR(v[i], mbgen::evaluate(le.coriolis[static_cast<std::size_t>(i)], values), mbgen::tol::kSymbolicVsReference * scale)
          << model.name << " V " << i;
      EXPECT_NEAR(g[i], mbgen::evaluate(le.gravity[static_cast<std::size_t>(i)], values), mbgen::tol::kSymbolicVsReference * scale)
          << model.name << " G " << i;
    }
    // the directly emitted inverse dynamics is M qdd + V + G
    EXPECT_LT((tau - (m * vec<N>(s.qdd) + v + g)).norm(), mbgen::tol::kSymbolicVsReference * scale * (1 + vec<N>(s.qdd).norm()))
        << model.name;
    // M symmetric positive definite
    EXPECT_LT((m - m.transpose()).norm(), mbgen::tol::kSymbolicVsReference * scale);
    using Llt = Eigen::LLT<Eigen::Matrix<double, N, N>>;
    EXPECT_EQ(Llt(m).info(), Eigen::Success) << model.name;
  }
}

#define MBGEN_CALL(ns)                                                                              \
  [](const auto& q, const auto& qd, const auto& qdd) {                                               \
    return std::make_tuple(ns::mass_matrix(q), ns::coriolis(q, qd), ns::gravity(q), ns::inverse_dynamics(q, qd, qdd)); \
  }

TEST(Generated, Arm2MatchesLagrangeEuler) {
  expect_matches_reference<2>(mbgen::load_model((kModels / "arm2.yaml").string()), MBGEN_CALL(mbgen::models::arm2), 1, 20);
}

TEST(Generated, Arm3dUrdfMatchesLagrangeEuler) {
  expect_matches_reference<4>(mbgen::load_model((kModels / "arm3d.urdf").string()), MBGEN_CALL(mbgen::models::arm3d), 2, 20);
}

TEST(Generated, Leg3MatchesLagrangeEuler) {
  expect_matches_reference<3>(mbgen::load_model((kModels / "leg3.yaml").string()), MBGEN_CALL(mbgen::models::leg3), 3, 20);
}

TEST(Generated, Chinup14MatchesLagrangeEuler) {
  expect_matches_reference<14>(mbgen::load_model((kModels / "chinup14.yaml").string()), MBGEN_CALL(mbgen::models::chinup14), 4, 3);
}

// One symbolic-parameter header, three subjects: each equals its own reference.
TEST(Generated, SymbolicHeaderServesEverySubject) {
  namespace sym = mbgen::models::chinup14_sym;
  for (const char* subject : {"A", "B", "C"}) {
    mbgen::LoadOptions options;
    options.subject = subject;
    const mbgen::Model model = mbgen::load_model((kModels / "chinup14.yaml").string(), options);
    const auto p = mbgen::parameters_from_model<sym::Parameters>(model);
    expect_matches_reference<14>(
        model,
        [&p](const auto& q, const auto& qd, const auto& qdd) {
          return std::make_tuple(sym::mass_matrix(q, p), sym::coriolis(q, qd, p), sym::gravity(q, p),
                                 sym::inverse_dynamics(q, qd, qdd, p));
        },
        5, 2);
  }
}

// The default parameters reproduce the numeric header (same model, same subject).
TEST(Generated, SymbolicDefaultsEqualNumericHeader) {
  namespace num = mbgen::models::chinup14;
  namespace sym = mbgen::models::chinup14_sym;
  std::mt19937 rng(6);
  const auto p = sym::default_parameters();
  for (int trial = 0; trial < 20; ++trial) {
    const State s = mbgen::test::random_state(rng, 14, 2.0);
    const auto q = vec<14>(s.q), qd = vec<14>(s.qd), qdd = vec<14>(s.qdd);
    const auto tau = num::inverse_dynamics(q, qd, qdd);
    EXPECT_LT((sym::inverse_dynamics(q, qd, qdd, p) - tau).norm(), mbgen::tol::kSymbolicVsReference * (1 + tau.norm()));
    EXPECT_LT((sym::mass_matrix(q, p) - num::mass_matrix(q)).norm(), mbgen::tol::kSymbolicVsReference * 1e2);
  }
}

// Templated on S: float compiles and agrees to float precision; an
// automatic-differentiation scalar gives d tau / d qdd = M.
TEST(Generated, OtherScalarTypes) {
  namespace m = mbgen::models::chinup14;
  std::mt19937 rng(7);
  const State s = mbgen::test::random_state(rng, 14, 1.0);
  const auto q = vec<14>(s.q), qd = vec<14>(s.qd), qdd = vec<14>(s.qdd);
  const Eigen::Matrix<double, 14, 14> mass = m::mass_matrix(q);
  const Eigen::Matrix<float, 14, 14> mass_f = m::mass_matrix(q.cast<float>());
  EXPECT_LT((mass_f.cast<double>() - mass).norm(), mbgen::tol::kFloatVsDouble * (1 + mass.norm()));

  using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 14, 1>>;
  Eigen::Matrix<Dual, 14, 1> qdd_dual;
  for (int i = 0; i < 14; ++i) qdd_dual[i] = Dual(qdd[i], 14, i);
  const Eigen::Matrix<Dual, 14, 1> tau = m::inverse_dynamics(q.cast<Dual>(), qd.cast<Dual>(), qdd_dual);
  for (int i = 0; i < 14; ++i)
    EXPECT_LT((tau[i].derivatives().transpose() - mass.row(i)).norm(), mbgen::tol::kSymbolicVsReference * (1 + mass.norm()));
}

TEST(Generated, NamesFollowTheModel) {
  const mbgen::Model model = mbgen::load_model((kModels / "chinup14.yaml").string());
  const std::vector<std::string> names = model.coordinate_names();
  for (std::size_t k = 0; k < names.size(); ++k) EXPECT_EQ(names[k], mbgen::models::chinup14::kJointNames[k]);
  EXPECT_EQ(mbgen::models::chinup14::kBodies, static_cast<int>(model.bodies.size()));
}

}  // namespace
