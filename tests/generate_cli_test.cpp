// `mbgen generate` as the real binary against hostile input: the resource
// limits (file size, bodies, degrees of freedom, expression size), SIGINT and
// SIGTERM while generating, and output paths that try to leave --out.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using mbgen::test::run_mbgen;
using mbgen::test::scratch;
using mbgen::test::slurp;

const std::string kArm2 = mbgen::test::model_path("arm2.yaml");

std::string shell_quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// a serial chain of `links` bodies whose joint axes cycle through x, y, z
std::string yaml_chain(int links) {
  std::string s = "bodies:\n";
  for (int i = 0; i < links; ++i)
    s += "  - {name: b" + std::to_string(i) + ", mass: 1, com: [0.1, 0.05, 0], inertia: {ixx: 1, iyy: 1, izz: 1}}\n";
  s += "joints:\n";
  const char* axes[] = {"[1, 0, 0]", "[0, 1, 0]", "[0, 0, 1]"};
  for (int i = 1; i < links; ++i)
    s += "  - {name: j" + std::to_string(i) + ", type: revolute, parent: b" + std::to_string(i - 1) + ", child: b" +
         std::to_string(i) + ", axis: " + axes[i % 3] + ", origin: {xyz: [0.3, 0.1, 0]}}\n";
  return s;
}

