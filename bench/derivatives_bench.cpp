// The emitted derivatives (inverse_dynamics_derivatives, forward_dynamics_derivatives)
// against the ways a user gets them without: central finite differences of the emitted
// inverse_dynamics / forward_dynamics, forward-mode Eigen::AutoDiffScalar through the same
// functions, and MuJoCo 2.2.2's mjd_transitionFD (centered differences of mj_step, from
// which d qdd / d (q, qd, tau) follow); plus one inverse_dynamics and one forward_dynamics
// call for the ratios. Models: chinup14 (generated/), a random 7-dof 3D arm with general
// axes and offsets (bench/models/arm7.urdf), a vendor-like 7-dof arm with the KUKA LBR iiwa 14's
// layout (bench/models/arm7_iiwa.urdf: axes along z, +-pi/2 twists written 1.5708; as given and
// with --snap-angles 1e-4), the 32-dof planar chain and the random 28-dof 3D
// tree of the tests (tests/models/random_tree28.urdf: the loop form). One process, the
// same seeded states for every method, and before any timing a cross-check that every
// method computes the same matrices (printed; abort beyond the limits below).
//   derivatives_bench [google-benchmark flags]

// AutoDiff through chain32's loop-form forward_dynamics keeps M's 528 packed entries as
// 97-double scalars (410 kB on the stack), above Eigen's default 128 kB static check for
// fixed-size objects; 0 lifts the check (the main thread's 8 MB stack holds it).
#define EIGEN_STACK_ALLOCATION_LIMIT 0

#include "mujoco_peer.hpp"

#include "model_io.hpp"

#include "arm7.hpp"
#include "arm7_iiwa.hpp"
#include "arm7_iiwa_snap.hpp"
#include "chain32.hpp"
#include "chinup14.hpp"
#include "tree28.hpp"

#include <benchmark/benchmark.h>

