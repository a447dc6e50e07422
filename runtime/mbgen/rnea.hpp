// mbgen runtime: numeric reference dynamics of a Model.
//
// Recursive Newton-Euler inverse dynamics (link-frame, 3D vectors) and a
// composite-rigid-body mass matrix (6D spatial algebra), written as two separate
// algorithms so that each can check the other. These are the reference numbers
// the generated code is tested against. They use dynamic-size Eigen types: the
// model is only known at run time, so STYLE.md item 5 (fixed-size types with
// constexpr dimensions) cannot hold here and this header is the exception.
// They take any floating scalar (double, or long double to measure double's
// rounding) and favour clarity over speed.
//
// Conventions. Every body frame is the frame of the joint that carries it. Joint
// j places its child in its parent as
//   X_j(q) = T(origin_xyz, rpy_to_matrix(origin_rpy)) * J(q),
// J(q) a rotation by q about `axis` (revolute), a translation q * axis
// (prismatic) or the identity (fixed). The root (bodies[0]) is the world frame.
#pragma once

#include <mbgen/model.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace mbgen {

/// An external point force acting on a body.
struct PointForce {
  int body = 0;                                     ///< index into Model::bodies
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< application point, world frame, m
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< force, world frame, N
};

namespace detail {

template <typename Scalar>
using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
template <typename Scalar>
using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
template <typename Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
template <typename Scalar>
using Pose = Eigen::Transform<Scalar, 3, Eigen::Isometry>;

inline std::size_t idx(int i) { return static_cast<std::size_t>(i); }

template <typename Scalar>
Matrix3<Scalar> skew(const Vector3<Scalar>& v) {
  Matrix3<Scalar> s;
  s << Scalar(0), -v.z(), v.y(), v.z(), Scalar(0), -v.x(), -v.y(), v.x(), Scalar(0);
  return s;
}

template <typename Scalar>
void check_size(const Model& model, const VectorX<Scalar>& v, const char* what) {
  if (v.size() != model.dof()) {
    throw std::invalid_argument(std::string("mbgen: ") + what + " has size " +
                                std::to_string(v.size()) + ", model '" + model.name + "' has " +
                                std::to_string(model.dof()) + " coordinates");
  }
}

inline void check_body(const Model& model, int body, const char* what) {
  if (body < 0 || idx(body) >= model.bodies.size()) {
    throw std::invalid_argument(std::string("mbgen: ") + what + " names body " + std::to_string(body) +
                                ", model '" + model.name + "' has " + std::to_string(model.bodies.size()) +
                                " bodies");
  }
}

/// Joint coordinate value of a joint (0 for a fixed joint).
template <typename Scalar>
Scalar coord(const Joint& joint, const VectorX<Scalar>& v) {
  return joint.coordinate < 0 ? Scalar(0) : v[joint.coordinate];
}

/// Pose of a joint's child frame in its parent frame, X_j(q); rpy_to_matrix
/// evaluated in Scalar.
template <typename Scalar>
Pose<Scalar> joint_transform(const Joint& joint, Scalar q) {
  const Vector3<Scalar> axis = joint.axis.cast<Scalar>();
  Pose<Scalar> x = Pose<Scalar>::Identity();
  x.linear() = rpy_to_matrix<Scalar>(joint.origin_rpy.cast<Scalar>());
  x.translation() = joint.origin_xyz.cast<Scalar>();
  if (joint.type == JointType::kRevolute) {
    x.rotate(Eigen::AngleAxis<Scalar>(q, axis));
  } else if (joint.type == JointType::kPrismatic) {
    x.translate(q * axis);
  }
  return x;
}

/// Child-to-parent transforms of every body (identity for the root).
template <typename Scalar>
std::vector<Pose<Scalar>> parent_transforms(const Model& model, const VectorX<Scalar>& q) {
  std::vector<Pose<Scalar>> x(model.bodies.size(), Pose<Scalar>::Identity());
  for (const Joint& joint : model.joints) x[idx(joint.child)] = joint_transform(joint, coord(joint, q));
  return x;
}

}  // namespace detail

// Every function below is a template on the scalar type (double, long double,
// ...), deduced from q; a double overload beside each accepts any Eigen
// expression for its arguments.

