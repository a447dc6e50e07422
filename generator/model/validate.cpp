// Physical and structural checks on a Model (the contract of mbgen::Model).
#include "model_builder.hpp"

#include <fmt/format.h>

#include <mbgen/rnea.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <unordered_set>
#include <utility>

namespace mbgen {

namespace {

// Relative tolerances, each against the scale of the quantity checked:
// symmetry and the triangle inequality are met exactly by construction and
// only suffer from rounding of printed values (URDF files carry ~9 digits).
constexpr double kSymmetryTol = 1e-9;
constexpr double kTriangleTol = 1e-6;
constexpr double kUnitAxisTol = 1e-9;

bool finite_and_sane(double v) { return std::isfinite(v) && std::abs(v) <= kMaxAbsValue; }

template <typename Derived>
bool all_sane(const Eigen::MatrixBase<Derived>& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i)
    if (!finite_and_sane(m.derived().data()[i])) return false;
  return true;
}

const char* kValueRule = "must be finite and at most 1e9 in magnitude";

// What is wrong with a moving body's inertia tensor, or nothing. A zero tensor with a
// positive mass is a point mass: valid on a body welded to its parent (a fixed child),
// which adds only mass and first moment to the rigid body it is welded to.
std::optional<std::string> inertia_problem(const Body& b, bool fixed_child) {
  const Eigen::Matrix3d& inertia = b.inertia;
  const double scale = inertia.cwiseAbs().maxCoeff();
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > kSymmetryTol * scale)
    return "inertia tensor is not symmetric";
  if (b.mass == 0.0) {
    if (scale != 0.0) return "zero mass with a nonzero inertia tensor";
    return std::nullopt;
  }
  if (scale == 0.0) {
    if (fixed_child) return std::nullopt;
    return "inertia tensor is zero although the mass is positive (a point mass is accepted on a body welded "
           "to its parent by a fixed joint)";
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (inertia + inertia.transpose()),
                                                     Eigen::EigenvaluesOnly);
  const Eigen::Vector3d p = eig.eigenvalues();  // ascending
  if (!(p(0) > 0.0))
    return fmt::format("inertia tensor is not positive definite (principal moments {:g}, {:g}, {:g})", p(0), p(1),
                       p(2));
  if (p(0) + p(1) < p(2) * (1.0 - kTriangleTol))
    return fmt::format("principal moments {:g}, {:g}, {:g} violate the triangle inequality "
                       "(the two smaller must sum to at least the largest)",
                       p(0), p(1), p(2));
  return std::nullopt;
}

// With tensors accepted that no rigid body has, M(q) can lose definiteness. It is
// checked by an L L^T factorisation at q = 0 and at 16 seeded configurations
// (hinges in [-pi, pi], slides in [-1, 1] m): a model that fails is refused; one that
// passes may still have configurations where M is not positive definite, and there the
// generated forward_dynamics returns NaN (mbgen::forward_dynamics reports a status).
void check_mass_matrix_definite(const Model& model, const std::string& file) {
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int sample = 0; sample <= 16; ++sample) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
    if (sample > 0)
      for (int k = 0; k < model.dof(); ++k)
        q[k] = unit(rng) * (model.coordinate_joint(k).type == JointType::kRevolute ? M_PI : 1.0);
    const Eigen::MatrixXd m = mass_matrix(model, q);
    const Eigen::LLT<Eigen::MatrixXd> llt(m);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m, Eigen::EigenvaluesOnly);
    const double largest = eig.eigenvalues().cwiseAbs().maxCoeff();
    if (llt.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 1e-12 * largest))
      throw ModelError(file, 0, "",
                       fmt::format("with the inertia tensors accepted by --inertia lenient the mass matrix is not "
                                   "positive definite (smallest eigenvalue {:g} of largest {:g} at q = [{:.4g}]): "
                                   "correct the tensors listed above",
                                   eig.eigenvalues().minCoeff(), largest, fmt::join(q, ", ")));
  }
}

