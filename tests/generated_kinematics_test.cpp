// The emitted kinematics functions of the shipped models, compiled: velocities
// and accelerations are central differences of the emitted poses, CoM
// positions and velocities along smooth motions; the Jacobians reproduce the
// velocities and, weighted by mass and gravity, the emitted gravity vector;
// the values equal the in-process derivation run through CompiledProgram.
#include "evaluator.hpp"
#include "kinematics.hpp"
#include "model_io.hpp"
#include "paths.hpp"
#include "test_state.hpp"
#include "tolerances.hpp"

#include <mbgen/jacobian.hpp>
#include <mbgen/parameters.hpp>

#include "arm2.hpp"
#include "arm3d.hpp"
#include "chinup14.hpp"
#include "chinup14_sym.hpp"
#include "leg3.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <functional>
#include <random>

namespace {

namespace fs = std::filesystem;
using mbgen::test::State;
using Eigen::Vector3d;

const fs::path& kModels = mbgen::test::kModelsDir;

// A generated model's kinematics at double, as callables (symbolic headers bind p).
template <int N, int B>
struct KinematicsFns {
  using Q = Eigen::Matrix<double, N, 1>;
  using Vecs = std::array<Vector3d, B>;
  using Jacs = std::array<Eigen::Matrix<double, 3, N>, B>;
  std::function<std::array<Eigen::Matrix4d, B>(const Q&)> poses;
  std::function<Vecs(const Q&)> com;
  std::function<Vecs(const Q&, const Q&)> omega, v;
  std::function<Vecs(const Q&, const Q&, const Q&)> alpha, a;
  std::function<Jacs(const Q&)> jcom, jw;
  std::function<Q(const Q&)> gravity;
};

// each as a generic lambda: a function template has no address without its arguments
#define MBGEN_KINEMATICS(ns)                                                                                  \
  KinematicsFns<ns::kDof, ns::kBodies> {                                                                      \
    [](const auto& q) { return ns::body_poses(q); },                                                          \
        [](const auto& q) { return ns::com_positions(q); },                                                   \
        [](const auto& q, const auto& qd) { return ns::angular_velocities(q, qd); },                          \
        [](const auto& q, const auto& qd) { return ns::com_velocities(q, qd); },                              \
        [](const auto& q, const auto& qd, const auto& qdd) { return ns::angular_accelerations(q, qd, qdd); }, \
        [](const auto& q, const auto& qd, const auto& qdd) { return ns::com_accelerations(q, qd, qdd); },     \
        [](const auto& q) { return ns::com_jacobians(q); },                                                   \
        [](const auto& q) { return ns::angular_jacobians(q); },                                               \
        [](const auto& q) { return ns::gravity(q); }                                                          \
  }

template <int N>
Eigen::Matrix<double, N, 1> vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(v.data());
}

// omega from R(t -+ h): [omega]x = dR/dt R^T
Vector3d omega_fd(const Eigen::Matrix4d& minus, const Eigen::Matrix4d& plus, const Eigen::Matrix4d& at, double h) {
  const Eigen::Matrix3d w = (plus - minus).topLeftCorner<3, 3>() / (2 * h) * at.topLeftCorner<3, 3>().transpose();
  return {w(2, 1), w(0, 2), w(1, 0)};
}

void expect_close(const Vector3d& got, const Vector3d& want, double tol, const std::string& what) {
  EXPECT_LT((got - want).norm(), tol * (1 + want.norm())) << what << ": " << got.transpose() << " vs " << want.transpose();
}

