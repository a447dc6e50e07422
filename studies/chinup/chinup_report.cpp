#include "chinup_report.hpp"
#include "chinup_collocation.hpp"

#include "atomic_file.hpp"
#include "csv.hpp"
#include "plot.hpp"

#include <mbgen/rnea.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <ostream>
#include <stdexcept>

namespace mbgen::chinup {

namespace fs = std::filesystem;

namespace {

bool is_hinge(const Model& m, int k) {
  return m.coordinate_joint(k).type == JointType::kRevolute;
}

std::vector<double> column(const Eigen::MatrixXd& m, int k) {
  std::vector<double> v(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) v[static_cast<std::size_t>(i)] = m(i, k);
  return v;
}

// a coordinate "does not move" when its range over the plan is below this (rad or m)
constexpr double kStill = 1e-9;
// two curves are drawn as one when they differ by less than this, relative to 1 + their
// largest value: far below what a plot can show, and above the solver's tolerance (the
// collocation plan's left and right legs differ by ~6e-6 N m of 37, which drawn apart
// would hide one curve under the other)
constexpr double kSameCurve = 1e-6;

bool moves(const Eigen::MatrixXd& m, int k) { return m.col(k).maxCoeff() - m.col(k).minCoeff() > kStill; }

// coordinates with equal columns of `m` gathered, in coordinate order
std::vector<std::vector<int>> equal_curves(const Eigen::MatrixXd& m, const std::vector<int>& coords) {
  std::vector<std::vector<int>> groups;
  for (const int k : coords) {
    bool placed = false;
    for (auto& g : groups) {
      if ((m.col(g.front()) - m.col(k)).cwiseAbs().maxCoeff() < kSameCurve * (1.0 + m.col(k).cwiseAbs().maxCoeff())) {
        g.push_back(k);
        placed = true;
        break;
      }
    }
    if (!placed) groups.push_back({k});
  }
  return groups;
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? sep : "") + parts[i];
  return s;
}

std::string names_of(const Model& model, const std::vector<int>& coords, const std::string& sep) {
  const std::vector<std::string> names = model.coordinate_names();
  std::vector<std::string> parts;
  for (const int k : coords) parts.push_back(names[static_cast<std::size_t>(k)]);
  return join(parts, sep);
}

// `text` broken into lines of at most `width` characters at spaces
std::string wrap(const std::string& text, std::size_t width = 125) {
  std::string out, line;
  std::size_t from = 0;
  while (from < text.size()) {
    std::size_t sp = text.find(' ', from);
    if (sp == std::string::npos) sp = text.size();
    const std::string word = text.substr(from, sp - from);
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    from = sp + 1;
  }
  return out + line;
}

// line styles that tell curves apart by colour and, in grey print, by dash
const char* const kDashes[] = {"solid", "dashed", "dashdot", "dotted"};

// the upper body (hands to shoulders, head) and the bar slides go in the top
// panel of Fig. 3c/3d, the trunk and legs in the bottom one
int panel_of(const Model& model, int k) {
  const std::vector<std::string> names = model.coordinate_names();
  const auto waist = std::find(names.begin(), names.end(), "waist");
  return waist != names.end() && k >= static_cast<int>(waist - names.begin()) ? 1 : 0;
}

// one line per group of equal curves; the panels that end up empty are dropped
void add_groups(PlotSpec& spec, const Model& model, const Eigen::MatrixXd& m, const std::vector<int>& coords,
                const std::string& prefix) {
  const std::vector<std::string> names = model.coordinate_names();
  std::vector<int> used(std::max<std::size_t>(1, spec.panels.size()), 0);
  std::size_t style = 0;
  for (const std::vector<int>& g : equal_curves(m, coords)) {
    PlotSeries s{"t", prefix + names[static_cast<std::size_t>(g.front())], names_of(model, g, " = ")};
    s.dash = kDashes[style % std::size(kDashes)];
    s.panel = spec.panels.empty() ? 0 : panel_of(model, g.front());
    ++used[static_cast<std::size_t>(s.panel)];
    spec.series.push_back(s);
    ++style;
  }
  // colours come from plot.cpp's palette by position in the chart; empty panels go
  if (spec.panels.size() > 1 && std::find(used.begin(), used.end(), 0) != used.end()) {
    std::vector<std::string> kept;
    std::vector<int> renumber(used.size(), 0);
    for (std::size_t p = 0; p < used.size(); ++p) {
      renumber[p] = static_cast<int>(kept.size());
      if (used[p]) kept.push_back(spec.panels[p]);
    }
    for (PlotSeries& s : spec.series) s.panel = renumber[static_cast<std::size_t>(s.panel)];
    spec.panels = kept.size() > 1 ? kept : std::vector<std::string>{};
    if (spec.panels.empty())
      for (PlotSeries& s : spec.series) s.panel = 0;
  }
}

std::string fmt_value(const Model& model, const Eigen::MatrixXd& q, int k) {
  return is_hinge(model, k) ? fmt::format("{:.1f} deg", q(0, k) * 180.0 / M_PI) : fmt::format("{:.3f} m", q(0, k));
}

// Fig. 2: the body at six phases, side by side in x-z, each with its own bar.
void plot_sticks(const fs::path& out, const std::string& subject, const Model& model, const Result& result) {
  const Trajectory& tr = result.trajectory;
  const double t1 = tr.t[0], t2 = tr.t[tr.t.size() - 1];
  constexpr int kPhases = 6;
  constexpr double kGap = 0.35;  // m between the widest points of neighbouring phases
  const char* const colours[kPhases] = {"#1f4e9e", "#138d90", "#1e8449", "#b7950b", "#d35400", "#c0392b"};
  struct Segment {
    Eigen::Vector3d a, b;
  };
  std::vector<std::vector<Segment>> phases(kPhases);
  std::vector<double> times(kPhases);
  for (int ph = 0; ph < kPhases; ++ph) {
    const double t = t1 + (t2 - t1) * ph / (kPhases - 1);
    times[static_cast<std::size_t>(ph)] = t;
    const auto k = static_cast<Eigen::Index>(std::lround((t - t1) / (t2 - t1) * static_cast<double>(tr.t.size() - 1)));
    const std::vector<Eigen::Isometry3d> pose = body_poses(model, tr.q.row(k).transpose());
    // each joint: a segment from the parent's frame to the child's; leaf
    // bodies are drawn to twice their CoM (head top, toes)
    for (const Joint& j : model.joints) {
      const Eigen::Vector3d a = pose[static_cast<std::size_t>(j.parent)].translation();
      const Eigen::Vector3d b = pose[static_cast<std::size_t>(j.child)].translation();
      if ((a - b).norm() > 0.0) phases[static_cast<std::size_t>(ph)].push_back({a, b});
      bool leaf = true;
      for (const Joint& c : model.joints) leaf = leaf && c.parent != j.child;
      if (leaf) {
        const Eigen::Vector3d tip = pose[static_cast<std::size_t>(j.child)] * (2.0 * model.bodies[static_cast<std::size_t>(j.child)].com);
        phases[static_cast<std::size_t>(ph)].push_back({b, tip});
      }
    }
  }
  // phases placed left to right by their own width; the bar of each at its offset
  std::vector<double> offset(kPhases), centre(kPhases);
  double right = 0.0, z_min = 0.0, z_max = 0.0;
  for (int ph = 0; ph < kPhases; ++ph) {
    double x_min = 0.0, x_max = 0.0;  // the bar (x = 0) is part of each phase
    for (const Segment& s : phases[static_cast<std::size_t>(ph)])
      for (const Eigen::Vector3d* p : {&s.a, &s.b}) {
        x_min = std::min(x_min, p->x());
        x_max = std::max(x_max, p->x());
        z_min = std::min(z_min, p->z());
        z_max = std::max(z_max, p->z());
      }
    offset[static_cast<std::size_t>(ph)] = (ph == 0 ? 0.0 : right + kGap) - x_min;
    right = offset[static_cast<std::size_t>(ph)] + x_max;
    centre[static_cast<std::size_t>(ph)] = offset[static_cast<std::size_t>(ph)] + 0.5 * (x_min + x_max);
  }
  std::string data;
  for (int ph = 0; ph < kPhases; ++ph) {
    data += fmt::format("# phase {}: t = {:.2f} s\n", ph + 1, times[static_cast<std::size_t>(ph)]);
    for (const Segment& s : phases[static_cast<std::size_t>(ph)])
      data += fmt::format("{} {}\n{} {}\n\n", s.a.x() + offset[static_cast<std::size_t>(ph)], s.a.z(),
                          s.b.x() + offset[static_cast<std::size_t>(ph)], s.b.z());
    data += "\n";
  }
  data += "# the bar, seen end-on, at each phase's origin\n";
  for (int ph = 0; ph < kPhases; ++ph) data += fmt::format("{} 0\n", offset[static_cast<std::size_t>(ph)]);
  const fs::path dat = out / fmt::format("chinup_{}_stick.dat", subject);
  const fs::path png = out / fmt::format("chinup_{}_stick.png", subject);
  fs::path gp = png;
  gp.replace_extension(".gp");
  write_file_atomic(dat, data);

  const double label_z = z_min - 0.15;
  const double x_lo = -0.6, x_hi = right + 0.6, z_lo = label_z - 0.2, z_hi = z_max + 0.25;
  const double aspect = (z_hi - z_lo) / (x_hi - x_lo);
  const int width = 1500, height = std::clamp(static_cast<int>(std::lround(1300 * aspect)) + 170, 300, 1200);
  std::string script = gnuplot_chdir_to_script();
  script += fmt::format("set terminal pngcairo size {},{} noenhanced font 'sans,11'\nset output {}\n", width, height,
                        gnuplot_quote(png.filename().string()));
  script += "set title " + gnuplot_quote(fmt::format("Fig. 2: chin-up of subject {}, six phases {:.2f} s apart "
                                                     "(x forward, z up; each phase drawn beside the last, its bar at z = 0)",
                                                     subject, (t2 - t1) / (kPhases - 1))) + "\n";
  script += "set size ratio -1\nset xlabel 'x (m), each phase shifted right'\nset ylabel 'z (m)'\nset grid\nunset key\n";
  script += fmt::format("set xrange [{:.3f}:{:.3f}]\nset yrange [{:.3f}:{:.3f}]\n", x_lo, x_hi, z_lo, z_hi);
  for (int ph = 0; ph < kPhases; ++ph)
    script += fmt::format("set label {} {} at {:.3f},{:.3f} center tc rgb '{}'\n", ph + 1,
                          gnuplot_quote(fmt::format("({}) t = {:.2f} s", static_cast<char>('a' + ph), times[static_cast<std::size_t>(ph)])),
                          centre[static_cast<std::size_t>(ph)], label_z, colours[ph]);
  script += "plot \\\n";
  for (int ph = 0; ph < kPhases; ++ph)
    script += fmt::format("  {} index {} using 1:2 with linespoints lw 3 pt 7 ps 0.6 lc rgb '{}', \\\n",
                          gnuplot_quote(dat.filename().string()), ph, colours[ph]);
  script += fmt::format("  {} index {} using 1:2 with points pt 7 ps 2.2 lc rgb 'black'\n",
                        gnuplot_quote(dat.filename().string()), kPhases);
  write_file_atomic(gp, script);
  run_gnuplot(gp, png);
}

}  // namespace

