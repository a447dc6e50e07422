#include "generate.hpp"

#include "cse.hpp"
#include "emit_function.hpp"
#include "forward_dynamics.hpp"
#include "function_specs.hpp"
#include "mimic_system.hpp"
#include "model_io.hpp"
#include "program.hpp"
#include "templates.hpp"
#include "tree_loops.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

namespace mbgen {

std::string separate_macro(const std::string& name) {
  std::string macro = "MBGEN_SEPARATE_" + name;
  for (char& c : macro) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return macro;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  if (!(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

namespace {

// operations of M, V + G and tau together (what forward and inverse dynamics cost)
long dynamics_flops(const Program& program, const Dynamics& d) {
  std::vector<GiNaC::ex> all = d.mass_matrix;
  all.insert(all.end(), d.bias.begin(), d.bias.end());
  all.insert(all.end(), d.inverse_dynamics.begin(), d.inverse_dynamics.end());
  return count_flops(program, all);
}

// derivation and emission, after generate_headers has checked the limits
// (mimic: the reduced system of a model with mimic joints, else null)
std::vector<GeneratedFile> emit_all(const Model& model, const GenerateOptions& options, const SymModel& sm,
                                    const MimicSystem* mimic, Program& program,
                                    std::map<std::string, std::string>& tpl, std::string hashed,
                                    const std::function<void(const std::string&)>& progress,
                                    const std::function<void()>& check_interrupt) {
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); };
  auto start = Clock::now();
  // the joint-space dynamics in the model's body frames or in frames turned to put every joint
  // axis along z (SymModel::with_axes_along_z), whichever costs fewer operations for M, V + G
  // and tau together (ties: the model's frames); the derivatives follow the choice. Both are
  // counted in programs of their own, so that the chosen derivation alone enters `program`
  // (a model that keeps its frames gets the same program, and header, as without the choice).
  // With symbolic parameters the model's frames: the turned CoMs, inertias and origins would be
  // sums of parameters, whose GiNaC normal form (the sign of their content) varies from run to run.
  const SymModel turned = sm.with_axes_along_z();
  long own_flops = 0, along_z_flops = 0;
  if (options.mode == ParamMode::kNumeric) {
    Program own_program, along_z_program;
    for (Program* p : {&own_program, &along_z_program}) {
      p->set_max_temporaries(options.max_temporaries);
      p->set_interrupt_check(options.interrupted);
    }
    own_flops = dynamics_flops(own_program, derive_dynamics(sm, own_program));
    along_z_flops = dynamics_flops(along_z_program, derive_dynamics(turned, along_z_program));
  }
  const SymModel* frames = along_z_flops < own_flops ? &turned : &sm;
  const Dynamics d = derive_dynamics(*frames, program);
  progress(fmt::format("Newton-Euler/CRBA: {} temporaries, {:.2f} s; in {}", program.temps().size(), seconds(start),
                       options.mode == ParamMode::kSymbolic ? "the model's body frames (symbolic parameters)"
                       : frames == &sm
                           ? fmt::format("the model's body frames ({} operations for M, V + G and tau; {} with the axes "
                                         "along z)", own_flops, along_z_flops)
                           : fmt::format("body frames turned to put every joint axis along z ({} operations for M, "
                                         "V + G and tau; {} in the model's frames)", along_z_flops, own_flops)));
  // Kane's method on world kinematics (those of the kinematics functions in the model's frames)
  start = Clock::now();
  const Kinematics kin = derive_kinematics(sm, joint_frames(sm, program), program, KinematicsOrder::kAcceleration);
  const PartialVelocities pv = partial_velocities(sm, kin, program);
  // (Kane's matrices are joint-space too: in the frames chosen for the dynamics)
  const Kane kane = frames == &sm ? kane_equations(sm, kin, program)
                                  : kane_equations(turned, derive_kinematics(turned, joint_frames(turned, program), program,
                                                                             KinematicsOrder::kAcceleration),
                                                   program);
  progress(fmt::format("kinematics and Kane: {} temporaries in all, {:.2f} s", program.temps().size(), seconds(start)));
  std::vector<FunctionSpec> specs{
      {"mass_matrix", "mass_matrix", "Joint-space mass matrix M(q) (composite rigid bodies).", {"q"},
       "M, kDof x kDof, symmetric positive definite", "M", matrix_shape(model.dof()), d.mass_matrix},
      {"coriolis", "coriolis", "Coriolis and centrifugal forces V(q, qd) (no gravity).", {"q", "qd"},
       "V, kDof: tau = M(q) qdd + V(q, qd) + G(q)", "V", vector_shape(model.dof()), d.coriolis},
      {"gravity", "gravity", "Gravity loading G(q) = dU/dq.", {"q"}, "G, kDof", "G", vector_shape(model.dof()),
       d.gravity},
      {"inverse_dynamics", "inverse_dynamics",
       "Inverse dynamics tau = M(q) qdd + V(q, qd) + G(q) (recursive Newton-Euler).", {"q", "qd", "qdd"},
       "tau, kDof: joint forces (N) and torques (N m)", "tau", vector_shape(model.dof()), d.inverse_dynamics}};
  for (FunctionSpec& s : dynamics_extra_specs(sm, d, program)) specs.push_back(std::move(s));
  for (FunctionSpec& s : kane_specs(kane)) specs.push_back(std::move(s));
  for (FunctionSpec& s : kinematics_specs(sm, kin, pv)) specs.push_back(std::move(s));
  start = Clock::now();
  for (FunctionSpec& s : derivative_specs(sm, *frames, d, program, options.derivatives)) specs.push_back(std::move(s));
  progress(fmt::format("derivatives and regressor: {} temporaries in all, {:.2f} s", program.temps().size(),
                       seconds(start)));
  // constraint terms on the same world kinematics, with t the time symbol of the emitted functions
  const bool constrained = options.constraints.size() > 0;
  std::vector<std::string> constraint_names;
  std::string constraint_holonomic;
  if (constrained) {
    start = Clock::now();
    const GiNaC::realsymbol t("t");
    const SymConstraints c = derive_constraints(sm, kin, program, options.constraints, t);
    progress(fmt::format("constraints: {} rows, {} temporaries in all, {:.2f} s", c.phi.size(), program.temps().size(),
                         seconds(start)));
    for (FunctionSpec& s : constraint_specs(c, model.dof())) specs.push_back(std::move(s));
    for (const ConstraintRow& row : options.constraints.rows) {
      constraint_names.push_back(row.label);
      constraint_holonomic += std::string(constraint_holonomic.empty() ? "" : ", ") + (row.holonomic() ? "true" : "false");
    }
  }
  const bool tree_loops = apply_tree_loops(specs, sm, *frames, program, options.dynamics);
  if (mimic) {
    start = Clock::now();
    mimic->reduce(specs, program);
    progress(fmt::format("reduced to {} independent coordinates ({} mimic joints): {} temporaries in all, {:.2f} s",
                         mimic->reduction().dof(), model.mimics.size(), program.temps().size(), seconds(start)));
  }
  if (tree_loops) {
    const std::string default_fd = forward_dynamics_template(mimic ? mimic->factor_tree() : model);
    const bool converted_fd = std::any_of(specs.begin(), specs.end(), [&](const FunctionSpec& s) {
      return s.name == "forward_dynamics" && s.template_file != default_fd;
    });
    std::vector<std::string> extra{"tree_loops.in", "tree_function.in"};
    if (converted_fd) extra.emplace_back("forward_dynamics_loop.in");
    for (const char* t : {"jacobians_tree.in", "kane_tree.in"})
      if (std::any_of(specs.begin(), specs.end(), [&](const FunctionSpec& s) { return s.template_file == t; }))
        extra.emplace_back(t);
    for (const std::string& t : extra) hashed += t + '\0' + tpl[t] + '\0';
  }
  const std::string hash = sha256_hex(hashed);

  std::vector<EmittedFunction> functions;
  CseCache cache;  // the functions share most of the program's nodes
  for (const FunctionSpec& spec : specs) {
    check_interrupt();
    progress("emitting " + spec.name);
    OpCount called;
    for (const std::pair<std::string, long>& call : spec.calls) {
      const std::string& name = call.first;  // (a structured binding cannot be captured in C++17)
      const auto f = std::find_if(functions.begin(), functions.end(), [&](const EmittedFunction& e) { return e.name == name; });
      if (f == functions.end()) throw std::logic_error("emit: " + spec.name + " calls " + name + ", not emitted before it");
      for (long k = 0; k < call.second; ++k) called += f->ops;
    }
    functions.push_back(emit_function(program, spec, options.mode, tpl, cache, called));
  }

  const std::string sources =
      constrained ? fmt::format("{} with constraints {}", comment_text(options.model_file_name),
                                comment_text(options.constraints_file_name))
                  : comment_text(options.model_file_name);
  auto banner = [&](const std::vector<const EmittedFunction*>& fs) {
    std::string b = fmt::format("// DO NOT EDIT: generated by mbgen {} from {} ({}).\n// SHA-256 of model, {}options and "
                                "templates: {}\n",
                                MBGEN_VERSION, sources, comment_text(options.option_summary),
                                constrained ? "constraints, " : "", hash);
    if (mimic) {
      b += "// Mimic joints, not coordinates (kMimics):\n";
      for (const std::string& line : mimic->relations()) b += "//   " + comment_text(line) + "\n";
    }
    if (!fs.empty()) b += "// Operation counts:\n";
    for (const EmittedFunction* f : fs) b += fmt::format("//   {}: {}\n", f->name, ops_text(f->ops));
    b.pop_back();
    return b;
  };

  std::vector<GeneratedFile> files;
  const std::string dir = options.name + "/";
  std::vector<std::string> body_names;
  for (const Body& b : model.bodies) body_names.push_back(b.name);
  const std::vector<std::size_t> moving = moving_bodies(model);
  std::vector<std::string> coordinate_names = model.coordinate_names();
  if (mimic) {
    coordinate_names.clear();
    for (int k : mimic->reduction().independent) coordinate_names.push_back(model.coordinate_joint(k).name);
  }
  std::string moving_list;
  for (std::size_t k = 0; k < moving.size(); ++k) moving_list += (k ? ", " : "") + std::to_string(moving[k]);
  const std::map<std::string, std::string> info{
      {"BANNER", banner({})},
      {"MODEL", options.name},
      {"NQ", std::to_string(mimic ? mimic->reduction().dof() : model.dof())},
      {"NB", std::to_string(model.bodies.size())},
      {"JOINT_NAMES", quoted_list(coordinate_names)},
      {"BODY_NAMES", quoted_list(body_names)},
      {"NMB", std::to_string(moving.size())},
      {"MOVING_BODIES", moving_list},
      {"NC", std::to_string(constraint_names.size())},
      {"CONSTRAINT_NAMES", quoted_list(constraint_names)},
      {"CONSTRAINT_HOLONOMIC", constraint_holonomic},
      {"GRAVITY", fmt::format("{}, {}, {}", format_double(model.gravity.x()), format_double(model.gravity.y()),
                              format_double(model.gravity.z()))},
      {"PARAMETERS", (mimic ? mimic->table() : "") +
                         (options.mode == ParamMode::kSymbolic ? parameters_block(model, tpl["parameters.in"]) : "") +
                         (tree_loops ? tree_loops_block(sm, tpl["tree_loops.in"]) : "")}};
  files.push_back({dir + "model_info.hpp", fill_template(tpl["model_info.hpp.in"], info, "model_info.hpp.in")});

  // one header per quantity, holding its functions in spec order
  std::string includes = fmt::format("#include \"{}model_info.hpp\"\n", dir);
  std::vector<const EmittedFunction*> all;
  std::vector<std::string> file_order;
  for (const EmittedFunction& f : functions) {
    all.push_back(&f);
    if (std::find(file_order.begin(), file_order.end(), f.file) == file_order.end()) file_order.push_back(f.file);
  }
  const std::string separate = separate_macro(options.name);
  for (const std::string& file : file_order) {
    std::vector<const EmittedFunction*> in_file;
    std::string code, externs;
    for (const EmittedFunction& f : functions)
      if (f.file == file) {
        in_file.push_back(&f);
        code += (code.empty() ? "" : "\n") + f.code;
        externs += (externs.empty() ? "extern " : "\nextern ") + f.instance;
      }
    const std::map<std::string, std::string> values{{"BANNER", banner(in_file)},
                                                    {"MODEL", options.name},
                                                    {"FUNCTIONS", code},
                                                    {"SEPARATE", separate},
                                                    {"EXTERN_INSTANCES", externs}};
    files.push_back({dir + file + ".hpp", fill_template(tpl["quantity.hpp.in"], values, "quantity.hpp.in")});
    includes += fmt::format("#include \"{}{}.hpp\"\n", dir, file);
  }
  includes.pop_back();
  files.insert(files.begin(), {options.name + ".hpp", fill_template(tpl["umbrella.hpp.in"],
                                                                     {{"BANNER", banner(all)}, {"MODEL", options.name}, {"INCLUDES", includes}},
                                                                     "umbrella.hpp.in")});
  // one translation unit per function: its explicit instantiation for double
  if (options.instances)
    for (const EmittedFunction& f : functions)
      files.push_back({dir + "instances/" + f.name + ".cpp",
                       fill_template(tpl["instance.cpp.in"],
                                     {{"BANNER", banner({&f})}, {"MODEL", options.name}, {"NAME", f.name},
                                      {"FILE", f.file}, {"SEPARATE", separate}, {"INSTANCE", f.instance}},
                                     "instance.cpp.in")});
  return files;
}

}  // namespace

std::vector<GeneratedFile> generate_headers(const Model& model, const GenerateOptions& options) {
  if (!is_identifier(options.name))
    throw std::invalid_argument(fmt::format("--name '{}' is not a C++ identifier", options.name));
  auto progress = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  const auto check_interrupt = [&] {
    if (options.interrupted && options.interrupted()) throw Interrupted("interrupted");
  };
  if (model.dof() > kMaxGenerateDof)
    throw ModelError(options.model_file_name, 0, "",
                     fmt::format("{} degrees of freedom, more than the limit of {} for mbgen generate", model.dof(),
                                 kMaxGenerateDof));
  // the loader checks the names; this guards callers that build rows themselves
  for (const ConstraintRow& row : options.constraints.rows) {
    const bool point_row = row.kind == RowKind::kPointProjection || row.kind == RowKind::kPointVelocity;
    bool valid = !point_row || (row.body >= 0 && static_cast<std::size_t>(row.body) < model.bodies.size());
    for (const auto& weight : row.weights) valid = valid && weight.first >= 0 && weight.first < model.dof();
    if (!valid) throw std::invalid_argument(fmt::format("constraint row '{}': no such body or coordinate", row.label));
  }

  // templates, read once; their bytes go into the banner hash
  // (the derivative functions' form depends on the derived inverse dynamics: all their templates)
  const std::vector<std::string> template_names{
      "umbrella.hpp.in", "model_info.hpp.in", "parameters.in", "quantity.hpp.in", "instance.cpp.in", "function.in",
      "array_function.in", "struct_function.in",
      forward_dynamics_template(model.mimics.empty() ? model : MimicSystem::factor_tree_of(model)),
      "forward_dynamics_derivatives.in",
      "forward_dynamics_derivatives_loop.in", "inverse_dynamics_derivatives_loop.in", "regressor_loop.in"};
  // (only the forward-dynamics template the model uses: editing the other changes none of its bytes)
  std::map<std::string, std::string> tpl;
  std::string hashed = options.model_text + '\0' + options.option_summary + '\0';
  if (options.constraints.size() > 0)
    hashed += std::string("constraints") + '\0' + options.constraints_file_name + '\0' + options.constraints_text + '\0';
  for (const std::string& t : template_names) {
    tpl[t] = read_text_file(options.template_dir / t);
    hashed += t + '\0' + tpl[t] + '\0';
  }
  // the large-tree forms' templates, hashed after these where a function uses them (emit_all)
  for (const char* t : {"tree_loops.in", "tree_function.in", "forward_dynamics_loop.in", "jacobians_tree.in", "kane_tree.in"})
    if (!tpl.count(t)) tpl[t] = read_text_file(options.template_dir / t);

  // one Program for all derivations: hash-consing shares the joint frames and
  // body kinematics between Newton-Euler, Kane and the kinematics functions
  progress(fmt::format("deriving dynamics of {} ({} dof, {} bodies)", options.name, model.dof(), model.bodies.size()));
  const SymModel sm(model, options.mode);
  const std::unique_ptr<MimicSystem> mimic = model.mimics.empty() ? nullptr : std::make_unique<MimicSystem>(sm);
  Program program;
  program.set_max_temporaries(options.max_temporaries);
  program.set_interrupt_check(options.interrupted);
  try {
    return emit_all(model, options, sm, mimic.get(), program, tpl, hashed, progress, check_interrupt);
  } catch (const ExpressionLimitError& e) {
    throw ModelError(options.model_file_name, 0, "",
                     fmt::format("expression size: {} (--max-temporaries {}); the model is too large to generate",
                                 e.what(), options.max_temporaries));
  }
}

}  // namespace mbgen
