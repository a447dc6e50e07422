// The command line as a whole: verbs, --help, --version and the one error path.
#include "cli.hpp"

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include <unistd.h>

namespace mbgen::cli {

std::vector<AddVerb> generator_verbs() {
  return {add_validate_command, add_generate_command, add_kinematics_command, add_simulate_command};
}

void check_out_dir(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw UsageError(option + ": an empty path");
  std::error_code ec;
  const fs::path path(dir);
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec)) throw UsageError(option + " '" + dir + "': exists and is not a folder");
    if (::access(path.c_str(), W_OK) != 0)
      throw UsageError(option + " '" + dir + "': folder not writable: " + std::strerror(errno));
    return;
  }
  fs::path parent = fs::absolute(path, ec).parent_path();
  while (!parent.empty() && !fs::exists(parent, ec)) parent = parent.parent_path();
  if (parent.empty() || !fs::is_directory(parent, ec))
    throw UsageError(option + " '" + dir + "': cannot be created (" + parent.string() + " is not a folder)");
  if (::access(parent.c_str(), W_OK) != 0)
    throw UsageError(option + " '" + dir + "': cannot be created in " + parent.string() + ": " + std::strerror(errno));
}

int run(int argc, char** argv, const std::vector<AddVerb>& verbs) {
  CLI::App app{"mbgen: closed-form multibody dynamics, generated as C++"};
  app.require_subcommand(1);
  app.set_version_flag("--version", MBGEN_VERSION);
  int result = kExitOk;
  for (AddVerb add : verbs) add(app, result);
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* verb : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || verb->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + verb->get_name();
    }
    if (!known) {
      std::cerr << "mbgen: error: unknown verb '" << argv[1] << "' (verbs: " << names << "; mbgen --help)\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "mbgen: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "mbgen: error: " << e.what() << "\n";
    return kExitFailure;
  }
  return result;
}

}  // namespace mbgen::cli
