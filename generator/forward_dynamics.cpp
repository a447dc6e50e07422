#include "forward_dynamics.hpp"

#include <map>
#include <utility>

namespace mbgen {

using GiNaC::ex;

ForwardDynamicsSolve ltdl_forward_dynamics(const SymModel& sm, const std::vector<ex>& mass_matrix,
                                           const std::vector<ex>& bias, const std::vector<ex>& tau,
                                           Program& program) {
  const Model& model = sm.model();
  const auto n = static_cast<std::size_t>(sm.dof());

  // coordinates in joint order (parents first), and each one's ancestor and descendant coordinates
  std::vector<std::size_t> order;
  for (const Joint& joint : model.joints)
    if (joint.coordinate >= 0) order.push_back(static_cast<std::size_t>(joint.coordinate));
  std::vector<std::vector<std::size_t>> ancestors(n), descendants(n);
  for (std::size_t k = 0; k < n; ++k) {
    auto jj = static_cast<std::size_t>(model.coordinates[k]);
    for (auto p = static_cast<std::size_t>(model.joints[jj].parent); p != 0;
         p = static_cast<std::size_t>(model.joints[jj].parent)) {
      jj = static_cast<std::size_t>(model.bodies[p].parent_joint);
      if (model.joints[jj].coordinate < 0) continue;
      const auto i = static_cast<std::size_t>(model.joints[jj].coordinate);
      ancestors[k].push_back(i);
      descendants[i].push_back(k);
    }
  }

  // factor, from the leaves up: U(k, i) = L(k, i) D_k for i an ancestor of k
  std::map<std::pair<std::size_t, std::size_t>, ex> u, l;
  std::vector<ex> d(n), inv_d(n);
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const std::size_t k = *it;
    ex dk = mass_matrix[k * n + k];
    for (const std::size_t m : descendants[k]) dk -= u.at({m, k}) * l.at({m, k});
    d[k] = program.let(dk);
    inv_d[k] = program.let(GiNaC::pow(d[k], -1));
    for (const std::size_t i : ancestors[k]) {
      ex uki = mass_matrix[k * n + i];
      for (const std::size_t m : descendants[k]) uki -= u.at({m, k}) * l.at({m, i});
      u[{k, i}] = program.let(uki);
      l[{k, i}] = program.let(u.at({k, i}) * inv_d[k]);
    }
  }

  // L^T y = tau - h from the leaves up, then L qdd = D^-1 y from the root down
  std::vector<ex> y(n), qdd(n);
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const std::size_t k = *it;
    ex yk = tau[k] - bias[k];
    for (const std::size_t m : descendants[k]) yk -= l.at({m, k}) * y[m];
    y[k] = program.let(yk);
  }
  for (const std::size_t k : order) {
    ex x = y[k] * inv_d[k];
    for (const std::size_t i : ancestors[k]) x -= l.at({k, i}) * qdd[i];
    qdd[k] = program.let(x);
  }
  return {qdd, d};
}

}  // namespace mbgen
