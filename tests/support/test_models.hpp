// Test helpers: Model objects built directly in C++ with seeded random
// parameters (the loaders are tested on their own), shared by the tests and
// the benchmarks.
#pragma once

#include <mbgen/model.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <cstddef>
#include <random>
#include <string>

namespace mbgen::test {

/// Uniform doubles in [lo, hi] from a seeded engine.
class Rng {
 public:
  explicit Rng(unsigned seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  int index(int n) { return std::uniform_int_distribution<int>(0, n - 1)(engine_); }
  Eigen::VectorXd vector(int n, double lo, double hi) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = uniform(lo, hi);
    return v;
  }
  Eigen::Vector3d unit_vector() {
    Eigen::Vector3d v;
    do {
      v = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    } while (v.norm() < 0.2 || v.norm() > 1.0);
    return v.normalized();
  }
  Eigen::Matrix3d rotation() {
    return Eigen::AngleAxisd(uniform(-3.1, 3.1), unit_vector()).toRotationMatrix();
  }

 private:
  std::mt19937 engine_;
};

/// A physical inertia about the CoM: a solid box of random edges, randomly
/// rotated, so it is SPD and satisfies the triangle inequality.
inline Eigen::Matrix3d random_inertia(Rng& rng, double mass) {
  const double a = rng.uniform(0.05, 0.5), b = rng.uniform(0.05, 0.5), c = rng.uniform(0.05, 0.5);
  const Eigen::Vector3d d = mass / 12.0 * Eigen::Vector3d(b * b + c * c, a * a + c * c, a * a + b * b);
  const Eigen::Matrix3d r = rng.rotation();
  return r * d.asDiagonal() * r.transpose();
}

/// Appends a body carried by a new joint from `parent`; returns the body index.
inline int add_body(mbgen::Model& model, int parent, mbgen::JointType type, const Eigen::Vector3d& xyz,
                    const Eigen::Vector3d& rpy, const Eigen::Vector3d& axis, double mass,
                    const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia) {
  const int body = static_cast<int>(model.bodies.size());
  const int joint = static_cast<int>(model.joints.size());
  mbgen::Body b;
  b.name = "link" + std::to_string(body);
  b.mass = mass;
  b.com = com;
  b.inertia = inertia;
  b.parent_joint = joint;
  model.bodies.push_back(b);
  mbgen::Joint j;
  j.name = "joint" + std::to_string(joint);
  j.type = type;
  j.parent = parent;
  j.child = body;
  j.origin_xyz = xyz;
  j.origin_rpy = rpy;
  j.axis = axis;
  if (type != mbgen::JointType::kFixed) {
    j.coordinate = model.dof();
    model.coordinates.push_back(joint);
  }
  model.joints.push_back(j);
  return body;
}

/// A model holding only the root body.
inline mbgen::Model root_only(const std::string& name) {
  mbgen::Model model;
  model.name = name;
  mbgen::Body root;
  root.name = "base";
  root.mass = 1.0;
  root.inertia = 0.01 * Eigen::Matrix3d::Identity();
  model.bodies.push_back(root);
  return model;
}

/// A random 3D tree: n bodies after the root, each hung from a random earlier
/// body (chain-like when `branching` is 0), with random origins, rpy, axes,
/// masses, CoMs and inertias; a fraction of joints prismatic or fixed.
inline mbgen::Model random_tree(unsigned seed, int n, double branching = 0.4,
                                double prismatic_fraction = 0.25, double fixed_fraction = 0.15) {
  Rng rng(seed);
  mbgen::Model model = root_only("tree" + std::to_string(seed));
  model.gravity = Eigen::Vector3d(rng.uniform(-2, 2), rng.uniform(-2, 2), -9.81);
  for (int i = 0; i < n; ++i) {
    const int last = static_cast<int>(model.bodies.size()) - 1;
    const int parent = rng.uniform(0, 1) < branching ? rng.index(last + 1) : last;
    const double kind = rng.uniform(0, 1);
    const mbgen::JointType type = kind < fixed_fraction ? mbgen::JointType::kFixed
                                  : kind < fixed_fraction + prismatic_fraction
                                      ? mbgen::JointType::kPrismatic
                                      : mbgen::JointType::kRevolute;
    const double mass = rng.uniform(0.2, 3.0);
    add_body(model, parent, type, {rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)},
             {rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), rng.uniform(-3, 3)}, rng.unit_vector(), mass,
             {rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)},
             random_inertia(rng, mass));
  }
  return model;
}

/// A planar chain of n revolute joints about z, links along x, gravity along -y.
inline mbgen::Model planar_chain(unsigned seed, int n) {
  Rng rng(seed);
  mbgen::Model model = root_only("chain" + std::to_string(seed));
  model.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  double length = 0.0;
  for (int i = 0; i < n; ++i) {
    const double mass = rng.uniform(0.5, 2.0);
    const double l = rng.uniform(0.3, 1.0);
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    inertia.diagonal() << 0.01, mass * l * l / 12.0, mass * l * l / 12.0 + 0.01;
    add_body(model, static_cast<int>(model.bodies.size()) - 1, mbgen::JointType::kRevolute,
             {length, 0, 0}, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), mass,
             {rng.uniform(0.1, 0.9) * l, 0, 0}, inertia);
    length = l;
  }
  return model;
}

/// The planar thigh-shank-foot leg of the gait report (Kinematics section,
/// eqs 3-8): three revolute joints about z, each link along its body x axis,
/// the next joint at (l, 0, 0), CoM at mid-length, slender-rod inertia
/// m l^2 / 12 about y and z, gravity along -y (eq 30).
inline mbgen::Model planar_leg() {
  constexpr double kLength[3] = {0.4222, 0.434, 0.2581};  // thigh, shank, foot (m)
  constexpr double kMass[3] = {10.7894, 3.5113, 0.9417};  // kg
  const char* const kName[3] = {"thigh", "shank", "foot"};
  mbgen::Model m;
  m.name = "planar_leg";
  m.bodies.push_back({"pelvis", 0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero(), -1});
  for (int k = 0; k < 3; ++k) {
    mbgen::Body b;
    b.name = kName[k];
    b.mass = kMass[k];
    b.com = Eigen::Vector3d(kLength[k] / 2, 0, 0);
    const double i = kMass[k] * kLength[k] * kLength[k] / 12.0;
    b.inertia = Eigen::Vector3d(0.0, i, i).asDiagonal();
    b.parent_joint = k;
    mbgen::Joint j;
    j.name = k == 0 ? "hip" : k == 1 ? "knee" : "ankle";
    j.type = mbgen::JointType::kRevolute;
    j.parent = k;
    j.child = k + 1;
    j.origin_xyz = k == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(kLength[k - 1], 0, 0);
    j.axis = Eigen::Vector3d::UnitZ();
    j.coordinate = k;
    m.coordinates.push_back(k);
    m.bodies.push_back(b);
    m.joints.push_back(j);
  }
  m.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  return m;
}

}  // namespace mbgen::test
