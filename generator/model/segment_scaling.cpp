#include "segment_scaling.hpp"

#include <fmt/format.h>

namespace mbgen {

const DeLevaRow* find_deleva_row(const std::string& segment, Sex sex, const std::string& a,
                                 const std::string& b) {
  for (const DeLevaRow& r : deleva1996_table()) {
    if (r.segment != segment || r.sex != sex) continue;
    if ((r.origin == a && r.other == b) || (r.origin == b && r.other == a)) return &r;
  }
  return nullptr;
}

namespace {

struct ChainPart {
  const DeLevaRow* row;
  bool reversed;  ///< walked from `other` to `origin`
};

// rows chaining spec.from -> ... -> spec.to, one per listed segment name
bool find_chain(const SegmentSpec& spec, Sex sex, std::size_t k, const std::string& at,
                std::vector<ChainPart>& chain) {
  if (k == spec.parts.size()) return at == spec.to;
  for (const DeLevaRow& r : deleva1996_table()) {
    if (r.segment != spec.parts[k] || r.sex != sex) continue;
    const bool forward = r.origin == at, backward = r.other == at;
    if (!forward && !backward) continue;
    chain.push_back({&r, backward});
    if (find_chain(spec, sex, k + 1, backward ? r.origin : r.other, chain)) return true;
    chain.pop_back();
  }
  return false;
}

}  // namespace

ScaledSegment scale_segment(const SegmentSpec& spec, const Subject& subject,
                            const std::optional<SegmentOverride>& measured) {
  if (spec.parts.empty()) throw SegmentError("no de Leva segment named");
  if (spec.count != 1 && spec.count != 2) throw SegmentError("count must be 1 or 2");
  for (const std::string& p : spec.parts) {
    bool known = false;
    for (const DeLevaRow& r : deleva1996_table()) known = known || p == r.segment;
    if (!known) throw SegmentError(fmt::format("'{}' is not a segment of de Leva's Table 4", p));
  }
  std::vector<ChainPart> chain;
  if (!find_chain(spec, subject.sex, 0, spec.from, chain))
    throw SegmentError(fmt::format("no row of de Leva's Table 4 (sex {}) leads from {} to {} through {}",
                                   subject.sex == Sex::kMale ? "male" : "female", spec.from, spec.to,
                                   fmt::join(spec.parts, ", ")));

  // lengths: scaled by stature, or the measured total in the same proportions
  const double stature_scale = subject.height / (deleva1996_stature_mm(subject.sex) * 1e-3);
  std::vector<double> length;
  double total = 0.0;
  for (const ChainPart& c : chain) {
    length.push_back(c.row->length_mm * 1e-3 * stature_scale);
    total += length.back();
  }
  if (measured && measured->length) {
    if (!(*measured->length > 0.0)) throw SegmentError("measured length must be positive");
    for (double& l : length) l *= *measured->length / total;
    total = *measured->length;
  }
  std::vector<double> mass;
  double total_mass = 0.0;
  for (const ChainPart& c : chain) {
    mass.push_back(spec.count * c.row->mass_pct * 0.01 * subject.mass);
    total_mass += mass.back();
  }
  if (measured && measured->mass) {
    if (!(*measured->mass > 0.0)) throw SegmentError("measured mass must be positive");
    for (double& m : mass) m *= *measured->mass / total_mass;
    total_mass = *measured->mass;
  }

  // each part: CoM on the axis, principal inertia about the three anatomical axes
  const Eigen::Vector3d e_long = spec.axis;
  const Eigen::Vector3d e_ml = spec.medio_lateral;
  const Eigen::Vector3d e_ap = e_long.cross(e_ml);
  ScaledSegment out;
  out.length = total;
  out.mass = total_mass;
  out.landmarks[spec.from] = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> com;
  std::vector<Eigen::Matrix3d> inertia;
  double s = 0.0;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const DeLevaRow& r = *chain[i].row;
    const double l = length[i];
    const double from_origin = r.cm_pct * 0.01 * l;
    com.push_back(e_long * (s + (chain[i].reversed ? l - from_origin : from_origin)));
    const double r_ap = r.r_sagittal_pct * 0.01 * l, r_ml = r.r_transverse_pct * 0.01 * l,
                 r_long = r.r_longitudinal_pct * 0.01 * l;
    inertia.push_back(mass[i] * (r_ap * r_ap * e_ap * e_ap.transpose() + r_ml * r_ml * e_ml * e_ml.transpose() +
                                 r_long * r_long * e_long * e_long.transpose()));
    s += l;
    out.landmarks[chain[i].reversed ? r.origin : r.other] = e_long * s;
  }

  // merge the parts (parallel-axis theorem about the common CoM)
  for (std::size_t i = 0; i < chain.size(); ++i) out.com += mass[i] * com[i];
  out.com /= total_mass;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const Eigen::Vector3d d = com[i] - out.com;
    out.inertia += inertia[i] + mass[i] * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return out;
}

}  // namespace mbgen
