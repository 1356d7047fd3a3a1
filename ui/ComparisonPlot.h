#pragma once

#include <string>
#include <vector>

namespace evograsp::ui {

// Plain data for a line chart, so headless callers (evograsp-cli compare) need no Qt types.
struct PlotSeries {
  std::string name;
  std::vector<double> x, y;  // drawn as given, point after point
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  int width = 1000, height = 700;  // pixels
  std::string file;                // the PNG written
};

// Draws each plot with Qt Charts into its PNG, without a display: with no Qt application running
// one is made for the call on the offscreen platform (unless QT_QPA_PLATFORM says otherwise).
// Tries every plot, then throws std::runtime_error naming the files that could not be written.
void writeLinePlots(const std::vector<LinePlot>& plots);

}  // namespace evograsp::ui
