#include "tree_loops_kane.hpp"

#include "joint_frames.hpp"
#include "kane.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace mbgen {

std::vector<int> body_link_positions(const Model& model, const CoordinateTree& tree) {
  std::vector<int> position(tree.coordinate.size());
  for (std::size_t i = 0; i < tree.coordinate.size(); ++i)
    position[static_cast<std::size_t>(tree.coordinate[i])] = static_cast<int>(i);
  // parents come before their children in joint order
  std::vector<int> link(model.bodies.size(), -1);
  for (const Joint& joint : model.joints)
    link[static_cast<std::size_t>(joint.child)] = joint.coordinate >= 0
                                                      ? position[static_cast<std::size_t>(joint.coordinate)]
                                                      : link[static_cast<std::size_t>(joint.parent)];
  return link;
}

namespace {

// the tree positions on the path from `link` to the root, the link first
std::vector<int> path_positions(const CoordinateTree& tree, int link) {
  std::vector<int> path;
  for (int i = link; i >= 0; i = tree.parent[static_cast<std::size_t>(i)]) path.push_back(i);
  return path;
}

long hinges_on(const TreeLoopModel& tm, const std::vector<int>& path) {
  return static_cast<long>(
      std::count_if(path.begin(), path.end(), [&tm](int i) { return tm.revolute[static_cast<std::size_t>(i)]; }));
}

}  // namespace

OpCount tree_com_jacobians_ops(const TreeLoopModel& tm, const std::vector<int>& link) {
  OpCount ops;
  for (const int l : link) {
    const long hinges = hinges_on(tm, path_positions(tm.tree, l));
    ops.muls += 6 * hinges;
    ops.adds += 6 * hinges;
  }
  return ops;
}

// per position Sd = V_p x S 18 mul 12 add and V 6 and 6; per moving body v_k 6 and 6,
// m x 3 mul, m x.x 4 mul 2 add, its moments into its link's: m 1 add, h 3, m v 3 mul 3 add,
// Y 9 and 9, Theta 6 mul 15 add; 22 adds per subtree sum into a parent; per hinge tr Y 2 add,
// u 15 mul 12 add, w 9 and 6, beta 18 and 15, mu 27 and 24, nu 15 and 12; per slide u, beta
// and mu 6 mul 3 add each, w and nu 3 mul each; per position i and j = i or above it:
// b_ij 9 mul 8 add (j a hinge) or 3 mul 2 add (a slide), and for j != i b_ji 6 mul 5 add
// (a hinge) or 3 mul 2 add (a slide)
OpCount tree_kane_b_ops(const TreeLoopModel& tm, const std::vector<int>& link) {
  const CoordinateTree& tree = tm.tree;
  const auto n = static_cast<long>(tree.parent.size());
  const long hinges = static_cast<long>(std::count(tm.revolute.begin(), tm.revolute.end(), true));
  const long moving = static_cast<long>(std::count_if(link.begin(), link.end(), [](int l) { return l >= 0; }));
  const long non_roots = static_cast<long>(std::count_if(tree.parent.begin(), tree.parent.end(), [](int p) { return p >= 0; }));
  OpCount ops = tree_motion_ops(tm);
  ops.muls += 24 * n + 31 * moving + 84 * hinges + 24 * (n - hinges);
  ops.adds += 18 * n + 39 * moving + 22 * non_roots + 71 * hinges + 9 * (n - hinges);
  for (std::size_t i = 0; i < tree.parent.size(); ++i)
    for (const int j : path_positions(tree, static_cast<int>(i))) {
      const bool hinge = tm.revolute[static_cast<std::size_t>(j)], diagonal = j == static_cast<int>(i);
      ops.muls += (hinge ? 9 : 3) + (diagonal ? 0 : hinge ? 6 : 3);
      ops.adds += (hinge ? 8 : 2) + (diagonal ? 0 : hinge ? 5 : 2);
    }
  return ops;
}

