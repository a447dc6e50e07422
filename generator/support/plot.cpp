#include "plot.hpp"

#include "atomic_file.hpp"
#include "csv.hpp"

#include <fmt/format.h>

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>

extern char** environ;

namespace mbgen {
namespace {

// a gnuplot single-quoted string: no backquote or escape processing; '' is a quote.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      throw std::invalid_argument(fmt::format("plot: control character in string '{}'", s));
    }
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

}  // namespace

std::string gnuplot_script(const PlotSpec& spec) {
  if (spec.series.empty()) throw std::invalid_argument("plot: no series");
  const CsvTable table = CsvTable::read(spec.csv);
  const auto& header = table.header();
  // gnuplot columns are 1-based positions in the header
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      throw DataError(fmt::format("{}:1: no column '{}' to plot", spec.csv.string(), name));
    }
    return static_cast<long>(it - header.begin()) + 1;
  };
  const std::string csv = std::filesystem::absolute(spec.csv).string();
  std::string gp;
  gp += "# written by mbgen; run with: gnuplot <this file>\n";
  gp += "set terminal pngcairo size 900,560 enhanced font 'sans,11'\n";
  gp += "set output " + quoted(std::filesystem::absolute(spec.png).string()) + "\n";
  gp += "set datafile separator comma\n";
  gp += "set title " + quoted(spec.title) + " noenhanced\n";
  gp += "set xlabel " + quoted(spec.x_label) + " noenhanced\n";
  gp += "set ylabel " + quoted(spec.y_label) + " noenhanced\n";
  gp += "set grid\nset key outside right top\n";
  gp += "plot \\\n";
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const PlotSeries& s = spec.series[k];
    if (s.dash != "solid" && s.dash != "dashed") throw std::invalid_argument("plot: dash is solid or dashed");
    gp += fmt::format("  {} skip 1 using {}:{} with lines lw 2 dt {} lc {} title {} noenhanced{}\n",
                      quoted(csv), column(s.x_column), column(s.y_column), s.dash == "solid" ? 1 : 2,
                      k + 1, quoted(s.title), k + 1 < spec.series.size() ? ", \\" : "");
  }
  return gp;
}

PlotOutcome plot_png(const PlotSpec& spec) {
  std::filesystem::path script = spec.png;
  script.replace_extension(".gp");
  write_file_atomic(script, gnuplot_script(spec));
  return run_gnuplot(script, spec.png);
}

std::string gnuplot_quote(const std::string& s) { return quoted(s); }

PlotOutcome run_gnuplot(const std::filesystem::path& script, const std::filesystem::path& png) {
  // no shell: argv is {"gnuplot", script}
  std::string program = "gnuplot";
  std::string script_arg = script.string();
  char* argv[] = {program.data(), script_arg.data(), nullptr};
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv, environ);
  if (rc == ENOENT) {
    std::cerr << "gnuplot not found: PNG skipped, CSV written\n";
    return PlotOutcome::kSkippedNoGnuplot;
  }
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start gnuplot: {}", std::strerror(rc)));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(fmt::format("waitpid(gnuplot): {}", std::strerror(errno)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ignored;
    std::filesystem::remove(png, ignored);
    throw std::runtime_error(fmt::format("gnuplot failed on {}", script.string()));
  }
  return PlotOutcome::kWritten;
}

}  // namespace mbgen