/// \brief World poses of all bodies, \f$ {}^0T_i = {}^0T_{\lambda(i)} X_{j(i)}(q) \f$.
/// \param model: the rigid-body tree
/// \param q: joint positions, NQ
/// \return one pose per body (index as Model::bodies); bodies[0] is the identity
template <typename Scalar>
std::vector<detail::Pose<Scalar>> body_poses(const Model& model, const detail::VectorX<Scalar>& q) {
  detail::check_size(model, q, "q");
  std::vector<detail::Pose<Scalar>> pose = detail::parent_transforms(model, q);
  for (const Joint& joint : model.joints) {
    pose[detail::idx(joint.child)] = pose[detail::idx(joint.parent)] * pose[detail::idx(joint.child)];
  }
  return pose;
}
inline std::vector<Eigen::Isometry3d> body_poses(const Model& model, const Eigen::VectorXd& q) {
  return body_poses<double>(model, q);
}

/// \brief Whole-body centre of mass in the world frame, \f$ \sum m_i c_i / \sum m_i \f$.
/// \param model: the Model the poses belong to
/// \param poses: body_poses(model, q), one per body
/// \return the CoM, m; zero when the model has no mass.
inline Eigen::Vector3d whole_body_com(const Model& model, const std::vector<Eigen::Isometry3d>& poses) {
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    weighted += model.bodies[i].mass * (poses[i] * model.bodies[i].com);
    mass += model.bodies[i].mass;
  }
  return mass > 0.0 ? Eigen::Vector3d(weighted / mass) : Eigen::Vector3d::Zero();
}

/// \brief Inverse dynamics with external point forces, by recursive Newton-Euler.
///
/// \f$ \tau = M(q)\ddot q + V(q,\dot q) + G(q) - \sum_k J_k(q)^T F_k \f$, where
/// \f$ J_k \f$ is the world linear-velocity Jacobian of the point where \f$ F_k \f$
/// acts. Gravity enters as a root acceleration \f$ -g \f$. The forces are applied
/// inside the backward pass (no Jacobian is formed).
/// \param model: the rigid-body tree
/// \param q: joint positions, NQ
/// \param qd: joint velocities, NQ
/// \param qdd: joint accelerations, NQ
/// \param forces: external point forces (body, world point, world force)
/// \return tau: generalized forces, NQ (torque about the axis or force along it)
template <typename Scalar>
detail::VectorX<Scalar> inverse_dynamics_with_external(const Model& model, const detail::VectorX<Scalar>& q,
                                                       const detail::VectorX<Scalar>& qd,
                                                       const detail::VectorX<Scalar>& qdd,
                                                       const std::vector<PointForce>& forces) {
  using detail::idx;
  using V3 = detail::Vector3<Scalar>;
  using M3 = detail::Matrix3<Scalar>;
  detail::check_size(model, q, "q");
  detail::check_size(model, qd, "qd");
  detail::check_size(model, qdd, "qdd");
  for (const PointForce& pf : forces) detail::check_body(model, pf.body, "an external force");
  const std::size_t nb = model.bodies.size();
  const std::vector<detail::Pose<Scalar>> x = detail::parent_transforms(model, q);

  // forward pass: angular velocity w, angular acceleration wd and origin
  // acceleration a of every body, in its own frame
  std::vector<V3> w(nb, V3::Zero()), wd(nb, V3::Zero()), a(nb, V3::Zero());
  a[0] = -model.gravity.cast<Scalar>();
  for (const Joint& joint : model.joints) {
    const std::size_t p = idx(joint.parent);
    const std::size_t c = idx(joint.child);
    const M3 rt = x[c].linear().transpose();
    const V3 r = x[c].translation();  // parent origin -> child origin, parent frame
    const V3 axis = joint.axis.cast<Scalar>();
    const Scalar v = detail::coord(joint, qd);
    const Scalar vd = detail::coord(joint, qdd);
    w[c] = rt * w[p];
    wd[c] = rt * wd[p];
    a[c] = rt * (a[p] + wd[p].cross(r) + w[p].cross(w[p].cross(r)));
    if (joint.type == JointType::kRevolute) {
      w[c] += axis * v;
      wd[c] += axis * vd + w[c].cross(axis * v);
    } else if (joint.type == JointType::kPrismatic) {
      a[c] += axis * vd + Scalar(2) * w[c].cross(axis * v);
    }
  }

  // body forces: f = m a_c at the CoM, n = I wd + w x I w about the CoM; then
  // moved to the body origin and external forces subtracted
  std::vector<V3> f(nb), n(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    const Scalar mass = Scalar(model.bodies[i].mass);
    const V3 com = model.bodies[i].com.cast<Scalar>();
    const M3 inertia = model.bodies[i].inertia.cast<Scalar>();
    const V3 ac = a[i] + wd[i].cross(com) + w[i].cross(w[i].cross(com));
    f[i] = mass * ac;
    n[i] = inertia * wd[i] + w[i].cross(inertia * w[i]) + com.cross(f[i]);
  }
  if (!forces.empty()) {
    const std::vector<detail::Pose<Scalar>> pose = body_poses(model, q);
    for (const PointForce& pf : forces) {
      const detail::Pose<Scalar>& t = pose[idx(pf.body)];
      const V3 fb = t.linear().transpose() * pf.force.cast<Scalar>();
      const V3 pb = t.inverse() * pf.point.cast<Scalar>();
      f[idx(pf.body)] -= fb;
      n[idx(pf.body)] -= pb.cross(fb);
    }
  }

  // backward pass: accumulate child wrenches into parents, project on axes
  detail::VectorX<Scalar> tau = detail::VectorX<Scalar>::Zero(model.dof());
  for (auto it = model.joints.rbegin(); it != model.joints.rend(); ++it) {
    const Joint& joint = *it;
    const std::size_t p = idx(joint.parent);
    const std::size_t c = idx(joint.child);
    if (joint.type == JointType::kRevolute) {
      tau[joint.coordinate] = joint.axis.cast<Scalar>().dot(n[c]);
    } else if (joint.type == JointType::kPrismatic) {
      tau[joint.coordinate] = joint.axis.cast<Scalar>().dot(f[c]);
    }
    const V3 fp = x[c].linear() * f[c];
    f[p] += fp;
    n[p] += x[c].linear() * n[c] + x[c].translation().cross(fp);
  }
  return tau;
}
inline Eigen::VectorXd inverse_dynamics_with_external(const Model& model, const Eigen::VectorXd& q,
                                                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                                      const std::vector<PointForce>& forces) {
  return inverse_dynamics_with_external<double>(model, q, qd, qdd, forces);
}

