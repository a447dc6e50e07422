#include "mimic_system.hpp"

#include "emit_cpp.hpp"
#include "tree_loops.hpp"

#include <fmt/format.h>

#include <map>
#include <stdexcept>

namespace mbgen {

using GiNaC::ex;

namespace {

// a chain of n revolute joints between massless bodies: every coordinate an ancestor
// of the next, so an L^T D L factor along it is the dense one
Model chain_of(int n, const std::string& name) {
  Model m;
  m.name = name;
  m.bodies.resize(static_cast<std::size_t>(n + 1));
  for (int k = 0; k < n; ++k) {
    Joint j;
    j.name = fmt::format("q{}", k);
    j.type = JointType::kRevolute;
    j.parent = k;
    j.child = k + 1;
    j.coordinate = k;
    m.bodies[static_cast<std::size_t>(k + 1)].name = fmt::format("b{}", k);
    m.bodies[static_cast<std::size_t>(k + 1)].parent_joint = k;
    m.joints.push_back(j);
    m.coordinates.push_back(k);
  }
  m.bodies[0].name = "root";
  return m;
}

// doubles for an array initialiser, 8 to a line
std::string double_list(const std::vector<double>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i % 8 ? ", " : i ? ",\n      " : "\n      ") + format_double(v[i]);
  return s;
}

// how a result's rows and columns map: generalised forces by A^T, coordinates by A
enum class Side { kNone, kForce, kCoordinate };

struct Projection {
  Side rows;
  Side cols;
};

// every function generate emits, except the two derived again (forward dynamics)
const std::map<std::string, Projection>& projections() {
  using S = Side;
  static const std::map<std::string, Projection> table{
      {"mass_matrix", {S::kForce, S::kCoordinate}},
      {"coriolis", {S::kForce, S::kNone}},
      {"gravity", {S::kForce, S::kNone}},
      {"inverse_dynamics", {S::kForce, S::kNone}},
      {"bias", {S::kForce, S::kNone}},
      {"kane_a", {S::kForce, S::kCoordinate}},
      {"kane_b", {S::kForce, S::kCoordinate}},
      {"kane_c", {S::kForce, S::kCoordinate}},
      {"kane_f", {S::kForce, S::kNone}},
      {"body_poses", {S::kNone, S::kNone}},
      {"com_positions", {S::kNone, S::kNone}},
      {"angular_velocities", {S::kNone, S::kNone}},
      {"com_velocities", {S::kNone, S::kNone}},
      {"angular_accelerations", {S::kNone, S::kNone}},
      {"com_accelerations", {S::kNone, S::kNone}},
      {"com_jacobians", {S::kNone, S::kCoordinate}},
      {"angular_jacobians", {S::kNone, S::kCoordinate}},
      {"inverse_dynamics_directional", {S::kForce, S::kNone}},
      {"inverse_dynamics_from_parameters", {S::kForce, S::kNone}},
      {"inverse_dynamics_derivatives", {S::kForce, S::kCoordinate}},
      {"regressor", {S::kForce, S::kNone}},
      {"inertial_parameters", {S::kNone, S::kNone}},
      {"constraint_phi", {S::kNone, S::kNone}},
      {"constraint_jacobian", {S::kNone, S::kCoordinate}},
      {"constraint_bias", {S::kNone, S::kNone}},
      {"constraint_phi_t", {S::kNone, S::kNone}},
      {"constraint_phi_tt", {S::kNone, S::kNone}}};
  return table;
}

// values (row-major, block after block when per body) projected: rows of forces
// A^T v, columns of coordinates v A
std::vector<ex> project(const std::vector<ex>& v, Shape& shape, Projection p, const MimicReduction& map) {
  const int nr = map.dof(), nf = map.full_dof();
  const int rows = shape.n_rows, cols = shape.n_cols;
  if ((p.rows == Side::kForce && rows != nf) || (p.cols == Side::kCoordinate && cols != nf))
    throw std::logic_error("mimic: a result does not have the full system's size");
  const int out_rows = p.rows == Side::kForce ? nr : rows, out_cols = p.cols == Side::kCoordinate ? nr : cols;
  const std::size_t block = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  const std::size_t blocks = block == 0 ? 0 : v.size() / block;
  std::vector<ex> out(blocks * static_cast<std::size_t>(out_rows) * static_cast<std::size_t>(out_cols), ex(0));
  const auto in_at = [&](std::size_t b, int r, int c) -> const ex& {
    return v[b * block + static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c)];
  };
  for (std::size_t b = 0; b < blocks; ++b)
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const ex& x = in_at(b, r, c);
        if (x.is_zero()) continue;
        const auto uk = static_cast<std::size_t>(r), uc = static_cast<std::size_t>(c);
        const int to_r = p.rows == Side::kForce ? map.source[uk] : r;
        const int to_c = p.cols == Side::kCoordinate ? map.source[uc] : c;
        ex w = x;
        if (p.rows == Side::kForce) w *= exact(map.factor[uk]);
        if (p.cols == Side::kCoordinate) w *= exact(map.factor[uc]);
        out[b * static_cast<std::size_t>(out_rows * out_cols) + static_cast<std::size_t>(to_r * out_cols + to_c)] += w;
      }
  shape.n_rows = out_rows;
  shape.n_cols = out_cols;
  return out;
}