// per hinge omega = omega_p + e qd 3 mul 3 add; per moving body [omega x] I into its link's
// 18 mul 18 add; 9 adds per subtree sum into a parent; per hinge G e and G^T e 18 mul 12 add,
// and per hinge j = i or above it c_ij 3 mul 2 add, for j != i c_ji 3 and 2 more
OpCount tree_kane_c_ops(const TreeLoopModel& tm, const std::vector<int>& link) {
  const CoordinateTree& tree = tm.tree;
  const long hinges = static_cast<long>(std::count(tm.revolute.begin(), tm.revolute.end(), true));
  const long moving = static_cast<long>(std::count_if(link.begin(), link.end(), [](int l) { return l >= 0; }));
  const long non_roots = static_cast<long>(std::count_if(tree.parent.begin(), tree.parent.end(), [](int p) { return p >= 0; }));
  OpCount ops;
  ops.muls = 3 * hinges + 18 * moving + 18 * hinges;
  ops.adds = 3 * hinges + 18 * moving + 9 * non_roots + 12 * hinges;
  for (std::size_t i = 0; i < tree.parent.size(); ++i) {
    if (!tm.revolute[i]) continue;
    for (const int j : path_positions(tree, static_cast<int>(i))) {
      if (!tm.revolute[static_cast<std::size_t>(j)]) continue;
      const long entries = j == static_cast<int>(i) ? 1 : 2;
      ops.muls += 3 * entries;
      ops.adds += 2 * entries;
    }
  }
  return ops;
}

KaneTreeLoops::KaneTreeLoops(const SymModel& sm, const TreeLoopModel& tm, Program& program)
    : sm_(sm), tm_(tm), program_(program), link_(body_link_positions(sm.model(), tm.tree)) {}

std::vector<Output> KaneTreeLoops::inputs(const Inputs& which) {
  const Model& model = sm_.model();
  if (!kin_) kin_ = derive_kinematics(sm_, joint_frames(sm_, program_), program_, KinematicsOrder::kPose);
  const Kinematics& kin = *kin_;
  std::vector<Output> out;
  const auto add = [&out](const std::string& lvalue, const GiNaC::ex& value) {
    if (!value.is_zero()) out.push_back({lvalue, value});
  };
  for (std::size_t i = 0; i < tm_.tree.coordinate.size(); ++i) {
    const auto joint = static_cast<std::size_t>(model.coordinates[static_cast<std::size_t>(tm_.tree.coordinate[i])]);
    const auto child = static_cast<std::size_t>(model.joints[joint].child);
    const bool hinge = tm_.revolute[i];
    for (std::size_t r = 0; r < 3; ++r) {
      if (hinge || which.slide_axes) add(fmt::format("links.axis({}, {})", r, i), kin.joint_axis[joint][r]);
      if (hinge && which.origins) add(fmt::format("links.origin({}, {})", r, i), kin.pose[child].origin[r]);
    }
  }
  constexpr std::size_t kRow[6] = {0, 0, 0, 1, 1, 2}, kCol[6] = {0, 1, 2, 1, 2, 2};
  for (std::size_t b = 1; b < model.bodies.size(); ++b) {
    if (link_[b] < 0) continue;  // welded to the root
    if (which.mass) add(fmt::format("bodies.mass[{}]", b), sm_.bodies[b].mass);
    if (which.com)
      for (std::size_t r = 0; r < 3; ++r) add(fmt::format("bodies.com({}, {})", r, b), kin.pose[b].com[r]);
    if (!which.inertia) continue;
    // kane_equations' world inertia about the centre of mass, shared with it
    const sym::Mat3 inertia = world_inertia(kin.pose[b].rotation, sm_.bodies[b].inertia, program_);
    for (std::size_t e = 0; e < 6; ++e) add(fmt::format("bodies.inertia({}, {})", e, b), inertia[kRow[e]][kCol[e]]);
  }
  return out;
}