template <int N, int B>
void expect_consistent(const mbgen::Model& model, const KinematicsFns<N, B>& f, unsigned seed, int states) {
  ASSERT_EQ(model.dof(), N);
  ASSERT_EQ(static_cast<int>(model.bodies.size()), B);
  constexpr double h = mbgen::tol::kFiniteDiffStep, tol = mbgen::tol::kFirstDerivativeFd;
  const Vector3d g = model.gravity;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < states; ++trial) {
    const State s = mbgen::test::random_state(rng, N, 1.0);
    const State lo = mbgen::test::along_motion(s, -h), hi = mbgen::test::along_motion(s, h);
    const auto q = vec<N>(s.q), qd = vec<N>(s.qd), qdd = vec<N>(s.qdd);
    const auto ql = vec<N>(lo.q), qh = vec<N>(hi.q), qdl = vec<N>(lo.qd), qdh = vec<N>(hi.qd);
    const auto poses = f.poses(q), pl = f.poses(ql), ph = f.poses(qh);
    const auto x = f.com(q), xl = f.com(ql), xh = f.com(qh);
    const auto w = f.omega(q, qd), wl = f.omega(ql, qdl), wh = f.omega(qh, qdh);
    const auto v = f.v(q, qd), vl = f.v(ql, qdl), vh = f.v(qh, qdh);
    const auto alpha = f.alpha(q, qd, qdd), a = f.a(q, qd, qdd);
    const auto jcom = f.jcom(q), jw = f.jw(q);
    Eigen::Matrix<double, N, 1> weight = Eigen::Matrix<double, N, 1>::Zero();
    double scale = 1.0;
    for (std::size_t b = 0; b < static_cast<std::size_t>(B); ++b) {
      const std::string name = model.name + " " + model.bodies[b].name;
      // the CoM is the body's com point under its pose
      const Eigen::Matrix4d& pose = poses[b];
      const Vector3d com = pose.topLeftCorner<3, 3>() * model.bodies[b].com + pose.topRightCorner<3, 1>();
      expect_close(x[b], com, mbgen::tol::kSymbolicVsReference, name + " CoM from pose");
      expect_close(w[b], omega_fd(pl[b], ph[b], poses[b], h), tol, name + " omega vs dR/dt");
      expect_close(v[b], (xh[b] - xl[b]) / (2 * h), tol, name + " v vs dx/dt");
      expect_close(alpha[b], (wh[b] - wl[b]) / (2 * h), tol, name + " alpha vs domega/dt");
      expect_close(a[b], (vh[b] - vl[b]) / (2 * h), tol, name + " a vs dv/dt");
      expect_close(jcom[b] * qd, v[b], mbgen::tol::kSymbolicVsReference, name + " J qd");
      expect_close(jw[b] * qd, w[b], mbgen::tol::kSymbolicVsReference, name + " Jw qd");
      // a point off the CoM: the helper's Jacobian against the rate of the point
      const Vector3d p(0.1, -0.2, 0.05);
      const auto at = [&p](const Eigen::Matrix4d& t) -> Vector3d { return t.topLeftCorner<3, 3>() * p + t.topRightCorner<3, 1>(); };
      const Eigen::Matrix<double, 3, N> jp = mbgen::point_jacobian(poses, x, jcom, jw, static_cast<int>(b), p);
      expect_close(jp * qd, (at(ph[b]) - at(pl[b])) / (2 * h), tol, name + " point Jacobian");
      weight += model.bodies[b].mass * jcom[b].transpose() * g;
      scale += model.bodies[b].mass * g.norm();
    }
    // sum_k m_k J_k^T g = -dU/dq = -G(q)
    EXPECT_LT((weight + f.gravity(q)).norm(), mbgen::tol::kSymbolicVsReference * scale * N) << model.name;
  }
}

// The emitted values equal the in-process derivation (same model, numeric mode).
template <int N, int B>
void expect_matches_derivation(const mbgen::Model& model, const KinematicsFns<N, B>& f, unsigned seed) {
  const mbgen::SymModel sm(model, mbgen::ParamMode::kNumeric);
  mbgen::Program program;
  const mbgen::Kinematics kin = mbgen::derive_kinematics(sm, mbgen::joint_frames(sm, program), program,
                                                         mbgen::KinematicsOrder::kAcceleration);
  std::vector<GiNaC::ex> inputs, outputs;
  for (int i = 0; i < N; ++i) inputs.push_back(sm.q[static_cast<std::size_t>(i)]);
  for (int i = 0; i < N; ++i) inputs.push_back(sm.qd[static_cast<std::size_t>(i)]);
  for (int i = 0; i < N; ++i) inputs.push_back(sm.qdd[static_cast<std::size_t>(i)]);
  for (int b = 0; b < B; ++b)
    for (const mbgen::sym::Vec3* x : {&kin.pose[b].com, &kin.velocity[b].com, &kin.acceleration[b].angular, &kin.acceleration[b].com})
      outputs.insert(outputs.end(), x->begin(), x->end());
  mbgen::CompiledProgram compiled(program, inputs, outputs);
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    const State s = mbgen::test::random_state(rng, N, 2.0);
    std::vector<double> in = s.q;
    in.insert(in.end(), s.qd.begin(), s.qd.end());
    in.insert(in.end(), s.qdd.begin(), s.qdd.end());
    const std::vector<double> r = compiled.run(in);
    const auto q = vec<N>(s.q), qd = vec<N>(s.qd), qdd = vec<N>(s.qdd);
    const auto x = f.com(q), v = f.v(q, qd), alpha = f.alpha(q, qd, qdd), a = f.a(q, qd, qdd);
    for (std::size_t b = 0; b < static_cast<std::size_t>(B); ++b) {
      const std::size_t at = 12 * b;
      const std::array<Vector3d, 4> emitted{x[b], v[b], alpha[b], a[b]};
      for (std::size_t k = 0; k < 4; ++k)
        expect_close(emitted[k], Vector3d(r[at + 3 * k], r[at + 3 * k + 1], r[at + 3 * k + 2]),
                     mbgen::tol::kSymbolicVsReference * 10, model.name + " in-process " + std::to_string(k));
    }
  }
}

