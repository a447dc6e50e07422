// Mimic joints (URDF <mimic>): the generated functions are those of the reduced system.
// Each model is checked against the same file without its <mimic> elements (the full
// model), projected with the mimic Jacobian written out here from the files' numbers:
// q_full = A q + b, qd_full = A qd, qdd_full = A qdd, and M_r = A^T M A, V_r = A^T V,
// tau_r = A^T tau, J_r = J A, d tau_r / d q = A^T (d tau / d q_full) A, Y_r = A^T Y.
// The forward dynamics are solved against the projected full system, and the
// derivatives also against central differences of the reduced functions.
#include "mimic_chain.hpp"
#include "mimic_chain24.hpp"
#include "mimic_chain24_full.hpp"
#include "mimic_chain_full.hpp"
#include "mimic_hand.hpp"
#include "mimic_hand_constrained.hpp"
#include "mimic_hand_full.hpp"
#include "mimic_hand_full_constrained.hpp"
#include "mimic_hand_loop.hpp"
#include "mimic_hand_sym.hpp"
#include "mimic_hand_tree.hpp"
#include "mimic_hand_tree_sym.hpp"
#include "tree7.hpp"
#include "tree7_mimic_loop.hpp"

#include "cli_runner.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "tolerances.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {

namespace tol = mbgen::tol;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using mbgen::test::kTestModelsDir;

// entry-wise error relative to the reference's largest entry (at least 1)
double relative(const MatrixXd& a, const MatrixXd& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  if (a.rows() != b.rows() || a.cols() != b.cols()) return 1.0;
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

// the largest error seen per quantity, printed at the end of each test
class Errors {
 public:
  void check(const std::string& what, const MatrixXd& got, const MatrixXd& want, double tolerance) {
    const double e = relative(got, want);
    EXPECT_LT(e, tolerance) << what << "\ngot\n" << got << "\nwant\n" << want;
    double& worst = worst_[what];
    worst = std::max(worst, e);
  }
  ~Errors() {
    for (const auto& [what, e] : worst_) std::printf("  max relative error %-28s %.2e\n", what.c_str(), e);
  }

 private:
  std::map<std::string, double> worst_;
};

// Every emitted function of a model, as a static member of one struct (so that one
// check serves every model); FWD forwards a call, with the header's own parameters
// last for a symbolic one.
#define MBGEN_MIMIC_FUNCTIONS(ns, FWD)                                                     \
  struct ns##_functions {                                                                 \
    static constexpr int kDof = mbgen::models::ns::kDof;                                  \
    static constexpr int kBodies = mbgen::models::ns::kBodies;                            \
    FWD(ns, mass_matrix) FWD(ns, coriolis) FWD(ns, gravity) FWD(ns, inverse_dynamics)     \
    FWD(ns, bias) FWD(ns, forward_dynamics) FWD(ns, kane_a) FWD(ns, kane_b)               \
    FWD(ns, kane_c) FWD(ns, kane_f) FWD(ns, body_poses) FWD(ns, com_positions)            \
    FWD(ns, angular_velocities) FWD(ns, com_velocities) FWD(ns, angular_accelerations)    \
    FWD(ns, com_accelerations) FWD(ns, com_jacobians) FWD(ns, angular_jacobians)          \
    FWD(ns, inverse_dynamics_directional) FWD(ns, inverse_dynamics_from_parameters)       \
    FWD(ns, inverse_dynamics_derivatives) FWD(ns, forward_dynamics_derivatives)           \
    FWD(ns, regressor) FWD(ns, inertial_parameters)                                       \
  };
#define MBGEN_FORWARD(ns, f)                                 \
  template <class... Args>                                   \
  static auto f(const Args&... args) {                       \
    return mbgen::models::ns::f(args...);                    \
  }
#define MBGEN_FORWARD_WITH_PARAMETERS(ns, f)                                      \
  template <class... Args>                                                        \
  static auto f(const Args&... args) {                                            \
    return mbgen::models::ns::f(args..., mbgen::models::ns::default_parameters()); \
  }
