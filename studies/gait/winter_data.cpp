#include "winter_data.hpp"

#include "csv.hpp"

#include <fmt/format.h>

#include <cmath>

namespace mbgen::gait {
namespace {

// marker column prefixes in markers_filtered.csv for ankle, knee, hip
constexpr std::array<const char*, kNumSegments> kJointMarkers = {
    "ankle_lat_malleolus", "knee_lat_femoral_epicondyle", "hip_greater_trochanter"};
// Winter's reaction columns for the load on the distal segment at each joint
constexpr std::array<const char*, kNumSegments> kWinterColumns = {"foot_ankle", "leg_knee", "thigh_hip"};

// the frame column, checked to be 1, 2, ... and, when given, equal to `expected`
std::vector<int> frames_of(const CsvTable& t, const std::vector<int>* expected) {
  const std::vector<double> f = t.numbers("frame");
  std::vector<int> out(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    out[i] = static_cast<int>(std::lround(f[i]));
    if (out[i] != static_cast<int>(i) + 1 || static_cast<double>(out[i]) != f[i]) {
      throw DataError(fmt::format("{}: row {} has frame {}, expected {}", t.path().string(), i + 1,
                                  f[i], i + 1));
    }
  }
  if (expected && out.size() != expected->size()) {
    throw DataError(fmt::format("{}: {} frames, expected {} as in the other files", t.path().string(),
                                out.size(), expected->size()));
  }
  return out;
}

// value of (segment, parameter) in subject_parameters.csv
double parameter(const CsvTable& t, const std::vector<double>& value, const std::string& segment,
                 const std::string& name) {
  const std::vector<std::string> seg = t.text("segment");
  const std::vector<std::string> par = t.text("parameter");
  for (std::size_t i = 0; i < seg.size(); ++i) {
    if (seg[i] == segment && par[i] == name) return value[i];
  }
  throw DataError(fmt::format("{}: no row with segment '{}' and parameter '{}'", t.path().string(),
                              segment, name));
}

}  // namespace

std::string comparison_phase(int frame) {
  if (frame < 1 || frame > kLastForcePlateFrame) return "";
  return frame >= kFirstStanceFrame && frame <= kLastStanceFrame ? "stance" : "swing";
}

WinterStride load_winter(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw DataError(fmt::format("{}: data directory not found", dir.string()));
  }
  WinterStride s;
  const CsvTable plate = CsvTable::read(dir / "force_plate.csv");
  s.frame = frames_of(plate, nullptr);
  s.phase = plate.text("phase");
  const std::size_t n = s.frame.size();
  s.chain.resize(n);
  s.kinematics.resize(n);
  s.winter.resize(n);

  // ground reaction on the foot at the COP (y = 0: the plate surface)
  const auto grf_x = plate.numbers("grf_x_N");
  const auto grf_y = plate.numbers("grf_y_N");
  const auto cop_x = plate.numbers("cop_x_m");
  for (std::size_t i = 0; i < n; ++i) {
    s.chain[i].external = Load{{grf_x[i], grf_y[i]}, 0.0, {cop_x[i], 0.0}};
  }

  // segment kinematics (Table A.3): foot, leg, thigh, then the 1/2 HAT (k = kNumSegments)
  for (int k = 0; k <= kNumSegments; ++k) {
    const std::string segment = k < kNumSegments ? kSegmentNames[k] : "half_hat";
    const CsvTable t = CsvTable::read(dir / fmt::format("kinematics_{}.csv", segment));
    frames_of(t, &s.frame);
    const auto cx = t.numbers("com_x_m"), cy = t.numbers("com_y_m");
    const auto vx = t.numbers("com_vx_m_s"), vy = t.numbers("com_vy_m_s");
    const auto ax = t.numbers("com_ax_m_s2"), ay = t.numbers("com_ay_m_s2");
    const auto alpha = t.numbers("alpha_rad_s2");
    const auto theta = t.numbers("theta_deg"), omega = t.numbers("omega_rad_s");
    for (std::size_t i = 0; i < n; ++i) {
      const AngleMotion angle{theta[i] * M_PI / 180.0, omega[i], alpha[i]};
      const PointMotion com{{cx[i], cy[i]}, {vx[i], vy[i]}, {ax[i], ay[i]}};
      if (k == kNumSegments) {
        s.kinematics[i].hat = angle;
        s.kinematics[i].hat_com = com;
        continue;
      }
      s.kinematics[i].segment[k] = angle;
      s.kinematics[i].com[k] = com;
      SegmentMotion& m = s.chain[i].segments[k];
      m.com = {cx[i], cy[i]};
      m.com_acc = {ax[i], ay[i]};
      m.alpha = alpha[i];
    }
  }

  // joint centres from filtered markers (Table A.2)
  const CsvTable markers = CsvTable::read(dir / "markers_filtered.csv");
  frames_of(markers, &s.frame);
  for (int k = 0; k < kNumSegments; ++k) {
    const auto col = [&](const char* what) { return markers.numbers(fmt::format("{}_{}", kJointMarkers[k], what)); };
    const auto x = col("x_m"), y = col("y_m"), vx = col("vx_m_s"), vy = col("vy_m_s");
    const auto ax = col("ax_m_s2"), ay = col("ay_m_s2");
    for (std::size_t i = 0; i < n; ++i) {
      s.chain[i].segments[k].proximal = {x[i], y[i]};
      s.kinematics[i].joint[k] = {{x[i], y[i]}, {vx[i], vy[i]}, {ax[i], ay[i]}};
    }
  }

  // Winter's reactions and moments (Table A.5)
  const CsvTable rm = CsvTable::read(dir / "reactions_moments.csv");
  frames_of(rm, &s.frame);
  for (int k = 0; k < kNumSegments; ++k) {
    const std::string c = kWinterColumns[k];
    const auto rx = rm.numbers(c + "_Rx_N"), ry = rm.numbers(c + "_Ry_N"), mz = rm.numbers(c + "_M_Nm");
    for (std::size_t i = 0; i < n; ++i) s.winter[i][k] = JointLoad{{rx[i], ry[i]}, mz[i]};
  }

  // segment masses and inertias
  const CsvTable sp = CsvTable::read(dir / "subject_parameters.csv");
  const auto value = sp.numbers("value");
  s.body_mass = parameter(sp, value, "body", "mass");
  for (int k = 0; k <= kNumSegments; ++k) {
    const std::string segment = k < kNumSegments ? kSegmentNames[k] : "half_hat";
    SegmentParams& sp_k = k < kNumSegments ? s.params[k] : s.hat_params;
    sp_k.m = parameter(sp, value, segment, "mass");
    sp_k.I_com = parameter(sp, value, segment, "I_com");
    if (!(sp_k.m > 0.0) || !(sp_k.I_com > 0.0)) {
      throw DataError(fmt::format("{}: {} mass and I_com must be positive", sp.path().string(), segment));
    }
  }
  return s;
}

}  // namespace mbgen::gait
