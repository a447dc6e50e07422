// The emitted regressor Y(q, qd, qdd) and inertial_parameters() against independent
// references: Y pi equals the emitted inverse_dynamics; pi equals the parameters computed
// here from the model file (mass, CoM, inertia about the CoM moved to the body origin by
// the parallel-axis theorem); and, in symbolic-parameter headers, Y's column block of a
// body predicts exactly how tau changes when that body's mass, CoM and inertia change
// in the Parameters (tau is linear in pi). On every shipped model, the random 3D trees
// and the 24-dof planar chain (derivative_headers.hpp).
#include "derivative_checks.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "tolerances.hpp"

#include "arm2.hpp"
#include "arm3d.hpp"
#include "chain24.hpp"
#include "tree28.hpp"
#include "chain3_constrained.hpp"
#include "chinup14.hpp"
#include "chinup14_sym.hpp"
#include "leg3.hpp"
#include "tree5.hpp"
#include "tree7.hpp"
#include "tree7_sym.hpp"
#include "tree6.hpp"
#include "winter_leg.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <string>

namespace {

using mbgen::test::relative_to_scale;
using mbgen::test::Vec;

// every shipped model, the random 3D trees and the loop-form chain; symbolic headers at
// the parameters they were generated with
#define MBGEN_TEST_DEFAULT_PARAMETERS(NS)                          \
  const auto& NS##_parameters() {                                  \
    static const auto p = mbgen::models::NS::default_parameters(); \
    return p;                                                      \
  }
MBGEN_TEST_DEFAULT_PARAMETERS(chinup14_sym)
MBGEN_TEST_DEFAULT_PARAMETERS(winter_leg)
MBGEN_TEST_DEFAULT_PARAMETERS(tree7_sym)
MBGEN_TEST_DEFAULT_PARAMETERS(chain24)
#undef MBGEN_TEST_DEFAULT_PARAMETERS

MBGEN_TEST_HEADER(arm2, mbgen::models::arm2, "models/arm2.yaml", );
MBGEN_TEST_HEADER(arm3d, mbgen::models::arm3d, "models/arm3d.urdf", );
MBGEN_TEST_HEADER(leg3, mbgen::models::leg3, "models/leg3.yaml", );
MBGEN_TEST_HEADER(chinup14, mbgen::models::chinup14, "models/chinup14.yaml", );
MBGEN_TEST_HEADER(chinup14_sym, mbgen::models::chinup14_sym, "models/chinup14.yaml", , chinup14_sym_parameters());
MBGEN_TEST_HEADER(winter_leg, mbgen::models::winter_leg, "models/winter_leg.yaml", , winter_leg_parameters());
MBGEN_TEST_HEADER(chain3_constrained, mbgen::models::chain3_constrained, "models/chain3_constrained.yaml", );
MBGEN_TEST_HEADER(tree5, mbgen::models::tree5, "tests/models/random_tree5.urdf", );
MBGEN_TEST_HEADER(tree7, mbgen::models::tree7, "tests/models/random_tree7.urdf", );
MBGEN_TEST_HEADER(tree7_sym, mbgen::models::tree7_sym, "tests/models/random_tree7.urdf", , tree7_sym_parameters());
MBGEN_TEST_HEADER(tree6, mbgen::models::tree6, "tests/models/random_tree6.urdf", );
MBGEN_TEST_HEADER(chain24, mbgen::models::chain24, "tests/models/planar_chain24.urdf", , chain24_parameters());
MBGEN_TEST_HEADER(tree28, mbgen::models::tree28, "tests/models/random_tree28.urdf", );  // the regressor's loop form

using All = ::testing::Types<arm2, arm3d, leg3, chinup14, chinup14_sym, winter_leg, chain3_constrained, tree5, tree7,
                             tree7_sym, tree6, chain24, tree28>;

struct HeaderName {
  template <class H>
  static std::string GetName(int) {
    return H::kName;
  }
};

std::string scientific(double x) {
  std::ostringstream text;
  text << std::scientific << x;
  return text.str();
}

/// The largest of relative_to_scale over each body's (m, m c) and I_O entries: the two
/// groups carry different units (kg, kg m vs kg m^2), so each is held to its own scale.
template <int P>
double per_body_relative(const Vec<P>& a, const Vec<P>& b) {
  double worst = 0.0;
  for (int k = 0; k < P; k += 10) {
    if (b.template segment<4>(k).isZero(0.0) && a.template segment<4>(k).isZero(0.0)) continue;  // massless body
    worst = std::max({worst, relative_to_scale(a.template segment<4>(k), b.template segment<4>(k)),
                      relative_to_scale(a.template segment<6>(k + 4), b.template segment<6>(k + 4))});
  }
  return worst;
}

