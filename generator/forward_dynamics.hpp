// Forward dynamics as a straight-line program: M qdd = tau - (V + G) solved by
// an L^T D L factorisation of M that follows the tree (Featherstone, Rigid Body
// Dynamics Algorithms, sec. 6.5): with parents before children there is no
// fill-in, and the entries of L are non-zero only where M's are.
#pragma once

#include "program.hpp"
#include "sym_model.hpp"

#include <vector>

namespace mbgen {

struct ForwardDynamicsSolve {
  std::vector<GiNaC::ex> qdd;    ///< n
  std::vector<GiNaC::ex> pivot;  ///< D of M = L^T D L, n: all positive iff M is positive definite
};

/// \brief Joint accelerations from a mass matrix and bias forces, without pivoting.
/// \param model: symbolic model (gives the tree over the coordinates)
/// \param mass_matrix: M, row-major n*n, zero where neither coordinate is an ancestor of the other
/// \param bias: V + G, n
/// \param tau: joint forces, n
/// \param program: receives the temporaries
/// With L unit lower triangular (\f$L_{ki} \ne 0\f$ only for i an ancestor of k), from the leaves up:
/// \f$U_{ki} = M_{ki} - \sum_{m \succ k} U_{mk} L_{mi}\f$, \f$D_k = M_{kk} - \sum_{m \succ k} U_{mk} L_{mk}\f$,
/// \f$L_{ki} = U_{ki} / D_k\f$ (\f$m \succ k\f$: the descendants of k); then
/// \f$L^T y = \tau - h\f$, \f$L \ddot q = D^{-1} y\f$.
/// \return qdd and the pivots D; n divisions, no square roots
ForwardDynamicsSolve ltdl_forward_dynamics(const SymModel& model, const std::vector<GiNaC::ex>& mass_matrix,
                                           const std::vector<GiNaC::ex>& bias, const std::vector<GiNaC::ex>& tau,
                                           Program& program);

}  // namespace mbgen
