// `mbgen kinematics MODEL --motion CSV --out DIR`: world-frame kinematics of
// every body along a prescribed motion, for any model at run time. The model's
// kinematics are derived symbolically once, compiled into a flat instruction
// list (evaluator.hpp) and run per sample.
#include "cli.hpp"

#include "csv.hpp"
#include "evaluator.hpp"
#include "kinematics.hpp"
#include "mimic.hpp"
#include "model_io.hpp"
#include "plot.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace mbgen::cli {
namespace {

namespace fs = std::filesystem;

struct KinematicsCliOptions {
  std::string model;
  std::string motion;
  std::string out;
  std::string subject;
};

constexpr double kDegree = 3.14159265358979323846 / 180.0;
constexpr std::array<const char*, 3> kLevels = {"q", "qd", "qdd"};

// The quantities written per body: CSV suffixes and chart labels.
struct Quantity {
  const char* suffix;  ///< column name: <body>_<suffix><x|y|z>
  const char* file;    ///< chart: <body>_<file>.png
  const char* title;
  const char* unit;
};
constexpr std::array<Quantity, 5> kQuantities = {{{"", "position", "CoM position", "m"},
                                                  {"w", "angular_velocity", "angular velocity", "rad/s"},
                                                  {"v", "velocity", "CoM velocity", "m/s"},
                                                  {"alpha", "angular_acceleration", "angular acceleration", "rad/s^2"},
                                                  {"a", "acceleration", "CoM acceleration", "m/s^2"}}};
constexpr std::array<const char*, 3> kAxes = {"x", "y", "z"};

/// The motion: time and, per coordinate, q, qd, qdd in SI units (rad or m).
struct Motion {
  std::vector<double> t;
  std::vector<std::vector<double>> values;  ///< [level * n + coordinate][sample]
};

// Column "<level>_<name>" in SI units or "<level>_<name>_deg" in degrees
// (deg, deg/s, deg/s^2); exactly one of the two must be present.
std::vector<double> read_coordinate(const CsvTable& table, const std::string& level, const std::string& name) {
  const std::string si = level + "_" + name, deg = si + "_deg";
  const bool has_si = table.has_column(si), has_deg = table.has_column(deg);
  if (has_si && has_deg)
    throw DataError(fmt::format("{}:1: columns '{}' and '{}' both given; keep one", table.path().string(), si, deg));
  if (!has_si && !has_deg)
    throw DataError(fmt::format("{}:1: no column '{}' (or '{}' in degrees) for coordinate '{}'", table.path().string(),
                                si, deg, name));
  std::vector<double> v = table.numbers(has_si ? si : deg);
  if (has_deg)
    for (double& x : v) x *= kDegree;
  return v;
}

Motion read_motion(const fs::path& path, const Model& model) {
  const CsvTable table = CsvTable::read(path);
  if (table.rows() == 0) throw DataError(fmt::format("{}: no samples (only a header)", path.string()));
  const std::vector<std::string> names = model.coordinate_names();
  // a coordinate column that names no coordinate is a typo, not extra data
  for (std::size_t j = 0; j < table.header().size(); ++j) {
    const std::string& h = table.header()[j];
    for (const char* level : kLevels) {
      const std::string prefix = std::string(level) + "_";
      if (h.rfind(prefix, 0) != 0) continue;
      std::string name = h.substr(prefix.size());
      if (name.size() > 4 && name.compare(name.size() - 4, 4, "_deg") == 0) name.resize(name.size() - 4);
      if (std::find(names.begin(), names.end(), name) == names.end())
        throw DataError(fmt::format("{}:1: column {} '{}': model {} has no coordinate '{}'", path.string(), j + 1, h,
                                    model.name, name));
    }
  }
  Motion m;
  m.t = table.numbers("t");
  for (std::size_t i = 1; i < m.t.size(); ++i)
    if (!(m.t[i] > m.t[i - 1]))
      throw DataError(fmt::format("{}:{}: column 't': time {} does not increase (previous {})", path.string(), i + 2,
                                  m.t[i], m.t[i - 1]));
  // a mimic joint follows the joint it mimics: q = a q_s + b, qd = a qd_s, qdd = a qdd_s
  const MimicReduction r = mimic_reduction(model);
  for (std::size_t level = 0; level < kLevels.size(); ++level)
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::size_t source = r.followed(k);
      if (source == k) {
        m.values.push_back(read_coordinate(table, kLevels[level], names[k]));
        continue;
      }
      for (const char* suffix : {"", "_deg"}) {
        const std::string column = std::string(kLevels[level]) + "_" + names[k] + suffix;
        if (table.has_column(column))
          throw DataError(fmt::format("{}:1: column '{}': '{}' is a mimic joint, its motion follows '{}' ({} * q {})",
                                      path.string(), column, names[k], names[source], r.factor[k],
                                      plus_offset(r.offset[k])));
      }
      m.values.emplace_back();  // filled below, once its source is read
    }
  for (std::size_t level = 0; level < kLevels.size(); ++level)
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::size_t source = r.followed(k);
      if (source == k) continue;
      const std::vector<double>& from = m.values[level * names.size() + source];
      std::vector<double>& to = m.values[level * names.size() + k];
      for (const double x : from) to.push_back(r.factor[k] * x + (level == 0 ? r.offset[k] : 0.0));
    }
  return m;
}

