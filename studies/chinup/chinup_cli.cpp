// `mbgen chinup`: the chin-up study on the default model (subject C, 2 s), and
// with --sweep the energy-against-duration curves of subjects A, B and C.
#include "chinup_cli.hpp"
#include "cli.hpp"

#include "chinup_report.hpp"
#include "chinup_study.hpp"
#include "model_io.hpp"
#include "number.hpp"
#include "resources.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

namespace mbgen::cli {

namespace {

struct ChinupOptions {
  std::string model;  ///< empty: the shipped models/chinup14.yaml (data_dir())
  std::string subject = "C";
  std::vector<std::string> sweep_subjects{"A", "B", "C"};
  std::optional<double> t2;  ///< --t2 when given
  std::vector<std::string> final_overrides;
  int samples = 1000;
  std::string sweep;
  std::string out = "out";
};

std::vector<double> parse_sweep(const std::string& spec) {
  const std::size_t a = spec.find(':'), b = spec.rfind(':');
  if (a == std::string::npos || a == b) throw UsageError("--sweep: expected FROM:TO:STEP, e.g. 0.5:2.5:0.05");
  const double from = parse_number(spec.substr(0, a), "--sweep FROM");
  const double to = parse_number(spec.substr(a + 1, b - a - 1), "--sweep TO");
  const double step = parse_number(spec.substr(b + 1), "--sweep STEP");
  if (!(from > 0.0) || !(to >= from) || !(step > 0.0)) throw UsageError("--sweep: need 0 < FROM <= TO and STEP > 0");
  const double count = std::floor((to - from) / step + 1e-9) + 1.0;
  if (count > 10000) throw UsageError("--sweep: more than 10000 durations");
  std::vector<double> d;
  for (int k = 0; k < static_cast<int>(count); ++k) d.push_back(from + step * k);
  return d;
}

void apply_overrides(const ChinupOptions& o, const Model& model, chinup::Boundary& b) {
  if (o.t2) {
    if (!std::isfinite(*o.t2) || !(*o.t2 > b.t1))
      throw UsageError(fmt::format("--t2: '{}' must be a finite time after t1 = {}", *o.t2, b.t1));
    b.t2 = *o.t2;
  }
  const std::vector<std::string> names = model.coordinate_names();
  for (const std::string& f : o.final_overrides) {
    const std::size_t eq = f.find('=');
    const std::string name = f.substr(0, eq);
    const auto it = std::find(names.begin(), names.end(), name);
    if (eq == std::string::npos || it == names.end())
      throw UsageError(fmt::format("--final '{}': expected NAME=VALUE with NAME a coordinate of {}", f, model.name));
    const auto k = it - names.begin();
    const bool hinge = model.joints[static_cast<std::size_t>(model.coordinates[static_cast<std::size_t>(k)])].type == JointType::kRevolute;
    b.q2[k] = parse_number(f.substr(eq + 1), "--final " + name) * (hinge ? M_PI / 180.0 : 1.0);
  }
}

int run_chinup(ChinupOptions o) {
  check_out_dir(o.out);
  if (o.samples < 2 || o.samples > 1000000) throw UsageError("--samples: between 2 and 1000000");
  const std::vector<double> durations = o.sweep.empty() ? std::vector<double>{} : parse_sweep(o.sweep);

  // load and check everything before writing anything
  LoadOptions load;
  load.subject = o.subject;
  if (o.model.empty()) o.model = (data_dir() / "models" / "chinup14.yaml").string();
  const Model model = load_model(o.model, load);
  chinup::Boundary boundary = chinup::read_boundary(o.model, model);
  apply_overrides(o, model, boundary);
  std::vector<Model> sweep_models;
  for (const std::string& s : o.sweep_subjects) {
    if (durations.empty()) break;
    LoadOptions l;
    l.subject = s;
    sweep_models.push_back(load_model(o.model, l));
  }

  const chinup::Result result = chinup::run(model, boundary, o.samples);
  std::filesystem::create_directories(o.out);
  chinup::remove_previous_run(o.out, o.subject);  // one run per folder: no file of an earlier run stays
  const std::filesystem::path csv = chinup::write_trajectory(o.out, o.subject, model, result.trajectory);
  chinup::plot_run(o.out, o.subject, model, result, csv);
  chinup::write_joint_table(o.out, o.subject, model, result);
  chinup::write_summary(o.out, model, {o.subject}, {result});
  chinup::print_run(std::cout, o.subject, model, result);

  if (!durations.empty()) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<chinup::SweepRow> rows;
    for (std::size_t s = 0; s < sweep_models.size(); ++s) {
      std::cerr << fmt::format("mbgen chinup: sweep subject {} ({} durations)\n", o.sweep_subjects[s], durations.size());
      for (double d : durations) {
        chinup::Boundary b = boundary;
        b.t2 = b.t1 + d;
        rows.push_back({o.sweep_subjects[s], d, chinup::energies(sweep_models[s], b, o.samples)});
      }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << fmt::format("mbgen chinup: sweep of {} plans took {:.3f} s\n", rows.size(), seconds);
    chinup::write_sweep(o.out, o.sweep_subjects, durations, rows);
    chinup::print_sweep(std::cout, o.sweep_subjects, durations, rows);
  }
  chinup::write_file_list(o.out, o.subject, !durations.empty());
  std::cerr << fmt::format("mbgen chinup: wrote CSV and PNG files under {}/\n", o.out);
  return kExitOk;
}

}  // namespace

void add_chinup_command(CLI::App& app, int& result) {
  auto o = std::make_shared<ChinupOptions>();
  CLI::App* cmd = app.add_subcommand("chinup", "Minimum-energy chin-up: plan, joint moments, bar force, powers, energies");
  cmd->add_option("--model", o->model, "chin-up model file with a studies.chinup section (default: the shipped models/chinup14.yaml)");
  cmd->add_option("--subject", o->subject, "subject of the single run")->capture_default_str();
  cmd->add_option_function<double>(
      "--t2", [o](const double& t2) { o->t2 = t2; }, "duration end time t2 in s (default: the model file's)");
  cmd->add_option("--final", o->final_overrides, "override a final position: NAME=VALUE (deg for hinges, m for slides)");
  cmd->add_option("--samples", o->samples, "time intervals per plan")->capture_default_str();
  cmd->add_option("--sweep", o->sweep, "durations FROM:TO:STEP in s for the energy sweep (Fig. 4), e.g. 0.5:2.5:0.05");
  cmd->add_option("--sweep-subjects", o->sweep_subjects, "subjects of the sweep")->capture_default_str();
  cmd->add_option("--out", o->out, "output folder")->capture_default_str();
  cmd->footer("\n" + chinup::definitions());
  cmd->callback([o, &result]() { result = report_errors([&] { return run_chinup(*o); }); });
}

}  // namespace mbgen::cli
