// Filling a generated symbolic-mode Parameters struct from a Model, so one
// header serves every subject of a model (the same topology and zero pattern).
#pragma once

#include <mbgen/model.hpp>

#include <stdexcept>
#include <string>

namespace mbgen {

/// \brief The Parameters of a `--params symbolic` header for `model`:
/// `parameters_from_model<models::chinup14_sym::Parameters>(model)` gives Parameters<double>,
/// `parameters_from_model<models::chinup14_sym::Parameters, Ad>(model)` Parameters<Ad>
/// (for an Eigen::AutoDiffScalar Ad, with zero derivatives to seed).
/// \tparam Params: the header's Parameters class template
/// \tparam P: its scalar type, constructible from double
/// \param model: a model with the topology the header was generated from.
/// \return the model's mass, com, inertia {xx, yy, zz, xy, xz, yz} and joint origins, as P.
/// \throws std::invalid_argument if the body or joint counts differ.
template <template <class> class Params, class P = double>
Params<P> parameters_from_model(const Model& model) {
  Params<P> p{};
  if (model.bodies.size() != p.mass.size() || model.joints.size() != p.origin.size())
    throw std::invalid_argument("parameters_from_model: model '" + model.name +
                                "' does not have the topology of the generated header");
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    p.mass[b] = P(body.mass);
    for (int k = 0; k < 3; ++k) p.com[b][static_cast<std::size_t>(k)] = P(body.com[k]);
    const Eigen::Matrix3d& i = body.inertia;
    p.inertia[b] = {P(i(0, 0)), P(i(1, 1)), P(i(2, 2)), P(0.5 * (i(0, 1) + i(1, 0))), P(0.5 * (i(0, 2) + i(2, 0))),
                    P(0.5 * (i(1, 2) + i(2, 1)))};
  }
  for (std::size_t j = 0; j < model.joints.size(); ++j)
    for (int k = 0; k < 3; ++k) p.origin[j][static_cast<std::size_t>(k)] = P(model.joints[j].origin_xyz[k]);
  return p;
}

}  // namespace mbgen
