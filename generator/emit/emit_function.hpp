// One emitted function: a FunctionSpec through its template (signature, documentation,
// operation counts, the double instance), and the banner and parameter text the headers share.
#pragma once

#include "emit_cpp.hpp"
#include "function_specs.hpp"
#include "program.hpp"

#include <mbgen/model.hpp>

#include <map>
#include <string>
#include <vector>

namespace mbgen {

/// One emitted function with its documentation.
struct EmittedFunction {
  std::string name;
  std::string file;  ///< per-quantity header stem
  OpCount ops;
  std::string code;  ///< the whole function, from the function template
  /// its explicit instantiation for double vectors and parameters, `template R name(args);`
  std::string instance;
};

/// `spec` through its template (tpl: the templates by file name): the straight-line body from
/// `program` (sharing `cache` with the functions emitted before), the signature and its
/// documentation, the operation counts (`called`: those of the emitted functions that spec's
/// template calls) and the double instance.
EmittedFunction emit_function(const Program& program, const FunctionSpec& spec, ParamMode mode,
                              const std::map<std::string, std::string>& tpl, CseCache& cache, const OpCount& called);

/// "A add, M mul, D div, T trig, S sqrt"
std::string ops_text(const OpCount& o);

/// `text` safe inside a // comment: control characters and backslashes become '?'.
std::string comment_text(std::string text);

/// The names as a comma-separated list of C++ string literals.
std::string quoted_list(const std::vector<std::string>& names);

/// parameters.in filled with the model's default parameters (Parameters, default_parameters()).
std::string parameters_block(const Model& model, const std::string& parameters_template);

}  // namespace mbgen