fs::path write_trajectory(const fs::path& out, const std::string& subject, const Model& model, const Trajectory& tr) {
  std::vector<CsvColumn> cols;
  cols.push_back({"t", std::vector<double>(tr.t.data(), tr.t.data() + tr.t.size())});
  const std::vector<std::string> names = model.coordinate_names();
  const std::pair<const char*, const Eigen::MatrixXd*> blocks[] = {
      {"q", &tr.q}, {"qd", &tr.qd}, {"qdd", &tr.qdd}, {"tau", &tr.tau}, {"power", &tr.power}};
  for (const auto& [prefix, m] : blocks)
    for (int k = 0; k < model.dof(); ++k) cols.push_back({fmt::format("{}_{}", prefix, names[static_cast<std::size_t>(k)]), column(*m, k)});
  for (int k = 0; k < model.dof(); ++k) {
    if (!is_hinge(model, k)) continue;
    std::vector<double> deg = column(tr.q, k);
    for (double& d : deg) d *= 180.0 / M_PI;
    cols.push_back({fmt::format("q_{}_deg", names[static_cast<std::size_t>(k)]), deg});
  }
  const fs::path csv = out / fmt::format("chinup_{}.csv", subject);
  write_csv(csv, cols);
  return csv;
}

void write_joint_table(const fs::path& out, const std::string& subject, const Model& model, const Result& result) {
  const Trajectory& tr = result.trajectory;
  std::vector<double> peak_tau, peak_power;
  for (int k = 0; k < model.dof(); ++k) {
    peak_tau.push_back(tr.tau.col(k).cwiseAbs().maxCoeff());
    peak_power.push_back(tr.power.col(k).cwiseAbs().maxCoeff());
  }
  write_csv(out / fmt::format("chinup_{}_joints.csv", subject),
            {{"joint", model.coordinate_names()}, {"peak_tau", peak_tau}, {"peak_power", peak_power}});
}

