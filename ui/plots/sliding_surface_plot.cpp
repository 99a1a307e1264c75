#include "plots/sliding_surface_plot.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <vector>

#include <QFontMetrics>
#include <QPainter>
#include <QPolygonF>

#include "plots/sliding_mode_trace.h"
#include "plots/sliding_mode_units.h"

namespace cranelab::ui {
namespace {

const QColor kAxisColour[2] = {QColor(31, 119, 180), QColor(214, 39, 40)};  // as x, θ live
const QColor kBand(255, 214, 153, 150);
const QColor kBandEdge(214, 140, 30);

/// The smallest and largest y of one pixel column, emitted in the order they came, so a
/// smooth s stays a line and a chattering one fills the column.
struct Column {
  int index = INT_MIN;
  double low = 0, high = 0;
  bool low_first = true;
  void start(int c, double y) {
    index = c;
    low = high = y;
    low_first = true;
  }
  void add(double y) {
    if (y < low) {
      low = y;
      low_first = false;  // the latest extreme comes last
    } else if (y > high) {
      high = y;
      low_first = true;
    }
  }
  void appendTo(QPolygonF* piece) const {
    const double x = index + 0.5;
    const double first = low_first ? low : high, last = low_first ? high : low;
    piece->append(QPointF(x, first));
    if (last != first) piece->append(QPointF(x, last));
  }
};

}  // namespace

SlidingSurfacePlot::SlidingSurfacePlot(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void SlidingSurfacePlot::setSource(const SlidingModeTrace* trace,
                                   const SlidingSurfaceParameters* parameters) {
  trace_ = trace;
  parameters_ = parameters;
}

NiceRange SlidingSurfacePlot::valueRange(int axis) const {
  const SlidingAxisUnits& u = kSlidingAxisUnits[axis];
  // Symmetric about s = 0, just wide enough for the band and for every s in the window
  // (not rounded out to a tick, which could waste half the height): a wide layer shows s
  // deep inside it, a thin one shows s's chatter across it.
  const double largest = std::max(trace_->largestSurface(axis), parameters_->epsilon) * u.scale;
  const double half = 1.05 * std::max(largest, 0.5 * u.min_rate_span);
  return {-half, half, niceStep(2 * half, 4)};
}

QString SlidingSurfacePlot::title(int axis) const {
  const SlidingAxisUnits& u = kSlidingAxisUnits[axis];
  return QString::fromUtf8("s%1 [%2]   band ±ε = ±%3 %2   crossed the band %4× in the window")
      .arg(QString::fromUtf8(axis == 0 ? "₁" : "₂"), QString::fromUtf8(u.rate))
      .arg(parameters_->epsilon * u.scale, 0, 'g', 4)
      .arg(trace_->layerCrossings(axis, parameters_->epsilon));
}

void SlidingSurfacePlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  if (!trace_ || !parameters_) return;
  layoutStrips(p.fontMetrics());
  for (int axis = 0; axis < 2; ++axis) drawStrip(p, axis);
}

void SlidingSurfacePlot::layoutStrips(const QFontMetrics& fm) {
  // Two strips with plot areas of one height and one left edge (one time axis): s_1's has
  // no time labels, they are s_2's.
  const double above = axesMarginAbove(fm), spacing = 4.0;
  const double below[2] = {axesMarginBelow(fm, AxesLabels::kNoHorizontal),
                           axesMarginBelow(fm, AxesLabels::kAll)};
  const double area = (height() - 2 * above - below[0] - below[1] - spacing) / 2;
  const double first = above + area + below[0];
  const QRectF rects[2] = {QRectF(0, 0, width(), first),
                           QRectF(0, first + spacing, width(), height() - first - spacing)};
  const TimeInterval window = trace_->timeRange();
  const NiceRange time{window.begin, window.end, niceStep(window.span(), 5)};
  for (int axis = 0; axis < 2; ++axis)
    axes_[axis] = layoutAxes(rects[axis], fm, time, valueRange(axis),
                             axis == 0 ? AxesLabels::kNoHorizontal : AxesLabels::kAll);
  const double left = std::max(axes_[0].area.left(), axes_[1].area.left());
  for (PaintedAxes& a : axes_) a.area.setLeft(left);
}

void SlidingSurfacePlot::drawStrip(QPainter& p, int axis) {
  drawAxes(p, axes_[axis], tr("t [s]"), title(axis));
  p.save();
  p.setClipRect(axes_[axis].area);
  drawBand(p, axis, false);
  drawSurface(p, axis);
  drawBand(p, axis, true);  // the layer's edges over a chattering s that covers the band
  p.restore();
}

void SlidingSurfacePlot::drawBand(QPainter& p, int axis, bool edges) {
  const PaintedAxes& a = axes_[axis];
  const double eps = parameters_->epsilon * kSlidingAxisUnits[axis].scale;
  if (edges) {
    if (!(eps > 0.0)) return;
    p.setPen(QPen(kBandEdge, 1, Qt::DashLine));
    for (double edge : {eps, -eps})
      p.drawLine(QPointF(a.area.left(), a.y(edge)), QPointF(a.area.right(), a.y(edge)));
    return;
  }
  const double top = std::max(a.area.top(), a.y(eps));
  const double bottom = std::min(a.area.bottom(), a.y(-eps));
  band_pixels_[axis] = eps > 0.0 ? std::max(0.0, bottom - top) : 0.0;
  if (eps > 0.0) p.fillRect(QRectF(a.area.left(), top, a.area.width(), band_pixels_[axis]), kBand);
  p.setPen(QPen(QColor(120, 120, 120), 0));
  p.drawLine(QPointF(a.area.left(), a.y(0)), QPointF(a.area.right(), a.y(0)));
}

void SlidingSurfacePlot::drawSurface(QPainter& p, int axis) {
  const PaintedAxes& a = axes_[axis];
  const double scale = kSlidingAxisUnits[axis].scale;
  std::vector<QPolygonF> pieces(1);
  Column column;
  QPointF newest(NAN, NAN);
  for (std::size_t k = 0; k < trace_->size(); ++k) {
    const SlidingPoint& point = (*trace_)[k];
    const double s = point.s[axis];
    if (!std::isfinite(s)) {  // not in command: a gap, not a line to zero
      if (column.index != INT_MIN) column.appendTo(&pieces.back());
      column.index = INT_MIN;
      if (!pieces.back().isEmpty()) pieces.emplace_back();
      continue;
    }
    const double y = a.y(s * scale);
    const int c = static_cast<int>(std::floor(a.x(point.t_s)));
    if (c != column.index) {
      if (column.index != INT_MIN) column.appendTo(&pieces.back());
      column.start(c, y);
    } else {
      column.add(y);
    }
    newest = QPointF(a.x(point.t_s), y);
  }
  if (column.index != INT_MIN) column.appendTo(&pieces.back());
  drawn_points_[axis] = 0;
  p.setPen(QPen(kAxisColour[axis], 1));  // one pixel: the raster engine's fast path
  for (const QPolygonF& piece : pieces) {
    p.drawPolyline(piece);
    drawn_points_[axis] += static_cast<int>(piece.size());
  }
  if (!std::isfinite(newest.x())) return;
  p.setBrush(kAxisColour[axis]);
  p.drawEllipse(newest, 3.0, 3.0);
}

}  // namespace cranelab::ui
