#include "tree_loops.hpp"

#include "joint_frames.hpp"
#include "kinematics.hpp"
#include "mimic.hpp"
#include "templates.hpp"
#include "tree_loops_kane.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <utility>

namespace mbgen {

long unrolled_cost(const Program& program, const std::vector<GiNaC::ex>& values) {
  const auto entries = std::count_if(values.begin(), values.end(), [](const GiNaC::ex& e) { return !e.is_zero(); });
  return count_flops(program, values) + 5 * static_cast<long>(entries);
}

bool use_tree_loop(LoopChoice choice, const Program& program, const std::vector<GiNaC::ex>& values) {
  if (choice == LoopChoice::kUnrolled) return false;
  return choice == LoopChoice::kLoop || unrolled_cost(program, values) > kMaxUnrolledCost;
}

std::string int_list(const std::vector<int>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i % 16 ? ", " : i ? ",\n      " : "\n      ") + std::to_string(v[i]);
  return s;
}

TreeLoopModel tree_loop_model(const SymModel& sm) {
  TreeLoopModel tm{coordinate_tree(sm.model()), {}, !sm.model().mimics.empty()};
  for (const int k : tm.tree.coordinate) tm.revolute.push_back(sm.model().coordinate_joint(k).type == JointType::kRevolute);
  return tm;
}

namespace {

// code indented by `by` more
std::string indent(const std::string& code, const std::string& by) {
  std::string out;
  for (std::size_t at = 0; at < code.size();) {
    const std::size_t end = code.find('\n', at);
    out += by + code.substr(at, end - at + 1);
    at = end == std::string::npos ? code.size() : end + 1;
  }
  return out;
}

}  // namespace

std::string full_rates_code(const TreeLoopModel& tm, const std::string& rates) {
  return tm.mimic ? fmt::format("detail::full_rates<S>({})", rates) : rates + ".template cast<S>()";
}

OpCount full_rates_ops(const TreeLoopModel& tm) {
  OpCount ops;
  if (tm.mimic) ops.muls = static_cast<long>(tm.tree.coordinate.size());
  return ops;
}

std::string reduced_mass_matrix_code(const std::string& packed, const std::string& result) {
  return fmt::format(
      "  // A^T M A from the full tree's packed rows\n"
      "  {1}.setZero();\n"
      "  for (int i = 0; i < detail::kTreeDof; ++i)\n"
      "    for (int t = detail::kTreeRowStart[i]; t < detail::kTreeRowStart[i + 1]; ++t) {{\n"
      "      const int r = detail::kTreeCoordinate[i], c = detail::kTreeCoordinate[detail::kTreeRow[t]];\n"
      "      const S w = S(detail::kFullMultiplier[r] * detail::kFullMultiplier[c]) * {0}[t];\n"
      "      {1}(detail::kFullSource[r], detail::kFullSource[c]) += w;\n"
      "      if (r != c) {1}(detail::kFullSource[c], detail::kFullSource[r]) += w;\n"
      "    }}\n",
      packed, result);
}

// 2 mul per packed entry, 1 add on the diagonal (the first of each row) and 2 off it
OpCount reduced_mass_matrix_ops(const TreeLoopModel& tm) {
  const auto packed = static_cast<long>(tm.tree.row.size()), n = static_cast<long>(tm.tree.coordinate.size());
  OpCount ops;
  ops.muls = 2 * packed;
  ops.adds = 2 * packed - n;
  return ops;
}

