#include "chinup_report.hpp"

#include "atomic_file.hpp"
#include "csv.hpp"
#include "plot.hpp"

#include <mbgen/rnea.hpp>

#include <fmt/format.h>

#include <cmath>
#include <ostream>

namespace mbgen::chinup {

namespace fs = std::filesystem;

namespace {

bool is_hinge(const Model& m, int k) {
  return m.joints[static_cast<std::size_t>(m.coordinates[static_cast<std::size_t>(k)])].type == JointType::kRevolute;
}

std::vector<double> column(const Eigen::MatrixXd& m, int k) {
  std::vector<double> v(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) v[static_cast<std::size_t>(i)] = m(i, k);
  return v;
}

// the joints the paper plots (Fig. 3): hand, elbow, shoulder, hips, ankles
const std::vector<std::pair<std::string, std::string>>& figure_joints() {
  static const std::vector<std::pair<std::string, std::string>> joints{
      {"hand", "hand"}, {"elbow", "elbow"}, {"shoulder", "shoulder"}, {"hip_l", "hips (left = right)"},
      {"ankle_l", "ankles (left = right)"}};
  return joints;
}

void line_chart(const fs::path& csv, const fs::path& png, const std::string& title, const std::string& y_label,
                const std::vector<PlotSeries>& series) {
  PlotSpec spec{csv, png, title, "time (s)", y_label, series};
  plot_png(spec);
}

// Fig. 2: the body at six phases 0.4 s apart (for 2 s), side by side in x-z.
void plot_sticks(const fs::path& out, const std::string& subject, const Model& model, const Result& result) {
  const Trajectory& tr = result.trajectory;
  const double t1 = tr.t[0], t2 = tr.t[tr.t.size() - 1];
  std::string data;
  constexpr int kPhases = 6;
  constexpr double kSpacing = 1.2;  // m between phases
  for (int ph = 0; ph < kPhases; ++ph) {
    const double t = t1 + (t2 - t1) * ph / (kPhases - 1);
    const auto k = static_cast<Eigen::Index>(std::lround((t - t1) / (t2 - t1) * static_cast<double>(tr.t.size() - 1)));
    const std::vector<Eigen::Isometry3d> pose = body_poses(model, tr.q.row(k).transpose());
    const double dx = kSpacing * ph;
    // each joint: a segment from the parent's frame to the child's; leaf
    // bodies are drawn to twice their CoM (head top, toes)
    for (const Joint& j : model.joints) {
      const Eigen::Vector3d a = pose[static_cast<std::size_t>(j.parent)].translation();
      const Eigen::Vector3d b = pose[static_cast<std::size_t>(j.child)].translation();
      data += fmt::format("{} {}\n{} {}\n\n", a.x() + dx, a.z(), b.x() + dx, b.z());
      bool leaf = true;
      for (const Joint& c : model.joints) leaf = leaf && c.parent != j.child;
      if (leaf) {
        const Eigen::Vector3d tip = pose[static_cast<std::size_t>(j.child)] * (2.0 * model.bodies[static_cast<std::size_t>(j.child)].com);
        data += fmt::format("{} {}\n{} {}\n\n", b.x() + dx, b.z(), tip.x() + dx, tip.z());
      }
    }
    data += fmt::format("\n");
  }
  const fs::path dat = out / fmt::format("chinup_{}_stick.dat", subject);
  const fs::path png = out / fmt::format("chinup_{}_stick.png", subject);
  fs::path gp = png;
  gp.replace_extension(".gp");
  write_file_atomic(dat, data);
  std::string labels;
  for (int ph = 0; ph < kPhases; ++ph)
    labels += fmt::format("set label {} {} at {},0.45 center\n", ph + 1,
                          gnuplot_quote(fmt::format("t = {:.2f} s", t1 + (t2 - t1) * ph / (kPhases - 1))), kSpacing * ph);
  const std::string script = fmt::format(
      "set terminal pngcairo size 1400,500 noenhanced\nset output {}\nset title {}\nset size ratio -1\n"
      "set xlabel 'x (m)'\nset ylabel 'z (m)'\nset grid\nset arrow from -0.3,0 to {},0 nohead lw 3 lc rgb 'gray'\n{}"
      "plot {} with linespoints lw 3 pt 7 ps 0.6 lc rgb '#1f4e9e' notitle\n",
      gnuplot_quote(png.string()), gnuplot_quote(fmt::format("Chin-up of subject {}: six phases (bar at z = 0)", subject)),
      kSpacing * (kPhases - 1) + 0.3, labels, gnuplot_quote(dat.string()));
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

void plot_run(const fs::path& out, const std::string& subject, const Model& model, const Result& result,
              const fs::path& csv) {
  std::vector<PlotSeries> angles, moments, powers;
  for (const auto& [joint, title] : figure_joints()) {
    angles.push_back({"t", "q_" + joint + "_deg", title});
    moments.push_back({"t", "tau_" + joint, title});
    powers.push_back({"t", "power_" + joint, title});
  }
  const std::string who = "subject " + subject;
  line_chart(csv, out / fmt::format("chinup_{}_angles.png", subject), "Fig. 3a: optimal joint angles, " + who,
             "angle (deg)", angles);
  line_chart(csv, out / fmt::format("chinup_{}_bar_force.png", subject), "Fig. 3b: force on the hands at the bar, " + who,
             "force (N)", {{"t", "tau_bar_x", "x axis"}, {"t", "tau_bar_z", "z axis"}});
  line_chart(csv, out / fmt::format("chinup_{}_moments.png", subject), "Fig. 3c: joint moments, " + who, "moment (N m)",
             moments);
  line_chart(csv, out / fmt::format("chinup_{}_powers.png", subject), "Fig. 3d: joint powers, " + who, "power (W)",
             powers);
  plot_sticks(out, subject, model, result);
}

void write_sweep(const fs::path& out, const std::vector<std::string>& subjects, const std::vector<double>& durations,
                 const std::vector<SweepRow>& rows) {
  std::vector<CsvColumn> cols{{"duration", durations}};
  std::vector<PlotSeries> series;
  for (const std::string& s : subjects) {
    std::vector<double> e_abs, e_pos, cost;
    for (const SweepRow& r : rows) {
      if (r.subject != s) continue;
      e_abs.push_back(r.energies.absolute);
      e_pos.push_back(r.energies.positive);
      cost.push_back(r.energies.lq_cost);
    }
    cols.push_back({"E_abs_" + s, e_abs});
    cols.push_back({"E_pos_" + s, e_pos});
    cols.push_back({"J_" + s, cost});
    series.push_back({"duration", "E_abs_" + s, "E_abs, subject " + s});
    series.push_back({"duration", "E_pos_" + s, "E_pos, subject " + s, "dashed"});
  }
  const fs::path csv = out / "chinup_sweep.csv";
  write_csv(csv, cols);
  PlotSpec spec{csv, out / "chinup_sweep.png", "Fig. 4: energy of one chin-up against its duration", "duration (s)",
                "energy (J)", series};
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
  os << fmt::format("chin-up, subject {} ({:.1f} kg), {:.2f} s, {} samples\n", subject, model.total_mass(),
                    tr.t[tr.t.size() - 1] - tr.t[0], tr.t.size());
  os << fmt::format("  {:<10} {:>16} {:>14}\n", "joint", "peak |tau|", "peak |P| (W)");
  const std::vector<std::string> names = model.coordinate_names();
  for (int k = 0; k < model.dof(); ++k) {
    const std::string unit = is_hinge(model, k) ? "N m" : "N";
    os << fmt::format("  {:<10} {:>12.2f} {:<3} {:>14.2f}\n", names[static_cast<std::size_t>(k)],
                      tr.tau.col(k).cwiseAbs().maxCoeff(), unit, tr.power.col(k).cwiseAbs().maxCoeff());
  }
  const Energies& e = r.energies;
  os << fmt::format("  E_abs = {:.2f} J, E_pos = {:.2f} J, LQ cost J = {:.3f}, delta U = {:.2f} J (E_pos >= delta U: {})\n",
                    e.absolute, e.positive, e.lq_cost, e.delta_u, e.positive >= e.delta_u ? "yes" : "NO");
}

}  // namespace mbgen::chinup