void plot_run(const fs::path& out, const std::string& subject, const Model& model, const Result& result,
              const fs::path& csv) {
  const Trajectory& tr = result.trajectory;
  const std::string who = "subject " + subject;
  const std::string same = "A legend entry \"a = b\" is one curve shared by a and b.";
  std::vector<int> hinges, moving_hinges, still, moving_slides, all;
  for (int k = 0; k < model.dof(); ++k) {
    all.push_back(k);
    if (is_hinge(model, k)) hinges.push_back(k);
    if (!moves(tr.q, k)) still.push_back(k);
    else if (is_hinge(model, k)) moving_hinges.push_back(k);
    else moving_slides.push_back(k);
  }
  const auto png = [&](const char* what) { return out / fmt::format("chinup_{}_{}.png", subject, what); };

  // Fig. 3a: the hinges that move; the others named in the note
  PlotSpec angles{csv, png("angles"), "Fig. 3a: optimal joint angles (each relative to its parent segment), " + who,
                  "time (s)", "angle (deg)", {}};
  for (const std::vector<int>& g : equal_curves(tr.q, moving_hinges)) {
    const std::size_t i = angles.series.size();
    angles.series.push_back({"t", "q_" + model.coordinate_names()[static_cast<std::size_t>(g.front())] + "_deg",
                             names_of(model, g, " = "), kDashes[i % std::size(kDashes)]});
  }
  {
    std::vector<std::string> fixed;
    for (const int k : still) fixed.push_back(fmt::format("{} = {}", model.coordinate_names()[static_cast<std::size_t>(k)], fmt_value(model, tr.q, k)));
    std::string note = same;
    if (!fixed.empty()) note += " Constant over the plan, not drawn: " + join(fixed, ", ") + ".";
    if (!moving_slides.empty())
      note += " The bar slides " + names_of(model, moving_slides, ", ") + " move (m): columns q_* of " + csv.filename().string() + ".";
    angles.note = wrap(note);
  }
  if (!angles.series.empty()) plot_png(angles);

  // Fig. 3b: the bar's force on the hands = the generalized forces of the slides
  PlotSpec force{csv, png("bar_force"), "Fig. 3b: force of the bar on the hands, " + who, "time (s)", "force (N)",
                 {{"t", "tau_bar_x", "F_x (horizontal, + forward)", "solid"}, {"t", "tau_bar_z", "F_z (vertical, + up)", "dashed"}}};
  force.note = wrap(fmt::format(
      "F_x, F_z: the force the bar exerts on the hands (tau_bar_x, tau_bar_z, the generalized forces of the bar_x and "
      "bar_z slides), positive along world +x (forward, the way the feet point) and +z (up). Hanging still, F_z = m g = {:.1f} N.",
      model.total_mass() * model.gravity.norm()));
  plot_png(force);

  // Fig. 3c: every hinge's moment; Fig. 3d: every coordinate's power
  const std::vector<std::string> panels{"hands, arms, head and shoulders", "waist and legs"};
  PlotSpec moments{csv, png("moments"), "Fig. 3c: joint moments tau_i (about +y, on the distal segment), " + who,
                   "time (s)", "moment (N m)", {}, "", panels};
  add_groups(moments, model, tr.tau, hinges, "tau_");
  moments.note = wrap(same + " The bar slides bar_x, bar_z carry forces (N), not moments: Fig. 3b (" +
                      png("bar_force").filename().string() + ").");
  plot_png(moments);

  std::vector<int> powered, unpowered;
  for (const int k : all) (moves(tr.q, k) ? powered : unpowered).push_back(k);
  PlotSpec powers{csv, png("powers"), "Fig. 3d: joint powers P_i = tau_i qd_i, " + who, "time (s)", "power (W)", {}, "",
                  panels};
  std::string power_note = same + " P > 0: the joint's actuator does work on the body.";
  if (!unpowered.empty())
    power_note += " P = 0 throughout (the coordinate does not move), not drawn: " + names_of(model, unpowered, ", ") + ".";
  powers.note = wrap(power_note);
  if (!powered.empty()) {
    add_groups(powers, model, tr.power, powered, "power_");
    plot_png(powers);
  }
  plot_sticks(out, subject, model, result);
}

