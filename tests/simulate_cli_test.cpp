// `mbgen simulate` end to end: the report's example writes its CSV with small
// residuals; bad models, constraints, torques and options exit 2 with a message
// naming the problem and write nothing.
#include "cli_runner.hpp"
#include "csv.hpp"
#include "tolerances.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

namespace {

using mbgen::test::run_mbgen;
using mbgen::test::scratch;

const std::string kChain = "'" + mbgen::test::model_path("chain3_constrained.yaml") + "'";
const std::string kLine = "'" + mbgen::test::model_path("chain3_line.constraints.yaml") + "'";

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(SimulateCli, ReportExampleWritesCsvWithSmallResiduals) {
  const auto dir = scratch("simulate_cli_example");
  const auto out = dir / "out";
  const auto r = run_mbgen(dir, "simulate " + kChain + " --constraints " + kLine + " --t 0.6 --dt 0.01 --out '" +
                                    out.string() + "'",
                           "PATH=/nonexistent");  // no gnuplot: the CSV alone
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("mbgen simulate: t = 0.600"), std::string::npos) << r.err;
  const mbgen::CsvTable csv = mbgen::CsvTable::read(out / "simulation.csv");
  EXPECT_EQ(csv.rows(), 61u);
  for (const char* col : {"t", "q_hip", "qd_knee", "qdd_ankle", "tau_hip", "lambda_line", "lambda_speed", "phi_norm",
                          "velocity_residual", "constraint_power", "energy"})
    EXPECT_TRUE(csv.has_column(col)) << col;
  const std::vector<double> phi = csv.numbers("phi_norm");
  EXPECT_LE(*std::max_element(phi.begin(), phi.end()), mbgen::tol::kConstraintResidual);
}

TEST(SimulateCli, TorqueTableDrivesAFreeRun) {
  const auto dir = scratch("simulate_cli_torques");
  write(dir / "tau.csv", "t,tau_hip,tau_knee\n0,0,1\n1,10,1\n");
  const auto r = run_mbgen(dir, "simulate " + kChain + " --torques '" + (dir / "tau.csv").string() +
                                    "' --t 1 --dt 0.25 --q0 hip=-1.5 --out '" + (dir / "out").string() + "'",
                           "PATH=/nonexistent");
  ASSERT_EQ(r.code, 0) << r.err;
  const mbgen::CsvTable csv = mbgen::CsvTable::read(dir / "out" / "simulation.csv");
  const std::vector<double> hip = csv.numbers("tau_hip"), ankle = csv.numbers("tau_ankle"), q = csv.numbers("q_hip");
  ASSERT_EQ(hip.size(), 5u);
  EXPECT_NEAR(hip[1], 2.5, mbgen::tol::kRoundoff);  // linear interpolation at t = 0.25
  EXPECT_EQ(ankle[2], 0.0);                         // no column: tau = 0
  EXPECT_EQ(q[0], -1.5);
}

struct BadCase {
  std::string name, args, expect;
};

TEST(SimulateCli, BadInputExits2AndWritesNothing) {
  const auto dir = scratch("simulate_cli_bad");
  write(dir / "unknown_body.yaml", "constraints:\n  - {name: c, type: point_on_plane, body: hand, normal: [1, 0, 0], offset: 0}\n");
  write(dir / "bad_normal.yaml", "constraints:\n  - name: c\n    type: point_on_plane\n    body: foot\n    normal: [0, 0, 0]\n    offset: 0\n");
  write(dir / "bad_type.yaml", "constraints:\n  - {name: c, type: hinge}\n");
  write(dir / "bad_coord.yaml", "initial:\n  q: {elbow: 1}\nconstraints: []\n");
  write(dir / "dependent.yaml",
        "constraints:\n  - {name: a, type: coupling, coordinate: knee, to: hip, ratio: 1}\n"
        "  - {name: b, type: coupling, coordinate: knee, to: hip, ratio: 1, offset: 0}\n");
  write(dir / "tau_unknown.csv", "t,tau_elbow\n0,1\n1,1\n");
  write(dir / "tau_short.csv", "t,tau_hip\n0,1\n0.5,1\n");
  write(dir / "tau_nan.csv", "t,tau_hip\n0,nan\n1,1\n");
  const std::string d = "'" + dir.string() + "/";
  const std::vector<BadCase> cases = {
      {"unknown body", "--constraints " + d + "unknown_body.yaml'", "unknown_body.yaml:2: constraint c: unknown body 'hand'"},
      {"zero normal", "--constraints " + d + "bad_normal.yaml'", "bad_normal.yaml:5: constraint c: 'normal' must not be zero"},
      {"unknown type", "--constraints " + d + "bad_type.yaml'", "unknown type 'hinge'"},
      {"unknown coordinate", "--constraints " + d + "bad_coord.yaml'", "unknown coordinate 'elbow'"},
      {"dependent rows", "--constraints " + d + "dependent.yaml'", "initial state"},
      {"missing file", "--constraints " + d + "none.yaml'", "none.yaml"},
      {"torque column", "--torques " + d + "tau_unknown.csv'", "column 'tau_elbow'"},
      {"torque range", "--torques " + d + "tau_short.csv'", "covers t = 0 to 0.5 s"},
      {"torque nan", "--torques " + d + "tau_nan.csv'", "tau_nan.csv"},
      {"q0 name", "--q0 elbow=1", "--q0 'elbow=1'"},
      {"q0 value", "--q0 hip=nan", "not a finite number"},
      {"qd0 value", "--qd0 hip=1x", "not a finite number"},
      {"t nan", "--t nan", "--t"},
      {"method", "--method euler", "--method 'euler'"},
  };
  for (const BadCase& c : cases) {
    const auto out = dir / "out";
    std::string args = "simulate " + kChain + " " + c.args;
    if (c.args.find("--t ") == std::string::npos) args += " --t 1";
    const auto r = run_mbgen(dir, args + " --out '" + out.string() + "'");
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.name;
  }
}

TEST(SimulateCli, BadModelExits2) {
  const auto dir = scratch("simulate_cli_bad_model");
  const auto r = run_mbgen(dir, "simulate '" + (dir / "none.yaml").string() + "' --t 1 --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
