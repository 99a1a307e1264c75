#include "plots/painted_axes.h"

#include <algorithm>
#include <cmath>

#include <QFontMetrics>
#include <QPaintDevice>
#include <QPainter>

namespace cranelab::ui {
namespace {

const QColor kGrid(225, 225, 225);
const QColor kFrame(150, 150, 150);
const QColor kText(60, 60, 60);
constexpr double kGap = 3.0;  ///< between a label and the area

QString tickLabel(double value, double step) {
  // −0 prints as 0: a tick at the origin must not read "-0".
  const double v = std::abs(value) < 1e-9 * step ? 0.0 : value;
  return QString::number(v, 'f', stepDecimals(step));
}

/// The ticks of a range: the multiples of its step from low to high (the ends need not be
/// multiples: a time window's are not).
template <typename F>
void forEachTick(const NiceRange& r, F&& f) {
  if (!(r.step > 0.0) || !(r.high > r.low)) return;
  const double first = std::ceil(r.low / r.step - 1e-9);
  for (int k = 0; k <= 50; ++k) {
    const double t = (first + k) * r.step;
    if (t > r.high + 1e-9 * r.step) return;
    f(t);
  }
}

}  // namespace

double PaintedAxes::x(double value) const {
  const double span = h.high - h.low;
  return area.left() + (span > 0.0 ? (value - h.low) / span : 0.5) * area.width();
}

double PaintedAxes::y(double value) const {
  const double span = v.high - v.low;
  return area.bottom() - (span > 0.0 ? (value - v.low) / span : 0.5) * area.height();
}

PaintedAxes layoutAxes(const QRectF& rect, const QFontMetrics& metrics, const NiceRange& h,
                       const NiceRange& v, AxesLabels labels) {
  int label_width = 0;
  forEachTick(v, [&](double t) {
    label_width = std::max(label_width, metrics.horizontalAdvance(tickLabel(t, v.step)));
  });
  const QRectF area = rect.adjusted(label_width + 2 * kGap, axesMarginAbove(metrics), -2 * kGap,
                                    -axesMarginBelow(metrics, labels));
  return {area, h, v, labels};
}

double axesMarginAbove(const QFontMetrics& metrics) {
  return metrics.height() + kGap;  // the vertical axis' title
}

double axesMarginBelow(const QFontMetrics& metrics, AxesLabels labels) {
  // The tick labels, then the horizontal title.
  const double line = metrics.height();
  return labels == AxesLabels::kAll                 ? 2 * line + kGap
         : labels == AxesLabels::kNoHorizontalTitle ? line + kGap
                                                    : kGap;
}

void drawAxes(QPainter& p, const PaintedAxes& a, const QString& h_title, const QString& v_title) {
  p.save();
  p.fillRect(a.area, Qt::white);
  const double line = p.fontMetrics().height();
  p.setPen(QPen(kGrid, 0));
  forEachTick(a.h, [&](double t) {
    p.drawLine(QPointF(a.x(t), a.area.top()), QPointF(a.x(t), a.area.bottom()));
  });
  forEachTick(a.v, [&](double t) {
    p.drawLine(QPointF(a.area.left(), a.y(t)), QPointF(a.area.right(), a.y(t)));
  });
  p.setPen(kText);
  if (a.labels != AxesLabels::kNoHorizontal) {
    const double right = p.device()->width();
    forEachTick(a.h, [&](double t) {
      // Centred under its tick, but kept inside the widget (the last tick at its edge).
      const QString label = tickLabel(t, a.h.step);
      const double w = p.fontMetrics().horizontalAdvance(label) + 1.0;
      const double left = std::clamp(a.x(t) - w / 2, 0.0, std::max(0.0, right - w));
      p.drawText(QRectF(left, a.area.bottom() + kGap, w, line), Qt::AlignLeft | Qt::AlignTop,
                 label);
    });
  }
  forEachTick(a.v, [&](double t) {
    const QRectF box(0, a.y(t) - line / 2, a.area.left() - kGap, line);
    p.drawText(box, Qt::AlignRight | Qt::AlignVCenter, tickLabel(t, a.v.step));
  });
  p.drawText(QRectF(a.area.left(), a.area.top() - line - kGap, a.area.width(), line),
             Qt::AlignLeft | Qt::AlignBottom, v_title);
  if (a.labels == AxesLabels::kAll)
    p.drawText(QRectF(a.area.left(), a.area.bottom() + kGap + line, a.area.width(), line),
               Qt::AlignRight | Qt::AlignTop, h_title);
  p.setPen(QPen(kFrame, 0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(a.area);
  p.restore();
}

}  // namespace cranelab::ui
