#include "plots/phase_portrait_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include <QLineF>
#include <QPainter>
#include <QVector>

#include "plots/sliding_mode_trace.h"
#include "plots/sliding_mode_units.h"

namespace cranelab::ui {
namespace {

// Opaque and one pixel wide: with a translucent or wider pen the raster engine strokes
// the trail as one path, which for a chattering trail (10 000 crossing segments) took half
// a second a frame.
const QColor kTrail[2] = {QColor(86, 152, 200), QColor(226, 96, 97)};
const QColor kLine(20, 20, 20);

/// A point's pixel as one number (16 bits per coordinate; the area is far smaller).
std::uint32_t pixelKey(const QPointF& p) {
  const auto x = static_cast<std::uint32_t>(std::lround(p.x()) & 0xffff);
  const auto y = static_cast<std::uint32_t>(std::lround(p.y()) & 0xffff);
  return x << 16 | y;
}

}  // namespace

PhasePortraitPlot::PhasePortraitPlot(int axis, QWidget* parent) : QWidget(parent), axis_(axis) {
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void PhasePortraitPlot::setSource(const SlidingModeTrace* trace,
                                  const SlidingSurfaceParameters* parameters) {
  trace_ = trace;
  parameters_ = parameters;
}

void PhasePortraitPlot::fitRanges(const QFontMetrics& metrics) {
  const SlidingAxisUnits& u = kSlidingAxisUnits[axis_];
  const SlidingModeTrace::PhaseBounds b = trace_->phaseBounds(axis_);
  // The origin (on target, at rest) is always in view: the trail is read against it.
  const double e_low = std::min(0.0, b.e_low * u.scale), e_high = std::max(0.0, b.e_high * u.scale);
  const double r_low = std::min(0.0, b.rate_low * u.scale);
  const double r_high = std::max(0.0, b.rate_high * u.scale);
  axes_ = layoutAxes(QRectF(rect()), metrics, niceAutoRange(e_low, e_high, u.min_e_span, 4),
                     niceAutoRange(r_low, r_high, u.min_rate_span, 4));
}

void PhasePortraitPlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  if (!trace_ || !parameters_) return;
  fitRanges(p.fontMetrics());
  const SlidingAxisUnits& u = kSlidingAxisUnits[axis_];
  const QString name = QString::fromUtf8(u.name);
  drawAxes(p, axes_, QString::fromUtf8("e_%1 [%2]").arg(name, QString::fromUtf8(u.unit)),
           QString::fromUtf8("ė_%1 [%2]").arg(name, QString::fromUtf8(u.rate)));
  p.setClipRect(axes_.area);
  // The trail unsmoothed (thousands of points at frame rate); the line and marker smooth.
  const QPointF newest = drawTrail(p);
  p.setRenderHint(QPainter::Antialiasing);
  drawLine(p);
  if (!std::isfinite(newest.x())) return;
  p.setPen(QPen(Qt::white, 1.5));
  p.setBrush(kTrail[axis_].darker(130));
  p.drawEllipse(newest, 4.5, 4.5);
}

void PhasePortraitPlot::drawLine(QPainter& p) {
  // e and ė are scaled alike (mm and mm/s, ° and °/s), so the shown slope is −λ1 itself.
  const double e0 = axes_.h.low, e1 = axes_.h.high;
  line_ = QLineF(axes_.map(e0, slidingLineRate(*parameters_, axis_, e0)),
                 axes_.map(e1, slidingLineRate(*parameters_, axis_, e1)));
  p.setPen(QPen(kLine, 1.5, Qt::DashLine));
  p.drawLine(line_);
  p.setPen(kLine);
  const QString label = QString::fromUtf8("s = 0: ė = −%1·e").arg(parameters_->lambda1[axis_]);
  p.drawText(axes_.area.adjusted(4, 2, -4, -2), Qt::AlignRight | Qt::AlignTop, label);
}

QPointF PhasePortraitPlot::drawTrail(QPainter& p) {
  const double scale = kSlidingAxisUnits[axis_].scale;
  // Each segment between two pixels once: a chattering trail runs back and forth between
  // the same few pixels thousands of times in a window.
  QVector<QLineF> segments;
  std::unordered_set<std::uint64_t> drawn;
  QPointF last(NAN, NAN), newest(NAN, NAN);
  for (std::size_t k = 0; k < trace_->size(); ++k) {
    const SlidingPoint& point = (*trace_)[k];
    const double e = point.e[axis_], rate = point.e_dot[axis_];
    if (!std::isfinite(e) || !std::isfinite(rate)) {  // not measured: no line across it
      last = QPointF(NAN, NAN);
      continue;
    }
    const QPointF at = axes_.map(e * scale, rate * scale);
    newest = at;
    if (!std::isfinite(last.x())) {
      last = at;
      continue;
    }
    const std::uint32_t a = pixelKey(last), b = pixelKey(at);
    if (a == b) continue;  // the same pixel: nothing to draw yet
    if (drawn.insert(a < b ? std::uint64_t{a} << 32 | b : std::uint64_t{b} << 32 | a).second)
      segments.append(QLineF(last, at));
    last = at;
  }
  p.setPen(QPen(kTrail[axis_], 1));
  p.drawLines(segments);
  drawn_segments_ = static_cast<int>(segments.size());
  return newest;
}

}  // namespace cranelab::ui
