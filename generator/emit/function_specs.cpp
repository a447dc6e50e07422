#include "function_specs.hpp"

#include "cse.hpp"
#include "forward_dynamics.hpp"
#include "joint_frames.hpp"
#include "rnea_derivatives.hpp"
#include "tree_loops.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace mbgen {

Shape vector_shape(int n) { return {"kDof", "1", n, 1, false}; }
Shape matrix_shape(int n) { return {"kDof", "kDof", n, n, false}; }

namespace {

Shape body_shape(const std::string& rows, const std::string& cols, int r, int c) { return {rows, cols, r, c, true}; }

const char* const kKaneConvention =
    "\n/// Kane's equations \\f$a(q)\\,\\ddot q + b(q,\\dot q)\\,\\dot q + c(q,\\dot q)\\,\\dot q = f(q) + \\tau\\f$"
    "\n/// (F + F* = 0 with F* = -(a qdd + b qd + c qd) and F = f + tau), so a = M,"
    "\n/// (b + c) qd = V and f = -G of the Newton-Euler functions.";

}  // namespace

std::vector<FunctionSpec> kane_specs(const Kane& k) {
  const int n = k.n;
  return {
      {"kane_a", "kane", std::string("Kane's generalized mass matrix a(q).") + kKaneConvention, {"q"},
       "a, kDof x kDof, symmetric positive definite", "a", matrix_shape(n), k.a},
      {"kane_b", "kane", std::string("Kane's b(q, qd): from the rates of the partial velocities.") + kKaneConvention,
       {"q", "qd"}, "b, kDof x kDof", "b", matrix_shape(n), k.b},
      {"kane_c", "kane", std::string("Kane's c(q, qd): the gyroscopic term.") + kKaneConvention, {"q", "qd"},
       "c, kDof x kDof", "c", matrix_shape(n), k.c},
      {"kane_f", "kane", std::string("Kane's generalized active force of gravity f(q).") + kKaneConvention, {"q"},
       "f, kDof", "f", vector_shape(n), k.f}};
}

namespace {

const char* const kConstraintConvention =
    "\n/// Rows in the order of kConstraintNames: holonomic, \\f$\\Phi(q,t) = g(q) - s(t) = 0\\f$, or"
    "\n/// velocity-level, \\f$B(q)\\,\\dot q = \\beta(t)\\f$ with \\f$\\Phi = 0\\f$, \\f$\\Phi_t = -\\beta\\f$,"
    "\n/// \\f$\\Phi_{tt} = -\\dot\\beta\\f$ (kConstraintHolonomic), so that every row has"
    "\n/// \\f$B\\dot q + \\Phi_t = 0\\f$ and \\f$B\\ddot q + \\dot B\\dot q + \\Phi_{tt} = 0\\f$."
    "\n/// mbgen::constraint_rhs (mbgen/constrained.hpp) makes gamma of \\f$B\\ddot q = \\gamma\\f$ from them.";

}  // namespace

std::vector<FunctionSpec> constraint_specs(const SymConstraints& c, int n) {
  const int m = static_cast<int>(c.phi.size());
  const Shape column{"kConstraints", "1", m, 1, false};
  const auto brief = [](const char* what) { return std::string(what) + kConstraintConvention; };
  const char* const pre = "Inputs are finite.";
  return {
      {"constraint_phi", "constraints", brief("Constraint residuals Phi(q, t), zero on the constraint manifold."),
       {"q", "t"}, "Phi, kConstraints (m or rad; 0 in velocity rows)", "phi", column, c.phi, pre},
      {"constraint_jacobian", "constraints",
       brief("Constraint Jacobian B(q) = dPhi/dq; a velocity row holds its B(q) of B qd = beta(t)."), {"q"},
       "B, kConstraints x kDof", "B", {"kConstraints", "kDof", m, n, false}, c.jacobian, pre},
      {"constraint_bias", "constraints",
       brief("Velocity-product term Bdot(q, qd) qd, the constraint acceleration B qdd would need at qdd = 0."),
       {"q", "qd"}, "Bdot qd, kConstraints (m/s^2 or rad/s^2)", "bias", column, c.bias, pre},
      {"constraint_phi_t", "constraints",
       brief("Partial time derivative Phi_t(t) = dPhi/dt (B(q) does not depend on t)."), {"t"},
       "Phi_t, kConstraints", "phi_t", column, c.phi_t, pre},
      {"constraint_phi_tt", "constraints", brief("Second partial time derivative Phi_tt(t) = d2Phi/dt2."), {"t"},
       "Phi_tt, kConstraints", "phi_tt", column, c.phi_tt, pre}};
}

