// The `mbgen <verb>` command line: each verb registers itself on the app.
#pragma once

#include "model_io.hpp"

#include <CLI/CLI.hpp>

#include <Eigen/Core>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mbgen::cli {

/// Exit codes shared by all verbs.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< a run-time failure (I/O, numerics)
inline constexpr int kExitBadInput = 2;  ///< invalid model, option or data file

/// The three --gravity components as a vector; throws ModelError naming
/// "--gravity" and the component when one is a NaN or an infinity.
Eigen::Vector3d finite_gravity(const std::vector<double>& g);

/// `--inertia strict|lenient` on a verb that loads a model (validate, generate).
void add_inertia_option(CLI::App& cmd, std::string& inertia);

/// `--snap-angles TOL` on a verb that loads a model; applies it to `load`, with a
/// note on stderr of how many angles were snapped.
void add_snap_angles_option(CLI::App& cmd, double& tolerance);
void apply_snap_angles(double tolerance, LoadOptions& load);

/// The validation options of an --inertia value; warnings go to stderr as
/// "mbgen: warning: FILE:LINE: ELEMENT: ...".
ValidationOptions validation_options(const std::string& inertia);

/// A malformed command-line value (exit kExitBadInput).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Checks an output folder before any work: it exists as a folder, or can be
/// created (its nearest existing ancestor is a writable folder). Throws
/// UsageError naming `option` otherwise.
void check_out_dir(const std::string& dir, const std::string& option = "--out");

/// Runs a verb and turns its exceptions into "mbgen: error: ..." on stderr and
/// an exit code: invalid model, data file or option (ModelError, DataError,
/// UsageError, NumberError) give kExitBadInput, any other failure kExitFailure.
int report_errors(const std::function<int()>& run);

/// Adds one verb (a subcommand) to the app; its callback sets `result`.
using AddVerb = void (*)(CLI::App& app, int& result);

/// The verbs of the generator: validate, generate, kinematics, simulate.
std::vector<AddVerb> generator_verbs();

/// \brief The whole command line: parses argv for one of `verbs` and runs it.
/// --help and --version print to stdout and return 0; every usage error,
/// CLI11's included, prints "mbgen: error: ..." on stderr and returns kExitBadInput.
int run(int argc, char** argv, const std::vector<AddVerb>& verbs);

// One function per verb, each in cli/<verb>.cpp. They add a subcommand whose
// callback sets the exit code through `result`.

/// `mbgen validate MODEL [--subject NAME] [--gravity X Y Z]`: load and check a
/// model, print bodies, joints, coordinates, total mass and CoM at q = 0.
/// Exit kExitBadInput with "mbgen: error: ..." on stderr for an invalid model.
void add_validate_command(CLI::App& app, int& result);

/// `mbgen generate MODEL --out DIR [--name ID] [--params numeric|symbolic]`:
/// closed-form dynamics as C++ headers DIR/ID.hpp and DIR/ID/*.hpp.
void add_generate_command(CLI::App& app, int& result);

/// `mbgen kinematics MODEL --motion CSV --out DIR [--subject S]`: world-frame
/// kinematics of every body along a motion (cli/kinematics.cpp).
void add_kinematics_command(CLI::App& app, int& result);
/// `mbgen simulate MODEL --t T --out DIR [--constraints FILE] [--torques CSV]
/// [--q0 NAME=VALUE ...] [--qd0 ...]`: forward dynamics (cli/simulate.cpp).
void add_simulate_command(CLI::App& app, int& result);

}  // namespace mbgen::cli
