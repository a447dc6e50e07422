// The functions `mbgen generate` emits, as data: name, header, documentation,
// inputs and the symbolic value of every result entry (generate.cpp turns them
// into code through templates/).
#pragma once

#include "constraints.hpp"
#include "dynamics_derivatives.hpp"
#include "emit_cpp.hpp"
#include "forward_dynamics.hpp"
#include "kane.hpp"
#include "kinematics.hpp"
#include "newton_euler.hpp"
#include "program.hpp"
#include "sym_model.hpp"

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mbgen {

// The shape of an emitted result: one Eigen matrix, or one per body in a
// std::array (kBodies entries, body order of kBodyNames).
struct Shape {
  std::string rows;       ///< C++ constant: "kDof" or a number
  std::string cols;
  int n_rows = 0;
  int n_cols = 0;
  bool per_body = false;
};

// The precondition of the dynamics functions (templates/function.in).
inline const char* const kDynamicsPre =
    "Inputs are finite; for a model that passes validation M(q) is symmetric\n/// positive definite.";

// One member of a result struct (inverse_dynamics_derivatives and the like).
struct Field {
  std::string name;
  Shape shape;
  std::vector<GiNaC::ex> values;  ///< row-major
};

struct FunctionSpec {
  std::string name;
  std::string file;
  std::string brief;
  std::vector<std::string> inputs;  ///< subset of q, qd, qdd, t in signature order
  std::string return_doc;
  std::string result;               ///< local variable name
  Shape shape;
  std::vector<GiNaC::ex> values;    ///< row-major, body after body when per_body
  std::string pre = kDynamicsPre;   ///< precondition in the doc block (function.in only)
  std::vector<Output> extra = {};   ///< further outputs the template declares (forward dynamics: its pivots)
  std::string template_file = {};   ///< instead of function.in / array_function.in
  std::map<std::string, std::string> template_values = {};  ///< its own placeholders
  std::vector<std::string> template_inputs = {};            ///< inputs it reads itself (not in the body)
  OpCount template_ops = {};  ///< arithmetic of its own code (the loop forward dynamics), exact
  std::vector<Field> fields = {};  ///< a struct result: its members, instead of values
  std::string result_struct = {};  ///< the struct template (model_info.hpp.in) when fields are given
  /// emitted functions its template calls, and how often (their operations count too)
  std::vector<std::pair<std::string, long>> calls = {};
};

Shape vector_shape(int n);
Shape matrix_shape(int n);

/// Kane's a, b, c and f (kane.hpp).
std::vector<FunctionSpec> kane_specs(const Kane& k);

/// Phi, B, Bdot qd and the time terms of the constraint rows (constraints.hpp); n: dof.
std::vector<FunctionSpec> constraint_specs(const SymConstraints& c, int n);

/// The template of forward_dynamics for this model: forward_dynamics.in or, when
/// forward_dynamics_form picks the loop, forward_dynamics_loop.in.
std::string forward_dynamics_template(const Model& model);

/// The tree arrays of the loop templates over M's packed rows: COORDINATES, ROW_STARTS, ROWS, PACKED.
std::map<std::string, std::string> packed_tree_values(const CoordinateTree& tree);

/// Makes forward_dynamics the loop factorisation of forward_dynamics_loop.in; its M and V + G
/// are then the spec's `extra` (ltdl_loop_inputs, or the tree loops' inputs and fill).
void use_loop_factorisation(FunctionSpec& fd, const CoordinateTree& tree);

/// forward_dynamics as the loop factorisation over `tree`, without its inputs (`extra`: M's
/// packed rows and V + G, or the tree loops' links and fill).
FunctionSpec forward_dynamics_loop_spec(const CoordinateTree& tree);

/// Makes forward_dynamics_derivatives the loop factorisation and solves over `tree`
/// (forward_dynamics_derivatives_loop.in, the partials by a call of inverse_dynamics_derivatives),
/// without its inputs (`extra`, as forward_dynamics_loop_spec).
void use_loop_solves(FunctionSpec& fdd, const CoordinateTree& tree);

/// forward_dynamics of the system `sm` (its model gives the tree of the L^T D L factor);
/// the unrolled form adds its L^T D L to `program`.
FunctionSpec forward_dynamics_spec(const SymModel& sm, const Dynamics& d, Program& program);

/// forward_dynamics_derivatives of the system `sm`: straight-line from the partials `id`
/// where given and the tree allows, else loops calling inverse_dynamics_derivatives. With M
/// of `d` empty, the loops without their inputs (the caller gives them: the tree loops' links
/// and fill of a mimic model).
FunctionSpec forward_dynamics_derivatives_spec(const SymModel& sm, const Dynamics& d, const InverseDynamicsPartials* id,
                                               Program& program);

/// bias (V + G) and forward_dynamics; the unrolled form adds its L^T D L to `program`.
std::vector<FunctionSpec> dynamics_extra_specs(const SymModel& sm, const Dynamics& d, Program& program);

/// The arithmetic of the loops of inverse_dynamics_derivatives_loop.in
/// (detail::inverse_dynamics_derivatives_loops), counted as they are written.
OpCount world_recursion_loop_ops(const CoordinateTree& tree, const std::vector<bool>& revolute);

/// The derivative functions and the regressor. The partials, the directional derivative and the
/// loops' world links are derived on `frames` (the model whose dynamics `d` is: `sm` or
/// sm.with_axes_along_z()), the regressor on `sm` (its parameters are in the model's body frames).
/// The unrolled forward-dynamics derivatives add their solves to `program`.
/// \param choice: unrolled or loops by their size (kAuto: kMaxUnrolledDerivativeFlops, and
/// derivative_form for the regressor), or one form for all
std::vector<FunctionSpec> derivative_specs(const SymModel& sm, const SymModel& frames, const Dynamics& d,
                                           Program& program, DerivativeChoice choice = DerivativeChoice::kAuto);

/// World-frame poses, CoM positions, velocities, accelerations and Jacobians of every body.
std::vector<FunctionSpec> kinematics_specs(const SymModel& sm, const Kinematics& kin, const PartialVelocities& pv);

}  // namespace mbgen
