#include "emit_function.hpp"

#include "templates.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>

namespace mbgen {

namespace {

const std::map<std::string, std::string>& input_docs() {
  static const std::map<std::string, std::string> docs{
      {"q", "q: joint positions (rad or m), kDof"},
      {"qd", "qd: joint velocities, kDof"},
      {"qdd", "qdd: joint accelerations, kDof"},
      {"t", "t: time (s), of q's scalar type (never deduced from t)"},
      {"t only", "t: time (s), converted to S (never deduced from t: S is double unless given)"},
      {"tau", "tau: joint forces (N) and torques (N m), kDof"},
      {"dq", "dq: direction of the q derivative, kDof"},
      {"dqd", "dqd: direction of the qd derivative, kDof"},
      {"pi", "pi: inertial parameters in the layout of inertial_parameters(), kInertialParameters"},
      {"p", "p: model parameters (see Parameters), of scalar type P"},
      {"p unread", "p: model parameters (see Parameters); not read, as the result depends on t alone"}};
  return docs;
}

bool is_vector_input(const std::string& in) {
  return in == "q" || in == "qd" || in == "qdd" || in == "tau" || in == "dq" || in == "dqd" || in == "pi";
}

// The template parameter of a vector input: DerivedQ, DerivedQd, DerivedQdd, DerivedTau.
std::string derived_type(const std::string& in) {
  std::string name = "Derived" + in;
  name[7] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[7])));
  return name;
}

// How an emitted function takes its inputs and names its scalar S.
struct Signature {
  std::string template_params;  ///< inside template <...>
  std::string scalar;           ///< S as the return type spells it
  std::string args;
  std::string docs;             ///< \tparam and \param lines
  std::string prologue;         ///< using S = ..., the static_asserts and the size check
  /// the spellings of the types above (template parameters, scalars) and the type each
  /// stands for in the double instance, in the order to bind them (bind_types)
  std::vector<std::pair<std::string, std::string>> double_types;
};

// The double instance's vector type of input `in`.
std::string double_vector(const std::string& in) {
  return fmt::format("Eigen::Matrix<double, {}, 1>", in == "pi" ? "kInertialParameters" : "kDof");
}

