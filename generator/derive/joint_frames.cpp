#include "joint_frames.hpp"

#include <string>

namespace mbgen {

using GiNaC::ex;
using sym::operator+;
using sym::operator-;
using sym::operator*;
using sym::Mat3;
using sym::Vec3;

namespace {

Mat3 skew(const Vec3& a) {
  return {Vec3{0, -a[2], a[1]}, Vec3{a[2], 0, -a[0]}, Vec3{-a[1], a[0], 0}};
}

/// Rotation about unit axis a by the angle whose sine and cosine are s, c (Rodrigues).
Mat3 axis_rotation(const Vec3& a, const ex& s, const ex& c) {
  const Mat3 k = skew(a);
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = (i == j ? c : ex(0)) + s * k[i][j] + (1 - c) * a[i] * a[j];
  return r;
}

bool is_revolute(const Joint& j) { return j.type == JointType::kRevolute; }
bool is_prismatic(const Joint& j) { return j.type == JointType::kPrismatic; }

}  // namespace

std::vector<JointFrame> joint_frames(const SymModel& sm, Program& program) {
  const Model& model = sm.model();
  std::vector<JointFrame> frames;
  frames.reserve(model.joints.size());
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    const SymJoint& sj = sm.joints[j];
    JointFrame f{sj.rotation, sj.xyz};
    if (is_revolute(joint)) {
      const auto k = static_cast<std::size_t>(joint.coordinate);
      const ex s = program.let_named("s" + std::to_string(k), GiNaC::sin(sm.q[k]));
      const ex c = program.let_named("c" + std::to_string(k), GiNaC::cos(sm.q[k]));
      f.rotation = program.let(sym::mul(sj.rotation, program.let(axis_rotation(sj.axis, s, c))));
    } else if (is_prismatic(joint)) {
      const auto k = static_cast<std::size_t>(joint.coordinate);
      f.translation = program.let(sj.xyz + sym::mul(sj.rotation, ex(sm.q[k]) * sj.axis));
    }
    frames.push_back(f);
  }
  return frames;
}

}  // namespace mbgen