void write_sweep(const fs::path& out, const std::vector<std::string>& subjects, const std::vector<double>& durations,
                 const std::vector<SweepRow>& rows) {
  std::vector<CsvColumn> cols{{"duration", durations}};
  std::vector<PlotSeries> series;
  const char* const colours[] = {"#1f4e9e", "#c0392b", "#1e8449", "#7d3c98", "#d35400", "#000000"};
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    const std::string& s = subjects[i];
    std::vector<double> e_abs, e_pos, cost, du;
    for (const SweepRow& r : rows) {
      if (r.subject != s) continue;
      e_abs.push_back(r.energies.absolute);
      e_pos.push_back(r.energies.positive);
      cost.push_back(r.energies.lq_cost);
      du.push_back(r.energies.delta_u);
    }
    cols.push_back({"E_abs_" + s, e_abs});
    cols.push_back({"E_pos_" + s, e_pos});
    cols.push_back({"J_" + s, cost});
    cols.push_back({"delta_U_" + s, du});
    const std::string colour = colours[i % std::size(colours)];
    series.push_back({"duration", "E_abs_" + s, "subject " + s + ": E_abs", "solid", colour});
    series.push_back({"duration", "E_pos_" + s, "subject " + s + ": E_pos", "dashed", colour});
    series.push_back({"duration", "delta_U_" + s, "subject " + s + ": delta_U", "dotted", colour});
  }
  const fs::path csv = out / "chinup_sweep.csv";
  write_csv(csv, cols);
  PlotSpec spec{csv, out / "chinup_sweep.png", "Fig. 4: energy of one chin-up against its duration", "duration t2 - t1 (s)",
                "energy (J, log scale)", series};
  spec.note = wrap("One colour per subject, one line style per measure. E_abs = int sum_i |P_i| dt (solid), "
                   "E_pos = int sum_i max(P_i, 0) dt (dashed), delta_U = U(t2) - U(t1) (dotted), the least work that "
                   "lifts the body: E_pos >= delta_U. P_i = tau_i qd_i.");
  spec.log_y = true;
  plot_png(spec);
}

