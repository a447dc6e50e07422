// Forward-mode differentiation of a straight-line program. Each temporary
// t_i = f_i(s_1, ..., s_k) that the outputs need is visited once in program
// order, and its derivative by every x_j follows from the chain rule over the
// symbols f_i reads directly,
//   dt_i/dx_j = sum_s (df_i/ds) ds/dx_j,
// where ds/dx_j is 1 or 0 for an input and the derivative found earlier for a
// temporary. Every non-trivial derivative is bound with Program::let, so the
// Jacobian shares subexpressions exactly as the program does; a temporary that
// does not depend on x_j has a structurally zero derivative and adds nothing.
#pragma once

#include "program.hpp"

#include <ginac/ginac.h>

#include <utility>
#include <vector>

namespace mbgen {

/// \brief Jacobian of `outputs` with respect to the input symbols `wrt`, as
/// expressions over the temporaries of `program` (which it extends).
/// \f$J_{ij} = \partial y_i / \partial x_j\f$, every temporary expanded by the chain rule.
/// \param program: the program the outputs are expressed over; derivative temporaries are appended
/// \param outputs: y, expressions over inputs and temporaries of `program`, m
/// \param wrt: x, input symbols (q, qd, qdd, tau or parameters), never temporaries, n
/// \return J, row-major m*n; an entry is exactly 0 where y_i does not depend on x_j
/// \throw std::invalid_argument if an entry of `wrt` is not a symbol, is a temporary or is repeated
std::vector<GiNaC::ex> jacobian(Program& program, const std::vector<GiNaC::ex>& outputs,
                                const std::vector<GiNaC::ex>& wrt);

/// \brief Directional derivative \f$\dot y = \sum_i (\partial y/\partial x_i)\,\dot x_i\f$ (one
/// forward-mode sweep), with the input rates \f$\dot x_i\f$ given as expressions (e.g. the
/// symbols of a direction argument).
/// \param seeds: (input symbol x_i, its rate), each input once; inputs not listed have rate 0
/// \return ydot, one entry per output, over the temporaries of `program` and the seeds
std::vector<GiNaC::ex> directional_derivative(Program& program, const std::vector<GiNaC::ex>& outputs,
                                              const std::vector<std::pair<GiNaC::ex, GiNaC::ex>>& seeds);

}  // namespace mbgen