namespace {

const char* const kForwardDynamicsBrief =
    "Forward dynamics qdd = M(q)^-1 (tau - V(q, qd) - G(q)): M and V + G in one body, then an\n"
    "/// unpivoted L^T D L factorisation of M along the tree (no fill-in) and its solve, ";

std::vector<GiNaC::ex> flatten(const std::vector<sym::Vec3>& per_body) {
  std::vector<GiNaC::ex> v;
  for (const sym::Vec3& x : per_body) v.insert(v.end(), x.begin(), x.end());
  return v;
}

}  // namespace

std::string forward_dynamics_template(const Model& model) {
  return forward_dynamics_form(model) == ForwardDynamicsForm::kUnrolled ? "forward_dynamics.in"
                                                                         : "forward_dynamics_loop.in";
}

std::map<std::string, std::string> packed_tree_values(const CoordinateTree& tree) {
  return {{"COORDINATES", int_list(tree.coordinate)},
          {"ROW_STARTS", int_list(tree.row_start)},
          {"ROWS", int_list(tree.row)},
          {"PACKED", std::to_string(tree.row.size())}};
}

void use_loop_factorisation(FunctionSpec& fd, const CoordinateTree& tree) {
  fd.values.clear();
  fd.template_file = "forward_dynamics_loop.in";
  fd.template_values = packed_tree_values(tree);
  fd.template_inputs = {"tau"};
  fd.template_ops = ltdl_loop_ops(tree);
}

FunctionSpec forward_dynamics_loop_spec(const CoordinateTree& tree) {
  FunctionSpec fd{"forward_dynamics", "forward_dynamics", std::string(kForwardDynamicsBrief) + "as loops over the tree.",
                  {"q", "qd", "tau"}, "qdd, kDof: joint accelerations; all NaN when a pivot of M is not positive", "qdd",
                  vector_shape(static_cast<int>(tree.coordinate.size())), {}, kDynamicsPre};
  use_loop_factorisation(fd, tree);
  return fd;
}

FunctionSpec forward_dynamics_spec(const SymModel& sm, const Dynamics& d, Program& program) {
  const int n = sm.dof();
  if (forward_dynamics_form(sm.model()) == ForwardDynamicsForm::kLoop) {
    const CoordinateTree tree = coordinate_tree(sm.model());
    FunctionSpec fd = forward_dynamics_loop_spec(tree);
    fd.extra = ltdl_loop_inputs(tree, d.mass_matrix, d.bias);
    return fd;
  }
  FunctionSpec fd{"forward_dynamics", "forward_dynamics", kForwardDynamicsBrief, {"q", "qd", "tau"},
                  "qdd, kDof: joint accelerations; all NaN when a pivot of M is not positive", "qdd", vector_shape(n), {},
                  kDynamicsPre, {}, forward_dynamics_template(sm.model())};
  std::vector<GiNaC::ex> tau;
  for (int k = 0; k < n; ++k) tau.push_back(GiNaC::realsymbol(fmt::format("tau[{}]", k)));
  const ForwardDynamicsSolve solve = ltdl_forward_dynamics(sm, d.mass_matrix, d.bias, tau, program);
  fd.brief += "unrolled.";
  fd.values = solve.qdd;
  for (int k = 0; k < n; ++k) fd.extra.push_back({fmt::format("pivot[{}]", k), solve.pivot[static_cast<std::size_t>(k)]});
  return fd;
}

// V + G in one function, and forward dynamics computing M and V + G in one body
// (each sin and cos once) followed by the L^T D L solve: emitted unrolled, or for
// a large tree (forward_dynamics_form) as loops over its packed rows (forward_dynamics_loop.in)
std::vector<FunctionSpec> dynamics_extra_specs(const SymModel& sm, const Dynamics& d, Program& program) {
  const int n = sm.dof();
  std::vector<FunctionSpec> specs{
      {"bias", "bias", "Bias forces h(q, qd) = V(q, qd) + G(q) in one pass (recursive Newton-Euler).", {"q", "qd"},
       "h, kDof: tau = M(q) qdd + h(q, qd)", "h", vector_shape(n), d.bias}};
  specs.push_back(forward_dynamics_spec(sm, d, program));
  return specs;
}