/// \brief Inverse dynamics by recursive Newton-Euler,
/// \f$ \tau = M(q)\ddot q + V(q,\dot q) + G(q) \f$, gravity from Model::gravity.
/// \param model: the rigid-body tree
/// \param q: joint positions, NQ
/// \param qd: joint velocities, NQ
/// \param qdd: joint accelerations, NQ
/// \return tau: generalized forces, NQ
template <typename Scalar>
detail::VectorX<Scalar> inverse_dynamics(const Model& model, const detail::VectorX<Scalar>& q,
                                         const detail::VectorX<Scalar>& qd, const detail::VectorX<Scalar>& qdd) {
  return inverse_dynamics_with_external<Scalar>(model, q, qd, qdd, {});
}
inline Eigen::VectorXd inverse_dynamics(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                        const Eigen::VectorXd& qdd) {
  return inverse_dynamics<double>(model, q, qd, qdd);
}

/// \brief Gravity vector \f$ G(q) = \mathrm{ID}(q, 0, 0) = \partial U / \partial q \f$.
/// \param model: the rigid-body tree
/// \param q: joint positions, NQ
/// \return G, NQ
template <typename Scalar>
detail::VectorX<Scalar> gravity_vector(const Model& model, const detail::VectorX<Scalar>& q) {
  const detail::VectorX<Scalar> zero = detail::VectorX<Scalar>::Zero(model.dof());
  return inverse_dynamics<Scalar>(model, q, zero, zero);
}
inline Eigen::VectorXd gravity_vector(const Model& model, const Eigen::VectorXd& q) {
  return gravity_vector<double>(model, q);
}

/// \brief Coriolis and centrifugal vector \f$ V(q,\dot q) = \mathrm{ID}(q,\dot q,0) - G(q) \f$.
/// \param model: the rigid-body tree
/// \param q: joint positions, NQ
/// \param qd: joint velocities, NQ
/// \return V, NQ
template <typename Scalar>
detail::VectorX<Scalar> coriolis_vector(const Model& model, const detail::VectorX<Scalar>& q,
                                        const detail::VectorX<Scalar>& qd) {
  const detail::VectorX<Scalar> zero = detail::VectorX<Scalar>::Zero(model.dof());
  return inverse_dynamics<Scalar>(model, q, qd, zero) - gravity_vector<Scalar>(model, q);
}
inline Eigen::VectorXd coriolis_vector(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  return coriolis_vector<double>(model, q, qd);
}

