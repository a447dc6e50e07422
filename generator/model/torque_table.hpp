// Applied joint torques tau(t) from a CSV table, linearly interpolated.
#pragma once

#include <mbgen/model.hpp>

#include <Eigen/Dense>

#include <filesystem>
#include <vector>

namespace mbgen {

/// \brief tau(t) from a CSV with columns `t,tau_<coordinate>,...` (N m or N).
///
/// t must increase strictly; a coordinate without a column gets tau = 0.
/// Between rows tau is interpolated linearly; outside [t_first, t_last] the
/// table is not defined (the CLI checks that it covers the run).
class TorqueTable {
 public:
  /// \throw DataError naming file, line and column: missing `t`, a column that
  ///        names no coordinate, a non-finite cell, t not increasing, no rows
  static TorqueTable read(const std::filesystem::path& path, const Model& model);

  double t_first() const { return t_.front(); }
  double t_last() const { return t_.back(); }
  /// \brief tau at time t, NQ; t is clamped to the table's range.
  Eigen::VectorXd at(double t) const;

 private:
  std::vector<double> t_;
  std::vector<Eigen::VectorXd> tau_;  // per row, NQ
};

}  // namespace mbgen