namespace {

// Eigen's default EIGEN_STACK_ALLOCATION_LIMIT, bytes
constexpr long kEigenStackLimit = 131072;

const char* const kDerivativeConvention =
    "\n/// Entry (i, j) of a matrix d y / d x is the partial derivative of y_i by x_j.";

// the rows of the forward dynamics' derivative functions that run as loops over the tree
OpCount ltdl_solve_loop_ops(const CoordinateTree& tree, long columns) {
  const auto n = static_cast<long>(tree.parent.size());
  long pairs = 0;
  for (std::size_t k = 0; k < tree.parent.size(); ++k)
    for (int i = tree.parent[k]; i >= 0; i = tree.parent[static_cast<std::size_t>(i)]) ++pairs;
  OpCount ops;
  ops.muls = columns * (2 * pairs + n);
  ops.adds = columns * 2 * pairs;
  return ops;
}

}  // namespace

// per tree position the motions (72 mul, 60 add; a hinge's S_v = o x e 6 and 3 more), the
// link's force and coupling (106, 86), the subtree sums (34 adds below a parent) and the column
// vectors (168, 132); per packed entry (an ancestor or the position itself) 12 and 10, per
// strict ancestor 19 and 16 more
OpCount world_recursion_loop_ops(const CoordinateTree& tree, const std::vector<bool>& revolute) {
  const auto n = static_cast<long>(tree.parent.size());
  const auto packed = static_cast<long>(tree.row.size());
  const long hinges = std::count(revolute.begin(), revolute.end(), true);
  const long roots = std::count(tree.parent.begin(), tree.parent.end(), -1);
  OpCount ops;
  ops.muls = n * (72 + 106 + 168) + 6 * hinges + 12 * packed + 19 * (packed - n);
  ops.adds = n * (60 + 86 + 132) + 3 * hinges + 34 * (n - roots) + 10 * packed + 16 * (packed - n);
  return ops;
}

void use_loop_solves(FunctionSpec& fdd, const CoordinateTree& tree) {
  const auto n = static_cast<long>(tree.coordinate.size());
  fdd.template_values = packed_tree_values(tree);
  fdd.template_ops = ltdl_solve_loop_ops(tree, 3L * n);
  fdd.template_file = "forward_dynamics_derivatives_loop.in";
  fdd.template_inputs = {"q", "qd", "tau"};
  fdd.template_ops += ltdl_loop_ops(tree);
  fdd.calls = {{"inverse_dynamics_derivatives", 1}};
}

