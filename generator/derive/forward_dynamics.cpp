#include "forward_dynamics.hpp"

#include <fmt/format.h>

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

CoordinateTree coordinate_tree(const Model& model) {
  CoordinateTree tree;
  std::vector<int> position(model.coordinates.size(), -1);
  for (const Joint& joint : model.joints) {
    if (joint.coordinate < 0) continue;
    // the nearest movable joint above this one, through fixed joints
    int parent = -1;
    for (int b = joint.parent; b != 0 && parent < 0;) {
      const Joint& up = model.joints[static_cast<std::size_t>(model.bodies[static_cast<std::size_t>(b)].parent_joint)];
      if (up.coordinate >= 0) parent = position[static_cast<std::size_t>(up.coordinate)];
      b = up.parent;
    }
    position[static_cast<std::size_t>(joint.coordinate)] = static_cast<int>(tree.coordinate.size());
    tree.coordinate.push_back(joint.coordinate);
    tree.parent.push_back(parent);
  }
  for (std::size_t i = 0; i < tree.parent.size(); ++i) {
    tree.row_start.push_back(static_cast<int>(tree.row.size()));
    for (int j = static_cast<int>(i); j >= 0; j = tree.parent[static_cast<std::size_t>(j)]) tree.row.push_back(j);
  }
  tree.row_start.push_back(static_cast<int>(tree.row.size()));
  return tree;
}

namespace {

// number of ancestor coordinates of each tree position
std::vector<long> depths(const CoordinateTree& tree) {
  std::vector<long> depth;
  for (const int p : tree.parent) depth.push_back(p < 0 ? 0 : depth[static_cast<std::size_t>(p)] + 1);
  return depth;
}

}  // namespace

long ltdl_update_count(const CoordinateTree& tree) {
  const std::vector<long> depth = depths(tree);
  long count = 0;
  for (std::size_t k = 0; k < tree.parent.size(); ++k)
    for (int i = tree.parent[k]; i >= 0; i = tree.parent[static_cast<std::size_t>(i)])
      count += 1 + depth[static_cast<std::size_t>(i)];
  return count;
}

ForwardDynamicsForm forward_dynamics_form(const Model& model) {
  return ltdl_update_count(coordinate_tree(model)) <= kMaxUnrolledUpdates ? ForwardDynamicsForm::kUnrolled
                                                                           : ForwardDynamicsForm::kLoop;
}

OpCount ltdl_loop_ops(const CoordinateTree& tree) {
  const auto n = static_cast<long>(tree.parent.size());
  long pairs = 0;
  for (const long d : depths(tree)) pairs += d;
  const long updates = ltdl_update_count(tree);
  OpCount ops;
  ops.divs = n;
  ops.muls = pairs + updates + 2 * pairs + n;
  ops.adds = updates + n + 2 * pairs;
  return ops;
}

std::vector<Output> ltdl_loop_inputs(const CoordinateTree& tree, const std::vector<ex>& mass_matrix,
                                     const std::vector<ex>& bias) {
  const std::size_t n = tree.parent.size();
  std::vector<Output> outputs;
  for (std::size_t a = 0; a < n; ++a) {
    const auto row = static_cast<std::size_t>(tree.coordinate[a]);
    for (auto t = static_cast<std::size_t>(tree.row_start[a]); t < static_cast<std::size_t>(tree.row_start[a + 1]); ++t) {
      const auto col = static_cast<std::size_t>(tree.coordinate[static_cast<std::size_t>(tree.row[t])]);
      outputs.push_back({fmt::format("m[{}]", t), mass_matrix[row * n + col]});
    }
  }
  for (std::size_t a = 0; a < n; ++a)
    outputs.push_back({fmt::format("h[{}]", a), bias[static_cast<std::size_t>(tree.coordinate[a])]});
  return outputs;
}

}  // namespace mbgen
