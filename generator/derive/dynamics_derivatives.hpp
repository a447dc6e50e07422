// Exact derivatives of the dynamics as straight-line programs: the partial
// derivatives of the inverse dynamics by forward-mode differentiation of the
// Newton-Euler program (differentiate.hpp), the forward dynamics' derivatives
// from them and one L^T D L factorisation, and the inertial-parameter regressor
// from a Newton-Euler pass whose body parameters are symbols.
#pragma once

#include "forward_dynamics.hpp"
#include "newton_euler.hpp"
#include "program.hpp"
#include "sym_model.hpp"

#include <ginac/ginac.h>

#include <cstddef>
#include <vector>

namespace mbgen {

/// \f$\partial\tau/\partial q\f$ and \f$\partial\tau/\partial\dot q\f$ of tau(q, qd, qdd); row-major n*n, entry
/// (i, j) = d tau_i / d x_j. \f$\partial\tau/\partial\ddot q\f$ is M(q).
struct InverseDynamicsPartials {
  std::vector<GiNaC::ex> dtau_dq;
  std::vector<GiNaC::ex> dtau_dqd;
};

InverseDynamicsPartials inverse_dynamics_partials(const SymModel& model, const Dynamics& dynamics, Program& program);

/// The forward dynamics and its derivatives at qdd = FD(q, qd, tau); row-major n*n.
struct ForwardDynamicsPartials {
  std::vector<GiNaC::ex> qdd;        ///< n
  std::vector<GiNaC::ex> dqdd_dq;    ///< \f$-M^{-1}\,\partial\tau/\partial q\f$ at qdd = FD
  std::vector<GiNaC::ex> dqdd_dqd;   ///< \f$-M^{-1}\,\partial\tau/\partial\dot q\f$ at qdd = FD
  std::vector<GiNaC::ex> dqdd_dtau;  ///< \f$M^{-1}\f$
  std::vector<GiNaC::ex> pivot;      ///< D of M = L^T D L, n
};

/// \brief Differentiating \f$\tau(q, \dot q, \ddot q(q, \dot q, \tau)) = \tau\f$ gives
/// \f$\partial\ddot q/\partial x = -M^{-1}\,\partial\tau/\partial x\f$ for x = q, qd and
/// \f$\partial\ddot q/\partial\tau = M^{-1}\f$: one factorisation of M and 3n solves of it
/// (the unit columns of the last touch only their ancestors).
/// \param partials: of the inverse dynamics, over the symbols model.qdd (replaced by the solve)
/// \param tau: the joint-force symbols, n
ForwardDynamicsPartials forward_dynamics_partials(const SymModel& model, const Dynamics& dynamics,
                                                  const InverseDynamicsPartials& partials,
                                                  const std::vector<GiNaC::ex>& tau, Program& program);

/// Bodies that move: those with a movable joint between them and the fixed root
/// (the root, and bodies welded to it through fixed joints, do not).
std::vector<std::size_t> moving_bodies(const Model& model);

/// Parameters per body in the regressor, in this order: m, m c_x, m c_y, m c_z, I_xx,
/// I_xy, I_xz, I_yy, I_yz, I_zz, with I about the body frame origin, body axes.
inline constexpr int kParametersPerBody = 10;

/// tau = Y(q, qd, qdd) pi, with pi ten parameters per moving body.
struct InertialRegressor {
  std::vector<std::size_t> bodies;  ///< the moving bodies, in model order: column block k is bodies[k]
  std::vector<GiNaC::ex> y;         ///< Y, row-major n * (10 bodies.size())
  std::vector<GiNaC::ex> pi;        ///< the model's parameters (numbers or parameter symbols), 10 bodies.size()
};

/// \brief The regressor: the Newton-Euler pass is linear in every body's (m, h, I_O), so
/// with those as symbols its Jacobian by them is Y, free of them.
InertialRegressor inertial_regressor(const SymModel& model, Program& program);

}  // namespace mbgen