MBGEN_MIMIC_FUNCTIONS(mimic_chain, MBGEN_FORWARD)
MBGEN_MIMIC_FUNCTIONS(mimic_chain_full, MBGEN_FORWARD)
MBGEN_MIMIC_FUNCTIONS(mimic_hand, MBGEN_FORWARD)
MBGEN_MIMIC_FUNCTIONS(mimic_hand_full, MBGEN_FORWARD)
MBGEN_MIMIC_FUNCTIONS(mimic_hand_sym, MBGEN_FORWARD_WITH_PARAMETERS)
MBGEN_MIMIC_FUNCTIONS(mimic_hand_loop, MBGEN_FORWARD)
MBGEN_MIMIC_FUNCTIONS(mimic_hand_tree, MBGEN_FORWARD)
MBGEN_MIMIC_FUNCTIONS(mimic_hand_tree_sym, MBGEN_FORWARD_WITH_PARAMETERS)
MBGEN_MIMIC_FUNCTIONS(tree7, MBGEN_FORWARD)
MBGEN_MIMIC_FUNCTIONS(tree7_mimic_loop, MBGEN_FORWARD)
MBGEN_MIMIC_FUNCTIONS(mimic_chain24, MBGEN_FORWARD)
MBGEN_MIMIC_FUNCTIONS(mimic_chain24_full, MBGEN_FORWARD)
#undef MBGEN_FORWARD_WITH_PARAMETERS
#undef MBGEN_FORWARD
#undef MBGEN_MIMIC_FUNCTIONS

// q_full = A q + b
struct MimicMap {
  MatrixXd a;
  VectorXd b;
};

// mimic_chain.urdf: coordinates a, d of the joints a, b, c, d;
// b = 2 a + 0.1 and c = -0.5 b + 0.08 = -a + (-0.5 * 0.1 + 0.08)
MimicMap chain_map() {
  MimicMap m{MatrixXd::Zero(4, 2), VectorXd::Zero(4)};
  m.a(0, 0) = 1.0;
  m.a(1, 0) = 2.0;
  m.b(1) = 0.1;
  m.a(2, 0) = -0.5 * 2.0;
  m.b(2) = -0.5 * 0.1 + 0.08;
  m.a(3, 1) = 1.0;
  return m;
}

// mimic_hand.urdf: coordinates shoulder, wrist, finger_l of the joints shoulder, wrist,
// finger_l, finger_r, thumb; finger_r = finger_l, thumb = 3 finger_l - 0.2
MimicMap hand_map() {
  MimicMap m{MatrixXd::Zero(5, 3), VectorXd::Zero(5)};
  m.a(0, 0) = 1.0;
  m.a(1, 1) = 1.0;
  m.a(2, 2) = 1.0;
  m.a(3, 2) = 1.0;
  m.a(4, 2) = 3.0;
  m.b(4) = -0.2;
  return m;
}

// mimic_chain24.urdf: coordinates j1 .. j22 (but j5) and finger_l of the joints j1 .. j22,
// finger_l, finger_r; j5 = -j4 + 0.3, finger_r = finger_l
MimicMap chain24_map() {
  MimicMap m{MatrixXd::Zero(24, 22), VectorXd::Zero(24)};
  for (int k = 0; k < 4; ++k) m.a(k, k) = 1.0;
  m.a(4, 3) = -1.0;
  m.b(4) = 0.3;
  for (int k = 5; k < 23; ++k) m.a(k, k - 1) = 1.0;  // j6 .. j22, finger_l
  m.a(23, 21) = 1.0;
  return m;
}

// random_tree7_mimic.urdf: random_tree7.urdf with joint_6 (prismatic) = -0.395 joint_5 + 0.05
// and joint_3 = 0.586 joint_2 + 0.05; coordinates joint_9, joint_4, joint_5, joint_2, joint_8 of
// the joints joint_9, joint_6, joint_4, joint_5, joint_2, joint_3, joint_8 (tree7's order)
MimicMap tree7_map() {
  MimicMap m{MatrixXd::Zero(7, 5), VectorXd::Zero(7)};
  m.a(0, 0) = 1.0;
  m.a(1, 2) = -0.395;
  m.b(1) = 0.05;
  m.a(2, 1) = 1.0;
  m.a(3, 2) = 1.0;
  m.a(4, 3) = 1.0;
  m.a(5, 3) = 0.586;
  m.b(5) = 0.05;
  m.a(6, 4) = 1.0;
  return m;
}

VectorXd random_vector(std::mt19937& rng, int n, double range) {
  std::uniform_real_distribution<double> u(-range, range);
  VectorXd v(n);
  for (int k = 0; k < n; ++k) v[k] = u(rng);
  return v;
}

