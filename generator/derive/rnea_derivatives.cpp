#include "rnea_derivatives.hpp"

#include "kinematics.hpp"
#include "model_io.hpp"

#include <cstddef>

namespace mbgen {

using GiNaC::ex;
using sym::operator+;
using sym::operator-;
using sym::operator*;
using sym::Mat3;
using sym::Vec3;

namespace {

// (the spatial operators below would hide the 3-vector ones otherwise)
using sym::operator+;
using sym::operator*;

/// A spatial motion vector about the world origin.
struct Motion {
  Vec3 w, v;
};

/// A spatial force about the world origin.
struct Force {
  Vec3 f, n;
};

Motion operator+(const Motion& a, const Motion& b) { return {a.w + b.w, a.v + b.v}; }
Force operator+(const Force& a, const Force& b) { return {a.f + b.f, a.n + b.n}; }
Motion operator*(const ex& s, const Motion& a) { return {s * a.w, s * a.v}; }
Force operator*(const ex& s, const Force& a) { return {s * a.f, s * a.n}; }

Motion let(Program& program, const Motion& m) { return {program.let(m.w), program.let(m.v)}; }
Force let(Program& program, const Force& f) { return {program.let(f.f), program.let(f.n)}; }

/// a x b for motions
Motion cross(const Motion& a, const Motion& b) {
  return {sym::cross(a.w, b.w), sym::cross(a.w, b.v) + sym::cross(a.v, b.w)};
}

/// a x* F, a motion acting on a force
Force cross(const Motion& a, const Force& b) {
  return {sym::cross(a.w, b.f), sym::cross(a.w, b.n) + sym::cross(a.v, b.f)};
}

/// the power of a force on a motion
ex pair(const Motion& m, const Force& f) { return sym::dot(m.w, f.n) + sym::dot(m.v, f.f); }

/// A spatial inertia about the world origin: mass, first moment m c, inertia about the origin.
struct Inertia {
  ex m;
  Vec3 h;
  Mat3 j;
};

/// I x = (m v + w x h, J w + h x v)
Force times(const Inertia& in, const Motion& x) {
  return {in.m * x.v + sym::cross(x.w, in.h), sym::mul(in.j, x.w) + sym::cross(in.h, x.v)};
}

/// The map xi -> L xi of the bodies of a subtree (L acts on a motion's angular part only).
struct Coupling {
  Vec3 momentum;       ///< sum of p_b, linear momentum
  Vec3 spin;           ///< sum of J_b omega_b
  Mat3 n;              ///< sum of [w]x J - J [w]x - 2 [h]x [v]x
};

Force times(const Coupling& c, const Vec3& xi) {
  return {ex(2) * sym::cross(xi, c.momentum), sym::cross(xi, c.spin) + sym::mul(c.n, xi)};
}

Mat3 zero33() { return {sym::zero3(), sym::zero3(), sym::zero3()}; }

}  // namespace

InverseDynamicsPartials rnea_partials_world(const SymModel& sm, const std::vector<JointFrame>& frames,
                                            Program& program) {
  const Model& model = sm.model();
  const std::size_t nb = model.bodies.size(), nj = model.joints.size();
  const auto n = static_cast<std::size_t>(sm.dof());
  const Kinematics kin = derive_kinematics(sm, frames, program, KinematicsOrder::kPose);
  const WorldInertia own = body_inertia_world(sm, kin, program);
  const WorldInertia composite = subtree_inertia_world(sm, kin, program);

  // per coordinate: S, dS/dt = V_p x S, Psi'' = A_p x S + V_p x dS/dt; per body V, A
  std::vector<Motion> s(n), sd(n), psi(n);
  std::vector<std::size_t> child(n);
  std::vector<Motion> vel(nb, Motion{sym::zero3(), sym::zero3()});
  std::vector<Motion> acc(nb, Motion{sym::zero3(), ex(-1) * sm.gravity});
  for (std::size_t jj = 0; jj < nj; ++jj) {
    const Joint& joint = model.joints[jj];
    const auto p = static_cast<std::size_t>(joint.parent), c = static_cast<std::size_t>(joint.child);
    vel[c] = vel[p];
    acc[c] = acc[p];
    if (joint.coordinate < 0) continue;
    const auto k = static_cast<std::size_t>(joint.coordinate);
    const Vec3& e = kin.joint_axis[jj];
    child[k] = c;
    s[k] = joint.type == JointType::kRevolute ? Motion{e, program.let(sym::cross(kin.pose[c].origin, e))}
                                              : Motion{sym::zero3(), e};
    sd[k] = let(program, cross(vel[p], s[k]));
    psi[k] = let(program, cross(acc[p], s[k]) + cross(vel[p], sd[k]));
    vel[c] = let(program, vel[p] + ex(sm.qd[k]) * s[k]);
    acc[c] = let(program, acc[p] + ex(sm.qdd[k]) * s[k] + ex(sm.qd[k]) * sd[k]);
  }

  // per body: f = I A + V x* (I V) and the coupling L; summed over each subtree
  std::vector<Force> force(nb, Force{sym::zero3(), sym::zero3()});
  std::vector<Coupling> coupling(nb, Coupling{sym::zero3(), sym::zero3(), zero33()});
  const std::vector<bool> moves = moving_body_mask(model);
  for (std::size_t b = 1; b < nb; ++b) {
    if (!moves[b]) continue;
    const Inertia in{own.mass[b], own.first_moment[b], own.inertia[b]};
    const Motion& v = vel[b];
    const Vec3 spin = program.let(sym::mul(in.j, v.w));
    const Vec3 momentum = program.let(in.m * v.v + sym::cross(v.w, in.h));
    const Force h{momentum, program.let(spin + sym::cross(in.h, v.v))};
    force[b] = let(program, times(in, acc[b]) + cross(v, h));
    // [w]x J - J [w]x = X + X^T with X = [w]x J (J symmetric); [h]x [v]x = v h^T - (h.v) 1
    Mat3 x;
    for (std::size_t col = 0; col < 3; ++col) {
      const Vec3 jc{in.j[0][col], in.j[1][col], in.j[2][col]};
      const Vec3 wj = sym::cross(v.w, jc);
      for (std::size_t row = 0; row < 3; ++row) x[row][col] = program.let(wj[row]);
    }
    const ex hv = program.let(sym::dot(in.h, v.v));
    Mat3 nm;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t k = 0; k < 3; ++k)
        nm[i][k] = program.let(x[i][k] + x[k][i] - ex(2) * (v.v[i] * in.h[k] - (i == k ? hv : ex(0))));
    coupling[b] = {momentum, spin, nm};
  }
  for (std::size_t jj = nj; jj-- > 0;) {
    const auto p = static_cast<std::size_t>(model.joints[jj].parent), c = static_cast<std::size_t>(model.joints[jj].child);
    if (!moves[p]) continue;
    force[p] = let(program, force[p] + force[c]);
    coupling[p].momentum = program.let(coupling[p].momentum + coupling[c].momentum);
    coupling[p].spin = program.let(coupling[p].spin + coupling[c].spin);
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t k = 0; k < 3; ++k) coupling[p].n[i][k] = program.let(coupling[p].n[i][k] + coupling[c].n[i][k]);
  }

  // per coordinate k: the columns' vectors D_k, E_k and the rows' I^C S, L^C^T S
  std::vector<Force> d(n), e(n), is(n);
  std::vector<Vec3> ls(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t c = child[k];
    const Inertia ic{composite.mass[c], composite.first_moment[c], composite.inertia[c]};
    const Coupling& lc = coupling[c];
    d[k] = let(program, cross(s[k], force[c]) + times(ic, psi[k]) + times(lc, sd[k].w));
    e[k] = let(program, ex(2) * times(ic, sd[k]) + times(lc, s[k].w));
    is[k] = let(program, times(ic, s[k]));
    ls[k] = program.let(sym::cross(lc.spin, s[k].w) + sym::mul_transposed(lc.n, s[k].w) +
                        ex(2) * sym::cross(lc.momentum, s[k].v));
  }

  // entries: row j, column k
  const auto below_or_at = [&model](std::size_t body, std::size_t ancestor) {
    for (std::size_t b = body;; b = static_cast<std::size_t>(model.joints[static_cast<std::size_t>(model.bodies[b].parent_joint)].parent)) {
      if (b == ancestor) return true;
      if (b == 0) return false;
    }
  };
  InverseDynamicsPartials r{std::vector<ex>(n * n, ex(0)), std::vector<ex>(n * n, ex(0)), std::vector<ex>(n * n, ex(0)),
                            {}};
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t k = 0; k < n; ++k) {
      if (below_or_at(child[k], child[j])) {
        r.dtau_dq[j * n + k] = program.let(pair(s[j], d[k]));
        r.dtau_dqd[j * n + k] = program.let(pair(s[j], e[k]));
      } else if (below_or_at(child[j], child[k])) {
        r.dtau_dq[j * n + k] = program.let(pair(psi[k], is[j]) + sym::dot(ls[j], sd[k].w));
        r.dtau_dqd[j * n + k] = program.let(ex(2) * pair(sd[k], is[j]) + sym::dot(ls[j], s[k].w));
      }
    }

  // M_jk = S_j^T I^C_k S_k (j an ancestor of k or k itself) and tau_k = S_k^T F_k at qdd = 0
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t k = 0; k < n; ++k)
      if (below_or_at(child[k], child[j])) r.mass_matrix[j * n + k] = r.mass_matrix[k * n + j] = program.let(pair(s[j], is[k]));
  std::vector<ex> tau(n);
  GiNaC::exmap at_rest;
  for (std::size_t k = 0; k < n; ++k) {
    tau[k] = program.let(pair(s[k], force[child[k]]));
    at_rest[sm.qdd[k]] = 0;
  }
  r.bias = substitute(program, tau, at_rest);
  return r;
}

}  // namespace mbgen
