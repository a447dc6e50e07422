#include "chinup_study.hpp"

#include "model_io.hpp"
#include "yaml_reader.hpp"

#include <mbgen/energy.hpp>
#include <mbgen/lq_planner.hpp>
#include <mbgen/parameters.hpp>
#include <mbgen/rnea.hpp>

#include "chinup14_sym.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mbgen::chinup {

namespace dyn = mbgen::models::chinup14_sym;

namespace {

constexpr double kDegree = M_PI / 180.0;

// One boundary vector: a number for every coordinate, or a map by name.
Eigen::VectorXd read_vector(const YamlReader& r, const YAML::Node& node, const Model& model, const std::string& element,
                            const Eigen::VectorXd& scale) {
  const int n = model.dof();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  if (!node) return v;
  if (node.IsScalar()) return Eigen::VectorXd::Constant(n, r.number(node, element, "value")).cwiseProduct(scale);
  r.check_name_map(node, element);
  const std::vector<std::string> names = model.coordinate_names();
  for (const auto& entry : node) {
    const std::string name = entry.first.as<std::string>();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) r.fail(entry.first, element, fmt::format("'{}' is not a coordinate of the model", name));
    const auto k = it - names.begin();
    v[k] = r.number(entry.second, element + "." + name, "value") * scale[k];
  }
  return v;
}

// q (SI) or q_deg (degrees for hinges, metres for slides), and qd (SI)
void read_state(const YamlReader& r, const YAML::Node& node, const Model& model, const std::string& element,
                Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  const int n = model.dof();
  q = Eigen::VectorXd::Zero(n);
  qd = Eigen::VectorXd::Zero(n);
  if (!node) return;
  r.check_map(node, element, {"q", "q_deg", "qd"});
  if (node["q"] && node["q_deg"]) r.fail(node["q_deg"], element, "give q or q_deg, not both");
  Eigen::VectorXd deg = Eigen::VectorXd::Ones(n);
  for (int k = 0; k < n; ++k)
    if (model.joints[static_cast<std::size_t>(model.coordinates[static_cast<std::size_t>(k)])].type == JointType::kRevolute)
      deg[k] = kDegree;
  if (node["q"]) q = read_vector(r, node["q"], model, element + ".q", Eigen::VectorXd::Ones(n));
  if (node["q_deg"]) q = read_vector(r, node["q_deg"], model, element + ".q_deg", deg);
  qd = read_vector(r, node["qd"], model, element + ".qd", Eigen::VectorXd::Ones(n));
}

void check_topology(const Model& model) {
  const std::vector<std::string> names = model.coordinate_names();
  bool same = model.dof() == dyn::kDof && static_cast<int>(model.bodies.size()) == dyn::kBodies;
  for (std::size_t k = 0; same && k < names.size(); ++k) same = names[k] == dyn::kJointNames[k];
  if (!same)
    throw ModelError(model.source_path, 0, "chinup",
                     "the model does not have the topology of the built-in chinup14 dynamics "
                     "(14 coordinates bar_x ... ankle_r, 15 bodies)");
}

template <class F>
void for_each_sample(const Boundary& b, int samples, F f) {
  if (samples < 2) throw std::invalid_argument(fmt::format("chinup: need at least 2 samples, got {}", samples));
  const int n = static_cast<int>(b.q1.size());
  Eigen::VectorXd x1(2 * n), x2(2 * n);
  x1 << b.q1, b.qd1;
  x2 << b.q2, b.qd2;
  const LqPlan plan(b.t1, b.t2, x1, x2);
  for (int k = 0; k <= samples; ++k) {
    const double t = k == samples ? b.t2 : b.t1 + (b.t2 - b.t1) * k / samples;
    f(k, t, plan);
  }
}

}  // namespace

Boundary read_boundary(const std::string& model_path, const Model& model) {
  const YamlReader r(model_path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(model_path);
  } catch (const YAML::Exception& e) {
    throw ModelError(model_path, e.mark.line + 1, "", e.msg);
  }
  const YAML::Node study = root["studies"] ? root["studies"]["chinup"] : YAML::Node();
  if (!study) throw ModelError(model_path, 0, "studies.chinup", "missing: the chin-up boundary conditions");
  r.check_map(study, "studies.chinup", {"t1", "t2", "initial", "final"});
  Boundary b;
  b.t1 = r.optional_real(study, "t1", "studies.chinup").value_or(0.0);
  b.t2 = r.optional_real(study, "t2", "studies.chinup").value_or(2.0);
  if (!(b.t2 > b.t1)) r.fail(study["t2"], "studies.chinup.t2", "must be later than t1");
  read_state(r, study["initial"], model, "studies.chinup.initial", b.q1, b.qd1);
  read_state(r, study["final"], model, "studies.chinup.final", b.q2, b.qd2);
  return b;
}

Result run(const Model& model, const Boundary& b, int samples) {
  check_topology(model);
  const auto p = parameters_from_model<dyn::Parameters>(model);
  Result result;
  Trajectory& tr = result.trajectory;
  const int n = model.dof();
  tr.t.resize(samples + 1);
  for (Eigen::MatrixXd* m : {&tr.q, &tr.qd, &tr.qdd, &tr.tau, &tr.power}) m->resize(samples + 1, n);
  double lq_cost = 0.0;
  for_each_sample(b, samples, [&](int k, double t, const LqPlan& plan) {
    tr.t[k] = t;
    tr.q.row(k) = plan.q(t).transpose();
    tr.qd.row(k) = plan.qd(t).transpose();
    tr.qdd.row(k) = plan.qdd(t).transpose();
    tr.tau.row(k) = dyn::inverse_dynamics(tr.q.row(k), tr.qd.row(k), tr.qdd.row(k), p).transpose();  // rows, no copies
    lq_cost = plan.cost();
  });
  tr.power = joint_powers(tr.tau, tr.qd);
  result.energies.absolute = absolute_work(tr.t, tr.tau, tr.qd);
  result.energies.positive = positive_work(tr.t, tr.tau, tr.qd);
  result.energies.lq_cost = lq_cost;
  result.energies.delta_u = potential_energy(model, b.q2) - potential_energy(model, b.q1);
  return result;
}

Energies energies(const Model& model, const Boundary& b, int samples) { return run(model, b, samples).energies; }

}  // namespace mbgen::chinup
