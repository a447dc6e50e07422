// The chin-up study (chin-up paper, "Minimum energy control" and Results):
// a minimum-energy open-loop LQ plan between the boundary states of
// `studies: chinup:` in the model file, the joint forces along it from the
// generated chinup14 dynamics, joint powers and energy measures.
#pragma once

#include <mbgen/model.hpp>

#include <Eigen/Dense>

#include <map>
#include <string>
#include <vector>

namespace mbgen::chinup {

/// Boundary states, SI (rad, m, rad/s, m/s), in q order.
struct Boundary {
  double t1 = 0.0, t2 = 2.0;
  Eigen::VectorXd q1, qd1, q2, qd2;
};

/// Reads `studies: chinup:` of a YAML model file: t1, t2, initial/final with
/// q (SI) or q_deg (degrees for hinges, metres for slides), and qd (SI), each
/// a number for every coordinate or a map by coordinate name (unnamed = 0).
/// Throws ModelError naming file, line and element.
Boundary read_boundary(const std::string& model_path, const Model& model);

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
