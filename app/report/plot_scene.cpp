#include "report/plot_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "plots/nice_ticks.h"

namespace cranelab::report {
namespace {
// Fixed margins: room for tick labels of up to 7 characters at 11 units, the title and the
// legend row above the plot, the time axis's labels below it.
constexpr double kLeft = 76, kRight = 20, kTop = 64, kBottom = 48;
constexpr double kLegendSlot = 210;  ///< one legend entry's width
// niceAutoRange may widen the step once the range is snapped; at up to 10 intervals the
// study's ranges keep a step of about a tenth of the data (0.05 m, 20°, 5 s).
constexpr int kMaxValueIntervals = 10, kMaxTimeIntervals = 6;
constexpr Rgb kGrid{224, 224, 224}, kTarget{90, 90, 90};

struct Axes {
  double left, top, right, bottom;
  double t0, t1, y0, y1;
  double x(double t) const { return left + (t - t0) / (t1 - t0) * (right - left); }
  double y(double v) const { return bottom - (v - y0) / (y1 - y0) * (bottom - top); }
};

std::string tickLabel(double v, double step) {
  char text[32];
  const double rounded = std::abs(v) < 0.5 * step * 1e-6 ? 0.0 : v;  // no "-0"
  std::snprintf(text, sizeof text, "%.*f", ui::stepDecimals(step), rounded);
  return text;
}

/// The data's value range, the target included.
ui::NiceRange valueRange(const PlotSpec& spec) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const PlotSeries& s : spec.series)
    for (double v : s.y)
      if (std::isfinite(v)) low = std::min(low, v), high = std::max(high, v);
  if (spec.target) low = std::min(low, *spec.target), high = std::max(high, *spec.target);
  return ui::niceAutoRange(low, high, spec.min_span, kMaxValueIntervals);
}

double endTime(const PlotSpec& spec) {
  double t_end = 0.0;
  for (const PlotSeries& s : spec.series)
    if (!s.t.empty()) t_end = std::max(t_end, s.t.back());
  return t_end > 0.0 ? t_end : 1.0;
}

void addValueAxis(Scene& scene, const Axes& a, const ui::NiceRange& r) {
  const int ticks = static_cast<int>(std::lround((r.high - r.low) / r.step));
  for (int k = 0; k <= ticks; ++k) {
    const double v = r.low + k * r.step, y = a.y(v);
    scene.grid.push_back({"", "", {{a.left, y}, {a.right, y}}, kGrid, 1.0, false});
    scene.texts.push_back({{a.left - 6, y + 4}, tickLabel(v, r.step), SceneText::Anchor::kEnd, 11});
  }
}

void addTimeAxis(Scene& scene, const Axes& a, const std::string& label) {
  const double step = ui::niceStep(a.t1 - a.t0, kMaxTimeIntervals);
  for (double t = a.t0; t <= a.t1 + 1e-9 * step; t += step) {
    const double x = a.x(t);
    scene.grid.push_back({"", "", {{x, a.top}, {x, a.bottom}}, kGrid, 1.0, false});
    scene.texts.push_back({{x, a.bottom + 17}, tickLabel(t, step), SceneText::Anchor::kMiddle, 11});
  }
  scene.texts.push_back(
      {{0.5 * (a.left + a.right), a.bottom + 38}, label, SceneText::Anchor::kMiddle, 12});
}

void addLegendEntry(Scene& scene, int slot, const std::string& text, Rgb colour, bool dashed) {
  const double x = kLeft + slot * kLegendSlot, y = 46;
  scene.lines.push_back({"", "", {{x, y - 4}, {x + 26, y - 4}}, colour, 2.0, dashed});
  scene.texts.push_back({{x + 32, y}, text, SceneText::Anchor::kStart, 12});
}

void addSeries(Scene& scene, const Axes& a, const PlotSeries& s) {
  std::vector<Point> points;
  points.reserve(s.t.size());
  for (std::size_t k = 0; k < s.t.size() && k < s.y.size(); ++k)
    if (std::isfinite(s.y[k])) points.push_back({a.x(s.t[k]), a.y(s.y[k])});
  scene.lines.push_back({s.id, s.title, decimateToColumns(points), s.colour, 1.6, false});
}
}  // namespace

Scene layoutTimePlot(const PlotSpec& spec, double width, double height) {
  Scene scene;
  scene.width = width;
  scene.height = height;
  scene.title = spec.title;
  const ui::NiceRange r = valueRange(spec);
  const Axes a{kLeft, kTop, width - kRight, height - kBottom, 0.0, endTime(spec), r.low, r.high};
  scene.frame_top_left = {a.left, a.top};
  scene.frame_bottom_right = {a.right, a.bottom};
  addValueAxis(scene, a, r);
  addTimeAxis(scene, a, spec.t_label);
  scene.texts.push_back(
      {{18, 0.5 * (a.top + a.bottom)}, spec.y_label, SceneText::Anchor::kMiddle, 12, false, true});
  scene.texts.push_back({{kLeft, 24}, spec.title, SceneText::Anchor::kStart, 14, true});
  int slot = 0;
  if (spec.target) {
    scene.lines.push_back(
        {"", "", {{a.left, a.y(*spec.target)}, {a.right, a.y(*spec.target)}}, kTarget, 1.2, true});
  }
  for (const PlotSeries& s : spec.series) {
    addSeries(scene, a, s);
    addLegendEntry(scene, slot++, s.label, s.colour, false);
  }
  if (spec.target) addLegendEntry(scene, slot, spec.target_label, kTarget, true);
  return scene;
}

std::vector<Point> decimateToColumns(const std::vector<Point>& points) {
  std::vector<Point> out;
  auto push = [&](const Point& p) {
    if (out.empty() || out.back().x != p.x || out.back().y != p.y) out.push_back(p);
  };
  std::size_t k = 0;
  while (k < points.size()) {
    const double column = std::floor(points[k].x);
    std::size_t first = k, low = k, high = k;
    for (; k < points.size() && std::floor(points[k].x) == column; ++k) {
      if (points[k].y < points[low].y) low = k;  // scene y grows downwards: "low" is drawn higher
      if (points[k].y > points[high].y) high = k;
    }
    const std::size_t last = k - 1;
    push(points[first]);
    push(points[std::min(low, high)]);
    push(points[std::max(low, high)]);
    push(points[last]);
  }
  return out;
}

}  // namespace cranelab::report
