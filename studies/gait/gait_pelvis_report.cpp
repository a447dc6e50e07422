// The pelvis residuals' report of `mbgen gait` (gait_pelvis_report.hpp).
#include "gait_pelvis_report.hpp"

#include "csv.hpp"
#include "gait_report.hpp"
#include "plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace mbgen::cli {
namespace {

namespace fs = std::filesystem;
using gait_report::component;
using gait_report::kPhases;
using gait_report::phase_mask;
using gait_report::Quantity;

constexpr std::array<Quantity, 3> kResidualQuantities = {{{"Fx", "N"}, {"Fy", "N"}, {"Mz", "N m"}}};

std::vector<double> residual_series(const std::vector<gait::JointLoad>& r, int q) {
  std::vector<double> out;
  out.reserve(r.size());
  for (const gait::JointLoad& l : r) out.push_back(component(l, q));
  return out;
}

// the frames whose residual means something: those with force-plate data (1-96; in 97-106
// the foot is down but the plate has no record, so a residual there would be the missing GRF)
std::vector<std::size_t> plate_rows(const gait::WinterStride& s) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < s.frame.size(); ++i)
    if (!gait::comparison_phase(s.frame[i]).empty()) rows.push_back(i);
  return rows;
}

std::vector<CsvColumn> pelvis_table(const gait::WinterStride& s, const gait::PelvisResiduals& r) {
  const std::vector<std::size_t> rows = plate_rows(s);
  const auto pick = [&](const std::vector<double>& v) {
    std::vector<double> out;
    for (std::size_t i : rows) out.push_back(v[i]);
    return out;
  };
  std::vector<double> frame, t, ox, oy;
  std::vector<std::string> phase;
  for (std::size_t i : rows) {
    frame.push_back(s.frame[i]);
    t.push_back((s.frame[i] - 1) * gait::kWinterDt);
    phase.push_back(s.phase[i]);
    ox.push_back(r.about[i].x());
    oy.push_back(r.about[i].y());
  }
  std::vector<CsvColumn> cols = {{"frame", frame}, {"t", t}, {"phase", phase}};
  for (int q = 0; q < 3; ++q) cols.push_back({kResidualQuantities[q].name, pick(residual_series(r.generated, q))});
  for (int q = 0; q < 3; ++q) {
    cols.push_back({std::string(kResidualQuantities[q].name) + "_route1", pick(residual_series(r.route1, q))});
  }
  for (int q = 0; q < 3; ++q) {
    std::vector<double> d = residual_series(r.generated, q), ref = residual_series(r.route1, q);
    for (std::size_t i = 0; i < d.size(); ++i) d[i] -= ref[i];
    cols.push_back({std::string(kResidualQuantities[q].name) + "_diff", pick(d)});
  }
  cols.push_back({"moment_point_x", ox});
  cols.push_back({"moment_point_y", oy});
  return cols;
}

// the largest |value| among `pick` and its frame
struct Peak {
  double value = 0.0;
  int frame = 0;
};
Peak peak_of(const std::vector<double>& v, const std::vector<int>& frame, const std::vector<bool>& pick) {
  Peak p;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (pick[i] && (p.frame == 0 || std::abs(v[i]) > std::abs(p.value))) p = {v[i], frame[i]};
  return p;
}

// one stride, heel contact to heel contact: frames 28-96 (the next contact, 97, starts the next stride)
std::vector<bool> stride_mask(const gait::WinterStride& s) {
  std::vector<bool> pick(s.frame.size());
  for (std::size_t i = 0; i < pick.size(); ++i)
    pick[i] = s.frame[i] >= gait::kFirstStanceFrame && s.frame[i] <= gait::kLastForcePlateFrame;
  return pick;
}

// max |generated - route 1| and the largest |generated| over frames 1-96, per quantity
struct ResidualCheck {
  std::array<double, 3> max_diff{}, scale{};
};
ResidualCheck check_residuals(const gait::WinterStride& s, const gait::PelvisResiduals& r) {
  ResidualCheck c;
  for (std::size_t i : plate_rows(s))
    for (int q = 0; q < 3; ++q) {
      const double a = component(r.generated[i], q), b = component(r.route1[i], q);
      c.max_diff[static_cast<std::size_t>(q)] = std::max(c.max_diff[static_cast<std::size_t>(q)], std::abs(a - b));
      c.scale[static_cast<std::size_t>(q)] = std::max(c.scale[static_cast<std::size_t>(q)], std::abs(b));
    }
  return c;
}