// central difference of f (a vector function of one vector) along every coordinate of x
template <class F>
MatrixXd central_difference(const F& f, const VectorXd& x) {
  const double h = tol::kFdStep;
  const VectorXd f0 = f(x);
  MatrixXd d(f0.size(), x.size());
  for (int j = 0; j < x.size(); ++j) {
    VectorXd up = x, down = x;
    up[j] += h;
    down[j] -= h;
    d.col(j) = (f(up) - f(down)) / (2.0 * h);
  }
  return d;
}

// M, V, G, tau, forward dynamics and the derivatives of both; with `all`, also Kane's
// matrices, the kinematics and the regressor
template <class R, class F>
void check_reduced_system(const MimicMap& map, unsigned seed, bool all = true) {
  static_assert(R::kBodies == F::kBodies, "the two files have the same links");
  const MatrixXd& a = map.a;
  const MatrixXd at = a.transpose();
  ASSERT_EQ(a.rows(), F::kDof);
  ASSERT_EQ(a.cols(), R::kDof);
  Errors errors;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 10; ++trial) {
    const VectorXd q = random_vector(rng, R::kDof, 1.5), qd = random_vector(rng, R::kDof, 1.0),
                   qdd = random_vector(rng, R::kDof, 1.0), tau = random_vector(rng, R::kDof, 2.0),
                   dq = random_vector(rng, R::kDof, 1.0), dqd = random_vector(rng, R::kDof, 1.0);
    const VectorXd qf = a * q + map.b, qdf = a * qd, qddf = a * qdd;

    // dynamics
    const MatrixXd m = at * MatrixXd(F::mass_matrix(qf)) * a;
    errors.check("mass_matrix", R::mass_matrix(q), m, tol::kExact);
    errors.check("coriolis", R::coriolis(q, qd), at * VectorXd(F::coriolis(qf, qdf)), tol::kExact);
    errors.check("gravity", R::gravity(q), at * VectorXd(F::gravity(qf)), tol::kExact);
    errors.check("bias", R::bias(q, qd), at * VectorXd(F::bias(qf, qdf)), tol::kExact);
    errors.check("inverse_dynamics", R::inverse_dynamics(q, qd, qdd),
                 at * VectorXd(F::inverse_dynamics(qf, qdf, qddf)), tol::kExact);
    // forward dynamics: the projected full system M_r qdd = tau - A^T (V + G), solved here
    const VectorXd h = at * VectorXd(F::bias(qf, qdf));
    const VectorXd fd = m.ldlt().solve(tau - h);
    errors.check("forward_dynamics", R::forward_dynamics(q, qd, tau), fd, tol::kForwardDynamics);
    // the derivatives of the inverse dynamics: projected, and central differences
    const auto idd = R::inverse_dynamics_derivatives(q, qd, qdd);
    const auto idd_f = F::inverse_dynamics_derivatives(qf, qdf, qddf);
    errors.check("dtau_dq", idd.dtau_dq, at * MatrixXd(idd_f.dtau_dq) * a, tol::kExact);
    errors.check("dtau_dqd", idd.dtau_dqd, at * MatrixXd(idd_f.dtau_dqd) * a, tol::kExact);
    const auto id_of_q = [&](const VectorXd& y) { return VectorXd(R::inverse_dynamics(y, qd, qdd)); };
    const auto id_of_qd = [&](const VectorXd& y) { return VectorXd(R::inverse_dynamics(q, y, qdd)); };
    errors.check("dtau_dq (differences)", idd.dtau_dq, central_difference(id_of_q, q), tol::kFirstDerivativeFd);
    errors.check("dtau_dqd (differences)", idd.dtau_dqd, central_difference(id_of_qd, qd), tol::kFirstDerivativeFd);
    // the forward dynamics' derivatives: -M_r^-1 (A^T d tau / d x A) at qdd = FD, M_r^-1
    const auto fdd = R::forward_dynamics_derivatives(q, qd, tau);
    const auto idd_fd = F::inverse_dynamics_derivatives(qf, qdf, VectorXd(a * fd));
    const MatrixXd m_inv = m.inverse();
    errors.check("fdd.qdd", fdd.qdd, fd, tol::kForwardDynamics);
    errors.check("dqdd_dtau", fdd.dqdd_dtau, m_inv, tol::kForwardDynamics);
    errors.check("dqdd_dq", fdd.dqdd_dq, -m_inv * at * MatrixXd(idd_fd.dtau_dq) * a, tol::kForwardDynamics);
    errors.check("dqdd_dqd", fdd.dqdd_dqd, -m_inv * at * MatrixXd(idd_fd.dtau_dqd) * a, tol::kForwardDynamics);
    const auto fd_of_q = [&](const VectorXd& y) { return VectorXd(R::forward_dynamics(y, qd, tau)); };
    errors.check("dqdd_dq (differences)", fdd.dqdd_dq, central_difference(fd_of_q, q), tol::kFirstDerivativeFd);
    if (!all) continue;

    // Kane's matrices
    errors.check("kane_a", R::kane_a(q), at * MatrixXd(F::kane_a(qf)) * a, tol::kExact);
    errors.check("kane_b", R::kane_b(q, qd), at * MatrixXd(F::kane_b(qf, qdf)) * a, tol::kExact);
    errors.check("kane_c", R::kane_c(q, qd), at * MatrixXd(F::kane_c(qf, qdf)) * a, tol::kExact);
    errors.check("kane_f", R::kane_f(q), at * VectorXd(F::kane_f(qf)), tol::kExact);

    // kinematics: the same bodies at the full state; Jacobians J A
    // (one declaration each: the reduced and full results are of different types)
    const auto poses = R::body_poses(q);
    const auto poses_f = F::body_poses(qf);
    const auto x = R::com_positions(q);
    const auto x_f = F::com_positions(qf);
    const auto w = R::angular_velocities(q, qd);
    const auto w_f = F::angular_velocities(qf, qdf);
    const auto v = R::com_velocities(q, qd);
    const auto v_f = F::com_velocities(qf, qdf);
    const auto al = R::angular_accelerations(q, qd, qdd);
    const auto al_f = F::angular_accelerations(qf, qdf, qddf);
    const auto ac = R::com_accelerations(q, qd, qdd);
    const auto ac_f = F::com_accelerations(qf, qdf, qddf);
    const auto j = R::com_jacobians(q);
    const auto j_f = F::com_jacobians(qf);
    const auto jw = R::angular_jacobians(q);
    const auto jw_f = F::angular_jacobians(qf);
    for (int b = 0; b < R::kBodies; ++b) {
      const auto ub = static_cast<std::size_t>(b);
      errors.check("body_poses", poses[ub], poses_f[ub], tol::kExact);
      errors.check("com_positions", x[ub], x_f[ub], tol::kExact);
      errors.check("angular_velocities", w[ub], w_f[ub], tol::kExact);
      errors.check("com_velocities", v[ub], v_f[ub], tol::kExact);
      errors.check("angular_accelerations", al[ub], al_f[ub], tol::kExact);
      errors.check("com_accelerations", ac[ub], ac_f[ub], tol::kExact);
      errors.check("com_jacobians", j[ub], MatrixXd(j_f[ub]) * a, tol::kExact);
      errors.check("angular_jacobians", jw[ub], MatrixXd(jw_f[ub]) * a, tol::kExact);
      errors.check("com_velocities = J qd", v[ub], MatrixXd(j[ub]) * qd, tol::kExact);
    }

    // the directional derivative
    errors.check("inverse_dynamics_directional", R::inverse_dynamics_directional(q, qd, qdd, dq, dqd),
                 at * VectorXd(F::inverse_dynamics_directional(qf, qdf, qddf, VectorXd(a * dq), VectorXd(a * dqd))),
                 tol::kExact);

    // regressor: A^T Y, the same parameters, Y pi = tau
    const MatrixXd y = R::regressor(q, qd, qdd);
    errors.check("regressor", y, at * MatrixXd(F::regressor(qf, qdf, qddf)), tol::kExact);
    const VectorXd pi = R::inertial_parameters();
    errors.check("inertial_parameters", pi, VectorXd(F::inertial_parameters()), tol::kExact);
    errors.check("regressor * pi", y * pi, R::inverse_dynamics(q, qd, qdd), tol::kExact);
    errors.check("inverse_dynamics_from_parameters", R::inverse_dynamics_from_parameters(q, qd, qdd, pi),
                 R::inverse_dynamics(q, qd, qdd), tol::kExact);
  }
}

