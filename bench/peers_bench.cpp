// mbgen's generated dynamics against real peers in one process: Orocos KDL
// (recursive Newton-Euler, ChainDynParam) and MuJoCo (mj_inverse, CRB), on the shipped
// models, planar chains, a random 3D tree of 44 dof (bench/models/tree44.urdf) and a humanoid
// of 44 written as vendors write them (bench/models/humanoid44.urdf, also with --snap-angles; both
// trees and chinup14 also with SLEEF's sin/cos, and the trees without it, with -mavx2 and
// without, in translation units of their own as the controls, sleef_bench.cpp), plus
// mbgen's own numeric RNEA when runtime/mbgen/rnea.hpp exists. Same bodies
// (built from the same mbgen::Model), same seeded random states, and before
// any timing a cross-check that every implementation computes the same tau, M,
// V, G and forward dynamics (max relative difference printed; abort if > 1e-9).
//   peers_bench [google-benchmark flags]
#include "generated_models.hpp"
#include "kdl_peer.hpp"
#include "mujoco_peer.hpp"

#include "model_io.hpp"

#include <mbgen/parameters.hpp>

#if __has_include(<mbgen/rnea.hpp>)
#include <mbgen/rnea.hpp>
#define MBGEN_BENCH_HAVE_RNEA 1
#else
#define MBGEN_BENCH_HAVE_RNEA 0
#endif

#if MBGEN_BENCH_HAVE_SLEEF
#include "sleef_bench.hpp"
#endif

#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace mbgen::bench {
namespace {

constexpr std::size_t kStates = 16;      // states cycled through in every timing loop
constexpr unsigned kSeed = 20261214;     // one seed for every model and peer
constexpr double kAgreement = 1e-9;      // max |a - b|_inf / |b|_inf between implementations

struct States {
  std::vector<Eigen::VectorXd> q, qd, qdd, tau;  // tau = mbgen inverse dynamics, the FD input
};

States random_states(const Model& model) {
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  States s;
  const int n = model.dof();
  for (std::size_t i = 0; i < kStates; ++i) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int k = 0; k < n; ++k) {
      const bool slide = model.joints[static_cast<std::size_t>(model.coordinates[static_cast<std::size_t>(k)])].type ==
                         JointType::kPrismatic;
      q[k] = unit(rng) * (slide ? 0.5 : M_PI);
      qd[k] = 2.0 * unit(rng);
      qdd[k] = 4.0 * unit(rng);
    }
    s.q.push_back(q);
    s.qd.push_back(qd);
    s.qdd.push_back(qdd);
  }
  return s;
}

/// Largest relative disagreement seen per "quantity/model/peer".
std::map<std::string, double>& agreement() {
  static std::map<std::string, double> worst;
  return worst;
}

void compare(const std::string& key, const Eigen::MatrixXd& value, const Eigen::MatrixXd& reference) {
  const double scale = std::max(reference.cwiseAbs().maxCoeff(), 1e-300);
  const double rel = (value - reference).cwiseAbs().maxCoeff() / scale;
  double& worst = agreement()[key];
  worst = std::max(worst, std::isfinite(rel) ? rel : INFINITY);
}

/// The peers built for one model, kept alive for the benchmarks.
struct Peers {
  Model model;
  States states;
  std::unique_ptr<KdlPeer> kdl;
  std::unique_ptr<MujocoPeer> mujoco;
};

