#pragma once
// A time plot laid out once, drawn twice: the report's figures are a Scene (text, lines and
// polylines in scene units, top-left origin) that svg_writer.h writes as SVG and
// scene_painter.h paints into a QImage for the PNG, so both files show the same figure.
// Qt-free: the layout needs no font metrics (fixed margins, anchored text).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cranelab::report {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

/// One curve of a plot: samples (t ascending) of one run.
struct PlotSeries {
  std::string id;     ///< unique in a document, e.g. "x-eps2-coulomb-ismc"
  std::string label;  ///< the legend's text, e.g. "ISMC"
  std::string title;  ///< what it is, e.g. "ISMC, ε = 2, coulomb (eq. 1): x (m)"
  Rgb colour;
  std::vector<double> t, y;
};

struct PlotSpec {
  std::string title;    ///< above the plot
  std::string y_label;  ///< e.g. "x (m)"
  std::string t_label = "t (s)";
  std::vector<PlotSeries> series;
  std::optional<double> target;  ///< a dashed horizontal line
  std::string target_label;      ///< its legend text, e.g. "target 0.3 m"
  double min_span = 1.0;         ///< the y range's least height (a flat signal is not a sliver)
};

struct Point {
  double x = 0, y = 0;
};

struct SceneText {
  enum class Anchor { kStart, kMiddle, kEnd };
  Point at;  ///< the baseline's anchor point
  std::string text;
  Anchor anchor = Anchor::kStart;
  double size = 12;  ///< font size, scene units (pixels of the 1x PNG)
  bool bold = false;
  bool vertical = false;  ///< rotated 90 deg anticlockwise about `at`
};

struct SceneLine {
  std::string id, title;  ///< a series' name (empty for axes and grid)
  std::vector<Point> points;
  Rgb colour;
  double width = 1.0;
  bool dashed = false;
};

/// Drawn in this order: background, grid, frame, lines (target, series, legend), texts.
struct Scene {
  double width = 0, height = 0;
  std::string title;    ///< the document's title
  Rgb ink{40, 40, 40};  ///< the frame's and the texts' colour
  std::vector<SceneLine> grid;
  Point frame_top_left, frame_bottom_right;
  std::vector<SceneLine> lines;
  std::vector<SceneText> texts;
};

/// The figure's scene, `width` x `height` scene units.
Scene layoutTimePlot(const PlotSpec& spec, double width = 800, double height = 420);

/// The polyline that draws `points` (scene units, x ascending) as the dense line would at one
/// pixel per scene unit: per pixel column its first, lowest, highest and last point, in
/// order, repeats dropped. Every swing and spike survives, and a 30 000-sample run needs a
/// few thousand points.
std::vector<Point> decimateToColumns(const std::vector<Point>& points);

}  // namespace cranelab::report
