// The chin-up study: boundary conditions from the model file, the planned
// motion meets them, the joint forces obey the work-energy theorem and agree
// with the independent numeric Newton-Euler, and the CLI rejects bad input
// without writing anything.
#include "chinup_study.hpp"
#include "cli_runner.hpp"
#include "csv.hpp"
#include "model_io.hpp"
#include "tolerances.hpp"

#include <mbgen/lq_planner.hpp>
#include <mbgen/rnea.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const std::string kModel = mbgen::test::model_path("chinup14.yaml");
constexpr double kDeg = M_PI / 180.0;

mbgen::Model subject(const char* s) {
  mbgen::LoadOptions o;
  o.subject = s;
  return mbgen::load_model(kModel, o);
}

TEST(ChinupStudy, BoundaryFromTheModelFile) {
  const mbgen::Model m = subject("C");
  EXPECT_EQ(mbgen::chinup::preset_names(kModel), (std::vector<std::string>{"chinup", "paper-literal"}));
  // default preset chinup: hand 60, elbow 170, neck -205, shoulder -205, hips 20, ankles 60 (deg), the rest 0
  const mbgen::chinup::Boundary b = mbgen::chinup::read_boundary(kModel, m);
  EXPECT_EQ(b.t1, 0.0);
  EXPECT_EQ(b.t2, 2.0);
  EXPECT_TRUE(b.q1.isZero() && b.qd1.isZero() && b.qd2.isZero() && b.via.empty());
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(14);
  expected << 0, 0, 60, 0, 170, -205, -205, 0, 20, 0, 60, 20, 0, 60;
  EXPECT_LT((b.q2 - expected * kDeg).norm(), 1e-15);
  EXPECT_EQ(mbgen::chinup::read_boundary(kModel, m, "chinup").q2, b.q2);
  // paper-literal: the printed +155 deg, a full turn (360 deg) more at shoulder and neck
  const mbgen::chinup::Boundary literal = mbgen::chinup::read_boundary(kModel, m, "paper-literal");
  expected[5] = expected[6] = 155;
  EXPECT_LT((literal.q2 - expected * kDeg).norm(), 1e-15);
  EXPECT_THROW(mbgen::chinup::read_boundary(kModel, m, "nosuch"), std::invalid_argument);
}

