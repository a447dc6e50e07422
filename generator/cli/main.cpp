// mbgen-generator: the generator's verbs alone (validate, generate, kinematics,
// simulate). The build uses it to emit the headers that the studies of the full
// `mbgen` are compiled against, so it can never depend on generated code.
#include "cli.hpp"

int main(int argc, char** argv) { return mbgen::cli::run(argc, argv, mbgen::cli::generator_verbs()); }
