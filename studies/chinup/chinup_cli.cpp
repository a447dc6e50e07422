// `mbgen chinup`: the chin-up study on the default model (subject C, 2 s), and
// with --sweep the energy-against-duration curves of subjects A, B and C.
#include "chinup_cli.hpp"
#include "cli.hpp"

#include "chinup_collocation.hpp"

#include "chinup_files.hpp"
#include "chinup_report.hpp"
#include "chinup_study.hpp"
#include "model_io.hpp"
#include "number.hpp"
#include "resources.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mbgen::cli {

namespace {

struct ChinupOptions {
  std::string model;  ///< empty: the shipped models/chinup14.yaml (data_dir())
  std::string subject = "C";
  std::vector<std::string> sweep_subjects{"A", "B", "C"};
  std::optional<double> t2;  ///< --t2 when given
  std::string preset;  ///< empty: the model file's default_preset
  std::vector<std::string> final_overrides;
  std::vector<std::string> vias;  ///< --via specs, in the order given
  int samples = 1000;
  std::string sweep;
  std::string out = "out";
  // --method collocation and its options
  std::string method = "lq";
  std::string cost = "torque";
  int nodes = 50;
  std::vector<std::string> passive;        ///< NAME[,NAME...] items as given
  std::vector<std::string> torque_limits;  ///< NAME=NM items as given
  double regularization = 10.0;
  double range_margin_deg = 30.0;
  std::string energy_form = "split";  ///< --energy-form: split or smooth
  double power_smoothing = 1.0;
  std::string hessian;  ///< empty: exact, limited-memory for the smooth energy cost
  std::vector<CLI::Option*> collocation_only;  ///< options that need --method collocation
  CLI::Option* energy_form_option = nullptr;      ///< to tell whether it was given
  CLI::Option* power_smoothing_option = nullptr;  ///< to tell whether it was given
};

// the cost as the study prints it: "torque", "energy (split)"
std::string cost_label(const ChinupOptions& o) {
  return o.cost == "energy" ? fmt::format("energy ({})", o.energy_form) : o.cost;
}

// --passive and --torque-limit by coordinate name into the settings
chinup::CollocationSettings collocation_settings(const ChinupOptions& o, const Model& model) {
  chinup::CollocationSettings s;
  s.cost = o.cost == "acceleration" ? CollocationCost::kAcceleration
           : o.cost == "energy"     ? CollocationCost::kEnergy
                                    : CollocationCost::kTorque;
  if (o.nodes < 2 || o.nodes > 2000) throw UsageError(fmt::format("--nodes: {} is not between 2 and 2000", o.nodes));
  s.intervals = o.nodes;
  const std::vector<std::string> names = model.coordinate_names();
  const auto index_of = [&](const std::string& name, const std::string& what) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end())
      throw UsageError(fmt::format("{}: '{}' is not a coordinate of {} (coordinates: {})", what, name, model.name,
                                   fmt::join(names, ", ")));
    return static_cast<int>(it - names.begin());
  };
  for (const std::string& list : o.passive) {
    std::size_t at = 0;
    while (true) {
      const std::size_t comma = std::min(list.find(',', at), list.size());
      const int k = index_of(list.substr(at, comma - at), "--passive");
      if (std::find(s.passive.begin(), s.passive.end(), k) != s.passive.end())
        throw UsageError(fmt::format("--passive: '{}' is given twice", names[static_cast<std::size_t>(k)]));
      s.passive.push_back(k);
      if (comma == list.size()) break;
      at = comma + 1;
    }
  }
  if (!o.torque_limits.empty()) s.tau_limit = Eigen::VectorXd::Constant(model.dof(), std::numeric_limits<double>::infinity());
  for (const std::string& item : o.torque_limits) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) throw UsageError(fmt::format("--torque-limit '{}': expected NAME=NM", item));
    const int k = index_of(item.substr(0, eq), "--torque-limit '" + item + "'");
    if (std::isfinite(s.tau_limit[k])) throw UsageError(fmt::format("--torque-limit: '{}' is given twice", item.substr(0, eq)));
    const double limit = parse_number(item.substr(eq + 1), "--torque-limit " + item.substr(0, eq));
    if (!(limit > 0.0)) throw UsageError(fmt::format("--torque-limit '{}': the limit must be > 0", item));
    s.tau_limit[k] = limit;
  }
  if (!(o.regularization >= 0.0) || !std::isfinite(o.regularization))
    throw UsageError(fmt::format("--regularization: {} must be finite and >= 0", o.regularization));
  if (!(o.range_margin_deg >= 0.0) || !std::isfinite(o.range_margin_deg))
    throw UsageError(fmt::format("--range-margin: {} must be finite and >= 0", o.range_margin_deg));
  if (!(o.power_smoothing > 0.0) || !std::isfinite(o.power_smoothing))
    throw UsageError(fmt::format("--power-smoothing: {} must be finite and > 0", o.power_smoothing));
  if (o.energy_form_option->count() > 0 && o.cost != "energy") throw UsageError("--energy-form needs --cost energy");
  const bool smooth = o.cost == "energy" && o.energy_form == "smooth";
  if (o.power_smoothing_option->count() > 0 && !smooth)
    throw UsageError("--power-smoothing needs --cost energy --energy-form smooth");
  s.regularization = o.regularization;
  s.range_margin = o.range_margin_deg * M_PI / 180.0;
  s.energy_form = o.energy_form == "smooth" ? CollocationEnergyForm::kSmooth : CollocationEnergyForm::kSplit;
  s.power_smoothing = o.power_smoothing;
  // the smooth energy cost's curvature eps^2 / s^3 spikes where a joint's power crosses 0:
  // with the exact Hessian Ipopt did not converge on it in 3000 iterations (bench/RESULTS.md)
  const std::string hessian = !o.hessian.empty() ? o.hessian : smooth ? "limited-memory" : "exact";
  s.hessian = hessian == "limited-memory" ? CollocationHessian::kLimitedMemory : CollocationHessian::kExact;
  return s;
}

