// Reading a constraints file (models/constraints.md) for a loaded Model.
#pragma once

#include "model_io.hpp"

#include <mbgen/constraint_set.hpp>
#include <mbgen/model.hpp>

#include <map>
#include <string>

namespace mbgen {

/// \brief A constraints file: the rows and the initial state it proposes.
struct ConstraintFile {
  ConstraintSet constraints;
  std::map<std::string, double> q0;   ///< `initial: q:` by coordinate name (rad or m)
  std::map<std::string, double> qd0;  ///< `initial: qd:` by coordinate name (rad/s or m/s)
};

/// \brief Reads and checks a constraints file against `model` (body and
/// coordinate names, unit directions, finite numbers).
/// \throw ModelError naming file, line and element on any problem
ConstraintFile load_constraints(const std::string& path, const Model& model);

}  // namespace mbgen
