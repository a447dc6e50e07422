// mbgen's YAML model format (models/README.md) -> Model.
#include "model_builder.hpp"
#include "segment_scaling.hpp"
#include "yaml_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

namespace mbgen {

namespace {

constexpr double kRadPerDeg = M_PI / 180.0;
constexpr double kPerpendicularTol = 1e-9;

class YamlModelReader {
 public:
  YamlModelReader(const std::string& file, const LoadOptions& options) : r_(file), options_(options) {}

  RawModel read(const YAML::Node& root) {
    if (root.IsNull()) throw ModelError(r_.file(), 0, "", "file is empty (no YAML content)");
    r_.check_map(root, "top level",
                 {"name", "gravity", "subjects", "default_subject", "bodies", "joints", "coordinates", "studies"});
    RawModel raw;
    raw.file = r_.file();
    raw.name = r_.optional_text(root, "name", "top level").value_or(file_stem(r_.file()));
    if (root["gravity"].IsDefined()) raw.gravity = r_.vec3(root["gravity"], "gravity", "gravity");
    if (options_.gravity) raw.gravity = *options_.gravity;
    read_subject(root);

    const YAML::Node bodies = root["bodies"];
    if (!bodies.IsDefined()) r_.fail(root, "top level", "missing key 'bodies'");
    r_.check_seq(bodies, "bodies", "bodies");
    if (bodies.size() > kMaxBodies) r_.fail(bodies, "bodies", fmt::format("more than {} bodies", kMaxBodies));
    for (const YAML::Node& b : bodies) raw.bodies.push_back(read_body(b));
    check_overrides();

    const YAML::Node joints = root["joints"];
    if (joints.IsDefined()) {
      r_.check_seq(joints, "joints", "joints");
      if (joints.size() > kMaxBodies) r_.fail(joints, "joints", fmt::format("more than {} joints", kMaxBodies));
      for (const YAML::Node& j : joints) raw.joints.push_back(read_joint(j));
    }

    const YAML::Node coords = root["coordinates"];
    if (coords.IsDefined()) {
      r_.check_seq(coords, "coordinates", "coordinates");
      raw.coordinates.emplace();
      raw.coordinates_line = YamlReader::line(coords);
      for (const YAML::Node& c : coords) {
        if (!c.IsScalar()) r_.fail(c, "coordinates", "each entry must be a joint name");
        raw.coordinates->push_back({c.Scalar(), YamlReader::line(c)});
      }
    }
    return raw;
  }

 private:
  // subjects: NAME: {sex, height, mass, segments: {BODY: {length, mass}}}; all are
  // checked, the requested one (or the default) is kept
  void read_subject(const YAML::Node& root) {
    const YAML::Node subjects = root["subjects"];
    const std::optional<std::string> fallback = r_.optional_text(root, "default_subject", "top level");
    if (!subjects.IsDefined()) {
      if (fallback) r_.fail(root["default_subject"], "default_subject", "there is no 'subjects' section");
      if (!options_.subject.empty())
        throw ModelError(r_.file(), 0, "subjects",
                         fmt::format("subject '{}' requested, but the file defines none", options_.subject));
      return;
    }
    r_.check_name_map(subjects, "subjects");
    if (subjects.size() == 0) r_.fail(subjects, "subjects", "no subject defined");
    std::map<std::string, Subject> all;
    std::string known;
    for (auto it = subjects.begin(); it != subjects.end(); ++it) {
      all.emplace(it->first.Scalar(), parse_subject(it->first.Scalar(), it->second));
      known += (known.empty() ? "" : ", ") + it->first.Scalar();
    }
    std::string name = options_.subject.empty() ? fallback.value_or("") : options_.subject;
    if (name.empty()) {
      if (all.size() != 1) r_.fail(subjects, "subjects", "several subjects but no 'default_subject'");
      name = all.begin()->first;
    }
    auto chosen = all.find(name);
    if (chosen == all.end()) {
      const YAML::Node at = options_.subject.empty() ? root["default_subject"] : subjects;
      r_.fail(at, "subjects", fmt::format("unknown subject '{}' (the file has: {})", name, known));
    }
    subject_ = chosen->second;
  }