template <class H>
class GeneratedRegressor : public ::testing::Test {};
TYPED_TEST_SUITE(GeneratedRegressor, All, HeaderName);

// tau = Y pi at seeded random states
TYPED_TEST(GeneratedRegressor, TimesParametersIsInverseDynamics) {
  using H = TypeParam;
  constexpr int N = H::kDof;
  std::mt19937 rng(1600u + static_cast<unsigned>(N));
  const Vec<H::kParameters> pi = H::inertial_parameters();
  double worst = 0.0;
  for (int trial = 0; trial < 8; ++trial) {
    const auto s = mbgen::test::random_vec_state<N>(rng, 2.0);
    const Vec<N> tau = H::id(s.q, s.qd, s.qdd);
    const Vec<N> y_pi = H::regressor(s.q, s.qd, s.qdd) * pi;
    const double e = (y_pi - tau).cwiseAbs().maxCoeff() / tau.cwiseAbs().maxCoeff();
    EXPECT_LE(e, mbgen::tol::kRegressor) << "Y pi\n" << y_pi.transpose() << "\ntau\n" << tau.transpose();
    worst = std::max(worst, e);
  }
  ::testing::Test::RecordProperty(std::string(H::kName) + "_y_pi_vs_tau", scientific(worst));
}

// pi from the model file, converted here; the body names and moving bodies follow the model
TYPED_TEST(GeneratedRegressor, ParametersFollowTheModelFile) {
  using H = TypeParam;
  const mbgen::Model model = mbgen::load_model((mbgen::test::kSourceDir / H::kModelFile).string());
  ASSERT_EQ(model.bodies.size(), H::kBodyNames.size());
  for (std::size_t b = 0; b < model.bodies.size(); ++b) EXPECT_EQ(model.bodies[b].name, H::kBodyNames[b]);
  // moving: every body but the root and those welded to it, each once, in body order
  std::vector<bool> moves(model.bodies.size(), false);
  for (const mbgen::Joint& j : model.joints)
    moves[static_cast<std::size_t>(j.child)] = j.type != mbgen::JointType::kFixed || moves[static_cast<std::size_t>(j.parent)];
  std::vector<int> expected;
  for (std::size_t b = 0; b < moves.size(); ++b)
    if (moves[b]) expected.push_back(static_cast<int>(b));
  EXPECT_EQ(std::vector<int>(H::kMovingBodies.begin(), H::kMovingBodies.end()), expected);
  const Vec<H::kParameters> own = mbgen::test::inertial_parameters_of<H::kParameters>(model, H::kMovingBodies);
  const double e = per_body_relative<H::kParameters>(H::inertial_parameters(), own);
  EXPECT_LE(e, mbgen::tol::kRoundoff) << "inertial_parameters()\n"
                                      << H::inertial_parameters().transpose() << "\nown\n" << own.transpose();
  ::testing::Test::RecordProperty(std::string(H::kName) + "_pi_vs_model_file", scientific(e));
}