std::vector<std::unique_ptr<Peers>>& all_peers() {
  static std::vector<std::unique_ptr<Peers>> peers;
  return peers;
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

template <class G>
struct Fixed {
  std::vector<typename G::Vec> q, qd, qdd, tau;
  std::vector<typename G::Mat> m;  // M at each state, for timing the solves alone
};

template <class G>
Fixed<G> fixed_states(const States& s) {
  Fixed<G> f;
  for (std::size_t i = 0; i < kStates; ++i) {
    f.q.push_back(s.q[i]);
    f.qd.push_back(s.qd[i]);
    f.qdd.push_back(s.qdd[i]);
    f.tau.push_back(s.tau[i]);
    f.m.push_back(G::mass_matrix(f.q[i]));
  }
  return f;
}

/// Forward dynamics from the separate generated M, V and G and Eigen's pivoting LDLT
/// (the route before the emitted forward_dynamics existed).
template <class G>
typename G::Vec forward_dynamics_mvg_ldlt(const typename G::Vec& q, const typename G::Vec& qd,
                                          const typename G::Vec& tau) {
  const typename G::Mat m = G::mass_matrix(q);
  return Eigen::LDLT<typename G::Mat>(m).solve(tau - G::coriolis(q, qd) - G::gravity(q));
}

/// The generated M and bias V + G with Eigen's fixed-size (loop, not emitted) LLT.
template <class G>
typename G::Vec forward_dynamics_bias_llt(const typename G::Vec& q, const typename G::Vec& qd,
                                          const typename G::Vec& tau) {
  const typename G::Mat m = G::mass_matrix(q);
  return Eigen::LLT<typename G::Mat>(m).solve(tau - G::bias(q, qd));
}

/// Cross-checks and registers the generated functions `G` of model `id` and,
/// unless `peers_registered`, the peers of the same model.
template <class G>
void add_model(const std::string& id, const std::string& variant, Peers& p, bool register_peers) {
  if (p.model.dof() != G::kDof) {
    std::fprintf(stderr, "peers_bench: %s has %d dofs, header %d\n", id.c_str(), p.model.dof(), G::kDof);
    std::exit(1);
  }
  if (p.states.tau.empty()) {
    for (std::size_t i = 0; i < kStates; ++i)
      p.states.tau.push_back(G::inverse_dynamics(p.states.q[i], p.states.qd[i], p.states.qdd[i]));
  }
  const auto f = std::make_shared<Fixed<G>>(fixed_states<G>(p.states));
  const States& s = p.states;
  KdlPeer& kdl = *p.kdl;
  MujocoPeer& mj = *p.mujoco;

  // cross-check at every benchmark state, the generated code as reference
  for (std::size_t i = 0; i < kStates; ++i) {
    const Eigen::VectorXd tau = G::inverse_dynamics(f->q[i], f->qd[i], f->qdd[i]);
    const Eigen::MatrixXd m = G::mass_matrix(f->q[i]);
    const Eigen::VectorXd v = G::coriolis(f->q[i], f->qd[i]), g = G::gravity(f->q[i]);
    const std::string tag = "/" + id + "/" + variant + " vs ";
    compare("ID" + tag + "kdl", kdl.inverse_dynamics(s.q[i], s.qd[i], s.qdd[i]), tau);
    compare("ID" + tag + "mujoco", mj.inverse_dynamics(s.q[i], s.qd[i], s.qdd[i]), tau);
    compare("ID" + tag + "mujoco_rne", mj.inverse_dynamics_rne(s.q[i], s.qd[i], s.qdd[i]), tau);
    compare("ID" + tag + "M qdd + V + G", m.lazyProduct(s.qdd[i]) + v + g, tau);
    compare("M" + tag + "mujoco", mj.mass_matrix(s.q[i]), m);
    compare("FD" + tag + "qdd", G::forward_dynamics(f->q[i], f->qd[i], f->tau[i]), s.qdd[i]);
    compare("FD" + tag + "M, V, G + LDLT", forward_dynamics_mvg_ldlt<G>(f->q[i], f->qd[i], f->tau[i]), s.qdd[i]);
    compare("FD" + tag + "M, bias + LLT", forward_dynamics_bias_llt<G>(f->q[i], f->qd[i], f->tau[i]), s.qdd[i]);
    compare("FD" + tag + "mujoco", mj.forward_dynamics(s.q[i], s.qd[i], s.tau[i]), s.qdd[i]);
    if (kdl.is_chain()) {
      compare("M" + tag + "kdl", kdl.mass_matrix(s.q[i]), m);
      compare("V" + tag + "kdl", kdl.coriolis(s.q[i], s.qd[i]), v);
      compare("G" + tag + "kdl", kdl.gravity(s.q[i]), g);
      compare("FD" + tag + "kdl", kdl.forward_dynamics(s.q[i], s.qd[i], s.tau[i]), s.qdd[i]);
    } else {
      compare("M" + tag + "kdl_id_columns", kdl.mass_matrix_by_columns(s.q[i]), m);
    }
#if MBGEN_BENCH_HAVE_RNEA
    compare("ID" + tag + "rnea", mbgen::inverse_dynamics(p.model, s.q[i], s.qd[i], s.qdd[i]), tau);
    compare("M" + tag + "rnea", mbgen::mass_matrix(p.model, s.q[i]), m);
#endif
  }

  const std::string mid = "/" + id + "/";
  add("ID" + mid + variant, [f](std::size_t i) { keep(G::inverse_dynamics(f->q[i], f->qd[i], f->qdd[i])); });
  add("M" + mid + variant, [f](std::size_t i) { keep(G::mass_matrix(f->q[i])); });
  add("V" + mid + variant, [f](std::size_t i) { keep(G::coriolis(f->q[i], f->qd[i])); });
  add("G" + mid + variant, [f](std::size_t i) { keep(G::gravity(f->q[i])); });
  add("FD" + mid + variant, [f](std::size_t i) { keep(G::forward_dynamics(f->q[i], f->qd[i], f->tau[i])); });
  add("FD" + mid + variant + "_mvg_ldlt",
      [f](std::size_t i) { keep(forward_dynamics_mvg_ldlt<G>(f->q[i], f->qd[i], f->tau[i])); });
  add("FD" + mid + variant + "_bias_llt",
      [f](std::size_t i) { keep(forward_dynamics_bias_llt<G>(f->q[i], f->qd[i], f->tau[i])); });
  add("BIAS" + mid + variant, [f](std::size_t i) { keep(G::bias(f->q[i], f->qd[i])); });
  if (!register_peers) return;

  // the sin/cos pairs of the hinges alone: the floor under every generated function
  std::vector<int> hinges;
  for (int k = 0; k < p.model.dof(); ++k)
    if (p.model.joints[static_cast<std::size_t>(p.model.coordinates[static_cast<std::size_t>(k)])].type ==
        JointType::kRevolute)
      hinges.push_back(k);
  add("TRIG" + mid + "sincos", [f, hinges](std::size_t i) {
    double acc = 0.0;
    for (int k : hinges) acc += std::sin(f->q[i][k]) * std::cos(f->q[i][k]);
    keep(acc);
  });
  // the same, vectorised by Eigen's array sin/cos (angles gathered beforehand, no heap in the loop)
  auto angles = std::make_shared<std::vector<Eigen::ArrayXd>>();
  for (std::size_t i = 0; i < kStates; ++i) {
    Eigen::ArrayXd a(static_cast<Eigen::Index>(hinges.size()));
    for (std::size_t k = 0; k < hinges.size(); ++k) a[static_cast<Eigen::Index>(k)] = f->q[i][hinges[k]];
    angles->push_back(a);
  }
  add("TRIG" + mid + "eigen_array", [angles](std::size_t i) {
    const Eigen::ArrayXd& a = (*angles)[i];
    keep((a.sin() * a.cos()).sum());
  });
  // the factorisation and solve of forward dynamics alone
  using Mat = typename G::Mat;
  add("SOLVE" + mid + "ldlt", [f](std::size_t i) { keep(Eigen::LDLT<Mat>(f->m[i]).solve(f->tau[i])); });
  add("SOLVE" + mid + "llt", [f](std::size_t i) { keep(Eigen::LLT<Mat>(f->m[i]).solve(f->tau[i])); });
  Peers* pp = &p;
  add("ID" + mid + "kdl", [pp](std::size_t i) {
    const States& s = pp->states;
    keep(pp->kdl->inverse_dynamics(s.q[i], s.qd[i], s.qdd[i]));
  });
  add("ID" + mid + "mujoco", [pp](std::size_t i) {
    const States& s = pp->states;
    keep(pp->mujoco->inverse_dynamics(s.q[i], s.qd[i], s.qdd[i]));
  });
  add("ID" + mid + "mujoco_rne", [pp](std::size_t i) {
    const States& s = pp->states;
    keep(pp->mujoco->inverse_dynamics_rne(s.q[i], s.qd[i], s.qdd[i]));
  });
  add("M" + mid + "mujoco", [pp](std::size_t i) {
    const States& s = pp->states;
    keep(pp->mujoco->mass_matrix(s.q[i]));
  });
  add("FD" + mid + "mujoco", [pp](std::size_t i) {
    const States& s = pp->states;
    keep(pp->mujoco->forward_dynamics(s.q[i], s.qd[i], s.tau[i]));
  });
  if (kdl.is_chain()) {
    add("M" + mid + "kdl", [pp](std::size_t i) {
      const States& s = pp->states;
      keep(pp->kdl->mass_matrix(s.q[i]));
    });
    add("V" + mid + "kdl", [pp](std::size_t i) {
      const States& s = pp->states;
      keep(pp->kdl->coriolis(s.q[i], s.qd[i]));
    });
    add("G" + mid + "kdl", [pp](std::size_t i) {
      const States& s = pp->states;
      keep(pp->kdl->gravity(s.q[i]));
    });
    add("FD" + mid + "kdl", [pp](std::size_t i) {
      const States& s = pp->states;
      keep(pp->kdl->forward_dynamics(s.q[i], s.qd[i], s.tau[i]));
    });
  } else {
    add("M" + mid + "kdl_id_columns", [pp](std::size_t i) {
      const States& s = pp->states;
      keep(pp->kdl->mass_matrix_by_columns(s.q[i]));
    });
  }
#if MBGEN_BENCH_HAVE_RNEA
  add("ID" + mid + "rnea", [pp](std::size_t i) {
    const States& s = pp->states;
    keep(mbgen::inverse_dynamics(pp->model, s.q[i], s.qd[i], s.qdd[i]));
  });
  add("M" + mid + "rnea", [pp](std::size_t i) {
    const States& s = pp->states;
    keep(mbgen::mass_matrix(pp->model, s.q[i]));
  });
#endif
}

#if MBGEN_BENCH_HAVE_SLEEF
/// A model's build in sleef_bench.cpp (`f`: SLEEF, -mavx2 alone or neither) against its default
/// header `G`: cross-checked at every state, then registered as "Q/<model>/<variant>".
template <class G>
void add_sleef(const Peers& p, const sleef::Functions& f) {
  if (f.dof != G::kDof) {
    std::fprintf(stderr, "peers_bench: %s %s has %d dofs, header %d\n", f.id, f.variant, f.dof, G::kDof);
    std::exit(1);
  }
  const std::size_t n = G::kDof;
  std::vector<double> q, qd, qdd, tau;
  for (std::size_t i = 0; i < kStates; ++i) {
    q.insert(q.end(), p.states.q[i].data(), p.states.q[i].data() + n);
    qd.insert(qd.end(), p.states.qd[i].data(), p.states.qd[i].data() + n);
    qdd.insert(qdd.end(), p.states.qdd[i].data(), p.states.qdd[i].data() + n);
    tau.insert(tau.end(), p.states.tau[i].data(), p.states.tau[i].data() + n);
  }
  const std::string tag = std::string("/") + f.id + "/" + f.variant + " vs mbgen";
  for (std::size_t i = 0; i < kStates; ++i) {
    const typename G::Vec qi = p.states.q[i], qdi = p.states.qd[i];
    typename G::Vec id, fd;
    typename G::Mat m;
    f.evaluate("ID", &q[i * n], &qd[i * n], &qdd[i * n], id.data());
    f.evaluate("M", &q[i * n], &qd[i * n], nullptr, m.data());
    f.evaluate("FD", &q[i * n], &qd[i * n], &tau[i * n], fd.data());
    compare("ID" + tag, id, G::inverse_dynamics(qi, qdi, p.states.qdd[i]));
    compare("M" + tag, m, G::mass_matrix(qi));
    compare("FD" + tag, fd, G::forward_dynamics(qi, qdi, p.states.tau[i]));
  }
  f.register_benchmarks(kStates, q.data(), qd.data(), qdd.data(), tau.data());
}
#endif

// snap_angles: LoadOptions::snap_angles (the peers of a model generated with --snap-angles)
Peers& peers_for(const std::string& path, double snap_angles = 0.0) {
  auto p = std::make_unique<Peers>();
  LoadOptions load;
  load.snap_angles = snap_angles;
  p->model = load_model(path, load);
  p->states = random_states(p->model);
  p->kdl = std::make_unique<KdlPeer>(p->model);
  p->mujoco = std::make_unique<MujocoPeer>(p->model);
  all_peers().push_back(std::move(p));
  return *all_peers().back();
}

void register_all() {
  const std::string src = MBGEN_BENCH_SOURCE_DIR, chains = MBGEN_BENCH_CHAIN_DIR;
  add_model<Generated_leg3>("leg3", "mbgen", peers_for(src + "/models/leg3.yaml"), true);
  add_model<Generated_arm3d>("arm3d", "mbgen", peers_for(src + "/models/arm3d.urdf"), true);
  Peers& chinup = peers_for(src + "/models/chinup14.yaml");
  Generated_chinup14_sym::params = parameters_from_model<mbgen::models::chinup14_sym::Parameters>(chinup.model);
  add_model<Generated_chinup14>("chinup14", "mbgen", chinup, true);
  add_model<Generated_chinup14_sym>("chinup14", "mbgen_sym", chinup, false);
#if MBGEN_BENCH_HAVE_SLEEF
  add_sleef<Generated_chinup14>(chinup, sleef::chinup14_sleef());
#endif
  add_model<Generated_chain2>("chain2", "mbgen", peers_for(chains + "/chain2.urdf"), true);
  add_model<Generated_chain4>("chain4", "mbgen", peers_for(chains + "/chain4.urdf"), true);
  add_model<Generated_chain8>("chain8", "mbgen", peers_for(chains + "/chain8.urdf"), true);
  add_model<Generated_chain16>("chain16", "mbgen", peers_for(chains + "/chain16.urdf"), true);
  add_model<Generated_chain32>("chain32", "mbgen", peers_for(chains + "/chain32.urdf"), true);
  Peers& tree44 = peers_for(src + "/bench/models/tree44.urdf");
  add_model<Generated_tree44>("tree44", "mbgen", tree44, true);
  Peers& humanoid44 = peers_for(src + "/bench/models/humanoid44.urdf");
  add_model<Generated_humanoid44>("humanoid44", "mbgen", humanoid44, true);
#if MBGEN_BENCH_HAVE_SLEEF && MBGEN_BENCH_LARGE_VARIANTS
  add_sleef<Generated_tree44>(tree44, sleef::tree44_sleef());
  add_sleef<Generated_tree44>(tree44, sleef::tree44_avx2());
  add_sleef<Generated_tree44>(tree44, sleef::tree44_tu());
  add_sleef<Generated_humanoid44>(humanoid44, sleef::humanoid44_sleef());
  add_sleef<Generated_humanoid44>(humanoid44, sleef::humanoid44_avx2());
  add_sleef<Generated_humanoid44>(humanoid44, sleef::humanoid44_tu());
#endif
  // the snapped model is another model (its rotations differ by up to 1e-5): cross-checked against
  // peers of the snapped model, timed against those of the file as given (the same work for them)
  add_model<Generated_humanoid44_snap>("humanoid44", "mbgen_snap", peers_for(src + "/bench/models/humanoid44.urdf", 1e-4),
                                       false);
}

bool report_agreement() {
  bool ok = true;
  std::printf("cross-check (max |a - b|_inf / |b|_inf over %zu states, limit %.0e):\n", kStates, kAgreement);
  for (const auto& [key, rel] : agreement()) {
    const bool pass = rel <= kAgreement;
    ok = ok && pass;
    std::printf("  %-48s %.2e%s\n", key.c_str(), rel, pass ? "" : "  FAIL");
  }
  std::printf("numeric RNEA (runtime/mbgen/rnea.hpp): %s\n", MBGEN_BENCH_HAVE_RNEA ? "included" : "pending (absent)");
  std::fflush(stdout);
  return ok;
}

}  // namespace
}  // namespace mbgen::bench

int main(int argc, char** argv) {
  try {
    mbgen::bench::register_all();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "peers_bench: error: %s\n", e.what());
    return 1;
  }
  if (!mbgen::bench::report_agreement()) {
    std::fprintf(stderr, "peers_bench: implementations disagree beyond 1e-9, "
                         "so the ratios would not compare equal work\n");
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
