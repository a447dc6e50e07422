// Kane's a, b, c, f summed over the bodies entry by entry, as the report writes
// them (eqs 24-29): O(n) terms per entry. The reference that tests hold the
// subtree-moment form of derive/kane.hpp to; not used for emission.
#pragma once

#include "kane.hpp"

namespace mbgen {

/// \brief Kane's matrices as the report writes them: a sum over the bodies per entry.
/// \return the same as kane_equations (O(n) terms per entry, so O(n^3) on a chain); the
/// reference for its tests
Kane kane_equations_per_body(const SymModel& model, const Kinematics& kinematics, const PartialVelocities& partials,
                             Program& program);

}  // namespace mbgen
