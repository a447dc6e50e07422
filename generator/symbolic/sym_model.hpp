// The symbolic view of a Model: every inertial and geometric parameter as a
// GiNaC expression, either an exact number (numeric mode) or a symbol that the
// emitted code reads from a Parameters struct (symbolic mode).
#pragma once

#include "sym_vec.hpp"

#include <mbgen/model.hpp>

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace mbgen {

enum class ParamMode { kNumeric, kSymbolic };

/// The exact rational equal to a finite double (every double is one).
/// Exact arithmetic keeps the derivation independent of GiNaC's term order.
GiNaC::ex exact(double v);

/// A parameter that the symbolic mode reads at run time.
struct ParamInfo {
  GiNaC::realsymbol symbol;
  std::string access;  ///< C++ expression in the emitted code, e.g. "p.mass[3]"
  double value;        ///< the model's value (the emitted default_parameters())
};

struct SymBody {
  GiNaC::ex mass;
  sym::Vec3 com;        ///< body frame
  sym::Mat3 inertia;    ///< about the CoM, body axes
};

struct SymJoint {
  sym::Mat3 rotation;   ///< origin rotation (child axes in the parent frame at q = 0), numeric
  sym::Vec3 xyz;        ///< origin translation in the parent frame
  sym::Vec3 axis;       ///< unit axis in the child frame, numeric
};

class SymModel {
 public:
  /// In symbolic mode only the entries that are non-zero in `model` become
  /// parameters; zeros stay structural (a planar model stays planar), so a
  /// header serves every model with the same topology and sparsity.
  /// `float_constants` makes every remaining number a GiNaC float instead of an
  /// exact rational: for the Lagrange-Euler reference only, whose deep
  /// unexpanded products would otherwise grow integer coefficients past the
  /// range of double. Emission always uses exact numbers (reproducible output).
  SymModel(const Model& model, ParamMode mode, bool float_constants = false);

  /// \brief The same model with each body's frame turned about its origin so that the
  /// axis of the joint that moves it is +z (a revolute joint turns by Rz(q), a prismatic one
  /// slides along z), and with the body's CoM and inertia and its children's joint origins
  /// rewritten in the turned frame. The joint-space quantities (M, V, G, tau and their
  /// derivatives) are those of this model to rounding, and cheaper to derive: a motion
  /// subspace e_z makes the axis products selections and Rz(q) has 4 trigonometric entries
  /// where a general axis's rotation has 9. The turn is Rz(gamma) Rx(alpha) with
  /// cos(alpha) = a_z, a signed permutation for an axis along x or y and the identity along
  /// +z (the root, and bodies on fixed joints, keep their frames). Body-frame quantities
  /// (poses, the regressor's parameters, constraint points) stay those of this model. (For
  /// symbolic parameters the turned CoMs, inertias and origins are sums of parameter symbols:
  /// the generator uses this for numeric parameters only.)
  /// Shares the symbols (q, qd, qdd, parameters) with this model.
  SymModel with_axes_along_z() const;

  const Model& model() const { return *model_; }
  ParamMode mode() const { return mode_; }
  int dof() const { return model_->dof(); }

  std::vector<SymBody> bodies;
  std::vector<SymJoint> joints;
  std::vector<GiNaC::realsymbol> q, qd, qdd;  ///< generalized coordinates, q order
  sym::Vec3 gravity;
  std::vector<ParamInfo> params;

 private:
  GiNaC::ex param(double value, const std::string& access);
  GiNaC::ex constant(double value) const;

  const Model* model_;
  ParamMode mode_;
  bool float_constants_;
};

}  // namespace mbgen