void write_summary(const fs::path& out, const Model& model, const std::vector<std::string>& subjects,
                   const std::vector<Result>& results) {
  std::vector<CsvColumn> cols{{"subject", subjects}};
  std::vector<double> duration, e_abs, e_pos, cost, du;
  for (const Result& r : results) {
    const Eigen::VectorXd& t = r.trajectory.t;
    duration.push_back(t[t.size() - 1] - t[0]);
    e_abs.push_back(r.energies.absolute);
    e_pos.push_back(r.energies.positive);
    cost.push_back(r.energies.lq_cost);
    du.push_back(r.energies.delta_u);
  }
  cols.push_back({"duration", duration});
  cols.push_back({"E_abs", e_abs});
  cols.push_back({"E_pos", e_pos});
  cols.push_back({"J", cost});
  cols.push_back({"delta_U", du});
  const std::vector<std::string> names = model.coordinate_names();
  for (int k = 0; k < model.dof(); ++k) {
    std::vector<double> peak_tau, peak_power;
    for (const Result& r : results) {
      peak_tau.push_back(r.trajectory.tau.col(k).cwiseAbs().maxCoeff());
      peak_power.push_back(r.trajectory.power.col(k).cwiseAbs().maxCoeff());
    }
    cols.push_back({"peak_tau_" + names[static_cast<std::size_t>(k)], peak_tau});
    cols.push_back({"peak_power_" + names[static_cast<std::size_t>(k)], peak_power});
  }
  write_csv(out / "chinup_summary.csv", cols);
}