fs::path write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// every regular file under dir (temporaries included)
int count_files(const fs::path& dir) {
  int n = 0;
  if (!fs::exists(dir)) return 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

TEST(GenerateCli, FileSizeLimit) {
  const fs::path dir = scratch("generate_cli_size");
  const fs::path big = write(dir / "big.yaml", "bodies: [{name: a}]\n" + std::string(17 * 1024 * 1024, '#'));
  const auto r = run_mbgen(dir, "generate " + shell_quoted(big) + " --out " + shell_quoted(dir / "out"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(big.string() + ": file is 17825812 bytes, more than the limit of 16 MiB"), std::string::npos) << r.err;
  EXPECT_EQ(count_files(dir / "out"), 0);
}

TEST(GenerateCli, BodyLimit) {
  const fs::path dir = scratch("generate_cli_bodies");
  const fs::path model = write(dir / "chain.yaml", yaml_chain(10001));
  const auto r = run_mbgen(dir, "generate " + shell_quoted(model) + " --out " + shell_quoted(dir / "out"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("mbgen: error: " + model.string() + ":", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(": bodies: more than 10000 bodies\n"), std::string::npos) << r.err;
}

TEST(GenerateCli, DofLimit) {
  const fs::path dir = scratch("generate_cli_dof");
  const fs::path model = write(dir / "chain.yaml", yaml_chain(66));
  const auto r = run_mbgen(dir, "generate " + shell_quoted(model) + " --out " + shell_quoted(dir / "out"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("mbgen: error: chain.yaml: 65 degrees of freedom, more than the limit of 64 for mbgen generate"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(count_files(dir / "out"), 0);
}

TEST(GenerateCli, ExpressionSizeLimit) {
  const fs::path dir = scratch("generate_cli_temporaries");
  const auto r = run_mbgen(dir, "generate " + shell_quoted(kArm2) + " --out " + shell_quoted(dir / "out") + " --max-temporaries 5");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("mbgen: error: arm2.yaml: expression size: the derivation needs more than 5 temporaries "
                       "(--max-temporaries 5); the model is too large to generate"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(count_files(dir / "out"), 0);
}

// Starts a slow generation, waits for its first progress line, sends `sig`.
void expect_clean_interrupt(int sig, int expected_code, const std::string& name) {
  const fs::path dir = scratch("generate_cli_" + name);
  const fs::path model = write(dir / "chain60.yaml", yaml_chain(61));
  const fs::path out = dir / "out", err = dir / "stderr";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    ::execl(MBGEN_EXE, MBGEN_EXE, "generate", model.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  while (slurp(err).find("deriving dynamics") == std::string::npos &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(pid, sig);
  int status = 0;
  pid_t done = 0;
  const auto sent = std::chrono::steady_clock::now();
  while ((done = ::waitpid(pid, &status, WNOHANG)) == 0 && std::chrono::steady_clock::now() - sent < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (done == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    FAIL() << "mbgen generate did not stop within 30 s of the signal";
  }
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), expected_code) << slurp(err);
  EXPECT_NE(slurp(err).find("mbgen: generate: interrupted by " + name + "; no files were written"), std::string::npos)
      << slurp(err);
  EXPECT_EQ(count_files(out), 0) << "files or temporaries left in --out";
}

TEST(GenerateCli, SigintStopsCleanly) { expect_clean_interrupt(SIGINT, 130, "SIGINT"); }
TEST(GenerateCli, SigtermStopsCleanly) { expect_clean_interrupt(SIGTERM, 143, "SIGTERM"); }

TEST(GenerateCli, NamesCannotLeaveOut) {
  const fs::path dir = scratch("generate_cli_names");
  for (const std::string name : {"../x", "/tmp/x", "a/b", "..", "x.hpp", "x y"}) {
    const auto r = run_mbgen(dir, "generate " + shell_quoted(kArm2) + " --out " + shell_quoted(dir / "out") + " --name '" + name + "'");
    EXPECT_EQ(r.code, 2) << name << "\n" << r.err;
    EXPECT_NE(r.err.find("must be a C++ identifier"), std::string::npos) << name << "\n" << r.err;
  }
  EXPECT_EQ(count_files(dir), 2);  // stdout and stderr only
}

TEST(GenerateCli, SymlinkedOutDirWritesIntoItsTarget) {
  const fs::path dir = scratch("generate_cli_symlink_out");
  fs::create_directories(dir / "real");
  fs::create_directory_symlink(dir / "real", dir / "link");
  const auto r = run_mbgen(dir, "generate " + shell_quoted(kArm2) + " --out " + shell_quoted(dir / "link/"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "real" / "arm2" / "mass_matrix.hpp"));
}

TEST(GenerateCli, SymlinkInsideOutIsRefused) {
  const fs::path dir = scratch("generate_cli_symlink_inside");
  fs::create_directories(dir / "out");
  fs::create_directories(dir / "elsewhere");
  fs::create_directory_symlink(dir / "elsewhere", dir / "out" / "arm2");
  const auto r = run_mbgen(dir, "generate " + shell_quoted(kArm2) + " --out " + shell_quoted(dir / "out"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("refusing to write outside --out: arm2/model_info.hpp"), std::string::npos) << r.err;
  EXPECT_EQ(count_files(dir / "elsewhere"), 0);
  EXPECT_EQ(count_files(dir / "out"), 0);
}

TEST(GenerateCli, ModelNamesAreEscapedInTheHeaders) {
  // names that would end a string literal, start a line of code or splice a comment
  const fs::path dir = scratch("generate_cli_escape");
  const fs::path model = write(dir / "evil.yaml", R"(bodies:
  - name: "base\"; int injected = 1; //"
  - name: "rod\\"
    mass: 1
    com: [0, 0, -0.5]
    inertia: {ixx: 0.1, iyy: 0.1, izz: 0.01}
joints:
  - {name: "pivot\n#error injected", type: revolute, parent: "base\"; int injected = 1; //", child: "rod\\", axis: [1, 0, 0]}
)");
  const auto r = run_mbgen(dir, "generate " + shell_quoted(model) + " --out " + shell_quoted(dir / "out") + " --params symbolic");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string info = slurp(dir / "out" / "evil" / "model_info.hpp");
  EXPECT_NE(info.find(R"("base\"; int injected = 1; //", "rod\\")"), std::string::npos) << info;
  EXPECT_NE(info.find(R"("pivot\012#error injected")"), std::string::npos) << info;
  EXPECT_EQ(info.find("\n#error"), std::string::npos) << info;
  EXPECT_NE(info.find("// rod?\n"), std::string::npos) << info;
}

// the SHA-256 line of a header's banner
std::string hash_line(const std::string& header) {
  const std::size_t at = header.find("// SHA-256");
  return at == std::string::npos ? "" : header.substr(at, header.find('\n', at) - at);
}

TEST(GenerateCli, HelpDocumentsConstraints) {
  const fs::path dir = scratch("generate_cli_help");
  const auto r = run_mbgen(dir, "generate --help");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("--constraints"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("models/constraints.md"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("constraint_jacobian"), std::string::npos) << r.out;
}

TEST(GenerateCli, BadConstraintsFileExitsTwoAndWritesNothing) {
  const fs::path dir = scratch("generate_cli_bad_constraints");
  struct Case {
    std::string text, message;  // message: what follows "mbgen: error: FILE"
  };
  const std::vector<Case> cases{
      {"constraints:\n  - name: tip\n    type: point_on_plane\n    body: hand\n    normal: [1, 0, 0]\n    offset: 0\n",
       ":4: constraint tip: unknown body 'hand' in model 'arm2'"},
      {"constraints:\n  - name: gear\n    type: coupling\n    coordinate: shoulder\n    to: wrist\n    ratio: 1\n",
       ":5: constraint gear: unknown coordinate 'wrist' (model 'arm2' has: shoulder, elbow)"},
      {"constraints:\n  - name: tip\n    type: point_on_plane\n    body: link2\n    normal: [0, 0, 0]\n    offset: 0\n",
       ":5: constraint tip: 'normal' must not be zero"},
      {"constraints:\n  - name: tip\n    type: hinge\n", ":3: constraint tip: unknown type 'hinge'"},
      {"constraints: []\n", ": constraints: the list is empty: there is nothing to generate"}};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path file = write(dir / ("bad" + std::to_string(i) + ".constraints.yaml"), cases[i].text);
    const fs::path out = dir / ("out" + std::to_string(i));
    const auto r = run_mbgen(dir, "generate " + shell_quoted(kArm2) + " --constraints " + shell_quoted(file) + " --out " +
                                      shell_quoted(out));
    EXPECT_EQ(r.code, 2) << cases[i].text << r.err;
    EXPECT_EQ(r.err.rfind("mbgen: error: " + file.string() + cases[i].message, 0), 0u) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(out)) << "wrote into --out for " << cases[i].text;
  }
}

TEST(GenerateCli, ConstraintsFileEntersTheBannerAndTheHash) {
  const fs::path dir = scratch("generate_cli_constraints_hash");
  const std::string rows =
      "constraints:\n  - {name: tip, type: point_on_plane, body: link2, point: [0.5, 0, 0], normal: [1, 0, 0], "
      "offset: {polynomial: [0.5, 0.1, 0, 0, 0, 0.01]}}\n";
  const fs::path a = write(dir / "a.constraints.yaml", rows);
  const fs::path b = write(dir / "b.constraints.yaml", "# the same row, another comment\n" + rows);
  auto generate = [&](const std::string& options, const std::string& out) {
    const auto r = run_mbgen(dir, "generate " + shell_quoted(kArm2) + " --out " + shell_quoted(dir / out) + options);
    EXPECT_EQ(r.code, 0) << r.err;
    return dir / out / "arm2";
  };
  const fs::path with_a = generate(" --constraints " + shell_quoted(a), "a");
  const fs::path with_b = generate(" --constraints " + shell_quoted(b), "b");
  const fs::path without = generate("", "none");

  const std::string header = slurp(with_a / "constraints.hpp");
  EXPECT_NE(header.find("from arm2.yaml with constraints a.constraints.yaml (default subject, params numeric)"),
            std::string::npos)
      << header;
  EXPECT_EQ(header.find(dir.string()), std::string::npos) << "a directory in the banner";
  for (const char* f : {"constraint_phi(", "constraint_jacobian(", "constraint_bias(", "constraint_phi_t(",
                        "constraint_phi_tt("})
    EXPECT_NE(header.find(f), std::string::npos) << f;
  EXPECT_NE(slurp(with_a / "model_info.hpp").find("kConstraints = 1;"), std::string::npos);
  EXPECT_NE(slurp(with_a / "model_info.hpp").find("kConstraintNames = {\"tip\"};"), std::string::npos);
  // the bytes of the constraints file are hashed, so a changed comment changes every banner
  for (const char* f : {"constraints.hpp", "mass_matrix.hpp", "model_info.hpp"})
    EXPECT_NE(hash_line(slurp(with_a / f)), hash_line(slurp(with_b / f))) << f;
  EXPECT_NE(hash_line(slurp(with_a / "mass_matrix.hpp")), hash_line(slurp(without / "mass_matrix.hpp")));
  EXPECT_FALSE(fs::exists(without / "constraints.hpp"));
  EXPECT_NE(slurp(without / "model_info.hpp").find("kConstraints = 0;"), std::string::npos);
  EXPECT_EQ(slurp(without.parent_path() / "arm2.hpp").find("constraint"), std::string::npos);
}

// --instances adds ID/instances/FUNCTION.cpp, one per function (the five constraint_*
// with --constraints), each defining the instance its header declares extern, and
// leaves every other file as it is without the flag.
TEST(GenerateCli, InstancesAreOneTranslationUnitPerFunctionBesideTheSameHeaders) {
  const fs::path dir = scratch("generate_cli_instances");
  const fs::path rows = write(dir / "tip.constraints.yaml",
                              "constraints:\n  - {name: tip, type: point_on_plane, body: link2, point: [0.5, 0, 0], "
                              "normal: [1, 0, 0], offset: 0.5}\n");
  const std::string args = "generate " + shell_quoted(kArm2) + " --constraints " + shell_quoted(rows) + " --out ";
  const auto plain = mbgen::test::run_generator(dir, args + shell_quoted(dir / "plain"));
  const auto with = mbgen::test::run_generator(dir, args + shell_quoted(dir / "with") + " --instances");
  ASSERT_EQ(plain.code, 0) << plain.err;
  ASSERT_EQ(with.code, 0) << with.err;
  std::set<fs::path> headers, instances;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir / "with")) {
    if (!e.is_regular_file()) continue;
    const fs::path relative = fs::relative(e.path(), dir / "with");
    (relative.parent_path() == "arm2/instances" ? instances : headers).insert(relative);
  }
  for (const fs::path& h : headers) EXPECT_EQ(slurp(dir / "with" / h), slurp(dir / "plain" / h)) << h;
  EXPECT_EQ(count_files(dir / "plain"), static_cast<int>(headers.size()));

  const std::vector<std::string> functions{
      "mass_matrix", "coriolis", "gravity", "inverse_dynamics", "bias", "forward_dynamics", "kane_a", "kane_b",
      "kane_c", "kane_f", "body_poses", "com_positions", "angular_velocities", "com_velocities",
      "angular_accelerations", "com_accelerations", "com_jacobians", "angular_jacobians",
      "inverse_dynamics_directional", "inverse_dynamics_from_parameters", "inverse_dynamics_derivatives",
      "forward_dynamics_derivatives", "regressor", "inertial_parameters", "constraint_phi", "constraint_jacobian",
      "constraint_bias", "constraint_phi_t", "constraint_phi_tt"};  // as cmake/MbgenAddModel.cmake lists them
  std::set<fs::path> expected;
  for (const std::string& f : functions) expected.insert(fs::path("arm2/instances") / (f + ".cpp"));
  EXPECT_EQ(instances, expected);
  // each extern declaration of a header is the definition of one instance file, which includes that header
  std::size_t externs = 0;
  for (const fs::path& h : headers) {
    const std::string text = slurp(dir / "with" / h);
    const bool quantity = h.filename() != "model_info.hpp" && h.filename() != "arm2.hpp";
    EXPECT_EQ(text.find("#ifdef MBGEN_SEPARATE_ARM2\n") != std::string::npos, quantity) << h;
    const std::string marker = "\nextern template ";
    for (std::size_t at = text.find(marker); at != std::string::npos; at = text.find(marker, at + 1)) {
      const std::string declaration = text.substr(at + 8, text.find('\n', at + 1) - at - 8);
      std::string head = declaration.substr(0, declaration.find('('));  // template R name or template R name<double>
      if (head.back() == '>') head.erase(head.rfind('<'));
      const std::string function = head.substr(head.rfind(' ') + 1);
      const std::string instance = slurp(dir / "with" / "arm2" / "instances" / (function + ".cpp"));
      EXPECT_NE(instance.find("\n" + declaration + "\n"), std::string::npos) << declaration;
      EXPECT_NE(instance.find("#include \"../" + h.filename().string() + "\"\n"), std::string::npos) << function;
      ++externs;
    }
  }
  EXPECT_EQ(externs, functions.size());
}

}  // namespace
