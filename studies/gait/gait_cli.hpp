// The `mbgen gait` verb.
#pragma once

#include <CLI/CLI.hpp>

namespace mbgen::cli {

/// `mbgen gait`: joint loads over Winter's walking stride, from the generated winter_leg header,
/// and the pelvis residuals from the generated winter_free_pelvis header.
void add_gait_command(CLI::App& app, int& result);

}  // namespace mbgen::cli
