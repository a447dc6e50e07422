// A tiny gnuplot driver: line charts of CSV columns, rendered to PNG.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mbgen {

/// \brief One line of a chart: y column against x column of the CSV, with a legend title.
struct PlotSeries {
  std::string x_column;
  std::string y_column;
  std::string title;
  std::string dash = "solid";  ///< "solid", "dashed", "dotted" or "dashdot"
  std::string colour{};        ///< "#rrggbb"; empty: the k-th colour of a palette that reads on white
  int panel = 0;               ///< index into PlotSpec::panels (0 when there is one panel)
};

/// \brief A band of x values shaded behind every panel (e.g. a stance phase), with a label at its top.
struct PlotBand {
  double from = 0.0;
  double to = 0.0;
  std::string label{};
};

/// \brief A chart: where the data is, where the picture goes, and what it shows.
struct PlotSpec {
  std::filesystem::path csv;  ///< a CSV with a header naming the columns
  std::filesystem::path png;  ///< the picture; the gnuplot script goes beside it as .gp
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
  std::string note{};               ///< a caption under the chart (may hold '\n'); empty: none
  std::vector<std::string> panels{};  ///< titles of stacked panels sharing the x axis; empty: one panel
  bool log_y = false;                 ///< a logarithmic y axis
  std::vector<std::string> panel_y_labels{};  ///< one y label per panel; empty: y_label on every panel
  std::vector<PlotBand> bands{};      ///< shaded x ranges, light grey, behind the lines
};

enum class PlotOutcome { kWritten, kSkippedNoGnuplot };

/// \brief The gnuplot script that draws `spec` (pngcairo terminal). The CSV and
/// the PNG are named relative to the script's folder, and the script starts with
/// gnuplot_chdir_to_script(), so `gnuplot DIR/x.gp` works from any folder.
/// Strings are emitted single-quoted, where gnuplot does no substitution.
/// \throw DataError if the CSV cannot be read or lacks a column;
///        std::invalid_argument if a string holds a control character.
std::string gnuplot_script(const PlotSpec& spec);

/// \brief Write `spec.png` with gnuplot, and the script beside it (`.gp`).
///
/// gnuplot is started with posix_spawnp and the script file as its only argument:
/// no shell is involved. If gnuplot is not on PATH, one line goes to stderr
/// ("gnuplot not found: PNG skipped, CSV written") and the call returns normally.
/// \return whether the PNG was written.
/// \throw std::runtime_error if gnuplot runs but fails.
PlotOutcome plot_png(const PlotSpec& spec);

/// \brief Run gnuplot on a script that writes `png` (same rules as plot_png:
/// no shell, a missing gnuplot is one line on stderr; `png` is removed if
/// gnuplot fails). For charts that are not line plots of CSV columns.
PlotOutcome run_gnuplot(const std::filesystem::path& script, const std::filesystem::path& png);

/// \brief The opening lines of every script mbgen writes: a comment saying how
/// to run it, and a `cd` into the script's own folder, taken from ARG0 (the
/// script's path as gnuplot was given it), so that file names in the script are
/// relative to that folder whatever the working directory.
std::string gnuplot_chdir_to_script();

/// \brief `s` single-quoted for a gnuplot script (no substitution inside).
/// \throw std::invalid_argument if `s` holds a control character.
std::string gnuplot_quote(const std::string& s);

}  // namespace mbgen
