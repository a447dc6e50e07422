// `mbgen gait`: joint reactions and moments over Winter's walking stride, by
// inverse dynamics (route 1: free-body diagrams; route 2: the generated
// winter_leg model), compared with Winter's Table A.5; the pelvis residuals of
// the generated winter_free_pelvis model, checked against route 1; and, with
// --prosthetic, the same stride with a prosthetic shank and foot.
#include "cli.hpp"
#include "gait_cli.hpp"

#include "csv.hpp"
#include "gait_fbd.hpp"
#include "gait_generated.hpp"
#include "gait_pelvis.hpp"
#include "gait_pelvis_report.hpp"
#include "gait_report.hpp"
#include "model_io.hpp"
#include "plot.hpp"
#include "resources.hpp"
#include "winter_data.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mbgen::cli {
namespace {

namespace fs = std::filesystem;
using gait::ChainLoads;
using gait::kNumSegments;

struct GaitOptions {
  std::string data_dir;  ///< empty: the shipped data/winter (mbgen::data_dir())
  std::string route = "fbd";
  std::string joint_centres = "com";  // route 2: com, markers or fixed
  std::string out_dir = "gait_out";
  bool prosthetic = false;        // --prosthetic given
  std::string prosthetic_model;   // its FILE (empty: the shipped one)
};


// --joint-centres: the option's words, the mode, and what it means (printed with the results)
struct CentresChoice {
  const char* word;
  gait::JointCentres mode;
  const char* meaning;
};
constexpr std::array<CentresChoice, 3> kCentres = {{
    {"com", gait::JointCentres::kComs,
     "body frames placed so that the model's CoMs follow Winter's Table A.3 CoMs; moments about the markers"},
    {"markers", gait::JointCentres::kMarkers, "joint centres on the hip, knee and ankle markers"},
    {"fixed", gait::JointCentres::kFixedLengths,
     "hip on its marker, fixed thigh and shank lengths; moments about the markers"},
}};

const CentresChoice& centres_choice(const std::string& word) {
  for (const CentresChoice& c : kCentres)
    if (word == c.word) return c;
  throw UsageError("unknown --joint-centres " + word);
}

// One way of computing the joint loads ("fbd" or "generated"); its columns and
// summary rows follow from `name`.
struct RouteResult {
  std::string name;
  std::vector<ChainLoads> loads;  // per frame
};

using gait_report::component;
using gait_report::kPhases;
using gait_report::kQuantities;
using gait_report::phase_mask;

std::vector<double> series(const std::vector<ChainLoads>& loads, int joint, int q) {
  std::vector<double> out;
  out.reserve(loads.size());
  for (const ChainLoads& l : loads) out.push_back(component(l[joint], q));
  return out;
}

std::vector<ChainLoads> run_fbd(const gait::WinterStride& s) {
  std::vector<ChainLoads> loads;
  loads.reserve(s.chain.size());
  for (const gait::ChainFrame& f : s.chain) loads.push_back(gait::chain_inverse_dynamics(s.params, f));
  return loads;
}

std::vector<CsvColumn> gait_table(const gait::WinterStride& s, const std::vector<RouteResult>& routes) {
  std::vector<double> frame, t, grf_x, grf_y;
  for (std::size_t i = 0; i < s.frame.size(); ++i) {
    frame.push_back(s.frame[i]);
    t.push_back((s.frame[i] - 1) * gait::kWinterDt);
    grf_x.push_back(s.chain[i].external.F.x());
    grf_y.push_back(s.chain[i].external.F.y());
  }
  std::vector<CsvColumn> cols = {{"frame", frame}, {"t", t}, {"phase", s.phase},
                                 {"grf_x", grf_x}, {"grf_y", grf_y}};
  const auto each = [&](const auto& add) {
    for (int j = 0; j < kNumSegments; ++j)
      for (int q = 0; q < 3; ++q) add(fmt::format("{}_{}", gait::kJointNames[j], kQuantities[q].name), j, q);
  };
  for (const RouteResult& r : routes) {
    each([&](const std::string& base, int j, int q) { cols.push_back({base + "_" + r.name, series(r.loads, j, q)}); });
  }
  each([&](const std::string& base, int j, int q) { cols.push_back({base + "_winter", series(s.winter, j, q)}); });
  for (const RouteResult& r : routes) {
    each([&](const std::string& base, int j, int q) {
      std::vector<double> ours = series(r.loads, j, q), ref = series(s.winter, j, q);
      for (std::size_t i = 0; i < ours.size(); ++i) ours[i] -= ref[i];
      cols.push_back({base + "_err_" + r.name, ours});
    });
  }
  return cols;
}

struct SummaryRow {
  std::string route, joint, quantity, unit, phase;
  gait::ErrorStats stats;
};

std::vector<SummaryRow> summarize(const gait::WinterStride& s, const std::vector<RouteResult>& routes) {
  std::vector<SummaryRow> rows;
  for (const RouteResult& r : routes)
    for (int j = 0; j < kNumSegments; ++j)
      for (int q = 0; q < 3; ++q) {
        std::vector<double> e = series(r.loads, j, q), ref = series(s.winter, j, q);
        for (std::size_t i = 0; i < e.size(); ++i) e[i] -= ref[i];
        for (const char* phase : kPhases) {
          rows.push_back({r.name, gait::kJointNames[j], kQuantities[q].name, kQuantities[q].unit, phase,
                          gait::error_stats(e, phase_mask(s, phase))});
        }
      }
  return rows;
}

std::vector<CsvColumn> summary_table(const std::vector<SummaryRow>& rows) {
  CsvColumn route{"route", std::vector<std::string>{}}, joint{"joint", std::vector<std::string>{}},
      qty{"quantity", std::vector<std::string>{}}, unit{"unit", std::vector<std::string>{}},
      phase{"phase", std::vector<std::string>{}}, n{"frames", std::vector<double>{}},
      rms{"rms", std::vector<double>{}}, max{"max_abs", std::vector<double>{}};
  const auto text = [](CsvColumn& c, const std::string& v) { std::get<1>(c.values).push_back(v); };
  const auto num = [](CsvColumn& c, double v) { std::get<0>(c.values).push_back(v); };
  for (const SummaryRow& r : rows) {
    text(route, r.route), text(joint, r.joint), text(qty, r.quantity), text(unit, r.unit), text(phase, r.phase);
    num(n, r.stats.n), num(rms, r.stats.rms), num(max, r.stats.max_abs);
  }
  return {route, joint, qty, unit, phase, n, rms, max};
}

void print_summary(const std::vector<SummaryRow>& rows) {
  std::cout << "Joint loads vs Winter Table A.5 (frames 1-96; stance 28-69, swing 1-27 and 70-96)\n";
  std::cout << fmt::format("{:<9} {:<6} {:<3} {:<4} {:>11} {:>9} {:>11} {:>9} {:>11} {:>9}\n", "route",
                           "joint", "qty", "unit", "stance rms", "max", "swing rms", "max", "all rms", "max");
  for (std::size_t i = 0; i + 2 < rows.size(); i += kPhases.size()) {
    const SummaryRow& r = rows[i];
    std::cout << fmt::format("{:<9} {:<6} {:<3} {:<4} {:>11.3f} {:>9.3f} {:>11.3f} {:>9.3f} {:>11.3f} {:>9.3f}\n",
                             r.route, r.joint, r.quantity, r.unit, rows[i].stats.rms, rows[i].stats.max_abs,
                             rows[i + 1].stats.rms, rows[i + 1].stats.max_abs, rows[i + 2].stats.rms,
                             rows[i + 2].stats.max_abs);
  }
}

// the report's charts: GRF, then forces and moment at each joint, ours against Winter
std::vector<PlotSpec> charts(const fs::path& csv, const fs::path& out, const std::vector<RouteResult>& routes) {
  std::vector<PlotSpec> specs;
  specs.push_back({csv, out / "gait_grf.png", "Ground reaction force on the foot (Winter Table A.5)", "t (s)",
                   "force (N)", {{"t", "grf_x", "GRF x (forward)"}, {"t", "grf_y", "GRF y (up)"}}});
  for (int j = 0; j < kNumSegments; ++j) {
    const std::string joint = gait::kJointNames[j];
    PlotSpec forces{csv, out / ("gait_" + joint + "_force.png"),
                    fmt::format("{} reaction force on the {}", joint, gait::kSegmentNames[j]), "t (s)", "force (N)", {}};
    PlotSpec moment{csv, out / ("gait_" + joint + "_moment.png"),
                    fmt::format("{} moment on the {} (CCW +)", joint, gait::kSegmentNames[j]), "t (s)", "moment (N m)", {}};
    for (const char* q : {"Fx", "Fy"}) {
      for (const RouteResult& r : routes) {
        forces.series.push_back({"t", fmt::format("{}_{}_{}", joint, q, r.name), fmt::format("{} {}", q, r.name)});
      }
      forces.series.push_back({"t", fmt::format("{}_{}_winter", joint, q), fmt::format("{} Winter", q), "dashed"});
    }
    for (const RouteResult& r : routes) moment.series.push_back({"t", joint + "_M_" + r.name, "M " + r.name});
    moment.series.push_back({"t", joint + "_M_winter", "M Winter", "dashed"});
    specs.push_back(forces);
    specs.push_back(moment);
  }
  return specs;
}

// --prosthetic: human and prosthetic leg (both route 2), their difference, and peaks
struct ProstheticStudy {
  std::string model;
  std::vector<ChainLoads> human, prosthetic;
};

std::vector<CsvColumn> prosthetic_table(const gait::WinterStride& s, const ProstheticStudy& p) {
  std::vector<double> frame, t;
  for (int f : s.frame) frame.push_back(f), t.push_back((f - 1) * gait::kWinterDt);
  std::vector<CsvColumn> cols = {{"frame", frame}, {"t", t}, {"phase", s.phase}};
  for (int j = 0; j < kNumSegments; ++j)
    for (int q = 0; q < 3; ++q) {
      const std::string base = fmt::format("{}_{}", gait::kJointNames[j], kQuantities[q].name);
      std::vector<double> h = series(p.human, j, q), pr = series(p.prosthetic, j, q), d = pr;
      for (std::size_t i = 0; i < d.size(); ++i) d[i] -= h[i];
      cols.push_back({base + "_human", h});
      cols.push_back({base + "_prosthetic", pr});
      cols.push_back({base + "_diff", d});
    }
  return cols;
}

// peak joint loads over frames 1-96, one row per model and joint (FEA boundary conditions)
std::vector<CsvColumn> peaks_table(const gait::WinterStride& s, const ProstheticStudy& p) {
  CsvColumn model{"model", std::vector<std::string>{}}, joint{"joint", std::vector<std::string>{}};
  std::vector<CsvColumn> num = {{"max_abs_F_N", std::vector<double>{}}, {"Fx_N", std::vector<double>{}},
                                {"Fy_N", std::vector<double>{}},        {"F_frame", std::vector<double>{}},
                                {"F_t_s", std::vector<double>{}},       {"max_abs_M_Nm", std::vector<double>{}},
                                {"M_Nm", std::vector<double>{}},        {"M_frame", std::vector<double>{}},
                                {"M_t_s", std::vector<double>{}}};
  const std::vector<bool> pick = phase_mask(s, "all");
  for (const auto& [name, loads] : {std::pair{"human", &p.human}, std::pair{"prosthetic", &p.prosthetic}}) {
    const auto peaks = gait::peak_loads(*loads, s.frame, pick);
    for (int j = 0; j < kNumSegments; ++j) {
      const gait::PeakLoad& pk = peaks[static_cast<std::size_t>(j)];
      std::get<1>(model.values).push_back(name);
      std::get<1>(joint.values).push_back(gait::kJointNames[j]);
      const double v[] = {pk.F.norm(), pk.F.x(), pk.F.y(), double(pk.force_frame), (pk.force_frame - 1) * gait::kWinterDt,
                          std::abs(pk.M), pk.M, double(pk.moment_frame), (pk.moment_frame - 1) * gait::kWinterDt};
      for (std::size_t c = 0; c < num.size(); ++c) std::get<0>(num[c].values).push_back(v[c]);
    }
  }
  num.insert(num.begin(), {model, joint});
  return num;
}

void write_prosthetic(const gait::WinterStride& s, const ProstheticStudy& p, const fs::path& out) {
  const fs::path csv = out / "gait_prosthetic.csv", peaks = out / "gait_prosthetic_peaks.csv";
  write_csv(csv, prosthetic_table(s, p));
  write_csv(peaks, peaks_table(s, p));
  std::cerr << fmt::format("mbgen gait: wrote {} and {}\n", csv.string(), peaks.string());
  for (int j = 0; j < kNumSegments; ++j) {
    const std::string joint = gait::kJointNames[j];
    PlotSpec spec{csv, out / ("gait_prosthetic_" + joint + ".png"),
                  fmt::format("{} loads, human vs prosthetic leg (route 2)", joint), "t (s)", "N, N m", {}};
    for (int q = 0; q < 3; ++q)
      for (const char* m : {"human", "prosthetic"}) {
        spec.series.push_back({"t", fmt::format("{}_{}_{}", joint, kQuantities[q].name, m),
                               fmt::format("{} {}", kQuantities[q].name, m), std::string(m) == "human" ? "solid" : "dashed"});
      }
    if (plot_png(spec) == PlotOutcome::kSkippedNoGnuplot) break;
    std::cerr << fmt::format("mbgen gait: wrote {}\n", spec.png.string());
  }
  std::cout << fmt::format("Prosthetic ({}) minus human, frames 1-96: max |difference|\n", p.model);
  const std::vector<bool> pick = phase_mask(s, "all");
  for (int j = 0; j < kNumSegments; ++j)
    for (int q = 0; q < 3; ++q) {
      std::vector<double> d = series(p.prosthetic, j, q), h = series(p.human, j, q);
      for (std::size_t i = 0; i < d.size(); ++i) d[i] -= h[i];
      const gait::ErrorStats e = gait::error_stats(d, pick);
      std::cout << fmt::format("  {:<6} {:<3} {:>8.2f} {} (rms {:.2f})\n", gait::kJointNames[j], kQuantities[q].name,
                               e.max_abs, kQuantities[q].unit, e.rms);
    }
}

int run_gait(GaitOptions opt) {
  const CentresChoice& centres = centres_choice(opt.joint_centres);
  check_out_dir(opt.out_dir);
  gait::WinterStride stride;
  ProstheticStudy study;
  try {
    if (opt.data_dir.empty()) opt.data_dir = (mbgen::data_dir() / "data" / "winter").string();
    stride = gait::load_winter(opt.data_dir);
    if (opt.prosthetic) {
      study.model = opt.prosthetic_model.empty()
                        ? (mbgen::data_dir() / "models" / "winter_leg_prosthetic.yaml").string()
                        : opt.prosthetic_model;
      const gait::leg::Parameters<> p = gait::load_leg_parameters(study.model);
      // the body frames follow the human leg's CoMs (the data's); the prosthetic's own CoMs move with them
      const gait::leg::Parameters<> human = gait::leg::default_parameters();
      study.human = gait::run_generated(stride, human, centres.mode);
      study.prosthetic = gait::run_generated(stride, p, centres.mode, gait::com_offsets(human));
    }
  } catch (const std::invalid_argument& e) {  // a model of the wrong shape
    throw UsageError(e.what());
  }
  std::cerr << fmt::format("mbgen gait: {} frames read from {}\n", stride.frame.size(), opt.data_dir);

  std::vector<RouteResult> routes;
  if (opt.route != "generated") routes.push_back({"fbd", run_fbd(stride)});
  if (opt.route != "fbd") {
    routes.push_back({"generated", gait::run_generated(stride, gait::leg::default_parameters(), centres.mode)});
  }
  const std::vector<CsvColumn> table = gait_table(stride, routes);
  const std::vector<SummaryRow> rows = summarize(stride, routes);
  // the pelvis residuals need route 1's hip load for their check, whatever --route says
  const std::vector<ChainLoads> fbd = opt.route != "generated" ? routes.front().loads : run_fbd(stride);
  const gait::PelvisResiduals residuals =
      gait::run_pelvis_residuals(stride, fbd, gait::pelvis::default_parameters());

  // every input has been read and checked: only now touch the output folder
  const fs::path out = opt.out_dir;
  fs::create_directories(out);
  const fs::path csv = out / "gait.csv";
  write_csv(csv, table);
  write_csv(out / "gait_summary.csv", summary_table(rows));
  std::cerr << fmt::format("mbgen gait: wrote {} and {}\n", csv.string(), (out / "gait_summary.csv").string());
  for (const PlotSpec& spec : charts(csv, out, routes)) {
    if (plot_png(spec) == PlotOutcome::kSkippedNoGnuplot) break;
    std::cerr << fmt::format("mbgen gait: wrote {}\n", spec.png.string());
  }
  if (opt.route != "fbd" || opt.prosthetic) {
    std::cout << fmt::format("Route 2 joint centres: {} ({})\n", centres.word, centres.meaning);
  }
  print_summary(rows);
  write_pelvis(stride, residuals, out);
  if (opt.prosthetic) write_prosthetic(stride, study, out);
  return kExitOk;
}

}  // namespace