// Vector inputs are any Eigen vector expressions (Matrix, Map, segment, column) of
// kDof entries with one scalar type, q's; with parameters S is the common type of
// that scalar and P. A function of t alone keeps template <class S = double>.
Signature signature(const FunctionSpec& spec, ParamMode mode) {
  std::vector<std::string> vectors;
  for (const std::string& in : spec.inputs)
    if (is_vector_input(in)) vectors.push_back(in);
  const bool symbolic = mode == ParamMode::kSymbolic;
  if (!vectors.empty() && vectors.front() != "q")
    throw std::logic_error("emit: " + spec.name + " takes vectors but not q first");
  Signature sig;
  if (spec.inputs.empty()) {  // a function of the parameters alone (or of nothing)
    if (!symbolic) {
      sig.template_params = "class S = double";
      sig.scalar = "S";
      sig.docs = "/// \\tparam S: the result's scalar type, double unless given";
      sig.double_types = {{"S", "double"}};
      return sig;
    }
    sig.template_params = "class P";
    sig.scalar = "P";
    sig.args = "const Parameters<P>& p";
    sig.docs = "/// \\tparam P: the parameters' scalar type, and the result's\n/// \\param " + input_docs().at("p");
    sig.prologue = "  using S = P;\n";
    sig.double_types = {{"P", "double"}};
    return sig;
  }
  const std::string sq = vectors.empty() ? "S" : "typename DerivedQ::Scalar";
  std::vector<std::string> params;
  if (vectors.empty()) params.emplace_back("class S = double");
  for (const std::string& v : vectors) params.push_back("class " + derived_type(v));
  if (symbolic) params.emplace_back(vectors.empty() ? "class P = double" : "class P");
  for (std::size_t i = 0; i < params.size(); ++i) sig.template_params += (i ? ", " : "") + params[i];
  sig.scalar = symbolic && !vectors.empty() ? "detail::CommonScalar<" + sq + ", P>" : sq;
  // the compound spellings first, as they contain the template parameters' names
  // (t's type when no vector gives S, then the common scalar)
  if (vectors.empty()) sig.double_types.emplace_back("std::enable_if_t<true, S>", "double");
  if (sig.scalar != sq) sig.double_types.emplace_back(sig.scalar, "double");
  sig.double_types.emplace_back(sq, "double");
  for (const std::string& v : vectors) sig.double_types.emplace_back(derived_type(v), double_vector(v));
  if (symbolic) sig.double_types.emplace_back("P", "double");

  std::vector<std::string> inputs = spec.inputs;
  if (symbolic) inputs.emplace_back("p");
  std::string vector_list;
  for (const std::string& v : vectors) vector_list += (vector_list.empty() ? "" : ", ") + derived_type(v);
  if (vectors.empty()) {
    sig.docs += "/// \\tparam S: the scalar type of t and the result, double unless given\n";
    if (symbolic) sig.docs += "/// \\tparam P: the parameters' scalar type\n";
  } else {
    sig.docs += vectors.size() == 1
                    ? "/// \\tparam DerivedQ: an Eigen vector expression (Matrix, Map, segment, column) of kDof\n"
                      "/// entries, fixed or dynamic size\n"
                    : fmt::format("/// \\tparam {}: Eigen vector expressions (Matrix, Map, segment,\n"
                                  "/// column) of kDof entries, fixed or dynamic size, all of q's scalar type\n",
                                  vector_list);
    if (symbolic)
      sig.docs += "/// \\tparam P: the parameters' scalar type; S is the common type of q's scalar and P\n"
                  "/// (Eigen::ScalarBinaryOpTraits), e.g. an automatic-differentiation type with double q\n";
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const std::string& in = inputs[i];
    sig.args += i ? ", " : "";
    if (in == "p") sig.args += "const Parameters<P>& p";
    else if (in == "t") sig.args += fmt::format("const {}& t", vectors.empty() ? "std::enable_if_t<true, S>" : sq);
    else sig.args += fmt::format("const Eigen::MatrixBase<{}>& {}", derived_type(in), in);
    const std::string doc = in == "t" && vectors.empty() ? "t only" : in == "p" && vectors.empty() ? "p unread" : in;
    sig.docs += (i ? "\n" : "") + std::string("/// \\param ") + input_docs().at(doc);
  }
  if (vectors.empty()) return sig;

  // the static_asserts name the argument; a dynamic size is checked at run time
  sig.prologue = "  using S = " + sig.scalar + ";\n";
  std::string sizes;
  for (const std::string& v : vectors) {
    const std::string d = derived_type(v);
    if (v == "pi")
      sig.prologue += fmt::format(
          "  static_assert({0}::IsVectorAtCompileTime && ({0}::SizeAtCompileTime == kInertialParameters || "
          "{0}::SizeAtCompileTime == Eigen::Dynamic), \"pi must be a vector of kInertialParameters entries\");\n",
          d);
    else
      sig.prologue += fmt::format(
          "  static_assert(detail::kIsDofVector<{}>, \"{} must be a vector of kDof entries (fixed or dynamic size)\");\n", d, v);
    if (v != "q")
      sig.prologue += fmt::format(
          "  static_assert(std::is_same_v<typename {}::Scalar, typename DerivedQ::Scalar>, \"{} must have q's scalar type\");\n",
          d, v);
    sizes += (sizes.empty() ? "" : " && ") + v + (v == "pi" ? ".size() == kInertialParameters" : ".size() == kDof");
  }
  sig.prologue += fmt::format("  eigen_assert({} && \"{}: {} must have kDof entries\");\n", sizes, spec.name,
                              vectors.size() > 1 ? "the vectors" : "q");
  return sig;
}

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// `text` with each spelling of `types`, in turn, replaced by its type where it stands
// whole: not inside a longer name, nor after `::`
std::string bind_types(std::string text, const std::vector<std::pair<std::string, std::string>>& types) {
  for (const auto& [spelling, type] : types) {
    std::string bound;
    std::size_t done = 0;
    for (std::size_t at = text.find(spelling); at != std::string::npos; at = text.find(spelling, at + 1)) {
      const std::size_t end = at + spelling.size();
      const bool starts = at == 0 || !(is_name_char(text[at - 1]) || text[at - 1] == ':');
      const bool ends = end == text.size() || !is_name_char(text[end]);
      if (!starts || !ends || at < done) continue;
      bound.append(text, done, at - done);
      bound += type;
      done = end;
    }
    text = bound + text.substr(done);
  }
  return text;
}