bool KaneTreeLoops::apply(FunctionSpec& spec, LoopChoice choice) {
  const std::string& name = spec.name;
  const bool com = name == "com_jacobians", kane_b = name == "kane_b";
  if (!com && name != "angular_jacobians" && !kane_b && name != "kane_c") return false;
  if (!use_tree_loop(choice, program_, spec.values)) return false;
  const std::string& r = spec.result;
  const bool mimic = tm_.mimic;
  if (com || name == "angular_jacobians") {
    spec.template_file = "jacobians_tree.in";
    spec.extra = inputs({com, com, com, false, false});
    // the column of position i (with mimic joints the full tree's, added times its multiplier to
    // the column of the coordinate it follows: J A)
    const std::string column = fmt::format(
        mimic ? "{0}[k].col(detail::kFullSource[detail::kTreeCoordinate[i]]) +=\n"
                "          S(detail::kFullMultiplier[detail::kTreeCoordinate[i]]) *"
              : "{0}[k].col(detail::kTreeCoordinate[i]) =",
        r);
    spec.template_values = {
        {"LOCALS", com ? "  detail::TreeBodies<S> bodies;\n" : ""},
        {"LOOPS",
         com ? fmt::format(
                   "  // per body, the column of each coordinate on its path: a hinge's e x (x - o), a slide's e\n"
                   "  for (int k = 0; k < kBodies; ++k) {{\n"
                   "    const Eigen::Matrix<S, 3, 1> x = bodies.com.col(k);\n"
                   "    for (int i = detail::kTreeBodyLink[k]; i >= 0; i = detail::kTreeParent[i])\n"
                   "      {0}\n"
                   "          (detail::kTreeRevolute[i] ? detail::tree_cross<S>(links.axis.col(i), x - links.origin.col(i))\n"
                   "                                    : Eigen::Matrix<S, 3, 1>(links.axis.col(i)));\n"
                   "  }}\n",
                   column)
             : fmt::format(
                   "  // per body, the axis of each hinge on its path\n"
                   "  for (int k = 0; k < kBodies; ++k)\n"
                   "    for (int i = detail::kTreeBodyLink[k]; i >= 0; i = detail::kTreeParent[i])\n"
                   "      if (detail::kTreeRevolute[i]) {0} links.axis.col(i);\n",
                   column)}};
    spec.template_inputs = {};
    spec.template_ops = com ? tree_com_jacobians_ops(tm_, link_) : OpCount{};
    if (mimic) {  // 3 mul and 3 add per column written
      for (const int l : link_)
        for (int i = l; i >= 0; i = tm_.tree.parent[static_cast<std::size_t>(i)])
          if (com || tm_.revolute[static_cast<std::size_t>(i)]) {
            spec.template_ops.muls += 3;
            spec.template_ops.adds += 3;
          }
    }
    spec.brief += com ? "\n/// As loops over the tree (model_info.hpp, detail::kTree*): the joints' world axes and origins"
                        "\n/// and the bodies' world centres of mass straight-line."
                      : "\n/// As loops over the tree (model_info.hpp, detail::kTree*): the hinges' world axes straight-line.";
  } else {
    spec.template_file = "kane_tree.in";
    spec.extra = inputs({kane_b, kane_b, kane_b, kane_b, true});
    const std::string call = fmt::format("detail::tree_{}<S>(links, bodies, {})", name, full_rates_code(tm_, "qd"));
    spec.template_values = {
        {"LOOPS", fmt::format(mimic ? "  {} = detail::reduced_matrix<S>({});\n" : "  {} = {};\n", r, call)}};
    spec.template_inputs = {"qd"};
    spec.template_ops = kane_b ? tree_kane_b_ops(tm_, link_) : tree_kane_c_ops(tm_, link_);
    spec.template_ops += full_rates_ops(tm_);
    if (mimic) {  // A^T X A
      const auto n = static_cast<long>(tm_.tree.coordinate.size());
      spec.template_ops.muls += 2 * n * n;
      spec.template_ops.adds += n * n;
    }
    spec.brief += fmt::format(
        "\n/// As loops over the tree (model_info.hpp, detail::tree_{}): the joints' world axes{} and the"
        "\n/// bodies' world {}straight-line, the velocities and the subtrees' moments numeric.",
        name, kane_b ? " and origins" : "", kane_b ? "masses, centres of mass and inertias about them " : "inertias ");
  }
  spec.values.clear();
  return true;
}

}  // namespace mbgen