void add_gait_command(CLI::App& app, int& result) {
  auto opt = std::make_shared<GaitOptions>();
  CLI::App* cmd = app.add_subcommand(
      "gait", "Joint loads over Winter's walking stride, compared with Table A.5, and the pelvis residuals of "
              "the free-pelvis model winter_free_pelvis (pelvis_residuals.csv/.png)");
  cmd->add_option("--data", opt->data_dir, "folder with Winter's CSVs (default: the shipped data/winter)");
  cmd->add_option("--route", opt->route,
                  "fbd (route 1, free-body diagrams), generated (route 2, the generated winter_leg model: "
                  "tau = M qdd + V + G - J^T F) or both")
      ->check(CLI::IsMember({"fbd", "generated", "both"}))
      ->capture_default_str();
  cmd->add_option("--joint-centres", opt->joint_centres,
                  "how route 2 (and --prosthetic) chooses the hip and phantom knee/ankle translations: "
                  "com (the model's CoMs follow Winter's Table A.3 CoMs, moments moved to the markers; "
                  "so route 2 equals route 1: RMS vs Table A.5 at most 0.14 N m and 0.05 N), markers "
                  "(joint centres on the markers; the rigid segments then miss Winter's CoMs: RMS up to "
                  "1.15 N m and 2.83 N) or fixed (hip on its marker, fixed segment lengths: up to 2.21 N m "
                  "and 5.65 N). With --prosthetic, com places the frames by the human leg's CoMs")
      ->check(CLI::IsMember({"com", "markers", "fixed"}))
      ->capture_default_str();
  cmd->add_option("--out", opt->out_dir, "output folder")->capture_default_str();
  CLI::Option* prosthetic =
      cmd->add_option("--prosthetic", opt->prosthetic_model,
                      "also run route 2 with a prosthetic shank and foot from FILE (default "
                      "models/winter_leg_prosthetic.yaml; a winter_leg-shaped model) and write "
                      "gait_prosthetic.csv (<joint>_<Fx|Fy|M>_{human,prosthetic,diff}), "
                      "gait_prosthetic_peaks.csv (per model and joint: max |F| with Fx, Fy, max |M|, "
                      "their frames and times over frames 1-96, for FEA boundary conditions) and "
                      "gait_prosthetic_<joint>.png")
          ->expected(0, 1);
  cmd->callback([opt, prosthetic, &result] {
    opt->prosthetic = prosthetic->count() > 0;
    result = report_errors([&] { return run_gait(*opt); });
  });
}

}  // namespace mbgen::cli
