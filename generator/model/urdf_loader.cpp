// URDF (tinyxml2) -> Model. Reads links, joints, origins, axes and inertials;
// <mimic> makes a joint follow another (Model::mimics); everything else (visual,
// collision, limit, dynamics, transmission, gazebo, material) is ignored, since rigid-body dynamics does not use it.
#include "model_builder.hpp"

#include <fmt/format.h>
#include <tinyxml2.h>

#include <sstream>

namespace mbgen {

namespace {

class UrdfReader {
 public:
  explicit UrdfReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const tinyxml2::XMLElement* e, const std::string& element, const std::string& msg) const {
    throw ModelError(file_, e ? e->GetLineNum() : 0, element, msg);
  }

  /// "x y z" attribute; `fallback` when absent.
  Eigen::Vector3d vec3(const tinyxml2::XMLElement* e, const char* attr, const Eigen::Vector3d& fallback,
                       const std::string& element) const {
    const char* text = e->Attribute(attr);
    if (!text) return fallback;
    std::istringstream in(text);
    std::string word;
    Eigen::Vector3d v;
    int n = 0;
    while (in >> word) {
      const std::optional<double> x = parse_real(word);
      if (!x) fail(e, element, fmt::format("<{} {}>: '{}' is not a finite number of magnitude at most 1e9", e->Name(), attr, word));
      if (n < 3) v(n) = *x;
      ++n;
    }
    if (n != 3) fail(e, element, fmt::format("<{} {}> needs 3 numbers, got {}", e->Name(), attr, n));
    return v;
  }

  double real(const tinyxml2::XMLElement* e, const char* attr, const std::string& element, bool required,
              double fallback = 0.0) const {
    const char* text = e->Attribute(attr);
    if (!text) {
      if (required) fail(e, element, fmt::format("<{}> is missing attribute '{}'", e->Name(), attr));
      return fallback;
    }
    const std::optional<double> x = parse_real(text);
    if (!x) fail(e, element, fmt::format("<{} {}>: '{}' is not a finite number of magnitude at most 1e9", e->Name(), attr, text));
    return *x;
  }

  /// <origin xyz rpy> child of `parent`, identity when absent.
  void origin(const tinyxml2::XMLElement* parent, const std::string& element, Eigen::Vector3d& xyz,
              Eigen::Vector3d& rpy) const {
    xyz.setZero();
    rpy.setZero();
    const tinyxml2::XMLElement* o = single_child(parent, "origin", element);
    if (!o) return;
    xyz = vec3(o, "xyz", Eigen::Vector3d::Zero(), element);
    rpy = vec3(o, "rpy", Eigen::Vector3d::Zero(), element);
  }

  const tinyxml2::XMLElement* single_child(const tinyxml2::XMLElement* parent, const char* name,
                                           const std::string& element) const {
    const tinyxml2::XMLElement* c = parent->FirstChildElement(name);
    if (c && c->NextSiblingElement(name)) fail(c->NextSiblingElement(name), element, fmt::format("more than one <{}>", name));
    return c;
  }

  RawBody link(const tinyxml2::XMLElement* e) const {
    RawBody raw;
    raw.line = e->GetLineNum();
    const char* name = e->Attribute("name");
    if (!name || !*name) fail(e, "link", "missing name attribute");
    raw.body.name = name;
    const std::string el = fmt::format("link '{}'", name);
    const tinyxml2::XMLElement* in = single_child(e, "inertial", el);
    if (!in) return raw;
    Eigen::Vector3d xyz, rpy;
    origin(in, el, xyz, rpy);
    const tinyxml2::XMLElement* mass = single_child(in, "mass", el);
    if (!mass) fail(in, el, "<inertial> without <mass>");
    raw.body.mass = real(mass, "value", el, true);
    const tinyxml2::XMLElement* ie = single_child(in, "inertia", el);
    if (!ie) fail(in, el, "<inertial> without <inertia>");
    Eigen::Matrix3d inertia;
    const double ixx = real(ie, "ixx", el, true), iyy = real(ie, "iyy", el, true), izz = real(ie, "izz", el, true);
    const double ixy = real(ie, "ixy", el, false), ixz = real(ie, "ixz", el, false), iyz = real(ie, "iyz", el, false);
    inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    // inertial frame -> link frame
    const Eigen::Matrix3d r = rpy_to_matrix(rpy);
    raw.body.com = xyz;
    raw.body.inertia = r * inertia * r.transpose();
    return raw;
  }

