// A symbolic-parameter header with automatic-differentiation parameters
// (Parameters<Eigen::AutoDiffScalar>) and double states: the value is the double
// call's, and the derivative with respect to a body's mass matches a central
// finite difference of the double call.
#include "model_io.hpp"
#include "paths.hpp"
#include "test_state.hpp"
#include "tolerances.hpp"

#include <mbgen/parameters.hpp>

#include "chinup14_sym.hpp"
#include "winter_leg.hpp"

#include <unsupported/Eigen/AutoDiff>

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <type_traits>

namespace {

// one derivative direction: d / d(the seeded mass)
using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

template <class Names>
std::size_t body_index(const Names& names, const std::string& name) {
  std::size_t b = 0;
  while (b < names.size() && name != names[b]) ++b;
  return b;
}

// inverse_dynamics (q, qd, qdd, p) of one header, with Parameters<Ad> seeded on the mass
// of `body` against the double call at seeded random states
template <int N, template <class> class Parameters, class Names, class Id>
void expect_mass_derivative(const Parameters<Ad>& defaults, const Names& names, const std::string& body, Id id,
                            unsigned seed) {
  using Vec = Eigen::Matrix<double, N, 1>;
  const std::size_t b = body_index(names, body);
  ASSERT_LT(b, names.size()) << body;
  Parameters<Ad> pa = defaults;
  pa.mass[b].derivatives()(0) = 1.0;
  Parameters<double> p{};
  const auto value = [](const auto& from, auto& to) {
    for (std::size_t i = 0; i < from.size(); ++i) to[i] = from[i].value();
  };
  value(pa.mass, p.mass);
  for (std::size_t i = 0; i < p.com.size(); ++i) value(pa.com[i], p.com[i]);
  for (std::size_t i = 0; i < p.inertia.size(); ++i) value(pa.inertia[i], p.inertia[i]);
  for (std::size_t i = 0; i < p.origin.size(); ++i) value(pa.origin[i], p.origin[i]);

  std::mt19937 rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    const mbgen::test::State s = mbgen::test::random_state(rng, N, 2.0);
    const Eigen::Map<const Vec> q(s.q.data()), qd(s.qd.data()), qdd(s.qdd.data());
    const auto tau_ad = id(q, qd, qdd, pa);
    static_assert(std::is_same_v<std::decay_t<decltype(tau_ad)>, Eigen::Matrix<Ad, N, 1>>, "computed in Ad");
    const Vec tau = id(q, qd, qdd, p);
    // tau is affine in one mass (com and inertia about the CoM held), so the difference has
    // no truncation error, only rounding
    const double h = mbgen::tol::kFdStep * (1.0 + p.mass[b]);
    Parameters<double> plus = p, minus = p;
    plus.mass[b] += h;
    minus.mass[b] -= h;
    const Vec fd = (id(q, qd, qdd, plus) - id(q, qd, qdd, minus)) / (2 * h);
    ASSERT_GT(fd.norm(), 1.0) << body << ": its weight loads the joints between it and the root";
    const double scale = 1.0 + tau.cwiseAbs().maxCoeff(), fd_scale = 1.0 + fd.cwiseAbs().maxCoeff();
    for (int i = 0; i < N; ++i) {
      EXPECT_NEAR(tau_ad[i].value(), tau[i], mbgen::tol::kAutoDiffValue * scale) << body << ", tau " << i;
      EXPECT_NEAR(tau_ad[i].derivatives()(0), fd[i], mbgen::tol::kFiniteDiff * fd_scale)
          << body << ", d tau " << i << " / d mass";
    }
  }
}

TEST(GeneratedParameterDerivatives, InverseDynamicsByMassMatchesFiniteDifference) {
  namespace chinup = mbgen::models::chinup14_sym;
  const auto chinup_id = [](const auto&... a) { return chinup::inverse_dynamics(a...); };
  for (const char* body : {"thigh_l", "forearms", "upper_trunk"})
    expect_mass_derivative<chinup::kDof>(chinup::default_parameters<Ad>(), chinup::kBodyNames, body, chinup_id, 41);
  namespace leg = mbgen::models::winter_leg;
  expect_mass_derivative<leg::kDof>(leg::default_parameters<Ad>(), leg::kBodyNames, "shank",
                                    [](const auto&... a) { return leg::inverse_dynamics(a...); }, 42);
}

// default_parameters<Ad>() and parameters_from_model<Parameters, Ad> hold the double
// values with zero derivatives, ready to be seeded.
TEST(GeneratedParameterDerivatives, AutoDiffParametersStartUnseeded) {
  namespace m = mbgen::models::chinup14_sym;
  const mbgen::Model model =
      mbgen::load_model(mbgen::test::model_path("chinup14.yaml"));
  const auto p = m::default_parameters();
  for (const m::Parameters<Ad>& pa : {m::default_parameters<Ad>(), mbgen::parameters_from_model<m::Parameters, Ad>(model)})
    for (std::size_t b = 0; b < p.mass.size(); ++b) {
      EXPECT_EQ(pa.mass[b].value(), p.mass[b]);
      EXPECT_EQ(pa.mass[b].derivatives()(0), 0.0);
      EXPECT_EQ(pa.inertia[b][0].value(), p.inertia[b][0]);
      EXPECT_EQ(pa.com[b][2].derivatives()(0), 0.0);
    }
  // automatic-differentiation states with double parameters compute in the AD type too
  const Eigen::Matrix<double, m::kDof, 1> z = Eigen::Matrix<double, m::kDof, 1>::Zero();
  static_assert(std::is_same_v<decltype(m::gravity(z.cast<Ad>(), p)), Eigen::Matrix<Ad, m::kDof, 1>>);
}

}  // namespace
