#include "gait_fbd.hpp"

#include <cmath>
#include <stdexcept>

namespace mbgen::gait {

JointLoad segment_proximal_load(const SegmentParams& params, const SegmentMotion& motion,
                                const Load& distal, double g) {
  JointLoad out;
  // linear: R + F_d + m g_vec = m a
  const Eigen::Vector2d weight(0.0, -params.m * g);
  out.F = params.m * motion.com_acc - distal.F - weight;
  // angular about the CoM: M + M_d + (d - c) x F_d + (p - c) x R = I alpha
  out.M = params.I_com * motion.alpha - distal.M - cross2(distal.point - motion.com, distal.F) -
          cross2(motion.proximal - motion.com, out.F);
  return out;
}

ChainLoads chain_inverse_dynamics(const std::array<SegmentParams, kNumSegments>& params,
                                  const ChainFrame& frame, double g) {
  ChainLoads loads;
  Load distal = frame.external;
  for (int k = 0; k < kNumSegments; ++k) {
    const SegmentMotion& s = frame.segments[k];
    loads[k] = segment_proximal_load(params[k], s, distal, g);
    // action-reaction: the next segment feels the opposite load at this joint
    distal = Load{-loads[k].F, -loads[k].M, s.proximal};
  }
  return loads;
}

ErrorStats error_stats(const std::vector<double>& e, const std::vector<bool>& pick) {
  if (e.size() != pick.size()) throw std::invalid_argument("error_stats: sizes differ");
  ErrorStats s;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (!pick[i]) continue;
    ++s.n;
    sum_sq += e[i] * e[i];
    s.max_abs = std::max(s.max_abs, std::abs(e[i]));
  }
  if (s.n > 0) s.rms = std::sqrt(sum_sq / s.n);
  return s;
}

}  // namespace mbgen::gait
