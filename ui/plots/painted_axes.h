#pragma once
// Axes for the small plots drawn with QPainter (the sliding-mode view): a plot area, the
// data ranges it shows (ending on round ticks, nice_ticks.h), the mapping from data to
// pixels, and the frame, grid and labels. Cheaper than a chart for a few hundred points
// redrawn at frame rate, and no charting header.
#include <QPointF>
#include <QRectF>
#include <QString>

#include "plots/nice_ticks.h"

class QPainter;
class QFontMetrics;

namespace cranelab::ui {

/// What is written under the plot area: tick labels and title, only the labels (a title
/// said elsewhere), or nothing (a plot stacked over another with the same horizontal axis).
enum class AxesLabels { kAll, kNoHorizontalTitle, kNoHorizontal };

struct PaintedAxes {
  QRectF area;  ///< the plotting area in widget pixels
  NiceRange h;  ///< horizontal data range and tick step
  NiceRange v;  ///< vertical data range and tick step
  AxesLabels labels = AxesLabels::kAll;
  double x(double value) const;
  double y(double value) const;
  QPointF map(double hv, double vv) const { return {x(hv), y(vv)}; }
};

/// The plot area inside `rect`, leaving room on the left and at the bottom for the labels
/// and titles. Ticks are at the multiples of each range's step inside it.
PaintedAxes layoutAxes(const QRectF& rect, const QFontMetrics& metrics, const NiceRange& h,
                       const NiceRange& v, AxesLabels labels = AxesLabels::kAll);
/// The heights layoutAxes() leaves above and below the area (to stack plots of equal areas).
double axesMarginAbove(const QFontMetrics& metrics);
double axesMarginBelow(const QFontMetrics& metrics, AxesLabels labels);
/// Background, grid at the ticks, tick labels, the frame, and the two axis titles.
void drawAxes(QPainter& p, const PaintedAxes& axes, const QString& h_title, const QString& v_title);

}  // namespace cranelab::ui
