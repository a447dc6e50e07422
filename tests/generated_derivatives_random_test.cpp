// The emitted derivatives of two random 3D trees from shared/tools/random-urdf.py
// (tests/models/random_tree{5,6}.urdf: prismatic and fixed joints, branches, shuffled
// document order), generated at build time, against central differences and AutoDiff of
// the same header (derivative_tests.hpp). random_tree7 is in generated_derivatives_tree7_test.
#include "derivative_tests.hpp"

#include "tree5.hpp"
#include "tree6.hpp"

namespace {

MBGEN_TEST_HEADER(tree5, mbgen::models::tree5, "tests/models/random_tree5.urdf", );
MBGEN_TEST_HEADER(tree6, mbgen::models::tree6, "tests/models/random_tree6.urdf", );

using Trees = ::testing::Types<tree5, tree6>;
INSTANTIATE_TYPED_TEST_SUITE_P(RandomTree, GeneratedDerivatives, Trees, HeaderName);

}  // namespace
