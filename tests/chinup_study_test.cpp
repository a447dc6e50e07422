// The chin-up study: boundary conditions from the model file, the planned
// motion meets them, the joint forces obey the work-energy theorem and agree
// with the independent numeric Newton-Euler, and the CLI rejects bad input
// without writing anything.
#include "chinup_study.hpp"
#include "cli_runner.hpp"
#include "model_io.hpp"
#include "tolerances.hpp"

#include <mbgen/rnea.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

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
  const mbgen::chinup::Boundary b = mbgen::chinup::read_boundary(kModel, m);
  EXPECT_EQ(b.t1, 0.0);
  EXPECT_EQ(b.t2, 2.0);
  EXPECT_TRUE(b.q1.isZero() && b.qd1.isZero() && b.qd2.isZero());
  // hand 60, elbow 170, neck 155, shoulder 155, hips 20, ankles 60 (deg), the rest 0
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(14);
  expected << 0, 0, 60, 0, 170, 155, 155, 0, 20, 0, 60, 20, 0, 60;
  EXPECT_LT((b.q2 - expected * kDeg).norm(), 1e-15);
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
