// `mbgen generate MODEL --out DIR [--constraints FILE] [--instances]`: emit the
// closed-form dynamics headers (and the constraint terms of a constraints file, and
// one translation unit per function with its double instance).
#include "cli.hpp"

#include "constraint_io.hpp"
#include "generate.hpp"
#include "model_io.hpp"
#include "templates.hpp"

#include <fmt/format.h>

#include <csignal>
#include <cmath>
#include <iostream>
#include <memory>

namespace mbgen::cli {

namespace {

// The signal that interrupted generation (0: none). Set by the handler only.
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) { g_signal = sig; }

// SIGINT and SIGTERM set g_signal while generating; the previous handlers
// come back when it goes out of scope.
class InterruptScope {
 public:
  InterruptScope() {
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &old_int_);
    ::sigaction(SIGTERM, &sa, &old_term_);
  }
  ~InterruptScope() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

struct GenerateCliOptions {
  std::string model;
  std::string constraints;
  std::string out;
  std::string name;
  std::string params = "numeric";
  std::string subject;
  std::vector<double> gravity;
  std::string templates;
  std::size_t max_temporaries = kDefaultMaxTemporaries;
  std::string inertia = "strict";
  double snap_angles = 0.0;
  std::string derivatives = "auto";
  std::string dynamics = "auto";
  bool instances = false;
};

int run_generate(const GenerateCliOptions& o) {
  check_out_dir(o.out);
  const std::filesystem::path model_path(o.model);
  const std::string name = o.name.empty() ? model_path.stem().string() : o.name;
  if (!is_identifier(name)) {
    if (o.name.empty())
      throw UsageError(fmt::format("the model file's stem '{}' is not a C++ identifier: pass --name ID "
                                   "([A-Za-z_][A-Za-z0-9_]*, at most 64 characters)", name));
    throw UsageError(fmt::format("--name '{}': must be a C++ identifier ([A-Za-z_][A-Za-z0-9_]*, at most 64 characters)", name));
  }
  LoadOptions load;
  load.subject = o.subject;
  load.validation = validation_options(o.inertia);
  apply_snap_angles(o.snap_angles, load);
  if (!o.gravity.empty()) load.gravity = finite_gravity(o.gravity);
  const Model model = load_model(o.model, load);
  // a bad constraints file stops here, before anything is derived or written
  const ConstraintSet constraints = o.constraints.empty() ? ConstraintSet{} : load_constraints(o.constraints, model).constraints;
  if (!o.constraints.empty() && constraints.size() == 0)
    throw ModelError(o.constraints, 0, "constraints", "the list is empty: there is nothing to generate");

  GenerateOptions g;
  g.name = name;
  g.mode = o.params == "symbolic" ? ParamMode::kSymbolic : ParamMode::kNumeric;
  g.template_dir = o.templates.empty() ? default_template_dir() : std::filesystem::path(o.templates);
  g.model_file_name = model_path.filename().string();
  g.model_text = read_text_file(model_path);
  if (!o.constraints.empty()) {
    g.constraints = constraints;
    g.constraints_file_name = std::filesystem::path(o.constraints).filename().string();
    g.constraints_text = read_text_file(o.constraints);
  }
  g.derivatives = o.derivatives == "loop"       ? DerivativeChoice::kLoop
                  : o.derivatives == "unrolled" ? DerivativeChoice::kUnrolled
                                                : DerivativeChoice::kAuto;
  g.dynamics = o.dynamics == "loop" ? LoopChoice::kLoop : o.dynamics == "unrolled" ? LoopChoice::kUnrolled : LoopChoice::kAuto;
  g.option_summary = fmt::format("{}, params {}{}{}{}{}{}", o.subject.empty() ? "default subject" : "subject " + o.subject, o.params,
                                 o.gravity.empty() ? "" : fmt::format(", gravity [{}, {}, {}]", o.gravity[0], o.gravity[1], o.gravity[2]),
                                 o.inertia == "lenient" ? ", inertia lenient" : "",
                                 o.snap_angles > 0.0 ? fmt::format(", snap angles {:g}", o.snap_angles) : "",
                                 o.derivatives == "auto" ? "" : ", derivatives " + o.derivatives,
                                 o.dynamics == "auto" ? "" : ", dynamics " + o.dynamics);
  g.progress = [](const std::string& line) { std::cerr << "mbgen generate: " << line << "\n"; };
  g.max_temporaries = o.max_temporaries;
  g.instances = o.instances;
  g.interrupted = [] { return g_signal != 0; };

  const std::vector<GeneratedFile> files = generate_headers(model, g);
  write_generated(o.out, files, g.interrupted);
  for (const GeneratedFile& f : files) std::cout << (std::filesystem::path(o.out) / f.relative_path).string() << "\n";
  return kExitOk;
}

}  // namespace

