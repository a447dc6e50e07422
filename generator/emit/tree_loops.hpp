// Large trees: the functions whose unrolled form would take too long to compile are
// emitted as numeric loops over the tree's arrays instead, on straight-line inputs
// (each joint's world axis and child origin, each link's mass, first moment and inertia
// about the world origin). The loops live once per model in model_info.hpp
// (templates/tree_loops.in, namespace detail); the functions that use them are filled
// from their own templates (inverse_dynamics_tree.in, mass_matrix_tree.in, ...).
#pragma once

#include "cse.hpp"
#include "forward_dynamics.hpp"
#include "function_specs.hpp"
#include "newton_euler.hpp"
#include "program.hpp"
#include "sym_model.hpp"

#include <string>
#include <vector>

namespace mbgen {

/// The form of the functions that have a loop form over the tree (`--dynamics`).
enum class LoopChoice {
  kAuto,      ///< loops where unrolled_cost passes kMaxUnrolledCost
  kUnrolled,  ///< every function straight-line
  kLoop,      ///< every function that has a loop form as loops
};

/// Largest unrolled_cost emitted straight-line by kAuto. Measured per function at -O2 on
/// 3D random trees (bench/compile_functions.py; cost -> seconds): tree44 mass_matrix
/// 17 832 flops + 5 x 990 entries -> 11.7 s, tree64 mass_matrix 35 559 + 5 x 2 080 -> 37.6 s,
/// tree64 com_jacobians 27 442 + 5 x 4 000 -> 79.5 s, chain64 mass_matrix (planar)
/// 10 200 + 5 x 2 080 -> 28.8 s: the entries, each a store the register allocator must keep
/// its operands alive for, weigh about as much as the flops.
inline constexpr long kMaxUnrolledCost = 20000;

/// What an unrolled function costs to compile, as a number: its flops (shared
/// temporaries counted once) plus 5 per structurally non-zero entry.
long unrolled_cost(const Program& program, const std::vector<GiNaC::ex>& values);

/// Whether a function whose unrolled entries are `values` gets its loop form.
bool use_tree_loop(LoopChoice choice, const Program& program, const std::vector<GiNaC::ex>& values);

/// Integers for an array initialiser, 16 to a line.
std::string int_list(const std::vector<int>& v);

/// The model's tree as the loops see it: coordinates in tree order with the joints' kinds.
struct TreeLoopModel {
  CoordinateTree tree;
  std::vector<bool> revolute;  ///< by tree position
  /// the model has mimic joints: the tree is the full system's (every joint a coordinate) and
  /// the loops map at their boundary (model_info.hpp's detail::full_rates, reduced_forces)
  bool mimic = false;
};

TreeLoopModel tree_loop_model(const SymModel& sm);

/// The tree loops' velocity or acceleration argument from the function's `rates` (qd, qdd):
/// cast to S, or with mimic joints the full system's (A qd).
std::string full_rates_code(const TreeLoopModel& tm, const std::string& rates);
OpCount full_rates_ops(const TreeLoopModel& tm);

/// Code: `result` (kDof x kDof) = A^T M A from the full tree's packed rows `packed` of a
/// model with mimic joints (M of the reduced system).
std::string reduced_mass_matrix_code(const std::string& packed, const std::string& result);
OpCount reduced_mass_matrix_ops(const TreeLoopModel& tm);

/// Code: `result` (kDof) = tau, bias, V or G by detail::tree_inverse_dynamics (with mimic
/// joints on the full tree at A qd, A qdd, then A^T).
std::string inverse_dynamics_loops(const TreeLoopModel& tm, const std::string& result, bool velocity, bool acceleration,
                                   bool gravity);
OpCount inverse_dynamics_loops_ops(const TreeLoopModel& tm, bool velocity, bool acceleration);

/// The FILL of forward_dynamics_loop.in and forward_dynamics_derivatives_loop.in for a model
/// with mimic joints: the reduced M's packed rows and V + G (in the factor's order) from the
/// loops on the full tree's links (a TreeLinks named links).
std::string reduced_dynamics_fill(const TreeLoopModel& tm);
OpCount reduced_dynamics_fill_ops(const TreeLoopModel& tm);

/// The call of detail::inverse_dynamics_derivatives_loops (inverse_dynamics_derivatives_loop.in)
/// on the link arrays `links`axis, origin, moment, inertia, mass at qd and `qdd`; with mimic
/// joints at A qd and A qdd, reduced to A^T (d tau / d x) A (detail::reduced_partials).
std::string partials_loops_call(const TreeLoopModel& tm, const std::string& links, const std::string& qdd);
/// Its arithmetic, exact.
OpCount partials_loops_ops(const TreeLoopModel& tm);

/// forward_dynamics_derivatives on the tree loops' links: with inverse_dynamics_derivatives as
/// loops too, its partials come from their loops on the same links, not from a call that would
/// compute the links again (64 dof: the call compiled them twice, 26 s).
void share_partials_links(FunctionSpec& spec, const std::vector<FunctionSpec>& specs, const TreeLoopModel& tm);

/// \brief The straight-line inputs of the loops, by tree position: each joint's world axis
/// and child origin (hinges), and the mass, first moment and inertia about the world
/// origin (xx, xy, xz, yy, yz, zz) of the bodies it moves (its child and what is welded
/// to it), as assignments to `prefix`axis(r, i), origin(r, i), moment(r, i), mass[i] and
/// inertia(e, i). Zeros are not assigned (the loops' storage starts at zero).
std::vector<Output> world_link_inputs(const SymModel& sm, const TreeLoopModel& tm, Program& program,
                                      const std::string& prefix = "");

/// The joints' motions in the loops: a hinge's S_v = o x e (6 mul, 3 add).
OpCount tree_motion_ops(const TreeLoopModel& tm);

/// Exact arithmetic of detail::tree_inverse_dynamics (templates/tree_loops.in).
OpCount tree_inverse_dynamics_ops(const TreeLoopModel& tm);

/// Exact arithmetic of detail::tree_mass_matrix (packed rows, templates/tree_loops.in).
OpCount tree_mass_matrix_ops(const TreeLoopModel& tm);

/// model_info.hpp's block of tree arrays and loops (templates/tree_loops.in) for this model.
std::string tree_loops_block(const SymModel& sm, const std::string& tree_loops_template);

/// Replaces the specs that have a loop form by it where `choice` says so (mass_matrix,
/// kane_a, inverse_dynamics, bias, coriolis, gravity, forward_dynamics and the loop
/// forward_dynamics_derivatives' inputs; com_jacobians, angular_jacobians, kane_b and
/// kane_c by tree_loops_kane.hpp). \return whether any spec uses the block of
/// tree_loops_block (model_info.hpp must then hold it). The loops' world quantities (links,
/// Kane's bodies) are derived on `frames` (sm or sm.with_axes_along_z(): the same world
/// values), the regressor's body rotations on `sm` (its parameters are in sm's body frames).
/// With mimic joints (TreeLoopModel::mimic) the loops run on the full tree and map at their
/// boundary; forward_dynamics and forward_dynamics_derivatives are left to MimicSystem::reduce,
/// which factors the reduced M filled from the same loops.
bool apply_tree_loops(std::vector<FunctionSpec>& specs, const SymModel& sm, const SymModel& frames, Program& program,
                      LoopChoice choice);

}  // namespace mbgen
