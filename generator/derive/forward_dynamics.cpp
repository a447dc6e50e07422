#include "forward_dynamics.hpp"

#include <fmt/format.h>

#include <map>
#include <utility>

namespace mbgen {

using GiNaC::ex;

LtdlFactor::LtdlFactor(const SymModel& sm, const std::vector<ex>& mass_matrix, Program& program)
    : n_(static_cast<std::size_t>(sm.dof())), ancestors_(n_), descendants_(n_), d_(n_), inv_d_(n_) {
  const Model& model = sm.model();
  const std::size_t n = n_;
  // coordinates in joint order (parents first), and each one's ancestor and descendant coordinates
  for (const Joint& joint : model.joints)
    if (joint.coordinate >= 0) order_.push_back(static_cast<std::size_t>(joint.coordinate));
  for (std::size_t k = 0; k < n; ++k) {
    auto jj = static_cast<std::size_t>(model.coordinates[k]);
    for (auto p = static_cast<std::size_t>(model.joints[jj].parent); p != 0;
         p = static_cast<std::size_t>(model.joints[jj].parent)) {
      jj = static_cast<std::size_t>(model.bodies[p].parent_joint);
      if (model.joints[jj].coordinate < 0) continue;
      const auto i = static_cast<std::size_t>(model.joints[jj].coordinate);
      ancestors_[k].push_back(i);
      descendants_[i].push_back(k);
    }
  }

  // factor, from the leaves up: U(k, i) = L(k, i) D_k for i an ancestor of k
  std::map<std::pair<std::size_t, std::size_t>, ex> u;
  for (auto it = order_.rbegin(); it != order_.rend(); ++it) {
    const std::size_t k = *it;
    ex dk = mass_matrix[k * n + k];
    for (const std::size_t m : descendants_[k]) dk -= u.at({m, k}) * l_.at({m, k});
    d_[k] = program.let(dk);
    inv_d_[k] = program.let(GiNaC::pow(d_[k], -1));
    for (const std::size_t i : ancestors_[k]) {
      ex uki = mass_matrix[k * n + i];
      for (const std::size_t m : descendants_[k]) uki -= u.at({m, k}) * l_.at({m, i});
      u[{k, i}] = program.let(uki);
      l_[{k, i}] = program.let(u.at({k, i}) * inv_d_[k]);
    }
  }
}

std::vector<ex> LtdlFactor::solve(const std::vector<ex>& b, Program& program) const {
  // L^T y = b from the leaves up, then L x = D^-1 y from the root down
  std::vector<ex> y(n_), x(n_);
  for (auto it = order_.rbegin(); it != order_.rend(); ++it) {
    const std::size_t k = *it;
    ex yk = b[k];
    for (const std::size_t m : descendants_[k])
      if (!y[m].is_zero()) yk -= l_.at({m, k}) * y[m];
    y[k] = program.let(yk);
  }
  for (const std::size_t k : order_) {
    ex xk = y[k] * inv_d_[k];
    for (const std::size_t i : ancestors_[k])
      if (!x[i].is_zero()) xk -= l_.at({k, i}) * x[i];
    x[k] = program.let(xk);
  }
  return x;
}

std::vector<ex> LtdlFactor::inverse(Program& program) const {
  // Z = L^-T by columns: L^T z = e_j from j up its ancestors (nearest first), each
  // entry from the ones below it on the path
  std::vector<std::map<std::size_t, ex>> z(n_);  // z[j][a] = Z(a, j)
  for (std::size_t j = 0; j < n_; ++j) {
    z[j][j] = ex(1);
    std::vector<std::size_t> below{j};
    for (const std::size_t a : ancestors_[j]) {
      ex za = 0;
      for (const std::size_t i : below) za -= l_.at({i, a}) * z[j].at(i);
      z[j][a] = program.let(za);
      below.push_back(a);
    }
  }
  std::vector<ex> inv(n_ * n_, ex(0));
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t j = i; j < n_; ++j) {
      ex sum = 0;
      for (const auto& [a, zai] : z[i]) {
        const auto it = z[j].find(a);
        if (it != z[j].end()) sum += zai * inv_d_[a] * it->second;
      }
      inv[i * n_ + j] = inv[j * n_ + i] = program.let(sum);
    }
  return inv;
}

ForwardDynamicsSolve ltdl_forward_dynamics(const SymModel& sm, const std::vector<ex>& mass_matrix,
                                           const std::vector<ex>& bias, const std::vector<ex>& tau,
                                           Program& program) {
  const LtdlFactor factor(sm, mass_matrix, program);
  std::vector<ex> b;
  for (std::size_t k = 0; k < tau.size(); ++k) b.push_back(tau[k] - bias[k]);
  return {factor.solve(b, program), factor.pivot()};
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
