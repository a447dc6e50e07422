#include "kane.hpp"

#include "joint_frames.hpp"

namespace mbgen {

using GiNaC::ex;
using sym::operator+;
using sym::operator-;
using sym::operator*;
using sym::Mat3;
using sym::Vec3;

std::vector<PathCoordinate> path_coordinates(const Model& model, int body) {
  std::vector<PathCoordinate> path;
  for (int j : path_joints(model, body)) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    if (joint.coordinate >= 0)
      path.push_back({static_cast<std::size_t>(joint.coordinate), static_cast<std::size_t>(j),
                      joint.type == JointType::kRevolute});
  }
  return path;
}

Mat3 world_inertia(const Mat3& r, const Mat3& inertia, Program& program) {
  const Mat3 ri = program.let(sym::mul(r, inertia));
  Mat3 w;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      w[i][j] = program.let(sym::dot(ri[i], r[j]));
      w[j][i] = w[i][j];
    }
  return w;
}

Kane zero_kane(int dof) {
  const auto n = static_cast<std::size_t>(dof);
  Kane kane;
  kane.n = dof;
  kane.a.assign(n * n, ex(0));
  kane.b.assign(n * n, ex(0));
  kane.c.assign(n * n, ex(0));
  kane.f.assign(n, ex(0));
  return kane;
}

PartialVelocities partial_velocities(const SymModel& sm, const Kinematics& kin, Program& program) {
  const Model& model = sm.model();
  const std::size_t nb = model.bodies.size(), nj = model.joints.size();
  const auto n = static_cast<std::size_t>(sm.dof());
  PartialVelocities pv;
  pv.omega.assign(nb, std::vector<Vec3>(n, sym::zero3()));
  pv.omega_dot = pv.v = pv.v_dot = pv.omega;

  // de/dt = omega_p x e: the axis is fixed in the parent (and the child) body
  std::vector<Vec3> axis_dot(nj, sym::zero3());
  for (std::size_t j = 0; j < nj; ++j)
    if (model.joints[j].coordinate >= 0)
      axis_dot[j] = program.let(
          sym::cross(kin.velocity[static_cast<std::size_t>(model.joints[j].parent)].angular, kin.joint_axis[j]));

  for (std::size_t k = 0; k < nb; ++k) {
    const Vec3& x = kin.pose[k].com;
    const Vec3& v = kin.velocity[k].com;
    for (const PathCoordinate& pc : path_coordinates(model, static_cast<int>(k))) {
      const Vec3& e = kin.joint_axis[pc.joint];
      const Vec3& de = axis_dot[pc.joint];
      if (!pc.revolute) {
        pv.v[k][pc.coordinate] = e;
        pv.v_dot[k][pc.coordinate] = de;
        continue;
      }
      const auto child = static_cast<std::size_t>(model.joints[pc.joint].child);
      const Vec3 d = program.let(x - kin.pose[child].origin);       // joint to CoM
      const Vec3 dd = program.let(v - kin.velocity[child].origin);  // its rate
      pv.omega[k][pc.coordinate] = e;
      pv.omega_dot[k][pc.coordinate] = de;
      pv.v[k][pc.coordinate] = program.let(sym::cross(e, d));
      pv.v_dot[k][pc.coordinate] = program.let(sym::cross(de, d) + sym::cross(e, dd));
    }
  }
  return pv;
}

namespace {

/// The velocity moments of a subtree about the world origin, world axes, beside its
/// mass, first moment and inertia (WorldInertia): sv = sum m v, Y = sum m x v^T and
/// G = sum [omega]x I (x, v, omega each body's CoM, CoM velocity and angular velocity,
/// I its inertia about the CoM).
struct VelocityMoments {
  Vec3 sv = sym::zero3();
  Mat3 y{sym::zero3(), sym::zero3(), sym::zero3()}, g = y;
};

VelocityMoments body_velocity_moments(const SymBody& body, const BodyPose& pose, const BodyMotion& velocity,
                                      Program& program) {
  VelocityMoments b;
  const Vec3 first_moment = program.let(body.mass * pose.com);  // body_inertia_world's, shared
  b.sv = program.let(body.mass * velocity.com);
  const Mat3 inertia = world_inertia(pose.rotation, body.inertia, program);
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) b.y[r][c] = program.let(first_moment[r] * velocity.com[c]);
  // column c of [omega]x I is omega x (column c of I), and I is symmetric
  for (std::size_t c = 0; c < 3; ++c) {
    const Vec3 column = program.let(sym::cross(velocity.angular, inertia[c]));
    for (std::size_t r = 0; r < 3; ++r) b.g[r][c] = column[r];
  }
  return b;
}

