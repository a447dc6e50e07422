#include "dynamics_derivatives.hpp"

#include "cse.hpp"
#include "differentiate.hpp"
#include "joint_frames.hpp"
#include "model_io.hpp"
#include "rnea_derivatives.hpp"

#include <fmt/format.h>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace mbgen {

using GiNaC::ex;

namespace {

std::vector<ex> as_ex(const std::vector<GiNaC::realsymbol>& symbols) { return {symbols.begin(), symbols.end()}; }

}  // namespace

InverseDynamicsPartials inverse_dynamics_partials(const SymModel& sm, const Dynamics& d, Program& program,
                                                  PartialsMethod* method) {
  InverseDynamicsPartials forward{jacobian(program, d.inverse_dynamics, as_ex(sm.q)),
                                  jacobian(program, d.inverse_dynamics, as_ex(sm.qd)), {}, {}};
  InverseDynamicsPartials world = rnea_partials_world(sm, joint_frames(sm, program), program);
  const auto flops = [&program](const InverseDynamicsPartials& p) {
    std::vector<ex> both = p.dtau_dq;
    both.insert(both.end(), p.dtau_dqd.begin(), p.dtau_dqd.end());
    return count_flops(program, both);
  };
  const bool recursion = flops(world) < flops(forward);
  if (method) *method = recursion ? PartialsMethod::kWorldRecursion : PartialsMethod::kForwardMode;
  return recursion ? world : forward;
}

ForwardDynamicsPartials forward_dynamics_partials(const SymModel& sm, const Dynamics& d,
                                                  const InverseDynamicsPartials& partials, const std::vector<ex>& tau,
                                                  Program& program) {
  const auto n = static_cast<std::size_t>(sm.dof());
  const auto solve = [&](const std::vector<ex>& mass_matrix, const std::vector<ex>& bias) {
    ForwardDynamicsPartials r{LtdlFactor(sm, mass_matrix, program), {}, {}, {}, {}};
    std::vector<ex> b(n);
    for (std::size_t k = 0; k < n; ++k) b[k] = tau[k] - bias[k];
    r.qdd = r.factor.solve(b, program);

    // the partials of tau at qdd = FD(q, qd, tau)
    GiNaC::exmap at_solution;
    for (std::size_t k = 0; k < n; ++k) at_solution[sm.qdd[k]] = r.qdd[k];
    std::vector<ex> both = partials.dtau_dq;
    both.insert(both.end(), partials.dtau_dqd.begin(), partials.dtau_dqd.end());
    both = substitute(program, both, at_solution);
    r.dtau_dq.assign(both.begin(), both.begin() + static_cast<std::ptrdiff_t>(n * n));
    r.dtau_dqd.assign(both.begin() + static_cast<std::ptrdiff_t>(n * n), both.end());
    r.inverse = r.factor.inverse(program);
    return r;
  };
  const auto flops = [&program](const ForwardDynamicsPartials& r) {
    std::vector<ex> all = r.qdd;
    for (const std::vector<ex>* v : {&r.dtau_dq, &r.dtau_dqd, &r.inverse, &r.factor.pivot()})
      all.insert(all.end(), v->begin(), v->end());
    return count_flops(program, all);
  };
  ForwardDynamicsPartials own = solve(d.mass_matrix, d.bias);
  if (partials.mass_matrix.empty()) return own;
  ForwardDynamicsPartials shared = solve(partials.mass_matrix, partials.bias);
  return flops(shared) < flops(own) ? shared : own;
}

std::vector<std::size_t> moving_bodies(const Model& model) {
  const std::vector<bool> moves = moving_body_mask(model);
  std::vector<std::size_t> r;
  for (std::size_t b = 0; b < moves.size(); ++b)
    if (moves[b]) r.push_back(b);
  return r;
}

ParameterInverseDynamics parameter_inverse_dynamics(const SymModel& sm, Program& program) {
  const Model& model = sm.model();
  ParameterInverseDynamics r;
  r.bodies = moving_bodies(model);
  const std::vector<OriginInertia> own = origin_inertia(sm);

  // every moving body's (m, h, I_O) as symbols, the others without mass
  std::vector<OriginInertia> bodies(model.bodies.size(), OriginInertia{ex(0), sym::zero3(), {sym::zero3(), sym::zero3(), sym::zero3()}});
  for (const std::size_t b : r.bodies) {
    std::vector<ex> s;
    for (int k = 0; k < kParametersPerBody; ++k) {
      r.pi.emplace_back(fmt::format("pi[{}]", r.pi.size()));
      s.push_back(r.pi.back());
    }
    bodies[b] = {s[0], {s[1], s[2], s[3]}, {{{s[4], s[5], s[6]}, {s[5], s[7], s[8]}, {s[6], s[8], s[9]}}}};
    const OriginInertia& o = own[b];
    r.pi_values.insert(r.pi_values.end(), {o.mass, o.first_moment[0], o.first_moment[1], o.first_moment[2], o.inertia[0][0],
                                           o.inertia[0][1], o.inertia[0][2], o.inertia[1][1], o.inertia[1][2], o.inertia[2][2]});
  }
  r.tau = newton_euler(sm, joint_frames(sm, program), program, true, true, true, &bodies);
  return r;
}

std::vector<ex> inertial_regressor(const ParameterInverseDynamics& id, Program& program) {
  const std::vector<ex> symbols(id.pi.begin(), id.pi.end());
  std::vector<ex> y = jacobian(program, id.tau, symbols);

  // tau is linear in the parameters, so no entry of Y may read them
  GiNaC::exset parameters(symbols.begin(), symbols.end());
  const std::vector<bool> needed = program.needed_by(y);
  const auto reads_parameter = [&](const ex& e) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (parameters.count(*it)) return true;
    return false;
  };
  bool linear = true;
  for (std::size_t i = 0; i < needed.size(); ++i)
    if (needed[i] && reads_parameter(program.temps()[i].definition)) linear = false;
  for (const ex& e : y) linear = linear && !reads_parameter(e);
  if (!linear) throw std::logic_error("inertial_regressor: the Newton-Euler pass is not linear in the body parameters");
  return y;
}

InverseDynamicsDirectional inverse_dynamics_directional(const SymModel& sm, const Dynamics& d, Program& program) {
  InverseDynamicsDirectional r;
  std::vector<std::pair<ex, ex>> seeds;
  for (std::size_t k = 0; k < sm.q.size(); ++k) {
    r.dq.emplace_back(fmt::format("dq[{}]", k));
    r.dqd.emplace_back(fmt::format("dqd[{}]", k));
  }
  for (std::size_t k = 0; k < sm.q.size(); ++k) seeds.emplace_back(sm.q[k], r.dq[k]);
  for (std::size_t k = 0; k < sm.q.size(); ++k) seeds.emplace_back(sm.qd[k], r.dqd[k]);
  r.dtau = directional_derivative(program, d.inverse_dynamics, seeds);
  return r;
}

DerivativeForm derivative_form(const Model& model, long inverse_dynamics_flops) {
  return static_cast<long>(model.dof()) * inverse_dynamics_flops <= kMaxUnrolledDerivativeWork ? DerivativeForm::kUnrolled
                                                                                            : DerivativeForm::kLoop;
}

}  // namespace mbgen
