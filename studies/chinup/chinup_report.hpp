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

/// The per-joint table (peak moment and power, energies, Delta U) on `os`.
void print_run(std::ostream& os, const std::string& subject, const Model& model, const Result& result);

}  // namespace mbgen::chinup
