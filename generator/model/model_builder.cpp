#include "model_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <unordered_map>

namespace mbgen {

namespace {

constexpr int kNone = -1;

bool is_movable(JointType type) { return type != JointType::kFixed; }

// name -> document index, rejecting empty and duplicate names
std::unordered_map<std::string, int> index_names(const RawModel& raw) {
  std::unordered_map<std::string, int> body_index;
  for (std::size_t i = 0; i < raw.bodies.size(); ++i) {
    const RawBody& b = raw.bodies[i];
    if (b.body.name.empty())
      throw ModelError(raw.file, b.line, raw.body_word, "missing or empty name");
    if (!body_index.emplace(b.body.name, static_cast<int>(i)).second) {
      const int first = raw.bodies[static_cast<std::size_t>(body_index[b.body.name])].line;
      throw ModelError(raw.file, b.line, raw.body_word + " '" + b.body.name + "'",
                       fmt::format("duplicate name (first defined on line {})", first));
    }
  }
  std::unordered_map<std::string, int> joint_index;
  for (std::size_t i = 0; i < raw.joints.size(); ++i) {
    const RawJoint& j = raw.joints[i];
    if (j.joint.name.empty()) throw ModelError(raw.file, j.line, "joint", "missing or empty name");
    if (!joint_index.emplace(j.joint.name, static_cast<int>(i)).second) {
      const int first = raw.joints[static_cast<std::size_t>(joint_index[j.joint.name])].line;
      throw ModelError(raw.file, j.line, SourceMap::joint_element(j.joint.name),
                       fmt::format("duplicate name (first defined on line {})", first));
    }
  }
  return body_index;
}

}  // namespace

namespace {

// the chain of one-coordinate joints of a floating or planar joint (MultiDof)
void write_out(const RawJoint& multi, const std::string& file, std::vector<RawJoint>& joints, std::vector<RawBody>& bodies,
               std::vector<std::string>& names) {
  struct Step {
    const char* suffix;
    JointType type;
    Eigen::Vector3d axis;
  };
  std::vector<Step> steps;
  const auto unit = [](int i) { return Eigen::Vector3d::Unit(i); };
  if (multi.multi == MultiDof::kFloating) {
    steps = {{"_tx", JointType::kPrismatic, unit(0)}, {"_ty", JointType::kPrismatic, unit(1)},
             {"_tz", JointType::kPrismatic, unit(2)}, {"_rx", JointType::kRevolute, unit(0)},
             {"_ry", JointType::kRevolute, unit(1)},  {"_rz", JointType::kRevolute, unit(2)}};
  } else {
    const Eigen::Vector3d& a = multi.joint.axis;
    int normal = -1;
    for (int i = 0; i < 3; ++i)
      if (std::abs(std::abs(a[i]) - 1.0) < 1e-12) normal = i;
    if (normal < 0)
      throw ModelError(file, multi.line, SourceMap::joint_element(multi.joint.name),
                       "a planar joint's axis must be the parent's x, y or z axis (either sign)");
    static const char* const kT[3] = {"_tx", "_ty", "_tz"};
    static const char* const kR[3] = {"_rx", "_ry", "_rz"};
    for (int i = 0; i < 3; ++i)
      if (i != normal) steps.push_back({kT[i], JointType::kPrismatic, unit(i)});
    steps.push_back({kR[normal], JointType::kRevolute, a});
  }
  std::string parent = "";
  for (std::size_t k = 0; k < steps.size(); ++k) {
    RawJoint j;
    j.line = multi.line;
    j.joint.name = multi.joint.name + steps[k].suffix;
    j.joint.type = steps[k].type;
    j.joint.axis = steps[k].axis;
    if (k == 0) {
      j.joint.origin_xyz = multi.joint.origin_xyz;
      j.joint.origin_rpy = multi.joint.origin_rpy;
    }
    j.parent = k == 0 ? multi.parent : parent;
    if (k + 1 == steps.size()) {
      j.child = multi.child;
    } else {
      RawBody b;  // massless, no inertia
      b.line = multi.line;
      b.body.name = multi.joint.name + steps[k].suffix + "_frame";
      bodies.push_back(b);
      j.child = b.body.name;
      parent = b.body.name;
    }
    names.push_back(j.joint.name);
    joints.push_back(j);
  }
}

// the model with every MultiDof joint written out, in place, and a declared coordinate
// order that names one expanded into its coordinates
RawModel write_out_multi_dof(const RawModel& raw) {
  RawModel out = raw;
  out.joints.clear();
  std::unordered_map<std::string, std::vector<std::string>> expanded;
  for (const RawJoint& j : raw.joints) {
    if (j.multi == MultiDof::kNone) {
      out.joints.push_back(j);
      continue;
    }
    std::vector<std::string> names;
    write_out(j, raw.file, out.joints, out.bodies, names);
    expanded.emplace(j.joint.name, names);
  }
  if (out.coordinates && !expanded.empty()) {
    std::vector<RawCoordinate> coordinates;
    for (const RawCoordinate& c : *out.coordinates) {
      const auto it = expanded.find(c.joint);
      if (it == expanded.end()) {
        coordinates.push_back(c);
        continue;
      }
      for (const std::string& name : it->second) coordinates.push_back({name, c.line});
    }
    out.coordinates = coordinates;
  }
  return out;
}

}  // namespace

namespace {

// Model::mimics from the <mimic> elements: each names a movable joint other than
// itself, and following the names from any mimic ends at a joint that is no mimic
void resolve_mimics(const RawModel& raw, const std::vector<int>& new_joint, Model& model) {
  std::unordered_map<std::string, int> joint_doc;
  for (std::size_t i = 0; i < raw.joints.size(); ++i) joint_doc.emplace(raw.joints[i].joint.name, static_cast<int>(i));
  std::vector<int> follows(raw.joints.size(), kNone);  // document index of the joint each mimic follows
  for (std::size_t i = 0; i < raw.joints.size(); ++i) {
    const RawJoint& j = raw.joints[i];
    if (!j.mimic) continue;
    const RawMimic& m = *j.mimic;
    const std::string el = SourceMap::joint_element(j.joint.name);
    if (!is_movable(j.joint.type) || j.multi != MultiDof::kNone)
      throw ModelError(raw.file, m.line, el, "<mimic> on a joint that is not revolute, continuous or prismatic");
    const auto it = joint_doc.find(m.joint);
    if (it == joint_doc.end())
      throw ModelError(raw.file, m.line, el, fmt::format("<mimic joint=\"{}\">: no joint of that name", m.joint));
    if (it->second == static_cast<int>(i))
      throw ModelError(raw.file, m.line, el, "<mimic> names the joint itself");
    const RawJoint& target = raw.joints[static_cast<std::size_t>(it->second)];
    if (!is_movable(target.joint.type))
      throw ModelError(raw.file, m.line, el,
                       fmt::format("<mimic joint=\"{}\">: a fixed joint has no position to follow", m.joint));
    if (!std::isfinite(m.multiplier) || !std::isfinite(m.offset))
      throw ModelError(raw.file, m.line, el, "<mimic>: multiplier and offset must be finite");
    follows[i] = it->second;
  }
  std::vector<bool> ends(raw.joints.size(), false), on_path(raw.joints.size(), false);  // ends: chain checked
  for (std::size_t i = 0; i < raw.joints.size(); ++i) {
    if (follows[i] == kNone) continue;
    // follow the names; coming back to a joint on the way is a cycle
    std::vector<int> path{static_cast<int>(i)};
    on_path[i] = true;
    for (int at = follows[i]; at != kNone && !ends[static_cast<std::size_t>(at)]; at = follows[static_cast<std::size_t>(at)]) {
      if (on_path[static_cast<std::size_t>(at)]) {
        const auto seen = std::find(path.begin(), path.end(), at);
        const RawJoint& first = raw.joints[static_cast<std::size_t>(*seen)];
        std::string names;
        for (auto p = seen; p != path.end(); ++p) names += "'" + raw.joints[static_cast<std::size_t>(*p)].joint.name + "' -> ";
        throw ModelError(raw.file, first.mimic->line, SourceMap::joint_element(first.joint.name),
                         fmt::format("a cycle of mimic joints: {}'{}'", names, first.joint.name));
      }
      path.push_back(at);
      on_path[static_cast<std::size_t>(at)] = true;
    }
    for (int p : path) {
      ends[static_cast<std::size_t>(p)] = true;
      on_path[static_cast<std::size_t>(p)] = false;
    }
    const RawMimic& m = *raw.joints[i].mimic;
    model.mimics.push_back({new_joint[i], new_joint[static_cast<std::size_t>(follows[i])], m.multiplier, m.offset});
  }
}

}  // namespace

int snap_right_angles(RawModel& raw, double tolerance) {
  int snapped = 0;
  for (RawJoint& j : raw.joints)
    for (int k = 0; k < 3; ++k) {
      double& a = j.joint.origin_rpy[k];
      const double quarter = std::round(a / (0.5 * M_PI));
      const double right = quarter * (0.5 * M_PI);
      if (a != right && std::abs(a - right) <= tolerance) {
        a = right;
        ++snapped;
      }
    }
  return snapped;
}

Model build_model(const RawModel& given, const ValidationOptions& options) {
  const RawModel raw = write_out_multi_dof(given);
  if (raw.bodies.empty()) throw ModelError(raw.file, 0, "", "the model has no bodies");
  if (raw.bodies.size() > kMaxBodies || raw.joints.size() > kMaxBodies)
    throw ModelError(raw.file, 0, "",
                     fmt::format("too many bodies or joints (limit {})", kMaxBodies));
  const std::unordered_map<std::string, int> body_index = index_names(raw);
  auto element = [&](const RawJoint& j) { return SourceMap::joint_element(j.joint.name); };

  // parent and child of each joint; a body may be the child of one joint only
  const std::size_t nb = raw.bodies.size();
  std::vector<int> joint_parent(raw.joints.size()), joint_child(raw.joints.size());
  std::vector<int> parent_of(nb, kNone);  // joint document index
  for (std::size_t i = 0; i < raw.joints.size(); ++i) {
    const RawJoint& j = raw.joints[i];
    auto lookup = [&](const std::string& name, const char* role) {
      if (name.empty()) throw ModelError(raw.file, j.line, element(j), fmt::format("missing {}", role));
      auto it = body_index.find(name);
      if (it == body_index.end())
        throw ModelError(raw.file, j.line, element(j),
                         fmt::format("{} '{}' is not a {} of this model", role, name, raw.body_word));
      return it->second;
    };
    joint_parent[i] = lookup(j.parent, "parent");
    joint_child[i] = lookup(j.child, "child");
    if (joint_parent[i] == joint_child[i])
      throw ModelError(raw.file, j.line, element(j),
                       fmt::format("cycle: '{}' is its own parent", j.child));
    int& p = parent_of[static_cast<std::size_t>(joint_child[i])];
    if (p != kNone)
      throw ModelError(raw.file, j.line, element(j),
                       fmt::format("{} '{}' has two parents (also child of joint '{}', line {})",
                                   raw.body_word, j.child, raw.joints[static_cast<std::size_t>(p)].joint.name,
                                   raw.joints[static_cast<std::size_t>(p)].line));
    p = static_cast<int>(i);
  }

  // exactly one root
  std::vector<int> roots;
  for (std::size_t b = 0; b < nb; ++b)
    if (parent_of[b] == kNone) roots.push_back(static_cast<int>(b));
  if (roots.empty())
    throw ModelError(raw.file, 0, "",
                     fmt::format("no root {}: every {} is a child, so the joints form a cycle",
                                 raw.body_word, raw.body_word));
  if (roots.size() > 1) {
    std::string names;
    for (int r : roots) names += (names.empty() ? "'" : ", '") + raw.bodies[static_cast<std::size_t>(r)].body.name + "'";
    const RawBody& second = raw.bodies[static_cast<std::size_t>(roots[1])];
    throw ModelError(raw.file, second.line, raw.body_word + " '" + second.body.name + "'",
                     fmt::format("several roots ({}): every {} but one must be the child of a joint",
                                 names, raw.body_word));
  }

  // topological order, smallest document index first among the ready joints
  std::vector<std::vector<int>> joints_from(nb);
  for (std::size_t i = 0; i < raw.joints.size(); ++i)
    joints_from[static_cast<std::size_t>(joint_parent[i])].push_back(static_cast<int>(i));
  std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
  for (int i : joints_from[static_cast<std::size_t>(roots[0])]) ready.push(i);
  std::vector<int> order;
  order.reserve(raw.joints.size());
  while (!ready.empty()) {
    const int i = ready.top();
    ready.pop();
    order.push_back(i);
    for (int k : joints_from[static_cast<std::size_t>(joint_child[static_cast<std::size_t>(i)])]) ready.push(k);
  }
  if (order.size() != raw.joints.size()) {
    std::vector<bool> placed(raw.joints.size(), false);
    for (int i : order) placed[static_cast<std::size_t>(i)] = true;
    for (std::size_t i = 0; i < raw.joints.size(); ++i)
      if (!placed[i])
        throw ModelError(raw.file, raw.joints[i].line, element(raw.joints[i]),
                         "cycle: this joint is not reachable from the root");
  }

  // bodies: root first, then the child of each joint in joint order
  Model model;
  model.name = raw.name;
  model.source_path = raw.file;
  model.gravity = raw.gravity;
  SourceMap source{raw.file, raw.body_word, {}, {}};
  std::vector<int> new_body(nb, kNone);
  auto add_body = [&](int doc) {
    new_body[static_cast<std::size_t>(doc)] = static_cast<int>(model.bodies.size());
    model.bodies.push_back(raw.bodies[static_cast<std::size_t>(doc)].body);
    model.bodies.back().parent_joint = kNone;
    source.body_lines.push_back(raw.bodies[static_cast<std::size_t>(doc)].line);
  };
  add_body(roots[0]);
  std::vector<int> new_joint(raw.joints.size(), kNone);
  for (int i : order) {
    const std::size_t d = static_cast<std::size_t>(i);
    add_body(joint_child[d]);
    new_joint[d] = static_cast<int>(model.joints.size());
    Joint j = raw.joints[d].joint;
    j.parent = new_body[static_cast<std::size_t>(joint_parent[d])];
    j.child = new_body[static_cast<std::size_t>(joint_child[d])];
    j.coordinate = kNone;
    model.bodies[static_cast<std::size_t>(j.child)].parent_joint = new_joint[d];
    model.joints.push_back(j);
    source.joint_lines.push_back(raw.joints[d].line);
  }

  // generalized coordinates: declared list or movable joints in document order
  if (raw.coordinates) {
    std::unordered_map<std::string, int> joint_doc;
    for (std::size_t i = 0; i < raw.joints.size(); ++i) joint_doc.emplace(raw.joints[i].joint.name, static_cast<int>(i));
    for (const RawCoordinate& c : *raw.coordinates) {
      auto it = joint_doc.find(c.joint);
      const std::string el = "coordinate '" + c.joint + "'";
      if (it == joint_doc.end()) throw ModelError(raw.file, c.line, el, "no joint of that name");
      Joint& j = model.joints[static_cast<std::size_t>(new_joint[static_cast<std::size_t>(it->second)])];
      if (!is_movable(j.type)) throw ModelError(raw.file, c.line, el, "a fixed joint has no coordinate");
      if (j.coordinate != kNone) throw ModelError(raw.file, c.line, el, "listed twice");
      j.coordinate = model.dof();
      model.coordinates.push_back(new_joint[static_cast<std::size_t>(it->second)]);
    }
    for (std::size_t i = 0; i < raw.joints.size(); ++i) {
      const Joint& j = model.joints[static_cast<std::size_t>(new_joint[i])];
      if (is_movable(j.type) && j.coordinate == kNone)
        throw ModelError(raw.file, raw.coordinates_line, "coordinates",
                         fmt::format("movable joint '{}' is missing from the list", j.name));
    }
  } else {
    for (std::size_t i = 0; i < raw.joints.size(); ++i) {
      Joint& j = model.joints[static_cast<std::size_t>(new_joint[i])];
      if (!is_movable(j.type)) continue;
      j.coordinate = model.dof();
      model.coordinates.push_back(new_joint[i]);
    }
  }

  resolve_mimics(raw, new_joint, model);
  validate_model(model, source, options);
  return model;
}

}  // namespace mbgen
