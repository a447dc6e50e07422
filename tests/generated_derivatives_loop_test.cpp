// The emitted derivatives of the two loop forms, against central differences and AutoDiff
// of the same header (derivative_tests.hpp): the 24-dof planar chain
// (tests/models/planar_chain24.urdf, symbolic parameters), whose forward_dynamics and
// forward_dynamics_derivatives are loops over M's packed rows, the random 3D tree of
// 28 dof (tests/models/random_tree28.urdf), whose inverse_dynamics_derivatives is the
// derivative recursion as loops over the tree and whose regressor loops over
// inverse_dynamics_from_parameters (derivative_form), and the random 7-dof tree
// (tests/models/random_tree7.urdf) generated with `--derivatives loop`, every derivative
// function a loop, with numeric and with symbolic parameters.
#include "derivative_tests.hpp"

#include "chain24.hpp"
#include "tree28.hpp"
#include "tree7_loop.hpp"
#include "tree7_sym_loop.hpp"

namespace {

const auto& chain24_parameters() {
  static const auto p = mbgen::models::chain24::default_parameters();
  return p;
}

MBGEN_TEST_HEADER(chain24, mbgen::models::chain24, "tests/models/planar_chain24.urdf", , chain24_parameters());

MBGEN_TEST_HEADER(tree28, mbgen::models::tree28, "tests/models/random_tree28.urdf", );
MBGEN_TEST_HEADER(tree7_loop, mbgen::models::tree7_loop, "tests/models/random_tree7.urdf", );

const auto& tree7_sym_loop_parameters() {
  static const auto p = mbgen::models::tree7_sym_loop::default_parameters();
  return p;
}

MBGEN_TEST_HEADER(tree7_sym_loop, mbgen::models::tree7_sym_loop, "tests/models/random_tree7.urdf", ,
                  tree7_sym_loop_parameters());

using LoopModels = ::testing::Types<chain24, tree28, tree7_loop, tree7_sym_loop>;
INSTANTIATE_TYPED_TEST_SUITE_P(LoopForm, GeneratedDerivatives, LoopModels, HeaderName);

}  // namespace