void print_pelvis_summary(const gait::WinterStride& s, const gait::PelvisResiduals& r, const ResidualCheck& check) {
  std::cout << "Pelvis residuals (winter_free_pelvis: generated tau on pelvis_tx, pelvis_ty, pelvis_rz), frames 1-96:\n"
               "  the load the unmodelled body (the left half of HAT, and through it the left leg) applies to the\n"
               "  1/2 HAT; Fx, Fy in world axes, Mz about the 1/2 HAT CoM (CCW +); peak = largest |value| (frame)\n";
  std::cout << fmt::format("{:<3} {:<4} {:>10} {:>16} {:>10} {:>16} {:>10} {:>16} {:>14}\n", "qty", "unit", "stance rms",
                           "peak", "swing rms", "peak", "all rms", "peak", "|gen - route1|");
  const std::vector<bool> stride = stride_mask(s);
  std::array<double, 3> mean{};
  for (int q = 0; q < 3; ++q) {
    const std::vector<double> v = residual_series(r.generated, q);
    std::string line = fmt::format("{:<3} {:<4}", kResidualQuantities[q].name, kResidualQuantities[q].unit);
    for (const char* phase : kPhases) {
      const std::vector<bool> pick = phase_mask(s, phase);
      const Peak pk = peak_of(v, s.frame, pick);
      line += fmt::format(" {:>10.2f} {:>16}", gait::error_stats(v, pick).rms, fmt::format("{:.2f} ({})", pk.value, pk.frame));
    }
    std::cout << line << fmt::format(" {:>14.2e}\n", check.max_diff[static_cast<std::size_t>(q)]);
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!stride[i]) continue;
      sum += v[i];
      ++n;
    }
    mean[static_cast<std::size_t>(q)] = sum / std::max(n, 1);
  }
  std::cout << fmt::format("  route 1 check (Newton-Euler on the 1/2 HAT with route 1's hip load): max |difference| "
                           "{:.1e} N, {:.1e} N, {:.1e} N m\n",
                           check.max_diff[0], check.max_diff[1], check.max_diff[2]);
  std::cout << fmt::format("  mean over one stride (frames 28-96, heel contact to heel contact): Fx {:.2f} N, "
                           "Fy {:.2f} N, Mz {:.2f} N m\n",
                           mean[0], mean[1], mean[2]);
}

}  // namespace

void write_pelvis(const gait::WinterStride& s, const gait::PelvisResiduals& r, const fs::path& out) {
  const fs::path csv = out / "pelvis_residuals.csv";
  write_csv(csv, pelvis_table(s, r));
  std::cerr << fmt::format("mbgen gait: wrote {}\n", csv.string());
  const ResidualCheck check = check_residuals(s, r);
  PlotSpec spec{csv, out / "pelvis_residuals.png",
                "Pelvis residuals: the load of the rest of the body on the 1/2 HAT (winter_free_pelvis)", "t (s)", "", {}};
  spec.panels = {"residual force, world axes", "residual moment about the 1/2 HAT CoM (CCW +)"};
  spec.panel_y_labels = {"force (N)", "moment (N m)"};
  spec.series = {{"t", "Fx", "Fx generated (tau pelvis_tx)", "solid", "#1f4e9e", 0},
                 {"t", "Fy", "Fy generated (tau pelvis_ty)", "solid", "#1e8449", 0},
                 {"t", "Fx_route1", "Fx route 1 check", "dashed", "#d35400", 0},
                 {"t", "Fy_route1", "Fy route 1 check", "dashed", "#7d3c98", 0},
                 {"t", "Mz", "Mz generated (tau pelvis_rz)", "solid", "#1f4e9e", 1},
                 {"t", "Mz_route1", "Mz route 1 check", "dashed", "#d35400", 1}};
  spec.bands = {{(gait::kFirstStanceFrame - 1) * gait::kWinterDt, (gait::kLastStanceFrame - 1) * gait::kWinterDt,
                 "right stance (force plate)"}};
  spec.note = fmt::format(
      "Generated: the generalized forces on the free pelvis coordinates, from Winter's Table A.3 kinematics and the "
      "force plate.\nRoute 1 check (dashed, on top): Newton-Euler on the 1/2 HAT with route 1's hip load; max "
      "|difference| {:.1e} N, {:.1e} N, {:.1e} N m.\nFrames 1-96 (the plate has no record of the next contact, "
      "97-106).",
      check.max_diff[0], check.max_diff[1], check.max_diff[2]);
  if (plot_png(spec) == PlotOutcome::kWritten) std::cerr << fmt::format("mbgen gait: wrote {}\n", spec.png.string());
  print_pelvis_summary(s, r, check);
}

}  // namespace mbgen::cli
