// Forward dynamics as a straight-line program: M qdd = tau - (V + G) solved by
// an L^T D L factorisation of M that follows the tree (Featherstone, Rigid Body
// Dynamics Algorithms, sec. 6.5): with parents before children there is no
// fill-in, and the entries of L are non-zero only where M's are. Large trees
// get the same factorisation as loops over packed rows of M instead
// (templates/forward_dynamics_loop.in), chosen by forward_dynamics_form.
#pragma once

#include "cse.hpp"
#include "program.hpp"
#include "sym_model.hpp"

#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace mbgen {

struct ForwardDynamicsSolve {
  std::vector<GiNaC::ex> qdd;    ///< n
  std::vector<GiNaC::ex> pivot;  ///< D of M = L^T D L, n: all positive iff M is positive definite
};

/// \brief M = L^T D L along the tree, without pivoting (L unit lower triangular,
/// \f$L_{ki} \ne 0\f$ only for i an ancestor of k). From the leaves up:
/// \f$U_{ki} = M_{ki} - \sum_{m \succ k} U_{mk} L_{mi}\f$, \f$D_k = M_{kk} - \sum_{m \succ k} U_{mk} L_{mk}\f$,
/// \f$L_{ki} = U_{ki} / D_k\f$ (\f$m \succ k\f$: the descendants of k); n divisions, no square roots.
class LtdlFactor {
 public:
  /// \param model: symbolic model (gives the tree over the coordinates)
  /// \param mass_matrix: M, row-major n*n, zero where neither coordinate is an ancestor of the other
  /// \param program: receives the temporaries
  LtdlFactor(const SymModel& model, const std::vector<GiNaC::ex>& mass_matrix, Program& program);

  /// x = M^-1 b: \f$L^T y = b\f$ from the leaves up, then \f$L x = D^{-1} y\f$ from the root
  /// down. Structural zeros of b cost nothing (a unit vector touches only its ancestors).
  /// \param b: n, coordinate order
  std::vector<GiNaC::ex> solve(const std::vector<GiNaC::ex>& b, Program& program) const;

  /// \brief M^-1 = L^-1 D^-1 L^-T, row-major n*n, coordinate order. Z = L^-T has the tree's
  /// sparsity (column j lives on j and its ancestors), so entry (i, j) is
  /// \f$\sum_a Z_{ai} D_a^{-1} Z_{aj}\f$ over the common ancestors a of i and j (and i, j
  /// themselves where one is the other's ancestor): no dense solve.
  std::vector<GiNaC::ex> inverse(Program& program) const;

  const std::vector<GiNaC::ex>& pivot() const { return d_; }
  const std::vector<GiNaC::ex>& inverse_pivot() const { return inv_d_; }
  /// \f$L_{ki}\f$ for i an ancestor coordinate of k
  const GiNaC::ex& l(std::size_t k, std::size_t i) const { return l_.at({k, i}); }

 private:
  std::size_t n_;
  std::vector<std::size_t> order_;  ///< coordinates in joint order: parents first
  std::vector<std::vector<std::size_t>> ancestors_, descendants_;
  std::vector<GiNaC::ex> d_, inv_d_;
  std::map<std::pair<std::size_t, std::size_t>, GiNaC::ex> l_;
};

/// \brief Joint accelerations from a mass matrix and bias forces: LtdlFactor of M,
/// then its solve of \f$\tau - h\f$.
/// \param model: symbolic model (gives the tree over the coordinates)
/// \param mass_matrix: M, row-major n*n
/// \param bias: V + G, n
/// \param tau: joint forces, n
/// \param program: receives the temporaries
/// \return qdd and the pivots D
ForwardDynamicsSolve ltdl_forward_dynamics(const SymModel& model, const std::vector<GiNaC::ex>& mass_matrix,
                                           const std::vector<GiNaC::ex>& bias, const std::vector<GiNaC::ex>& tau,
                                           Program& program);

/// The coordinates in tree order: joint order, so parents come before children
/// whatever the model's coordinate order is. Row i of the packed lower triangle
/// holds the entries (i, i), (i, lambda(i)), (i, lambda(lambda(i))), ...: the row of
/// an ancestor j of i is the tail of row i from j on, so the factorisation's
/// update of row j by row i is one contiguous loop.
struct CoordinateTree {
  std::vector<int> coordinate;  ///< coordinate at each tree position, n
  std::vector<int> parent;      ///< lambda: position of the nearest ancestor coordinate, -1 at the root; < own
  std::vector<int> row_start;   ///< where each packed row starts, n + 1 (the last: the packed size)
  std::vector<int> row;         ///< the packed rows' column positions: i, lambda(i), ... for each i
};

/// The tree order of the model's coordinates, lambda and the packed rows.
CoordinateTree coordinate_tree(const Model& model);

/// Multiplications in the factorisation's update M_ij -= L_ki U_kj (Featherstone, RBDA
/// table 6.3): \f$\sum_k \sum_{i \prec k} (1 + |\{j \prec i\}|)\f$ over the ancestor
/// coordinates i of k; C(n+1, 3) ~ n^3/6 for a chain of n, far less for a branched tree.
/// The unrolled solve emits about this many terms (and the generator builds as many sums).
long ltdl_update_count(const CoordinateTree& tree);

enum class ForwardDynamicsForm {
  kUnrolled,  ///< templates/forward_dynamics.in: every entry of L and D a temporary
  kLoop,      ///< templates/forward_dynamics_loop.in: M and h emitted, then the factorisation as loops
};

/// Largest ltdl_update_count emitted unrolled: C(21, 3), a chain of 20 dof. Best-of-400 time
/// per call on the benchmarks' planar chains, unrolled / loop (g++ 12, clang++ 14, -O3):
///   16 dof (680 updates):   g++ 617 / 846 ns,   clang++ 594 / 968 ns
///   20 dof (1330 updates):  g++ 1689 / 1278 ns, clang++ 899 / 1476 ns
///   22 dof (1771 updates):  g++ 2073 / 1516 ns, clang++ 2077 / 1647 ns
///   24 dof (2300 updates):  g++ 2526 / 1801 ns, clang++ 2612 / 2014 ns
///   32 dof (5456 updates):  g++ 4916 / 3264 ns, clang++ 4963 / 4226 ns
/// The compilers disagree at 20; from 22 on the loop is faster with both, and its
/// generation time and header size no longer grow as n^3 (chain64's header: 1.07 MB -> 0.23 MB).
inline constexpr long kMaxUnrolledUpdates = 1330;

/// kUnrolled when ltdl_update_count(coordinate_tree(model)) <= kMaxUnrolledUpdates, else kLoop.
ForwardDynamicsForm forward_dynamics_form(const Model& model);

/// Exact arithmetic of the loops in templates/forward_dynamics_loop.in for this tree
/// (with A = the number of (k, ancestor i) pairs and U = ltdl_update_count): n div
/// (D^-1), A + U mul and U add (factorisation), n add (tau - h), 2A mul and 2A add (the
/// two triangular solves), n mul (D^-1 y).
OpCount ltdl_loop_ops(const CoordinateTree& tree);

/// What the loop form's straight-line body computes, in tree order: "m[t]" = M(a, row[t])
/// for t from row_start[a] to row_start[a + 1] (zeros too: the loops read every entry),
/// and "h[a]".
/// \param mass_matrix: M, row-major n*n in coordinate order
/// \param bias: V + G, n, coordinate order
std::vector<Output> ltdl_loop_inputs(const CoordinateTree& tree, const std::vector<GiNaC::ex>& mass_matrix,
                                     const std::vector<GiNaC::ex>& bias);

}  // namespace mbgen
