#include "torque_table.hpp"

#include "csv.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace mbgen {

TorqueTable TorqueTable::read(const std::filesystem::path& path, const Model& model) {
  const CsvTable csv = CsvTable::read(path);
  const std::string file = path.string();
  if (!csv.has_column("t")) throw DataError(fmt::format("{}: torque table has no column 't'", file));
  if (csv.rows() == 0) throw DataError(fmt::format("{}: torque table has no rows", file));
  const std::vector<std::string> names = model.coordinate_names();
  TorqueTable table;
  table.t_ = csv.numbers("t");
  table.tau_.assign(csv.rows(), Eigen::VectorXd::Zero(model.dof()));
  for (const std::string& column : csv.header()) {
    if (column == "t") continue;
    const std::string name = column.rfind("tau_", 0) == 0 ? column.substr(4) : std::string();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end())
      throw DataError(fmt::format("{}:1: column '{}' is not tau_<coordinate> of model '{}'", file, column, model.name));
    const std::vector<double> values = csv.numbers(column);
    const auto k = static_cast<Eigen::Index>(it - names.begin());
    for (std::size_t r = 0; r < values.size(); ++r) table.tau_[r][k] = values[r];
  }
  for (std::size_t r = 1; r < table.t_.size(); ++r)
    if (!(table.t_[r] > table.t_[r - 1]))
      throw DataError(fmt::format("{}: row {}: t = {} does not increase", file, r + 1, table.t_[r]));
  return table;
}

Eigen::VectorXd TorqueTable::at(double t) const {
  if (t <= t_.front()) return tau_.front();
  if (t >= t_.back()) return tau_.back();
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  const std::size_t lo = hi - 1;
  const double w = (t - t_[lo]) / (t_[hi] - t_[lo]);
  return (1.0 - w) * tau_[lo] + w * tau_[hi];
}

}  // namespace mbgen
