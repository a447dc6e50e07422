// Files and tables of the chin-up study: the trajectory CSV, the paper's
// figures as PNG (Fig. 2 stick figures, Fig. 3a-d, Fig. 4 sweep) and the
// summary table on stdout.
#pragma once

#include "chinup_study.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace mbgen::chinup {

/// OUT/chinup_<subject>.csv: t, q_<name>, qd_<name>, qdd_<name>, tau_<name>,
/// power_<name> (SI: rad or m, N m or N, W) and q_<name>_deg for the hinges.
std::filesystem::path write_trajectory(const std::filesystem::path& out, const std::string& subject, const Model& model,
                                       const Trajectory& trajectory);

/// OUT/chinup_<subject>_joints.csv: the per-joint table of print_run, same
/// column names (joint, peak_tau, peak_power).
void write_joint_table(const std::filesystem::path& out, const std::string& subject, const Model& model,
                       const Result& result);

/// Fig. 2 (stick figures at six phases), Fig. 3a (angles), 3b (bar force),
/// 3c (joint moments), 3d (joint powers) for one run, from its CSV.
void plot_run(const std::filesystem::path& out, const std::string& subject, const Model& model, const Result& result,
              const std::filesystem::path& csv);

/// One row per (subject, duration) of a sweep.
struct SweepRow {
  std::string subject;
  double duration;
  Energies energies;
};

/// OUT/chinup_sweep.csv (duration and the energies of each subject) and
/// OUT/chinup_sweep.png (Fig. 4: energy against duration).
void write_sweep(const std::filesystem::path& out, const std::vector<std::string>& subjects,
                 const std::vector<double>& durations, const std::vector<SweepRow>& rows);

/// OUT/chinup_summary.csv: energies and per-joint peak |tau| and |P| of each run.
void write_summary(const std::filesystem::path& out, const Model& model, const std::vector<std::string>& subjects,
                   const std::vector<Result>& results);

/// The per-joint table (peak moment and power) and the energies (E_abs, E_pos,
/// J, delta_U) on `os`, column names as in the CSVs, units on the line below.
void print_run(std::ostream& os, const std::string& subject, const Model& model, const Result& result);

/// The energies of a sweep on `os`, column names as in chinup_sweep.csv.
void print_sweep(std::ostream& os, const std::vector<std::string>& subjects, const std::vector<double>& durations,
                 const std::vector<SweepRow>& rows);

/// The LQ plan against another plan of the same chin-up (`what` names the latter,
/// e.g. "collocation, cost torque, 50 intervals"): E_abs, E_pos, int tau^2 dt over
/// the hinges, J and every hinge's peak |tau|, one row each, on `os`.
void print_comparison(std::ostream& os, const Model& model, const Result& lq, const Result& other,
                      const std::string& what);

/// OUT/chinup_<subject>_compare.csv (tau and power of both plans at the other plan's
/// samples; `lq` must be sampled at the same times) and the figures
/// chinup_<subject>_compare_moments.png and chinup_<subject>_compare_powers.png: LQ
/// dashed, the other plan solid, one colour per joint; the captions give E_abs, E_pos,
/// int tau^2 dt and peak moments of `lq_fine` (the LQ run as printed) and `other`.
void plot_comparison(const std::filesystem::path& out, const std::string& subject, const Model& model,
                     const Result& lq, const Result& lq_fine, const Result& other, const std::string& what);

/// What the quantities in the tables, CSVs and figures are, with units (for
/// `mbgen chinup --help` and under the table).
std::string definitions();

}  // namespace mbgen::chinup
