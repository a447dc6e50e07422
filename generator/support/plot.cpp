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
#include <iterator>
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

std::string gnuplot_chdir_to_script() {
  return "# written by mbgen; run with: gnuplot <this file>, from any folder: the file names below are\n"
         "# relative to this file's folder, which the next lines make the working directory (from ARG0)\n"
         "mbgen_dir = ''\n"
         "mbgen_rest = exists('ARG0') ? ARG0 : ''\n"
         "while (strstrt(mbgen_rest, '/') > 0) { mbgen_dir = mbgen_dir.mbgen_rest[1:strstrt(mbgen_rest, '/')]; "
         "mbgen_rest = mbgen_rest[strstrt(mbgen_rest, '/') + 1:] }\n"
         "if (strlen(mbgen_dir) > 0) { cd mbgen_dir }\n";
}

namespace {

// `target` as the script in `script_dir` names it: relative when possible
std::string relative_to(const std::filesystem::path& target, const std::filesystem::path& script_dir) {
  const std::filesystem::path t = std::filesystem::absolute(target).lexically_normal();
  const std::filesystem::path rel = t.lexically_relative(std::filesystem::absolute(script_dir).lexically_normal());
  return rel.empty() ? t.string() : rel.string();
}

int dash_type(const std::string& dash) {
  if (dash == "solid") return 1;
  if (dash == "dashed") return 2;
  if (dash == "dotted") return 3;
  if (dash == "dashdot") return 4;
  throw std::invalid_argument("plot: dash is solid, dashed, dotted or dashdot");
}

// dark enough to read on white, told apart by hue
const char* const kPalette[] = {"#1f4e9e", "#c0392b", "#1e8449", "#7d3c98", "#d35400",
                                "#000000", "#8c564b", "#138d90", "#b7950b"};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t from = 0;
  while (from <= text.size() && !text.empty()) {
    const std::size_t nl = text.find('\n', from);
    lines.push_back(text.substr(from, nl == std::string::npos ? std::string::npos : nl - from));
    if (nl == std::string::npos) break;
    from = nl + 1;
  }
  return lines;
}

}  // namespace

std::string gnuplot_script(const PlotSpec& spec) {
  if (spec.series.empty()) throw std::invalid_argument("plot: no series");
  const std::size_t panels = std::max<std::size_t>(1, spec.panels.size());
  std::vector<int> per_panel(panels, 0);
  for (const PlotSeries& s : spec.series) {
    if (s.panel < 0 || static_cast<std::size_t>(s.panel) >= panels) throw std::invalid_argument("plot: series panel out of range");
    ++per_panel[static_cast<std::size_t>(s.panel)];
  }
  if (std::find(per_panel.begin(), per_panel.end(), 0) != per_panel.end()) throw std::invalid_argument("plot: a panel has no series");
  if (!spec.panel_y_labels.empty() && spec.panel_y_labels.size() != panels) {
    throw std::invalid_argument("plot: one y label per panel");
  }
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
  const std::filesystem::path dir = std::filesystem::absolute(spec.png).parent_path();
  const std::string csv = quoted(relative_to(spec.csv, dir));
  const std::vector<std::string> note = lines_of(spec.note);

  // layout in pixels: title, panels (each with its own title), x label, note
  constexpr int kWidth = 1200, kPanel = 400, kPanelGap = 75, kBottom = 60, kNoteLine = 20;
  const int title_px = spec.panels.empty() ? 50 : 75;  // room for the panel's own title under the chart's
  const int note_px = note.empty() ? 0 : 10 + kNoteLine * static_cast<int>(note.size());
  const int height = title_px + static_cast<int>(panels) * kPanel + static_cast<int>(panels - 1) * kPanelGap + kBottom + note_px;
  const auto screen_y = [&](int px_from_top) { return 1.0 - static_cast<double>(px_from_top) / height; };

  std::string gp = gnuplot_chdir_to_script();
  gp += fmt::format("set terminal pngcairo size {},{} enhanced font 'sans,11'\n", kWidth, height);
  gp += "set output " + quoted(spec.png.filename().string()) + "\n";
  gp += "set datafile separator comma\n";
  gp += "set grid\nset key outside right top\n";
  if (spec.log_y) gp += "set logscale y\n";
  gp += "set lmargin at screen 0.09\nset rmargin at screen 0.76\n";
  // shaded bands, behind the grid and lines of every panel, with their labels at the top
  for (std::size_t b = 0; b < spec.bands.size(); ++b) {
    const PlotBand& band = spec.bands[b];
    if (!(band.from < band.to)) throw std::invalid_argument("plot: a band needs from < to");
    gp += fmt::format("set object {} rect from first {:#}, graph 0 to first {:#}, graph 1 behind fc rgb '#e6e6e6' "
                      "fs solid noborder\n", b + 1, band.from, band.to);
    if (!band.label.empty()) {
      gp += fmt::format("set label {} {} at first {:#}, graph 0.96 center front noenhanced\n", 1000 + b,
                        quoted(band.label), 0.5 * (band.from + band.to));
    }
  }
  // which CSV column each line draws
  for (const PlotSeries& s : spec.series) {
    gp += fmt::format("# {}: {} against {}\n", s.title, s.y_column, s.x_column);
  }
  gp += "set multiplot title " + quoted(spec.title) + " noenhanced\n";
  for (std::size_t p = 0; p < panels; ++p) {
    const int top = title_px + static_cast<int>(p) * (kPanel + kPanelGap);
    gp += fmt::format("set tmargin at screen {:.4f}\nset bmargin at screen {:.4f}\n", screen_y(top),
                      screen_y(top + kPanel));
    gp += "set title " + quoted(spec.panels.empty() ? std::string() : spec.panels[p]) + " noenhanced\n";
    gp += "set xlabel " + quoted(p + 1 == panels ? spec.x_label : std::string()) + " noenhanced\n";
    gp += "set ylabel " + quoted(spec.panel_y_labels.empty() ? spec.y_label : spec.panel_y_labels[p]) + " noenhanced\n";
    if (p + 1 == panels) {
      // the note under the last panel's x label, one label per line
      for (std::size_t k = 0; k < note.size(); ++k) {
        gp += fmt::format("set label {} {} at screen 0.02, screen {:.4f} left noenhanced\n", k + 1, quoted(note[k]),
                          screen_y(height - note_px + 5 + kNoteLine * static_cast<int>(k) + kNoteLine / 2));
      }
    }
    gp += "plot \\\n";
    std::vector<std::size_t> in_panel;
    for (std::size_t k = 0; k < spec.series.size(); ++k)
      if (static_cast<std::size_t>(spec.series[k].panel) == p) in_panel.push_back(k);
    for (std::size_t i = 0; i < in_panel.size(); ++i) {
      const std::size_t k = in_panel[i];
      const PlotSeries& s = spec.series[k];
      const std::string colour = s.colour.empty() ? kPalette[k % std::size(kPalette)] : s.colour;
      gp += fmt::format("  {} skip 1 using {}:{} with lines lw 2 dt {} lc rgb {} title {} noenhanced{}\n", csv,
                        column(s.x_column), column(s.y_column), dash_type(s.dash), quoted(colour), quoted(s.title),
                        i + 1 < in_panel.size() ? ", \\" : "");
    }
  }
  gp += "unset multiplot\n";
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
