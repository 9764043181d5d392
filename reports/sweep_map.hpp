// The map of a two-parameter design sweep: one cell (a grid sweep) or one dot (a random sweep) per
// design point, coloured by its verdict, with the exact parameter values on the axes. Written by
// hand as SVG; the values to draw come from the sweep's merged output, nothing is computed here.
#pragma once

#include <string>
#include <vector>

namespace singscope {

struct SweepMapPoint {
  std::string x_text, y_text;  ///< exact values as written in the sweep output
  double x = 0, y = 0;         ///< the same as doubles, for placing the point
  std::string verdict;         ///< generic | non-generic | conditional | undecided | degenerate
};

struct SweepMap {
  std::string title;           ///< e.g. the arm's name
  std::string x_name, y_name;  ///< the two parameters, in the sweep's order
  std::vector<SweepMapPoint> points;
};

/// True when the points are a full product grid: every (x, y) pair of their distinct values once.
bool is_product_grid(const SweepMap& map);

/// The map as a standalone SVG document: for a product grid one cell per point, the distinct
/// values as labels (first parameter across, second up); otherwise a scatter plot on linear axes.
/// A legend counts the points of each verdict. Throws std::invalid_argument for an empty map.
std::string render_sweep_map_svg(const SweepMap& map);

}  // namespace singscope
