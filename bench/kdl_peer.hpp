// Orocos KDL 1.5 on the same bodies as an mbgen::Model: a KDL::Chain for serial
// models, a KDL::Tree for branched ones. Vectors in and out are in the model's
// q order; results live in buffers owned by the peer (no allocation per call).
#pragma once

#include <mbgen/model.hpp>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include <memory>
#include <vector>

namespace mbgen::bench {

/// Results are views of buffers that kdl_peer.cpp allocates. That file is built like
/// Debian's KDL (baseline x86-64, Eigen heap blocks aligned to 16 bytes) even in a
/// -march=native build, whose Eigen would assume 32- or 64-byte aligned blocks; an unaligned
/// Map is safe on both sides of that boundary, a `const Eigen::VectorXd&` is not.
using VectorView = Eigen::Map<const Eigen::VectorXd>;
using MatrixView = Eigen::Map<const Eigen::MatrixXd>;

class KdlPeer {
 public:
  /// Builds one KDL::Segment per joint: the KDL joint (RotAxis/TransAxis/Fixed)
  /// sits at the joint origin with its axis in the parent frame, f_tip is the
  /// joint origin, and the RigidBodyInertia is the child body's (CoM, tensor).
  explicit KdlPeer(const Model& model);
  /// Out of line, so that KDL's Eigen members are freed by code built like Debian's KDL.
  ~KdlPeer();
  KdlPeer(const KdlPeer&) = delete;
  KdlPeer& operator=(const KdlPeer&) = delete;

  bool is_chain() const { return is_chain_; }

  /// ChainIdSolver_RNE or TreeIdSolver_RNE::CartToJnt. \return tau, NQ
  VectorView inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                          const Eigen::VectorXd& qdd);
  /// Chains: ChainDynParam::JntToMass. \return M, NQ x NQ
  MatrixView mass_matrix(const Eigen::VectorXd& q);
  /// Trees only (KDL has no tree CRBA): column i = TreeIdSolver_RNE(q, 0, e_i) without gravity.
  MatrixView mass_matrix_by_columns(const Eigen::VectorXd& q);
  /// Chains: ChainDynParam::JntToCoriolis (C(q, qd) qd). \return V, NQ
  VectorView coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  /// Chains: ChainDynParam::JntToGravity. \return G, NQ
  VectorView gravity(const Eigen::VectorXd& q);
  /// Chains: ChainFdSolver_RNE::CartToJnt. \return qdd, NQ
  VectorView forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                          const Eigen::VectorXd& tau);

 private:
  void load(KDL::JntArray& to, const Eigen::VectorXd& from) const;
  VectorView store(const KDL::JntArray& from);

  bool is_chain_ = false;
  std::vector<unsigned> index_;  // index_[k]: KDL joint number of coordinate k
  KDL::Chain chain_;
  KDL::Tree tree_;
  std::unique_ptr<KDL::ChainIdSolver_RNE> chain_id_;
  std::unique_ptr<KDL::ChainDynParam> chain_dyn_;
  std::unique_ptr<KDL::ChainFdSolver_RNE> chain_fd_;
  std::unique_ptr<KDL::TreeIdSolver_RNE> tree_id_;
  std::unique_ptr<KDL::TreeIdSolver_RNE> tree_id_no_gravity_;
  KDL::JntArray q_, qd_, qdd_, out_, zero_;
  KDL::JntSpaceInertiaMatrix kdl_m_;
  KDL::Wrenches chain_wrenches_;
  KDL::WrenchMap tree_wrenches_;
  Eigen::VectorXd result_;
  Eigen::MatrixXd m_;
};

}  // namespace mbgen::bench