// Per body (the fixed root excepted): CoM position, omega, CoM velocity, alpha, CoM acceleration.
std::vector<GiNaC::ex> kinematics_outputs(const Kinematics& kin, std::size_t bodies) {
  std::vector<GiNaC::ex> out;
  for (std::size_t b = 1; b < bodies; ++b)
    for (const sym::Vec3* v : {&kin.pose[b].com, &kin.velocity[b].angular, &kin.velocity[b].com,
                               &kin.acceleration[b].angular, &kin.acceleration[b].com})
      out.insert(out.end(), v->begin(), v->end());
  return out;
}

std::string column_name(const std::string& body, const Quantity& q, const char* axis) {
  return fmt::format("{}_{}{}", body, q.suffix, axis);
}

bool all_zero(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0; });
}

int run_kinematics(const KinematicsCliOptions& o) {
  check_out_dir(o.out);
  LoadOptions load;
  load.subject = o.subject;
  const Model model = load_model(o.model, load);
  const Motion motion = read_motion(o.motion, model);

  // derive once, compile to a flat program
  const SymModel sm(model, ParamMode::kNumeric);
  Program program;
  const Kinematics kin = derive_kinematics(sm, joint_frames(sm, program), program, KinematicsOrder::kAcceleration);
  std::vector<GiNaC::ex> inputs;
  for (const auto* level : {&sm.q, &sm.qd, &sm.qdd}) inputs.insert(inputs.end(), level->begin(), level->end());
  CompiledProgram compiled(program, inputs, kinematics_outputs(kin, model.bodies.size()));

  const std::size_t samples = motion.t.size(), n_out = 15 * (model.bodies.size() - 1);
  std::vector<std::vector<double>> results(n_out, std::vector<double>(samples));
  std::vector<double> in(inputs.size());
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t s = 0; s < samples; ++s) {
    for (std::size_t k = 0; k < in.size(); ++k) in[k] = motion.values[k][s];
    const std::vector<double> r = compiled.run(in);
    for (std::size_t k = 0; k < n_out; ++k) results[k][s] = r[k];
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << fmt::format("mbgen kinematics: {} samples, {} instructions, {:.3g} s ({:.3g} samples/s)\n", samples,
                           compiled.instructions(), elapsed, elapsed > 0 ? samples / elapsed : 0.0);

  // every input has been read and checked: only now touch the output folder
  std::vector<CsvColumn> columns{{"t", motion.t}};
  for (std::size_t b = 1, k = 0; b < model.bodies.size(); ++b)
    for (const Quantity& q : kQuantities)
      for (const char* axis : kAxes) columns.push_back({column_name(model.bodies[b].name, q, axis), results[k++]});
  const fs::path out(o.out);
  fs::create_directories(out);
  const fs::path csv = out / "kinematics.csv";
  write_csv(csv, columns);
  std::cerr << fmt::format("mbgen kinematics: wrote {}\n", csv.string());

  // one chart per body and quantity, components that are not identically zero
  for (std::size_t b = 1, k = 0; b < model.bodies.size(); ++b) {
    const std::string& body = model.bodies[b].name;
    for (const Quantity& q : kQuantities) {
      PlotSpec spec{csv, out / fmt::format("{}_{}.png", body, q.file),
                    fmt::format("{}: {} (world frame)", body, q.title), "t (s)", fmt::format("{} ({})", q.title, q.unit), {}};
      for (const char* axis : kAxes) {
        if (!all_zero(results[k++])) spec.series.push_back({"t", column_name(body, q, axis), axis});
      }
      if (spec.series.empty()) continue;
      if (plot_png(spec) == PlotOutcome::kSkippedNoGnuplot) return kExitOk;
      std::cerr << fmt::format("mbgen kinematics: wrote {}\n", spec.png.string());
    }
  }
  return kExitOk;
}

}  // namespace

void add_kinematics_command(CLI::App& app, int& result) {
  auto opts = std::make_shared<KinematicsCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "kinematics", "World-frame CoM positions, velocities, accelerations and angular rates of every body along a motion");
  cmd->add_option("MODEL", opts->model, "model file (.yaml, .yml or .urdf)")->required();
  cmd->add_option("--motion", opts->motion,
                  "CSV with columns t and q_<name>, qd_<name>, qdd_<name> per coordinate (rad, rad/s, rad/s^2 or m, "
                  "m/s, m/s^2); a name ending in _deg (q_hip_deg) is in deg, deg/s, deg/s^2; mimic joints follow "
                  "their joints (no columns)")
      ->required();
  cmd->add_option("--out", opts->out, "output folder: kinematics.csv (per body <body>_x.._z CoM position, _wx.. angular velocity, _vx.. CoM velocity, "
                  "_alphax.. angular acceleration, _ax.. CoM acceleration; world frame) and PNGs <body>_<quantity>.png")->required();
  cmd->add_option("--subject", opts->subject, "subject to scale a YAML model for (default: the file's)");
  cmd->callback([opts, &result]() { result = report_errors([&] { return run_kinematics(*opts); }); });
}

}  // namespace mbgen::cli