// The collocation run: the LQ plan (as printed by the LQ run, and at the nodes), the
// collocation plan from it, the LQ run's files for the collocation plan and the comparison.
int run_collocation(const ChinupOptions& o, const Model& model, const chinup::Boundary& boundary) {
  chinup::CollocationSettings settings = collocation_settings(o, model);
  const chinup::Result lq = chinup::run(model, boundary, o.samples);
  const chinup::Result lq_nodes = chinup::run(model, boundary, settings.intervals);
  settings.progress = [](const CollocationProgress& p) {
    if (p.iteration % 10 == 0)
      std::cerr << fmt::format("mbgen chinup: ipopt iteration {:>4}: objective {:.6e}, infeasibility {:.1e}\n",
                               p.iteration, p.objective, p.infeasibility);
    return true;
  };
  std::cerr << fmt::format("mbgen chinup: collocation, cost {}, {} intervals, {} Hessian, from the LQ plan\n",
                           cost_label(o), o.nodes, collocation_hessian_name(settings.hessian));
  chinup::CollocationRun run;
  try {
    run = chinup::run_collocation(model, boundary, settings);
  } catch (const CollocationError& e) {
    throw std::runtime_error(fmt::format("collocation (cost {}, {} intervals): {}", cost_label(o), o.nodes, e.what()));
  }
  std::cerr << fmt::format(
      "mbgen chinup: ipopt: {} after {} iterations in {:.2f} s; max constraint violation {:.1e}\n",
      run.solution.status, run.solution.iterations, run.seconds, run.solution.constraint_violation);

  std::filesystem::create_directories(o.out);
  chinup::remove_previous_run(o.out, o.subject);
  const chinup::Result& r = run.result;
  const std::filesystem::path csv = chinup::write_trajectory(o.out, o.subject, model, r.trajectory);
  chinup::plot_run(o.out, o.subject, model, r, csv);
  chinup::write_joint_table(o.out, o.subject, model, r);
  chinup::write_summary(o.out, model, {o.subject}, {r});
  chinup::print_run(std::cout, o.subject, model, r);
  const std::string what = fmt::format("collocation ({} cost, {} intervals)", cost_label(o), o.nodes);
  chinup::print_comparison(std::cout, model, lq, r, what);
  Eigen::Index worst = 0;
  const Eigen::VectorXd dq = (r.trajectory.q - lq_nodes.trajectory.q).cwiseAbs().colwise().maxCoeff();
  dq.maxCoeff(&worst);
  std::cout << fmt::format("  max |q - q_LQ| over the nodes: {:.3e} ({}, {})\n", dq[worst],
                           model.coordinate_names()[static_cast<std::size_t>(worst)],
                           model.coordinate_joint(static_cast<int>(worst)).type == JointType::kRevolute ? "rad" : "m");
  std::cout << fmt::format("  ipopt: {}, {} iterations, {:.2f} s, max constraint violation {:.1e}, {} Hessian, "
                           "cost {}\n",
                           run.solution.status, run.solution.iterations, run.seconds,
                           run.solution.constraint_violation, collocation_hessian_name(settings.hessian),
                           cost_label(o));
  chinup::plot_comparison(o.out, o.subject, model, lq_nodes, lq, r, "collocation");
  chinup::write_file_list(o.out, o.subject, false);
  std::cerr << fmt::format("mbgen chinup: wrote CSV and PNG files under {}/\n", o.out);
  return kExitOk;
}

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

