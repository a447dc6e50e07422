// Mimic joints in the numeric runtime and the CLI verbs that use it (simulate,
// kinematics): the full tree keeps every joint a coordinate, each mimic held to its joint
// by a coupling row (mimic_coupling_rows). Checked against the generated reduced system:
// the constrained accelerations on the independent coordinates are its forward dynamics,
// and the kinematics along a motion of the independent coordinates are its kinematics.
#include "mimic_chain.hpp"
#include "mimic_hand.hpp"

#include "cli_runner.hpp"
#include "csv.hpp"
#include "mimic.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "tolerances.hpp"

#include <mbgen/simulate.hpp>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;
using Eigen::VectorXd;
using mbgen::test::kTestModelsDir;
using mbgen::test::run_mbgen;
using mbgen::test::scratch;

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

VectorXd random_vector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

// the full coordinates of a reduced state (positions with the offsets, rates without)
VectorXd full(const mbgen::MimicReduction& r, const VectorXd& reduced, bool positions) {
  VectorXd x = VectorXd::Zero(r.full_dof());
  for (int i = 0; i < r.dof(); ++i) x[r.independent[static_cast<std::size_t>(i)]] = reduced[i];
  mbgen::follow_mimics(r, x, positions);
  return x;
}

// tau on the independent coordinates, none on the mimics: the reduced system's A^T tau_full is tau
template <class Header>
void expect_reduced_forward_dynamics(const std::string& file) {
  const mbgen::Model model = mbgen::load_model((kTestModelsDir / file).string());
  const mbgen::MimicReduction r = mbgen::mimic_reduction(model);
  ASSERT_EQ(r.dof(), Header::kDof);
  const std::vector<std::string> names = model.coordinate_names();
  for (int i = 0; i < r.dof(); ++i)
    ASSERT_EQ(names[static_cast<std::size_t>(r.independent[static_cast<std::size_t>(i)])],
              Header::kJointNames[static_cast<std::size_t>(i)]);
  mbgen::ConstraintSet set;
  set.rows = mbgen::mimic_coupling_rows(model);
  ASSERT_EQ(set.size(), static_cast<int>(model.mimics.size()));
  std::mt19937 rng(17);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q = random_vector(rng, r.dof(), 1.0), qd = random_vector(rng, r.dof(), 2.0);
    const VectorXd tau = random_vector(rng, r.dof(), 3.0);
    mbgen::SimulationOptions options;
    VectorXd applied = VectorXd::Zero(r.full_dof());
    for (int i = 0; i < r.dof(); ++i) applied[r.independent[static_cast<std::size_t>(i)]] = tau[i];
    options.torque = [applied](double) { return applied; };
    const mbgen::ConstrainedDynamics dynamics(model, set, options);
    const mbgen::ConstrainedSolution s = dynamics.accelerations(full(r, q, true), full(r, qd, false), 0.0);
    ASSERT_TRUE(s.ok()) << s.message;
    const VectorXd expected = Header::forward_dynamics(q, qd, tau);
    for (int i = 0; i < r.dof(); ++i)
      EXPECT_NEAR(s.qdd[r.independent[static_cast<std::size_t>(i)]], expected[i],
                  mbgen::tol::kForwardDynamics * (1.0 + expected.norm()))
          << file << " coordinate " << i;
    // and every mimic's acceleration follows its joint's
    const VectorXd full_qdd = full(r, expected, false);
    EXPECT_LE((s.qdd - full_qdd).lpNorm<Eigen::Infinity>(), mbgen::tol::kForwardDynamics * (1.0 + expected.norm())) << file;
  }
}

struct MimicChain {
  static constexpr int kDof = mbgen::models::mimic_chain::kDof;
  static constexpr auto kJointNames = mbgen::models::mimic_chain::kJointNames;
  static VectorXd forward_dynamics(const VectorXd& q, const VectorXd& qd, const VectorXd& tau) {
    return mbgen::models::mimic_chain::forward_dynamics(q, qd, tau);
  }
};

struct MimicHand {
  static constexpr int kDof = mbgen::models::mimic_hand::kDof;
  static constexpr auto kJointNames = mbgen::models::mimic_hand::kJointNames;
  static VectorXd forward_dynamics(const VectorXd& q, const VectorXd& qd, const VectorXd& tau) {
    return mbgen::models::mimic_hand::forward_dynamics(q, qd, tau);
  }
};

TEST(MimicRuntime, CouplingRowsGiveTheReducedForwardDynamics) {
  expect_reduced_forward_dynamics<MimicChain>("mimic_chain.urdf");
  expect_reduced_forward_dynamics<MimicHand>("mimic_hand.urdf");
}