TEST(MimicJoint, ChainOfMimicsIsTheProjectedFullChain) {
  check_reduced_system<mimic_chain_functions, mimic_chain_full_functions>(chain_map(), 11);
}

TEST(MimicJoint, CrossBranchMimicsAreTheProjectedFullHand) {
  check_reduced_system<mimic_hand_functions, mimic_hand_full_functions>(hand_map(), 12);
}

// with the parameters read at run time, and with the derivative functions as loops
// (the derivative recursion on the full tree, inverse_dynamics_from_parameters per parameter)
TEST(MimicJoint, SymbolicParametersGiveTheSameReducedSystem) {
  check_reduced_system<mimic_hand_sym_functions, mimic_hand_full_functions>(hand_map(), 13);
}

TEST(MimicJoint, DerivativesAsLoopsGiveTheSameReducedSystem) {
  check_reduced_system<mimic_hand_loop_functions, mimic_hand_full_functions>(hand_map(), 14);
}

// every function that has a loop form as loops over the full tree (every joint a coordinate),
// mapped at their boundary; the forward dynamics factor the reduced M from those loops
TEST(MimicJoint, TreeLoopsGiveTheSameReducedSystem) {
  check_reduced_system<mimic_hand_tree_functions, mimic_hand_full_functions>(hand_map(), 16);
}

