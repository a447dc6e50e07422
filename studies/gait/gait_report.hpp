// Pieces that the gait study's reports share (gait_cli.cpp's joint tables against Winter,
// gait_pelvis_report.cpp's pelvis residuals): the load components and the comparison phases.
#pragma once

#include "gait_fbd.hpp"
#include "winter_data.hpp"

#include <array>
#include <string>
#include <vector>

namespace mbgen::cli::gait_report {

/// A component of a planar joint load, with its unit.
struct Quantity {
  const char* name;
  const char* unit;
};
inline constexpr std::array<Quantity, 3> kQuantities = {{{"Fx", "N"}, {"Fy", "N"}, {"M", "N m"}}};
/// The phases the summaries compare over.
inline constexpr std::array<const char*, 3> kPhases = {"stance", "swing", "all"};

/// Component q (0 Fx, 1 Fy, 2 M) of a joint load.
inline double component(const gait::JointLoad& l, int q) { return q == 0 ? l.F.x() : q == 1 ? l.F.y() : l.M; }

/// The frames of a comparison phase (frames without force plate are never compared).
inline std::vector<bool> phase_mask(const gait::WinterStride& s, const std::string& phase) {
  std::vector<bool> pick(s.frame.size());
  for (std::size_t i = 0; i < pick.size(); ++i) {
    const std::string p = gait::comparison_phase(s.frame[i]);
    pick[i] = !p.empty() && (phase == "all" || p == phase);
  }
  return pick;
}

}  // namespace mbgen::cli::gait_report