  Subject parse_subject(const std::string& name, const YAML::Node& s) {
    const std::string el = fmt::format("subject '{}'", name);
    r_.check_map(s, el, {"sex", "height", "mass", "segments"});
    Subject subject;
    subject.name = name;
    const std::string sex = r_.text(s, "sex", el);
    if (sex == "male") subject.sex = Sex::kMale;
    else if (sex == "female") subject.sex = Sex::kFemale;
    else r_.fail(s["sex"], el, "sex must be 'male' or 'female'");
    subject.height = r_.real(s, "height", el);
    subject.mass = r_.real(s, "mass", el);
    if (!(subject.height > 0.3 && subject.height < 3.0)) r_.fail(s["height"], el, "height must be in metres, between 0.3 and 3");
    if (!(subject.mass > 0.0)) r_.fail(s["mass"], el, "mass must be positive (kg)");
    if (s["segments"].IsDefined()) {
      const YAML::Node segs = s["segments"];
      r_.check_name_map(segs, el + ": segments");
      for (auto it = segs.begin(); it != segs.end(); ++it) {
        const std::string body = it->first.Scalar();
        const std::string oel = fmt::format("{}: segments.{}", el, body);
        r_.check_map(it->second, oel, {"length", "mass"});
        subject.overrides.emplace(body, SegmentOverride{r_.optional_real(it->second, "length", oel),
                                                        r_.optional_real(it->second, "mass", oel)});
        override_lines_[name][body] = YamlReader::line(it->first);
      }
    }
    return subject;
  }

  // overrides of every subject must name a scaled body
  void check_overrides() const {
    for (const auto& [subject, bodies] : override_lines_)
      for (const auto& [body, line] : bodies)
        if (!landmarks_.count(body))
          throw ModelError(r_.file(), line, fmt::format("subject '{}': segments.{}", subject, body),
                           "no body of that name with a 'segment' block");
  }

  Eigen::Vector3d unit(const YAML::Node& n, const std::string& el, const std::string& what) const {
    const Eigen::Vector3d v = r_.vec3(n, el, what);
    const double norm = v.norm();
    if (!(norm > 1e-12)) r_.fail(n, el, fmt::format("zero-length {}", what));
    return v / norm;
  }

  // segment: {deleva, from, to, axis, medio_lateral, count}
  void read_segment(const YAML::Node& n, const std::string& el, Body& body) {
    r_.check_map(n, el + ": segment", {"deleva", "from", "to", "axis", "medio_lateral", "count"});
    if (!subject_) r_.fail(n, el, "a 'segment' body needs a 'subjects' section");
    SegmentSpec spec;
    const YAML::Node d = n["deleva"];
    if (d.IsScalar()) {
      spec.parts.push_back(d.Scalar());
    } else if (d.IsSequence() && d.size() > 0 && d.size() <= 8) {
      for (const YAML::Node& p : d) {
        if (!p.IsScalar()) r_.fail(p, el, "'deleva' entries must be segment names");
        spec.parts.push_back(p.Scalar());
      }
    } else {
      r_.fail(d.IsDefined() ? d : n, el, "'deleva' must name a de Leva segment or list up to 8 of them");
    }
    spec.from = r_.text(n, "from", el);
    spec.to = r_.text(n, "to", el);
    if (!n["axis"].IsDefined() || !n["medio_lateral"].IsDefined())
      r_.fail(n, el, "a segment needs 'axis' (from -> to) and 'medio_lateral' directions");
    spec.axis = unit(n["axis"], el, "segment axis");
    spec.medio_lateral = unit(n["medio_lateral"], el, "medio_lateral axis");
    if (std::abs(spec.axis.dot(spec.medio_lateral)) > kPerpendicularTol)
      r_.fail(n["medio_lateral"], el, "medio_lateral must be perpendicular to the segment axis");
    if (const std::optional<double> c = r_.optional_real(n, "count", el)) {
      if (*c != 1.0 && *c != 2.0) r_.fail(n["count"], el, "count must be 1 or 2 (a merged left/right pair)");
      spec.count = static_cast<int>(*c);
    }
    std::optional<SegmentOverride> measured;
    auto o = subject_->overrides.find(body.name);
    if (o != subject_->overrides.end()) measured = o->second;
    try {
      const ScaledSegment s = scale_segment(spec, *subject_, measured);
      body.mass = s.mass;
      body.com = s.com;
      body.inertia = s.inertia;
      landmarks_[body.name] = s.landmarks;
    } catch (const SegmentError& e) {
      r_.fail(n, el, fmt::format("segment (subject '{}'): {}", subject_->name, e.what()));
    }
  }

