// One error path for every verb: each usage or input error, CLI11's own
// included, prints "mbgen: error: ..." on stderr and exits 2, and --out is
// checked before any work.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using mbgen::test::run_mbgen;
using mbgen::test::scratch;

using mbgen::test::model_path;

struct Case {
  const char* what;
  std::string args;    ///< after the binary; OUT is replaced by the scratch folder's out path
  std::string expect;  ///< a part of the message
};

std::string with_out(std::string args, const fs::path& dir) {
  const std::string key = "OUT";
  for (std::size_t at = args.find(key); at != std::string::npos; at = args.find(key, at + 1))
    args.replace(at, key.size(), "'" + (dir / "out").string() + "'");
  return args;
}

TEST(CliErrors, EveryUsageErrorIsOneFormatAndExitTwo) {
  const std::vector<Case> cases = {
      {"CLI11 check", "generate " + model_path("arm2.yaml") + " --out OUT --params symbolc", "--params"},
      {"CLI11 required", "generate " + model_path("arm2.yaml"), "--out is required"},
      {"CLI11 unknown option", "validate " + model_path("arm2.yaml") + " --frobnicate", "--frobnicate"},
      {"no verb", "", "subcommand"},
      {"unknown verb", "frobnicate", "frobnicate"},
      {"chinup number", "chinup --t2 abc --out OUT", "--t2"},
      {"chinup final number", "chinup --final elbow=x --out OUT", "--final elbow"},
      {"gait joint centres", "gait --joint-centres bogus --out OUT", "--joint-centres"},
      {"gait data folder", "gait --data /no/such/folder --out OUT", "/no/such/folder"},
      {"simulate value", "simulate " + model_path("arm2.yaml") + " --t 0.1 --q0 shoulder=1x --out OUT", "not a finite number"},
  };
  for (const Case& c : cases) {
    const fs::path dir = scratch("cli_errors");
    const auto r = run_mbgen(dir, with_out(c.args, dir));
    EXPECT_EQ(r.code, 2) << c.what << ": " << r.err;
    EXPECT_EQ(r.err.rfind("mbgen: error: ", 0), 0u) << c.what << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.what << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << c.what << ": wrote its output folder";
  }
}

TEST(CliErrors, HelpAndVersionExitZeroOnStdout) {
  const fs::path dir = scratch("cli_errors_help");
  for (const char* verb : {"", "validate", "generate", "kinematics", "simulate", "chinup", "gait"}) {
    const auto r = run_mbgen(dir, std::string(verb) + " --help");
    EXPECT_EQ(r.code, 0) << verb;
    EXPECT_NE(r.out.find("--help"), std::string::npos) << verb;
    EXPECT_TRUE(r.err.empty()) << verb << ": " << r.err;
  }
  const auto v = run_mbgen(dir, "--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.out.find(MBGEN_VERSION_STRING), std::string::npos);
}

TEST(CliErrors, OutNamingAFileFailsBeforeAnyDerivation) {
  const fs::path dir = scratch("cli_errors_out_file");
  const fs::path file = dir / "plain";
  std::ofstream(file) << "not a folder\n";
  for (const std::string& verb : {"generate " + model_path("chinup14.yaml"), std::string("chinup"), std::string("gait"),
                                 "simulate " + model_path("arm2.yaml") + " --t 0.1",
                                 "kinematics " + model_path("leg3.yaml") + " --motion /no/such.csv"}) {
    const auto r = run_mbgen(dir, verb + " --out '" + file.string() + "'");
    EXPECT_EQ(r.code, 2) << verb << ": " << r.err;
    EXPECT_NE(r.err.find("mbgen: error: --out '" + file.string() + "': exists and is not a folder"), std::string::npos)
        << verb << ": " << r.err;
    EXPECT_EQ(r.err.find("mbgen generate:"), std::string::npos) << verb << ": derived before checking --out";
  }
  const auto r = run_mbgen(dir, "generate " + model_path("arm2.yaml") + " --out '" + (file / "below").string() + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot be created"), std::string::npos) << r.err;
}

TEST(CliErrors, FileStemThatIsNoIdentifierAsksForName) {
  const fs::path dir = scratch("cli_errors_stem");
  fs::copy_file(model_path("arm2.yaml"), dir / "my-arm.yaml");
  const auto r = run_mbgen(dir, "generate '" + (dir / "my-arm.yaml").string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("stem 'my-arm' is not a C++ identifier: pass --name"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto named = run_mbgen(dir, "generate '" + (dir / "my-arm.yaml").string() + "' --name my_arm --out '" +
                                        (dir / "out").string() + "'");
  EXPECT_EQ(named.code, 0) << named.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "my_arm.hpp"));
  const auto bad = run_mbgen(dir, "generate '" + (dir / "my-arm.yaml").string() + "' --name 'my-arm' --out '" +
                                      (dir / "out").string() + "'");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--name 'my-arm': must be a C++ identifier"), std::string::npos) << bad.err;
}

}  // namespace
