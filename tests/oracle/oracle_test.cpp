// Generated headers of random URDF trees against MuJoCo (the shared
// urdf-oracle) at the states random-urdf.py wrote: M, V, G and tau to 1e-9
// relative (one 40-dof tree with every function as loops over the tree); and
// the reduced systems of mimic-joint models against MuJoCo's full model (its
// URDF import ignores <mimic>) projected with the mimic Jacobian A, q_full =
// A q + b: A^T M A, A^T V, A^T G, A^T tau at states this test writes. The
// models and headers are produced at build time (CMakeLists).
#include "tolerances.hpp"

#include "oracle_headers.inc"  // the generated headers of the random models

#include <nlohmann/json.hpp>

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct OracleState {
  Eigen::VectorXd q, qd, qdd, v, g, tau;
  Eigen::MatrixXd m;
};

// Runs the oracle on URDF and STATES (n coordinates); one JSON line per state.
std::vector<OracleState> run_oracle(const std::string& urdf, const std::string& states_file, int n) {
  const std::string cmd = std::string("'") + MBGEN_ORACLE_EXE + "' '" + urdf + "' '" + states_file + "' 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot run " + cmd);
  std::string output;
  char buffer[4096];
  while (const std::size_t got = fread(buffer, 1, sizeof buffer, pipe.get())) output.append(buffer, got);

  std::ifstream states(states_file);
  std::istringstream lines(output);
  std::vector<OracleState> result;
  for (std::string line, state; std::getline(lines, line);) {
    do std::getline(states, state);
    while (states && (state.empty() || state[0] == '#'));
    std::istringstream values(state);
    OracleState s;
    for (Eigen::VectorXd* v : {&s.q, &s.qd, &s.qdd}) {
      v->resize(n);
      for (int i = 0; i < n; ++i) values >> (*v)[i];
    }
    const nlohmann::json j = nlohmann::json::parse(line);
    s.m.resize(n, n);
    s.v.resize(n);
    s.g.resize(n);
    s.tau.resize(n);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < n; ++k) s.m(i, k) = j["M"][static_cast<std::size_t>(i)][static_cast<std::size_t>(k)].get<double>();
      s.v[i] = j["V"][static_cast<std::size_t>(i)].get<double>();
      s.g[i] = j["G"][static_cast<std::size_t>(i)].get<double>();
      s.tau[i] = j["tau"][static_cast<std::size_t>(i)].get<double>();
    }
    result.push_back(s);
  }
  return result;
}

/// max |a - b| / (1 + |b|) over the entries
double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return ((a - b).array().abs() / (1.0 + b.array().abs())).maxCoeff();
}

#define MBGEN_ORACLE_CASE(id, stem)                                                             \
  TEST(Oracle, id) {                                                                            \
    namespace m = mbgen::models::id;                                                            \
    const std::vector<OracleState> states = run_oracle(stem ".urdf", stem ".states.txt", m::kDof); \
    ASSERT_EQ(states.size(), 20u) << "the oracle did not answer for every state";               \
    for (const OracleState& s : states) {                                                       \
      const Eigen::Matrix<double, m::kDof, 1> q = s.q, qd = s.qd, qdd = s.qdd;                   \
      EXPECT_LT(relative(m::mass_matrix(q), s.m), ::mbgen::tol::kOracle) << "M";                 \
      EXPECT_LT(relative(m::coriolis(q, qd), s.v), ::mbgen::tol::kOracle) << "V";                \
      EXPECT_LT(relative(m::gravity(q), s.g), ::mbgen::tol::kOracle) << "G";                     \
      EXPECT_LT(relative(m::inverse_dynamics(q, qd, qdd), s.tau), ::mbgen::tol::kOracle) << "tau"; \
    }                                                                                           \
  }

// The movable joints of a URDF in document order (the oracle's coordinate order): the
// name of every <joint> whose type is not fixed
std::vector<std::string> movable_joints(const std::string& urdf) {
  std::ifstream in(urdf);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::regex joint(R"re(<joint\s+name="([^"]+)"\s+type="([a-z]+)")re");
  std::vector<std::string> names;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), joint); it != std::sregex_iterator(); ++it)
    if ((*it)[2] != "fixed") names.push_back((*it)[1]);
  return names;
}

