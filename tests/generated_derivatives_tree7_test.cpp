// The emitted derivatives of the random 3D tree tests/models/random_tree7.urdf
// (random-urdf.py: prismatic and fixed joints, branches, shuffled document order),
// generated at build time with numeric and with symbolic parameters, against central
// differences and AutoDiff of the same header (derivative_tests.hpp).
#include "derivative_tests.hpp"

#include "tree7.hpp"
#include "tree7_sym.hpp"

namespace {

const auto& tree7_sym_parameters() {
  static const auto p = mbgen::models::tree7_sym::default_parameters();
  return p;
}

MBGEN_TEST_HEADER(tree7, mbgen::models::tree7, "tests/models/random_tree7.urdf", );
MBGEN_TEST_HEADER(tree7_sym, mbgen::models::tree7_sym, "tests/models/random_tree7.urdf", , tree7_sym_parameters());

using Trees = ::testing::Types<tree7, tree7_sym>;
INSTANTIATE_TYPED_TEST_SUITE_P(RandomTree, GeneratedDerivatives, Trees, HeaderName);

}  // namespace
