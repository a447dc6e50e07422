#include "mujoco_peer.hpp"

#include "mjcf_writer.hpp"

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace mbgen::bench {

MujocoPeer::MujocoPeer(const Model& model, bool motors) {
  const std::string xml = to_mjcf(model, motors);
  const char* file = "model.xml";
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo VFS: cannot make " + std::string(file));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file)], xml.data(), xml.size());
  char error[1000] = "";
  m_ = mj_loadXML(file, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m_) throw std::runtime_error("MuJoCo cannot load the model of " + model.name + ": " + error);
  d_ = mj_makeData(m_);
  if (m_->nv != model.dof()) throw std::runtime_error("MuJoCo has " + std::to_string(m_->nv) + " dofs");
  for (const std::string& name : model.coordinate_names()) {
    const int j = mj_name2id(m_, mjOBJ_JOINT, name.c_str());
    if (j < 0 || m_->jnt_qposadr[j] != m_->jnt_dofadr[j]) throw std::runtime_error("MuJoCo joint " + name);
    dof_.push_back(m_->jnt_dofadr[j]);
  }
  buffer_.resize(static_cast<std::size_t>(m_->nv));
  dense_.resize(static_cast<std::size_t>(m_->nv * m_->nv));
  result_.resize(m_->nv);
  mass_.resize(m_->nv, m_->nv);
  a_.resize(static_cast<std::size_t>(4 * m_->nv * m_->nv));
  b_.resize(static_cast<std::size_t>(2 * m_->nv * m_->nu));
}

MujocoPeer::~MujocoPeer() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void MujocoPeer::load(mjtNum* to, const Eigen::VectorXd& from) const {
  for (std::size_t k = 0; k < dof_.size(); ++k) to[dof_[k]] = from[static_cast<Eigen::Index>(k)];
}

const Eigen::VectorXd& MujocoPeer::store(const mjtNum* from) {
  for (std::size_t k = 0; k < dof_.size(); ++k) result_[static_cast<Eigen::Index>(k)] = from[dof_[k]];
  return result_;
}

const Eigen::VectorXd& MujocoPeer::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                    const Eigen::VectorXd& qdd) {
  load(d_->qpos, q);
  load(d_->qvel, qd);
  load(d_->qacc, qdd);
  mj_inverse(m_, d_);
  return store(d_->qfrc_inverse);
}

const Eigen::VectorXd& MujocoPeer::inverse_dynamics_rne(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                        const Eigen::VectorXd& qdd) {
  load(d_->qpos, q);
  load(d_->qvel, qd);
  load(d_->qacc, qdd);
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  mj_comVel(m_, d_);
  mj_rne(m_, d_, 1, buffer_.data());
  return store(buffer_.data());
}

const Eigen::MatrixXd& MujocoPeer::mass_matrix(const Eigen::VectorXd& q) {
  load(d_->qpos, q);
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  mj_crb(m_, d_);
  mj_fullM(m_, dense_.data(), d_->qM);
  const auto nv = static_cast<std::size_t>(m_->nv);
  for (std::size_t r = 0; r < dof_.size(); ++r)
    for (std::size_t c = 0; c < dof_.size(); ++c)
      mass_(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          dense_[static_cast<std::size_t>(dof_[r]) * nv + static_cast<std::size_t>(dof_[c])];
  return mass_;
}

const Eigen::VectorXd& MujocoPeer::forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                    const Eigen::VectorXd& tau) {
  load(d_->qpos, q);
  load(d_->qvel, qd);
  load(d_->qfrc_applied, tau);
  mj_forward(m_, d_);
  return store(d_->qacc);
}

void MujocoPeer::transition_fd(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                               double eps) {
  if (m_->nu != m_->nv) throw std::logic_error("MujocoPeer::transition_fd needs a motor per coordinate");
  load(d_->qpos, q);
  load(d_->qvel, qd);
  for (Eigen::Index k = 0; k < tau.size(); ++k) d_->ctrl[k] = tau[k];  // motors are in q order
  mjd_transitionFD(m_, d_, eps, 1, a_.data(), b_.data(), nullptr, nullptr);
}

std::array<Eigen::MatrixXd, 3> MujocoPeer::derivatives_from_transition() const {
  const int nv = m_->nv;
  const double h = m_->opt.timestep;
  std::array<Eigen::MatrixXd, 3> r{Eigen::MatrixXd(nv, nv), Eigen::MatrixXd(nv, nv), Eigen::MatrixXd(nv, nv)};
  // A and B are row-major; row nv + i of A is d qvel'_i
  const auto a = [&](int row, int col) { return a_[static_cast<std::size_t>(row * 2 * nv + col)]; };
  for (int i = 0; i < nv; ++i) {
    const int ri = dof_[static_cast<std::size_t>(i)];
    for (int j = 0; j < nv; ++j) {
      const int cj = dof_[static_cast<std::size_t>(j)];
      r[0](i, j) = a(nv + ri, cj) / h;
      r[1](i, j) = (a(nv + ri, nv + cj) - (i == j ? 1.0 : 0.0)) / h;
      r[2](i, j) = b_[static_cast<std::size_t>((nv + ri) * nv + j)] / h;
    }
  }
  return r;
}

}  // namespace mbgen::bench
