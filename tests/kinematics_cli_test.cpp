// `mbgen kinematics`: the CSV it writes equals the compiled leg3 header along
// the same motion (degree columns converted), and bad motion files are
// rejected with file, line and column, exit code 2 and nothing written.
#include "cli_runner.hpp"
#include "csv.hpp"
#include "tolerances.hpp"

#include "leg3.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using mbgen::test::run_mbgen;
using mbgen::test::scratch;

const std::string kLeg3 = mbgen::test::model_path("leg3.yaml");
constexpr double kDeg = 3.14159265358979323846 / 180.0;

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

const char* const kHeader = "t,q_hip_deg,q_knee,q_ankle,qd_hip_deg,qd_knee,qd_ankle,qdd_hip,qdd_knee,qdd_ankle\n";

TEST(KinematicsCli, MatchesCompiledHeader) {
  namespace m = mbgen::models::leg3;
  const fs::path dir = scratch("kinematics_cli_ok");
  write(dir / "motion.csv", std::string(kHeader) + "0,-90,0.3,-0.2,120,1.5,-2,10,-4,3\n0.01,-88,0.32,-0.22,110,1.4,-1.9,9,-3,2\n");
  const auto r = run_mbgen(dir, "kinematics '" + kLeg3 + "' --motion '" + (dir / "motion.csv").string() + "' --out '" +
                                    (dir / "out").string() + "'", "PATH=/nonexistent");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("samples/s"), std::string::npos);
  const mbgen::CsvTable table = mbgen::CsvTable::read(dir / "out" / "kinematics.csv");
  ASSERT_EQ(table.rows(), 2u);
  const Eigen::Vector3d q(-90 * kDeg, 0.3, -0.2), qd(120 * kDeg, 1.5, -2), qdd(10, -4, 3);
  const auto x = m::com_positions(q), w = m::angular_velocities(q, qd), v = m::com_velocities(q, qd);
  const auto alpha = m::angular_accelerations(q, qd, qdd), a = m::com_accelerations(q, qd, qdd);
  for (int b = 1; b < m::kBodies; ++b) {
    const std::string body = m::kBodyNames[static_cast<std::size_t>(b)];
    const auto k = static_cast<std::size_t>(b);
    for (int i = 0; i < 3; ++i) {
      const std::string axis(1, "xyz"[i]);
      const auto at = [&](const std::string& name) { return table.numbers(body + "_" + name + axis)[0]; };
      EXPECT_NEAR(at(""), x[k][i], mbgen::tol::kRoundoff) << body << axis;
      EXPECT_NEAR(at("w"), w[k][i], mbgen::tol::kRoundoff) << body << axis;
      EXPECT_NEAR(at("v"), v[k][i], mbgen::tol::kRoundoff) << body << axis;
      EXPECT_NEAR(at("alpha"), alpha[k][i], mbgen::tol::kRoundoff) << body << axis;
      EXPECT_NEAR(at("a"), a[k][i], 10 * mbgen::tol::kRoundoff) << body << axis;
    }
  }
}

struct BadMotion {
  const char* name;
  std::string csv;
  const char* expected;  // in stderr, after the file name
};

void PrintTo(const BadMotion& bad, std::ostream* os) { *os << bad.name; }

class KinematicsCliBad : public ::testing::TestWithParam<BadMotion> {};

TEST_P(KinematicsCliBad, ExitsTwoNamingTheProblemAndWritesNothing) {
  const BadMotion& bad = GetParam();
  const fs::path dir = scratch(std::string("kinematics_cli_") + bad.name);
  write(dir / "motion.csv", bad.csv);
  const auto r = run_mbgen(dir, "kinematics '" + kLeg3 + "' --motion '" + (dir / "motion.csv").string() + "' --out '" +
                                    (dir / "out").string() + "'", "PATH=/nonexistent");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find((dir / "motion.csv").string() + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad.expected), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out")) << "output written for bad input";
}

INSTANTIATE_TEST_SUITE_P(
    Motion, KinematicsCliBad,
    ::testing::Values(
        BadMotion{"missing", "t,q_hip,q_knee,q_ankle,qd_hip,qd_knee,qd_ankle,qdd_hip,qdd_knee\n0,0,0,0,0,0,0,0,0\n",
                  "no column 'qdd_ankle'"},
        BadMotion{"not_a_number", std::string(kHeader) + "0,1,2,3,4,5,6,7,8,9\n0.1,1,2,x,4,5,6,7,8,9\n", ":3: column 4 'q_ankle'"},
        BadMotion{"time_goes_back", std::string(kHeader) + "0.1,1,2,3,4,5,6,7,8,9\n0.1,1,2,3,4,5,6,7,8,9\n",
                  ":3: column 't'"},
        BadMotion{"unknown_coordinate",
                  "t,q_hip,q_knee,q_ankle,qd_hip,qd_knee,qd_ankle,qdd_hip,qdd_knee,qdd_ankle,q_toe_deg\n0,0,0,0,0,0,0,0,0,0,0\n",
                  "column 11 'q_toe_deg': model leg3 has no coordinate 'toe'"},
        BadMotion{"both_units",
                  std::string("t,q_hip,q_hip_deg,q_knee,q_ankle,qd_hip,qd_knee,qd_ankle,qdd_hip,qdd_knee,qdd_ankle\n") +
                      "0,0,0,0,0,0,0,0,0,0,0\n",
                  "'q_hip' and 'q_hip_deg' both given"},
        BadMotion{"header_only", std::string(kHeader), "no samples"},
        BadMotion{"nan", std::string(kHeader) + "0,1,2,3,4,5,6,7,8,9\n0.1,1,2,3,nan,5,6,7,8,9\n",
                  ":3: column 5 'qd_hip_deg': not a finite number: 'nan'"},
        BadMotion{"inf", std::string(kHeader) + "0,1,2,3,4,5,6,7,8,inf\n", ":2: column 10 'qdd_ankle': not a finite number: 'inf'"}),
    [](const ::testing::TestParamInfo<BadMotion>& info) { return std::string(info.param.name); });

}  // namespace
