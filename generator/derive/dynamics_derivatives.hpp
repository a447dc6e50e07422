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
  /// M(q) (row-major n*n) and the bias V + G = tau(q, qd, 0) from the partials' own
  /// quantities, where the method has them for a few more operations (the world
  /// recursion: S_j^T I^C_k S_k and the composite forces); empty otherwise
  std::vector<GiNaC::ex> mass_matrix = {};
  std::vector<GiNaC::ex> bias = {};
};

/// How inverse_dynamics_partials derived them.
enum class PartialsMethod {
  kForwardMode,     ///< forward-mode differentiation of the Newton-Euler program
  kWorldRecursion,  ///< the analytical recursion in world axes (rnea_derivatives.hpp)
};

/// \brief The partials by whichever of the two methods emits fewer floating-point
/// operations for this model (forward mode on planar models such as chinup14, the
/// recursion on 3D arms); ties go to forward mode. Both are in `program` afterwards.
/// \param method: receives the method chosen, if not null
InverseDynamicsPartials inverse_dynamics_partials(const SymModel& model, const Dynamics& dynamics, Program& program,
                                                  PartialsMethod* method = nullptr);

/// \brief The directional derivative of tau(q, qd, qdd) along (dq, dqd):
/// \f$\dot\tau = (\partial\tau/\partial q)\,dq + (\partial\tau/\partial\dot q)\,dqd\f$, one forward sweep
/// (about three times the inverse dynamics), over the direction symbols dq[k], dqd[k].
struct InverseDynamicsDirectional {
  std::vector<GiNaC::realsymbol> dq, dqd;  ///< n each
  std::vector<GiNaC::ex> dtau;             ///< n
};

InverseDynamicsDirectional inverse_dynamics_directional(const SymModel& model, const Dynamics& dynamics,
                                                        Program& program);

/// How the derivative functions are emitted: all entries as one straight-line program,
/// or, for large trees, as loops: the derivative recursion over the tree's arrays
/// (templates/inverse_dynamics_derivatives_loop.in) and the regressor over the
/// parameters (inverse_dynamics_from_parameters), whose straight-line size grows as n
/// instead of n^2.
enum class DerivativeForm { kUnrolled, kLoop };

/// What `mbgen generate --derivatives` asks for: the form by its size, or one form for
/// every derivative function. kAuto unrolls the partials when they cost at most
/// kMaxUnrolledDerivativeFlops; kUnrolled past kMaxUnrolledDerivativeWork gets them by
/// the world recursion alone (rnea_derivatives.hpp), straight-line, which g++ needs
/// minutes for on large trees (a 36-dof tree's 58 600 flops: 240 s and 1.6 GB at -O2 on
/// a loaded 2-core machine).
enum class DerivativeChoice { kAuto, kUnrolled, kLoop };

/// Largest straight-line partials (flops of d tau / dq and d tau / dqd together) that
/// kAuto unrolls. Measured at -O2 (g++ 12, 2-core machine): random 3D chains' unrolled
/// inverse_dynamics_derivatives of 16 200, 22 700 and 31 500 flops (12, 16, 20 dof)
/// compile in 8.2, 11.8 and 19.2 s and run as fast as the loop form (4.3-5.1 against
/// 4.6-5.0 us at 12 dof, 7.9-10.3 against 9.9-12.7 us at 20), while where the model's
/// zeros make the unrolled program small it is far faster: chinup14 2 200 flops,
/// arm7 7 700 (1.5 against 1.9 us on a random 7-dof tree), the 32-dof planar chain 11 700.
inline constexpr long kMaxUnrolledDerivativeFlops = 12000;

/// Largest n times the inverse dynamics' flops for which forward-mode differentiation
/// is tried (and the partials derived for kAuto's choice) and the regressor unrolled.
/// Forward mode costs a few times n/2 inverse dynamics (chinup14: 9x at 14 dof, 3 500;
/// the 32-dof planar chain: 30x, 30 700; a 7-dof 3D arm: 8x, 16 400), the regressor's
/// loop one inverse_dynamics_from_parameters per column. A random 3D tree of 28 dof
/// (215 000) is past it, where forward mode reaches 140 000 operations (44 dof: 240 000;
/// past the temporaries limit at 64).
inline constexpr long kMaxUnrolledDerivativeWork = 60000;

/// kUnrolled when n * inverse_dynamics_flops <= kMaxUnrolledDerivativeWork, else kLoop.
DerivativeForm derivative_form(const Model& model, long inverse_dynamics_flops);

/// What the forward dynamics' derivatives are computed from, at qdd = FD(q, qd, tau):
/// differentiating \f$\tau(q, \dot q, \ddot q(q, \dot q, \tau)) = \tau\f$ gives
/// \f$\partial\ddot q/\partial x = -M^{-1}\,\partial\tau/\partial x\f$ for x = q, qd and
/// \f$\partial\ddot q/\partial\tau = M^{-1}\f$, so one factorisation of M serves the
/// forward dynamics, M^-1 and 2n solves (the emitted code does them as row operations on
/// all 2n columns at once).
struct ForwardDynamicsPartials {
  LtdlFactor factor;                ///< M = L^T D L
  std::vector<GiNaC::ex> qdd;       ///< n
  std::vector<GiNaC::ex> dtau_dq;   ///< the partials of tau at qdd = FD, row-major n*n
  std::vector<GiNaC::ex> dtau_dqd;
  std::vector<GiNaC::ex> inverse;   ///< M^-1 from the factor (LtdlFactor::inverse), row-major n*n
};

/// \brief The forward dynamics' partials from one factorisation of M: of the dynamics' M and
/// V + G, or of the partials' own (InverseDynamicsPartials::mass_matrix, bias), whichever
/// program costs fewer operations with the partials it shares them with.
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

/// tau(q, qd, qdd; pi): the Newton-Euler pass with the moving bodies' inertial parameters
/// as the input symbols pi[c], linear in them.
struct ParameterInverseDynamics {
  std::vector<std::size_t> bodies;     ///< the moving bodies, in model order: parameter block k is bodies[k]
  std::vector<GiNaC::realsymbol> pi;   ///< 10 bodies.size()
  std::vector<GiNaC::ex> tau;          ///< n
  std::vector<GiNaC::ex> pi_values;    ///< the model's parameters (numbers or parameter symbols)
};

ParameterInverseDynamics parameter_inverse_dynamics(const SymModel& model, Program& program);

/// \brief The regressor Y = d tau / d pi of parameter_inverse_dynamics, row-major
/// n * (10 moving bodies); free of pi, since tau is linear in it (checked).
std::vector<GiNaC::ex> inertial_regressor(const ParameterInverseDynamics& id, Program& program);

}  // namespace mbgen
