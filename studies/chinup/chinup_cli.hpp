// The `mbgen chinup` verb.
#pragma once

#include <CLI/CLI.hpp>

namespace mbgen::cli {

/// `mbgen chinup [--subject S] [--sweep FROM:TO:STEP] [--out DIR]`: the chin-up study.
void add_chinup_command(CLI::App& app, int& result);

}  // namespace mbgen::cli
