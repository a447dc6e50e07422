#include "dynamics_derivatives.hpp"

#include "differentiate.hpp"
#include "joint_frames.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace mbgen {

using GiNaC::ex;

namespace {

std::vector<ex> as_ex(const std::vector<GiNaC::realsymbol>& symbols) { return {symbols.begin(), symbols.end()}; }

// column j of the row-major n x n matrix a
std::vector<ex> column(const std::vector<ex>& a, std::size_t n, std::size_t j) {
  std::vector<ex> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = a[i * n + j];
  return c;
}

}  // namespace

InverseDynamicsPartials inverse_dynamics_partials(const SymModel& sm, const Dynamics& d, Program& program) {
  return {jacobian(program, d.inverse_dynamics, as_ex(sm.q)), jacobian(program, d.inverse_dynamics, as_ex(sm.qd))};
}

ForwardDynamicsPartials forward_dynamics_partials(const SymModel& sm, const Dynamics& d,
                                                  const InverseDynamicsPartials& partials, const std::vector<ex>& tau,
                                                  Program& program) {
  const auto n = static_cast<std::size_t>(sm.dof());
  const LtdlFactor factor(sm, d.mass_matrix, program);
  std::vector<ex> b(n);
  for (std::size_t k = 0; k < n; ++k) b[k] = tau[k] - d.bias[k];
  ForwardDynamicsPartials r;
  r.qdd = factor.solve(b, program);
  r.pivot = factor.pivot();

  // the partials of tau at qdd = FD(q, qd, tau)
  GiNaC::exmap at_solution;
  for (std::size_t k = 0; k < n; ++k) at_solution[sm.qdd[k]] = r.qdd[k];
  std::vector<ex> both = partials.dtau_dq;
  both.insert(both.end(), partials.dtau_dqd.begin(), partials.dtau_dqd.end());
  both = substitute(program, both, at_solution);

  r.dqdd_dq.assign(n * n, ex(0));
  r.dqdd_dqd.assign(n * n, ex(0));
  r.dqdd_dtau.assign(n * n, ex(0));
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<ex> dq = column(both, n, j), dqd = column(std::vector<ex>(both.begin() + static_cast<long>(n * n), both.end()), n, j);
    std::vector<ex> unit(n, ex(0));
    unit[j] = 1;
    for (ex& e : dq) e = -e;
    for (ex& e : dqd) e = -e;
    const std::vector<ex> xq = factor.solve(dq, program), xqd = factor.solve(dqd, program), xt = factor.solve(unit, program);
    for (std::size_t i = 0; i < n; ++i) {
      r.dqdd_dq[i * n + j] = xq[i];
      r.dqdd_dqd[i * n + j] = xqd[i];
      r.dqdd_dtau[i * n + j] = xt[i];
    }
  }
  return r;
}

std::vector<std::size_t> moving_bodies(const Model& model) {
  std::vector<bool> moves(model.bodies.size(), false);
  // joints come parents first: a body moves if its joint is movable or its parent moves
  for (const Joint& joint : model.joints)
    moves[static_cast<std::size_t>(joint.child)] = joint.coordinate >= 0 || moves[static_cast<std::size_t>(joint.parent)];
  std::vector<std::size_t> r;
  for (std::size_t b = 0; b < moves.size(); ++b)
    if (moves[b]) r.push_back(b);
  return r;
}

InertialRegressor inertial_regressor(const SymModel& sm, Program& program) {
  const Model& model = sm.model();
  InertialRegressor r;
  r.bodies = moving_bodies(model);
  const std::vector<OriginInertia> own = origin_inertia(sm);

  // every moving body's (m, h, I_O) as symbols, the others without mass
  std::vector<OriginInertia> bodies(model.bodies.size(), OriginInertia{ex(0), sym::zero3(), {sym::zero3(), sym::zero3(), sym::zero3()}});
  std::vector<ex> symbols;
  for (const std::size_t b : r.bodies) {
    std::vector<ex> s;
    for (int k = 0; k < kParametersPerBody; ++k) s.push_back(GiNaC::realsymbol(fmt::format("pi_{}_{}", b, k)));
    bodies[b] = {s[0], {s[1], s[2], s[3]}, {{{s[4], s[5], s[6]}, {s[5], s[7], s[8]}, {s[6], s[8], s[9]}}}};
    symbols.insert(symbols.end(), s.begin(), s.end());
    const OriginInertia& o = own[b];
    r.pi.insert(r.pi.end(), {o.mass, o.first_moment[0], o.first_moment[1], o.first_moment[2], o.inertia[0][0],
                             o.inertia[0][1], o.inertia[0][2], o.inertia[1][1], o.inertia[1][2], o.inertia[2][2]});
  }
  const std::vector<ex> tau = newton_euler(sm, joint_frames(sm, program), program, true, true, true, &bodies);
  r.y = jacobian(program, tau, symbols);

  // tau is linear in the parameters, so no entry of Y may read them
  GiNaC::exset parameters(symbols.begin(), symbols.end());
  const std::vector<bool> needed = program.needed_by(r.y);
  const auto reads_parameter = [&](const ex& e) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (parameters.count(*it)) return true;
    return false;
  };
  for (std::size_t i = 0; i < needed.size(); ++i)
    if (needed[i] && reads_parameter(program.temps()[i].definition))
      throw std::logic_error("inertial_regressor: the Newton-Euler pass is not linear in the body parameters");
  for (const ex& e : r.y)
    if (reads_parameter(e)) throw std::logic_error("inertial_regressor: the Newton-Euler pass is not linear in the body parameters");
  return r;
}

}  // namespace mbgen