// the input symbols named `prefix[k]` that `outputs` read, directly or through temporaries
std::map<int, ex> inputs_named(const Program& program, const std::vector<ex>& outputs, const std::string& prefix) {
  std::map<int, ex> found;
  const auto scan = [&](const ex& e) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
      if (!GiNaC::is_a<GiNaC::symbol>(*it) || program.index_of(*it) >= 0) continue;
      const std::string name = GiNaC::ex_to<GiNaC::symbol>(*it).get_name();
      if (name.size() > prefix.size() + 2 && name.compare(0, prefix.size() + 1, prefix + "[") == 0 && name.back() == ']')
        found.emplace(std::stoi(name.substr(prefix.size() + 1)), *it);
    }
  };
  const std::vector<bool> needed = program.needed_by(outputs);
  for (std::size_t i = 0; i < needed.size(); ++i)
    if (needed[i]) scan(program.temps()[i].definition);
  for (const ex& y : outputs) scan(y);
  return found;
}

}  // namespace

MimicSystem::MimicSystem(const SymModel& full)
    : full_(&full),
      map_(mimic_reduction(full.model())),
      chain_(std::make_unique<Model>(chain_of(map_.dof(), full.model().name))),
      reduced_(std::make_unique<SymModel>(*chain_, ParamMode::kNumeric)) {}

Model MimicSystem::factor_tree_of(const Model& model) {
  return chain_of(mimic_reduction(model).dof(), model.name);
}

std::string MimicSystem::table() const {
  const Model& m = full_->model();
  std::string rows;
  for (const Mimic& mimic : m.mimics) {
    const auto uk = static_cast<std::size_t>(m.joints[static_cast<std::size_t>(mimic.joint)].coordinate);
    rows += fmt::format("{}{{{}, {}, {}, {}}}", rows.empty() ? "" : ",\n    ",
                        string_literal(m.joints[static_cast<std::size_t>(mimic.joint)].name), map_.source[uk],
                        format_double(map_.factor[uk]), format_double(map_.offset[uk]));
  }
  return fmt::format(
      "\n/// A mimic joint: not a coordinate; its position is multiplier * q[coordinate] + offset, its\n"
      "/// velocity and acceleration multiplier times those of q[coordinate] (a chain of mimics composed).\n"
      "/// Every function here is the reduced system's: tau[coordinate] includes the mimic's generalised\n"
      "/// force times the multiplier.\n"
      "struct MimicJoint {{\n"
      "  const char* name;\n"
      "  int coordinate;\n"
      "  double multiplier;\n"
      "  double offset;  ///< rad or m\n"
      "}};\n\n"
      "/// Number of mimic joints.\n"
      "inline constexpr int kMimicCount = {};\n\n"
      "/// The mimic joints, in the model file's order.\n"
      "inline constexpr std::array<MimicJoint, kMimicCount> kMimics = {{{{\n    {}}}}};\n\n"
      "namespace detail {{\n\n"
      "/// The full system, every joint a coordinate (the model's order): full coordinate k is\n"
      "/// kFullMultiplier[k] * q[kFullSource[k]], plus the mimic's offset for a position. The loop\n"
      "/// forms run on the full tree and map at their boundary (q_full = A q + b, tau = A^T tau_full).\n"
      "inline constexpr int kFullDof = {};\n"
      "inline constexpr std::array<int, kFullDof> kFullSource = {{{}}};\n"
      "inline constexpr std::array<double, kFullDof> kFullMultiplier = {{{}}};\n\n"
      "/// A v: the full system's velocities or accelerations (kFullDof mul).\n"
      "template <class S, class Derived>\n"
      "Eigen::Matrix<S, kFullDof, 1> full_rates(const Eigen::MatrixBase<Derived>& v) {{\n"
      "  Eigen::Matrix<S, kFullDof, 1> full;\n"
      "  for (int k = 0; k < kFullDof; ++k) full[k] = S(kFullMultiplier[k]) * S(v[kFullSource[k]]);\n"
      "  return full;\n"
      "}}\n\n"
      "/// A^T f: the full system's generalised forces on the coordinates (kFullDof mul and add).\n"
      "template <class S>\n"
      "Eigen::Matrix<S, kDof, 1> reduced_forces(const Eigen::Matrix<S, kFullDof, 1>& f) {{\n"
      "  Eigen::Matrix<S, kDof, 1> r = Eigen::Matrix<S, kDof, 1>::Zero();\n"
      "  for (int k = 0; k < kFullDof; ++k) r[kFullSource[k]] += S(kFullMultiplier[k]) * f[k];\n"
      "  return r;\n"
      "}}\n\n"
      "/// A^T X A (2 kFullDof^2 mul, kFullDof^2 add).\n"
      "template <class S>\n"
      "Eigen::Matrix<S, kDof, kDof> reduced_matrix(const Eigen::Matrix<S, kFullDof, kFullDof>& x) {{\n"
      "  Eigen::Matrix<S, kDof, kDof> r = Eigen::Matrix<S, kDof, kDof>::Zero();\n"
      "  for (int c = 0; c < kFullDof; ++c)\n"
      "    for (int k = 0; k < kFullDof; ++k)\n"
      "      r(kFullSource[k], kFullSource[c]) += S(kFullMultiplier[k] * kFullMultiplier[c]) * x(k, c);\n"
      "  return r;\n"
      "}}\n\n"
      "/// The partial derivatives of the full system's inverse dynamics (its coordinates).\n"
      "template <class S>\n"
      "struct FullInverseDynamicsDerivatives {{\n"
      "  Eigen::Matrix<S, kFullDof, kFullDof> dtau_dq;\n"
      "  Eigen::Matrix<S, kFullDof, kFullDof> dtau_dqd;\n"
      "}};\n\n"
      "/// The reduced system's partials, A^T (d tau / d x) A.\n"
      "template <class S>\n"
      "InverseDynamicsDerivatives<S> reduced_partials(const FullInverseDynamicsDerivatives<S>& full) {{\n"
      "  return {{reduced_matrix<S>(full.dtau_dq), reduced_matrix<S>(full.dtau_dqd)}};\n"
      "}}\n\n"
      "}}  // namespace detail\n",
      m.mimics.size(), rows, map_.full_dof(), int_list(map_.source), double_list(map_.factor));
}

