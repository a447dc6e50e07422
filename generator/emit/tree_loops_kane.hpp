// Large trees, continued: the per-body Jacobians and Kane's b and c as loops over the
// tree. Their straight-line inputs are the joints' world axes and the hinges' child
// origins (detail::TreeLinks) and each moving body's mass, world centre of mass and
// world inertia about it (detail::TreeBodies); the Jacobians' loops are those of
// templates/jacobians_tree.in, Kane's detail::tree_kane_b and tree_kane_c of
// templates/tree_loops.in, called from templates/kane_tree.in.
#pragma once

#include "kinematics.hpp"
#include "tree_loops.hpp"

#include <optional>
#include <vector>

namespace mbgen {

/// Each body's link: the tree position of the nearest coordinate on its path (its own
/// joint's or that of the joint it is welded to), -1 for the root and what is welded to it.
std::vector<int> body_link_positions(const Model& model, const CoordinateTree& tree);

/// Exact arithmetic of com_jacobians' loops (templates/jacobians_tree.in): a hinge's
/// column e x (x_k - o), 6 mul 6 add per body and hinge on its path; a slide's is e.
OpCount tree_com_jacobians_ops(const TreeLoopModel& tm, const std::vector<int>& link);

/// Exact arithmetic of detail::tree_kane_b (templates/tree_loops.in).
OpCount tree_kane_b_ops(const TreeLoopModel& tm, const std::vector<int>& link);

/// Exact arithmetic of detail::tree_kane_c (templates/tree_loops.in).
OpCount tree_kane_c_ops(const TreeLoopModel& tm, const std::vector<int>& link);

/// The loop forms of com_jacobians, angular_jacobians, kane_b and kane_c, for one model.
class KaneTreeLoops {
 public:
  KaneTreeLoops(const SymModel& sm, const TreeLoopModel& tm, Program& program);

  /// Gives `spec` its loop form if it is one of these functions and `choice` says so.
  /// \return whether it did (the spec then needs the block of tree_loops_block)
  bool apply(FunctionSpec& spec, LoopChoice choice);

 private:
  /// What a function's straight-line part assigns.
  struct Inputs {
    bool slide_axes = false;  ///< links.axis of the slides too (else of the hinges only)
    bool origins = false;     ///< links.origin of the hinges
    bool com = false;         ///< bodies.com
    bool mass = false;        ///< bodies.mass
    bool inertia = false;     ///< bodies.inertia, about the centre of mass
  };
  std::vector<Output> inputs(const Inputs& which);

  const SymModel& sm_;
  const TreeLoopModel& tm_;
  Program& program_;
  std::vector<int> link_;
  std::optional<Kinematics> kin_;  ///< poses, derived on first use
};

}  // namespace mbgen