std::string inverse_dynamics_loops(const TreeLoopModel& tm, const std::string& result, bool velocity, bool acceleration,
                                   bool gravity) {
  const std::string zero = tm.mimic ? "Eigen::Matrix<S, detail::kTreeDof, 1>::Zero()" : "Eigen::Matrix<S, kDof, 1>::Zero()";
  const std::string call = fmt::format("detail::tree_inverse_dynamics<S>(links, {}, {}, {})",
                                       velocity ? full_rates_code(tm, "qd") : zero,
                                       acceleration ? full_rates_code(tm, "qdd") : zero, gravity ? "true" : "false");
  if (!tm.mimic)
    return fmt::format("  const Eigen::Matrix<S, kDof, 1> tree = {};\n"
                       "  for (int i = 0; i < kDof; ++i) {}[detail::kTreeCoordinate[i]] = tree[i];\n",
                       call, result);
  return fmt::format("  const Eigen::Matrix<S, detail::kTreeDof, 1> tree = {};\n"
                     "  Eigen::Matrix<S, detail::kTreeDof, 1> full;\n"
                     "  for (int i = 0; i < detail::kTreeDof; ++i) full[detail::kTreeCoordinate[i]] = tree[i];\n"
                     "  {} = detail::reduced_forces<S>(full);\n",
                     call, result);
}

OpCount inverse_dynamics_loops_ops(const TreeLoopModel& tm, bool velocity, bool acceleration) {
  OpCount ops = tree_inverse_dynamics_ops(tm);
  if (!tm.mimic) return ops;
  const auto n = static_cast<long>(tm.tree.coordinate.size());
  ops.muls += n * ((velocity ? 1 : 0) + (acceleration ? 1 : 0)) + n;  // the rates, A^T
  ops.adds += n;
  return ops;
}

std::string reduced_dynamics_fill(const TreeLoopModel& tm) {
  return "  {  // M and V + G of the full tree, reduced (A^T M A, A^T h), in the order of the factor\n"
         "    Eigen::Matrix<S, detail::kTreePacked, 1> packed;\n"
         "    detail::tree_mass_matrix<S>(links, packed);\n"
         "    Eigen::Matrix<S, kDof, kDof> reduced;\n" +
         indent(reduced_mass_matrix_code("packed", "reduced"), "  ") +
         "    for (int i = 0; i < kDof; ++i)\n"
         "      for (int t = kRowStart[i]; t < kRowStart[i + 1]; ++t) m[t] = reduced(kCoordinate[i], kCoordinate[kRow[t]]);\n"
         "    Eigen::Matrix<S, kDof, 1> bias;\n" +
         indent(inverse_dynamics_loops(tm, "bias", true, false, true), "  ") +
         "    for (int i = 0; i < kDof; ++i) h[i] = bias[kCoordinate[i]];\n"
         "  }\n";
}

std::string partials_loops_call(const TreeLoopModel& tm, const std::string& links, const std::string& qdd) {
  const std::string call = fmt::format(
      "detail::inverse_dynamics_derivatives_loops<S>(\n"
      "      {0}axis, {0}origin, {0}moment, {0}inertia, {0}mass, {1}, {2})",
      links, full_rates_code(tm, "qd"), full_rates_code(tm, qdd));
  return tm.mimic ? "detail::reduced_partials<S>(" + call + ")" : call;
}

OpCount partials_loops_ops(const TreeLoopModel& tm) {
  OpCount ops = world_recursion_loop_ops(tm.tree, tm.revolute);
  if (!tm.mimic) return ops;
  const auto n = static_cast<long>(tm.tree.coordinate.size());
  ops.muls += 2 * n + 2 * (2 * n * n);  // A qd, A qdd, then A^T X A twice
  ops.adds += 2 * (n * n);
  return ops;
}

void share_partials_links(FunctionSpec& spec, const std::vector<FunctionSpec>& specs, const TreeLoopModel& tm) {
  const auto idd = std::find_if(specs.begin(), specs.end(),
                                [](const FunctionSpec& s) { return s.name == "inverse_dynamics_derivatives"; });
  if (idd == specs.end() || idd->template_file != "inverse_dynamics_derivatives_loop.in") return;
  spec.template_values["PARTIALS"] = partials_loops_call(tm, "links.", spec.result + ".qdd");
  spec.calls.clear();
  spec.template_ops += partials_loops_ops(tm);
  spec.brief += "\n/// The partials by the loops of inverse_dynamics_derivatives on the same links.";
}

OpCount reduced_dynamics_fill_ops(const TreeLoopModel& tm) {
  OpCount ops = tree_mass_matrix_ops(tm);
  ops += reduced_mass_matrix_ops(tm);
  ops += inverse_dynamics_loops_ops(tm, true, false);
  return ops;
}

