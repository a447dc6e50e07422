// Running the real `mbgen` binary from tests.
#pragma once

#include "paths.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mbgen::test {

struct Outcome {
  int code = -1;
  std::string out, err;
};

/// A fresh scratch folder under the build tree, inside one folder per test:
/// ctest runs the tests of a file as parallel processes, so two tests calling
/// a helper with the same `name` must not share (and remove) each other's files.
inline std::filesystem::path scratch(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(MBGEN_BINARY_DIR) / "test_tmp";
  if (const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info())
    dir /= std::string(t->test_suite_name()) + "." + t->name();
  dir /= name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `env EXE args` through /bin/sh with stdout and stderr captured in
/// files of `dir`; the arguments are test-controlled and quoted by the caller.
inline Outcome run_tool(const std::string& exe, const std::filesystem::path& dir, const std::string& args,
                        const std::string& env = "") {
  const std::string cmd = env + " '" + exe + "' " + args + " >'" + (dir / "stdout").string() + "' 2>'" +
                          (dir / "stderr").string() + "'";
  const int status = std::system(cmd.c_str());
  Outcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "stdout");
  r.err = slurp(dir / "stderr");
  return r;
}

/// run_tool with the full `mbgen` (generator verbs and studies).
inline Outcome run_mbgen(const std::filesystem::path& dir, const std::string& args, const std::string& env = "") {
  return run_tool(MBGEN_EXE, dir, args, env);
}

/// run_tool with `mbgen-generator` (the generator verbs alone, what `regen` and mbgen_add_model run).
inline Outcome run_generator(const std::filesystem::path& dir, const std::string& args, const std::string& env = "") {
  return run_tool(MBGEN_GENERATOR_EXE, dir, args, env);
}

}  // namespace mbgen::test