/// \brief For each moving body of a symbolic header: change its mass, CoM and inertia
/// about the CoM (the entries that are not structural zeros) at random, and check that
/// tau(p') - tau(p) = Y (pi(p') - pi(p)) with pi converted here, that Y does not depend on
/// the inertial parameters, and that inertial_parameters(p') equals the conversion.
/// `id(q, qd, qdd, p)`, `regressor(q, qd, qdd, p)`, `pi(p)` call the header.
template <int N, int P, std::size_t B, class Params, class Id, class Regressor, class Pi>
void expect_body_blocks_predict_tau(const Params& p0, const std::array<int, B>& moving, Id id, Regressor regressor,
                                    Pi pi, unsigned seed, const std::string& label) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0, worst_pi = 0.0;
  int bodies_changed = 0;
  const Vec<P> pi0 = mbgen::test::inertial_parameters_of<P>(p0, moving);
  for (std::size_t k = 0; k < B; ++k) {
    const auto b = static_cast<std::size_t>(moving[k]);
    SCOPED_TRACE(label + " body " + std::to_string(b));
    Params p = p0;
    if (p.mass[b] != 0.0) p.mass[b] *= 1.0 + 0.5 * u(rng);
    for (double& c : p.com[b])
      if (c != 0.0) c += 0.1 * u(rng);
    for (std::size_t e = 0; e < 6; ++e)
      if (p.inertia[b][e] != 0.0) p.inertia[b][e] *= 1.0 + 0.3 * u(rng);
    const Vec<P> pi1 = mbgen::test::inertial_parameters_of<P>(p, moving);
    const Vec<P> delta = pi1 - pi0;
    if (delta.isZero(0.0)) continue;  // a massless body: nothing to change
    ++bodies_changed;
    // only this body's block changes
    Vec<P> outside = delta;
    outside.template segment<10>(10 * static_cast<int>(k)).setZero();
    EXPECT_TRUE(outside.isZero(0.0));
    const double epi = per_body_relative<P>(pi(p), pi1);
    EXPECT_LE(epi, mbgen::tol::kRoundoff) << "inertial_parameters(p')";
    worst_pi = std::max(worst_pi, epi);
    for (int trial = 0; trial < 2; ++trial) {
      const auto s = mbgen::test::random_vec_state<N>(rng, 2.0);
      const auto y = regressor(s.q, s.qd, s.qdd, p0);
      EXPECT_TRUE(y == regressor(s.q, s.qd, s.qdd, p)) << "Y reads an inertial parameter";
      const Vec<N> tau0 = id(s.q, s.qd, s.qdd, p0), tau1 = id(s.q, s.qd, s.qdd, p);
      const Vec<N> predicted = y.template middleCols<10>(10 * static_cast<int>(k)) *
                               delta.template segment<10>(10 * static_cast<int>(k));
      const double scale = std::max(tau0.cwiseAbs().maxCoeff(), tau1.cwiseAbs().maxCoeff());
      const double e = (predicted - (tau1 - tau0)).cwiseAbs().maxCoeff() / scale;
      EXPECT_LE(e, mbgen::tol::kRegressor) << "Y_b dpi_b\n" << predicted.transpose() << "\ntau(p') - tau(p)\n"
                                           << (tau1 - tau0).transpose();
      worst = std::max(worst, e);
    }
  }
  EXPECT_GT(bodies_changed, 0);
  ::testing::Test::RecordProperty(label + "_body_block_vs_changed_tau", scientific(worst));
  ::testing::Test::RecordProperty(label + "_pi_of_changed_parameters", scientific(worst_pi));
}

#define MBGEN_EXPECT_BODY_BLOCKS(NS, SEED)                                                                      \
  expect_body_blocks_predict_tau<NS::kDof, NS::kInertialParameters>(                                             \
      NS::default_parameters(), NS::kMovingBodies,                                                              \
      [](const auto& q, const auto& qd, const auto& qdd, const auto& p) { return NS::inverse_dynamics(q, qd, qdd, p); }, \
      [](const auto& q, const auto& qd, const auto& qdd, const auto& p) { return NS::regressor(q, qd, qdd, p); },       \
      [](const auto& p) { return NS::inertial_parameters(p); }, SEED, #NS)

TEST(GeneratedRegressorBodies, Chinup14PredictsChangedTau) { MBGEN_EXPECT_BODY_BLOCKS(mbgen::models::chinup14_sym, 31); }

// full inertias and CoMs off every axis: every column of Y is exercised
TEST(GeneratedRegressorBodies, RandomTreePredictsChangedTau) { MBGEN_EXPECT_BODY_BLOCKS(mbgen::models::tree7_sym, 32); }

TEST(GeneratedRegressorBodies, WinterLegPredictsChangedTau) { MBGEN_EXPECT_BODY_BLOCKS(mbgen::models::winter_leg, 33); }

TEST(GeneratedRegressorBodies, LoopFormChainPredictsChangedTau) { MBGEN_EXPECT_BODY_BLOCKS(mbgen::models::chain24, 34); }

// the numeric and symbolic headers of one model: the same Y and pi (round-off in the
// constants the numeric header folds)
template <class Num, class Sym>
void expect_same_regressor(unsigned seed) {
  constexpr int N = Num::kDof;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 4; ++trial) {
    const auto s = mbgen::test::random_vec_state<N>(rng, 2.0);
    EXPECT_LE(relative_to_scale(Sym::regressor(s.q, s.qd, s.qdd), Num::regressor(s.q, s.qd, s.qdd)),
              mbgen::tol::kSymbolicVsReference);
  }
  EXPECT_LE(per_body_relative<Num::kParameters>(Sym::inertial_parameters(), Num::inertial_parameters()),
            mbgen::tol::kRoundoff);
}

TEST(GeneratedRegressorSymbolic, Chinup14AgreesWithNumericHeader) { expect_same_regressor<chinup14, chinup14_sym>(35); }

TEST(GeneratedRegressorSymbolic, RandomTreeAgreesWithNumericHeader) { expect_same_regressor<tree7, tree7_sym>(36); }

}  // namespace