std::vector<Output> world_link_inputs(const SymModel& sm, const TreeLoopModel& tm, Program& program,
                                      const std::string& prefix) {
  const Model& model = sm.model();
  const CoordinateTree& tree = tm.tree;
  const Kinematics kin = derive_kinematics(sm, joint_frames(sm, program), program, KinematicsOrder::kPose);
  const WorldInertia own = body_inertia_world(sm, kin, program);
  const std::size_t n = tree.coordinate.size();
  const std::vector<int> link = body_link_positions(model, tree);
  std::vector<GiNaC::ex> mass(n, 0);
  std::vector<sym::Vec3> moment(n, sym::zero3());
  std::vector<sym::Mat3> inertia(n, {sym::zero3(), sym::zero3(), sym::zero3()});
  for (std::size_t b = 1; b < model.bodies.size(); ++b) {
    if (link[b] < 0) continue;  // welded to the root
    const auto i = static_cast<std::size_t>(link[b]);
    mass[i] += own.mass[b];
    for (std::size_t r = 0; r < 3; ++r) {
      moment[i][r] += own.first_moment[b][r];
      for (std::size_t c = 0; c < 3; ++c) inertia[i][r][c] += own.inertia[b][r][c];
    }
  }
  std::vector<Output> out;
  const auto add = [&out, &prefix](const std::string& lvalue, const GiNaC::ex& value) {
    if (!value.is_zero()) out.push_back({prefix + lvalue, value});
  };
  constexpr std::size_t kRow[6] = {0, 0, 0, 1, 1, 2}, kCol[6] = {0, 1, 2, 1, 2, 2};
  for (std::size_t i = 0; i < n; ++i) {
    const auto joint = static_cast<std::size_t>(model.coordinates[static_cast<std::size_t>(tree.coordinate[i])]);
    const auto child = static_cast<std::size_t>(model.joints[joint].child);
    for (std::size_t r = 0; r < 3; ++r) {
      add(fmt::format("axis({}, {})", r, i), kin.joint_axis[joint][r]);
      if (tm.revolute[i]) add(fmt::format("origin({}, {})", r, i), kin.pose[child].origin[r]);
      add(fmt::format("moment({}, {})", r, i), moment[i][r]);
    }
    add(fmt::format("mass[{}]", i), mass[i]);
    for (std::size_t e = 0; e < 6; ++e) add(fmt::format("inertia({}, {})", e, i), inertia[i][kRow[e]][kCol[e]]);
  }
  return out;
}

OpCount tree_motion_ops(const TreeLoopModel& tm) {
  const long hinges = std::count(tm.revolute.begin(), tm.revolute.end(), true);
  OpCount ops;
  ops.muls = 6 * hinges;
  ops.adds = 3 * hinges;
  return ops;
}

namespace {

long non_roots(const CoordinateTree& tree) {
  return static_cast<long>(std::count_if(tree.parent.begin(), tree.parent.end(), [](int p) { return p >= 0; }));
}

}  // namespace

// per position: V_p x S 18 mul 12 add, V 6 and 6, A 12 and 12, the momenta 24 and 18, the
// force 42 and 36, tau 6 and 5; 6 adds per subtree sum into a parent
OpCount tree_inverse_dynamics_ops(const TreeLoopModel& tm) {
  const auto n = static_cast<long>(tm.tree.parent.size());
  OpCount ops = tree_motion_ops(tm);
  ops.muls += 108 * n;
  ops.adds += 89 * n + 6 * non_roots(tm.tree);
  return ops;
}

// per position I^C S 24 mul 18 add, per packed entry 6 and 5; 10 adds per composite sum
OpCount tree_mass_matrix_ops(const TreeLoopModel& tm) {
  const auto n = static_cast<long>(tm.tree.parent.size());
  const auto packed = static_cast<long>(tm.tree.row.size());
  OpCount ops = tree_motion_ops(tm);
  ops.muls += 24 * n + 6 * packed;
  ops.adds += 18 * n + 5 * packed + 10 * non_roots(tm.tree);
  return ops;
}

