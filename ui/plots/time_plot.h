#pragma once
// A thin adapter over the charting library (Qt Charts today; deprecated from Qt 6.10 in
// favour of Qt Graphs), so the live plots can move without touching their users. No
// charting header leaks out of this file's implementation.
#include <memory>

#include <QColor>
#include <QObject>
#include <QPointF>
#include <QString>
#include <QVector>

class QWidget;

namespace cranelab::ui {

class TimePlot : public QObject {
  Q_OBJECT
 public:
  ~TimePlot() override = default;
  virtual QWidget* widget() = 0;
  /// Returns the series index.
  virtual int addSeries(const QString& name, const QColor& color, bool dashed = false) = 0;
  /// Replaces the series' points (already decimated to the plot's width).
  virtual void setSeriesData(int series, const QVector<QPointF>& points) = 0;
  virtual void setSeriesVisible(int series, bool visible) = 0;
  virtual void setSeriesName(int series, const QString& name) = 0;
  virtual void setTimeRange(double t_begin, double t_end) = 0;
  virtual void setValueRange(double low, double high) = 0;
  virtual void setValueLabel(const QString& label) = 0;
  /// Width of the plotting area in device pixels: the decimator's column count.
  virtual int plotWidthPixels() const = 0;
  /// Height of the plotting area in device pixels: the simplifier's vertical scale.
  virtual int plotHeightPixels() const = 0;

 signals:
  /// The operator zoomed with the mouse; the owner stops auto-ranging.
  void userZoomed();
};

std::unique_ptr<TimePlot> makeTimePlot(const QString& title, const QString& value_label);

}  // namespace cranelab::ui
