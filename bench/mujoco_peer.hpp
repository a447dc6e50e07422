// MuJoCo 2.2.2 on the same bodies as an mbgen::Model (MJCF from to_mjcf,
// loaded through MuJoCo's virtual file system). Vectors in the model's q order;
// MuJoCo's depth-first dof order is mapped by joint name.
#pragma once

#include <mbgen/model.hpp>

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

namespace mbgen::bench {

class MujocoPeer {
 public:
  /// \param motors: one motor per coordinate (ctrl = tau), for transition_derivatives
  explicit MujocoPeer(const Model& model, bool motors = false);
  ~MujocoPeer();
  MujocoPeer(const MujocoPeer&) = delete;
  MujocoPeer& operator=(const MujocoPeer&) = delete;

  /// Full pipeline a user pays: mj_inverse (position stage with kinematics,
  /// CRB and factorisation; velocity stage; RNE). \return qfrc_inverse, NQ
  const Eigen::VectorXd& inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                          const Eigen::VectorXd& qdd);
  /// The least MuJoCo needs for tau: mj_kinematics, mj_comPos, mj_comVel,
  /// mj_rne(flg_acc = 1). \return tau, NQ
  const Eigen::VectorXd& inverse_dynamics_rne(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                              const Eigen::VectorXd& qdd);
  /// mj_kinematics, mj_comPos, mj_crb, mj_fullM. \return M, NQ x NQ
  const Eigen::MatrixXd& mass_matrix(const Eigen::VectorXd& q);
  /// mj_forward with qfrc_applied = tau (full pipeline). \return qacc, NQ
  const Eigen::VectorXd& forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                          const Eigen::VectorXd& tau);
  /// mjd_transitionFD (centered differences of mj_step, step `eps`) at (q, qd) with
  /// ctrl = tau; needs motors. Fills A = d x' / d x and B = d x' / d ctrl, x = (qpos, qvel),
  /// read by derivatives_from_transition.
  void transition_fd(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau, double eps);
  /// The forward dynamics' partials recovered from the last transition_fd, in q order: with
  /// MuJoCo's (semi-implicit) Euler step qd' = qd + h qdd, d qd' / d (q, qd, tau) =
  /// (h dqdd/dq, E + h dqdd/dqd, h dqdd/dtau). \return {dqdd_dq, dqdd_dqd, dqdd_dtau}
  std::array<Eigen::MatrixXd, 3> derivatives_from_transition() const;

 private:
  void load(mjtNum* to, const Eigen::VectorXd& from) const;
  const Eigen::VectorXd& store(const mjtNum* from);

  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::vector<int> dof_;  // dof_[k]: MuJoCo dof (= qpos) address of coordinate k
  std::vector<mjtNum> buffer_, dense_, a_, b_;
  Eigen::VectorXd result_;
  Eigen::MatrixXd mass_;
};

}  // namespace mbgen::bench