void print_run(std::ostream& os, const std::string& subject, const Model& model, const Result& r) {
  const Trajectory& tr = r.trajectory;
  const double duration = tr.t[tr.t.size() - 1] - tr.t[0];
  os << fmt::format("chin-up, subject {} ({:.1f} kg), {:.2f} s, {} samples\n", subject, model.total_mass(), duration,
                    tr.t.size());
  // columns as in chinup_<subject>_joints.csv, units below the names
  os << fmt::format("  {:<10} {:>12} {:>12}\n", "joint", "peak_tau", "peak_power");
  os << fmt::format("  {:<10} {:>12} {:>12}\n", "", "(N m; N)", "(W)");
  const std::vector<std::string> names = model.coordinate_names();
  for (int k = 0; k < model.dof(); ++k) {
    const std::string unit = is_hinge(model, k) ? "N m" : "N";
    os << fmt::format("  {:<10} {:>8.2f} {:<3} {:>12.2f}\n", names[static_cast<std::size_t>(k)],
                      tr.tau.col(k).cwiseAbs().maxCoeff(), unit, tr.power.col(k).cwiseAbs().maxCoeff());
  }
  // columns as in chinup_summary.csv
  const Energies& e = r.energies;
  os << fmt::format("\n  {:>10} {:>10} {:>10} {:>12} {:>10}\n", "duration", "E_abs", "E_pos", "J", "delta_U");
  os << fmt::format("  {:>10} {:>10} {:>10} {:>12} {:>10}\n", "(s)", "(J)", "(J)", "(rad2/s3)", "(J)");
  os << fmt::format("  {:>10.2f} {:>10.2f} {:>10.2f} {:>12.3f} {:>10.2f}\n", duration, e.absolute, e.positive,
                    e.lq_cost, e.delta_u);
  os << fmt::format("  E_pos >= delta_U: {}\n", e.positive >= e.delta_u ? "yes" : "NO");
  os << "\n" << definitions();
}