/// \brief Joint-space mass matrix by the composite-rigid-body algorithm.
///
/// Spatial vectors are [angular; linear] in body frames. A body's spatial inertia
/// about its origin is
/// \f$ \begin{bmatrix} I_c + m [c]_\times [c]_\times^T & m [c]_\times \\ m [c]_\times^T & m 1 \end{bmatrix} \f$;
/// composites are summed leaf to root with
/// \f$ I^C_\lambda \mathrel{+}= X^* I^C_i X^{*T} \f$, and
/// \f$ M_{kl} = S_k^T X^*_{k \leftarrow l} I^C_l S_l \f$ for every joint k on the path
/// from joint l to the root. Independent of inverse_dynamics.
/// \param model: the rigid-body tree
/// \param q: joint positions, NQ
/// \return M, NQ x NQ, symmetric positive definite for a physical model
template <typename Scalar>
detail::MatrixX<Scalar> mass_matrix(const Model& model, const detail::VectorX<Scalar>& q) {
  using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
  using M3 = detail::Matrix3<Scalar>;
  using detail::idx;
  detail::check_size(model, q, "q");
  const std::size_t nb = model.bodies.size();
  const std::vector<detail::Pose<Scalar>> x = detail::parent_transforms(model, q);

  // force transform child -> parent, [R, [r]x R; 0, R]
  std::vector<Matrix6> xf(nb, Matrix6::Identity());
  for (const Joint& joint : model.joints) {
    const M3 r = x[idx(joint.child)].linear();
    Matrix6& t = xf[idx(joint.child)];
    t.setZero();
    t.template topLeftCorner<3, 3>() = r;
    t.template topRightCorner<3, 3>() = detail::skew<Scalar>(x[idx(joint.child)].translation()) * r;
    t.template bottomRightCorner<3, 3>() = r;
  }

  // body spatial inertias about their origins
  std::vector<Matrix6> ic(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    const Body& body = model.bodies[i];
    const Scalar mass = Scalar(body.mass);
    const M3 cx = detail::skew<Scalar>(body.com.cast<Scalar>());
    ic[i].template topLeftCorner<3, 3>() = body.inertia.cast<Scalar>() + mass * cx * cx.transpose();
    ic[i].template topRightCorner<3, 3>() = mass * cx;
    ic[i].template bottomLeftCorner<3, 3>() = mass * cx.transpose();
    ic[i].template bottomRightCorner<3, 3>() = mass * M3::Identity();
  }

  // composite inertias, leaves first
  for (auto it = model.joints.rbegin(); it != model.joints.rend(); ++it) {
    const std::size_t c = idx(it->child);
    ic[idx(it->parent)] += xf[c] * ic[c] * xf[c].transpose();
  }

  // column of every movable joint, carried towards the root
  const int n = model.dof();
  detail::MatrixX<Scalar> m = detail::MatrixX<Scalar>::Zero(n, n);
  auto motion_subspace = [](const Joint& joint) {
    Vector6 s = Vector6::Zero();
    if (joint.type == JointType::kRevolute) s.template head<3>() = joint.axis.cast<Scalar>();
    if (joint.type == JointType::kPrismatic) s.template tail<3>() = joint.axis.cast<Scalar>();
    return s;
  };
  for (const Joint& joint : model.joints) {
    if (joint.coordinate < 0) continue;
    const int l = joint.coordinate;
    Vector6 f = ic[idx(joint.child)] * motion_subspace(joint);
    int b = joint.child;
    while (b != 0) {
      const Joint& jb = model.joints[idx(model.bodies[idx(b)].parent_joint)];
      if (jb.coordinate >= 0) {
        m(jb.coordinate, l) = motion_subspace(jb).dot(f);
        m(l, jb.coordinate) = m(jb.coordinate, l);
      }
      f = xf[idx(b)] * f;
      b = jb.parent;
    }
  }
  return m;
}
inline Eigen::MatrixXd mass_matrix(const Model& model, const Eigen::VectorXd& q) {
  return mass_matrix<double>(model, q);
}

