#include "plots/pixel_simplifier.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace cranelab::ui {
namespace {

struct PixelPoint {
  double x, y;
};

/// Squared distance in pixels from p to the segment a-b.
double squaredDistanceToSegment(PixelPoint p, PixelPoint a, PixelPoint b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  double u = length2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  const double ex = a.x + u * dx - p.x, ey = a.y + u * dy - p.y;
  return ex * ex + ey * ey;
}

/// Ramer-Douglas-Peucker on one piece (no gap markers).
QVector<QPointF> simplifyRun(const QVector<QPointF>& points, PixelScale scale,
                             double tolerance_px) {
  const int n = static_cast<int>(points.size());
  if (n <= 2 || !(tolerance_px > 0.0)) return points;
  std::vector<PixelPoint> px(n);
  for (int i = 0; i < n; ++i)
    px[i] = {points[i].x() * scale.px_per_x, points[i].y() * scale.px_per_y};
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  // An explicit stack of [first, last] spans instead of recursion: a noisy signal would
  // otherwise recurse once per kept point.
  std::vector<std::pair<int, int>> spans{{0, n - 1}};
  const double tolerance2 = tolerance_px * tolerance_px;
  while (!spans.empty()) {
    const auto [first, last] = spans.back();
    spans.pop_back();
    double worst = -1.0;
    int worst_i = -1;
    for (int i = first + 1; i < last; ++i) {
      const double d2 = squaredDistanceToSegment(px[i], px[first], px[last]);
      if (d2 > worst) worst = d2, worst_i = i;
    }
    if (worst_i < 0 || worst <= tolerance2) continue;
    keep[worst_i] = 1;
    spans.push_back({first, worst_i});
    spans.push_back({worst_i, last});
  }
  QVector<QPointF> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i)
    if (keep[i]) out.append(points[i]);
  return out;
}

}  // namespace

QVector<QPointF> simplifyForPixels(const QVector<QPointF>& points, PixelScale scale,
                                   double tolerance_px) {
  if (std::none_of(points.begin(), points.end(),
                   [](const QPointF& p) { return std::isnan(p.y()); }))
    return simplifyRun(points, scale, tolerance_px);
  // Each piece between gap markers on its own: a chord across a gap would drop the points
  // that end and start the pieces.
  QVector<QPointF> out;
  out.reserve(points.size());
  qsizetype begin = 0;
  for (qsizetype i = 0; i <= points.size(); ++i) {
    if (i < points.size() && !std::isnan(points[i].y())) continue;
    if (i > begin) out += simplifyRun(points.mid(begin, i - begin), scale, tolerance_px);
    if (i < points.size()) out.append(points[i]);
    begin = i + 1;
  }
  return out;
}

}  // namespace cranelab::ui
