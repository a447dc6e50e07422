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

// A number for every coordinate, or a map by name setting the named ones; into v.
void read_into(const YamlReader& r, const YAML::Node& node, const Model& model, const std::string& element,
               const Eigen::VectorXd& scale, Eigen::VectorXd& v) {
  if (!node) return;
  if (node.IsScalar()) {
    v = Eigen::VectorXd::Constant(model.dof(), r.number(node, element, "value")).cwiseProduct(scale);
    return;
  }
  r.check_name_map(node, element);
  const std::vector<std::string> names = model.coordinate_names();
  for (const auto& entry : node) {
    const std::string name = entry.first.as<std::string>();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) r.fail(entry.first, element, fmt::format("'{}' is not a coordinate of the model", name));
    const auto k = it - names.begin();
    v[k] = r.number(entry.second, element + "." + name, "value") * scale[k];
  }
}

// q (SI) or q_deg (degrees for hinges, metres for slides), and qd (SI), set
// into q and qd where the node names them
void read_state_into(const YamlReader& r, const YAML::Node& node, const Model& model, const std::string& element,
                     Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  if (!node) return;
  const int n = model.dof();
  r.check_map(node, element, {"q", "q_deg", "qd"});
  if (node["q"] && node["q_deg"]) r.fail(node["q_deg"], element, "give q or q_deg, not both");
  Eigen::VectorXd deg = Eigen::VectorXd::Ones(n);
  for (int k = 0; k < n; ++k)
    if (model.coordinate_joint(k).type == JointType::kRevolute)
      deg[k] = kDegree;
  read_into(r, node["q"], model, element + ".q", Eigen::VectorXd::Ones(n), q);
  read_into(r, node["q_deg"], model, element + ".q_deg", deg, q);
  read_into(r, node["qd"], model, element + ".qd", Eigen::VectorXd::Ones(n), qd);
}

YAML::Node load_study(const std::string& model_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(model_path);
  } catch (const YAML::Exception& e) {
    throw ModelError(model_path, e.mark.line + 1, "", e.msg);
  }
  const YAML::Node study = root["studies"] ? root["studies"]["chinup"] : YAML::Node();
  if (!study) throw ModelError(model_path, 0, "studies.chinup", "missing: the chin-up boundary conditions");
  YamlReader(model_path).check_map(study, "studies.chinup", {"t1", "t2", "initial", "final", "presets", "default_preset"});
  return study;
}

// the presets in file order, each checked to be a map of at most `final`
std::vector<std::string> presets_of(const YamlReader& r, const YAML::Node& study) {
  std::vector<std::string> names;
  const YAML::Node presets = study["presets"];
  if (!presets) {
    if (study["default_preset"]) r.fail(study["default_preset"], "studies.chinup.default_preset", "there are no presets");
    return names;
  }
  r.check_name_map(presets, "studies.chinup.presets");
  for (const auto& entry : presets) {
    const std::string name = entry.first.as<std::string>();
    r.check_map(entry.second, "studies.chinup.presets." + name, {"final"});
    names.push_back(name);
  }
  if (names.empty()) r.fail(presets, "studies.chinup.presets", "empty: give at least one preset or none at all");
  return names;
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

}  // namespace

std::vector<std::string> preset_names(const std::string& model_path) {
  return presets_of(YamlReader(model_path), load_study(model_path));
}

Boundary read_boundary(const std::string& model_path, const Model& model, const std::string& preset) {
  const YamlReader r(model_path);
  const YAML::Node study = load_study(model_path);
  Boundary b;
  b.t1 = r.optional_real(study, "t1", "studies.chinup").value_or(0.0);
  b.t2 = r.optional_real(study, "t2", "studies.chinup").value_or(2.0);
  if (!(b.t2 > b.t1)) r.fail(study["t2"], "studies.chinup.t2", "must be later than t1");
  const int n = model.dof();
  b.q1 = b.qd1 = b.q2 = b.qd2 = Eigen::VectorXd::Zero(n);
  read_state_into(r, study["initial"], model, "studies.chinup.initial", b.q1, b.qd1);
  read_state_into(r, study["final"], model, "studies.chinup.final", b.q2, b.qd2);

  // the preset: the one asked for, default_preset, or the only one
  const std::vector<std::string> names = presets_of(r, study);
  std::string chosen = preset;
  if (chosen.empty() && study["default_preset"]) {
    chosen = r.text(study, "default_preset", "studies.chinup");
    if (std::find(names.begin(), names.end(), chosen) == names.end())
      r.fail(study["default_preset"], "studies.chinup.default_preset", fmt::format("no preset '{}'", chosen));
  }
  if (chosen.empty() && names.size() > 1)
    r.fail(study["presets"], "studies.chinup", "several presets: name one in default_preset");
  if (chosen.empty() && names.size() == 1) chosen = names.front();
  if (chosen.empty()) return b;
  if (std::find(names.begin(), names.end(), chosen) == names.end())
    throw std::invalid_argument(fmt::format("{}: studies.chinup: no preset '{}'", model_path, chosen));
  read_state_into(r, study["presets"][chosen]["final"], model, "studies.chinup.presets." + chosen + ".final", b.q2,
                  b.qd2);
  return b;
}

