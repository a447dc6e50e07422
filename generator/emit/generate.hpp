// `mbgen generate`: model (and optionally a constraints file) -> derivation ->
// emission through templates/ -> header files. Output is a pure function of
// the model, the constraints, the options and the templates (byte-identical on
// every run).
#pragma once

#include "dynamics_derivatives.hpp"
#include "emit_cpp.hpp"
#include "emit_function.hpp"
#include "program.hpp"
#include "sym_model.hpp"
#include "tree_loops.hpp"

#include <mbgen/constraint_set.hpp>
#include <mbgen/model.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mbgen {

/// Most degrees of freedom `mbgen generate` derives closed forms for: beyond
/// this the symbolic cost and the emitted headers are out of proportion.
inline constexpr int kMaxGenerateDof = 64;

struct GenerateOptions {
  std::string name;                     ///< C++ identifier: namespace and file stem
  ParamMode mode = ParamMode::kNumeric;
  std::filesystem::path template_dir;   ///< templates/*.in
  std::string model_file_name;          ///< shown in the banner (no directories)
  std::string model_text;               ///< the model file's bytes, hashed into the banner
  std::string option_summary;           ///< e.g. "subject C, params numeric"
  std::function<void(const std::string&)> progress;  ///< one line per step (stderr in the CLI)
  std::size_t max_temporaries = kDefaultMaxTemporaries;  ///< expression-size cap (Program temporaries)
  std::function<bool()> interrupted;  ///< polled while deriving and emitting; true throws Interrupted
  ConstraintSet constraints;          ///< rows of the constraint_* functions; none: no constraints.hpp
  std::string constraints_file_name;  ///< shown in the banner (no directories) when there are rows
  std::string constraints_text;       ///< the constraints file's bytes, hashed into the banner
  DerivativeChoice derivatives = DerivativeChoice::kAuto;  ///< form of the derivative functions
  LoopChoice dynamics = LoopChoice::kAuto;  ///< form of M, V, G, tau, bias, Kane's a, forward dynamics
  /// also ID/instances/<function>.cpp for every function: its explicit instantiation for double
  /// (the headers are the same bytes either way)
  bool instances = false;
};

struct GeneratedFile {
  std::filesystem::path relative_path;  ///< e.g. "chinup14.hpp", "chinup14/mass_matrix.hpp"
  std::string content;
};

/// The macro that makes the quantity headers of model `name` declare their functions'
/// double instances extern (compiled in ID/instances/*.cpp): MBGEN_SEPARATE_ and the
/// name in upper case.
std::string separate_macro(const std::string& name);

/// True for a valid C++ identifier that is safe as a file name.
bool is_identifier(const std::string& s);

/// Derives and emits every header in memory (and with options.instances one
/// translation unit per function, ID/instances/<function>.cpp); with constraint rows also
/// ID/constraints.hpp (constraint_phi, constraint_jacobian, constraint_bias,
/// constraint_phi_t, constraint_phi_tt). Throws ModelError (naming
/// options.model_file_name) when the model has more than kMaxGenerateDof
/// degrees of freedom or needs more than options.max_temporaries temporaries,
/// std::invalid_argument when a constraint row names a body or coordinate the
/// model does not have, and Interrupted when options.interrupted() turns true.
std::vector<GeneratedFile> generate_headers(const Model& model, const GenerateOptions& options);

/// Writes the files under `out_dir`, after checking that every path stays
/// inside `out_dir`: all of them first to temporary files beside their
/// targets, then renamed into place. If `interrupted` turns true or a write
/// fails before the renames, the temporaries are removed and nothing changes.
void write_generated(const std::filesystem::path& out_dir, const std::vector<GeneratedFile>& files,
                     const std::function<bool()>& interrupted = {});

/// SHA-256 of the bytes, as 64 lowercase hex digits.
std::string sha256_hex(const std::string& bytes);

}  // namespace mbgen