std::string tree_loops_block(const SymModel& sm, const std::string& tree_loops_template) {
  const TreeLoopModel tm = tree_loop_model(sm);
  std::string flags, root_acceleration;
  for (const bool r : tm.revolute) flags += std::string(flags.empty() ? "" : ", ") + (r ? "true" : "false");
  for (const GiNaC::ex& g : sm.gravity)
    root_acceleration += fmt::format("{}{}", root_acceleration.empty() ? "" : ", ",
                                     format_double(g.is_zero() ? 0.0 : -GiNaC::ex_to<GiNaC::numeric>(g.evalf()).to_double()));
  return fill_template(tree_loops_template,
                       {{"TREE_DOF", tm.mimic ? "kFullDof" : "kDof"},
                        {"PACKED", std::to_string(tm.tree.row.size())},
                        {"COORDINATES", int_list(tm.tree.coordinate)},
                        {"PARENTS", int_list(tm.tree.parent)},
                        {"REVOLUTE", flags},
                        {"ROW_STARTS", int_list(tm.tree.row_start)},
                        {"ROWS", int_list(tm.tree.row)},
                        {"ROOT_ACCELERATION", root_acceleration},
                        {"BODY_LINKS", int_list(body_link_positions(sm.model(), tm.tree))}},
                       "tree_loops.in");
}

namespace {

const char* const kLoopsNote =
    "\n/// As loops over the tree (model_info.hpp, detail::tree_*): the joints' world axes and origins and\n"
    "/// the links' inertias about the world origin straight-line, the spatial algebra numeric.";

std::string mass_matrix_loops(const TreeLoopModel& tm, const std::string& result) {
  if (tm.mimic)
    return "  Eigen::Matrix<S, detail::kTreePacked, 1> m;\n"
           "  detail::tree_mass_matrix<S>(links, m);\n" +
           reduced_mass_matrix_code("m", result);
  return fmt::format(
      "  Eigen::Matrix<S, detail::kTreePacked, 1> m;\n"
      "  detail::tree_mass_matrix<S>(links, m);\n"
      "  {0}.setZero();\n"
      "  for (int i = 0; i < kDof; ++i)\n"
      "    for (int t = detail::kTreeRowStart[i]; t < detail::kTreeRowStart[i + 1]; ++t) {{\n"
      "      const int r = detail::kTreeCoordinate[i], c = detail::kTreeCoordinate[detail::kTreeRow[t]];\n"
      "      {0}(r, c) = m[t];\n"
      "      {0}(c, r) = m[t];\n"
      "    }}\n",
      result);
}

// the straight-line inputs and the loops of forward_dynamics_loop.in or
// forward_dynamics_derivatives_loop.in: M's packed rows and V + G from the tree loops
void fill_forward_dynamics(FunctionSpec& spec, const std::vector<Output>& inputs, const TreeLoopModel& tm) {
  spec.extra = inputs;
  spec.template_values["LINKS"] = "  detail::TreeLinks<S> links;\n";
  spec.template_values["FILL"] =
      "  detail::tree_mass_matrix<S>(links, m);\n"
      "  h = detail::tree_inverse_dynamics<S>(links, qd.template cast<S>(), Eigen::Matrix<S, kDof, 1>::Zero(), true);\n";
  spec.template_ops += tree_mass_matrix_ops(tm);
  spec.template_ops += tree_inverse_dynamics_ops(tm);
  spec.brief += "\n/// M and V + G by the loops over the tree of model_info.hpp (detail::tree_*).";
}

// inverse_dynamics_from_parameters: the moving bodies' world poses straight-line, their
// parameters moved to the world origin at run time (tree_add_body: 89 mul, 75 add each),
// then the recursion
void parameter_loops(FunctionSpec& spec, const SymModel& sm, const TreeLoopModel& tm, const std::vector<Output>& links,
                     Program& program) {
  const Model& model = sm.model();
  const Kinematics kin = derive_kinematics(sm, joint_frames(sm, program), program, KinematicsOrder::kPose);
  const std::vector<int> link = body_link_positions(model, tm.tree);
  std::vector<int> moving_link;
  spec.extra.clear();
  for (const Output& o : links)  // the joints' axes and origins, not the model's inertias
    if (o.lvalue.rfind("links.axis", 0) == 0 || o.lvalue.rfind("links.origin", 0) == 0) spec.extra.push_back(o);
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    if (link[b] < 0 || b == 0) continue;  // the root and what is welded to it do not move
    const std::size_t k = moving_link.size();
    moving_link.push_back(link[b]);
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c)
        if (!kin.pose[b].rotation[r][c].is_zero())
          spec.extra.push_back({fmt::format("rotation[{}]({}, {})", k, r, c), kin.pose[b].rotation[r][c]});
      if (!kin.pose[b].origin[r].is_zero())
        spec.extra.push_back({fmt::format("position({}, {})", r, k), kin.pose[b].origin[r]});
    }
  }
  const auto bodies = static_cast<long>(moving_link.size());
  spec.template_values = {
      {"LINKS",
       "  detail::TreeLinks<S> links;\n"
       "  std::array<Eigen::Matrix<S, 3, 3>, kMovingBodyCount> rotation;\n"
       "  for (Eigen::Matrix<S, 3, 3>& r : rotation) r.setZero();\n"
       "  Eigen::Matrix<S, 3, kMovingBodyCount> position = Eigen::Matrix<S, 3, kMovingBodyCount>::Zero();\n"},
      {"LOOPS",
       fmt::format("  // the links of the moving bodies (kMovingBodies), by tree position\n"
                   "  static constexpr int kLink[kMovingBodyCount] = {{{}}};\n"
                   "  for (int k = 0; k < kMovingBodyCount; ++k)\n"
                   "    detail::tree_add_body<S>(links, kLink[k], rotation[k], position.col(k), pi, 10 * k);\n",
                   int_list(moving_link)) +
           inverse_dynamics_loops(tm, spec.result, true, true, true)}};
  spec.template_inputs = {"qd", "qdd", "pi"};
  spec.template_ops = inverse_dynamics_loops_ops(tm, true, true);
  spec.template_ops.muls += 89 * bodies;
  spec.template_ops.adds += 75 * bodies;
}