// The explicit instantiation of the function `name` for double, `template R name(args);`:
// its return type and arguments as the template spells them, with the template
// parameters bound (vector inputs Eigen::Matrix<double, kDof, 1>, pi of
// kInertialParameters entries, S and P double). A parameter that no argument deduces
// (S of a function of t alone or of nothing) is given: name<double>.
std::string double_instance(const Signature& sig, const std::string& return_type, const std::string& name) {
  std::vector<std::string> given, pending;
  for (std::size_t from = 0; from < sig.template_params.size();) {
    const std::size_t comma = std::min(sig.template_params.find(", ", from), sig.template_params.size());
    const std::string param = sig.template_params.substr(from, comma - from);  // class X or class X = double
    const std::string id = param.substr(6, param.find(' ', 6) - 6);
    pending.push_back(bind_types(id, sig.double_types));
    if (sig.args.find("<" + id + ">") == std::string::npos) {  // not deduced from MatrixBase<X> or Parameters<X>
      given.insert(given.end(), pending.begin(), pending.end());
      pending.clear();
    }
    from = comma + 2;
  }
  return fmt::format("template {} {}{}({});", bind_types(return_type, sig.double_types), name,
                     given.empty() ? "" : fmt::format("<{}>", fmt::join(given, ", ")), bind_types(sig.args, sig.double_types));
}

}  // namespace

std::string ops_text(const OpCount& o) {
  return fmt::format("{} add, {} mul, {} div, {} trig, {} sqrt", o.adds, o.muls, o.divs, o.trig, o.sqrts);
}

namespace {

// a function whose template does arithmetic of its own states both parts
std::string ops_doc(const OpCount& body, const OpCount& in_template) {
  if (in_template.total() == 0) return ops_text(body);
  OpCount all = body;
  all += in_template;
  return fmt::format("{} in all, of which\n/// {} in the straight-line part and\n/// {} in the loops "
                     "(counted for this tree)",
                     ops_text(all), ops_text(body), ops_text(in_template));
}

}  // namespace

// In a // comment, a control character could start a new line of code and a
// trailing backslash would splice the next line into the comment: both become '?'.
std::string comment_text(std::string text) {
  for (char& ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f || c == '\\') ch = '?';
  }
  return text;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + string_literal(names[i]);
  return s;
}
namespace {

// the members of the result structs of model_info.hpp.in, in declaration order
const std::vector<std::string>& struct_members(const std::string& name) {
  static const std::map<std::string, std::vector<std::string>> members{
      {"InverseDynamicsDerivatives", {"dtau_dq", "dtau_dqd"}},
      {"ForwardDynamicsDerivatives", {"qdd", "dqdd_dq", "dqdd_dqd", "dqdd_dtau"}}};
  return members.at(name);
}

std::string element_lvalue(const std::string& result, const Shape& sh, std::size_t i) {
  const auto size = static_cast<std::size_t>(sh.n_rows * sh.n_cols);
  const std::size_t body = i / size, r = i % size / static_cast<std::size_t>(sh.n_cols),
                    c = i % static_cast<std::size_t>(sh.n_cols);
  const std::string base = sh.per_body ? fmt::format("{}[{}]", result, body) : result;
  if (sh.n_cols == 1) return sh.per_body ? fmt::format("{}({})", base, r) : fmt::format("{}[{}]", base, r);
  return fmt::format("{}({}, {})", base, r, c);
}

}  // namespace

