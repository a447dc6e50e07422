#include "newton_euler.hpp"

#include "cse.hpp"
#include "kinematics.hpp"

#include <stdexcept>
#include <string>

namespace mbgen {

using GiNaC::ex;
using sym::operator+;
using sym::operator-;
using sym::operator*;
using sym::Mat3;
using sym::Vec3;

namespace {

/// Inertia tensor about the body origin from the one about the CoM.
Mat3 inertia_about_origin(const SymBody& b) {
  Mat3 r;
  const ex cc = sym::dot(b.com, b.com);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = b.inertia[i][j] + b.mass * ((i == j ? cc : ex(0)) - b.com[i] * b.com[j]);
  return r;
}

bool is_revolute(const Joint& j) { return j.type == JointType::kRevolute; }

}  // namespace

std::vector<OriginInertia> origin_inertia(const SymModel& sm) {
  std::vector<OriginInertia> r;
  for (const SymBody& body : sm.bodies) r.push_back({body.mass, body.mass * body.com, inertia_about_origin(body)});
  return r;
}

std::vector<ex> newton_euler(const SymModel& sm, const std::vector<JointFrame>& frames, Program& program,
                             bool with_qd, bool with_qdd, bool with_gravity, const std::vector<OriginInertia>* given) {
  const Model& model = sm.model();
  const std::size_t nb = model.bodies.size();
  std::vector<Vec3> w(nb, sym::zero3()), dw(nb, sym::zero3()), a(nb, sym::zero3());
  if (with_gravity) a[0] = ex(-1) * sm.gravity;  // base acceleration -g carries gravity

  // forward pass: body velocities and accelerations in body frames
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    const JointFrame& f = frames[j];
    const auto p = static_cast<std::size_t>(joint.parent), c = static_cast<std::size_t>(joint.child);
    const Vec3 wr = program.let(sym::cross(w[p], f.translation));
    const Vec3 ap = a[p] + sym::cross(dw[p], f.translation) + sym::cross(w[p], wr);
    Vec3 wc = sym::mul_transposed(f.rotation, w[p]);
    Vec3 dwc = sym::mul_transposed(f.rotation, dw[p]);
    Vec3 ac = sym::mul_transposed(f.rotation, program.let(ap));
    if (joint.coordinate >= 0) {
      const auto k = static_cast<std::size_t>(joint.coordinate);
      const Vec3& axis = sm.joints[j].axis;
      const ex qd = with_qd ? ex(sm.qd[k]) : ex(0);
      const ex qdd = with_qdd ? ex(sm.qdd[k]) : ex(0);
      if (is_revolute(joint)) {
        wc = program.let(wc);
        dwc = dwc + sym::cross(wc, qd * axis) + qdd * axis;
        wc = wc + qd * axis;
      } else {
        ac = ac + ex(2) * sym::cross(program.let(wc), qd * axis) + qdd * axis;
      }
    }
    w[c] = program.let(wc);
    dw[c] = program.let(dwc);
    a[c] = program.let(ac);
  }

  // body forces about each body origin: f = m a + dw x h + w x (w x h),
  // n = I dw + w x (I w) + h x a, with h = m c and I about the origin
  if (given && given->size() != nb) throw std::invalid_argument("newton_euler: one OriginInertia per body expected");
  const std::vector<OriginInertia> own = given ? std::vector<OriginInertia>{} : origin_inertia(sm);
  const std::vector<OriginInertia>& bodies = given ? *given : own;
  std::vector<Vec3> force(nb), moment(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const Vec3 h = program.let(bodies[b].first_moment);
    const Mat3 inertia = program.let(bodies[b].inertia);
    const Vec3 wh = program.let(sym::cross(w[b], h));
    force[b] = program.let(bodies[b].mass * a[b] + sym::cross(dw[b], h) + sym::cross(w[b], wh));
    const Vec3 iw = program.let(sym::mul(inertia, w[b]));
    moment[b] = program.let(sym::mul(inertia, dw[b]) + sym::cross(w[b], iw) + sym::cross(h, a[b]));
  }

