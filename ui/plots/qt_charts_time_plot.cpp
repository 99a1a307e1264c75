// Qt Charts implementation of TimePlot. Raster rendering without antialiasing: with
// min/max decimation it holds frame rate (stack notes: 3 000 points per series at 30 Hz).
#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QMouseEvent>
#include <QPen>
#include <QValueAxis>

#include "plots/time_plot.h"

namespace cranelab::ui {
namespace {

class ZoomAwareChartView : public QChartView {
 public:
  ZoomAwareChartView(QChart* chart, TimePlot* owner) : QChartView(chart), owner_(owner) {
    setRubberBand(QChartView::RectangleRubberBand);
    setRenderHint(QPainter::Antialiasing, false);
  }

 protected:
  void mouseReleaseEvent(QMouseEvent* e) override {
    QChartView::mouseReleaseEvent(e);
    emit owner_->userZoomed();
  }

 private:
  TimePlot* owner_;
};

class QtChartsTimePlot final : public TimePlot {
 public:
  QtChartsTimePlot(const QString& title, const QString& value_label) {
    chart_ = new QChart;
    chart_->setTitle(title);
    chart_->legend()->setAlignment(Qt::AlignRight);
    chart_->setMargins(QMargins(4, 2, 4, 2));
    chart_->setAnimationOptions(QChart::NoAnimation);
    time_axis_ = new QValueAxis;
    time_axis_->setTitleText("t (s)");
    time_axis_->setLabelFormat("%.0f");
    value_axis_ = new QValueAxis;
    value_axis_->setTitleText(value_label);
    chart_->addAxis(time_axis_, Qt::AlignBottom);
    chart_->addAxis(value_axis_, Qt::AlignLeft);
    view_ = new ZoomAwareChartView(chart_, this);
    view_->setMinimumHeight(140);
  }
  ~QtChartsTimePlot() override {
    if (!view_->parent()) delete view_;
  }

  QWidget* widget() override { return view_; }

  int addSeries(const QString& name, const QColor& color, bool dashed) override {
    auto* s = new QLineSeries;
    s->setName(name);
    QPen pen(color, 1.5);
    if (dashed) pen.setStyle(Qt::DashLine);
    s->setPen(pen);
    chart_->addSeries(s);
    s->attachAxis(time_axis_);
    s->attachAxis(value_axis_);
    series_.append(s);
    return static_cast<int>(series_.size()) - 1;
  }

  void setSeriesData(int series, const QVector<QPointF>& points) override {
    series_[series]->replace(points);  // one repaint instead of clear() + N appends
  }
  void setSeriesVisible(int series, bool visible) override { series_[series]->setVisible(visible); }
  void setSeriesName(int series, const QString& name) override { series_[series]->setName(name); }
  void setTimeRange(double b, double e) override {
    time_axis_->setRange(b, e);
    time_axis_->setTickCount(7);
  }
  void setValueRange(double lo, double hi) override {
    value_axis_->setRange(lo, hi);
    value_axis_->applyNiceNumbers();  // ticks at 0.05, 0.1, ... rather than 0.247
  }
  void setValueLabel(const QString& label) override { value_axis_->setTitleText(label); }
  int plotWidthPixels() const override {
    return std::max(50, static_cast<int>(chart_->plotArea().width() * view_->devicePixelRatioF()));
  }
  int plotHeightPixels() const override {
    return std::max(20, static_cast<int>(chart_->plotArea().height() * view_->devicePixelRatioF()));
  }

 private:
  QChart* chart_;
  QValueAxis* time_axis_;
  QValueAxis* value_axis_;
  ZoomAwareChartView* view_;
  QVector<QLineSeries*> series_;
};

}  // namespace

std::unique_ptr<TimePlot> makeTimePlot(const QString& title, const QString& value_label) {
  return std::make_unique<QtChartsTimePlot>(title, value_label);
}

}  // namespace cranelab::ui