FunctionSpec forward_dynamics_derivatives_spec(const SymModel& sm, const Dynamics& d, const InverseDynamicsPartials* id,
                                               Program& program) {
  const int n = sm.dof();
  FunctionSpec fdd{"forward_dynamics_derivatives", "derivatives",
                   std::string("Forward dynamics qdd = FD(q, qd, tau) and its partial derivatives, from one\n"
                               "/// L^T D L factorisation of M: dqdd/dq = -M^-1 dtau/dq and dqdd/dqd = -M^-1 dtau/dqd at\n"
                               "/// qdd = FD (the partials of inverse_dynamics_derivatives), dqdd/dtau = M^-1.") +
                       kDerivativeConvention,
                   {"q", "qd", "tau"}, "qdd (kDof) and dqdd_dq, dqdd_dqd, dqdd_dtau (kDof x kDof each); all NaN when a pivot of M is not positive",
                   "r", {}, {}};
  fdd.result_struct = "ForwardDynamicsDerivatives";
  const CoordinateTree tree = coordinate_tree(sm.model());
  if (!id || forward_dynamics_form(sm.model()) == ForwardDynamicsForm::kLoop) {
    use_loop_solves(fdd, tree);
    if (d.mass_matrix.empty()) {
      fdd.brief += "\n/// M and V + G by the loops over the tree of model_info.hpp, then the factorisation and all solves"
                   "\n/// as loops.";
    } else {
      fdd.brief += "\n/// M, V + G straight-line, then the factorisation and all solves as loops over the tree.";
      fdd.extra = ltdl_loop_inputs(tree, d.mass_matrix, d.bias);
    }
  } else {
    fdd.brief += "\n/// The factorisation, the forward dynamics, M^-1 (by the tree's sparsity) and the partials\n"
                 "/// straight-line, then the solves of the partials' structurally non-zero columns, two at a time.";
    std::vector<GiNaC::ex> tau;
    for (int k = 0; k < n; ++k) tau.push_back(GiNaC::realsymbol(fmt::format("tau[{}]", k)));
    const ForwardDynamicsPartials fd = forward_dynamics_partials(sm, d, *id, tau, program);
    fdd.template_file = "forward_dynamics_derivatives.in";
    fdd.fields = {{"qdd", vector_shape(n), fd.qdd}, {"dqdd_dtau", matrix_shape(n), fd.inverse}};
    const auto un = static_cast<std::size_t>(n);
    for (std::size_t k = 0; k < un; ++k) fdd.extra.push_back({fmt::format("pivot[{}]", k), fd.factor.pivot()[k]});
    // the right-hand sides [-dtau/dq, -dtau/dqd] keep only their structurally non-zero columns
    // (M^-1 keeps a zero column zero): chinup14's bar slides give four zero columns of 28
    std::vector<std::size_t> q_columns, qd_columns;
    for (std::size_t j = 0; j < un; ++j) {
      bool q_used = false, qd_used = false;
      for (std::size_t k = 0; k < un; ++k) {
        q_used = q_used || !fd.dtau_dq[k * un + j].is_zero();
        qd_used = qd_used || !fd.dtau_dqd[k * un + j].is_zero();
      }
      if (q_used) q_columns.push_back(j);
      if (qd_used) qd_columns.push_back(j);
    }
    const std::size_t used = q_columns.size() + qd_columns.size(), columns = used + used % 2;
    std::vector<long> packed_column(2 * un, -1);
    for (std::size_t c = 0; c < q_columns.size(); ++c) packed_column[q_columns[c]] = static_cast<long>(c);
    for (std::size_t c = 0; c < qd_columns.size(); ++c)
      packed_column[un + qd_columns[c]] = static_cast<long>(q_columns.size() + c);
    // in tree order: L's packed rows (off the diagonal), D^-1 and the right-hand sides' rows
    for (std::size_t a = 0; a < un; ++a) {
      const auto ka = static_cast<std::size_t>(tree.coordinate[a]);
      for (auto t = static_cast<std::size_t>(tree.row_start[a]) + 1; t < static_cast<std::size_t>(tree.row_start[a + 1]); ++t)
        fdd.extra.push_back({fmt::format("m[{}]", t), fd.factor.l(ka, static_cast<std::size_t>(tree.coordinate[static_cast<std::size_t>(tree.row[t])]))});
      fdd.extra.push_back({fmt::format("inv_d[{}]", a), fd.factor.inverse_pivot()[ka]});
      for (std::size_t j = 0; j < un; ++j) {
        if (!fd.dtau_dq[ka * un + j].is_zero())
          fdd.extra.push_back({fmt::format("y({}, {})", a, packed_column[j]), -fd.dtau_dq[ka * un + j]});
        if (!fd.dtau_dqd[ka * un + j].is_zero())
          fdd.extra.push_back({fmt::format("y({}, {})", a, packed_column[un + j]), -fd.dtau_dqd[ka * un + j]});
      }
    }
    // the solve, two columns at a time with the rows in registers: L^T z = y from the leaves
    // up, then L x = D^-1 z from the root down; then the columns to their places
    std::string solve;
    for (std::size_t a = 0; a < un; ++a) solve += fmt::format("    Eigen::Matrix<S, 1, 2> r{0} = y.template block<1, 2>({0}, c);\n", a);
    for (std::size_t a = un; a-- > 0;)
      for (int t = tree.row_start[a] + 1; t < tree.row_start[a + 1]; ++t)
        solve += fmt::format("    r{} -= m[{}] * r{};\n", tree.row[static_cast<std::size_t>(t)], t, a);
    for (std::size_t a = 0; a < un; ++a) {
      solve += fmt::format("    r{0} *= inv_d[{0}];\n", a);
      for (int t = tree.row_start[a] + 1; t < tree.row_start[a + 1]; ++t)
        solve += fmt::format("    r{} -= m[{}] * r{};\n", a, t, tree.row[static_cast<std::size_t>(t)]);
    }
    for (std::size_t a = 0; a < un; ++a) solve += fmt::format("    y.template block<1, 2>({0}, c) = r{0};\n", a);
    // runs of consecutive columns, copied as row blocks
    std::string scatter;
    const auto scatter_runs = [&scatter, &tree, &fdd](const std::string& member, const std::vector<std::size_t>& cols,
                                                      std::size_t first) {
      for (std::size_t c = 0; c < cols.size();) {
        std::size_t end = c + 1;
        while (end < cols.size() && cols[end] == cols[end - 1] + 1) ++end;
        for (std::size_t a = 0; a < tree.coordinate.size(); ++a)
          scatter += fmt::format("  {}.{}.template block<1, {}>({}, {}) = y.template block<1, {}>({}, {});\n", fdd.result,
                                 member, end - c, tree.coordinate[a], cols[c], end - c, a, first + c);
        c = end;
      }
    };
    scatter_runs("dqdd_dq", q_columns, 0);
    scatter_runs("dqdd_dqd", qd_columns, q_columns.size());
    const std::size_t solved = std::max<std::size_t>(columns, 2);  // (a model whose partials are all zero: 2)
    fdd.template_ops = ltdl_solve_loop_ops(tree, static_cast<long>(solved));
    fdd.template_values = {{"PACKED", std::to_string(tree.row.size())},
                           {"COLUMNS", std::to_string(solved)},
                           {"SOLVE", solve},
                           {"SCATTER", scatter}};
  }
  return fdd;
}