void print_sweep(std::ostream& os, const std::vector<std::string>& subjects, const std::vector<double>& durations,
                 const std::vector<SweepRow>& rows) {
  // columns as in chinup_sweep.csv, units below the names
  os << "\nenergy against duration (Fig. 4)\n";
  std::string names = fmt::format("  {:>8}", "duration"), units = fmt::format("  {:>8}", "(s)");
  for (const std::string& s : subjects) {
    names += fmt::format(" {:>9} {:>9}", "E_abs_" + s, "E_pos_" + s);
    units += fmt::format(" {:>9} {:>9}", "(J)", "(J)");
  }
  os << names << "\n" << units << "\n";
  for (std::size_t i = 0; i < durations.size(); ++i) {
    os << fmt::format("  {:>8.2f}", durations[i]);
    for (std::size_t s = 0; s < subjects.size(); ++s) {
      const Energies& e = rows[s * durations.size() + i].energies;
      os << fmt::format(" {:>9.1f} {:>9.1f}", e.absolute, e.positive);
    }
    os << "\n";
  }
}

void print_comparison(std::ostream& os, const Model& model, const Result& lq, const Result& other,
                      const std::string& what) {
  os << fmt::format("\nLQ plan against {}\n", what);
  os << fmt::format("  {:<24} {:>12} {:>12} {:>12}\n", "quantity", "lq", "other", "other - lq");
  const auto row = [&](const std::string& name, double a, double b) {
    os << fmt::format("  {:<24} {:>12.2f} {:>12.2f} {:>12.2f}\n", name, a, b, b - a);
  };
  row("E_abs (J)", lq.energies.absolute, other.energies.absolute);
  row("E_pos (J)", lq.energies.positive, other.energies.positive);
  row("int_tau2 (N2 m2 s)", torque_squared_integral(model, lq.trajectory), torque_squared_integral(model, other.trajectory));
  row("J (rad2/s3)", lq.energies.lq_cost, other.energies.lq_cost);
  const std::vector<std::string> names = model.coordinate_names();
  for (int k = 0; k < model.dof(); ++k)
    row("peak_tau_" + names[static_cast<std::size_t>(k)] + (is_hinge(model, k) ? " (N m)" : " (N)"),
        lq.trajectory.tau.col(k).cwiseAbs().maxCoeff(), other.trajectory.tau.col(k).cwiseAbs().maxCoeff());
  os << "  int_tau2 = int sum_hinges tau_i^2 dt (the bar slides' forces are reactions, not joint effort)\n";
}