  // backward pass: joint forces, projected on the joint axes
  std::vector<ex> tau(static_cast<std::size_t>(sm.dof()), ex(0));
  for (std::size_t jj = model.joints.size(); jj-- > 0;) {
    const Joint& joint = model.joints[jj];
    const JointFrame& f = frames[jj];
    const auto p = static_cast<std::size_t>(joint.parent), c = static_cast<std::size_t>(joint.child);
    if (joint.coordinate >= 0) {
      const Vec3& axis = sm.joints[jj].axis;
      tau[static_cast<std::size_t>(joint.coordinate)] =
          program.let(sym::dot(axis, is_revolute(joint) ? moment[c] : force[c]));
    }
    const Vec3 fp = program.let(sym::mul(f.rotation, force[c]));
    force[p] = program.let(force[p] + fp);
    moment[p] = program.let(moment[p] + sym::mul(f.rotation, moment[c]) + sym::cross(f.translation, fp));
  }
  return tau;
}

// M_ij = S_i . (I_j S_j) with every joint's motion S = (omega, v) and every subtree's
// composite spatial inertia I_j taken once in world axes about the world origin:
// per entry one 6-vector dot product, on parallel hinge axes two products.
std::vector<ex> composite_rigid_body_world(const SymModel& sm, const std::vector<JointFrame>& frames, Program& program) {
  const Model& model = sm.model();
  const auto n = static_cast<std::size_t>(sm.dof());
  const Kinematics kin = derive_kinematics(sm, frames, program, KinematicsOrder::kPose);

  const WorldInertia sub = subtree_inertia_world(sm, kin, program);
  const std::vector<ex>& m = sub.mass;
  const std::vector<Vec3>& h = sub.first_moment;
  const std::vector<Mat3>& inertia = sub.inertia;

  // per coordinate: its motion S = (omega, v of the point at the origin) and the
  // momentum I S of the subtree it moves, f linear and n about the origin
  std::vector<Vec3> omega(n), v(n), f(n), moment(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto ji = static_cast<std::size_t>(model.coordinates[i]);
    const auto b = static_cast<std::size_t>(model.joints[ji].child);
    const Vec3& a = kin.joint_axis[ji];
    if (is_revolute(model.joints[ji])) {
      omega[i] = a;
      v[i] = program.let(sym::cross(kin.pose[b].origin, a));
      f[i] = program.let(m[b] * v[i] + sym::cross(a, h[b]));
      moment[i] = program.let(sym::mul(inertia[b], a) + sym::cross(h[b], v[i]));
    } else {
      omega[i] = sym::zero3();
      v[i] = a;
      f[i] = program.let(m[b] * a);
      moment[i] = program.let(sym::cross(h[b], a));
    }
  }

  // M_ij for i = j and every coordinate i on the path from j to the root
  std::vector<ex> mm(n * n, ex(0));
  for (std::size_t j = 0; j < n; ++j) {
    auto jj = static_cast<std::size_t>(model.coordinates[j]);
    mm[j * n + j] = program.let(sym::dot(omega[j], moment[j]) + sym::dot(v[j], f[j]));
    for (auto p = static_cast<std::size_t>(model.joints[jj].parent); p != 0;
         p = static_cast<std::size_t>(model.joints[jj].parent)) {
      jj = static_cast<std::size_t>(model.bodies[p].parent_joint);
      if (model.joints[jj].coordinate < 0) continue;
      const auto i = static_cast<std::size_t>(model.joints[jj].coordinate);
      mm[i * n + j] = mm[j * n + i] = program.let(sym::dot(omega[i], moment[j]) + sym::dot(v[i], f[j]));
    }
  }
  return mm;
}