std::vector<std::string> MimicSystem::relations() const {
  const Model& m = full_->model();
  std::vector<std::string> lines;
  for (const Mimic& mimic : m.mimics) {
    const int k = m.joints[static_cast<std::size_t>(mimic.joint)].coordinate;
    const auto uk = static_cast<std::size_t>(k);
    const int r = map_.source[uk];
    lines.push_back(fmt::format("{} (mimic): q_{} = {} * q[{}] ({}) {}", mimic_relation(m, mimic),
                                m.joints[static_cast<std::size_t>(mimic.joint)].name, map_.factor[uk], r,
                                m.coordinate_joint(map_.independent[static_cast<std::size_t>(r)]).name,
                                plus_offset(map_.offset[uk])));
  }
  return lines;
}

void MimicSystem::reduce(std::vector<FunctionSpec>& specs, Program& program) const {
  const SymModel& full = *full_;
  const SymModel& red = *reduced_;
  const int nf = map_.full_dof();

  // every value of the specs kept, in one substitution (the temporaries they share stay shared)
  std::vector<ex> all;
  for (const FunctionSpec& s : specs) {
    if (s.name == "forward_dynamics" || s.name == "forward_dynamics_derivatives") continue;
    if (!projections().count(s.name)) throw std::logic_error("mimic: no projection for " + s.name);
    all.insert(all.end(), s.values.begin(), s.values.end());
    for (const Field& f : s.fields) all.insert(all.end(), f.values.begin(), f.values.end());
    for (const Output& o : s.extra) all.push_back(o.value);
  }
  GiNaC::exmap replace;
  for (int k = 0; k < nf; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    const auto r = static_cast<std::size_t>(map_.source[uk]);
    const ex a = exact(map_.factor[uk]);
    replace[full.q[uk]] = a * red.q[r] + (map_.offset[uk] == 0.0 ? ex(0) : exact(map_.offset[uk]));
    replace[full.qd[uk]] = a * red.qd[r];
    replace[full.qdd[uk]] = a * red.qdd[r];
  }
  // the directions of inverse_dynamics_directional, dq and dqd: like qd
  std::map<std::string, GiNaC::realsymbol> directions;  // one symbol per reduced direction
  for (const char* prefix : {"dq", "dqd"})
    for (const auto& entry : inputs_named(program, all, prefix)) {
      const auto uk = static_cast<std::size_t>(entry.first);
      if (entry.first >= nf) throw std::logic_error("mimic: a direction beyond the full coordinates");
      const std::string name = fmt::format("{}[{}]", prefix, map_.source[uk]);
      const auto found = directions.try_emplace(name, name).first;
      replace[entry.second] = exact(map_.factor[uk]) * found->second;
    }
  // sin and cos of every revolute joint's angle keep names (s3, c3 for the reduced q[3]; sm5,
  // cm5 for a mimic's full coordinate 5), so that detail::sincos still computes them together:
  // the substitution below binds its sin(A q + b) to these temporaries
  for (const Joint& joint : full.model().joints) {
    if (joint.type != JointType::kRevolute) continue;
    const auto k = static_cast<std::size_t>(joint.coordinate);
    const int r = map_.source[k];
    const bool independent = map_.independent[static_cast<std::size_t>(r)] == static_cast<int>(k);
    const std::string suffix = independent ? std::to_string(r) : "m" + std::to_string(k);
    program.let_named("s" + suffix, GiNaC::sin(replace[full.q[k]]));
    program.let_named("c" + suffix, GiNaC::cos(replace[full.q[k]]));
  }
  all = substitute(program, all, replace);

  // back into the specs, projected
  std::size_t at = 0;
  const auto take = [&](std::size_t count) {
    std::vector<ex> part(all.begin() + static_cast<std::ptrdiff_t>(at), all.begin() + static_cast<std::ptrdiff_t>(at + count));
    at += count;
    return part;
  };
  Dynamics d;
  d.n = map_.dof();
  std::vector<Output> links;  // the tree loops' straight-line inputs, where M or V + G use them
  InverseDynamicsPartials id;
  bool unrolled_partials = false;
  for (FunctionSpec& s : specs) {
    if (s.name == "forward_dynamics" || s.name == "forward_dynamics_derivatives") continue;
    const Projection p = projections().at(s.name);
    if (s.shape.n_rows > 0) s.values = project(take(s.values.size()), s.shape, p, map_);  // a loop: its shape only
    for (Field& f : s.fields) f.values = project(take(f.values.size()), f.shape, p, map_);
    for (Output& o : s.extra) o.value = take(1).front();
    if (s.name == "mass_matrix") d.mass_matrix = s.values;
    if (s.name == "coriolis") d.coriolis = s.values;
    if (s.name == "gravity") d.gravity = s.values;
    if (s.name == "bias") d.bias = s.values;
    if (s.name == "inverse_dynamics") d.inverse_dynamics = s.values;
    if (s.name == "inverse_dynamics_derivatives" && s.fields.size() == 2) {
      id.dtau_dq = s.fields[0].values;
      id.dtau_dqd = s.fields[1].values;
      unrolled_partials = true;
    }
    // M or V + G as loops over the full tree: the forward dynamics reduce them from the same loops
    if ((s.name == "mass_matrix" || s.name == "bias") && s.template_file == "tree_function.in" && links.empty())
      links = s.extra;
  }
  const char* const kDense =
      "\n/// With mimic joints M is that of the reduced system, which couples the branches a mimic joins:\n"
      "/// the factorisation is the dense one (no tree sparsity assumed).";
  const TreeLoopModel tm = tree_loop_model(full);
  const auto on_tree_loops = [&](FunctionSpec& s) {
    s.extra = links;
    s.template_values["LINKS"] = "  detail::TreeLinks<S> links;\n";
    s.template_values["FILL"] = reduced_dynamics_fill(tm);
    s.template_ops += reduced_dynamics_fill_ops(tm);
  };
  for (FunctionSpec& s : specs) {
    if (s.name == "forward_dynamics") {
      if (links.empty()) {
        s = forward_dynamics_spec(red, d, program);
      } else {
        s = forward_dynamics_loop_spec(coordinate_tree(*chain_));
        s.template_inputs.emplace_back("qd");
        on_tree_loops(s);
        s.brief += "\n/// M and V + G by the loops over the full tree (model_info.hpp, detail::tree_*), reduced.";
      }
      s.brief += kDense;
    } else if (s.name == "forward_dynamics_derivatives") {
      if (links.empty()) {
        s = forward_dynamics_derivatives_spec(red, d, unrolled_partials ? &id : nullptr, program);
      } else {
        s = forward_dynamics_derivatives_spec(red, Dynamics{}, nullptr, program);
        on_tree_loops(s);
        share_partials_links(s, specs, tm);
      }
      s.brief += kDense;
    }
  }
}

}  // namespace mbgen
