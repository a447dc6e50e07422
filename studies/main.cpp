// mbgen: the generator's verbs and the studies (chinup, gait).
#include "chinup_cli.hpp"
#include "cli.hpp"
#include "gait_cli.hpp"

int main(int argc, char** argv) {
  std::vector<mbgen::cli::AddVerb> verbs = mbgen::cli::generator_verbs();
  verbs.insert(verbs.begin() + 2, {mbgen::cli::add_chinup_command, mbgen::cli::add_gait_command});
  return mbgen::cli::run(argc, argv, verbs);
}