#include <unsupported/Eigen/AutoDiff>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace mbgen::bench {
namespace {

constexpr std::size_t kStates = 16;   // states cycled through in every timing loop
constexpr unsigned kSeed = 20261217;  // one seed for every model and method
// Cross-check limits, max |a - b| / max |b| per matrix against the emitted derivatives:
constexpr double kFdAgreement = 1e-5;       // central differences, h = cbrt(eps) (1 + |x|): ~1e-9 seen
constexpr double kAutoDiffAgreement = 1e-10;  // AutoDiff: round-off only (~1e-14 seen)
// MuJoCo: centered differences of a whole Euler step with eps = 1e-6, divided by the
// step h = 2 ms, so its round-off (1e-16 |qd| / eps) / h is ~1e-7 of the scale
constexpr double kMujocoAgreement = 1e-4;
constexpr double kMujocoEps = 1e-6;  // mjd_transitionFD's step (MuJoCo's own default in its tests)

// One generated header behind static functions, so every benchmark is written once.
// AUTODIFF: whether AutoDiff through the header is timed (off for the 28-dof 3D tree, whose
// AutoDiff instantiations need 11 GB and minutes to compile).
#define MBGEN_BENCH_DERIVATIVE_MODEL(ID, AUTODIFF)                                            \
  struct ID {                                                                                 \
    static constexpr const char* kName = #ID;                                                 \
    static constexpr bool kAutoDiff = AUTODIFF;                                               \
    static constexpr int kDof = mbgen::models::ID::kDof;                                      \
    using Vec = Eigen::Matrix<double, kDof, 1>;                                               \
    using Mat = Eigen::Matrix<double, kDof, kDof>;                                            \
    template <class V>                                                                        \
    static auto id(const V& q, const V& qd, const V& qdd) {                                   \
      return mbgen::models::ID::inverse_dynamics(q, qd, qdd);                                 \
    }                                                                                         \
    template <class V>                                                                        \
    static auto fd(const V& q, const V& qd, const V& tau) {                                   \
      return mbgen::models::ID::forward_dynamics(q, qd, tau);                                 \
    }                                                                                         \
    static auto id_derivatives(const Vec& q, const Vec& qd, const Vec& qdd) {                 \
      return mbgen::models::ID::inverse_dynamics_derivatives(q, qd, qdd);                     \
    }                                                                                         \
    static auto fd_derivatives(const Vec& q, const Vec& qd, const Vec& tau) {                 \
      return mbgen::models::ID::forward_dynamics_derivatives(q, qd, tau);                     \
    }                                                                                         \
  }
MBGEN_BENCH_DERIVATIVE_MODEL(chinup14, true);
MBGEN_BENCH_DERIVATIVE_MODEL(arm7, true);
MBGEN_BENCH_DERIVATIVE_MODEL(arm7_iiwa, true);
MBGEN_BENCH_DERIVATIVE_MODEL(arm7_iiwa_snap, true);
MBGEN_BENCH_DERIVATIVE_MODEL(chain32, true);
MBGEN_BENCH_DERIVATIVE_MODEL(tree28, false);
#undef MBGEN_BENCH_DERIVATIVE_MODEL

template <class G>
struct States {
  std::vector<typename G::Vec> q, qd, qdd, tau;  // tau = inverse_dynamics(q, qd, qdd)
};

// hinges in [-pi, pi], slides in [-0.5, 0.5] m, qd in [-2, 2], qdd in [-4, 4] (as peers_bench)
template <class G>
States<G> random_states(const Model& model) {
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  States<G> s;
  for (std::size_t i = 0; i < kStates; ++i) {
    typename G::Vec q, qd, qdd;
    for (int k = 0; k < G::kDof; ++k) {
      q[k] = unit(rng) * (model.coordinate_joint(k).type == JointType::kPrismatic ? 0.5 : M_PI);
      qd[k] = 2.0 * unit(rng);
      qdd[k] = 4.0 * unit(rng);
    }
    s.q.push_back(q);
    s.qd.push_back(qd);
    s.qdd.push_back(qdd);
    s.tau.push_back(G::id(q, qd, qdd));
  }
  return s;
}

/// Central differences with h_k = cbrt(eps) (1 + |x_k|) per coordinate (the step that
/// balances truncation h^2 against round-off eps / h), the representable step taken.
template <int N, class F>
Eigen::Matrix<double, N, N> central_differences(F f, const Eigen::Matrix<double, N, 1>& x) {
  const double cbrt_eps = std::cbrt(std::numeric_limits<double>::epsilon());
  Eigen::Matrix<double, N, N> j;
  for (int k = 0; k < N; ++k) {
    Eigen::Matrix<double, N, 1> xp = x, xm = x;
    xp[k] += cbrt_eps * (1.0 + std::abs(x[k]));
    xm[k] -= cbrt_eps * (1.0 + std::abs(x[k]));
    j.col(k) = (f(xp) - f(xm)) / (xp[k] - xm[k]);
  }
  return j;
}

template <class G>
struct IdPartials {
  typename G::Mat dtau_dq, dtau_dqd;
};
template <class G>
struct FdPartials {
  typename G::Mat dqdd_dq, dqdd_dqd, dqdd_dtau;
};

template <class G>
IdPartials<G> id_by_differences(const typename G::Vec& q, const typename G::Vec& qd, const typename G::Vec& qdd) {
  using V = typename G::Vec;
  return {central_differences<G::kDof>([&](const V& x) { return V(G::id(x, qd, qdd)); }, q),
          central_differences<G::kDof>([&](const V& x) { return V(G::id(q, x, qdd)); }, qd)};
}

template <class G>
FdPartials<G> fd_by_differences(const typename G::Vec& q, const typename G::Vec& qd, const typename G::Vec& tau) {
  using V = typename G::Vec;
  return {central_differences<G::kDof>([&](const V& x) { return V(G::fd(x, qd, tau)); }, q),
          central_differences<G::kDof>([&](const V& x) { return V(G::fd(q, x, tau)); }, qd),
          central_differences<G::kDof>([&](const V& x) { return V(G::fd(q, qd, x)); }, tau)};
}

/// AutoDiff with K directions: x seeded with directions offset .. offset + N - 1.
template <int K, int N>
Eigen::Matrix<Eigen::AutoDiffScalar<Eigen::Matrix<double, K, 1>>, N, 1> seeded(const Eigen::Matrix<double, N, 1>& x,
                                                                                int offset) {
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, K, 1>>;
  Eigen::Matrix<Ad, N, 1> r;
  for (int i = 0; i < N; ++i) r[i] = Ad(x[i], K, offset + i);
  return r;
}

// d tau / d (q, qd) in one forward-mode pass of 2 N directions (qdd a constant)
template <class G>
IdPartials<G> id_by_autodiff(const typename G::Vec& q, const typename G::Vec& qd, const typename G::Vec& qdd) {
  constexpr int N = G::kDof;
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 2 * N, 1>>;
  const Eigen::Matrix<Ad, N, 1> tau = G::id(seeded<2 * N>(q, 0), seeded<2 * N>(qd, N), qdd.template cast<Ad>().eval());
  IdPartials<G> r;
  for (int i = 0; i < N; ++i) {
    r.dtau_dq.row(i) = tau[i].derivatives().template head<N>().transpose();
    r.dtau_dqd.row(i) = tau[i].derivatives().template tail<N>().transpose();
  }
  return r;
}

// d qdd / d (q, qd, tau) in one forward-mode pass of 3 N directions
template <class G>
FdPartials<G> fd_by_autodiff(const typename G::Vec& q, const typename G::Vec& qd, const typename G::Vec& tau) {
  constexpr int N = G::kDof;
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 3 * N, 1>>;
  const Eigen::Matrix<Ad, N, 1> qdd = G::fd(seeded<3 * N>(q, 0), seeded<3 * N>(qd, N), seeded<3 * N>(tau, 2 * N));
  FdPartials<G> r;
  for (int i = 0; i < N; ++i) {
    r.dqdd_dq.row(i) = qdd[i].derivatives().template segment<N>(0).transpose();
    r.dqdd_dqd.row(i) = qdd[i].derivatives().template segment<N>(N).transpose();
    r.dqdd_dtau.row(i) = qdd[i].derivatives().template segment<N>(2 * N).transpose();
  }
  return r;
}

/// Largest disagreement seen per "quantity/model/method".
std::map<std::string, std::pair<double, double>>& agreement() {
  static std::map<std::string, std::pair<double, double>> worst;  // {max relative difference, limit}
  return worst;
}

void compare(const std::string& key, const Eigen::MatrixXd& value, const Eigen::MatrixXd& reference, double limit) {
  const double scale = std::max(reference.cwiseAbs().maxCoeff(), 1e-300);
  const double rel = (value - reference).cwiseAbs().maxCoeff() / scale;
  auto& worst = agreement()[key];
  worst.first = std::max(worst.first, std::isfinite(rel) ? rel : INFINITY);
  worst.second = limit;
}

template <class Fn>
void add(const std::string& name, Fn fn) {
  benchmark::RegisterBenchmark(name.c_str(), [fn](benchmark::State& st) mutable {
    std::size_t i = 0;
    for (auto _ : st) {
      fn(i);
      i = i + 1 == kStates ? 0 : i + 1;
    }
  });
}

template <class T>
void keep(const T& value) {
  benchmark::DoNotOptimize(value);
}

/// What one model's benchmarks keep alive.
struct Peer {
  Model model;
  std::unique_ptr<MujocoPeer> mujoco;
  std::vector<Eigen::VectorXd> q, qd, tau;  // the same states as VectorXd, for MuJoCo
};

std::vector<std::unique_ptr<Peer>>& peers() {
  static std::vector<std::unique_ptr<Peer>> all;
  return all;
}

/// Cross-checks and registers every method on model G (file `path`, loaded with
/// LoadOptions::snap_angles = `snap_angles` as G was generated, so MuJoCo gets the same model).
template <class G>
void add_model(const std::string& path, double snap_angles = 0.0) {
  auto peer = std::make_unique<Peer>();
  LoadOptions load;
  load.snap_angles = snap_angles;
  peer->model = load_model(path, load);
  if (peer->model.dof() != G::kDof) {
    std::fprintf(stderr, "derivatives_bench: %s has %d dofs, header %d\n", path.c_str(), peer->model.dof(), G::kDof);
    std::exit(1);
  }
  peer->mujoco = std::make_unique<MujocoPeer>(peer->model, true);
  const auto s = std::make_shared<States<G>>(random_states<G>(peer->model));
  for (std::size_t i = 0; i < kStates; ++i) {
    peer->q.push_back(s->q[i]);
    peer->qd.push_back(s->qd[i]);
    peer->tau.push_back(s->tau[i]);
  }
  const std::string m = G::kName;

  // cross-check at every state, the emitted derivatives as reference
  for (std::size_t i = 0; i < kStates; ++i) {
    const auto did = G::id_derivatives(s->q[i], s->qd[i], s->qdd[i]);
    const IdPartials<G> fid = id_by_differences<G>(s->q[i], s->qd[i], s->qdd[i]);
    compare("dID/" + m + " dtau_dq: central differences", fid.dtau_dq, did.dtau_dq, kFdAgreement);
    compare("dID/" + m + " dtau_dqd: central differences", fid.dtau_dqd, did.dtau_dqd, kFdAgreement);
    if constexpr (G::kAutoDiff) {
      const IdPartials<G> aid = id_by_autodiff<G>(s->q[i], s->qd[i], s->qdd[i]);
      compare("dID/" + m + " dtau_dq: AutoDiff", aid.dtau_dq, did.dtau_dq, kAutoDiffAgreement);
      compare("dID/" + m + " dtau_dqd: AutoDiff", aid.dtau_dqd, did.dtau_dqd, kAutoDiffAgreement);
    }
    const auto dfd = G::fd_derivatives(s->q[i], s->qd[i], s->tau[i]);
    compare("dFD/" + m + " qdd: emitted vs state", dfd.qdd, s->qdd[i], kAutoDiffAgreement);
    const FdPartials<G> ffd = fd_by_differences<G>(s->q[i], s->qd[i], s->tau[i]);
    compare("dFD/" + m + " dqdd_dq: central differences", ffd.dqdd_dq, dfd.dqdd_dq, kFdAgreement);
    compare("dFD/" + m + " dqdd_dqd: central differences", ffd.dqdd_dqd, dfd.dqdd_dqd, kFdAgreement);
    compare("dFD/" + m + " dqdd_dtau: central differences", ffd.dqdd_dtau, dfd.dqdd_dtau, kFdAgreement);
    if constexpr (G::kAutoDiff) {
      const FdPartials<G> afd = fd_by_autodiff<G>(s->q[i], s->qd[i], s->tau[i]);
      compare("dFD/" + m + " dqdd_dq: AutoDiff", afd.dqdd_dq, dfd.dqdd_dq, kAutoDiffAgreement);
      compare("dFD/" + m + " dqdd_dqd: AutoDiff", afd.dqdd_dqd, dfd.dqdd_dqd, kAutoDiffAgreement);
      compare("dFD/" + m + " dqdd_dtau: AutoDiff", afd.dqdd_dtau, dfd.dqdd_dtau, kAutoDiffAgreement);
    }
    peer->mujoco->transition_fd(peer->q[i], peer->qd[i], peer->tau[i], kMujocoEps);
    const auto mj = peer->mujoco->derivatives_from_transition();
    compare("dFD/" + m + " dqdd_dq: MuJoCo mjd_transitionFD", mj[0], dfd.dqdd_dq, kMujocoAgreement);
    compare("dFD/" + m + " dqdd_dqd: MuJoCo mjd_transitionFD", mj[1], dfd.dqdd_dqd, kMujocoAgreement);
    compare("dFD/" + m + " dqdd_dtau: MuJoCo mjd_transitionFD", mj[2], dfd.dqdd_dtau, kMujocoAgreement);
  }

  const std::string mid = "/" + m + "/";
  add("ID" + mid + "emitted", [s](std::size_t i) { keep(G::id(s->q[i], s->qd[i], s->qdd[i])); });
  add("FD" + mid + "emitted", [s](std::size_t i) { keep(G::fd(s->q[i], s->qd[i], s->tau[i])); });
  add("dID" + mid + "emitted", [s](std::size_t i) { keep(G::id_derivatives(s->q[i], s->qd[i], s->qdd[i])); });
  add("dID" + mid + "central_differences",
      [s](std::size_t i) { keep(id_by_differences<G>(s->q[i], s->qd[i], s->qdd[i])); });
  if constexpr (G::kAutoDiff)
    add("dID" + mid + "autodiff", [s](std::size_t i) { keep(id_by_autodiff<G>(s->q[i], s->qd[i], s->qdd[i])); });
  add("dFD" + mid + "emitted", [s](std::size_t i) { keep(G::fd_derivatives(s->q[i], s->qd[i], s->tau[i])); });
  add("dFD" + mid + "central_differences",
      [s](std::size_t i) { keep(fd_by_differences<G>(s->q[i], s->qd[i], s->tau[i])); });
  if constexpr (G::kAutoDiff)
    add("dFD" + mid + "autodiff", [s](std::size_t i) { keep(fd_by_autodiff<G>(s->q[i], s->qd[i], s->tau[i])); });
  Peer* p = peer.get();
  add("dFD" + mid + "mujoco_transitionFD", [p](std::size_t i) {
    p->mujoco->transition_fd(p->q[i], p->qd[i], p->tau[i], kMujocoEps);
    benchmark::ClobberMemory();
  });
  peers().push_back(std::move(peer));
}

bool report_agreement() {
  bool ok = true;
  std::printf("cross-check against the emitted derivatives (max |a - b| / max |b| over %zu states):\n", kStates);
  for (const auto& [key, worst] : agreement()) {
    const bool pass = worst.first <= worst.second;
    ok = ok && pass;
    std::printf("  %-58s %.2e (limit %.0e)%s\n", key.c_str(), worst.first, worst.second, pass ? "" : "  FAIL");
  }
  std::fflush(stdout);
  return ok;
}

}  // namespace
}  // namespace mbgen::bench

int main(int argc, char** argv) {
  try {
    const std::string src = MBGEN_BENCH_SOURCE_DIR, chains = MBGEN_BENCH_CHAIN_DIR;
    mbgen::bench::add_model<mbgen::bench::chinup14>(src + "/models/chinup14.yaml");
    mbgen::bench::add_model<mbgen::bench::arm7>(src + "/bench/models/arm7.urdf");
    mbgen::bench::add_model<mbgen::bench::arm7_iiwa>(src + "/bench/models/arm7_iiwa.urdf");
    mbgen::bench::add_model<mbgen::bench::arm7_iiwa_snap>(src + "/bench/models/arm7_iiwa.urdf", 1e-4);
    mbgen::bench::add_model<mbgen::bench::chain32>(chains + "/chain32.urdf");
    mbgen::bench::add_model<mbgen::bench::tree28>(src + "/tests/models/random_tree28.urdf");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "derivatives_bench: error: %s\n", e.what());
    return 1;
  }
  if (!mbgen::bench::report_agreement()) {
    std::fprintf(stderr, "derivatives_bench: methods disagree beyond their limits, so the ratios would not compare "
                         "equal work\n");
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
