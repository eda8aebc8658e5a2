// A line chart as a standalone SVG file (axes, ticks, one coloured polyline
// per series, a legend): enough to show learning curves without a plotting
// library.
#pragma once
#include <string>
#include <vector>

namespace ninety::rl {

struct Series {
  std::string label;
  std::vector<double> x, y;
};

std::string line_chart_svg(const std::vector<Series>& series, const std::string& title, const std::string& x_label,
                           const std::string& y_label);

}  // namespace ninety::rl
