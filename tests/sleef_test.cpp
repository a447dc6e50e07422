// MBGEN_USE_SLEEF: chinup14 generated again with SLEEF's vectorised sin/cos and built
// with AVX2 (sleef_functions.cpp) against the checked-in generated/chinup14 (std::sin,
// std::cos) at seeded random states; and detail::sincos for every tail length.
#include "sleef_functions.hpp"
#include "tolerances.hpp"

#include "chinup14.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

namespace ref = mbgen::models::chinup14;
using Vec = Eigen::Matrix<double, ref::kDof, 1>;
using Mat = Eigen::Matrix<double, ref::kDof, ref::kDof>;

#if MBGEN_TEST_HAVE_SLEEF
constexpr bool kHaveSleef = true;
#else
constexpr bool kHaveSleef = false;
#endif

#define MBGEN_REQUIRE_SLEEF() \
  if (!kHaveSleef) GTEST_SKIP() << "built without SLEEF (libsleef-dev) or on a machine without AVX2"

// |a - b|_inf relative to 1 + |b|_inf
template <class A, class B>
double rel(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

Vec random_vec(std::mt19937& rng, double range) {
  std::uniform_real_distribution<double> u(-range, range);
  return Vec::NullaryExpr([&] { return u(rng); });
}

TEST(Sleef, SincosMatchesTheStandardLibraryForEveryTail) {
  MBGEN_REQUIRE_SLEEF();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> small(-4.0, 4.0), large(-1e3, 1e3);
  for (std::size_t n = 1; n <= 9; ++n)
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> a(n), s(n, 2.0), c(n, 2.0);
      for (double& x : a) x = trial % 2 ? large(rng) : small(rng);
      ASSERT_TRUE(mbgen::test::sleef::sincos(n, a.data(), s.data(), c.data())) << n;
      for (std::size_t k = 0; k < n; ++k) {
        EXPECT_NEAR(s[k], std::sin(a[k]), mbgen::tol::kVectorisedTrig) << "n = " << n << ", angle " << a[k];
        EXPECT_NEAR(c[k], std::cos(a[k]), mbgen::tol::kVectorisedTrig) << "n = " << n << ", angle " << a[k];
      }
    }
}

TEST(Sleef, GeneratedFunctionsMatchTheStandardTrigHeader) {
  MBGEN_REQUIRE_SLEEF();
  namespace vec = mbgen::test::sleef;
  ASSERT_EQ(vec::bodies(), static_cast<std::size_t>(ref::kBodies));
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec q = random_vec(rng, 3.2), qd = random_vec(rng, 2.0), qdd = random_vec(rng, 4.0),
              tau = random_vec(rng, 20.0);
    Mat m, b;
    Vec id, fd;
    vec::mass_matrix(q.data(), m.data());
    vec::inverse_dynamics(q.data(), qd.data(), qdd.data(), id.data());
    vec::forward_dynamics(q.data(), qd.data(), tau.data(), fd.data());
    vec::kane_b(q.data(), qd.data(), b.data());
    EXPECT_LE(rel(m, ref::mass_matrix(q)), mbgen::tol::kRoundoff) << trial;
    EXPECT_LE(rel(id, ref::inverse_dynamics(q, qd, qdd)), mbgen::tol::kRoundoff) << trial;
    EXPECT_LE(rel(fd, ref::forward_dynamics(q, qd, tau)), mbgen::tol::kForwardDynamics) << trial;
    EXPECT_LE(rel(b, ref::kane_b(q, qd)), mbgen::tol::kRoundoff) << trial;
    std::vector<double> x(3 * vec::bodies());
    vec::com_positions(q.data(), x.data());
    const auto want = ref::com_positions(q);
    for (std::size_t k = 0; k < want.size(); ++k)
      EXPECT_LE(rel(Eigen::Map<const Eigen::Vector3d>(x.data() + 3 * k), want[k]), mbgen::tol::kRoundoff)
          << "body " << k;
  }
}

}  // namespace
