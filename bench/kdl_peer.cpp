#include "kdl_peer.hpp"

#include <stdexcept>
#include <string>

namespace mbgen::bench {
namespace {

KDL::Vector vec(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

KDL::Segment segment(const Model& model, const Joint& j) {
  const Eigen::Matrix3d r = rpy_to_matrix(j.origin_rpy);
  const KDL::Rotation rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
  const KDL::Frame origin(rotation, vec(j.origin_xyz));
  const Eigen::Vector3d axis_in_parent = r * j.axis;
  KDL::Joint joint(j.name, KDL::Joint::Fixed);
  if (j.type == JointType::kRevolute) joint = KDL::Joint(j.name, origin.p, vec(axis_in_parent), KDL::Joint::RotAxis);
  if (j.type == JointType::kPrismatic) joint = KDL::Joint(j.name, origin.p, vec(axis_in_parent), KDL::Joint::TransAxis);
  const Body& b = model.bodies[static_cast<std::size_t>(j.child)];
  const Eigen::Matrix3d& i = b.inertia;
  const KDL::RotationalInertia about_com(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2));
  return KDL::Segment(b.name, joint, origin, KDL::RigidBodyInertia(b.mass, vec(b.com), about_com));
}

}  // namespace

KdlPeer::~KdlPeer() = default;

KdlPeer::KdlPeer(const Model& model) : tree_(model.bodies[0].name) {
  const auto n = static_cast<unsigned>(model.dof());
  const KDL::Vector g = vec(model.gravity);
  // a serial chain: every joint hangs from the previous joint's child
  is_chain_ = true;
  for (std::size_t j = 0; j < model.joints.size(); ++j)
    if (model.joints[j].parent != (j == 0 ? 0 : model.joints[j - 1].child)) is_chain_ = false;
  std::vector<unsigned> kdl_number(model.joints.size(), 0);
  unsigned movable = 0;
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    const KDL::Segment s = segment(model, joint);
    if (joint.type != JointType::kFixed) kdl_number[j] = movable++;
    if (is_chain_) chain_.addSegment(s);
    if (!tree_.addSegment(s, model.bodies[static_cast<std::size_t>(joint.parent)].name))
      throw std::runtime_error("KDL::Tree::addSegment failed for " + joint.name);
  }
  for (int j : model.coordinates) index_.push_back(kdl_number[static_cast<std::size_t>(j)]);
  if (is_chain_) {
    // chain joint numbers are in segment order, which is the joint order here
    chain_id_ = std::make_unique<KDL::ChainIdSolver_RNE>(chain_, g);
    chain_dyn_ = std::make_unique<KDL::ChainDynParam>(chain_, g);
    chain_fd_ = std::make_unique<KDL::ChainFdSolver_RNE>(chain_, g);
    chain_wrenches_.assign(chain_.getNrOfSegments(), KDL::Wrench::Zero());
  } else {
    // tree joint numbers: KDL counts movable segments in addSegment order, as above
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      const Joint& joint = model.joints[j];
      if (joint.type == JointType::kFixed) continue;
      const auto it = tree_.getSegment(model.bodies[static_cast<std::size_t>(joint.child)].name);
      if (GetTreeElementQNr(it->second) != kdl_number[j]) throw std::runtime_error("unexpected KDL tree numbering");
    }
    tree_id_ = std::make_unique<KDL::TreeIdSolver_RNE>(tree_, g);
    tree_id_no_gravity_ = std::make_unique<KDL::TreeIdSolver_RNE>(tree_, KDL::Vector::Zero());
  }
  for (KDL::JntArray* a : {&q_, &qd_, &qdd_, &out_, &zero_}) a->resize(n);
  kdl_m_.resize(n);
  result_.resize(n);
  m_.resize(n, n);
}

void KdlPeer::load(KDL::JntArray& to, const Eigen::VectorXd& from) const {
  for (std::size_t k = 0; k < index_.size(); ++k) to(index_[k]) = from[static_cast<Eigen::Index>(k)];
}

VectorView KdlPeer::store(const KDL::JntArray& from) {
  for (std::size_t k = 0; k < index_.size(); ++k) result_[static_cast<Eigen::Index>(k)] = from(index_[k]);
  return VectorView(result_.data(), result_.size());
}

VectorView KdlPeer::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                 const Eigen::VectorXd& qdd) {
  load(q_, q);
  load(qd_, qd);
  load(qdd_, qdd);
  const int rc = is_chain_ ? chain_id_->CartToJnt(q_, qd_, qdd_, chain_wrenches_, out_)
                           : tree_id_->CartToJnt(q_, qd_, qdd_, tree_wrenches_, out_);
  if (rc < 0) throw std::runtime_error("KDL inverse dynamics failed");
  return store(out_);
}

MatrixView KdlPeer::mass_matrix(const Eigen::VectorXd& q) {
  if (!is_chain_) throw std::logic_error("KDL has no mass matrix solver for trees");
  load(q_, q);
  if (chain_dyn_->JntToMass(q_, kdl_m_) < 0) throw std::runtime_error("KDL JntToMass failed");
  for (std::size_t r = 0; r < index_.size(); ++r)
    for (std::size_t c = 0; c < index_.size(); ++c)
      m_(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = kdl_m_(index_[r], index_[c]);
  return MatrixView(m_.data(), m_.rows(), m_.cols());
}

MatrixView KdlPeer::mass_matrix_by_columns(const Eigen::VectorXd& q) {
  if (is_chain_) throw std::logic_error("use mass_matrix (ChainDynParam) on a chain");
  load(q_, q);
  for (std::size_t c = 0; c < index_.size(); ++c) {
    qdd_.data.setZero();
    qdd_(index_[c]) = 1.0;
    if (tree_id_no_gravity_->CartToJnt(q_, zero_, qdd_, tree_wrenches_, out_) < 0)
      throw std::runtime_error("KDL inverse dynamics failed");
    m_.col(static_cast<Eigen::Index>(c)) = store(out_);
  }
  return MatrixView(m_.data(), m_.rows(), m_.cols());
}

VectorView KdlPeer::coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  if (!is_chain_) throw std::logic_error("KDL ChainDynParam needs a chain");
  load(q_, q);
  load(qd_, qd);
  if (chain_dyn_->JntToCoriolis(q_, qd_, out_) < 0) throw std::runtime_error("KDL JntToCoriolis failed");
  return store(out_);
}

VectorView KdlPeer::gravity(const Eigen::VectorXd& q) {
  if (!is_chain_) throw std::logic_error("KDL ChainDynParam needs a chain");
  load(q_, q);
  if (chain_dyn_->JntToGravity(q_, out_) < 0) throw std::runtime_error("KDL JntToGravity failed");
  return store(out_);
}

VectorView KdlPeer::forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                 const Eigen::VectorXd& tau) {
  if (!is_chain_) throw std::logic_error("KDL forward dynamics needs a chain");
  load(q_, q);
  load(qd_, qd);
  load(qdd_, tau);
  if (chain_fd_->CartToJnt(q_, qd_, qdd_, chain_wrenches_, out_) < 0) throw std::runtime_error("KDL FD failed");
  return store(out_);
}

}  // namespace mbgen::bench
