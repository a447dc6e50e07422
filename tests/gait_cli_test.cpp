// `mbgen gait` run as a real process: exit codes, messages, outputs.
#include "csv.hpp"
#include "tolerances.hpp"

#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

const fs::path& kData = mbgen::test::kWinterDir;

fs::path scratch(const std::string& name) { return mbgen::test::scratch("gait_cli_" + name); }

using mbgen::test::Outcome;

Outcome run(const fs::path& dir, const std::string& args, const std::string& env = "") {
  return mbgen::test::run_mbgen(dir, args, env);
}

// a copy of the data folder with one cell of one file replaced
fs::path corrupted_data(const fs::path& dir, const std::string& file, int line, int column,
                        const std::string& cell) {
  const fs::path data = dir / "data";
  fs::copy(kData, data);
  std::ifstream in(data / file);
  std::string text, row;
  for (int n = 1; std::getline(in, row); ++n) {
    if (n == line) {
      std::vector<std::string> f;
      std::stringstream ss(row);
      for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
      f.at(column - 1) = cell;
      row.clear();
      for (std::size_t j = 0; j < f.size(); ++j) row += (j ? "," : "") + f[j];
    }
    text += row + "\n";
  }
  in.close();
  std::ofstream(data / file, std::ios::trunc) << text;
  return data;
}

