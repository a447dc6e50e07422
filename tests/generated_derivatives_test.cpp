// The emitted derivatives of every shipped model (models/shipped.txt, headers from
// generated/) against central differences and AutoDiff of the same header's
// inverse_dynamics and forward_dynamics (derivative_tests.hpp lists the checks), and the
// symbolic-parameter chinup14 header against the numeric one.
#include "derivative_tests.hpp"

#include "arm2.hpp"
#include "arm3d.hpp"
#include "chain3_constrained.hpp"
#include "chinup14.hpp"
#include "chinup14_sym.hpp"
#include "leg3.hpp"
#include "winter_leg.hpp"

namespace {

// the symbolic headers at the parameters they were generated with
const auto& chinup14_sym_parameters() {
  static const auto p = mbgen::models::chinup14_sym::default_parameters();
  return p;
}
const auto& winter_leg_parameters() {
  static const auto p = mbgen::models::winter_leg::default_parameters();
  return p;
}

MBGEN_TEST_HEADER(arm2, mbgen::models::arm2, "models/arm2.yaml", );
MBGEN_TEST_HEADER(arm3d, mbgen::models::arm3d, "models/arm3d.urdf", );
MBGEN_TEST_HEADER(leg3, mbgen::models::leg3, "models/leg3.yaml", );
MBGEN_TEST_HEADER(chinup14, mbgen::models::chinup14, "models/chinup14.yaml", );
MBGEN_TEST_HEADER(chinup14_sym, mbgen::models::chinup14_sym, "models/chinup14.yaml", , chinup14_sym_parameters());
MBGEN_TEST_HEADER(winter_leg, mbgen::models::winter_leg, "models/winter_leg.yaml", , winter_leg_parameters());
MBGEN_TEST_HEADER(chain3_constrained, mbgen::models::chain3_constrained, "models/chain3_constrained.yaml", );

using Shipped = ::testing::Types<arm2, arm3d, leg3, chinup14, chinup14_sym, winter_leg, chain3_constrained>;
INSTANTIATE_TYPED_TEST_SUITE_P(Shipped, GeneratedDerivatives, Shipped, HeaderName);

// The symbolic-parameter header at its default parameters computes what the numeric
// header of the same model does (derived from the same model file, so equal but for
// round-off in the constants the numeric header folds).
TEST(GeneratedDerivativesSymbolic, AgreeWithNumericHeader) {
  std::mt19937 rng(16);
  double worst = 0.0;
  for (int trial = 0; trial < 8; ++trial) {
    const auto s = mbgen::test::random_vec_state<14>(rng, 2.0);
    const auto num = chinup14::id_derivatives(s.q, s.qd, s.qdd);
    const auto sym = chinup14_sym::id_derivatives(s.q, s.qd, s.qdd);
    const double eq = mbgen::test::relative_to_scale(sym.dtau_dq, num.dtau_dq), eqd = mbgen::test::relative_to_scale(sym.dtau_dqd, num.dtau_dqd);
    EXPECT_LE(eq, mbgen::tol::kSymbolicVsReference) << "dtau_dq";
    EXPECT_LE(eqd, mbgen::tol::kSymbolicVsReference) << "dtau_dqd";
    const mbgen::test::Vec<14> tau = chinup14::id(s.q, s.qd, s.qdd);
    const auto fnum = chinup14::fd_derivatives(s.q, s.qd, tau);
    const auto fsym = chinup14_sym::fd_derivatives(s.q, s.qd, tau);
    const double e[] = {mbgen::test::relative_to_scale(fsym.qdd, fnum.qdd), mbgen::test::relative_to_scale(fsym.dqdd_dq, fnum.dqdd_dq),
                        mbgen::test::relative_to_scale(fsym.dqdd_dqd, fnum.dqdd_dqd),
                        mbgen::test::relative_to_scale(fsym.dqdd_dtau, fnum.dqdd_dtau)};
    for (double x : e) EXPECT_LE(x, mbgen::tol::kSymbolicVsNumericForwardDerivatives) << "forward_dynamics_derivatives";
    worst = std::max({worst, eq, eqd, e[0], e[1], e[2], e[3]});
  }
  std::ostringstream text;
  text << std::scientific << worst;
  RecordProperty("worst_relative_difference", text.str());
}

}  // namespace
