// Derivation time and size of Kane's method against the Newton-Euler/CRBA
// route on 14-dof models (chin-up size): wall time of the derivation, number
// of temporaries, expression nodes over all temporaries, and the operation
// count the emitter prints after its second CSE pass.
//   derivation_bench [repetitions]
#include "emit_cpp.hpp"
#include "kane.hpp"
#include "newton_euler.hpp"
#include "program.hpp"
#include "sym_model.hpp"
#include "test_models.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace {

using GiNaC::ex;

/// A planar chain of `n` revolute joints about z with a branch of `branch`
/// links hanging from body 3 (the chin-up model's shape: trunk, arms, legs).
mbgen::Model planar_branched_chain(int n, int branch) {
  mbgen::Model m;
  m.name = "planar";
  m.bodies.push_back({"root", 0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero(), -1});
  for (int k = 0; k < n; ++k) {
    const int parent = k == n - branch ? 3 : static_cast<int>(m.bodies.size()) - 1;
    const double l = 0.3 + 0.02 * k, mass = 1.0 + 0.1 * k;
    mbgen::Body b;
    b.name = "b" + std::to_string(k + 1);
    b.mass = mass;
    b.com = Eigen::Vector3d(l / 2, 0, 0);
    b.inertia = Eigen::Vector3d(0.01, mass * l * l / 12, mass * l * l / 12).asDiagonal();
    b.parent_joint = k;
    mbgen::Joint j;
    j.name = "j" + std::to_string(k);
    j.type = mbgen::JointType::kRevolute;
    j.parent = parent;
    j.child = k + 1;
    j.origin_xyz = parent == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.3 + 0.02 * (parent - 1), 0, 0);
    j.coordinate = k;
    m.coordinates.push_back(k);
    m.bodies.push_back(b);
    m.joints.push_back(j);
  }
  m.gravity = Eigen::Vector3d(0, -9.81, 0);
  return m;
}

long node_count(const mbgen::Program& program) {
  long nodes = 0;
  for (const mbgen::Program::Temp& t : program.temps())
    for (auto it = t.definition.preorder_begin(); it != t.definition.preorder_end(); ++it) ++nodes;
  return nodes;
}

std::vector<mbgen::Output> outputs(const std::string& name, const std::vector<ex>& values) {
  std::vector<mbgen::Output> out;
  for (std::size_t i = 0; i < values.size(); ++i) out.push_back({fmt::format("{}[{}]", name, i), values[i]});
  return out;
}

void append(std::vector<mbgen::Output>& to, const std::vector<mbgen::Output>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

struct Row {
  double best_ms = 1e300;
  std::size_t temps = 0;
  long nodes = 0;
  long ops = 0;
};

/// Best time over `reps` derivations into a fresh program; sizes from the last.
Row measure(const mbgen::Model& model, mbgen::ParamMode mode, int reps,
            const std::function<std::vector<mbgen::Output>(const mbgen::SymModel&, mbgen::Program&)>& derive) {
  Row row;
  const mbgen::SymModel sm(model, mode);
  for (int r = 0; r < reps; ++r) {
    mbgen::Program program;
    const auto start = std::chrono::steady_clock::now();
    const std::vector<mbgen::Output> out = derive(sm, program);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    row.best_ms = std::min(row.best_ms, ms);
    if (r + 1 == reps) {
      row.temps = program.temps().size();
      row.nodes = node_count(program);
      row.ops = mbgen::emit_body(program, out).ops.total();
    }
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  if (argc > 2 || (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h"))) {
    fmt::print("usage: derivation_bench [REPETITIONS]  (default 5, 1 to 1000)\n");
    return argc > 2 ? 2 : 0;
  }
  if (argc == 2) {
    char* end = nullptr;
    const long r = std::strtol(argv[1], &end, 10);
    if (*argv[1] == '\0' || *end != '\0' || r < 1 || r > 1000) {
      fmt::print(stderr, "derivation_bench: '{}': expected a number of repetitions, 1 to 1000\n", argv[1]);
      return 2;
    }
    reps = static_cast<int>(r);
  }
  const auto kane = [](const mbgen::SymModel& sm, mbgen::Program& program) {
    const mbgen::Kane k = mbgen::derive_kane(sm, program);
    std::vector<mbgen::Output> out = outputs("a", k.a);
    append(out, outputs("b", k.b));
    append(out, outputs("c", k.c));
    append(out, outputs("f", k.f));
    return out;
  };
  // the same three quantities as NE gives them: a, (b + c) qd, f
  const auto kane_mvg = [](const mbgen::SymModel& sm, mbgen::Program& program) {
    const mbgen::Kane k = mbgen::derive_kane(sm, program);
    const auto n = static_cast<std::size_t>(k.n);
    std::vector<ex> bias(n, ex(0));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) bias[i] += (k.b[i * n + j] + k.c[i * n + j]) * sm.qd[j];
    std::vector<mbgen::Output> out = outputs("M", k.a);
    append(out, outputs("V", bias));
    append(out, outputs("G", k.f));
    return out;
  };
  const auto ne = [](const mbgen::SymModel& sm, mbgen::Program& program) {
    const std::vector<mbgen::JointFrame> frames = mbgen::joint_frames(sm, program);
    std::vector<mbgen::Output> out = outputs("M", mbgen::composite_rigid_body(sm, frames, program));
    append(out, outputs("V", mbgen::newton_euler(sm, frames, program, true, false, false)));
    append(out, outputs("G", mbgen::newton_euler(sm, frames, program, false, false, true)));
    return out;
  };
  const std::vector<std::pair<std::string, mbgen::Model>> models = {
      {"planar chain + branch, 14 dof", planar_branched_chain(14, 4)},
      {"random 3D tree 14 dof (seed 7)", mbgen::test::random_tree(7, 14, 0.4)},
      {"random 3D chain 14 dof (seed 8)", mbgen::test::random_tree(8, 14, 0.0)},
  };
  fmt::print("{:<34} {:<9} {:<20} {:>8} {:>6} {:>7} {:>6}\n", "model", "params", "derivation", "best ms", "temps",
             "nodes", "ops");
  for (const auto& [name, model] : models) {
    for (const mbgen::ParamMode mode : {mbgen::ParamMode::kNumeric, mbgen::ParamMode::kSymbolic}) {
      const std::pair<const char*, Row> rows[] = {{"Kane a, b, c, f", measure(model, mode, reps, kane)},
                                                  {"Kane a, (b+c)qd, f", measure(model, mode, reps, kane_mvg)},
                                                  {"NE/CRBA M, V, G", measure(model, mode, reps, ne)}};
      for (const auto& [what, row] : rows)
        fmt::print("{:<34} {:<9} {:<20} {:>8.1f} {:>6} {:>7} {:>6}\n", name,
                   mode == mbgen::ParamMode::kNumeric ? "numeric" : "symbolic", what, row.best_ms, row.temps,
                   row.nodes, row.ops);
    }
  }
  return 0;
}