std::vector<FunctionSpec> derivative_specs(const SymModel& sm, const SymModel& frames, const Dynamics& d,
                                           Program& program, DerivativeChoice choice) {
  const int n = sm.dof();
  // forward mode only where its work is moderate, past that the world recursion alone when
  // unrolled derivatives are asked for; auto unrolls partials of moderate size, else loops
  const bool small = derivative_form(sm.model(), count_flops(program, d.inverse_dynamics)) == DerivativeForm::kUnrolled;
  const bool unrolled_regressor = choice == DerivativeChoice::kAuto ? small : choice == DerivativeChoice::kUnrolled;
  PartialsMethod method = PartialsMethod::kWorldRecursion;
  InverseDynamicsPartials id;
  bool unrolled = false;
  if (choice != DerivativeChoice::kLoop && small) {
    id = inverse_dynamics_partials(frames, d, program, &method);
    std::vector<GiNaC::ex> entries = id.dtau_dq;
    entries.insert(entries.end(), id.dtau_dqd.begin(), id.dtau_dqd.end());
    unrolled = choice == DerivativeChoice::kUnrolled || count_flops(program, entries) <= kMaxUnrolledDerivativeFlops;
  } else if (choice == DerivativeChoice::kUnrolled) {
    id = rnea_partials_world(frames, joint_frames(frames, program), program);
    unrolled = true;
  }
  std::vector<FunctionSpec> specs;

  // the directional derivative, and the inverse dynamics of the inertial parameters
  const InverseDynamicsDirectional dir = inverse_dynamics_directional(frames, d, program);
  specs.push_back({"inverse_dynamics_directional", "derivatives",
                   "Directional derivative of the inverse dynamics: dtau = (d tau / d q) dq + (d tau / d qd) dqd\n"
                   "/// at (q, qd, qdd), one forward-mode sweep of the inverse dynamics' program.",
                   {"q", "qd", "qdd", "dq", "dqd"}, "dtau, kDof", "dtau", vector_shape(n), dir.dtau});
  const ParameterInverseDynamics pid = parameter_inverse_dynamics(sm, program);
  const int columns = static_cast<int>(pid.pi_values.size());
  specs.push_back({"inverse_dynamics_from_parameters", "regressor",
                   "Inverse dynamics with the inertial parameters as an argument: tau = Y(q, qd, qdd) pi, linear\n"
                   "/// in pi (the layout of inertial_parameters()).",
                   {"q", "qd", "qdd", "pi"}, "tau, kDof", "tau", vector_shape(n), pid.tau, "Inputs are finite."});

  FunctionSpec idd{"inverse_dynamics_derivatives", "derivatives",
                   std::string("Partial derivatives of the inverse dynamics tau(q, qd, qdd) (inverse_dynamics) by\n"
                               "/// q and qd; d tau / d qdd is mass_matrix(q).") +
                       kDerivativeConvention,
                   {"q", "qd", "qdd"}, "dtau_dq and dtau_dqd, kDof x kDof each", "r", {}, {}};
  idd.result_struct = "InverseDynamicsDerivatives";
  if (unrolled) {
    idd.brief += method == PartialsMethod::kForwardMode
                     ? "\n/// All entries by forward-mode differentiation of the inverse dynamics' program, unrolled."
                     : "\n/// All entries by the analytical Newton-Euler derivative recursion in world axes (one or two\n"
                       "/// 6-vector dot products per entry), unrolled.";
    idd.fields = {{"dtau_dq", matrix_shape(n), id.dtau_dq}, {"dtau_dqd", matrix_shape(n), id.dtau_dqd}};
  } else {
    idd.brief += "\n/// The analytical Newton-Euler derivative recursion in world axes (one or two 6-vector dot\n"
                 "/// products per entry) as loops over the tree: the joints' world axes and origins and the links'\n"
                 "/// inertias straight-line, the spatial algebra numeric (compiles in seconds at any size).";
    const TreeLoopModel tm = tree_loop_model(frames);
    const CoordinateTree& tree = tm.tree;
    const std::vector<bool>& revolute = tm.revolute;
    std::string flags;
    for (const bool r : revolute) flags += std::string(flags.empty() ? "" : ", ") + (r ? "true" : "false");
    std::string root_acceleration;
    for (const GiNaC::ex& g : sm.gravity)
      root_acceleration += fmt::format("{}S({})", root_acceleration.empty() ? "" : ", ",
                                       format_double(g.is_zero() ? 0.0 : -GiNaC::ex_to<GiNaC::numeric>(g.evalf()).to_double()));
    idd.template_file = "inverse_dynamics_derivatives_loop.in";
    idd.template_inputs = {"qd", "qdd"};
    idd.extra = world_link_inputs(frames, tm, program);
    idd.template_values = {{"COORDINATES", int_list(tree.coordinate)},
                           {"PARENTS", int_list(tree.parent)},
                           {"REVOLUTE", flags},
                           {"ROW_STARTS", int_list(tree.row_start)},
                           {"ROWS", int_list(tree.row)},
                           {"PACKED", std::to_string(tree.row.size())},
                           {"ROOT_ACCELERATION", root_acceleration},
                           {"N", tm.mimic ? "detail::kFullDof" : "kDof"},
                           {"RETURN", "  return " + partials_loops_call(tm, "", "qdd") + ";\n"}};
    if (tm.mimic) {  // the recursion on the full tree (every joint a coordinate), reduced at its boundary
      idd.template_values["RESULT_TYPE"] = "detail::FullInverseDynamicsDerivatives<S>";  // of the loops
      idd.brief += "\n/// With mimic joints on the full tree (every joint a coordinate), then A^T (d tau / d x) A.";
    }
    idd.template_ops = partials_loops_ops(tm);
  }
  specs.push_back(std::move(idd));

  specs.push_back(forward_dynamics_derivatives_spec(sm, d, unrolled ? &id : nullptr, program));

  FunctionSpec reg{"regressor", "regressor",
                   "Inertial-parameter regressor Y(q, qd, qdd): inverse_dynamics(q, qd, qdd) = Y pi with\n"
                   "/// pi = inertial_parameters(), ten columns per moving body in the order of\n"
                   "/// kMovingBodies: m, m c_x, m c_y, m c_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz (c the CoM in\n"
                   "/// the body frame, I the inertia about the body frame origin, body axes).",
                   {"q", "qd", "qdd"}, "Y, kDof x kInertialParameters", "Y",
                   {"kDof", "kInertialParameters", n, columns, false}, {}, "Inputs are finite."};
  if (unrolled_regressor) {
    reg.values = inertial_regressor(pid, program);
  } else {
    reg.brief += "\n/// One inverse_dynamics_from_parameters per column (a loop, for a tree this large).";
    if (static_cast<long>(n) * columns * 8 > kEigenStackLimit) {
      // Eigen refuses fixed-size objects this large on the stack: one kDof x 10 block per moving body
      reg.brief += "\n/// Y is returned as its column blocks, one kDof x 10 matrix per moving body (kMovingBodies):\n"
                   "/// as one matrix it would pass Eigen's limit on fixed-size objects (EIGEN_STACK_ALLOCATION_LIMIT).";
      reg.return_doc = "Y by column blocks: std::array of kMovingBodyCount matrices of kDof x 10";
      reg.template_values = {{"BLOCKS", "1"}};
    }
    reg.template_file = "regressor_loop.in";
    reg.template_inputs = {"q", "qd", "qdd", "p"};
    reg.calls = {{"inverse_dynamics_from_parameters", columns}};
  }
  specs.push_back(std::move(reg));
  specs.push_back({"inertial_parameters", "regressor",
                   "The inertial parameters pi of regressor(): ten per moving body (kMovingBodies), m, m c,\n"
                   "/// then I_xx, I_xy, I_xz, I_yy, I_yz, I_zz about the body frame origin (body axes), with\n"
                   "/// I_O = I_C + m (c^T c E - c c^T) from the CoM inertia I_C of the model.",
                   {}, "pi, kInertialParameters (kg, kg m, kg m^2)", "pi",
                   {"kInertialParameters", "1", columns, 1, false}, pid.pi_values, "None."});
  return specs;
}

