// The generated functions of a model with mimic joints: those of the reduced
// system over the independent coordinates. Everything is derived on the full joint
// set as for any model, then mapped at the boundary with q_full = A q + b
// (mimic.hpp): the full coordinates, velocities, accelerations and directions become
// expressions of the reduced ones (Program substitution), and every result is
// projected, generalised forces by A^T on the left and coordinates by A on the right
// (M_r = A^T M A, tau_r = A^T tau, J_r = J A). The reduced M couples a mimic's branch
// with its mimicked joint's, so the forward dynamics factor the dense M_r (a chain over
// the reduced coordinates as the factor's tree: every pair related, no fill-in assumed).
#pragma once

#include "function_specs.hpp"
#include "mimic.hpp"
#include "sym_model.hpp"

#include <mbgen/model.hpp>

#include <memory>
#include <string>
#include <vector>

namespace mbgen {

class MimicSystem {
 public:
  /// \param full: the symbolic model of every joint (its model has mimics)
  explicit MimicSystem(const SymModel& full);

  /// A chain of the reduced coordinates' count: the tree of the dense L^T D L factor
  /// (forward_dynamics_template, coordinate_tree).
  const Model& factor_tree() const { return *chain_; }
  const MimicReduction& reduction() const { return map_; }

  /// factor_tree() of a model, before its symbolic model exists (the template choice).
  static Model factor_tree_of(const Model& model);

  /// The kMimics table of model_info.hpp (C++ text, from a blank line on).
  std::string table() const;

  /// \brief The full model's specs (in the order generate emits them) turned into the
  /// reduced system's: inputs substituted, results projected, shapes of the reduced
  /// size; forward_dynamics and forward_dynamics_derivatives derived again from the
  /// reduced M, V + G and partials.
  /// \throw std::logic_error for a spec it does not know how to project
  void reduce(std::vector<FunctionSpec>& specs, Program& program) const;

  /// Lines "joint 'b' = 2 * 'a' + 0.1" as the file writes them, and the resulting
  /// relations to the independent coordinates, for the banner (comment text).
  std::vector<std::string> relations() const;

 private:

  const SymModel* full_;
  MimicReduction map_;
  std::unique_ptr<Model> chain_;
  std::unique_ptr<SymModel> reduced_;
};

}  // namespace mbgen