void check_structure(const Model& model, const SourceMap& src) {
  const std::string& file = src.file;
  if (model.bodies.empty()) throw ModelError(file, 0, "", "the model has no bodies");
  if (model.bodies.size() > kMaxBodies)
    throw ModelError(file, 0, "", fmt::format("too many bodies (limit {})", kMaxBodies));
  if (model.joints.size() + 1 != model.bodies.size())
    throw ModelError(file, 0, "", "every body but the root must be the child of exactly one joint");
  if (model.bodies[0].parent_joint != -1)
    throw ModelError(file, src.body_line(0), src.body_element(model.bodies[0].name),
                     "the root (bodies[0]) must have no parent joint");
  std::unordered_set<std::string> names;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const std::string& n = model.bodies[i].name;
    if (n.empty()) throw ModelError(file, src.body_line(i), src.body_word, "missing or empty name");
    if (!names.insert(n).second)
      throw ModelError(file, src.body_line(i), src.body_element(n), "duplicate name");
  }
  names.clear();
  const int nb = static_cast<int>(model.bodies.size());
  std::vector<bool> placed(model.bodies.size(), false);
  placed[0] = true;
  for (std::size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& j = model.joints[k];
    const int line = src.joint_line(k);
    const std::string el = SourceMap::joint_element(j.name);
    if (j.name.empty()) throw ModelError(file, line, "joint", "missing or empty name");
    if (!names.insert(j.name).second) throw ModelError(file, line, el, "duplicate name");
    if (j.parent < 0 || j.parent >= nb || j.child < 0 || j.child >= nb)
      throw ModelError(file, line, el, "parent or child index out of range");
    if (!placed[static_cast<std::size_t>(j.parent)])
      throw ModelError(file, line, el, "joints are not in topological order (parent not yet placed)");
    if (placed[static_cast<std::size_t>(j.child)])
      throw ModelError(file, line, el, "child is the root or the child of another joint");
    if (model.bodies[static_cast<std::size_t>(j.child)].parent_joint != static_cast<int>(k))
      throw ModelError(file, line, el, "child's parent_joint does not point back to this joint");
    placed[static_cast<std::size_t>(j.child)] = true;
  }
  std::vector<int> seen(model.joints.size(), -1);
  for (std::size_t q = 0; q < model.coordinates.size(); ++q) {
    const int j = model.coordinates[q];
    if (j < 0 || j >= static_cast<int>(model.joints.size()))
      throw ModelError(file, 0, "coordinates", fmt::format("q[{}] names no joint", q));
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    if (joint.type == JointType::kFixed || joint.coordinate != static_cast<int>(q) ||
        seen[static_cast<std::size_t>(j)] != -1)
      throw ModelError(file, src.joint_line(static_cast<std::size_t>(j)), SourceMap::joint_element(joint.name),
                       fmt::format("inconsistent generalized coordinate q[{}]", q));
    seen[static_cast<std::size_t>(j)] = static_cast<int>(q);
  }
  for (std::size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& j = model.joints[k];
    if ((j.type == JointType::kFixed) != (seen[k] == -1) || (j.type == JointType::kFixed && j.coordinate != -1))
      throw ModelError(file, src.joint_line(k), SourceMap::joint_element(j.name),
                       "every movable joint needs exactly one coordinate, a fixed joint none");
  }
}