SectionalPlan plan(const Boundary& b) {
  const Eigen::Index n = b.q1.size();
  Eigen::VectorXd x1(2 * n), x2(2 * n);
  x1 << b.q1, b.qd1;
  x2 << b.q2, b.qd2;
  const LqPlan single(b.t1, b.t2, x1, x2);

  // knots: t1, the via points, t2; unset via positions from the single segment
  std::vector<double> times{b.t1};
  std::vector<Eigen::VectorXd> positions{b.q1};
  for (const Via& v : b.via) {
    if (!(v.t > times.back() && v.t < b.t2))
      throw std::invalid_argument(fmt::format("chinup: via time {} is not after {} and before t2 = {}", v.t,
                                              times.back(), b.t2));
    if (static_cast<Eigen::Index>(v.q.size()) != n || static_cast<Eigen::Index>(v.qd.size()) != n)
      throw std::invalid_argument(fmt::format("chinup: the via point at {} s does not have {} coordinates", v.t, n));
    Eigen::VectorXd q = single.q(v.t);
    for (Eigen::Index i = 0; i < n; ++i)
      if (v.q[static_cast<std::size_t>(i)]) q[i] = *v.q[static_cast<std::size_t>(i)];
    times.push_back(v.t);
    positions.push_back(q);
  }
  times.push_back(b.t2);
  positions.push_back(b.q2);

  // knot velocities, one coordinate at a time (R = I makes the cost separable)
  const std::size_t nk = times.size();
  std::vector<std::optional<Eigen::VectorXd>> velocities(nk, Eigen::VectorXd(n));
  velocities.front() = b.qd1;
  velocities.back() = b.qd2;
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<Eigen::VectorXd> qi(nk, Eigen::VectorXd(1));
    std::vector<std::optional<Eigen::VectorXd>> vi(nk);
    for (std::size_t k = 0; k < nk; ++k) {
      qi[k][0] = positions[k][i];
      std::optional<double> given;
      if (k == 0) {
        given = b.qd1[i];
      } else if (k + 1 == nk) {
        given = b.qd2[i];
      } else {
        given = b.via[k - 1].qd[static_cast<std::size_t>(i)];
      }
      if (given) vi[k] = Eigen::VectorXd::Constant(1, *given);
    }
    const SectionalPlan coordinate(times, qi, vi);
    for (std::size_t k = 1; k + 1 < nk; ++k) (*velocities[k])[i] = coordinate.knot_velocities()[k][0];
  }
  return SectionalPlan(times, positions, velocities);
}

Result run(const Model& model, const Boundary& b, int samples) {
  if (samples < 2) throw std::invalid_argument(fmt::format("chinup: need at least 2 samples, got {}", samples));
  check_topology(model);
  const auto params = parameters_from_model<dyn::Parameters>(model);
  Result result;
  Trajectory& tr = result.trajectory;
  const int n = model.dof();
  tr.t.resize(samples + 1);
  for (Eigen::MatrixXd* m : {&tr.q, &tr.qd, &tr.qdd, &tr.tau, &tr.power}) m->resize(samples + 1, n);
  const SectionalPlan p = plan(b);
  for (int k = 0; k <= samples; ++k) {
    const double t = k == samples ? b.t2 : b.t1 + (b.t2 - b.t1) * k / samples;
    tr.t[k] = t;
    tr.q.row(k) = p.q(t).transpose();
    tr.qd.row(k) = p.qd(t).transpose();
    tr.qdd.row(k) = p.qdd(t).transpose();
    tr.tau.row(k) = dyn::inverse_dynamics(tr.q.row(k), tr.qd.row(k), tr.qdd.row(k), params).transpose();  // rows, no copies
  }
  tr.power = joint_powers(tr.tau, tr.qd);
  result.energies.absolute = absolute_work(tr.t, tr.tau, tr.qd);
  result.energies.positive = positive_work(tr.t, tr.tau, tr.qd);
  result.energies.lq_cost = p.cost();
  result.energies.delta_u = potential_energy(model, b.q2) - potential_energy(model, b.q1);
  return result;
}

Energies energies(const Model& model, const Boundary& b, int samples) { return run(model, b, samples).energies; }

}  // namespace mbgen::chinup
