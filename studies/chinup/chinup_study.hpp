// The chin-up study (chin-up paper, "Minimum energy control" and Results):
// a minimum-energy open-loop LQ plan between the boundary states of
// `studies: chinup:` in the model file (one segment, or the paper's sectional
// plan through via points), the joint forces along it from the generated
// chinup14 dynamics, joint powers and energy measures.
#pragma once

#include <mbgen/lq_planner.hpp>
#include <mbgen/model.hpp>

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace mbgen::chinup {

/// A via point: an interior knot of a sectional plan, SI, in q order.
struct Via {
  double t = 0.0;                         ///< s, strictly inside (t1, t2)
  std::vector<std::optional<double>> q;   ///< n entries; unset: the single-segment plan's q(t) there
  std::vector<std::optional<double>> qd;  ///< n entries; unset: free, chosen to minimise the cost
};

/// Boundary states, SI (rad, m, rad/s, m/s), in q order, and the via points.
struct Boundary {
  double t1 = 0.0, t2 = 2.0;
  Eigen::VectorXd q1, qd1, q2, qd2;
  std::vector<Via> via;  ///< times strictly increasing inside (t1, t2); empty: one segment
};

/// The presets of `studies.chinup.presets` in file order (empty when the file has none).
/// Throws ModelError naming file, line and element.
std::vector<std::string> preset_names(const std::string& model_path);

/// Reads `studies: chinup:` of a YAML model file: t1, t2, initial/final with
/// q (SI) or q_deg (degrees for hinges, metres for slides), and qd (SI), each
/// a number for every coordinate or a map by coordinate name (unnamed = 0);
/// then the preset's `final` sets the coordinates it names (models/README.md).
/// \param preset: a name from preset_names, or "" for default_preset (the only
///        preset when there is one; nothing when the file has no presets)
/// Throws ModelError naming file, line and element, std::invalid_argument for
/// a preset the file does not have.
Boundary read_boundary(const std::string& model_path, const Model& model, const std::string& preset = "");

/// \brief The planned motion, with \f$ R = I \f$: knots t1, the via times, t2.
///
/// A via point's unset positions are the single-segment plan's (the LqPlan from
/// (q1, qd1) to (q2, qd2)) at its time. Its unset velocities are free: with R = I
/// the cost is a sum over coordinates, so each coordinate's free velocities solve
/// their own SectionalPlan optimality system, given the velocities set in that
/// coordinate. With no via points this is the one-segment LqPlan.
/// \throws std::invalid_argument on via times outside (t1, t2) or not increasing, or sizes not n
SectionalPlan plan(const Boundary& boundary);

/// Samples of one planned motion; rows are samples.
struct Trajectory {
  Eigen::VectorXd t;
  Eigen::MatrixXd q, qd, qdd, tau, power;
};

struct Energies {
  double absolute = 0.0;  ///< E_abs = int sum |P_i| dt, J
  double positive = 0.0;  ///< E_pos = int sum max(P_i, 0) dt, J
  double lq_cost = 0.0;   ///< J = 1/2 int u^T R u dt with R = I (the planner's cost)
  double delta_u = 0.0;   ///< potential-energy change U(t2) - U(t1), J
};

struct Result {
  Trajectory trajectory;
  Energies energies;
};

/// Plans and evaluates one chin-up. `model` must have the topology of the
/// generated chinup14_sym header (checked: coordinate names and body count).
/// \param samples: number of intervals (samples + 1 points, both ends included)
Result run(const Model& model, const Boundary& boundary, int samples);

/// Only the energies, for duration sweeps (no trajectory kept).
Energies energies(const Model& model, const Boundary& boundary, int samples);

}  // namespace mbgen::chinup