// the coordinate called `name` and its unit factor to SI (degrees for hinges)
std::optional<std::pair<Eigen::Index, double>> coordinate(const Model& model, const std::string& name) {
  const std::vector<std::string> names = model.coordinate_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  const auto k = it - names.begin();
  const bool hinge = model.coordinate_joint(k).type == JointType::kRevolute;
  return std::pair<Eigen::Index, double>{k, hinge ? M_PI / 180.0 : 1.0};
}

// NAME=VALUE,NAME=VALUE... into values[k] (SI); `what` names the spec in errors
void parse_assignments(const std::string& list, const Model& model, const std::string& what,
                       std::vector<std::optional<double>>& values) {
  std::size_t at = 0;
  while (true) {
    const std::size_t comma = std::min(list.find(',', at), list.size());
    const std::string item = list.substr(at, comma - at);
    const std::size_t eq = item.find('=');
    const auto c = coordinate(model, item.substr(0, eq));
    if (eq == std::string::npos || !c)
      throw UsageError(fmt::format("{}: '{}': expected NAME=VALUE with NAME a coordinate of {}", what, item, model.name));
    const auto k = static_cast<std::size_t>(c->first);
    if (values[k]) throw UsageError(fmt::format("{}: '{}' is given twice", what, item.substr(0, eq)));
    values[k] = parse_number(item.substr(eq + 1), what + " " + item.substr(0, eq)) * c->second;
    if (comma == list.size()) return;
    at = comma + 1;
  }
}

// T:NAME=DEG[,NAME=DEG...][:qd=NAME=DEG_PER_S[,...]]
chinup::Via parse_via(const std::string& spec, const Model& model, const chinup::Boundary& b, double after) {
  const std::string what = "--via '" + spec + "'";
  const std::size_t a = spec.find(':');
  const std::size_t c = a == std::string::npos ? a : spec.find(':', a + 1);
  if (a == std::string::npos || (c != std::string::npos && spec.compare(c + 1, 3, "qd=") != 0))
    throw UsageError(what + ": expected T:NAME=VALUE[,NAME=VALUE...][:qd=NAME=VALUE[,...]]");
  chinup::Via v;
  v.t = parse_number(spec.substr(0, a), what + " time");
  if (!(v.t > b.t1 && v.t < b.t2))
    throw UsageError(fmt::format("{}: time {} s is not strictly inside (t1, t2) = ({}, {})", what, v.t, b.t1, b.t2));
  if (!(v.t > after))
    throw UsageError(fmt::format("{}: time {} s is not after the previous via point's {} s (give them in increasing time)",
                                 what, v.t, after));
  const auto n = static_cast<std::size_t>(model.dof());
  v.q.resize(n);
  v.qd.resize(n);
  parse_assignments(spec.substr(a + 1, c == std::string::npos ? c : c - a - 1), model, what, v.q);
  if (c != std::string::npos) parse_assignments(spec.substr(c + 4), model, what + " qd", v.qd);
  return v;
}

