#include "mjcf_writer.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <stdexcept>
#include <vector>

namespace mbgen::bench {
namespace {

using Iso = Eigen::Isometry3d;

std::string triple(const Eigen::Vector3d& v) { return fmt::format("{:.17g} {:.17g} {:.17g}", v.x(), v.y(), v.z()); }

std::string quat(const Eigen::Matrix3d& r) {
  Eigen::Quaterniond q(r);
  q.normalize();
  return fmt::format("{:.17g} {:.17g} {:.17g} {:.17g}", q.w(), q.x(), q.y(), q.z());
}

Iso origin(const Joint& j) {
  Iso t = Iso::Identity();
  t.linear() = rpy_to_matrix(j.origin_rpy);
  t.translation() = j.origin_xyz;
  return t;
}

bool massless(const Body& b) { return b.mass == 0.0 && b.inertia.isZero(0.0); }

class Writer {
 public:
  Writer(const Model& m, bool motors) : m_(m), motors_(motors), children_(m.bodies.size()) {
    for (std::size_t j = 0; j < m.joints.size(); ++j)
      children_[static_cast<std::size_t>(m.joints[j].parent)].push_back(static_cast<int>(j));
  }

  std::string run() {
    const Eigen::Vector3d& g = m_.gravity;
    out_ = fmt::format("<mujoco model=\"{}\">\n", m_.name);
    out_ += "  <compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"false\" fusestatic=\"false\"/>\n";
    out_ += fmt::format("  <option gravity=\"{}\">\n", triple(g));
    out_ += "    <flag contact=\"disable\" constraint=\"disable\" passive=\"disable\"/>\n  </option>\n";
    out_ += "  <worldbody>\n";
    for (int j : children_[0]) body(j, 2);
    out_ += "  </worldbody>\n";
    if (motors_) {
      out_ += "  <actuator>\n";
      for (const std::string& name : m_.coordinate_names())
        out_ += fmt::format("    <motor name=\"{}\" joint=\"{}\" gear=\"1\" ctrllimited=\"false\"/>\n", name, name);
      out_ += "  </actuator>\n";
    }
    out_ += "</mujoco>\n";
    return out_;
  }

 private:
  // One MuJoCo body starting at joint `first`: follows massless single-child
  // bodies down to the first body with mass (or a branch, or a leaf).
  void body(int first, int depth) {
    std::vector<int> group{first};
    for (;;) {
      const Joint& last = joint(group.back());
      const Body& child = m_.bodies[static_cast<std::size_t>(last.child)];
      const auto& next = children_[static_cast<std::size_t>(last.child)];
      if (!massless(child) || next.size() != 1) break;
      group.push_back(next[0]);
    }
    // frames of the group's joints relative to the parent frame
    std::vector<Iso> frames;
    Iso t = Iso::Identity();
    for (int j : group) frames.push_back(t = t * origin(joint(j)));
    const Iso t0 = frames.back();
    const Joint& last = joint(group.back());
    const Body& b = m_.bodies[static_cast<std::size_t>(last.child)];
    const std::string pad(static_cast<std::size_t>(depth) * 2, ' ');
    out_ += fmt::format("{}<body name=\"{}\" pos=\"{}\" quat=\"{}\">\n", pad, b.name, triple(t0.translation()),
                        quat(t0.linear()));
    if (!massless(b)) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (b.inertia + b.inertia.transpose()));
      Eigen::Matrix3d axes = eig.eigenvectors();
      if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
      out_ += fmt::format("{}  <inertial pos=\"{}\" quat=\"{}\" mass=\"{:.17g}\" diaginertia=\"{}\"/>\n", pad,
                          triple(b.com), quat(axes), b.mass, triple(eig.eigenvalues()));
    } else if (last.type != JointType::kFixed) {
      throw std::invalid_argument("to_mjcf: body '" + b.name + "' moves but has no mass");
    }
    for (std::size_t k = 0; k < group.size(); ++k) {
      const Joint& j = joint(group[k]);
      if (j.type == JointType::kFixed) continue;
      const Iso in_body = t0.inverse() * frames[k];
      out_ += fmt::format("{}  <joint name=\"{}\" type=\"{}\" pos=\"{}\" axis=\"{}\"/>\n", pad, j.name,
                          j.type == JointType::kRevolute ? "hinge" : "slide", triple(in_body.translation()),
                          triple(in_body.linear() * j.axis));
    }
    for (int c : children_[static_cast<std::size_t>(last.child)]) body(c, depth + 1);
    out_ += pad + "</body>\n";
  }

  const Joint& joint(int j) const { return m_.joints[static_cast<std::size_t>(j)]; }

  const Model& m_;
  bool motors_;
  std::vector<std::vector<int>> children_;
  std::string out_;
};

}  // namespace

std::string to_mjcf(const Model& model, bool motors) { return Writer(model, motors).run(); }

}  // namespace mbgen::bench