  RawBody read_body(const YAML::Node& n) {
    RawBody raw;
    raw.line = YamlReader::line(n);
    r_.check_map(n, "body", {"name", "mass", "com", "inertia", "radii_of_gyration", "segment"});
    raw.body.name = r_.text(n, "name", "body");
    const std::string el = fmt::format("body '{}'", raw.body.name);
    Body& b = raw.body;
    if (n["segment"].IsDefined()) {
      for (const char* k : {"mass", "com", "inertia", "radii_of_gyration"})
        if (n[k].IsDefined()) r_.fail(n[k], el, fmt::format("'{}' cannot be given together with 'segment'", k));
      read_segment(n["segment"], el, b);
      return raw;
    }
    const bool has_i = n["inertia"].IsDefined(), has_r = n["radii_of_gyration"].IsDefined();
    if (has_i && has_r) r_.fail(n, el, "give either 'inertia' or 'radii_of_gyration', not both");
    b.mass = r_.optional_real(n, "mass", el).value_or(0.0);
    if ((has_i || has_r) && !n["mass"].IsDefined()) r_.fail(n, el, "inertia given without 'mass'");
    if (n["mass"].IsDefined() && b.mass != 0.0 && !has_i && !has_r)
      r_.fail(n, el, "a body with mass needs 'inertia' or 'radii_of_gyration'");
    if (n["com"].IsDefined()) b.com = r_.vec3(n["com"], el, "com");
    if (has_i) {
      const YAML::Node i = n["inertia"];
      r_.check_map(i, el + ": inertia", {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
      const double ixx = r_.real(i, "ixx", el), iyy = r_.real(i, "iyy", el), izz = r_.real(i, "izz", el);
      const double ixy = r_.optional_real(i, "ixy", el).value_or(0.0);
      const double ixz = r_.optional_real(i, "ixz", el).value_or(0.0);
      const double iyz = r_.optional_real(i, "iyz", el).value_or(0.0);
      b.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    }
    if (has_r) {
      const Eigen::Vector3d k = r_.vec3(n["radii_of_gyration"], el, "radii_of_gyration");
      if ((k.array() < 0.0).any()) r_.fail(n["radii_of_gyration"], el, "radii of gyration must not be negative");
      b.inertia = (b.mass * k.array().square()).matrix().asDiagonal();
    }
    return raw;
  }

  // origin: {xyz, rpy | rpy_deg, at: LANDMARK of the parent's segment}
  void read_origin(const YAML::Node& n, const std::string& el, const std::string& parent, Joint& j) const {
    r_.check_map(n, el + ": origin", {"xyz", "rpy", "rpy_deg", "at"});
    if (n["xyz"].IsDefined()) j.origin_xyz = r_.vec3(n["xyz"], el, "origin.xyz");
    if (n["rpy"].IsDefined() && n["rpy_deg"].IsDefined()) r_.fail(n, el, "give either 'rpy' (rad) or 'rpy_deg', not both");
    if (n["rpy"].IsDefined()) j.origin_rpy = r_.vec3(n["rpy"], el, "origin.rpy");
    if (n["rpy_deg"].IsDefined()) j.origin_rpy = kRadPerDeg * r_.vec3(n["rpy_deg"], el, "origin.rpy_deg");
    if (const std::optional<std::string> at = r_.optional_text(n, "at", el)) {
      auto body = landmarks_.find(parent);
      if (body == landmarks_.end())
        r_.fail(n["at"], el, fmt::format("'at: {}' needs a parent with a 'segment' block ('{}' has none)", *at, parent));
      auto lm = body->second.find(*at);
      if (lm == body->second.end()) {
        std::string known;
        for (const auto& [name, p] : body->second) known += (known.empty() ? "" : ", ") + name;
        r_.fail(n["at"], el, fmt::format("'{}' is not a landmark of segment '{}' (it has: {})", *at, parent, known));
      }
      j.origin_xyz += lm->second;
    }
  }

  RawJoint read_joint(const YAML::Node& n) {
    RawJoint raw;
    raw.line = YamlReader::line(n);
    r_.check_map(n, "joint", {"name", "type", "parent", "child", "axis", "origin"});
    Joint& j = raw.joint;
    j.name = r_.text(n, "name", "joint");
    const std::string el = fmt::format("joint '{}'", j.name);
    const std::string type = r_.text(n, "type", el);
    if (type == "revolute" || type == "continuous") j.type = JointType::kRevolute;
    else if (type == "prismatic") j.type = JointType::kPrismatic;
    else if (type == "fixed") j.type = JointType::kFixed;
    else if (type == "free") raw.multi = MultiDof::kFloating;
    else if (type == "free2d") raw.multi = MultiDof::kPlanar;
    else r_.fail(n["type"], el, fmt::format("unknown joint type '{}' (revolute, prismatic, fixed, free, free2d)", type));
    raw.parent = r_.text(n, "parent", el);
    raw.child = r_.text(n, "child", el);
    if (n["axis"].IsDefined()) {
      if (raw.multi == MultiDof::kFloating) r_.fail(n["axis"], el, "a free joint has no axis (it moves along x, y, z)");
      j.axis = unit(n["axis"], el, "axis");
    } else if (raw.multi == MultiDof::kPlanar) {
      j.axis = Eigen::Vector3d::UnitY();  // the sagittal plane x-z of mbgen's planar models
    } else if (j.type != JointType::kFixed && raw.multi == MultiDof::kNone) {
      r_.fail(n, el, "a movable joint needs an 'axis'");
    }
    if (n["origin"].IsDefined()) read_origin(n["origin"], el, raw.parent, j);
    return raw;
  }

  YamlReader r_;
  const LoadOptions& options_;
  std::optional<Subject> subject_;
  std::map<std::string, std::map<std::string, int>> override_lines_;  // by subject, body
  std::map<std::string, std::map<std::string, Eigen::Vector3d>> landmarks_;  // by body name
};

}  // namespace

Model load_yaml_model(const std::string& path, const LoadOptions& options) {
  return load_yaml_model_text(read_model_text(path), path, options);
}

Model load_yaml_model_text(const std::string& text, const std::string& path, const LoadOptions& options) {
  check_model_text(text, path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ModelError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
  }
  RawModel raw;
  try {
    raw = YamlModelReader(path, options).read(root);
  } catch (const YAML::Exception& e) {
    throw ModelError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "malformed YAML structure: " + e.msg);
  }
  if (options.snap_angles > 0.0) {
    const int snapped = snap_right_angles(raw, options.snap_angles);
    if (options.note)
      options.note(fmt::format("{}: {} joint-origin angle{} snapped to a multiple of 90 deg (--snap-angles {:g})", path,
                               snapped, snapped == 1 ? "" : "s", options.snap_angles));
  }
  return build_model(raw, options.validation);
}

}  // namespace mbgen