TEST(MimicJoint, TreeLoopsWithSymbolicParametersGiveTheSameReducedSystem) {
  check_reduced_system<mimic_hand_tree_sym_functions, mimic_hand_full_functions>(hand_map(), 17);
}

// a random 3D tree (prismatic and revolute joints, branches, a prismatic mimic of a hinge) whose
// dynamics take the body frames turned to z axes, every loop form
TEST(MimicJoint, TreeLoopsOnARandomTreeGiveTheProjectedFullTree) {
  namespace r = mbgen::models::tree7_mimic_loop;
  namespace f = mbgen::models::tree7;
  const std::vector<std::string> full{"joint_9", "joint_6", "joint_4", "joint_5", "joint_2", "joint_3", "joint_8"};
  const std::vector<std::string> reduced{"joint_9", "joint_4", "joint_5", "joint_2", "joint_8"};
  ASSERT_EQ(std::vector<std::string>(f::kJointNames.begin(), f::kJointNames.end()), full);
  ASSERT_EQ(std::vector<std::string>(r::kJointNames.begin(), r::kJointNames.end()), reduced);
  check_reduced_system<tree7_mimic_loop_functions, tree7_functions>(tree7_map(), 18);
}

// and the header holds the loops of the full tree (kTreeDof exists only where a function uses them)
TEST(MimicJoint, TreeLoopsRunOnTheFullTree) {
  namespace tree = mbgen::models::mimic_hand_tree;
  static_assert(tree::kDof == 3 && tree::detail::kFullDof == 5 && tree::detail::kTreeDof == 5);
  EXPECT_EQ(tree::detail::kFullSource[4], 2);  // thumb = 3 finger_l - 0.2
  EXPECT_EQ(tree::detail::kFullMultiplier[4], 3.0);
}

// 22 coordinates: forward dynamics and its derivatives as loops over the dense factor
TEST(MimicJoint, LargeModelGivesTheReducedSystemAsLoops) {
  check_reduced_system<mimic_chain24_functions, mimic_chain24_full_functions>(chain24_map(), 15, false);
}

// constraint rows, some on the mimic joints: Phi(A q + b, t), B A, Bdot qd at qd_full = A qd
TEST(MimicJoint, ConstraintTermsAreTheFullModelsProjected) {
  namespace r = mbgen::models::mimic_hand_constrained;
  namespace f = mbgen::models::mimic_hand_full_constrained;
  static_assert(r::kConstraints == f::kConstraints && r::kDof == 3);
  const MimicMap map = hand_map();
  Errors errors;
  std::mt19937 rng(16);
  for (int trial = 0; trial < 10; ++trial) {
    const VectorXd q = random_vector(rng, r::kDof, 1.5), qd = random_vector(rng, r::kDof, 1.0);
    const double t = 0.3 * trial;
    const VectorXd qf = map.a * q + map.b, qdf = map.a * qd;
    errors.check("constraint_phi", r::constraint_phi(q, t), f::constraint_phi(qf, t), tol::kExact);
    errors.check("constraint_jacobian", r::constraint_jacobian(q), MatrixXd(f::constraint_jacobian(qf)) * map.a,
                 tol::kExact);
    errors.check("constraint_bias", r::constraint_bias(q, qd), f::constraint_bias(qf, qdf), tol::kExact);
    errors.check("constraint_phi_t", r::constraint_phi_t(t), f::constraint_phi_t(t), tol::kExact);
    errors.check("constraint_phi_tt", r::constraint_phi_tt(t), f::constraint_phi_tt(t), tol::kExact);
  }
}

