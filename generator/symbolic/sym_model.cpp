#include "sym_model.hpp"

#include "model_io.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>

namespace mbgen {

using GiNaC::ex;

ex exact(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("exact: non-finite value");
  if (v == 0.0) return 0;
  int exponent = 0;
  const double mantissa = std::frexp(v, &exponent);               // v = mantissa * 2^exponent
  const auto digits = static_cast<std::int64_t>(std::ldexp(mantissa, 53));  // exact: 53-bit integer
  return GiNaC::numeric(static_cast<long>(digits)) *
         GiNaC::pow(GiNaC::numeric(2), GiNaC::numeric(exponent - 53));
}

namespace {

/// Q with Q e_z = a (a unit): Rz(gamma) Rx(alpha), columns (-a_y, a_x, 0) / s,
/// (-a_x a_z, -a_y a_z, s^2) / s and a, s = |(a_x, a_y)|; exact for axes along x, y or z.
Eigen::Matrix3d turn_z_to(const Eigen::Vector3d& a) {
  const double s = std::hypot(a.x(), a.y());
  Eigen::Matrix3d q = Eigen::Matrix3d::Identity();
  if (s == 0.0) {
    if (a.z() < 0) q.diagonal() << 1, -1, -1;
    return q;
  }
  q.col(0) << -a.y() / s, a.x() / s, 0;
  q.col(1) << -a.x() * a.z() / s, -a.y() * a.z() / s, s;
  q.col(2) = a;
  return q;
}

/// Q^T v, Q numeric
sym::Vec3 transposed_times(const Eigen::Matrix3d& q, const sym::Vec3& v, const std::function<ex(double)>& constant) {
  sym::Vec3 r;
  for (int i = 0; i < 3; ++i) {
    r[static_cast<std::size_t>(i)] = 0;
    for (int k = 0; k < 3; ++k) r[static_cast<std::size_t>(i)] += constant(q(k, i)) * v[static_cast<std::size_t>(k)];
  }
  return r;
}

}  // namespace

// Rotation entries from rpy are computed in double: snap round-off at 0 and +-1
// so that axis-aligned frames give structurally sparse expressions.
ex SymModel::constant(double v) const {
  constexpr double kSnap = 1e-14;
  if (std::abs(v) < kSnap) return 0;
  if (std::abs(v - 1.0) < kSnap) return 1;
  if (std::abs(v + 1.0) < kSnap) return -1;
  return float_constants_ ? ex(GiNaC::numeric(v)) : exact(v);
}

ex SymModel::param(double value, const std::string& access) {
  if (value == 0.0) return 0;
  if (mode_ == ParamMode::kNumeric) return float_constants_ ? ex(GiNaC::numeric(value)) : exact(value);
  GiNaC::realsymbol s(access);
  params.push_back({s, access, value});
  return s;
}

SymModel::SymModel(const Model& model, ParamMode mode, bool float_constants)
    : model_(&model), mode_(mode), float_constants_(float_constants) {
  const int n = model.dof();
  for (int k = 0; k < n; ++k) {
    const std::string& name = model.coordinate_joint(k).name;
    q.emplace_back("q[" + std::to_string(k) + "]", "q_{" + name + "}");
    qd.emplace_back("qd[" + std::to_string(k) + "]", "qd_{" + name + "}");
    qdd.emplace_back("qdd[" + std::to_string(k) + "]", "qdd_{" + name + "}");
  }
  // bodies that cannot move enter no equation of the fixed-base dynamics: without mass
  // and inertia here (which validation does not check) they are not even parameters;
  // their CoM stays for the kinematics functions
  const std::vector<bool> moving = moving_body_mask(model);
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    Body b = model.bodies[i];
    if (!moving[i]) {
      b.mass = 0.0;
      b.inertia.setZero();
    }
    SymBody s;
    s.mass = param(b.mass, fmt::format("p.mass[{}]", i));
    for (int k = 0; k < 3; ++k) s.com[k] = param(b.com[k], fmt::format("p.com[{}][{}]", i, k));
    // inertia storage order: xx yy zz xy xz yz
    constexpr int kRow[6] = {0, 1, 2, 0, 0, 1};
    constexpr int kCol[6] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 6; ++k) {
      const double v = 0.5 * (b.inertia(kRow[k], kCol[k]) + b.inertia(kCol[k], kRow[k]));
      const ex e = param(v, fmt::format("p.inertia[{}][{}]", i, k));
      s.inertia[kRow[k]][kCol[k]] = e;
      s.inertia[kCol[k]][kRow[k]] = e;
    }
    bodies.push_back(s);
  }
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& jt = model.joints[j];
    SymJoint s;
    const Eigen::Matrix3d r = rpy_to_matrix(jt.origin_rpy);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) s.rotation[a][b] = constant(r(a, b));
    for (int k = 0; k < 3; ++k) s.xyz[k] = param(jt.origin_xyz[k], fmt::format("p.origin[{}][{}]", j, k));
    for (int k = 0; k < 3; ++k) s.axis[k] = constant(jt.axis[k]);
    joints.push_back(s);
  }
  for (int k = 0; k < 3; ++k) gravity[k] = constant(model.gravity[k]);
}

SymModel SymModel::with_axes_along_z() const {
  SymModel r = *this;
  const Model& model = *model_;
  const auto constant = [this](double v) { return this->constant(v); };
  const auto to_double = [](const ex& e) { return GiNaC::ex_to<GiNaC::numeric>(e).to_double(); };
  // each body's turn Q: x_old = Q x_new (the identity for the root and fixed joints)
  std::vector<Eigen::Matrix3d> turn(model.bodies.size(), Eigen::Matrix3d::Identity());
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    if (model.joints[j].coordinate < 0) continue;
    const sym::Vec3& a = joints[j].axis;
    turn[static_cast<std::size_t>(model.joints[j].child)] = turn_z_to(Eigen::Vector3d(to_double(a[0]), to_double(a[1]), to_double(a[2])));
  }
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    const Eigen::Matrix3d& qp = turn[static_cast<std::size_t>(joint.parent)];
    const Eigen::Matrix3d& qc = turn[static_cast<std::size_t>(joint.child)];
    Eigen::Matrix3d rot;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) rot(a, b) = to_double(joints[j].rotation[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)]);
    const Eigen::Matrix3d turned = qp.transpose() * rot * qc;
    SymJoint& sj = r.joints[j];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) sj.rotation[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = constant(turned(a, b));
    sj.xyz = transposed_times(qp, joints[j].xyz, constant);
    if (joint.coordinate >= 0) sj.axis = {ex(0), ex(0), ex(1)};
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Eigen::Matrix3d& qb = turn[b];
    SymBody& body = r.bodies[b];
    body.com = transposed_times(qb, bodies[b].com, constant);
    // Q^T I Q, symmetric by construction
    sym::Mat3 iq;
    for (std::size_t row = 0; row < 3; ++row) iq[row] = transposed_times(qb, bodies[b].inertia[row], constant);  // (I Q)^T rows
    for (std::size_t row = 0; row < 3; ++row) {
      const sym::Vec3 column{iq[0][row], iq[1][row], iq[2][row]};
      body.inertia[row] = transposed_times(qb, column, constant);
    }
  }
  return r;
}

}  // namespace mbgen
