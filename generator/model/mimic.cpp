#include "mimic.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace mbgen {

MimicReduction mimic_reduction(const Model& model) {
  const auto n = static_cast<std::size_t>(model.dof());
  std::vector<int> mimic_of(model.joints.size(), -1);  // joint -> index into model.mimics
  for (std::size_t m = 0; m < model.mimics.size(); ++m)
    mimic_of[static_cast<std::size_t>(model.mimics[m].joint)] = static_cast<int>(m);
  MimicReduction r;
  r.source.assign(n, -1);
  r.factor.assign(n, 1.0);
  r.offset.assign(n, 0.0);
  std::vector<int> reduced(n, -1);
  for (std::size_t k = 0; k < n; ++k)
    if (mimic_of[static_cast<std::size_t>(model.coordinates[k])] < 0) {
      reduced[k] = r.dof();
      r.independent.push_back(static_cast<int>(k));
    }
  for (std::size_t k = 0; k < n; ++k) {
    // follow the chain to an independent joint: q = m1 (m2 (... q_r ...) + b2) + b1
    double a = 1.0, b = 0.0;
    int joint = model.coordinates[k];
    for (std::size_t steps = 0; mimic_of[static_cast<std::size_t>(joint)] >= 0; ++steps) {
      if (steps > model.mimics.size()) throw std::logic_error("mimic_reduction: a cycle of mimics");
      const Mimic& m = model.mimics[static_cast<std::size_t>(mimic_of[static_cast<std::size_t>(joint)])];
      b += a * m.offset;
      a *= m.multiplier;
      joint = m.mimicked;
    }
    const int coordinate = model.joints[static_cast<std::size_t>(joint)].coordinate;
    r.source[k] = reduced[static_cast<std::size_t>(coordinate)];
    r.factor[k] = a;
    r.offset[k] = b;
  }
  return r;
}

std::vector<ConstraintRow> mimic_coupling_rows(const Model& model) {
  std::vector<ConstraintRow> rows;
  for (const Mimic& m : model.mimics) {
    const Joint& joint = model.joints[static_cast<std::size_t>(m.joint)];
    ConstraintRow row;
    row.label = joint.name + ".mimic";
    row.kind = RowKind::kCoordinates;
    row.weights = {{joint.coordinate, 1.0},
                   {model.joints[static_cast<std::size_t>(m.mimicked)].coordinate, -m.multiplier}};
    row.target.coefficients = {m.offset};
    rows.push_back(row);
  }
  return rows;
}

void follow_mimics(const MimicReduction& r, Eigen::VectorXd& x, bool positions) {
  const Eigen::VectorXd given = x;
  for (std::size_t k = 0; k < r.source.size(); ++k) {
    const double source = given[static_cast<Eigen::Index>(r.followed(k))];
    x[static_cast<Eigen::Index>(k)] = r.factor[k] * source + (positions ? r.offset[k] : 0.0);
  }
}

std::string plus_offset(double offset) {
  return std::signbit(offset) ? fmt::format("- {}", -offset) : fmt::format("+ {}", offset);
}

std::string mimic_relation(const Model& model, const Mimic& mimic) {
  return fmt::format("joint '{}' = {} * '{}' {}", model.joints[static_cast<std::size_t>(mimic.joint)].name,
                     mimic.multiplier, model.joints[static_cast<std::size_t>(mimic.mimicked)].name,
                     plus_offset(mimic.offset));
}

}  // namespace mbgen