// world-frame kinematics of every body, with CoM and angular Jacobians
// (the CoM Jacobians are Kane's partial velocities V_{k,i}, the angular ones omega_{k,i})
std::vector<FunctionSpec> kinematics_specs(const SymModel& sm, const Kinematics& kin, const PartialVelocities& pv) {
  const std::size_t nb = sm.model().bodies.size();
  const int n = sm.dof();
  std::vector<GiNaC::ex> poses, jcom, jw;
  std::vector<sym::Vec3> com, w, v, alpha, a;
  for (std::size_t b = 0; b < nb; ++b) {
    const BodyPose& p = kin.pose[b];
    for (int r = 0; r < 3; ++r) {
      poses.insert(poses.end(), p.rotation[static_cast<std::size_t>(r)].begin(), p.rotation[static_cast<std::size_t>(r)].end());
      poses.push_back(p.origin[static_cast<std::size_t>(r)]);
    }
    poses.insert(poses.end(), {0, 0, 0, 1});
    com.push_back(p.com);
    w.push_back(kin.velocity[b].angular);
    v.push_back(kin.velocity[b].com);
    alpha.push_back(kin.acceleration[b].angular);
    a.push_back(kin.acceleration[b].com);
    // J row-major 3 x n: entry (r, i) is component r of the partial velocity for q_i
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
        jcom.push_back(pv.v[b][i][r]);
        jw.push_back(pv.omega[b][i][r]);
      }
  }
  const Shape vec3 = body_shape("3", "1", 3, 1);
  const Shape jac = body_shape("3", "kDof", 3, n);
  return {
      {"body_poses", "kinematics", "World pose of every body frame: x_world = T * [x_body; 1].", {"q"},
       "T per body, 4 x 4 homogeneous transforms", "T", body_shape("4", "4", 4, 4), poses},
      {"com_positions", "kinematics", "World position of every body's centre of mass.", {"q"}, "x per body, 3 (m)", "x",
       vec3, flatten(com)},
      {"angular_velocities", "kinematics", "Angular velocity of every body, world axes.", {"q", "qd"},
       "omega per body, 3 (rad/s)", "omega", vec3, flatten(w)},
      {"com_velocities", "kinematics", "Velocity of every body's centre of mass, world frame.", {"q", "qd"},
       "v per body, 3 (m/s)", "v", vec3, flatten(v)},
      {"angular_accelerations", "kinematics", "Angular acceleration of every body, world axes.", {"q", "qd", "qdd"},
       "alpha per body, 3 (rad/s^2)", "alpha", vec3, flatten(alpha)},
      {"com_accelerations", "kinematics", "Acceleration of every body's centre of mass, world frame.",
       {"q", "qd", "qdd"}, "a per body, 3 (m/s^2)", "a", vec3, flatten(a)},
      {"com_jacobians", "kinematics",
       "Linear Jacobian of every body's centre of mass, world frame: v = J qd.\n/// The Jacobian of a point p "
       "fixed in body k is J_k - [r]x Jw_k with r = R_k p + o_k - x_k\n/// (pose T_k = [R_k o_k], x_k its CoM, Jw_k "
       "its angular Jacobian); mbgen/jacobian.hpp does this.",
       {"q"}, "J per body, 3 x kDof", "J", jac, jcom},
      {"angular_jacobians", "kinematics", "Angular Jacobian of every body, world axes: omega = Jw qd.", {"q"},
       "Jw per body, 3 x kDof", "Jw", jac, jw}};
}


}  // namespace mbgen
