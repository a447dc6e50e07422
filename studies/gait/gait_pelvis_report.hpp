// The pelvis residuals' report of `mbgen gait`: the generalized forces on the free pelvis
// coordinates of winter_free_pelvis (gait_pelvis.hpp) against route 1's Newton-Euler check,
// as a CSV, a figure and a summary on stdout.
#pragma once

#include "gait_pelvis.hpp"
#include "winter_data.hpp"

#include <filesystem>

namespace mbgen::cli {

/// Writes OUT/pelvis_residuals.csv and .png and prints the summary.
void write_pelvis(const gait::WinterStride& s, const gait::PelvisResiduals& r, const std::filesystem::path& out);

}  // namespace mbgen::cli