  RawJoint joint(const tinyxml2::XMLElement* e) const {
    RawJoint raw;
    raw.line = e->GetLineNum();
    const char* name = e->Attribute("name");
    if (!name || !*name) fail(e, "joint", "missing name attribute");
    raw.joint.name = name;
    const std::string el = fmt::format("joint '{}'", name);
    const char* type = e->Attribute("type");
    if (!type) fail(e, el, "missing type attribute");
    const std::string t = type;
    if (t == "revolute" || t == "continuous") raw.joint.type = JointType::kRevolute;
    else if (t == "prismatic") raw.joint.type = JointType::kPrismatic;
    else if (t == "fixed") raw.joint.type = JointType::kFixed;
    else if (t == "floating") raw.multi = MultiDof::kFloating;
    else if (t == "planar") raw.multi = MultiDof::kPlanar;
    else fail(e, el, fmt::format("unknown joint type '{}' (revolute, continuous, prismatic, fixed, floating, planar)", t));
    auto link_of = [&](const char* tag) -> std::string {
      const tinyxml2::XMLElement* c = single_child(e, tag, el);
      if (!c) fail(e, el, fmt::format("missing <{}>", tag));
      const char* link = c->Attribute("link");
      if (!link || !*link) fail(c, el, fmt::format("<{}> without a link attribute", tag));
      return link;
    };
    raw.parent = link_of("parent");
    raw.child = link_of("child");
    origin(e, el, raw.joint.origin_xyz, raw.joint.origin_rpy);
    if (const tinyxml2::XMLElement* m = single_child(e, "mimic", el)) {
      // URDF: position = multiplier * position of `joint` + offset; multiplier 1 and offset 0 by default
      const char* of = m->Attribute("joint");
      if (!of || !*of) fail(m, el, "<mimic> without a joint attribute");
      if (raw.multi != MultiDof::kNone) fail(m, el, "<mimic> on a floating or planar joint");
      raw.mimic = RawMimic{of, real(m, "multiplier", el, false, 1.0), real(m, "offset", el, false, 0.0), m->GetLineNum()};
    }
    if (raw.multi == MultiDof::kFloating) return raw;     // six coordinates along the parent's axes
    if (raw.joint.type == JointType::kFixed && raw.multi == MultiDof::kNone) return raw;  // an axis means nothing there
    raw.joint.axis = Eigen::Vector3d::UnitX();             // URDF default
    if (const tinyxml2::XMLElement* a = single_child(e, "axis", el)) {
      const Eigen::Vector3d axis = vec3(a, "xyz", Eigen::Vector3d::UnitX(), el);
      const double n = axis.norm();
      if (!(n > 1e-12)) fail(a, el, "zero-length axis");
      raw.joint.axis = axis / n;
    }
    return raw;
  }

 private:
  std::string file_;
};

}  // namespace

Model load_urdf_model(const std::string& path, const LoadOptions& options) {
  return load_urdf_model_text(read_model_text(path), path, options);
}

Model load_urdf_model_text(const std::string& text, const std::string& path, const LoadOptions& options) {
  check_model_text(text, path);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw ModelError(path, doc.ErrorLineNum(), "", fmt::format("XML syntax error: {}", doc.ErrorStr()));
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Name()) != "robot")
    throw ModelError(path, robot ? robot->GetLineNum() : 0, robot ? robot->Name() : "",
                     "the root element must be <robot>");
  UrdfReader reader(path);
  RawModel raw;
  raw.name = file_stem(path);
  raw.file = path;
  raw.body_word = "link";
  for (const tinyxml2::XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (raw.bodies.size() > kMaxBodies || raw.joints.size() > kMaxBodies)
      throw ModelError(path, e->GetLineNum(), "", fmt::format("more than {} links or joints", kMaxBodies));
    if (tag == "link") raw.bodies.push_back(reader.link(e));
    else if (tag == "joint") raw.joints.push_back(reader.joint(e));
  }
  if (options.gravity) raw.gravity = *options.gravity;
  if (options.snap_angles > 0.0) {
    const int snapped = snap_right_angles(raw, options.snap_angles);
    if (options.note)
      options.note(fmt::format("{}: {} joint-origin angle{} snapped to a multiple of 90 deg (--snap-angles {:g})", path,
                               snapped, snapped == 1 ? "" : "s", options.snap_angles));
  }
  return build_model(raw, options.validation);
}

}  // namespace mbgen
