#include "kinematics.hpp"

#include <algorithm>

namespace mbgen {

using GiNaC::ex;
using sym::operator+;
using sym::operator-;
using sym::operator*;
using sym::Mat3;
using sym::Vec3;

std::vector<int> path_joints(const Model& model, int body) {
  std::vector<int> path;
  for (int b = body; b > 0;) {
    const int j = model.bodies[static_cast<std::size_t>(b)].parent_joint;
    path.push_back(j);
    b = model.joints[static_cast<std::size_t>(j)].parent;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

Kinematics derive_kinematics(const SymModel& sm, const std::vector<JointFrame>& frames, Program& program,
                             KinematicsOrder order) {
  const Model& model = sm.model();
  const std::size_t nb = model.bodies.size(), nj = model.joints.size();
  Kinematics k;
  k.pose.assign(nb, BodyPose{sym::identity3(), sym::zero3(), sym::zero3()});
  k.joint_axis.assign(nj, sym::zero3());
  k.joint_offset.assign(nj, sym::zero3());

  // poses: R_c = R_p R_j, o_c = o_p + R_p t_j; the axis is fixed in parent and child
  for (std::size_t j = 0; j < nj; ++j) {
    const Joint& joint = model.joints[j];
    const auto p = static_cast<std::size_t>(joint.parent), c = static_cast<std::size_t>(joint.child);
    const BodyPose& parent = k.pose[p];
    k.joint_offset[j] = program.let(sym::mul(parent.rotation, frames[j].translation));
    k.pose[c].rotation = program.let(sym::mul(parent.rotation, frames[j].rotation));
    k.pose[c].origin = program.let(parent.origin + k.joint_offset[j]);
    if (joint.coordinate >= 0) {
      const SymJoint& sj = sm.joints[j];
      k.joint_axis[j] = program.let(sym::mul(parent.rotation, sym::mul(sj.rotation, sj.axis)));
    }
  }
  // CoM offsets from the body origins, world axes
  std::vector<Vec3> rho(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    rho[b] = program.let(sym::mul(k.pose[b].rotation, sm.bodies[b].com));
    k.pose[b].com = program.let(k.pose[b].origin + rho[b]);
  }
  if (order == KinematicsOrder::kPose) return k;

  // velocities, root at rest
  k.velocity.assign(nb, BodyMotion{sym::zero3(), sym::zero3(), sym::zero3()});
  for (std::size_t j = 0; j < nj; ++j) {
    const Joint& joint = model.joints[j];
    const auto p = static_cast<std::size_t>(joint.parent), c = static_cast<std::size_t>(joint.child);
    const BodyMotion& vp = k.velocity[p];
    Vec3 w = vp.angular;
    Vec3 v = vp.origin + program.let(sym::cross(vp.angular, k.joint_offset[j]));
    if (joint.coordinate >= 0) {
      const ex qd = sm.qd[static_cast<std::size_t>(joint.coordinate)];
      if (joint.type == JointType::kRevolute) w = w + qd * k.joint_axis[j];
      else v = v + qd * k.joint_axis[j];
    }
    k.velocity[c].angular = program.let(w);
    k.velocity[c].origin = program.let(v);
  }
  for (std::size_t b = 0; b < nb; ++b) {
    BodyMotion& v = k.velocity[b];
    v.com = program.let(v.origin + program.let(sym::cross(v.angular, rho[b])));
  }
  if (order == KinematicsOrder::kVelocity) return k;

  // accelerations, root at rest (gravity is a force here, not a base acceleration)
  k.acceleration.assign(nb, BodyMotion{sym::zero3(), sym::zero3(), sym::zero3()});
  for (std::size_t j = 0; j < nj; ++j) {
    const Joint& joint = model.joints[j];
    const auto p = static_cast<std::size_t>(joint.parent), c = static_cast<std::size_t>(joint.child);
    const Vec3& wp = k.velocity[p].angular;
    const BodyMotion& ap = k.acceleration[p];
    const Vec3 wr = program.let(sym::cross(wp, k.joint_offset[j]));
    Vec3 alpha = ap.angular;
    Vec3 a = ap.origin + sym::cross(ap.angular, k.joint_offset[j]) + sym::cross(wp, wr);
    if (joint.coordinate >= 0) {
      const auto i = static_cast<std::size_t>(joint.coordinate);
      const Vec3& e = k.joint_axis[j];
      const Vec3 we = program.let(sym::cross(wp, e));  // de/dt
      if (joint.type == JointType::kRevolute) alpha = alpha + ex(sm.qdd[i]) * e + ex(sm.qd[i]) * we;
      else a = a + ex(sm.qdd[i]) * e + (2 * ex(sm.qd[i])) * we;
    }
    k.acceleration[c].angular = program.let(alpha);
    k.acceleration[c].origin = program.let(a);
  }
  for (std::size_t b = 0; b < nb; ++b) {
    const Vec3& w = k.velocity[b].angular;
    BodyMotion& a = k.acceleration[b];
    const Vec3 wrho = program.let(sym::cross(w, rho[b]));
    a.com = program.let(a.origin + sym::cross(a.angular, rho[b]) + sym::cross(w, wrho));
  }
  return k;
}

std::vector<ex> point_jacobian(const SymModel& sm, const Kinematics& kin, Program& program, int body,
                               const Vec3& point) {
  const Model& model = sm.model();
  const auto n = static_cast<std::size_t>(sm.dof());
  const BodyPose& pose = kin.pose[static_cast<std::size_t>(body)];
  const Vec3 x = program.let(pose.origin + sym::mul(pose.rotation, point));
  std::vector<ex> jac(3 * n, ex(0));
  for (int j : path_joints(model, body)) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    if (joint.coordinate < 0) continue;
    const auto i = static_cast<std::size_t>(joint.coordinate);
    const Vec3& e = kin.joint_axis[static_cast<std::size_t>(j)];
    // (the arm bound before it enters the products: GiNaC would normalise a sum inside a
    // product by its integer content, whose sign follows its run-dependent term order)
    const Vec3 column = joint.type == JointType::kRevolute
                            ? program.let(sym::cross(e, program.let(x - kin.pose[static_cast<std::size_t>(joint.child)].origin)))
                            : e;
    for (std::size_t r = 0; r < 3; ++r) jac[r * n + i] = column[r];
  }
  return jac;
}

WorldInertia body_inertia_world(const SymModel& sm, const Kinematics& kin, Program& program) {
  const std::size_t nb = sm.model().bodies.size();
  WorldInertia own{std::vector<ex>(nb, ex(0)), std::vector<Vec3>(nb, sym::zero3()),
                   std::vector<Mat3>(nb, Mat3{sym::zero3(), sym::zero3(), sym::zero3()})};
  // symmetric: the upper triangle is computed and mirrored
  for (std::size_t b = 1; b < nb; ++b) {
    const SymBody& body = sm.bodies[b];
    const Mat3& r = kin.pose[b].rotation;
    const Vec3& c = kin.pose[b].com;
    own.mass[b] = body.mass;
    own.first_moment[b] = program.let(body.mass * c);
    const Mat3 ri = program.let(sym::mul(r, body.inertia));
    const ex hc = program.let(body.mass * program.let(sym::dot(c, c)));
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t k = i; k < 3; ++k) {
        const ex rotated = program.let(sym::dot(ri[i], r[k]));
        own.inertia[b][i][k] = own.inertia[b][k][i] = program.let(rotated + (i == k ? hc : ex(0)) - own.first_moment[b][i] * c[k]);
      }
  }
  return own;
}

WorldInertia subtree_inertia_world(const SymModel& sm, const Kinematics& kin, Program& program) {
  const Model& model = sm.model();
  WorldInertia sub = body_inertia_world(sm, kin, program);
  std::vector<ex>& m = sub.mass;
  std::vector<Vec3>& h = sub.first_moment;
  std::vector<Mat3>& inertia = sub.inertia;
  // summed over each subtree: children come after their parents in joint order
  for (std::size_t jj = model.joints.size(); jj-- > 0;) {
    const auto p = static_cast<std::size_t>(model.joints[jj].parent), c = static_cast<std::size_t>(model.joints[jj].child);
    if (p == 0) continue;
    m[p] = program.let(m[p] + m[c]);
    h[p] = program.let(h[p] + h[c]);
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t k = i; k < 3; ++k) inertia[p][i][k] = inertia[p][k][i] = program.let(inertia[p][i][k] + inertia[c][i][k]);
  }
  return sub;
}

}  // namespace mbgen
