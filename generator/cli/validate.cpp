// `mbgen validate MODEL`: load, validate and summarise a model file.
#include "cli.hpp"

#include "mimic.hpp"
#include "model_io.hpp"

#include <mbgen/rnea.hpp>

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

namespace mbgen::cli {

namespace {

struct ValidateOptions {
  std::string model;
  std::string subject;
  std::vector<double> gravity;
  std::string inertia = "strict";
  double snap_angles = 0.0;
};

const char* type_name(JointType t) {
  switch (t) {
    case JointType::kRevolute: return "revolute";
    case JointType::kPrismatic: return "prismatic";
    case JointType::kFixed: return "fixed";
  }
  return "?";
}

void print_summary(const Model& m) {
  std::cout << fmt::format("model {} ({}): valid\n", m.name, m.source_path);
  std::cout << fmt::format("bodies: {}\n", m.bodies.size());
  for (const Body& b : m.bodies)
    std::cout << fmt::format("  {:<16} mass {:.6g} kg, com [{:.6g}, {:.6g}, {:.6g}] m\n", b.name, b.mass, b.com.x(),
                             b.com.y(), b.com.z());
  std::cout << fmt::format("joints: {}\n", m.joints.size());
  for (const Joint& j : m.joints)
    std::cout << fmt::format("  {:<16} {:<9} {} -> {}\n", j.name, type_name(j.type),
                             m.bodies[static_cast<std::size_t>(j.parent)].name,
                             m.bodies[static_cast<std::size_t>(j.child)].name);
  if (m.mimics.empty()) {
    std::cout << fmt::format("coordinates: {}\n", m.dof());
    for (int k = 0; k < m.dof(); ++k)
      std::cout << fmt::format("  q[{}] {}\n", k, m.coordinate_joint(k).name);
  } else {
    // the independent coordinates: those of generate's functions
    const MimicReduction r = mimic_reduction(m);
    std::cout << fmt::format("coordinates: {} (and {} mimic joint{})\n", r.dof(), m.mimics.size(),
                             m.mimics.size() == 1 ? "" : "s");
    for (int k = 0; k < r.dof(); ++k)
      std::cout << fmt::format("  q[{}] {}\n", k, m.coordinate_joint(r.independent[static_cast<std::size_t>(k)]).name);
    std::cout << fmt::format("mimic joints: {}\n", m.mimics.size());
    for (const Mimic& mimic : m.mimics) {
      const auto k = static_cast<std::size_t>(m.joints[static_cast<std::size_t>(mimic.joint)].coordinate);
      std::cout << fmt::format("  {} (mimic): {} * q[{}] {}\n", mimic_relation(m, mimic), r.factor[k], r.source[k],
                               plus_offset(r.offset[k]));
    }
  }
  std::cout << fmt::format("gravity: [{:.6g}, {:.6g}, {:.6g}] m/s^2\n", m.gravity.x(), m.gravity.y(), m.gravity.z());
  std::cout << fmt::format("total mass: {:.10g} kg\n", m.total_mass());
  const Eigen::Vector3d com = whole_body_com(m, body_poses(m, Eigen::VectorXd::Zero(m.dof())));
  std::cout << fmt::format("whole-body com at q = 0: [{:.6g}, {:.6g}, {:.6g}] m\n", com.x(), com.y(), com.z());
}

}  // namespace

void add_inertia_option(CLI::App& cmd, std::string& inertia) {
  cmd.add_option("--inertia", inertia,
                 "strict (default): an inertia tensor no rigid body can have, on a body that moves, is an error "
                 "(all such bodies are listed); lenient: accepted with a warning each, if the mass matrix stays "
                 "positive definite")
      ->check(CLI::IsMember({"strict", "lenient"}));
}

void add_snap_angles_option(CLI::App& cmd, double& tolerance) {
  cmd.add_option("--snap-angles", tolerance,
                 "set joint-origin rpy angles within TOL rad of a multiple of 90 deg to it (vendor files write "
                 "1.5708 for pi/2, which costs the rotations their zeros); off by default")
      ->check(CLI::Range(0.0, 0.1));
}

void apply_snap_angles(double tolerance, LoadOptions& load) {
  load.snap_angles = tolerance;
  load.note = [](const std::string& line) { std::cerr << "mbgen: note: " << line << "\n"; };
}

ValidationOptions validation_options(const std::string& inertia) {
  ValidationOptions v;
  v.inertia = inertia == "lenient" ? InertiaPolicy::kLenient : InertiaPolicy::kStrict;
  v.warning = [](const std::string& line) { std::cerr << "mbgen: warning: " << line << "\n"; };
  return v;
}

Eigen::Vector3d finite_gravity(const std::vector<double>& g) {
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!std::isfinite(g[i]))
      throw ModelError("--gravity", 0, "", fmt::format("component {} is '{}', not a finite number", "XYZ"[i], g[i]));
  return {g[0], g[1], g[2]};
}

void add_validate_command(CLI::App& app, int& result) {
  auto opts = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "Check a model file (YAML or URDF) and print a summary");
  cmd->add_option("MODEL", opts->model, "model file (.yaml, .yml or .urdf)")->required();
  cmd->add_option("--subject", opts->subject, "subject to scale a YAML model for (default: the file's)");
  cmd->add_option("--gravity", opts->gravity, "gravity X Y Z in m/s^2, world frame")->expected(3);
  add_inertia_option(*cmd, opts->inertia);
  add_snap_angles_option(*cmd, opts->snap_angles);
  cmd->callback([opts, &result]() {
    LoadOptions load;
    load.subject = opts->subject;
    load.validation = validation_options(opts->inertia);
    apply_snap_angles(opts->snap_angles, load);
    try {
      if (!opts->gravity.empty()) load.gravity = finite_gravity(opts->gravity);
      print_summary(load_model(opts->model, load));
      result = kExitOk;
    } catch (const ModelError& e) {
      std::cerr << "mbgen: error: " << e.what() << "\n";
      result = kExitBadInput;
    }
  });
}

}  // namespace mbgen::cli