/// \brief World linear-velocity Jacobian of a point fixed in a body,
/// \f$ \dot p = J(q)\dot q \f$; column k is \f$ z_k \times (p - o_k) \f$ for a
/// revolute and \f$ z_k \f$ for a prismatic ancestor joint (world axis \f$ z_k \f$,
/// origin \f$ o_k \f$), zero otherwise.
/// \param model: the rigid-body tree
/// \param q: joint positions, NQ
/// \param body: index into Model::bodies
/// \param point_in_body: the point in the body frame, 3
/// \return J, 3 x NQ
template <typename Scalar>
detail::MatrixX<Scalar> point_jacobian(const Model& model, const detail::VectorX<Scalar>& q, int body,
                                       const detail::Vector3<Scalar>& point_in_body) {
  using detail::idx;
  detail::check_body(model, body, "point_jacobian");
  const std::vector<detail::Pose<Scalar>> pose = body_poses(model, q);
  const detail::Vector3<Scalar> p = pose[idx(body)] * point_in_body;
  detail::MatrixX<Scalar> jac = detail::MatrixX<Scalar>::Zero(3, model.dof());
  for (int b = body; b != 0;) {
    const Joint& joint = model.joints[idx(model.bodies[idx(b)].parent_joint)];
    const detail::Pose<Scalar>& t = pose[idx(b)];
    const detail::Vector3<Scalar> z = t.linear() * joint.axis.cast<Scalar>();
    if (joint.type == JointType::kRevolute) jac.col(joint.coordinate) = z.cross(p - t.translation());
    if (joint.type == JointType::kPrismatic) jac.col(joint.coordinate) = z;
    b = joint.parent;
  }
  return jac;
}
inline Eigen::MatrixXd point_jacobian(const Model& model, const Eigen::VectorXd& q, int body,
                                      const Eigen::Vector3d& point_in_body) {
  return point_jacobian<double>(model, q, body, point_in_body);
}

/// \brief Kinetic energy \f$ T = \sum_i \tfrac12 m_i |v_{c,i}|^2 + \tfrac12 \omega_i^T I_i \omega_i \f$
/// from body velocities (forward velocity pass, not the mass matrix).
/// \param model: the rigid-body tree
/// \param q: joint positions, NQ
/// \param qd: joint velocities, NQ
/// \return T, J
template <typename Scalar>
Scalar kinetic_energy(const Model& model, const detail::VectorX<Scalar>& q, const detail::VectorX<Scalar>& qd) {
  using detail::idx;
  using V3 = detail::Vector3<Scalar>;
  detail::check_size(model, q, "q");
  detail::check_size(model, qd, "qd");
  const std::vector<detail::Pose<Scalar>> x = detail::parent_transforms(model, q);
  std::vector<V3> w(model.bodies.size(), V3::Zero()), v(model.bodies.size(), V3::Zero());
  Scalar t(0);
  for (const Joint& joint : model.joints) {
    const std::size_t p = idx(joint.parent);
    const std::size_t c = idx(joint.child);
    const detail::Matrix3<Scalar> rt = x[c].linear().transpose();
    const V3 axis = joint.axis.cast<Scalar>();
    const Scalar s = detail::coord(joint, qd);
    w[c] = rt * w[p];
    v[c] = rt * (v[p] + w[p].cross(x[c].translation()));
    if (joint.type == JointType::kRevolute) w[c] += axis * s;
    if (joint.type == JointType::kPrismatic) v[c] += axis * s;
    const Body& body = model.bodies[c];
    const V3 vc = v[c] + w[c].cross(body.com.cast<Scalar>());
    t += Scalar(0.5) * Scalar(body.mass) * vc.squaredNorm() +
         Scalar(0.5) * w[c].dot(body.inertia.cast<Scalar>() * w[c]);
  }
  return t;
}
inline double kinetic_energy(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  return kinetic_energy<double>(model, q, qd);
}

/// \brief Potential energy \f$ U = -\sum_i m_i\, g^T c_i \f$, \f$ c_i \f$ the world CoM.
/// \param model: the rigid-body tree
/// \param q: joint positions, NQ
/// \return U, J (zero at the world origin)
template <typename Scalar>
Scalar potential_energy(const Model& model, const detail::VectorX<Scalar>& q) {
  const std::vector<detail::Pose<Scalar>> pose = body_poses(model, q);
  Scalar u(0);
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& body = model.bodies[i];
    u -= Scalar(body.mass) * model.gravity.cast<Scalar>().dot(pose[i] * body.com.cast<Scalar>());
  }
  return u;
}
inline double potential_energy(const Model& model, const Eigen::VectorXd& q) {
  return potential_energy<double>(model, q);
}

}  // namespace mbgen