void plot_comparison(const fs::path& out, const std::string& subject, const Model& model, const Result& lq,
                     const Result& lq_fine, const Result& other, const std::string& what) {
  const Trajectory& a = lq.trajectory;
  const Trajectory& b = other.trajectory;
  if (a.t.size() != b.t.size() || (a.t - b.t).cwiseAbs().maxCoeff() > 1e-9)
    throw std::invalid_argument("plot_comparison: the LQ plan must be sampled at the other plan's times");
  const std::vector<std::string> names = model.coordinate_names();
  std::vector<CsvColumn> cols{{"t", std::vector<double>(b.t.data(), b.t.data() + b.t.size())}};
  for (int k = 0; k < model.dof(); ++k) {
    const std::string nm = names[static_cast<std::size_t>(k)];
    cols.push_back({"tau_lq_" + nm, column(a.tau, k)});
    cols.push_back({"tau_other_" + nm, column(b.tau, k)});
    cols.push_back({"power_lq_" + nm, column(a.power, k)});
    cols.push_back({"power_other_" + nm, column(b.power, k)});
  }
  const fs::path csv = out / fmt::format("chinup_{}_compare.csv", subject);
  write_csv(csv, cols);

  std::string numbers = fmt::format(
      "LQ (dashed): E_abs {:.0f} J, E_pos {:.0f} J, int tau^2 dt {:.0f} N2 m2 s. {} (solid): E_abs {:.0f} J, "
      "E_pos {:.0f} J, int tau^2 dt {:.0f} N2 m2 s. Peak |tau| (N m), LQ / {}:",
      lq_fine.energies.absolute, lq_fine.energies.positive, torque_squared_integral(model, lq_fine.trajectory), what,
      other.energies.absolute, other.energies.positive, torque_squared_integral(model, b), what);
  for (int k = 0; k < model.dof(); ++k)
    if (is_hinge(model, k))
      numbers += fmt::format(" {} {:.0f} / {:.0f},", names[static_cast<std::size_t>(k)],
                             lq_fine.trajectory.tau.col(k).cwiseAbs().maxCoeff(), b.tau.col(k).cwiseAbs().maxCoeff());
  numbers.back() = '.';
  const char* const colours[] = {"#1f4e9e", "#c0392b", "#1e8449", "#7d3c98", "#d35400", "#138d90", "#b7950b", "#000000"};
  // one chart per quantity: the hinges whose curve reaches `floor` in either plan
  const auto chart = [&](const char* what_png, const char* prefix, const Eigen::MatrixXd& ma, const Eigen::MatrixXd& mb,
                         const std::string& title, const std::string& y_label, double floor, const char* unit) {
    PlotSpec spec{csv, out / fmt::format("chinup_{}_{}.png", subject, what_png), title, "time (s)", y_label, {}};
    std::vector<std::string> small;
    std::vector<int> drawn;
    for (int k = 0; k < model.dof(); ++k) {
      if (!is_hinge(model, k)) continue;
      if (std::max(ma.col(k).cwiseAbs().maxCoeff(), mb.col(k).cwiseAbs().maxCoeff()) < floor)
        small.push_back(names[static_cast<std::size_t>(k)]);
      else
        drawn.push_back(k);
    }
    // joints with the same curves in both plans (left and right legs) drawn once
    Eigen::MatrixXd both(ma.rows() + mb.rows(), ma.cols());
    both << ma, mb;
    std::size_t c = 0;
    for (const std::vector<int>& g : equal_curves(both, drawn)) {
      const std::string nm = names[static_cast<std::size_t>(g.front())], label = names_of(model, g, " = ");
      const std::string colour = colours[c++ % std::size(colours)];
      spec.series.push_back({"t", fmt::format("{}_lq_{}", prefix, nm), label + " LQ", "dashed", colour});
      spec.series.push_back({"t", fmt::format("{}_other_{}", prefix, nm), label + " " + what, "solid", colour});
    }
    std::string note = numbers;
    if (!small.empty()) note += fmt::format(" Below {} {} in both plans, not drawn: {}.", floor, unit, join(small, ", "));
    spec.note = wrap(note);
    plot_png(spec);
  };
  chart("compare_moments", "tau", a.tau, b.tau,
        fmt::format("Joint moments, LQ plan against {}, subject {}", what, subject), "moment (N m)", 10.0, "N m");
  chart("compare_powers", "power", a.power, b.power,
        fmt::format("Joint powers P_i = tau_i qd_i, LQ plan against {}, subject {}", what, subject), "power (W)", 10.0,
        "W");
}

std::string definitions() {
  return "Quantities (SI units):\n"
         "  tau_i       generalized force of coordinate i: moment (N m) for a hinge, force (N) for the bar slides\n"
         "              bar_x, bar_z (the bar's force on the hands, + forward, + up)\n"
         "  P_i         joint power tau_i qd_i (W)\n"
         "  peak_tau    max over t of |tau_i| (N m; N); peak_power: max over t of |P_i| (W)\n"
         "  E_abs       int sum_i |P_i| dt (J)\n"
         "  E_pos       int sum_i max(P_i, 0) dt (J)\n"
         "  J           LQ cost 1/2 int qdd^T R qdd dt with R = I (rad2/s3, mixed with m2/s3 for the bar slides);\n"
         "              the same for every subject: the LQ optimum depends only on the boundary states and R,\n"
         "              not on the body's inertia\n"
         "  delta_U     change of potential energy U(t2) - U(t1) (J); E_pos >= delta_U\n";
}

}  // namespace mbgen::chinup
