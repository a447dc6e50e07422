// The gnuplot scripts of plot.hpp: shaded bands and per-panel y labels (what the
// pelvis-residual figure uses), and the refusals of a spec that cannot be drawn.
#include "cli_runner.hpp"
#include "csv.hpp"
#include "plot.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;

// a two-column CSV to plot
fs::path data(const std::string& name) {
  const fs::path dir = mbgen::test::scratch("plot_" + name);
  mbgen::write_csv(dir / "d.csv", {{"t", std::vector<double>{0.0, 0.5, 1.0}}, {"y", std::vector<double>{1.0, 2.0, 0.5}},
                                   {"z", std::vector<double>{3.0, 1.0, 2.0}}});
  return dir / "d.csv";
}

mbgen::PlotSpec two_panels(const fs::path& csv) {
  mbgen::PlotSpec spec{csv, csv.parent_path() / "p.png", "title", "t (s)", "shared", {}};
  spec.panels = {"first", "second"};
  spec.series = {{"t", "y", "y", "solid", "", 0}, {"t", "z", "z", "dashed", "", 1}};
  return spec;
}

TEST(Plot, BandsAreShadedBehindEveryPanelWithTheirLabels) {
  mbgen::PlotSpec spec = two_panels(data("bands"));
  spec.bands = {{0.25, 0.75, "stance"}};
  const std::string gp = mbgen::gnuplot_script(spec);
  // objects and labels set before the multiplot hold for both panels
  const std::size_t rect = gp.find("set object 1 rect from first 0.25, graph 0 to first 0.75, graph 1 behind");
  ASSERT_NE(rect, std::string::npos) << gp;
  EXPECT_LT(rect, gp.find("set multiplot"));
  EXPECT_NE(gp.find("'stance' at first 0.5, graph 0.96"), std::string::npos) << gp;
  spec.bands = {{0.75, 0.25, "backwards"}};
  EXPECT_THROW(mbgen::gnuplot_script(spec), std::invalid_argument);
}

TEST(Plot, PanelYLabelsReplaceTheSharedOne) {
  mbgen::PlotSpec spec = two_panels(data("ylabels"));
  EXPECT_EQ(mbgen::gnuplot_script(spec).find("set ylabel 'force (N)'"), std::string::npos);
  spec.panel_y_labels = {"force (N)", "moment (N m)"};
  const std::string gp = mbgen::gnuplot_script(spec);
  const std::size_t force = gp.find("set ylabel 'force (N)'"), moment = gp.find("set ylabel 'moment (N m)'");
  ASSERT_NE(force, std::string::npos) << gp;
  ASSERT_NE(moment, std::string::npos) << gp;
  EXPECT_LT(force, moment);
  EXPECT_EQ(gp.find("set ylabel 'shared'"), std::string::npos) << gp;
  spec.panel_y_labels = {"only one"};
  EXPECT_THROW(mbgen::gnuplot_script(spec), std::invalid_argument);
}

}  // namespace