// q_full = A q + b from the header's kJointNames and kMimics
template <class Info>
void mimic_map(const std::vector<std::string>& full, Eigen::MatrixXd& a, Eigen::VectorXd& b) {
  const int n = static_cast<int>(Info::joint_names().size());
  a = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(full.size()), n);
  b = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(full.size()));
  for (std::size_t r = 0; r < full.size(); ++r) {
    bool found = false;
    for (int k = 0; k < n && !found; ++k)
      if (full[r] == Info::joint_names()[static_cast<std::size_t>(k)]) a(static_cast<Eigen::Index>(r), k) = 1.0, found = true;
    for (const auto& mimic : Info::mimics())
      if (!found && full[r] == mimic.name) {
        a(static_cast<Eigen::Index>(r), mimic.coordinate) = mimic.multiplier;
        b[static_cast<Eigen::Index>(r)] = mimic.offset;
        found = true;
      }
    EXPECT_TRUE(found) << full[r] << " is neither a coordinate nor a mimic joint of the header";
  }
}

#define MBGEN_ORACLE_MIMIC_CASE(id, urdf)                                                           \
  TEST(OracleMimic, id) {                                                                          \
    namespace m = mbgen::models::id;                                                               \
    struct Info {                                                                                  \
      static const auto& joint_names() { return m::kJointNames; }                                  \
      static const auto& mimics() { return m::kMimics; }                                           \
    };                                                                                             \
    const std::vector<std::string> full = movable_joints(urdf);                                    \
    ASSERT_EQ(full.size(), static_cast<std::size_t>(m::kDof + m::kMimicCount));                    \
    Eigen::MatrixXd a;                                                                             \
    Eigen::VectorXd b;                                                                             \
    mimic_map<Info>(full, a, b);                                                                   \
    std::mt19937 rng(29);                                                                          \
    std::uniform_real_distribution<double> u(-1.0, 1.0);                                           \
    std::vector<Eigen::Matrix<double, m::kDof, 1>> q(20), qd(20), qdd(20);                         \
    const std::string states_file = (std::filesystem::temp_directory_path() /                      \
                                     ("mbgen_oracle_" #id "_" + std::to_string(::getpid()) + ".txt")).string(); \
    {                                                                                              \
      std::ofstream out(states_file);                                                              \
      out.precision(17);                                                                           \
      for (std::size_t s = 0; s < q.size(); ++s) {                                                 \
        for (int i = 0; i < m::kDof; ++i) q[s][i] = u(rng), qd[s][i] = 2.0 * u(rng), qdd[s][i] = 4.0 * u(rng); \
        const Eigen::VectorXd x = a * q[s] + b, v = a * qd[s], w = a * qdd[s];                      \
        for (const Eigen::VectorXd* part : {&x, &v, &w})                                           \
          for (Eigen::Index i = 0; i < part->size(); ++i) out << (*part)[i] << ' ';                \
        out << '\n';                                                                               \
      }                                                                                            \
    }                                                                                              \
    const std::vector<OracleState> states = run_oracle(urdf, states_file, static_cast<int>(full.size())); \
    std::filesystem::remove(states_file);                                                          \
    ASSERT_EQ(states.size(), q.size()) << "the oracle did not answer for every state";             \
    for (std::size_t s = 0; s < q.size(); ++s) {                                                   \
      const OracleState& o = states[s];                                                            \
      EXPECT_LT(relative(m::mass_matrix(q[s]), a.transpose() * o.m * a), ::mbgen::tol::kOracle) << "M"; \
      EXPECT_LT(relative(m::coriolis(q[s], qd[s]), a.transpose() * o.v), ::mbgen::tol::kOracle) << "V"; \
      EXPECT_LT(relative(m::gravity(q[s]), a.transpose() * o.g), ::mbgen::tol::kOracle) << "G";    \
      EXPECT_LT(relative(m::inverse_dynamics(q[s], qd[s], qdd[s]), a.transpose() * o.tau), ::mbgen::tol::kOracle) \
          << "tau";                                                                                \
    }                                                                                              \
  }

#include "oracle_cases.inc"

}  // namespace
