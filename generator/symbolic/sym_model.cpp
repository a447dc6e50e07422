#include "sym_model.hpp"

#include "model_io.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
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

}  // namespace mbgen