// `called`: the operations of the emitted functions that spec's template calls
EmittedFunction emit_function(const Program& program, const FunctionSpec& spec, ParamMode mode,
                              const std::map<std::string, std::string>& tpl, CseCache& cache, const OpCount& called) {
  std::vector<Output> outputs;
  for (std::size_t i = 0; i < spec.values.size(); ++i)
    if (!spec.values[i].is_zero()) outputs.push_back({element_lvalue(spec.result, spec.shape, i), spec.values[i]});
  for (const Field& f : spec.fields)
    for (std::size_t i = 0; i < f.values.size(); ++i)
      if (!f.values[i].is_zero()) outputs.push_back({element_lvalue(spec.result + "." + f.name, f.shape, i), f.values[i]});
  outputs.insert(outputs.end(), spec.extra.begin(), spec.extra.end());
  const EmittedBody body = emit_body(program, outputs, &cache);

  const Signature sig = signature(spec, mode);
  std::vector<std::string> inputs = spec.inputs;
  if (mode == ParamMode::kSymbolic) inputs.emplace_back("p");
  std::string unused;
  for (const std::string& in : inputs) {
    const auto& own = spec.template_inputs;
    if (!body.uses(in) && std::find(own.begin(), own.end(), in) == own.end())
      unused += fmt::format("  static_cast<void>({});\n", in);
  }
  const bool time_only = !spec.inputs.empty() && std::none_of(spec.inputs.begin(), spec.inputs.end(), is_vector_input);
  if (time_only && body.uses("p"))  // its docs say that p is not read
    throw std::logic_error("emit: " + spec.name + " of t alone reads the parameters");
  const std::string element = fmt::format("Eigen::Matrix<S, {}, {}>", spec.shape.rows, spec.shape.cols);
  const std::string returned = fmt::format("Eigen::Matrix<{}, {}, {}>", sig.scalar, spec.shape.rows, spec.shape.cols);
  OpCount in_template = spec.template_ops;
  in_template += called;
  std::string ops_line = ops_doc(body.ops, in_template);
  for (const auto& [name, times] : spec.calls)
    ops_line += fmt::format(",\n/// the loops' count including {} call{} of {}", times, times == 1 ? "" : "s", name);
  std::map<std::string, std::string> values{
      {"BRIEF", spec.brief}, {"PARAM_DOCS", sig.docs}, {"RETURN_DOC", spec.return_doc},
      {"OPS", ops_line}, {"TEMPLATE_PARAMS", sig.template_params}, {"NAME", spec.name},
      {"ARGS", sig.args}, {"PROLOGUE", sig.prologue}, {"UNUSED", unused}, {"RESULT", spec.result}, {"BODY", body.code}};
  values.insert(spec.template_values.begin(), spec.template_values.end());
  const std::string file = !spec.template_file.empty() ? spec.template_file
                           : !spec.fields.empty()      ? "struct_function.in"
                           : spec.shape.per_body       ? "array_function.in"
                                                       : "function.in";
  if (file == "forward_dynamics_loop.in" || file == "forward_dynamics_derivatives_loop.in") {
    values.emplace("LINKS", "");  // M and V + G straight-line unless on the tree loops (tree_loops.cpp)
    values.emplace("FILL", "");
  }
  if (!spec.result_struct.empty()) {
    // a struct of matrices: the members the body writes zeroed first; NaN in all of them where the template says so
    std::string zero, nan;
    for (const Field& f : spec.fields) zero += fmt::format("  {}.{}.setZero();\n", spec.result, f.name);
    for (const std::string& member : struct_members(spec.result_struct))
      nan += fmt::format("      {}.{}.setConstant(nan);\n", spec.result, member);
    values.emplace("RETURN_TYPE", fmt::format("{}<{}>", spec.result_struct, sig.scalar));
    values.emplace("RESULT_TYPE", fmt::format("{}<S>", spec.result_struct));
    if (file == "struct_function.in") values.emplace("PRE", spec.pre);
    if (file == "struct_function.in" || file == "forward_dynamics_derivatives.in") values.emplace("ZERO", zero);
    if (file == "forward_dynamics_derivatives.in" || file == "forward_dynamics_derivatives_loop.in")
      values.emplace("NAN", nan);
    if (file == "forward_dynamics_derivatives_loop.in")
      values.emplace("PARTIALS",  // unless on the links of the tree loops (tree_loops.cpp)
                     fmt::format("inverse_dynamics_derivatives(q.template cast<S>(), qd.template cast<S>(), {}.qdd{})",
                                 spec.result, mode == ParamMode::kSymbolic ? ", p" : ""));
  } else if (file == "regressor_loop.in") {
    const bool blocks = values.erase("BLOCKS") > 0;
    values.emplace("RETURN_TYPE", blocks ? fmt::format("std::array<Eigen::Matrix<{}, kDof, 10>, kMovingBodyCount>", sig.scalar)
                                         : returned);
    values.emplace("RESULT_TYPE", blocks ? "std::array<Eigen::Matrix<S, kDof, 10>, kMovingBodyCount>" : element);
    values.emplace("STORE", blocks ? spec.result + "[c / 10].col(c % 10)" : spec.result + ".col(c)");
    values.emplace("P", mode == ParamMode::kSymbolic ? ", p" : "");
  } else if (spec.shape.per_body) {
    values.emplace("ELEMENT_TYPE", element);
    values.emplace("RETURN_TYPE", fmt::format("std::array<{}, kBodies>", returned));
  } else {
    values.emplace("RETURN_TYPE", returned);
    values.emplace("RESULT_TYPE", element);
    if (spec.template_file.empty() || file == "tree_function.in" || file == "kane_tree.in")
      values.emplace("PRE", spec.pre);  // a template of its own states its own
  }
  OpCount ops = body.ops;
  ops += in_template;
  std::string code = fill_template(tpl.at(file), values, file);
  // the instance names the function as it is declared: every template must spell it so
  const std::string& return_type = values.at("RETURN_TYPE");
  if (code.find(fmt::format("template <{}>\n{} {}({}) {{", sig.template_params, return_type, spec.name, sig.args)) ==
      std::string::npos)
    throw std::logic_error("emit: " + file + " does not declare " + spec.name + " from its signature");
  return {spec.name, spec.file, ops, std::move(code), double_instance(sig, return_type, spec.name)};
}