void check_physics(const Model& model, const SourceMap& src, const ValidationOptions& options) {
  const std::string& file = src.file;
  if (!all_sane(model.gravity)) throw ModelError(file, 0, "gravity", kValueRule);
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const int line = src.body_line(i);
    const std::string el = src.body_element(b.name);
    if (!finite_and_sane(b.mass) || !all_sane(b.com) || !all_sane(b.inertia))
      throw ModelError(file, line, el, std::string("mass, centre of mass and inertia ") + kValueRule);
    if (b.mass < 0.0) throw ModelError(file, line, el, fmt::format("negative mass {:g} kg", b.mass));
  }

  // inertia tensors of the bodies that move, every problem listed at once
  const std::vector<bool> moving = moving_body_mask(model);
  std::vector<std::pair<std::size_t, std::string>> problems;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    if (!moving[i]) continue;
    const Body& b = model.bodies[i];
    const bool fixed_child = model.joints[static_cast<std::size_t>(b.parent_joint)].type == JointType::kFixed;
    if (std::optional<std::string> p = inertia_problem(b, fixed_child)) problems.emplace_back(i, *p);
  }
  const auto where = [&](const std::pair<std::size_t, std::string>& p) {
    return std::string(ModelError(file, src.body_line(p.first), src.body_element(model.bodies[p.first].name), p.second).what());
  };
  if (!problems.empty() && options.inertia == InertiaPolicy::kStrict) {
    const std::pair<std::size_t, std::string>& first = problems.front();
    std::string message = first.second;
    if (problems.size() > 1) {
      message += fmt::format("\n{} bodies in all have inertia tensors that no rigid body can have:", problems.size());
      for (const auto& p : problems) message += "\n  " + where(p);
    }
    message += "\n(--inertia lenient accepts them with a warning each, if the mass matrix stays positive definite)";
    throw ModelError(file, src.body_line(first.first), src.body_element(model.bodies[first.first].name), message);
  }
  for (const auto& p : problems)
    if (options.warning) options.warning(where(p) + " (accepted: --inertia lenient)");
  for (std::size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& j = model.joints[k];
    const int line = src.joint_line(k);
    const std::string el = SourceMap::joint_element(j.name);
    if (!all_sane(j.origin_xyz) || !all_sane(j.origin_rpy) || !all_sane(j.axis))
      throw ModelError(file, line, el, std::string("origin and axis ") + kValueRule);
    if (j.type != JointType::kFixed && std::abs(j.axis.norm() - 1.0) > kUnitAxisTol)
      throw ModelError(file, line, el,
                       j.axis.norm() == 0.0 ? "zero-length axis" : "axis is not a unit vector");
  }

  // a movable joint carrying no mass at all makes the mass matrix singular
  std::vector<double> subtree_mass(model.bodies.size());
  for (std::size_t i = 0; i < model.bodies.size(); ++i) subtree_mass[i] = model.bodies[i].mass;
  for (std::size_t k = model.joints.size(); k-- > 0;) {
    const Joint& j = model.joints[k];
    subtree_mass[static_cast<std::size_t>(j.parent)] += subtree_mass[static_cast<std::size_t>(j.child)];
  }
  for (std::size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& j = model.joints[k];
    const std::size_t c = static_cast<std::size_t>(j.child);
    if (j.type != JointType::kFixed && subtree_mass[c] == 0.0)
      throw ModelError(file, src.body_line(c), src.body_element(model.bodies[c].name),
                       fmt::format("zero mass behind movable joint '{}' (nothing it carries has mass, "
                                   "so the mass matrix is singular)",
                                   j.name));
  }
  if (!problems.empty()) check_mass_matrix_definite(model, file);
}

}  // namespace

void validate_model(const Model& model, const SourceMap& source, const ValidationOptions& options) {
  check_structure(model, source);
  check_physics(model, source, options);
}

void validate_model(const Model& model, const ValidationOptions& options) {
  SourceMap source;
  source.file = model.source_path.empty() ? model.name : model.source_path;
  validate_model(model, source, options);
}

std::vector<bool> moving_body_mask(const Model& model) {
  std::vector<bool> moves(model.bodies.size(), false);
  // joints come parents first: a body moves if its joint is movable or its parent moves
  for (const Joint& joint : model.joints)
    moves[static_cast<std::size_t>(joint.child)] =
        joint.type != JointType::kFixed || moves[static_cast<std::size_t>(joint.parent)];
  return moves;
}

}  // namespace mbgen