void accumulate(VelocityMoments& into, const VelocityMoments& from, Program& program) {
  into.sv = program.let(into.sv + from.sv);
  for (std::size_t r = 0; r < 3; ++r) {
    into.y[r] = program.let(into.y[r] + from.y[r]);
    into.g[r] = program.let(into.g[r] + from.g[r]);
  }
}

}  // namespace

Kane kane_equations(const SymModel& sm, const Kinematics& kin, Program& program) {
  const Model& model = sm.model();
  const std::size_t nb = model.bodies.size();
  const auto n = static_cast<std::size_t>(sm.dof());

  const WorldInertia sub = subtree_inertia_world(sm, kin, program);
  std::vector<VelocityMoments> vel(nb);
  for (std::size_t k = 1; k < nb; ++k)
    vel[k] = body_velocity_moments(sm.bodies[k], kin.pose[k], kin.velocity[k], program);
  // children come after their parents in joint order
  for (std::size_t jj = model.joints.size(); jj-- > 0;) {
    const auto p = static_cast<std::size_t>(model.joints[jj].parent), c = static_cast<std::size_t>(model.joints[jj].child);
    if (p != 0) accumulate(vel[p], vel[c], program);
  }

  // Per coordinate i, on the subtree S_i it moves: V_{k,i} = P_i x x_k + Q_i and
  // omega_{k,i} = P_i; Vd_{k,i} = A_i x x_k + B_i x v_k + C_i and omegad_{k,i} = A_i.
  std::vector<Vec3> P(n), Q(n), A(n), B(n), C(n);
  // and its subtree's contractions with them
  std::vector<Vec3> u(n), w(n), beta(n), mu(n), nu(n), g(n), gt(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto j = static_cast<std::size_t>(model.coordinates[i]);
    const auto b = static_cast<std::size_t>(model.joints[j].child);
    const Vec3& e = kin.joint_axis[j];
    const Vec3 de = program.let(
        sym::cross(kin.velocity[static_cast<std::size_t>(model.joints[j].parent)].angular, e));
    if (model.joints[j].type == JointType::kRevolute) {
      const Vec3& o = kin.pose[b].origin;
      P[i] = B[i] = e;
      A[i] = de;
      Q[i] = program.let(sym::cross(o, e));
      C[i] = program.let(sym::cross(o, de) + sym::cross(kin.velocity[b].origin, e));
    } else {
      P[i] = A[i] = B[i] = sym::zero3();
      Q[i] = e;
      C[i] = de;
    }
    const ex& m = sub.mass[b];
    const Vec3& s = sub.first_moment[b];
    const Mat3& theta = sub.inertia[b];
    const VelocityMoments& v = vel[b];
    const ex tr_y = program.let(v.y[0][0] + v.y[1][1] + v.y[2][2]);
    u[i] = program.let(sym::mul(theta, P[i]) + sym::cross(s, Q[i]));
    w[i] = program.let(sym::cross(P[i], s) + m * Q[i]);
    beta[i] = program.let(tr_y * P[i] - sym::mul(v.y, P[i]) + sym::cross(v.sv, Q[i]));
    mu[i] = program.let(sym::mul(theta, A[i]) + (tr_y * B[i] - sym::mul_transposed(v.y, B[i])) + sym::cross(s, C[i]));
    nu[i] = program.let(sym::cross(A[i], s) + sym::cross(B[i], v.sv) + m * C[i]);
    g[i] = program.let(sym::mul(v.g, P[i]));
    gt[i] = program.let(sym::mul_transposed(v.g, P[i]));
  }

  Kane kane = zero_kane(sm.dof());
  for (std::size_t d = 0; d < n; ++d) {
    kane.f[d] = program.let(sym::dot(sm.gravity, w[d]));
    // every coordinate s on the path from the root to d: S_d is what both move
    const auto body = model.joints[static_cast<std::size_t>(model.coordinates[d])].child;
    for (const PathCoordinate& pc : path_coordinates(model, body)) {
      const std::size_t s = pc.coordinate;
      kane.a[s * n + d] = kane.a[d * n + s] = program.let(sym::dot(P[s], u[d]) + sym::dot(Q[s], w[d]));
      kane.b[d * n + s] = program.let(sym::dot(A[s], u[d]) + sym::dot(B[s], beta[d]) + sym::dot(C[s], w[d]));
      kane.c[d * n + s] = program.let(sym::dot(P[s], gt[d]));
      if (s == d) continue;
      kane.b[s * n + d] = program.let(sym::dot(P[s], mu[d]) + sym::dot(Q[s], nu[d]));
      kane.c[s * n + d] = program.let(sym::dot(P[s], g[d]));
    }
  }
  return kane;
}

Kane derive_kane(const SymModel& sm, Program& program) {
  const std::vector<JointFrame> frames = joint_frames(sm, program);
  const Kinematics kin = derive_kinematics(sm, frames, program, KinematicsOrder::kVelocity);
  return kane_equations(sm, kin, program);
}

}  // namespace mbgen
