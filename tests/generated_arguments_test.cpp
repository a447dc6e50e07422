// The emitted functions take any Eigen vector expression of kDof entries: a Map over
// a std::vector, fixed- and dynamic-size segments of a longer vector, a column of a
// fixed- or dynamic-size matrix. Each gives exactly (bit for bit) the plain-vector
// result, since the same coefficients go through the same code.
#include "test_state.hpp"

#include "chain3_constrained.hpp"
#include "chinup14.hpp"
#include "chinup14_sym.hpp"
#include "tree28.hpp"

#include <gtest/gtest.h>

#include <random>
#include <type_traits>
#include <vector>

namespace {

namespace m = mbgen::models::chinup14;
constexpr int kN = m::kDof;
using Vec = Eigen::Matrix<double, kN, 1>;

// what the static_asserts of every function check
static_assert(m::detail::kIsDofVector<Vec>);
static_assert(m::detail::kIsDofVector<Eigen::VectorXd>);
static_assert(m::detail::kIsDofVector<Eigen::Matrix<double, 1, kN>>);
static_assert(m::detail::kIsDofVector<decltype(Eigen::VectorXd().segment(0, kN))>);
static_assert(m::detail::kIsDofVector<decltype(Eigen::MatrixXd().col(0))>);
static_assert(!m::detail::kIsDofVector<Eigen::Matrix<double, kN + 1, 1>>, "a wrong fixed size is refused");
static_assert(!m::detail::kIsDofVector<Eigen::MatrixXd>, "a matrix is refused, even of kDof x 1 at run time");
static_assert(!m::detail::kIsDofVector<Eigen::Matrix<double, kN, 2>>);

// q, qd, qdd (and tau) at a seeded random state, stored in each of the ways under test
struct Storage {
  Vec q, qd, qdd, tau;
  std::vector<double> buffer_q, buffer_qd, buffer_qdd, buffer_tau;  // for Eigen::Map
  Eigen::VectorXd x;                                                // [pad; q; qd; qdd; tau]: segments
  Eigen::Matrix<double, kN, 4> fixed_columns;                       // q, qd, qdd, tau: columns
  Eigen::MatrixXd columns;

  static constexpr int kPad = 3;  // the segments do not start at 0
  explicit Storage(unsigned seed) {
    std::mt19937 rng(seed);
    const mbgen::test::State s = mbgen::test::random_state(rng, kN, 2.0);
    buffer_q = s.q;
    buffer_qd = s.qd;
    buffer_qdd = s.qdd;
    buffer_tau = mbgen::test::random_state(rng, kN, 50.0).q;
    q = Eigen::Map<const Vec>(buffer_q.data());
    qd = Eigen::Map<const Vec>(buffer_qd.data());
    qdd = Eigen::Map<const Vec>(buffer_qdd.data());
    tau = Eigen::Map<const Vec>(buffer_tau.data());
    x = Eigen::VectorXd::Constant(kPad + 4 * kN, 1e3);
    fixed_columns << q, qd, qdd, tau;
    columns = fixed_columns;
    for (int k = 0; k < 4; ++k) x.segment<kN>(kPad + k * kN) = fixed_columns.col(k);
  }
  Eigen::Map<const Vec> map(const std::vector<double>& v) const { return Eigen::Map<const Vec>(v.data()); }
  auto segment(int k) const { return x.segment<kN>(kPad + k * kN); }
  auto dynamic_segment(int k) const { return x.segment(kPad + k * kN, kN); }
};

TEST(GeneratedArguments, MapSegmentsAndColumnsGiveThePlainResult) {
  const Storage s(31);
  const Vec tau = m::inverse_dynamics(s.q, s.qd, s.qdd);
  EXPECT_EQ(m::inverse_dynamics(s.map(s.buffer_q), s.map(s.buffer_qd), s.map(s.buffer_qdd)), tau) << "Map";
  EXPECT_EQ(m::inverse_dynamics(s.segment(0), s.segment(1), s.segment(2)), tau) << "segment<kDof>";
  EXPECT_EQ(m::inverse_dynamics(s.dynamic_segment(0), s.dynamic_segment(1), s.dynamic_segment(2)), tau)
      << "segment(i, kDof)";
  EXPECT_EQ(m::inverse_dynamics(s.fixed_columns.col(0), s.fixed_columns.col(1), s.fixed_columns.col(2)), tau)
      << "column of a fixed-size matrix";
  EXPECT_EQ(m::inverse_dynamics(s.columns.col(0), s.columns.col(1), s.columns.col(2)), tau)
      << "column of a dynamic-size matrix";
  EXPECT_EQ(m::inverse_dynamics(s.map(s.buffer_q), s.dynamic_segment(1), s.columns.col(2)), tau) << "mixed";
  EXPECT_EQ(m::inverse_dynamics(s.q.transpose(), s.qd.transpose(), s.qdd.transpose()), tau) << "row vectors";
  static_assert(std::is_same_v<decltype(m::inverse_dynamics(s.dynamic_segment(0), s.columns.col(1), s.segment(2))), Vec>,
                "dynamic-size arguments still give a fixed-size result");
}

// the other kinds of emitted function: matrix and per-body results, tau as an input,
// a time argument, parameters, and the loop form of forward_dynamics
TEST(GeneratedArguments, EveryKindOfFunctionTakesExpressions) {
  const Storage s(32);
  EXPECT_EQ(m::mass_matrix(s.dynamic_segment(0)), m::mass_matrix(s.q));
  EXPECT_EQ(m::forward_dynamics(s.map(s.buffer_q), s.segment(1), s.columns.col(3)), m::forward_dynamics(s.q, s.qd, s.tau));
  const auto jacobians = m::com_jacobians(s.columns.col(0)), plain = m::com_jacobians(s.q);
  for (int b = 0; b < m::kBodies; ++b) EXPECT_EQ(jacobians[static_cast<std::size_t>(b)], plain[static_cast<std::size_t>(b)]);

  namespace sym = mbgen::models::chinup14_sym;
  const auto p = sym::default_parameters();
  EXPECT_EQ(sym::coriolis(s.dynamic_segment(0), s.fixed_columns.col(1), p), sym::coriolis(s.q, s.qd, p));

  namespace c = mbgen::models::chain3_constrained;
  const Eigen::VectorXd xc = s.x.head(Storage::kPad + c::kDof);
  const Eigen::Matrix<double, c::kDof, 1> qc = xc.tail<c::kDof>();
  EXPECT_EQ(c::constraint_phi(xc.tail(c::kDof), 0.25), c::constraint_phi(qc, 0.25));

  namespace t = mbgen::models::tree28;
  std::mt19937 rng(33);
  const mbgen::test::State st = mbgen::test::random_state(rng, t::kDof, 1.0);
  using Vt = Eigen::Matrix<double, t::kDof, 1>;
  const Eigen::Map<const Vt> q(st.q.data()), qd(st.qd.data()), tau(st.qdd.data());
  EXPECT_EQ(t::forward_dynamics(q, qd, tau), t::forward_dynamics(Vt(q), Vt(qd), Vt(tau)));
}

}  // namespace
