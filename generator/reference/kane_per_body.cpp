#include "kane_per_body.hpp"

namespace mbgen {

using GiNaC::ex;
using sym::operator+;
using sym::operator-;
using sym::operator*;
using sym::Mat3;
using sym::Vec3;

namespace {

bool is_massless(const SymBody& b) {
  if (!b.mass.is_zero()) return false;
  for (const Vec3& row : b.inertia)
    for (const ex& e : row)
      if (!e.is_zero()) return false;
  return true;
}

ex sum(std::vector<ex>& terms) {
  const ex s = GiNaC::add(terms);
  terms.clear();
  return s;
}

}  // namespace

Kane kane_equations_per_body(const SymModel& sm, const Kinematics& kin, const PartialVelocities& pv, Program& program) {
  const Model& model = sm.model();
  const auto n = static_cast<std::size_t>(sm.dof());
  // terms of each entry, collected over the bodies and summed once
  std::vector<std::vector<ex>> ta(n * n), tb(n * n), tc(n * n), tf(n);

  for (std::size_t k = 0; k < model.bodies.size(); ++k) {
    const SymBody& body = sm.bodies[k];
    if (is_massless(body)) continue;
    const std::vector<PathCoordinate> path = path_coordinates(model, static_cast<int>(k));
    if (path.empty()) continue;
    const ex& m = body.mass;
    const Mat3 inertia = world_inertia(kin.pose[k].rotation, body.inertia, program);
    const Vec3& w = kin.velocity[k].angular;
    const Vec3 weight = program.let(m * sm.gravity);

    // per coordinate j: I omega_{k,j}, I omegad_{k,j}, Omega_k I omega_{k,j}
    std::vector<Vec3> iw(n), iwd(n), gyro(n);
    for (const PathCoordinate& pj : path) {
      if (!pj.revolute) continue;
      iw[pj.coordinate] = program.let(sym::mul(inertia, pv.omega[k][pj.coordinate]));
      iwd[pj.coordinate] = program.let(sym::mul(inertia, pv.omega_dot[k][pj.coordinate]));
      gyro[pj.coordinate] = program.let(sym::cross(w, iw[pj.coordinate]));
    }
    for (const PathCoordinate& pi : path) {
      const std::size_t i = pi.coordinate;
      const Vec3& vi = pv.v[k][i];
      const Vec3& oi = pv.omega[k][i];
      tf[i].push_back(sym::dot(vi, weight));
      for (const PathCoordinate& pj : path) {
        const std::size_t j = pj.coordinate;
        const bool rotational = pi.revolute && pj.revolute;
        if (i <= j) {
          ta[i * n + j].push_back(m * program.let(sym::dot(vi, pv.v[k][j])));  // m symbolic: no sum in a product
          if (rotational) ta[i * n + j].push_back(sym::dot(oi, iw[j]));
        }
        tb[i * n + j].push_back(m * program.let(sym::dot(vi, pv.v_dot[k][j])));
        if (rotational) {
          tb[i * n + j].push_back(sym::dot(oi, iwd[j]));
          tc[i * n + j].push_back(sym::dot(oi, gyro[j]));
        }
      }
    }
  }

  Kane kane = zero_kane(sm.dof());
  for (std::size_t i = 0; i < n; ++i) {
    kane.f[i] = program.let(sum(tf[i]));
    for (std::size_t j = 0; j < n; ++j) {
      if (i <= j) kane.a[i * n + j] = kane.a[j * n + i] = program.let(sum(ta[i * n + j]));
      kane.b[i * n + j] = program.let(sum(tb[i * n + j]));
      kane.c[i * n + j] = program.let(sum(tc[i * n + j]));
    }
  }
  return kane;
}

}  // namespace mbgen
