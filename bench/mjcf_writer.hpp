// Writing an mbgen::Model as MJCF for MuJoCo, the same bodies and joints.
//
// Why MJCF and not URDF: MuJoCo refuses a moving body without mass, and
// chinup14 carries its hands' translation on two massless slider bodies. MJCF
// lets one MuJoCo body hold several joints, applied in order, so a massless
// body with a single child is folded into that child: each of its joints is
// re-expressed in the child's frame (axis rotated, anchor moved), which is the
// same kinematics. Inertias are written as principal moments and frame computed
// here with Eigen (MuJoCo's own Jacobi diagonalisation stops at ~1e-6 rad and
// would cost ~1e-7 relative accuracy, too coarse for a 1e-9 cross-check).
#pragma once

#include <mbgen/model.hpp>

#include <string>

namespace mbgen::bench {

/// \brief MJCF text of a model: fixed base, gravity from the model, contacts,
/// constraints and passive forces disabled, no geoms (pure rigid-body dynamics).
/// MuJoCo joint names are the model's joint names (map dofs by name).
/// \param model: a validated model whose massless non-root bodies have exactly one child
/// \param motors: also one motor (gear 1, no control limits) per coordinate, in q order, so
/// that ctrl = tau (for the transition derivatives' B = d x' / d ctrl)
/// \throws std::invalid_argument for a massless body on a movable joint that cannot be folded
std::string to_mjcf(const Model& model, bool motors = false);

}  // namespace mbgen::bench