// Each composite force carried to the root through one joint transform per entry.
std::vector<ex> composite_rigid_body_local(const SymModel& sm, const std::vector<JointFrame>& frames, Program& program) {
  const Model& model = sm.model();
  const std::size_t nb = model.bodies.size();
  const auto n = static_cast<std::size_t>(sm.dof());

  // composite mass, first moment h and inertia about the body origin, body frame
  std::vector<ex> m(nb);
  std::vector<Vec3> h(nb);
  std::vector<Mat3> inertia(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    m[b] = sm.bodies[b].mass;
    h[b] = program.let(sm.bodies[b].mass * sm.bodies[b].com);
    inertia[b] = program.let(inertia_about_origin(sm.bodies[b]));
  }
  for (std::size_t jj = model.joints.size(); jj-- > 0;) {
    const Joint& joint = model.joints[jj];
    const JointFrame& f = frames[jj];
    const auto p = static_cast<std::size_t>(joint.parent), c = static_cast<std::size_t>(joint.child);
    const Vec3& r = f.translation;
    const Vec3 hr = program.let(sym::mul(f.rotation, h[c]));
    const Mat3 ir = program.let(sym::mul(program.let(sym::mul(f.rotation, inertia[c])), sym::transpose(f.rotation)));
    const ex rr = sym::dot(r, r), rh = sym::dot(r, hr);
    Mat3 shifted;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        shifted[i][k] = ir[i][k] + (i == k ? m[c] * rr + 2 * rh : ex(0)) - m[c] * r[i] * r[k] - r[i] * hr[k] -
                        hr[i] * r[k];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) inertia[p][i][k] = program.let(inertia[p][i][k] + shifted[i][k]);
    h[p] = program.let(h[p] + hr + m[c] * r);
    m[p] = program.let(m[p] + m[c]);
  }

  std::vector<ex> mm(n * n, ex(0));
  for (std::size_t i = 0; i < n; ++i) {
    const auto ji = static_cast<std::size_t>(model.coordinates[i]);
    const Joint& joint = model.joints[ji];
    const Vec3& axis = sm.joints[ji].axis;
    auto b = static_cast<std::size_t>(joint.child);
    // spatial force of the composite body b moving with unit speed along joint i
    Vec3 fn, nn;
    if (is_revolute(joint)) {
      fn = program.let(sym::cross(axis, h[b]));
      nn = program.let(sym::mul(inertia[b], axis));
    } else {
      fn = program.let(m[b] * axis);
      nn = program.let(sym::cross(h[b], axis));
    }
    mm[i * n + i] = program.let(sym::dot(axis, is_revolute(joint) ? nn : fn));
    // carry it towards the root; each ancestor coordinate picks up its entry
    std::size_t jj = ji;
    while (true) {
      const JointFrame& f = frames[jj];
      const auto p = static_cast<std::size_t>(model.joints[jj].parent);
      if (p == 0) break;
      const Vec3 fp = program.let(sym::mul(f.rotation, fn));
      nn = program.let(sym::mul(f.rotation, nn) + sym::cross(f.translation, fp));
      fn = fp;
      jj = static_cast<std::size_t>(model.bodies[p].parent_joint);
      const Joint& anc = model.joints[jj];
      if (anc.coordinate >= 0) {
        const auto k = static_cast<std::size_t>(anc.coordinate);
        const ex v = program.let(sym::dot(sm.joints[jj].axis, is_revolute(anc) ? nn : fn));
        mm[i * n + k] = v;
        mm[k * n + i] = v;
      }
    }
  }
  return mm;
}

std::vector<ex> composite_rigid_body(const SymModel& sm, const std::vector<JointFrame>& frames, Program& program) {
  std::vector<ex> world = composite_rigid_body_world(sm, frames, program);
  std::vector<ex> local = composite_rigid_body_local(sm, frames, program);
  return count_flops(program, world) <= count_flops(program, local) ? world : local;
}

Dynamics derive_dynamics(const SymModel& sm, Program& program) {
  Dynamics d;
  d.n = sm.dof();
  const std::vector<JointFrame> frames = joint_frames(sm, program);
  d.mass_matrix = composite_rigid_body(sm, frames, program);
  d.coriolis = newton_euler(sm, frames, program, true, false, false);
  d.gravity = newton_euler(sm, frames, program, false, false, true);
  d.bias = newton_euler(sm, frames, program, true, false, true);
  d.inverse_dynamics = newton_euler(sm, frames, program, true, true, true);
  return d;
}

}  // namespace mbgen
