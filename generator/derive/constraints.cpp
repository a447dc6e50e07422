#include "constraints.hpp"

#include <array>
#include <stdexcept>

namespace mbgen {

using GiNaC::ex;
using sym::operator+;
using sym::operator-;
using sym::operator*;
using sym::Vec3;

namespace {

/// s(t) as an exact polynomial, and its first two derivatives.
std::array<ex, 3> polynomial(const Polynomial& p, const GiNaC::realsymbol& t) {
  ex s = 0;
  for (std::size_t k = 0; k < p.coefficients.size(); ++k) s += exact(p.coefficients[k]) * GiNaC::pow(t, static_cast<int>(k));
  return {s, s.diff(t, 1), s.diff(t, 2)};
}

Vec3 exact3(const Eigen::Vector3d& v) { return {exact(v[0]), exact(v[1]), exact(v[2])}; }

/// World position, velocity and velocity-product acceleration Jdot qd of a point.
struct SymPoint {
  Vec3 x, v, bias;
};

SymPoint point_terms(const SymModel& sm, const Kinematics& kin, Program& program, int body, const Vec3& point) {
  const Model& model = sm.model();
  const auto b = static_cast<std::size_t>(body);
  SymPoint p;
  const Vec3 rho = program.let(sym::mul(kin.pose[b].rotation, point));
  p.x = program.let(kin.pose[b].origin + rho);
  p.v = program.let(kin.velocity[b].origin + sym::cross(kin.velocity[b].angular, rho));
  p.bias = sym::zero3();
  for (int j : path_joints(model, body)) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    if (joint.coordinate < 0) continue;
    const auto c = static_cast<std::size_t>(joint.child);
    const Vec3& e = kin.joint_axis[static_cast<std::size_t>(j)];
    const Vec3 edot = program.let(sym::cross(kin.velocity[c].angular, e));
    Vec3 column_rate = edot;
    if (joint.type == JointType::kRevolute) {
      // (the differences bound before they enter a product: GiNaC would normalise a sum inside
      // a product by its integer content, whose sign follows its run-dependent term order)
      const Vec3 arm = program.let(p.x - kin.pose[c].origin);
      const Vec3 relative = program.let(p.v - kin.velocity[c].origin);
      column_rate = program.let(sym::cross(edot, arm) + sym::cross(e, relative));
    }
    p.bias = p.bias + ex(sm.qd[static_cast<std::size_t>(joint.coordinate)]) * column_rate;
  }
  p.bias = program.let(p.bias);
  return p;
}

}  // namespace

SymConstraints derive_constraints(const SymModel& sm, const Kinematics& kin, Program& program,
                                  const ConstraintSet& constraints, const GiNaC::realsymbol& t) {
  if (kin.velocity.empty())
    throw std::invalid_argument("derive_constraints: the kinematics must include velocities (KinematicsOrder::kVelocity)");
  const auto n = static_cast<std::size_t>(sm.dof());
  SymConstraints out;
  for (const ConstraintRow& row : constraints.rows) {
    const std::array<ex, 3> s = polynomial(row.target, t);
    std::vector<ex> b_row(n, ex(0));
    ex phi = 0, bias = 0;
    if (row.kind == RowKind::kCoordinates || row.kind == RowKind::kRates) {
      ex g = 0;
      for (const auto& [i, c] : row.weights) {
        b_row[static_cast<std::size_t>(i)] += exact(c);
        g += exact(c) * sm.q[static_cast<std::size_t>(i)];
      }
      if (row.holonomic()) phi = g - s[0];
    } else {
      const SymPoint p = point_terms(sm, kin, program, row.body, exact3(row.point));
      const std::vector<ex> jac = point_jacobian(sm, kin, program, row.body, exact3(row.point));
      Vec3 d = exact3(row.direction);
      if (row.body_fixed_direction) d = program.let(sym::mul(kin.pose[static_cast<std::size_t>(row.body)].rotation, d));
      for (std::size_t i = 0; i < n; ++i)
        b_row[i] = program.let(d[0] * jac[i] + d[1] * jac[n + i] + d[2] * jac[2 * n + i]);
      bias = sym::dot(d, p.bias);
      if (row.body_fixed_direction) {
        const Vec3 ddot = program.let(sym::cross(kin.velocity[static_cast<std::size_t>(row.body)].angular, d));
        bias += sym::dot(ddot, p.v);
      }
      if (row.holonomic()) phi = sym::dot(d, p.x) - s[0];
    }
    out.phi.push_back(program.let(phi));
    out.jacobian.insert(out.jacobian.end(), b_row.begin(), b_row.end());
    out.bias.push_back(program.let(bias));
    out.phi_t.push_back(row.holonomic() ? -s[1] : -s[0]);
    out.phi_tt.push_back(row.holonomic() ? -s[2] : -s[1]);
    out.holonomic.push_back(row.holonomic());
  }
  return out;
}

}  // namespace mbgen
