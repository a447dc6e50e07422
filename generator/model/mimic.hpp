// Mimic joints as a map from independent to full coordinates: q_full = A q + b
// with A constant, each mimic's row the multiplier times the row of the joint it
// follows (a chain of mimics composes: multipliers multiply, offsets carry through).
#pragma once

#include <mbgen/constraint_set.hpp>
#include <mbgen/model.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace mbgen {

/// \brief The reduction of a model's full coordinates (Model::coordinates) to the
/// independent ones: \f$q_k = a_k\,q^r_{s_k} + b_k\f$ for every full coordinate k.
struct MimicReduction {
  std::vector<int> independent;  ///< full coordinate of each reduced one, in q order
  std::vector<int> source;       ///< s_k: the reduced coordinate that full coordinate k follows
  std::vector<double> factor;    ///< a_k (1 for an independent coordinate)
  std::vector<double> offset;    ///< b_k (0 for an independent coordinate)

  int full_dof() const { return static_cast<int>(source.size()); }
  /// The full coordinate that full coordinate k follows (k itself when it is independent).
  std::size_t followed(std::size_t k) const {
    return static_cast<std::size_t>(independent[static_cast<std::size_t>(source[k])]);
  }
  int dof() const { return static_cast<int>(independent.size()); }
};

/// The reduction of `model` (the identity without mimics). Expects a model whose
/// mimics have no cycle (the loaders check that).
MimicReduction mimic_reduction(const Model& model);

/// \brief The mimic joints as constraint rows on the full coordinates, one per mimic:
/// q_joint - multiplier q_mimicked = offset, labelled "<joint>.mimic" (what `simulate` and the
/// numeric runtime use, which keep every joint a coordinate). Their forces lambda are the
/// generalised forces the coupling transmits.
std::vector<ConstraintRow> mimic_coupling_rows(const Model& model);

/// \brief `x` (full coordinates) with every mimic coordinate set from the independent ones,
/// x_k = a_k x_{independent[s_k]} (+ b_k for positions); independent entries unchanged.
void follow_mimics(const MimicReduction& r, Eigen::VectorXd& x, bool positions);

/// "+ 0.1" or "- 0.1": an offset after a term.
std::string plus_offset(double offset);

/// "joint 'finger2' = 1 * 'finger1' + 0", the relation as the file writes it.
std::string mimic_relation(const Model& model, const Mimic& mimic);

}  // namespace mbgen
