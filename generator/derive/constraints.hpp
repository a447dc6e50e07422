// Symbolic constraint terms of a ConstraintSet on any model: Phi(q, t), its
// Jacobian B = dPhi/dq, the velocity-product term Bdot qd, and the time
// derivatives Phi_t, Phi_tt, built from the symbolic world kinematics
// (kinematics.hpp) and bound into a Program for emission. Conventions as in
// runtime/mbgen/constraint_set.hpp: for a velocity row B(q) qd = beta(t), Phi is 0,
// Phi_t = -beta and Phi_tt = -dbeta/dt, so that every row satisfies
// B qd + Phi_t = 0 and B qdd + Bdot qd + Phi_tt = 0.
#pragma once

#include "kinematics.hpp"
#include "program.hpp"
#include "sym_model.hpp"

#include <mbgen/constraint_set.hpp>

#include <ginac/ginac.h>

#include <vector>

namespace mbgen {

/// \brief The symbolic constraint terms, m rows.
struct SymConstraints {
  std::vector<GiNaC::ex> phi;       ///< Phi(q, t), m
  std::vector<GiNaC::ex> jacobian;  ///< B(q), m x n row-major
  std::vector<GiNaC::ex> bias;      ///< Bdot(q, qd) qd, m
  std::vector<GiNaC::ex> phi_t;     ///< dPhi/dt (t only), m
  std::vector<GiNaC::ex> phi_tt;    ///< d2Phi/dt2 (t only), m
  std::vector<bool> holonomic;      ///< per row
};

/// \brief Derives the constraint terms.
/// \param model: symbolic model (inputs q, qd)
/// \param kinematics: derive_kinematics(model, ..., KinematicsOrder::kVelocity or higher)
/// \param program: receives the temporaries
/// \param constraints: the rows (body and coordinate indices valid for the model)
/// \param t: the time symbol of the emitted functions
/// For a point P on body b at \f$x = o_b + R_b p\f$ with velocity \f$v_P = v_b + \omega_b\times(x - o_b)\f$,
/// \f$\dot J\dot q = \sum_i \dot q_i\,\tfrac{d}{dt} J_i\f$ with
/// \f$\tfrac{d}{dt}[e_i\times(x - o_i)] = (\omega_i\times e_i)\times(x - o_i) + e_i\times(v_P - v_i)\f$ (revolute)
/// and \f$\tfrac{d}{dt}e_i = \omega_i\times e_i\f$ (prismatic), \f$\omega_i, v_i\f$ of the joint's child frame.
/// \return the terms; std::invalid_argument when the kinematics has no velocities
SymConstraints derive_constraints(const SymModel& model, const Kinematics& kinematics, Program& program,
                                  const ConstraintSet& constraints, const GiNaC::realsymbol& t);

}  // namespace mbgen
