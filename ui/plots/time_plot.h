#pragma once
// A thin adapter over the charting library (Qt Charts today; deprecated from Qt 6.10 in
// favour of Qt Graphs), so the live plots can move without touching their users. No
// charting header leaks out of this file's implementation.
//
// The plot owns no view logic: mouse gestures are reported as requests (signals), and
// the owner decides the ranges, so that several plots can share one time axis.
#include <memory>
#include <vector>

#include <QColor>
#include <QObject>
#include <QPoint>
#include <QPointF>
#include <QString>
#include <QStringList>
#include <QVector>

#include "plots/time_interval.h"

class QWidget;

namespace cranelab::ui {

class TimePlot : public QObject {
  Q_OBJECT
 public:
  ~TimePlot() override = default;
  virtual QWidget* widget() = 0;
  /// Returns the series index. A dashed series is drawn (and shown in the legend) dashed.
  virtual int addSeries(const QString& name, const QColor& color, bool dashed = false) = 0;
  /// Replaces the series' points (time ascending, already decimated to the plot's width).
  /// A point whose y is NaN is a gap: the line stops before it and resumes after it.
  virtual void setSeriesData(int series, const QVector<QPointF>& points) = 0;
  virtual void setSeriesVisible(int series, bool visible) = 0;
  virtual void setSeriesName(int series, const QString& name) = 0;
  /// Whether the series has a legend entry (default: yes); drawn either way when visible.
  virtual void setSeriesInLegend(int /*series*/, bool /*in_legend*/) {}
  /// Ranges shown; tick steps are 1, 2 or 5 x 10^k and labels carry the decimals they need.
  virtual void setTimeRange(double t_begin, double t_end) = 0;
  virtual void setValueRange(double low, double high) = 0;
  virtual void setValueLabel(const QString& label) = 0;
  virtual void setTimeTitleVisible(bool visible) = 0;
  /// Time intervals drawn as grey bands (no fresh data there).
  virtual void setShadedIntervals(const std::vector<TimeInterval>& intervals) = 0;
  /// A vertical line at time t and a box with the time and one text per series (in the
  /// series' order and colours); hidden when t is outside the shown range.
  virtual void showCursor(double t, const QStringList& series_values) = 0;
  virtual void hideCursor() = 0;
  /// Width of the plotting area in device pixels: the decimator's column count. Plots of
  /// the same width have the same plotting area, whatever their value labels.
  virtual int plotWidthPixels() const = 0;
  /// Height of the plotting area in device pixels: the simplifier's vertical scale.
  virtual int plotHeightPixels() const = 0;

  // What the plot shows, read back from what it draws (tests, exports).
  /// Tick labels of the time (Qt::Horizontal) or value (Qt::Vertical) axis, in order.
  virtual QStringList tickLabels(Qt::Orientation axis) const = 0;
  /// The cursor box's text (empty when hidden).
  virtual QString cursorText() const = 0;
  /// Widget coordinates of the point (t, value).
  virtual QPoint widgetPosition(double t, double value) const = 0;
  /// Number of line pieces drawn for the series (more than one where it has gaps).
  virtual int seriesPieces(int series) const = 0;

 signals:
  // Gestures (docs/gui.md section 4). A plain click emits nothing.
  void cursorMoved(double t);
  void cursorLeft();
  /// Left drag: zoom to the rectangle. A flat drag zooms time only: no value range (NaN).
  void zoomRectRequested(double t_begin, double t_end, double low, double high);
  /// Wheel (factor < 1 zooms in) or right click (factor 2) about t.
  void timeZoomRequested(double t_anchor, double factor);
  /// Ctrl+wheel: the value axis about `anchor`.
  void valueZoomRequested(double anchor, double factor);
  /// Middle drag or Shift+left drag: move the time range by dt.
  void timePanRequested(double dt);
  /// Double click: back to auto-range.
  void autoRangeRequested();
};

std::unique_ptr<TimePlot> makeTimePlot(const QString& title, const QString& value_label);

}  // namespace cranelab::ui