TEST(GaitCli, MissingDataDirExitsTwo) {
  const fs::path dir = scratch("missing");
  const Outcome r = run(dir, "gait --data '" + (dir / "nowhere").string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nowhere: data directory not found"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(GaitCli, MalformedNumberExitsTwoNamingFileLineColumnAndWritesNothing) {
  const fs::path dir = scratch("malformed");
  // kinematics_leg.csv column 10 is com_ax_m_s2; line 12 is frame 11
  const fs::path data = corrupted_data(dir, "kinematics_leg.csv", 12, 10, "1.2.3");
  const Outcome r = run(dir, "gait --data '" + data.string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("kinematics_leg.csv:12: column 10 'com_ax_m_s2': not a finite number: '1.2.3'"),
            std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(GaitCli, NanExitsTwo) {
  const fs::path dir = scratch("nan");
  const fs::path data = corrupted_data(dir, "force_plate.csv", 40, 7, "nan");
  const Outcome r = run(dir, "gait --data '" + data.string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("force_plate.csv:40: column 7 'grf_y_N': not a finite number"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(GaitCli, BadRouteExitsTwo) {
  const fs::path dir = scratch("route_bogus");
  EXPECT_EQ(run(dir, "gait --route bogus --out '" + (dir / "out").string() + "'").code, 2);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(GaitCli, BothRoutesWriteBothRoutesColumns) {
  const fs::path dir = scratch("both");
  const fs::path out = dir / "out";
  const Outcome r = run(dir, "gait --route both --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("generated"), std::string::npos) << r.out;
  const mbgen::CsvTable t = mbgen::CsvTable::read(out / "gait.csv");
  for (const char* j : {"ankle", "knee", "hip"})
    for (const char* q : {"Fx", "Fy", "M"})
      for (const char* kind : {"fbd", "generated", "winter", "err_fbd", "err_generated"})
        EXPECT_TRUE(t.has_column(std::string(j) + "_" + q + "_" + kind)) << j << q << kind;
  // summary rows for both routes; route 2 (CoM-matched by default) within the targets
  EXPECT_NE(r.out.find("Route 2 joint centres: com"), std::string::npos) << r.out;
  const mbgen::CsvTable summary = mbgen::CsvTable::read(out / "gait_summary.csv");
  const std::vector<std::string> route = summary.text("route"), qty = summary.text("quantity"),
                                 phase = summary.text("phase"), joint = summary.text("joint");
  EXPECT_NE(std::find(route.begin(), route.end(), "fbd"), route.end());
  EXPECT_NE(std::find(route.begin(), route.end(), "generated"), route.end());
  const std::vector<double> rms = summary.numbers("rms");
  for (std::size_t i = 0; i < rms.size(); ++i) {
    if (route[i] != "generated" || phase[i] == "all") continue;
    EXPECT_LE(rms[i], qty[i] == "M" ? mbgen::tol::kRoute2MomentRms : mbgen::tol::kRoute2ForceRms)
        << joint[i] << " " << qty[i] << " " << phase[i];
  }
  // route 2 alone has no route 1 columns
  const fs::path out2 = dir / "out2";
  ASSERT_EQ(run(dir, "gait --route generated --out '" + out2.string() + "'").code, 0);
  const mbgen::CsvTable t2 = mbgen::CsvTable::read(out2 / "gait.csv");
  EXPECT_TRUE(t2.has_column("hip_M_generated"));
  EXPECT_FALSE(t2.has_column("hip_M_fbd"));
}

// --joint-centres picks route 2's mode and says which; a bad value is refused before any output
TEST(GaitCli, JointCentresOptionSelectsAndReportsTheMode) {
  const fs::path dir = scratch("centres");
  const Outcome help = run(dir, "gait --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--joint-centres"), std::string::npos) << help.out;
  const auto hip_m_swing = [](const fs::path& out) {
    const mbgen::CsvTable t = mbgen::CsvTable::read(out / "gait_summary.csv");
    const std::vector<std::string> joint = t.text("joint"), qty = t.text("quantity"), phase = t.text("phase");
    const std::vector<double> rms = t.numbers("rms");
    for (std::size_t i = 0; i < rms.size(); ++i)
      if (joint[i] == "hip" && qty[i] == "M" && phase[i] == "swing") return rms[i];
    return -1.0;
  };
  double com_rms = 0.0;
  for (const char* mode : {"com", "markers", "fixed"}) {
    const fs::path out = dir / mode;
    const Outcome r = run(dir, std::string("gait --route generated --joint-centres ") + mode + " --out '" +
                                   out.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find(std::string("Route 2 joint centres: ") + mode + " ("), std::string::npos) << r.out;
    if (std::string(mode) == "com") {
      com_rms = hip_m_swing(out);
    } else {
      // the modes give different loads (the rigid model on the markers misses Winter's CoMs)
      EXPECT_NE(hip_m_swing(out), com_rms) << mode;
    }
  }
  EXPECT_GE(com_rms, 0.0);
  const Outcome bad = run(dir, "gait --joint-centres bogus --out '" + (dir / "bad").string() + "'");
  EXPECT_EQ(bad.code, 2);
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

TEST(GaitCli, ProstheticWritesDifferencesAndPeaks) {
  const fs::path dir = scratch("prosthetic");
  const fs::path out = dir / "out";
  const Outcome r = run(dir, "gait --prosthetic --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Route 2 joint centres: com"), std::string::npos) << r.out;
  const mbgen::CsvTable t = mbgen::CsvTable::read(out / "gait_prosthetic.csv");
  EXPECT_EQ(t.rows(), 106u);
  const std::vector<double> h = t.numbers("knee_M_human"), p = t.numbers("knee_M_prosthetic"),
                            d = t.numbers("knee_M_diff");
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(d[i], p[i] - h[i], mbgen::tol::kExactTol);
  const mbgen::CsvTable peaks = mbgen::CsvTable::read(out / "gait_prosthetic_peaks.csv");
  EXPECT_EQ(peaks.rows(), 6u);  // human and prosthetic x ankle, knee, hip
  for (const char* c : {"model", "joint", "max_abs_F_N", "Fx_N", "Fy_N", "F_frame", "max_abs_M_Nm", "M_Nm", "M_frame"})
    EXPECT_TRUE(peaks.has_column(c)) << c;
  for (double f : peaks.numbers("F_frame")) {
    EXPECT_GE(f, 1.0);
    EXPECT_LE(f, 96.0);
  }
  // a file that is not a winter_leg model is refused before anything is written
  const fs::path out3 = dir / "out3";
  const Outcome bad = run(dir, "gait --prosthetic '" + mbgen::test::model_path("leg3.yaml") + "' --out '" + out3.string() + "'");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("not a winter_leg model"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(out3));
}

TEST(GaitCli, GoodRunWritesTablesPlotsAndSummary) {
  const fs::path dir = scratch("good");
  const fs::path out = dir / "out";
  const Outcome r = run(dir, "gait --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("hip"), std::string::npos) << r.out;

  const mbgen::CsvTable t = mbgen::CsvTable::read(out / "gait.csv");
  EXPECT_EQ(t.rows(), 106u);
  for (const char* j : {"ankle", "knee", "hip"}) {
    for (const char* q : {"Fx", "Fy", "M"}) {
      for (const char* kind : {"fbd", "winter", "err_fbd"}) {
        EXPECT_TRUE(t.has_column(std::string(j) + "_" + q + "_" + kind)) << j << q << kind;
      }
    }
  }
  // the error column is ours minus Winter's
  const std::vector<double> ours = t.numbers("knee_M_fbd"), ref = t.numbers("knee_M_winter"),
                            err = t.numbers("knee_M_err_fbd");
  for (std::size_t i = 0; i < ours.size(); ++i) EXPECT_NEAR(err[i], ours[i] - ref[i], mbgen::tol::kExactTol);

  const mbgen::CsvTable s = mbgen::CsvTable::read(out / "gait_summary.csv");
  const std::vector<std::string> qty = s.text("quantity");
  const std::vector<double> rms = s.numbers("rms");
  for (std::size_t i = 0; i < qty.size(); ++i) {
    if (qty[i] == "M") {
      EXPECT_LE(rms[i], mbgen::tol::kWinterMomentRms);
    }
  }

  const bool gnuplot_missing = r.err.find("gnuplot not found") != std::string::npos;
  for (const char* png : {"gait_grf", "gait_ankle_force", "gait_ankle_moment", "gait_knee_force",
                          "gait_knee_moment", "gait_hip_force", "gait_hip_moment"}) {
    EXPECT_TRUE(fs::exists(out / (std::string(png) + ".gp"))) << png;
    if (!gnuplot_missing) {
      EXPECT_GT(fs::file_size(out / (std::string(png) + ".png")), 0u) << png;
    }
  }
  // no temporary files left behind
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
}

// The pelvis residuals: a CSV over frames 1-96 whose route 1 check columns equal the
// generated ones, a figure, and the summary on stdout (whatever --route says).
TEST(GaitCli, PelvisResidualsWrittenAndChecked) {
  const fs::path dir = scratch("pelvis");
  for (const char* route : {"fbd", "generated"}) {
    const fs::path out = dir / route;
    const Outcome r = run(dir, std::string("gait --route ") + route + " --out '" + out.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("Pelvis residuals"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("route 1 check"), std::string::npos) << r.out;
    const mbgen::CsvTable t = mbgen::CsvTable::read(out / "pelvis_residuals.csv");
    EXPECT_EQ(t.rows(), 96u);
    for (const char* c : {"frame", "t", "phase", "moment_point_x", "moment_point_y"}) EXPECT_TRUE(t.has_column(c)) << c;
    for (const char* q : {"Fx", "Fy", "Mz"}) {
      const std::vector<double> g = t.numbers(q), c = t.numbers(std::string(q) + "_route1"),
                                d = t.numbers(std::string(q) + "_diff");
      double scale = 0.0;
      for (double v : c) scale = std::max(scale, std::abs(v));
      for (std::size_t i = 0; i < g.size(); ++i) {
        EXPECT_NEAR(d[i], g[i] - c[i], mbgen::tol::kExactTol * scale) << q << " row " << i;
        EXPECT_LE(std::abs(g[i] - c[i]), mbgen::tol::kExactTol * scale) << q << " row " << i;
      }
    }
    const std::vector<double> frame = t.numbers("frame");
    EXPECT_EQ(frame.front(), 1.0);
    EXPECT_EQ(frame.back(), 96.0);
    EXPECT_TRUE(fs::exists(out / "pelvis_residuals.gp"));
    if (r.err.find("gnuplot not found") == std::string::npos) {
      EXPECT_GT(fs::file_size(out / "pelvis_residuals.png"), 0u);
    }
  }
}

// Without the 1/2 HAT's kinematics the run stops naming the file, and writes nothing.
TEST(GaitCli, MissingHalfHatKinematicsExitsTwo) {
  const fs::path dir = scratch("no_hat");
  const fs::path data = dir / "data";
  fs::copy(kData, data);
  fs::remove(data / "kinematics_half_hat.csv");
  const Outcome r = run(dir, "gait --data '" + data.string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("kinematics_half_hat.csv"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(GaitCli, WithoutGnuplotStillWritesCsv) {
  const fs::path dir = scratch("nognuplot");
  const Outcome r = run(dir, "gait --out '" + (dir / "out").string() + "'", "PATH=/nonexistent");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("gnuplot not found: PNG skipped, CSV written"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "gait.csv"));
  EXPECT_FALSE(fs::exists(dir / "out" / "gait_grf.png"));
}

}  // namespace