TEST(MimicJoint, HeaderListsIndependentCoordinatesAndRelations) {
  namespace chain = mbgen::models::mimic_chain;
  namespace hand = mbgen::models::mimic_hand;
  static_assert(chain::kDof == 2 && mbgen::models::mimic_chain_full::kDof == 4);
  static_assert(hand::kDof == 3 && mbgen::models::mimic_hand_full::kDof == 5);
  EXPECT_EQ(std::string(chain::kJointNames[0]), "a");
  EXPECT_EQ(std::string(chain::kJointNames[1]), "d");
  EXPECT_EQ(std::string(hand::kJointNames[2]), "finger_l");
  ASSERT_EQ(chain::kMimicCount, 2);
  // c: the composed relation to q[0]
  EXPECT_EQ(std::string(chain::kMimics[1].name), "c");
  EXPECT_EQ(chain::kMimics[1].coordinate, 0);
  EXPECT_EQ(chain::kMimics[1].multiplier, -0.5 * 2.0);
  EXPECT_NEAR(chain::kMimics[1].offset, -0.5 * 0.1 + 0.08, tol::kDoubleRounding);
  ASSERT_EQ(hand::kMimicCount, 2);
  EXPECT_EQ(std::string(hand::kMimics[1].name), "thumb");
  EXPECT_EQ(hand::kMimics[1].coordinate, 2);
  EXPECT_EQ(hand::kMimics[1].multiplier, 3.0);
  EXPECT_EQ(hand::kMimics[1].offset, -0.2);
}

TEST(MimicJoint, ModelKeepsEveryJointAndTheRelations) {
  const mbgen::Model m = mbgen::load_model((kTestModelsDir / "mimic_chain.urdf").string());
  EXPECT_EQ(m.dof(), 4);  // the full set; generate reduces
  ASSERT_EQ(m.mimics.size(), 2u);
  EXPECT_EQ(m.joints[static_cast<std::size_t>(m.mimics[1].joint)].name, "c");
  EXPECT_EQ(m.joints[static_cast<std::size_t>(m.mimics[1].mimicked)].name, "b");
  EXPECT_EQ(m.mimics[1].multiplier, -0.5);
  EXPECT_EQ(m.mimics[1].offset, 0.08);
}

TEST(MimicJoint, ValidatePrintsTheRelations) {
  const auto dir = mbgen::test::scratch("mimic_validate");
  const auto r = mbgen::test::run_generator(dir, "validate '" + (kTestModelsDir / "mimic_chain.urdf").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("coordinates: 2 (and 2 mimic joints)\n  q[0] a\n  q[1] d\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  joint 'b' = 2 * 'a' + 0.1 (mimic): 2 * q[0] + 0.1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  joint 'c' = -0.5 * 'b' + 0.08 (mimic): -1 * q[0] + 0.03"), std::string::npos) << r.out;
}

TEST(MimicJoint, BadMimicsFailWithFileLineAndJointAndWriteNothing) {
  const struct {
    const char* file;
    const char* where;
  } cases[] = {{"mimic_cycle.urdf", "mimic_cycle.urdf:14: joint 'j2': a cycle of mimic joints"},
               {"mimic_unknown.urdf", "mimic_unknown.urdf:14: joint 'j2': <mimic joint=\"j9\">"},
               {"mimic_of_fixed.urdf", "mimic_of_fixed.urdf:17: joint 'j3': <mimic joint=\"j2\">: a fixed joint"}};
  for (const auto& c : cases) {
    const auto dir = mbgen::test::scratch("mimic_bad");
    const std::string path = (kTestModelsDir / "bad" / c.file).string();
    const auto r = mbgen::test::run_generator(dir, "generate '" + path + "' --out '" + (dir / "gen").string() + "'");
    EXPECT_GE(r.code, 1) << c.file;
    EXPECT_LE(r.code, 127) << c.file;
    EXPECT_NE(r.err.find(c.where), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "gen" / "mimic_cycle.hpp")) << c.file;
    EXPECT_TRUE(!std::filesystem::exists(dir / "gen") || std::filesystem::is_empty(dir / "gen")) << c.file;
  }
}

}  // namespace