mbgen::Model load(const char* file, const char* subject = "") {
  mbgen::LoadOptions options;
  options.subject = subject;
  return mbgen::load_model((kModels / file).string(), options);
}

TEST(GeneratedKinematics, Arm2) {
  expect_consistent(load("arm2.yaml"), MBGEN_KINEMATICS(mbgen::models::arm2), 11, 10);
  expect_matches_derivation(load("arm2.yaml"), MBGEN_KINEMATICS(mbgen::models::arm2), 12);
}

TEST(GeneratedKinematics, Arm3dUrdf) {
  expect_consistent(load("arm3d.urdf"), MBGEN_KINEMATICS(mbgen::models::arm3d), 13, 10);
  expect_matches_derivation(load("arm3d.urdf"), MBGEN_KINEMATICS(mbgen::models::arm3d), 14);
}

TEST(GeneratedKinematics, Leg3) {
  expect_consistent(load("leg3.yaml"), MBGEN_KINEMATICS(mbgen::models::leg3), 15, 10);
  expect_matches_derivation(load("leg3.yaml"), MBGEN_KINEMATICS(mbgen::models::leg3), 16);
}

TEST(GeneratedKinematics, Chinup14) {
  expect_consistent(load("chinup14.yaml"), MBGEN_KINEMATICS(mbgen::models::chinup14), 17, 5);
  expect_matches_derivation(load("chinup14.yaml"), MBGEN_KINEMATICS(mbgen::models::chinup14), 18);
}

// The symbolic-parameter header with another subject's parameters is that subject's kinematics.
TEST(GeneratedKinematics, SymbolicHeaderOtherSubject) {
  namespace m = mbgen::models::chinup14_sym;
  const mbgen::Model model = load("chinup14.yaml", "A");
  const m::Parameters<> p = mbgen::parameters_from_model<m::Parameters>(model);
  using Q = Eigen::Matrix<double, m::kDof, 1>;
  const KinematicsFns<m::kDof, m::kBodies> f{
      [&p](const Q& q) { return m::body_poses(q, p); },
      [&p](const Q& q) { return m::com_positions(q, p); },
      [&p](const Q& q, const Q& qd) { return m::angular_velocities(q, qd, p); },
      [&p](const Q& q, const Q& qd) { return m::com_velocities(q, qd, p); },
      [&p](const Q& q, const Q& qd, const Q& qdd) { return m::angular_accelerations(q, qd, qdd, p); },
      [&p](const Q& q, const Q& qd, const Q& qdd) { return m::com_accelerations(q, qd, qdd, p); },
      [&p](const Q& q) { return m::com_jacobians(q, p); },
      [&p](const Q& q) { return m::angular_jacobians(q, p); },
      [&p](const Q& q) { return m::gravity(q, p); }};
  expect_consistent(model, f, 19, 3);
  expect_matches_derivation(model, f, 20);
}

TEST(GeneratedKinematics, PointJacobianRejectsBadBody) {
  namespace m = mbgen::models::arm2;
  const Eigen::Matrix<double, m::kDof, 1> q = Eigen::Matrix<double, m::kDof, 1>::Zero();
  EXPECT_THROW(mbgen::point_jacobian(m::body_poses(q), m::com_positions(q), m::com_jacobians(q), m::angular_jacobians(q),
                                     m::kBodies, Vector3d(Vector3d::Zero())),
               std::out_of_range);
}

}  // namespace
