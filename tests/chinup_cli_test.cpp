// `mbgen chinup` run as a program: the presets (a real chin-up by default, the
// paper's literal reading on request), via points on the command line, and
// the usage errors of --preset and --via.
#include "cli_runner.hpp"
#include "csv.hpp"
#include "tolerances.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using mbgen::test::run_mbgen;
using mbgen::test::scratch;

constexpr double kRadToDeg = 180.0 / M_PI;

// The trunk's absolute angle from hanging, in degrees, at every sample of a
// run's CSV: the sum of the relative angles along the chain bar -> trunk
// (hand, wrist, elbow, shoulder; every hinge is about +y).
std::vector<double> trunk_angle_deg(const fs::path& csv) {
  const mbgen::CsvTable table = mbgen::CsvTable::read(csv);
  std::vector<double> sum(table.rows(), 0.0);
  for (const char* joint : {"hand", "wrist", "elbow", "shoulder"}) {
    const std::vector<double> q = table.numbers(std::string("q_") + joint);  // rad
    for (std::size_t k = 0; k < q.size(); ++k) sum[k] += q[k] * kRadToDeg;
  }
  return sum;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(ChinupCli, DefaultPresetIsARealChinup) {
  const fs::path dir = scratch("chinup_cli_default_preset");
  const auto r = run_mbgen(dir, "chinup --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<double> trunk = trunk_angle_deg(dir / "out" / "chinup_C.csv");
  ASSERT_EQ(trunk.size(), 1001u);  // the default 1000 intervals
  for (std::size_t k = 0; k < trunk.size(); ++k) EXPECT_LE(std::abs(trunk[k]), 90.0) << "sample " << k;
}

// paper-literal is the chinup preset with shoulder = neck = +155 deg: the same
// files byte for byte as the explicit --final overrides, and the trunk turns
// over the bar: 60 + 0 + 170 + 155 = 385 deg at the end.
TEST(ChinupCli, PaperLiteralPresetIsTheFullTurn) {
  const fs::path dir = scratch("chinup_cli_paper_literal");
  const fs::path literal = dir / "literal", explicit_final = dir / "explicit";
  const auto a = run_mbgen(dir, "chinup --samples 400 --preset paper-literal --out '" + literal.string() + "'");
  ASSERT_EQ(a.code, 0) << a.err;
  const std::string csv_a = mbgen::test::slurp(literal / "chinup_C.csv");
  const auto b = run_mbgen(dir, "chinup --samples 400 --preset chinup --final shoulder=155 --final neck=155 --out '" +
                                    explicit_final.string() + "'");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_FALSE(csv_a.empty());
  EXPECT_EQ(csv_a, mbgen::test::slurp(explicit_final / "chinup_C.csv"));
  EXPECT_EQ(mbgen::test::slurp(literal / "chinup_summary.csv"), mbgen::test::slurp(explicit_final / "chinup_summary.csv"));
  EXPECT_EQ(a.out, b.out);
  const std::vector<double> trunk = trunk_angle_deg(literal / "chinup_C.csv");
  // the plan ends on q2 to kBoundary rad per coordinate, four of them summed
  EXPECT_NEAR(max_abs(trunk), 385.0, 4 * mbgen::tol::kBoundary * kRadToDeg);
  EXPECT_GT(trunk[trunk.size() / 2], 90.0);  // half way through it is already past horizontal
}

// A via point on the command line reaches the CSV: at t = 1 s (sample 500 of
// 1000) the elbow is at the given 120 deg, and the hand, not named, at the
// single-segment plan's value there: rest to rest in 2 s, q(1 s) is half way,
// 60 / 2 = 30 deg (the cubic 3 s^2 - 2 s^3 at s = 1/2).
TEST(ChinupCli, ViaPointRunsTheWholeStudy) {
  const fs::path dir = scratch("chinup_cli_via");
  const fs::path out = dir / "out";
  const auto r = run_mbgen(dir, "chinup --via 1.0:elbow=120,shoulder=-60 --via 1.5:bar_z=0.1:qd=elbow=30 --out '" +
                                    out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("E_pos"), std::string::npos);
  for (const char* f : {"chinup_C.csv", "chinup_summary.csv", "chinup_C_moments.png"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  const mbgen::CsvTable table = mbgen::CsvTable::read(out / "chinup_C.csv");
  ASSERT_EQ(table.rows(), 1001u);
  EXPECT_NEAR(table.numbers("t")[500], 1.0, mbgen::tol::kRoundoff);
  EXPECT_NEAR(table.numbers("q_elbow")[500] * kRadToDeg, 120.0, mbgen::tol::kBoundary * kRadToDeg);
  EXPECT_NEAR(table.numbers("q_shoulder")[500] * kRadToDeg, -60.0, mbgen::tol::kBoundary * kRadToDeg);
  EXPECT_NEAR(table.numbers("q_hand")[500] * kRadToDeg, 30.0, mbgen::tol::kBoundary * kRadToDeg);
  EXPECT_NEAR(table.numbers("q_bar_z")[750], 0.1, mbgen::tol::kBoundary);
  EXPECT_NEAR(table.numbers("qd_elbow")[750] * kRadToDeg, 30.0, mbgen::tol::kBoundary * kRadToDeg);
}

TEST(ChinupCli, BadPresetAndViaSpecsAreUsageErrors) {
  struct Case {
    std::string args, message;
  } cases[] = {
      {"--preset nosuch", "--preset 'nosuch': unknown; the presets of"},
      {"--preset nosuch", "are: chinup, paper-literal"},
      {"--via 0:elbow=10", "--via '0:elbow=10': time 0 s is not strictly inside (t1, t2) = (0, 2)"},
      {"--via 2:elbow=10", "time 2 s is not strictly inside"},
      {"--via 3.5:elbow=10", "time 3.5 s is not strictly inside"},
      {"--via 1.2:elbow=10 --t2 1", "time 1.2 s is not strictly inside (t1, t2) = (0, 1)"},
      {"--via 1.5:elbow=10 --via 1.0:elbow=20", "--via '1.0:elbow=20': time 1 s is not after the previous via point's 1.5 s"},
      {"--via 1:elbow=10 --via 1:elbow=20", "is not after the previous via point's"},
      {"--via 1:elbw=10", "--via '1:elbw=10': 'elbw=10': expected NAME=VALUE with NAME a coordinate of chinup14"},
      {"--via 1:elbow", "'elbow': expected NAME=VALUE"},
      {"--via 1:", "'': expected NAME=VALUE"},
      {"--via 1:elbow=10,", "'': expected NAME=VALUE"},
      {"--via 1:elbow=abc", "--via '1:elbow=abc' elbow: 'abc' is not a finite number"},
      {"--via 1:elbow=nan", "'nan' is not a finite number"},
      {"--via abc:elbow=1", "--via 'abc:elbow=1' time: 'abc' is not a finite number"},
      {"--via 1", "--via '1': expected T:NAME=VALUE"},
      {"--via 1:elbow=10:elbow=3", "expected T:NAME=VALUE"},
      {"--via 1:elbow=10:qd=elbow=x", "--via '1:elbow=10:qd=elbow=x' qd elbow: 'x' is not a finite number"},
      {"--via 1:elbow=10:qd=", "qd: '': expected NAME=VALUE"},
      {"--via 1:elbow=10,elbow=20", "'elbow' is given twice"},
      {"--via 1:elbow=10 --sweep 1:2:0.5", "--via and --sweep"},
  };
  for (const Case& c : cases) {
    const fs::path dir = scratch("chinup_cli_bad_via");
    const std::string out = (dir / "out").string();
    const auto r = run_mbgen(dir, "chinup --out '" + out + "' " + c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("mbgen: error: ", 0), 0u) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
    EXPECT_FALSE(fs::exists(out)) << c.args << " wrote output";
  }
}

TEST(ChinupCli, HelpDescribesPresetsAndVias) {
  const fs::path dir = scratch("chinup_cli_help");
  const auto r = run_mbgen(dir, "chinup --help");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s : {"--preset", "--via", "paper-literal", "-205", "single-segment plan", "free"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

}  // namespace

namespace {

TEST(ChinupCli, BadCollocationOptionsAreUsageErrors) {
  struct Case {
    std::string args, message;
  } cases[] = {
      {"--method spline", "--method"},
      {"--method collocation --cost effort", "--cost"},
      {"--method collocation --nodes 1", "--nodes: 1 is not between 2 and 2000"},
      {"--method collocation --nodes x", "--nodes"},
      {"--method collocation --passive grip", "--passive: 'grip' is not a coordinate of chinup14 (coordinates: bar_x"},
      {"--method collocation --passive hand,hand", "--passive: 'hand' is given twice"},
      {"--method collocation --torque-limit hand", "--torque-limit 'hand': expected NAME=NM"},
      {"--method collocation --torque-limit hand=-5", "--torque-limit 'hand=-5': the limit must be > 0"},
      {"--method collocation --torque-limit hand=abc", "--torque-limit hand: 'abc' is not a finite number"},
      {"--method collocation --torque-limit palm=5", "'palm' is not a coordinate of chinup14"},
      {"--method collocation --torque-limit elbow=5 --torque-limit elbow=6", "--torque-limit: 'elbow' is given twice"},
      {"--method collocation --regularization -1", "--regularization: -1 must be finite and >= 0"},
      {"--method collocation --sweep 1:2:0.5", "--sweep needs --method lq"},
      {"--method collocation --via 1:elbow=10", "--via needs --method lq"},
      {"--cost torque", "--cost needs --method collocation"},
      {"--passive hand", "--passive needs --method collocation"},
      {"--method collocation --hessian bfgs", "--hessian"},
      {"--hessian limited-memory", "--hessian needs --method collocation"},
      {"--method collocation --cost energy --energy-form abs", "--energy-form"},
      {"--method collocation --cost torque --energy-form split", "--energy-form needs --cost energy"},
      {"--energy-form smooth", "--energy-form needs --method collocation"},
      {"--method collocation --cost energy --power-smoothing 2",
       "--power-smoothing needs --cost energy --energy-form smooth"},
      {"--method collocation --cost energy --energy-form smooth --power-smoothing 0", "--power-smoothing: 0 must be"},
  };
  for (const Case& c : cases) {
    const fs::path dir = scratch("chinup_cli_bad_collocation");
    const std::string out = (dir / "out").string();
    const auto r = run_mbgen(dir, "chinup --out '" + out + "' " + c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("mbgen: error: ", 0), 0u) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
    EXPECT_FALSE(fs::exists(out)) << c.args << " wrote output";
  }
}

// A small collocation run with the grip passive: the LQ run's files for the plan
// (one row per node), the comparison files, and no moment at the hand.
TEST(ChinupCli, SmallCollocationRunWithAPassiveGrip) {
  const fs::path dir = scratch("chinup_cli_collocation");
  const fs::path out = dir / "out";
  const auto r = run_mbgen(dir, "chinup --method collocation --cost torque --nodes 10 --samples 100 --passive hand --out '" +
                                    out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("LQ plan against collocation"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("int_tau2"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("ipopt iteration    0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("exact Hessian"), std::string::npos) << r.err;  // the default
  for (const char* f : {"chinup_C.csv", "chinup_C_moments.png", "chinup_C_compare.csv", "chinup_C_compare_moments.png",
                        "chinup_C_compare_powers.png", "chinup_summary.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const mbgen::CsvTable table = mbgen::CsvTable::read(out / "chinup_C.csv");
  ASSERT_EQ(table.rows(), 11u);
  for (const double tau : table.numbers("tau_hand")) EXPECT_LE(std::abs(tau), mbgen::tol::kCollocationConstraint);
  EXPECT_NEAR(table.numbers("q_elbow").back() * kRadToDeg, 170.0, mbgen::tol::kBoundary * kRadToDeg);
  const mbgen::CsvTable compare = mbgen::CsvTable::read(out / "chinup_C_compare.csv");
  EXPECT_GT(max_abs(compare.numbers("tau_lq_hand")), 100.0);  // the LQ plan needs a grip moment
}

// The energy cost on few nodes: the split form and the exact Hessian by default, named in
// the output, and a plan that does the potential-energy change's work at least.
TEST(ChinupCli, SmallEnergyRunUsesTheSplitForm) {
  const fs::path dir = scratch("chinup_cli_collocation_energy");
  const fs::path out = dir / "out";
  const auto r =
      run_mbgen(dir, "chinup --method collocation --cost energy --nodes 10 --samples 100 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("cost energy (split), 10 intervals, exact Hessian"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("LQ plan against collocation (energy (split) cost, 10 intervals)"), std::string::npos) << r.out;
  const mbgen::CsvTable summary = mbgen::CsvTable::read(out / "chinup_summary.csv");
  ASSERT_EQ(summary.numbers("E_pos").size(), 1u);
  EXPECT_GE(summary.numbers("E_pos")[0], summary.numbers("delta_U")[0]);
}

TEST(ChinupCli, HelpDescribesCollocation) {
  const fs::path dir = scratch("chinup_cli_help_collocation");
  const auto r = run_mbgen(dir, "chinup --help");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s : {"--method", "--cost", "--nodes", "--passive", "--torque-limit", "--regularization",
                        "--range-margin", "--energy-form", "split", "--power-smoothing", "--hessian", "limited-memory",
                        "compare_moments"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

}  // namespace