// The studies.chinup presets are checked like the rest of the model file.
TEST(ChinupStudy, BadPresetsAreModelErrors) {
  const fs::path dir = mbgen::test::scratch("chinup_presets_bad");
  const std::string text = mbgen::test::slurp(kModel);
  const std::string key = "    default_preset: chinup\n";
  const std::string chinup_final = "final: {q_deg: {neck: -205, shoulder: -205}}";
  struct Case {
    std::string from, to, message;
  } cases[] = {{key, "    default_preset: nosuch\n", "no preset 'nosuch'"},
               {key, "", "several presets: name one in default_preset"},
               {key, key + "    presetz: 1\n", "presetz"},
               {chinup_final, "final: {q_deg: {nek: -205}}", "'nek' is not a coordinate"},
               {chinup_final, "finale: {}", "finale"}};
  const mbgen::Model m = subject("C");
  for (const Case& c : cases) {
    std::string changed = text;
    ASSERT_NE(changed.find(c.from), std::string::npos) << c.from;
    changed.replace(changed.find(c.from), c.from.size(), c.to);
    const fs::path file = dir / "chinup14.yaml";
    std::ofstream(file) << changed;
    try {
      mbgen::chinup::read_boundary(file.string(), m);
      ADD_FAILURE() << c.message;
    } catch (const mbgen::ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

TEST(ChinupStudy, PlanMeetsTheBoundaryStates) {
  const mbgen::Model m = subject("C");
  const mbgen::chinup::Boundary b = mbgen::chinup::read_boundary(kModel, m);
  const mbgen::chinup::Result r = mbgen::chinup::run(m, b, 200);
  const auto& tr = r.trajectory;
  EXPECT_LT((tr.q.row(0).transpose() - b.q1).norm(), mbgen::tol::kBoundary);
  EXPECT_LT((tr.q.row(200).transpose() - b.q2).norm(), mbgen::tol::kBoundary);
  EXPECT_LT(tr.qd.row(0).norm() + tr.qd.row(200).norm(), mbgen::tol::kBoundary);
  EXPECT_DOUBLE_EQ(tr.t[200], b.t2);
}

// Rest to rest, the net work of all joint forces is the potential-energy
// change (kinetic energy is zero at both ends); and E_pos >= Delta U.
TEST(ChinupStudy, WorkEnergyTheoremForEverySubject) {
  for (const char* s : {"A", "B", "C"}) {
    const mbgen::Model m = subject(s);
    const mbgen::chinup::Boundary b = mbgen::chinup::read_boundary(kModel, m);
    const mbgen::chinup::Result r = mbgen::chinup::run(m, b, 1000);
    const mbgen::chinup::Energies& e = r.energies;
    const double net = 2.0 * e.positive - e.absolute;  // int sum P dt
    EXPECT_NEAR(net, e.delta_u, mbgen::tol::kWorkEnergy * e.absolute) << "subject " << s;
    EXPECT_GE(e.positive, e.delta_u) << "subject " << s;
    EXPECT_GT(e.delta_u, 0.0) << "the chin-up raises the body";
  }
}

// The study's torques (generated chinup14_sym with the subject's parameters)
// equal the runtime's numeric Newton-Euler on the loaded model.
TEST(ChinupStudy, TorquesEqualNumericNewtonEuler) {
  const mbgen::Model m = subject("A");
  mbgen::chinup::Boundary b = mbgen::chinup::read_boundary(kModel, m);
  b.t2 = 1.3;
  const mbgen::chinup::Result r = mbgen::chinup::run(m, b, 20);
  const auto& tr = r.trajectory;
  for (Eigen::Index k = 0; k <= 20; ++k) {
    const Eigen::VectorXd tau = mbgen::inverse_dynamics(m, tr.q.row(k).transpose(), tr.qd.row(k).transpose(),
                                                        tr.qdd.row(k).transpose());
    EXPECT_LT((tau - tr.tau.row(k).transpose()).norm(), mbgen::tol::kExact * (1 + tau.norm())) << "sample " << k;
  }
}

// Hanging still, the bar carries the whole weight: the z-slide force is m g.
TEST(ChinupStudy, DeadHangBarForceIsTheWeight) {
  const mbgen::Model m = subject("B");
  mbgen::chinup::Boundary b = mbgen::chinup::read_boundary(kModel, m);
  b.q2 = b.q1;  // stay in the dead hang
  const mbgen::chinup::Result r = mbgen::chinup::run(m, b, 4);
  EXPECT_NEAR(r.trajectory.tau(2, 1), 67.0 * 9.81, mbgen::tol::kExact * 1e3);
  EXPECT_NEAR(r.trajectory.tau(2, 0), 0.0, mbgen::tol::kExact);
  EXPECT_NEAR(r.energies.absolute, 0.0, mbgen::tol::kExact);
}

// A sectional plan through two via points on the default chin-up: at 0.7 s the
// elbow and shoulder are set, velocities free; at 1.4 s the hand is set and its
// velocity given (10 deg/s), the other velocities free.
mbgen::chinup::Boundary with_vias(const mbgen::Model& m) {
  mbgen::chinup::Boundary b = mbgen::chinup::read_boundary(kModel, m);
  const std::size_t n = static_cast<std::size_t>(m.dof());
  mbgen::chinup::Via a{0.7, std::vector<std::optional<double>>(n), std::vector<std::optional<double>>(n)};
  a.q[4] = 100 * kDeg;   // elbow
  a.q[6] = -40 * kDeg;   // shoulder
  mbgen::chinup::Via c{1.4, std::vector<std::optional<double>>(n), std::vector<std::optional<double>>(n)};
  c.q[2] = 50 * kDeg;    // hand
  c.qd[2] = 10 * kDeg;
  b.via = {a, c};
  return b;
}

TEST(ChinupStudy, WithoutViaPointsThePlanIsTheSingleSegment) {
  const mbgen::Model m = subject("C");
  const mbgen::chinup::Boundary b = mbgen::chinup::read_boundary(kModel, m);
  Eigen::VectorXd x1(28), x2(28);
  x1 << b.q1, b.qd1;
  x2 << b.q2, b.qd2;
  const mbgen::LqPlan single(b.t1, b.t2, x1, x2);
  const mbgen::SectionalPlan p = mbgen::chinup::plan(b);
  ASSERT_EQ(p.segments().size(), 1u);
  for (double t : {0.0, 0.3, 1.0, 1.7, 2.0}) {
    EXPECT_EQ(p.q(t), single.q(t)) << t;
    EXPECT_EQ(p.qdd(t), single.qdd(t)) << t;
  }
  EXPECT_EQ(p.cost(), single.cost());
}

// The knots hold the named values, the unnamed coordinates the single-segment
// plan's; q and qd are continuous across every knot, and qdd in every
// coordinate whose knot velocity is free (the optimality condition).
TEST(ChinupStudy, ViaPlanIsContinuousAcrossTheKnots) {
  const mbgen::Model m = subject("C");
  const mbgen::chinup::Boundary b = with_vias(m);
  mbgen::chinup::Boundary plain = b;
  plain.via.clear();
  const mbgen::SectionalPlan single = mbgen::chinup::plan(plain);
  const mbgen::SectionalPlan p = mbgen::chinup::plan(b);
  ASSERT_EQ(p.segments().size(), 3u);
  constexpr double h = mbgen::tol::kKnotStep;
  for (std::size_t v = 0; v < b.via.size(); ++v) {
    const double t = b.via[v].t;
    const Eigen::VectorXd q = p.q(t), expected_q = single.q(t);
    for (Eigen::Index i = 0; i < 14; ++i) {
      const auto& set = b.via[v].q[static_cast<std::size_t>(i)];
      EXPECT_NEAR(q[i], set ? *set : expected_q[i], mbgen::tol::kBoundary) << "knot " << v << " coordinate " << i;
    }
    const mbgen::LqPlan& before = p.segments()[v];
    EXPECT_LT((before.q(t) - q).norm(), mbgen::tol::kBoundary) << "knot " << v;
    // backward and forward differences of q and of qd across the knot
    const Eigen::VectorXd qd_back = (q - p.q(t - h)) / h, qd_fwd = (p.q(t + h) - q) / h;
    const Eigen::VectorXd qdd_back = (p.qd(t) - p.qd(t - h)) / h, qdd_fwd = (p.qd(t + h) - p.qd(t)) / h;
    for (Eigen::Index i = 0; i < 14; ++i) {
      EXPECT_NEAR(qd_back[i], qd_fwd[i], mbgen::tol::kKnotJump) << "qd, knot " << v << " coordinate " << i;
      if (b.via[v].qd[static_cast<std::size_t>(i)]) continue;  // given velocity: qdd may jump
      EXPECT_NEAR(qdd_back[i], qdd_fwd[i], mbgen::tol::kKnotJump) << "qdd, knot " << v << " coordinate " << i;
    }
  }
  // the given velocity is kept, and there the acceleration does jump
  EXPECT_NEAR(p.qd(1.4)[2], 10 * kDeg, mbgen::tol::kBoundary);
  EXPECT_GT(std::abs(p.segments()[1].qdd(1.4)[2] - p.segments()[2].qdd(1.4)[2]), 1e3 * mbgen::tol::kKnotJump);
}

// J is quadratic in the knot velocities with zero gradient at the optimum, and
// d2J/dV_k^2 = 4/h_{k-1} + 4/h_k (lq_planner.hpp), so moving one free velocity
// by +-delta raises J by exactly delta^2/2 (4/h_{k-1} + 4/h_k).
TEST(ChinupStudy, FreeKnotVelocitiesMinimiseTheCost) {
  const mbgen::Model m = subject("C");
  const mbgen::chinup::Boundary b = with_vias(m);
  const mbgen::SectionalPlan best = mbgen::chinup::plan(b);
  const double j = best.cost();
  constexpr double delta = 0.1;  // rad/s or m/s
  const std::vector<double>& times = best.times();
  for (std::size_t v = 0; v < b.via.size(); ++v) {
    const double rise = delta * delta / 2.0 * (4.0 / (times[v + 1] - times[v]) + 4.0 / (times[v + 2] - times[v + 1]));
    for (std::size_t i = 0; i < 14; ++i) {
      if (b.via[v].qd[i]) continue;
      for (double sign : {-1.0, 1.0}) {
        mbgen::chinup::Boundary moved = b;
        for (std::size_t w = 0; w < b.via.size(); ++w)  // every velocity given: the optimum, one moved
          for (std::size_t k = 0; k < 14; ++k) moved.via[w].qd[k] = best.knot_velocities()[w + 1][static_cast<Eigen::Index>(k)];
        *moved.via[v].qd[i] += sign * delta;
        const double jm = mbgen::chinup::plan(moved).cost();
        EXPECT_GT(jm, j) << "knot " << v << " coordinate " << i << " sign " << sign;
        EXPECT_NEAR(jm - j, rise, mbgen::tol::kExact * (1 + j)) << "knot " << v << " coordinate " << i;
      }
    }
  }
}

// The whole study runs on the sectional plan: rest to rest, the net joint work
// is still the potential-energy change (free velocities only, so the power has
// no jump for the trapezoid rule to straddle).
TEST(ChinupStudy, ViaPlanObeysTheWorkEnergyTheorem) {
  const mbgen::Model m = subject("C");
  mbgen::chinup::Boundary b = with_vias(m);
  b.via[1].qd[2].reset();
  const mbgen::chinup::Result r = mbgen::chinup::run(m, b, 1000);
  const mbgen::chinup::Energies& e = r.energies;
  EXPECT_NEAR(2.0 * e.positive - e.absolute, e.delta_u, mbgen::tol::kWorkEnergy * e.absolute);
  EXPECT_EQ(e.lq_cost, mbgen::chinup::plan(b).cost());
  EXPECT_NEAR(r.trajectory.q(350, 4), 100 * kDeg, mbgen::tol::kBoundary);  // t = 0.7 s is sample 350
}

TEST(ChinupCli, BadInputIsRejectedAndNothingWritten) {
  const fs::path dir = mbgen::test::scratch("chinup_cli_bad");
  const std::string out = (dir / "out").string();
  struct Case {
    std::string args, message;
  } cases[] = {{"--final elbw=10", "--final 'elbw=10'"},
               {"--final elbow=abc", "'abc' is not a finite number"},
               {"--final elbow=nan", "not a finite number"},
               {"--sweep 0.5:2.5", "FROM:TO:STEP"},
               {"--sweep 2:1:0.1", "FROM <= TO"},
               {"--t2 -1", "--t2"},
               {"--t2 nan", "--t2: 'nan' must be a finite time after t1"},
               {"--t2 inf", "--t2: 'inf' must be a finite time after t1"},
               {"--final elbow=inf", "--final elbow: 'inf' is not a finite number"},
               {"--sweep 0.5:nan:0.1", "--sweep TO: 'nan' is not a finite number"},
               {"--subject Z", "Z"},
               {"--samples 1", "--samples"}};
  for (const Case& c : cases) {
    const auto r = mbgen::test::run_mbgen(dir, "chinup --out '" + out + "' " + c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args << " wrote output";
  }
}

TEST(ChinupCli, WritesTheStudyFiles) {
  const fs::path dir = mbgen::test::scratch("chinup_cli_good");
  const fs::path out = dir / "out";
  const auto r = mbgen::test::run_mbgen(dir, "chinup --samples 100 --sweep 1:2:0.5 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"chinup_C.csv", "chinup_summary.csv", "chinup_sweep.csv"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(r.out.find("elbow"), std::string::npos);
  EXPECT_NE(r.out.find("E_pos"), std::string::npos);
  const std::string header = mbgen::test::slurp(out / "chinup_C.csv").substr(0, 2000);
  for (const char* col : {"t,", "q_hand", "qd_elbow", "qdd_shoulder", "tau_bar_z", "power_elbow"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
}

}  // namespace

namespace {
namespace chinup_files {

namespace fs = std::filesystem;

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> w;
  std::istringstream in(line);
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

// the first stdout line whose words start with `first`
std::vector<std::string> header_line(const std::string& out, const std::string& first, const std::string& second) {
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> w = words(line);
    if (w.size() >= 2 && w[0] == first && w[1] == second) return w;
  }
  return {};
}

std::vector<std::string> csv_header(const fs::path& csv) {
  const std::string text = mbgen::test::slurp(csv);
  std::vector<std::string> cols;
  std::istringstream in(text.substr(0, text.find('\n')));
  for (std::string c; std::getline(in, c, ',');) cols.push_back(c);
  return cols;
}

// `name` in `text` as a whole identifier (not part of "hands" or "hip_left")
bool names(const std::string& text, const std::string& name) {
  const auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
    const bool before = at == 0 || !ident(text[at - 1]);
    const bool after = at + name.size() == text.size() || !ident(text[at + name.size()]);
    if (before && after) return true;
  }
  return false;
}

// the joint names of the per-joint table: the rows between its two header lines and the blank line
std::vector<std::string> table_joints(const std::string& out) {
  std::istringstream in(out);
  std::vector<std::string> joints;
  bool inside = false;
  int skip = 0;
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> w = words(line);
    if (!inside && w.size() >= 1 && w[0] == "joint") {
      inside = true;
      skip = 1;  // the units line
      continue;
    }
    if (!inside) continue;
    if (skip-- > 0) continue;
    if (w.empty()) break;
    joints.push_back(w[0]);
  }
  return joints;
}

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

}  // namespace chinup_files

// A run owns the study's files in --out: a second run (other subject, no
// sweep) leaves none of the first run's behind, and no file it does not own.
TEST(ChinupCli, OneRunPerOutputFolder) {
  namespace fs = std::filesystem;
  const fs::path dir = mbgen::test::scratch("chinup_cli_one_run");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  for (const char* mine : {"chinup_notes.csv", "notes.txt", "chinup_A_extra.png"}) std::ofstream(out / mine) << "mine\n";
  auto r = mbgen::test::run_mbgen(dir, "chinup --subject A --samples 50 --sweep 1:2:0.5 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"chinup_A.csv", "chinup_A_moments.png", "chinup_sweep.csv", "chinup_sweep.png", "chinup_files.txt"})
    ASSERT_TRUE(fs::exists(out / f)) << f;

  r = mbgen::test::run_mbgen(dir, "chinup --subject C --samples 50 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "chinup_C.csv"));
  for (const char* stale : {"chinup_A.csv", "chinup_A_joints.csv", "chinup_A_moments.png", "chinup_A_moments.gp",
                            "chinup_A_stick.dat", "chinup_sweep.csv", "chinup_sweep.png", "chinup_sweep.gp"})
    EXPECT_FALSE(fs::exists(out / stale)) << stale << " of the first run is still there";
  for (const char* mine : {"chinup_notes.csv", "notes.txt", "chinup_A_extra.png"})
    EXPECT_TRUE(fs::exists(out / mine)) << mine << " is not the study's and must stay";

  // every other file in the folder is listed in chinup_files.txt, and every listed one exists
  const std::string list = mbgen::test::slurp(out / "chinup_files.txt");
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string n = e.path().filename().string();
    if (n == "chinup_notes.csv" || n == "notes.txt" || n == "chinup_A_extra.png") continue;
    EXPECT_NE(list.find(n + "\n"), std::string::npos) << n << " is not in chinup_files.txt";
  }
  std::istringstream in(list);
  for (std::string n; std::getline(in, n);) EXPECT_TRUE(fs::exists(out / n)) << n;
}

// The stdout tables name their columns as the CSVs do.
TEST(ChinupCli, TableColumnsAreTheCsvColumns) {
  namespace fs = std::filesystem;
  using namespace chinup_files;
  const fs::path dir = mbgen::test::scratch("chinup_cli_columns");
  const fs::path out = dir / "out";
  const auto r = mbgen::test::run_mbgen(dir, "chinup --samples 50 --sweep 1:2:0.5 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;

  const std::vector<std::string> joints_header = header_line(r.out, "joint", "peak_tau");
  ASSERT_FALSE(joints_header.empty()) << r.out;
  EXPECT_EQ(joints_header, csv_header(out / "chinup_C_joints.csv"));
  const mbgen::CsvTable joints = mbgen::CsvTable::read(out / "chinup_C_joints.csv");
  EXPECT_EQ(table_joints(r.out), joints.text("joint"));
  EXPECT_EQ(table_joints(r.out).size(), 14u);

  const std::vector<std::string> summary = csv_header(out / "chinup_summary.csv");
  const std::vector<std::string> energies = header_line(r.out, "duration", "E_abs");
  ASSERT_FALSE(energies.empty()) << r.out;
  for (const std::string& c : energies) EXPECT_NE(std::find(summary.begin(), summary.end(), c), summary.end()) << c;

  const std::vector<std::string> sweep = csv_header(out / "chinup_sweep.csv");
  const std::vector<std::string> sweep_table = header_line(r.out, "duration", "E_abs_A");
  ASSERT_FALSE(sweep_table.empty()) << r.out;
  for (const std::string& c : sweep_table) EXPECT_NE(std::find(sweep.begin(), sweep.end(), c), sweep.end()) << c;

  // the definitions are in the output and in --help
  const auto help = mbgen::test::run_mbgen(dir, "chinup --help");
  for (const char* q : {"P_i", "E_abs", "E_pos", "delta_U", "rad2/s3", "same for every subject"}) {
    EXPECT_NE(r.out.find(q), std::string::npos) << q;
    EXPECT_NE(help.out.find(q), std::string::npos) << q << "\n" << help.out;
  }
}

// Fig. 3c and 3d name every joint of the stdout table.
TEST(ChinupCli, MomentAndPowerPlotsNameEveryJointOfTheTable) {
  namespace fs = std::filesystem;
  using namespace chinup_files;
  const fs::path dir = mbgen::test::scratch("chinup_cli_plot_joints");
  const fs::path out = dir / "out";
  const auto r = mbgen::test::run_mbgen(dir, "chinup --samples 50 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> joints = table_joints(r.out);
  ASSERT_EQ(joints.size(), 14u) << r.out;
  for (const char* gp : {"chinup_C_moments.gp", "chinup_C_powers.gp"}) {
    const std::string script = mbgen::test::slurp(out / gp);
    ASSERT_FALSE(script.empty()) << gp;
    for (const std::string& j : joints) EXPECT_TRUE(names(script, j)) << j << " is not in " << gp;
  }
}

// The .gp files name their data and picture relative to their own folder:
// gnuplot started elsewhere, with a relative or an absolute script path,
// writes the PNG beside the script.
TEST(ChinupCli, PlotScriptsRunFromAnotherFolder) {
  namespace fs = std::filesystem;
  using namespace chinup_files;
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not on PATH: the scripts cannot be run";
  const fs::path dir = mbgen::test::scratch("chinup_cli_gp_elsewhere");
  const fs::path out = dir / "out", elsewhere = dir / "elsewhere";
  fs::create_directories(elsewhere);
  const auto r = mbgen::test::run_mbgen(dir, "chinup --samples 50 --sweep 1:2:0.5 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<fs::path> scripts;
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().extension() == ".gp") scripts.push_back(e.path());
  ASSERT_EQ(scripts.size(), 6u);
  for (const fs::path& gp : scripts) {
    fs::path png = gp;
    png.replace_extension(".png");
    EXPECT_EQ(mbgen::test::slurp(gp).find(out.string()), std::string::npos) << gp << " holds an absolute path";
    for (const std::string& how : {"../out/" + gp.filename().string(), gp.string()}) {
      fs::remove(png);
      const std::string cmd = "cd '" + elsewhere.string() + "' && gnuplot '" + how + "' >/dev/null 2>&1";
      EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
      EXPECT_GT(fs::exists(png) ? fs::file_size(png) : 0u, 0u) << how;
    }
  }
  EXPECT_TRUE(fs::is_empty(elsewhere)) << "gnuplot wrote into its working folder";
}

}  // namespace
