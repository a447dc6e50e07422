// Targets of the emitted code's size (issue 8, "Benchmarks"), from the same
// operation counts the header banners print: they fail when a derivation regresses.
#include "emit_cpp.hpp"
#include "kane.hpp"
#include "newton_euler.hpp"
#include "program.hpp"
#include "sym_model.hpp"
#include "test_models.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace {

/// O(n) part allowed on top of 2 n^2 (4 flops per upper-triangle entry): per link the
/// world pose (rotation 6 flops, origin and CoM 8), the subtree's first moment and
/// inertia about the origin (~9) and its momentum for a unit joint speed (~8), measured
/// ~31 per link for n = 32, 64 (the diagonal's 2 n included); 48 leaves a margin while
/// the earlier form alone (~4 n^2) exceeds it from n = 32 on.
constexpr long kLinearFlopsPerLink = 48;

long mass_matrix_flops(const mbgen::Model& model) {
  const mbgen::SymModel sm(model, mbgen::ParamMode::kNumeric);
  mbgen::Program program;
  const std::vector<GiNaC::ex> m = mbgen::composite_rigid_body(sm, mbgen::joint_frames(sm, program), program);
  const auto n = static_cast<std::size_t>(sm.dof());
  std::vector<mbgen::Output> outputs;
  for (std::size_t i = 0; i < n * n; ++i)
    if (!m[i].is_zero()) outputs.push_back({fmt::format("M({}, {})", i / n, i % n), m[i]});
  const mbgen::OpCount ops = mbgen::emit_body(program, outputs).ops;
  return ops.adds + ops.muls + ops.divs;
}

// "M <= 2 n^2 + O(n) floating-point operations" for planar chains
TEST(OpCount, PlanarChainMassMatrixIsTwoNSquaredPlusLinear) {
  for (const int n : {2, 4, 8, 16, 32, 64}) {
    const long flops = mass_matrix_flops(mbgen::test::planar_chain(static_cast<unsigned>(n), n));
    const long bound = 2L * n * n + kLinearFlopsPerLink * n;
    EXPECT_LE(flops, bound) << "n = " << n;
    RecordProperty(fmt::format("chain{}_mass_matrix_flops", n), std::to_string(flops));
  }
}

long flops(const mbgen::Program& program, const std::vector<GiNaC::ex>& entries) {
  std::vector<mbgen::Output> outputs;
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (!entries[i].is_zero()) outputs.push_back({fmt::format("x[{}]", i), entries[i]});
  const mbgen::OpCount ops = mbgen::emit_body(program, outputs).ops;
  return ops.adds + ops.muls + ops.divs;
}

/// Kane's a, b on a planar chain: O(1) flops per entry once the subtrees' moments are
/// summed (O(n)); measured b = 4 n^2 + 51 n at n = 64 (19660), where the sum over the bodies
/// per entry (kane_equations_per_body) emitted 453k flops (1.7 n^3).
constexpr long kKaneFlopsPerEntry = 5;
constexpr long kKaneFlopsPerLink = 100;

TEST(OpCount, PlanarChainKaneMatricesAreQuadratic) {
  for (const int n : {2, 4, 8, 16, 32, 64}) {
    const mbgen::Model chain = mbgen::test::planar_chain(static_cast<unsigned>(n), n);
    const mbgen::SymModel sm(chain, mbgen::ParamMode::kNumeric);  // keeps a reference to chain
    mbgen::Program program;
    const mbgen::Kane kane = mbgen::derive_kane(sm, program);
    const long bound = kKaneFlopsPerEntry * n * n + kKaneFlopsPerLink * n;
    const long a = flops(program, kane.a), b = flops(program, kane.b);
    EXPECT_LE(a, bound) << "a, n = " << n;
    EXPECT_LE(b, bound) << "b, n = " << n;
    RecordProperty(fmt::format("chain{}_kane_a_flops", n), std::to_string(a));
    RecordProperty(fmt::format("chain{}_kane_b_flops", n), std::to_string(b));
  }
}

}  // namespace
