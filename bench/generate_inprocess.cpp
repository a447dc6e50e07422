// In-process timing of `mbgen generate`'s work for the planar chains of the
// SymPy comparison: load the URDF, derive, CSE and emit every header in memory
// (no process start, no shared-library loading, no file writes). SymPy's side
// (bench/sympy_kane.py) is timed the same way, inside its process after the
// imports, so the two columns compare equal overheads.
//   generate_inprocess URDF [REPS] [--eom]
// With --eom only the equations of motion SymPy's KanesMethod forms (M and the
// bias V + G, i.e. minus the forcing) are derived and emitted as C++ (one body),
// instead of every header.
// prints one JSON object: {"model": STEM, "dof": n, "bytes": emitted, "seconds": [wall...],
// "cpu_seconds": [process CPU time...]}
// (STEM is the file stem, which the chains' names keep JSON-safe)
#include "emit_cpp.hpp"
#include "generate.hpp"
#include "model_io.hpp"
#include "newton_euler.hpp"
#include "program.hpp"
#include "sym_model.hpp"
#include "templates.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

namespace {

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string json_list(const std::vector<double>& v) {
  std::string s;
  for (const double x : v) s += fmt::format("{}{:.6f}", s.empty() ? "" : ", ", x);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const bool eom = argc == 4 && std::string(argv[3]) == "--eom";
  const bool help = argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h");
  if (help || argc < 2 || argc > 4 || (argc == 4 && !eom)) {
    std::fprintf(help ? stdout : stderr, "usage: generate_inprocess URDF [REPS] [--eom]\n");
    return help ? 0 : 2;
  }
  try {
    const std::filesystem::path path(argv[1]);
    int reps = 5;
    if (argc >= 3) {
      char* end = nullptr;
      const long r = std::strtol(argv[2], &end, 10);
      if (*argv[2] == '\0' || *end != '\0' || r < 1 || r > 1000)
        throw std::invalid_argument(fmt::format("REPS '{}': expected a number, 1 to 1000", argv[2]));
      reps = static_cast<int>(r);
    }
    std::vector<double> seconds, cpu_seconds;
    int dof = 0;
    std::size_t bytes = 0;
    for (int r = 0; r < reps; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const double cpu_start = process_cpu_seconds();
      const mbgen::Model model = mbgen::load_model(path.string());
      bytes = 0;
      if (eom) {
        const mbgen::SymModel sm(model, mbgen::ParamMode::kNumeric);
        mbgen::Program program;
        const mbgen::Dynamics d = mbgen::derive_dynamics(sm, program);
        std::vector<mbgen::Output> outputs;
        for (std::size_t i = 0; i < d.mass_matrix.size(); ++i)
          outputs.push_back({fmt::format("M[{}]", i), d.mass_matrix[i]});
        for (std::size_t i = 0; i < d.bias.size(); ++i) outputs.push_back({fmt::format("h[{}]", i), d.bias[i]});
        bytes = mbgen::emit_body(program, outputs).code.size();
      } else {
        mbgen::GenerateOptions g;
        g.name = path.stem().string();
        g.template_dir = mbgen::default_template_dir();
        g.model_file_name = path.filename().string();
        g.model_text = mbgen::read_text_file(path);
        g.option_summary = "default subject, params numeric";
        for (const mbgen::GeneratedFile& f : mbgen::generate_headers(model, g)) bytes += f.content.size();
      }
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      cpu_seconds.push_back(process_cpu_seconds() - cpu_start);
      dof = static_cast<int>(model.coordinates.size());
    }
    fmt::print("{{\"model\": \"{}\", \"dof\": {}, \"bytes\": {}, \"seconds\": [{}], \"cpu_seconds\": [{}]}}\n",
               path.stem().string(), dof, bytes, json_list(seconds), json_list(cpu_seconds));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "generate_inprocess: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
