// The emitted derivatives of the 24-dof planar chain (tests/models/planar_chain24.urdf,
// symbolic parameters), whose forward_dynamics and forward_dynamics_derivatives are
// emitted as loops over M's packed rows, against central differences and AutoDiff of the
// same header (derivative_tests.hpp).
#include "derivative_tests.hpp"

#include "chain24.hpp"

namespace {

const auto& chain24_parameters() {
  static const auto p = mbgen::models::chain24::default_parameters();
  return p;
}

MBGEN_TEST_HEADER(chain24, mbgen::models::chain24, "tests/models/planar_chain24.urdf", , chain24_parameters());

INSTANTIATE_TYPED_TEST_SUITE_P(LoopForm, GeneratedDerivatives, ::testing::Types<chain24>, HeaderName);

}  // namespace
