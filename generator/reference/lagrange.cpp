#include "lagrange.hpp"

namespace mbgen {

using GiNaC::ex;
using sym::operator+;
using sym::operator-;
using sym::operator*;
using GiNaC::matrix;

namespace {

matrix homogeneous(const sym::Mat3& r, const sym::Vec3& t) {
  matrix a(4, 4);
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) a(i, j) = r[i][j];
    a(i, 3) = t[i];
  }
  a(3, 3) = 1;
  return a;
}

bool is_zero_matrix(const matrix& m) {
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j)
      if (!m(i, j).is_zero()) return false;
  return true;
}

matrix diff_matrix(const matrix& m, const GiNaC::symbol& x) {
  matrix d(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) d(i, j) = m(i, j).diff(x);
  return d;
}

/// Tr(A J B^T) = sum_rs (A J)_rs B_rs
ex trace_ajbt(const matrix& a, const matrix& j, const matrix& b) {
  const matrix aj = a.mul(j);
  ex sum = 0;
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned s = 0; s < 4; ++s) sum += aj(r, s) * b(r, s);
  return sum;
}

}  // namespace

matrix link_transform(const SymModel& sm, std::size_t j) {
  const Joint& joint = sm.model().joints[j];
  const SymJoint& sj = sm.joints[j];
  const matrix offset = homogeneous(sj.rotation, sj.xyz);  // S_j, constant
  if (joint.type == JointType::kFixed) return offset;      // S_j times identity
  const ex q = sm.q[static_cast<std::size_t>(joint.coordinate)];
  const sym::Vec3& a = sj.axis;
  if (joint.type == JointType::kPrismatic)  // translation along the axis
    return offset.mul(homogeneous(sym::identity3(), q * a));
  // rotation about the axis (Rodrigues)
  const ex c = GiNaC::cos(q), s = GiNaC::sin(q);
  const sym::Mat3 k{sym::Vec3{0, -a[2], a[1]}, sym::Vec3{a[2], 0, -a[0]}, sym::Vec3{-a[1], a[0], 0}};
  sym::Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int m = 0; m < 3; ++m) r[i][m] = (i == m ? c : ex(0)) + s * k[i][m] + (1 - c) * a[i] * a[m];
  return offset.mul(homogeneous(r, sym::zero3()));
}

std::vector<matrix> body_poses(const SymModel& sm) {
  const Model& model = sm.model();
  std::vector<matrix> pose(model.bodies.size(), matrix(4, 4));
  pose[0] = homogeneous(sym::identity3(), sym::zero3());
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    pose[static_cast<std::size_t>(joint.child)] = pose[static_cast<std::size_t>(joint.parent)].mul(link_transform(sm, j));
  }
  return pose;
}

matrix pseudo_inertia(const SymBody& b) {
  // second moment E = integral r r^T dm about the origin = tr(I_o)/2 * 1 - I_o,
  // I_o the inertia tensor about the origin; in the paper's notation the
  // diagonal is (-Ixx+Iyy+Izz)/2, ... and the off-diagonals are +integral xy dm.
  const ex cc = sym::dot(b.com, b.com);
  sym::Mat3 io;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) io[i][k] = b.inertia[i][k] + b.mass * ((i == k ? cc : ex(0)) - b.com[i] * b.com[k]);
  const ex half_trace = (io[0][0] + io[1][1] + io[2][2]) / 2;
  matrix j(4, 4);
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned k = 0; k < 3; ++k) j(i, k) = (i == k ? half_trace : ex(0)) - io[i][k];
    j(i, 3) = b.mass * b.com[i];
    j(3, i) = b.mass * b.com[i];
  }
  j(3, 3) = b.mass;
  return j;
}

LagrangeEuler derive_lagrange_euler(const SymModel& sm) {
  const Model& model = sm.model();
  const auto n = static_cast<std::size_t>(sm.dof());
  const std::size_t nb = model.bodies.size();
  const std::vector<matrix> pose = body_poses(sm);

  // U[b][i] = d 0A_b / d q_i (U_bik = d U_bi / d q_k is formed in the V loop)
  std::vector<std::vector<matrix>> u(nb, std::vector<matrix>(n, matrix(4, 4)));
  std::vector<std::vector<bool>> u_zero(nb, std::vector<bool>(n, true));
  std::vector<matrix> inertia;
  for (std::size_t b = 0; b < nb; ++b) {
    inertia.push_back(pseudo_inertia(sm.bodies[b]));
    for (std::size_t i = 0; i < n; ++i) {
      u[b][i] = diff_matrix(pose[b], sm.q[i]);
      u_zero[b][i] = is_zero_matrix(u[b][i]);
    }
  }

  LagrangeEuler le;
  le.n = sm.dof();
  le.mass_matrix.assign(n * n, ex(0));
  le.coriolis.assign(n, ex(0));
  le.gravity.assign(n, ex(0));
  const matrix g{{sm.gravity[0], sm.gravity[1], sm.gravity[2], 0}};
  for (std::size_t b = 0; b < nb; ++b) {
    if (is_zero_matrix(inertia[b])) continue;  // massless bodies contribute nothing
    const matrix rbar{{sm.bodies[b].com[0]}, {sm.bodies[b].com[1]}, {sm.bodies[b].com[2]}, {1}};
    for (std::size_t i = 0; i < n; ++i) {
      if (u_zero[b][i]) continue;
      // G_i = -sum_b m_b g U_bi r_b
      le.gravity[i] -= sm.bodies[b].mass * g.mul(u[b][i]).mul(rbar)(0, 0);
      for (std::size_t k = 0; k < n; ++k)
        if (!u_zero[b][k]) le.mass_matrix[i * n + k] += trace_ajbt(u[b][k], inertia[b], u[b][i]);
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (u_zero[b][k]) continue;
      for (std::size_t m = 0; m < n; ++m) {
        if (u_zero[b][m]) continue;
        const matrix ukm = diff_matrix(u[b][k], sm.q[m]);
        if (is_zero_matrix(ukm)) continue;
        for (std::size_t i = 0; i < n; ++i)
          if (!u_zero[b][i]) le.coriolis[i] += trace_ajbt(ukm, inertia[b], u[b][i]) * sm.qd[k] * sm.qd[m];
      }
    }
  }
  return le;
}

}  // namespace mbgen