void add_generate_command(CLI::App& app, int& result) {
  auto opts = std::make_shared<GenerateCliOptions>();
  CLI::App* cmd = app.add_subcommand("generate", "Derive M, V, G and inverse dynamics and emit C++ headers");
  cmd->add_option("MODEL", opts->model, "model file (.yaml, .yml or .urdf)")->required();
  cmd->add_option("--out", opts->out, "output folder; writes OUT/ID.hpp and OUT/ID/*.hpp")->required();
  cmd->add_option("--constraints", opts->constraints,
                  "constraints file (models/constraints.md): also emit ID/constraints.hpp with constraint_phi, "
                  "constraint_jacobian, constraint_bias, constraint_phi_t, constraint_phi_tt");
  cmd->add_option("--name", opts->name, "identifier ID: namespace mbgen::models::ID and file stem (default: model file stem)");
  cmd->add_option("--params", opts->params, "numeric: parameters folded into constants; symbolic: a Parameters argument")
      ->check(CLI::IsMember({"numeric", "symbolic"}));
  cmd->add_option("--subject", opts->subject, "subject to scale a YAML model for (default: the file's)");
  cmd->add_option("--gravity", opts->gravity, "gravity X Y Z in m/s^2, world frame (URDF default 0 0 -9.81)")->expected(3);
  add_inertia_option(*cmd, opts->inertia);
  add_snap_angles_option(*cmd, opts->snap_angles);
  cmd->add_option("--derivatives", opts->derivatives,
                  "auto: the derivative functions unrolled or as loops over the tree by their size (loops past 12000 "
                  "operations); unrolled or loop: that form for all of them (loops compile faster)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "unrolled", "loop"}));
  cmd->add_option("--dynamics", opts->dynamics,
                  "auto: M, V, G, inverse dynamics, bias, Kane's a, b and c, forward dynamics and the CoM and angular "
                  "Jacobians unrolled or, for a large tree (past 20000 operations + 5 per entry), as loops over the "
                  "tree; unrolled or loop: that form for all")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "unrolled", "loop"}));
  cmd->add_flag("--instances", opts->instances,
               "also write OUT/ID/instances/FUNCTION.cpp, one translation unit per function holding its explicit "
               "instantiation for double vectors (Eigen::Matrix<double, kDof, 1>) and parameters: compile them "
               "(in parallel) into a library and define MBGEN_SEPARATE_ID (ID in upper case) where the headers "
               "are included, and calls with those types use them instead of compiling their own "
               "(mbgen_add_model SEPARATE does this); the headers are the same with or without");
  cmd->add_option("--templates", opts->templates, "templates folder (default: the installed or source templates/)");
  cmd->add_option("--max-temporaries", opts->max_temporaries,
                  "expression-size limit: most intermediate quantities the derivation may create")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}));
  cmd->callback([opts, &result]() {
    const InterruptScope interrupts;
    result = report_errors([&] {
      try {
        return run_generate(*opts);
      } catch (const Interrupted&) {
        const int sig = g_signal != 0 ? static_cast<int>(g_signal) : SIGINT;
        std::cerr << fmt::format("mbgen: generate: interrupted by {}; no files were written\n",
                                 sig == SIGTERM ? "SIGTERM" : "SIGINT");
        return 128 + sig;
      } catch (const TemplateError& e) {
        std::cerr << "mbgen: error: template: " << e.what() << "\n";
        return kExitFailure;
      }
    });
  });
}

}  // namespace mbgen::cli