std::string parameters_block(const Model& model, const std::string& parameters_template) {
  std::string defaults;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    const Eigen::Matrix3d& i = body.inertia;
    defaults += fmt::format("  p.mass[{}] = {};  // {}\n", b, format_double(body.mass), comment_text(body.name));
    defaults += fmt::format("  p.com[{}] = {{{}, {}, {}}};\n", b, format_double(body.com.x()), format_double(body.com.y()),
                            format_double(body.com.z()));
    defaults += fmt::format("  p.inertia[{}] = {{{}, {}, {}, {}, {}, {}}};\n", b, format_double(i(0, 0)), format_double(i(1, 1)),
                            format_double(i(2, 2)), format_double(0.5 * (i(0, 1) + i(1, 0))),
                            format_double(0.5 * (i(0, 2) + i(2, 0))), format_double(0.5 * (i(1, 2) + i(2, 1))));
  }
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const Eigen::Vector3d& o = model.joints[j].origin_xyz;
    defaults += fmt::format("  p.origin[{}] = {{{}, {}, {}}};  // {}\n", j, format_double(o.x()), format_double(o.y()),
                            format_double(o.z()), comment_text(model.joints[j].name));
  }
  if (!defaults.empty()) defaults.pop_back();  // the template adds the newline
  return fill_template(parameters_template, {{"NJ", std::to_string(model.joints.size())}, {"DEFAULTS", defaults}},
                       "parameters.in");
}

}  // namespace mbgen