void apply_overrides(const ChinupOptions& o, const Model& model, chinup::Boundary& b) {
  if (o.t2) {
    if (!std::isfinite(*o.t2) || !(*o.t2 > b.t1))
      throw UsageError(fmt::format("--t2: '{}' must be a finite time after t1 = {}", *o.t2, b.t1));
    b.t2 = *o.t2;
  }
  for (const std::string& f : o.final_overrides) {
    const std::size_t eq = f.find('=');
    const auto c = coordinate(model, f.substr(0, eq));
    if (eq == std::string::npos || !c)
      throw UsageError(fmt::format("--final '{}': expected NAME=VALUE with NAME a coordinate of {}", f, model.name));
    b.q2[c->first] = parse_number(f.substr(eq + 1), "--final " + f.substr(0, eq)) * c->second;
  }
  if (!o.vias.empty() && !o.sweep.empty())
    throw UsageError("--via and --sweep: via times are absolute, so a sweep over durations cannot keep them; give one");
  for (const std::string& spec : o.vias) b.via.push_back(parse_via(spec, model, b, b.via.empty() ? b.t1 : b.via.back().t));
}

// the preset asked for, checked against the model file's list
std::string checked_preset(const ChinupOptions& o) {
  if (o.preset.empty()) return "";
  const std::vector<std::string> names = chinup::preset_names(o.model);
  if (std::find(names.begin(), names.end(), o.preset) != names.end()) return o.preset;
  if (names.empty()) throw UsageError(fmt::format("--preset '{}': {} has no presets", o.preset, o.model));
  throw UsageError(fmt::format("--preset '{}': unknown; the presets of {} are: {}", o.preset, o.model,
                               fmt::join(names, ", ")));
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
  chinup::Boundary boundary = chinup::read_boundary(o.model, model, checked_preset(o));
  apply_overrides(o, model, boundary);
  if (o.method == "collocation") {
    if (!durations.empty()) throw UsageError("--sweep needs --method lq (a sweep plans hundreds of chin-ups)");
    if (!boundary.via.empty()) throw UsageError("--via needs --method lq");
    return run_collocation(o, model, boundary);
  }
  for (const CLI::Option* opt : o.collocation_only)
    if (opt->count() > 0) throw UsageError(opt->get_name() + " needs --method collocation");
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
  cmd->add_option("--preset", o->preset,
                  "final state preset of the model file's studies.chinup.presets (default: its default_preset; "
                  "shipped model: chinup)");
  cmd->add_option("--final", o->final_overrides,
                  "override a final position after the preset: NAME=VALUE (deg for hinges, m for slides)");
  cmd->add_option("--via", o->vias,
                  "via point of a sectional plan, repeatable, in increasing time: T:NAME=VALUE[,NAME=VALUE...]"
                  "[:qd=NAME=RATE[,...]] (T in s inside (t1, t2); deg and deg/s for hinges, m and m/s for slides)");
  cmd->add_option("--samples", o->samples, "time intervals per plan")->capture_default_str();
  cmd->add_option("--sweep", o->sweep, "durations FROM:TO:STEP in s for the energy sweep (Fig. 4), e.g. 0.5:2.5:0.05");
  cmd->add_option("--sweep-subjects", o->sweep_subjects, "subjects of the sweep")->capture_default_str();
  cmd->add_option("--out", o->out, "output folder")->capture_default_str();
  cmd->add_option("--method", o->method,
                  "lq: the paper's LQ plan (a cubic per coordinate); collocation: direct collocation on Ipopt "
                  "from the LQ plan, with the dynamics as constraints")
      ->check(CLI::IsMember({"lq", "collocation"}))
      ->capture_default_str();
  o->collocation_only.push_back(
      cmd->add_option("--cost", o->cost,
                      "collocation cost: torque (int sum_hinges tau_i^2 dt), energy (E_abs = int sum_i |P_i| dt, "
                      "see --energy-form) or acceleration (the LQ cost 1/2 int qdd^T qdd dt)")
          ->check(CLI::IsMember({"torque", "energy", "acceleration"}))
          ->capture_default_str());
  o->collocation_only.push_back(
      cmd->add_option("--nodes", o->nodes, "collocation intervals N (N + 1 nodes, t1 and t2 included), 2 to 2000")
          ->capture_default_str());
  o->collocation_only.push_back(cmd->add_option(
      "--passive", o->passive,
      "coordinates without an actuator (tau = 0 throughout), NAME[,NAME...], repeatable; e.g. hand: the grip "
      "cannot exert a moment on the bar"));
  o->collocation_only.push_back(cmd->add_option(
      "--torque-limit", o->torque_limits, "|tau| <= NM for one coordinate, NAME=NM (N m; N for slides), repeatable"));
  o->collocation_only.push_back(
      cmd->add_option("--regularization", o->regularization,
                      "r: the torque and energy costs add r/2 int qdd^T qdd dt, which rules out node-to-node "
                      "oscillations that the trapezoid rule mistakes for cheap work")
          ->capture_default_str());
  o->collocation_only.push_back(
      cmd->add_option("--range-margin", o->range_margin_deg,
                      "each hinge stays within its boundary values widened by this many degrees (the bar slides "
                      "stay at the bar)")
          ->capture_default_str());
  o->energy_form_option =
      cmd->add_option("--energy-form", o->energy_form,
                      "form of the energy cost: split (P_i = p+_i - p-_i with p+-_i >= 0 as extra variables and "
                      "rows, cost int sum_i (p+_i + p-_i) dt: E_abs exactly; 37 Ipopt iterations at N = 50) or "
                      "smooth (int sum_i sqrt(P_i^2 + eps^2) dt, see --power-smoothing; 615 iterations)")
          ->check(CLI::IsMember({"split", "smooth"}))
          ->capture_default_str();
  o->collocation_only.push_back(o->energy_form_option);
  o->power_smoothing_option =
      cmd->add_option("--power-smoothing", o->power_smoothing, "eps of the smooth energy cost (W)")
          ->capture_default_str();
  o->collocation_only.push_back(o->power_smoothing_option);
  o->collocation_only.push_back(
      cmd->add_option("--hessian", o->hessian,
                      "Hessian of the Lagrangian for Ipopt: exact (second derivatives of the cost and, by automatic "
                      "differentiation of the emitted derivatives, of the dynamics; the default) or limited-memory "
                      "(Ipopt's quasi-Newton approximation: about ten times the iterations on the torque cost; the "
                      "default for the smooth energy cost, on which Ipopt does not converge with the exact one)")
          ->check(CLI::IsMember({"exact", "limited-memory"})));
  cmd->footer(
      "Presets of the shipped models/chinup14.yaml (both reach the same final posture, the paper's\n"
      "reconstructed one; they differ in the turn the shoulder and neck make):\n"
      "  chinup         shoulder = neck = -205 deg, the paper's 155 less a full turn: the trunk's\n"
      "                 absolute angle (hand + wrist + elbow + shoulder) goes 0 -> 25 deg, a real\n"
      "                 chin-up (the default)\n"
      "  paper-literal  shoulder = neck = +155 deg as printed: the trunk's absolute angle goes\n"
      "                 0 -> 385 deg, a giant swing over the bar\n"
      "--final NAME=VALUE applies after the preset.\n"
      "\n"
      "Via points (--via) make the plan sectional: minimum-energy segments between the knots t1,\n"
      "the via times and t2, with continuous q and qd. A via point fixes the coordinates it\n"
      "names; every other coordinate takes, at that time, the value of the single-segment plan\n"
      "(the one without via points). Knot velocities not given after :qd= are free and chosen to\n"
      "minimise the cost J (then q, qd and qdd are continuous there). Example:\n"
      "  mbgen chinup --via 1.0:elbow=120,shoulder=-60 --via 1.5:elbow=160:qd=elbow=30 --out out\n"
      "--via cannot be combined with --sweep.\n"
      "\n"
      "--method collocation plans the chin-up by trapezoidal direct collocation on N intervals\n"
      "(second order) with Ipopt: q, qd, qdd, tau at the nodes, tau = inverse dynamics at every\n"
      "node, exact derivatives and Hessian (--hessian limited-memory, the default for --cost\n"
      "energy --energy-form smooth: Ipopt's quasi-Newton approximation); initial guess: the LQ plan.\n"
      "The energy cost is E_abs itself in the split form (the default: per node and joint\n"
      "P = p+ - p- with p+, p- >= 0) or sqrt(P^2 + eps^2) per joint in the smooth form.\n"
      "It writes the LQ run's files for the collocation plan (rows: the nodes), and the LQ plan\n"
      "against it: a table on stdout, chinup_S_compare.csv, chinup_S_compare_moments.png and\n"
      "chinup_S_compare_powers.png. Progress (every 10th Ipopt iteration) goes to stderr. Example:\n"
      "  mbgen chinup --method collocation --cost torque --nodes 50 --passive hand --out out\n"
      "Collocation cannot be combined with --sweep or --via.\n\n" + chinup::definitions());
  cmd->callback([o, &result]() { result = report_errors([&] { return run_chinup(*o); }); });
}

}  // namespace mbgen::cli