std::vector<GiNaC::ex> extra_values(const FunctionSpec& spec) {
  std::vector<GiNaC::ex> v = spec.values;
  for (const Output& o : spec.extra) v.push_back(o.value);
  return v;
}

}  // namespace

bool apply_tree_loops(std::vector<FunctionSpec>& specs, const SymModel& sm, const SymModel& frames, Program& program,
                      LoopChoice choice) {
  const Model& model = sm.model();
  if (choice == LoopChoice::kUnrolled) return false;
  const TreeLoopModel tm = tree_loop_model(sm);
  // with mimic joints the loops run on the full tree, mapped at their boundary; the forward
  // dynamics and its derivatives are the reduced system's (MimicSystem::reduce derives them)
  const bool mimic = tm.mimic;
  std::vector<Output> inputs;  // derived on first use
  const auto links = [&]() -> const std::vector<Output>& {
    if (inputs.empty()) inputs = world_link_inputs(frames, tm, program, "links.");
    return inputs;
  };
  bool used = false, directional = false;
  KaneTreeLoops kane(frames, tm, program);  // the Jacobians and Kane's b and c (tree_loops_kane.cpp)
  for (FunctionSpec& spec : specs) {
    if (kane.apply(spec, choice)) {
      used = true;
      continue;
    }
    const std::string& name = spec.name;
    std::string loops;
    OpCount ops;
    std::vector<std::string> own;
    if (name == "inverse_dynamics" || name == "bias" || name == "coriolis" || name == "gravity") {
      if (!use_tree_loop(choice, program, spec.values)) continue;
      const bool velocity = name != "gravity", acceleration = name == "inverse_dynamics";
      loops = inverse_dynamics_loops(tm, spec.result, velocity, acceleration, name != "coriolis");
      ops = inverse_dynamics_loops_ops(tm, velocity, acceleration);
      if (velocity) own.emplace_back("qd");
      if (acceleration) own.emplace_back("qdd");
    } else if (name == "mass_matrix" || name == "kane_a") {
      if (!use_tree_loop(choice, program, spec.values)) continue;
      loops = mass_matrix_loops(tm, spec.result);
      ops = tree_mass_matrix_ops(tm);
      if (mimic) ops += reduced_mass_matrix_ops(tm);
    } else if (name == "inverse_dynamics_from_parameters") {
      if (!use_tree_loop(choice, program, spec.values)) continue;
      spec.brief += kLoopsNote;
      spec.values.clear();
      spec.template_file = "tree_function.in";
      parameter_loops(spec, sm, tm, world_link_inputs(sm, tm, program, "links."), program);  // one set of poses
      used = true;
      continue;
    } else if (name == "inverse_dynamics_directional") {
      // with the partials as loops: their product with the direction (n^2 mul, n (n - 1) add each)
      const auto idd = std::find_if(specs.begin(), specs.end(),
                                    [](const FunctionSpec& s) { return s.name == "inverse_dynamics_derivatives"; });
      if (idd == specs.end() || idd->template_file != "inverse_dynamics_derivatives_loop.in" ||
          !use_tree_loop(choice, program, spec.values))
        continue;
      const auto n = static_cast<long>(mimic ? mimic_reduction(model).dof() : model.dof());
      spec.brief += "\n/// As the product of inverse_dynamics_derivatives (loops over the tree) with the direction.";
      spec.values.clear();
      spec.template_file = "tree_function.in";
      spec.template_values = {
          {"LINKS", ""},
          {"LOOPS", fmt::format("  const auto partials = inverse_dynamics_derivatives(q, qd, qdd{});\n"
                                "  {} = partials.dtau_dq * dq.template cast<S>() + partials.dtau_dqd * dqd.template cast<S>();\n",
                                sm.mode() == ParamMode::kSymbolic ? ", p" : "", spec.result)}};
      spec.template_inputs = {"q", "qd", "qdd", "dq", "dqd", "p"};
      spec.template_ops = {};
      spec.template_ops.muls = 2 * n * n;
      spec.template_ops.adds = 2 * n * (n - 1) + n;
      spec.calls = {{"inverse_dynamics_derivatives", 1}};
      directional = true;
      continue;
    } else if (name == "forward_dynamics" || (name == "forward_dynamics_derivatives" &&
                                              spec.template_file == "forward_dynamics_derivatives_loop.in")) {
      if (mimic || !use_tree_loop(choice, program, extra_values(spec))) continue;
      if (name == "forward_dynamics" && spec.template_file != "forward_dynamics_loop.in") {
        // the unrolled factorisation becomes the loops of forward_dynamics_loop.in
        spec.brief = spec.brief.substr(0, spec.brief.rfind("unrolled.")) + "as loops over the tree.";
        use_loop_factorisation(spec, tm.tree);
      }
      fill_forward_dynamics(spec, links(), tm);
      spec.template_inputs.emplace_back("qd");
      if (name == "forward_dynamics_derivatives") share_partials_links(spec, specs, tm);
      used = true;
      continue;
    } else {
      continue;
    }
    spec.brief += kLoopsNote;
    spec.values.clear();
    spec.extra = links();
    spec.template_file = "tree_function.in";
    spec.template_values = {{"LINKS", "  detail::TreeLinks<S> links;\n"}, {"LOOPS", loops}};
    spec.template_inputs = own;
    spec.template_ops = ops;
    used = true;
  }
  if (directional) {  // it calls inverse_dynamics_derivatives: emitted after it
    const auto at = [&specs](const char* name) {
      return std::find_if(specs.begin(), specs.end(), [name](const FunctionSpec& s) { return s.name == name; });
    };
    const auto from = at("inverse_dynamics_directional");
    FunctionSpec moved = std::move(*from);
    specs.erase(from);
    specs.insert(at("inverse_dynamics_derivatives") + 1, std::move(moved));
  }
  return used;
}

}  // namespace mbgen