const std::string kChain = (kTestModelsDir / "mimic_chain.urdf").string();

TEST(MimicSimulateCli, MimicsStayOnTheirJoints) {
  const fs::path dir = scratch("mimic_simulate_cli");
  const auto r = run_mbgen(dir, "simulate '" + kChain + "' --t 0.3 --dt 0.05 --q0 a=0.4 --qd0 a=1.5 --qd0 d=-1 --out '" +
                                    (dir / "out").string() + "'",
                           "PATH=/nonexistent");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("4 coordinates, 2 constraint rows (2 of them the couplings of mimic joints)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("initial state correction 0.000e+00"), std::string::npos) << r.out;  // set from a's
  const mbgen::CsvTable csv = mbgen::CsvTable::read(dir / "out" / "simulation.csv");
  ASSERT_EQ(csv.rows(), 7u);
  const std::vector<double> a = csv.numbers("q_a"), b = csv.numbers("q_b"), c = csv.numbers("q_c");
  const std::vector<double> ad = csv.numbers("qd_a"), cd = csv.numbers("qd_c");
  for (std::size_t s = 0; s < a.size(); ++s) {
    EXPECT_NEAR(b[s], 2.0 * a[s] + 0.1, mbgen::tol::kConstraintResidual) << s;
    EXPECT_NEAR(c[s], -a[s] + 0.03, mbgen::tol::kConstraintResidual) << s;
    EXPECT_NEAR(cd[s], -ad[s], mbgen::tol::kConstraintResidual) << s;
  }
  EXPECT_NE(a.back(), a.front());  // it moved
  EXPECT_TRUE(csv.has_column("lambda_b.mimic") && csv.has_column("lambda_c.mimic"));
}

TEST(MimicSimulateCli, AStateGivenForAMimicIsAnError) {
  const fs::path dir = scratch("mimic_simulate_cli_bad");
  const auto r = run_mbgen(dir, "simulate '" + kChain + "' --t 0.1 --q0 c=0.2 --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--q0 'c=0.2': 'c' is a mimic joint: its state follows 'a' (-1 * q + 0.03)"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(MimicKinematicsCli, MimicsFollowTheMotion) {
  namespace m = mbgen::models::mimic_chain;
  const fs::path dir = scratch("mimic_kinematics_cli");
  write(dir / "motion.csv", "t,q_a,q_d,qd_a,qd_d,qdd_a,qdd_d\n0,0.4,-0.3,1.5,-1,2,0.5\n");
  const auto r = run_mbgen(dir, "kinematics '" + kChain + "' --motion '" + (dir / "motion.csv").string() + "' --out '" +
                                    (dir / "out").string() + "'",
                           "PATH=/nonexistent");
  ASSERT_EQ(r.code, 0) << r.err;
  const mbgen::CsvTable table = mbgen::CsvTable::read(dir / "out" / "kinematics.csv");
  const Eigen::Vector2d q(0.4, -0.3), qd(1.5, -1), qdd(2, 0.5);
  const auto x = m::com_positions(q), w = m::angular_velocities(q, qd), a = m::com_accelerations(q, qd, qdd);
  for (int body = 1; body < m::kBodies; ++body) {
    const std::string name = m::kBodyNames[static_cast<std::size_t>(body)];
    const auto k = static_cast<std::size_t>(body);
    for (int i = 0; i < 3; ++i) {
      const std::string axis(1, "xyz"[i]);
      EXPECT_NEAR(table.numbers(name + "_" + axis)[0], x[k][i], mbgen::tol::kRoundoff) << name << axis;
      EXPECT_NEAR(table.numbers(name + "_w" + axis)[0], w[k][i], mbgen::tol::kRoundoff) << name << axis;
      EXPECT_NEAR(table.numbers(name + "_a" + axis)[0], a[k][i], 10 * mbgen::tol::kRoundoff) << name << axis;
    }
  }
  // a column for a mimic joint is an error, not a second source of its motion
  write(dir / "bad.csv", "t,q_a,q_b,q_d,qd_a,qd_d,qdd_a,qdd_d\n0,0.4,0.9,-0.3,1.5,-1,2,0.5\n");
  const auto bad = run_mbgen(dir, "kinematics '" + kChain + "' --motion '" + (dir / "bad.csv").string() + "' --out '" +
                                      (dir / "bad_out").string() + "'");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("bad.csv:1: column 'q_b': 'b' is a mimic joint, its motion follows 'a' (2 * q + 0.1)"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(dir / "bad_out"));
}

}  // namespace
