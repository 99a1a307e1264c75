// Qt Charts implementation of TimePlot. Qt Charts draws the title and the legend, and lays
// out the plot area inside fixed margins; everything that moves with the data is drawn here,
// cheaply, because a live plot moves it every frame:
// - the lines, by a SeriesLayer (series_layer.h: a QLineSeries strokes its whole line anew on
//   every change); each series keeps an empty QLineSeries for its legend marker;
// - the grid and the axis lines, by a TickGrid (one drawLines call);
// - the tick labels and the axis titles, as simple text items (Qt Charts lays out each label
//   as a rich-text document).
//
// Stacked plots sharing one time axis must put a given time at the same x in every plot
// (the cursor line runs through all of them). With the value labels in a margin of fixed
// width, every plot of the same width has the same plot area, whatever its labels. (Qt
// Charts' own axes move a plot's left edge with the width of their labels, and a fixed plot
// area, QChart::setPlotArea, lays the axes out around the automatic area, not the fixed one.)
#include <algorithm>
#include <cmath>
#include <limits>

#include <QChart>
#include <QChartView>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsLineItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMouseEvent>
#include <QPen>
#include <QPointer>
#include <QRubberBand>
#include <QValueAxis>
#include <QWheelEvent>

#include "plots/line_pieces.h"
#include "plots/nice_ticks.h"
#include "plots/series_layer.h"
#include "plots/tick_grid.h"
#include "plots/time_plot.h"

namespace cranelab::ui {
namespace {

constexpr int kMaxPieces = 16;      ///< line pieces per series (gaps + 1) at most
constexpr int kMargin = 4;          ///< around the chart's content
constexpr int kLeftInset = 60;      ///< the value labels and title drawn here
constexpr double kRightInset = 80;  ///< the legend
constexpr int kLabelGap = 3;        ///< between the plot area and the time labels
constexpr int kDragThreshold = 5;   ///< pixels before a press becomes a zoom drag
constexpr int kFlatDrag = 10;       ///< a drag lower than this zooms the time axis only
// Qt Charts' own z-values (ChartPresenter): plot area 0, grid 2, axes 3, series 4,
// legend 5, top-most 6. The shading goes under the lines, the cursor over everything.
constexpr double kBandZ = 2.5, kCursorZ = 6.5;

class QtChartsTimePlot;

/// The chart view: reports gestures to its plot, never changes the axes itself.
class PlotView final : public QChartView {
 public:
  PlotView(QChart* chart, QtChartsTimePlot* owner);

 protected:
  void resizeEvent(QResizeEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  enum class Drag { kNone, kClick, kZoom, kPan, kRightClick };
  /// The plot outlives its view only while the view has no parent; in a widget tree the
  /// view goes last, and must not call a plot that is gone.
  QPointer<QtChartsTimePlot> owner_;
  Drag drag_ = Drag::kNone;
  QPoint press_, last_;
  QRubberBand* band_;
};

class QtChartsTimePlot final : public TimePlot {
 public:
  QtChartsTimePlot(const QString& title, const QString& value_label);
  ~QtChartsTimePlot() override {
    if (!view_->parent()) delete view_;
  }

  QWidget* widget() override { return view_; }
  int addSeries(const QString& name, const QColor& color, bool dashed) override;
  void setSeriesData(int series, const QVector<QPointF>& points) override;
  void setSeriesVisible(int series, bool visible) override;
  void setSeriesInLegend(int series, bool in_legend) override;
  void setSeriesName(int series, const QString& name) override;
  void setTimeRange(double t_begin, double t_end) override;
  void setValueRange(double low, double high) override;
  void setValueLabel(const QString& label) override {
    value_title_->setText(label);
    placeValueLabels();
  }
  void setTimeTitleVisible(bool visible) override;
  void setShadedIntervals(const std::vector<TimeInterval>& intervals) override;
  void showCursor(double t, const QStringList& series_values) override;
  void hideCursor() override;
  int plotWidthPixels() const override {
    return std::max(50, static_cast<int>(plotArea().width() * view_->devicePixelRatioF()));
  }
  int plotHeightPixels() const override {
    return std::max(20, static_cast<int>(plotArea().height() * view_->devicePixelRatioF()));
  }
  QStringList tickLabels(Qt::Orientation axis) const override;
  QString cursorText() const override {
    return cursor_box_->isVisible() ? cursor_text_->toPlainText() : QString();
  }
  QPoint widgetPosition(double t, double value) const override {
    return view_->mapFromScene(chart_->mapToScene(toChart(t, value)));
  }
  int seriesPieces(int series) const override;

  // For the view.
  QRectF plotArea() const { return chart_->plotArea(); }
  double timeAt(double chart_x) const {
    const QRectF a = plotArea();
    return t0_ + (chart_x - a.left()) / a.width() * (t1_ - t0_);
  }
  double valueAt(double chart_y) const {
    const QRectF a = plotArea();
    return v1_ - (chart_y - a.top()) / a.height() * (v1_ - v0_);
  }
  double timePerPixel() const { return (t1_ - t0_) / std::max(1.0, plotArea().width()); }
  QPointF chartPoint(QPoint view_pos) const {
    return chart_->mapFromScene(view_->mapToScene(view_pos));
  }
  void relayout();

 private:
  struct Series {
    QPen pen;
    QString name;
    bool visible = true;
    bool in_legend = true;
    QLineSeries* legend_entry = nullptr;  ///< no points: only its legend marker shows
  };
  void mapLines();
  QPointF toChart(double t, double v) const {
    const QRectF a = plotArea();
    return {a.left() + (t - t0_) / (t1_ - t0_) * a.width(),
            a.top() + (v1_ - v) / (v1_ - v0_) * a.height()};
  }
  static void applyRange(double low, double high, double step, double* shown_step,
                         double* shown_low, double* shown_high);
  QGraphicsSimpleTextItem* newLabel(const QFont& font, const QBrush& brush);
  /// One label of `pool` per tick, with the step's decimals (more made as needed, the rest
  /// hidden), each placed by `place(label, tick)`.
  template <typename Place>
  void showTickLabels(std::vector<QGraphicsSimpleTextItem*>& pool, const std::vector<double>& ticks,
                      int decimals, Place place);
  void placeTimeLabels();
  void placeGrid();
  void updateMargins();
  void placeOverlays();
  void placeCursor();
  void placeValueLabels();

  QChart* chart_;
  PlotView* view_;
  SeriesLayer* lines_;
  TickGrid* grid_;
  QFont label_font_;
  QBrush label_brush_;
  std::vector<Series> series_;
  double t0_ = 0, t1_ = 1, v0_ = 0, v1_ = 1;
  double time_step_ = 0, value_step_ = 0;
  std::vector<QGraphicsSimpleTextItem*> value_labels_;
  std::vector<QGraphicsSimpleTextItem*> time_labels_;
  QGraphicsSimpleTextItem* value_title_;
  QGraphicsSimpleTextItem* time_title_;
  std::vector<TimeInterval> intervals_;
  std::vector<QGraphicsRectItem*> bands_;
  QGraphicsLineItem* cursor_line_;
  QGraphicsRectItem* cursor_box_;
  QGraphicsTextItem* cursor_text_;
  bool cursor_on_ = false;
  double cursor_t_ = 0;
  QStringList cursor_values_;
};

// --- PlotView -------------------------------------------------------------------------

PlotView::PlotView(QChart* chart, QtChartsTimePlot* owner)
    : QChartView(chart), owner_(owner), band_(new QRubberBand(QRubberBand::Rectangle, this)) {
  setRubberBand(QChartView::NoRubberBand);  // zoom is the owner's decision (linked axes)
  setRenderHint(QPainter::Antialiasing, false);
  setMouseTracking(true);
  viewport()->setMouseTracking(true);
  setFrameShape(QFrame::NoFrame);
}

void PlotView::resizeEvent(QResizeEvent* e) {
  QChartView::resizeEvent(e);
  if (!owner_) return;
  owner_->relayout();
}

void PlotView::mousePressEvent(QMouseEvent* e) {
  if (!owner_) return QChartView::mousePressEvent(e);
  press_ = last_ = e->position().toPoint();
  if (e->button() == Qt::MiddleButton ||
      (e->button() == Qt::LeftButton && (e->modifiers() & Qt::ShiftModifier))) {
    drag_ = Drag::kPan;
    viewport()->setCursor(Qt::ClosedHandCursor);
  } else if (e->button() == Qt::LeftButton) {
    drag_ = Drag::kClick;  // a zoom only once it moves: a stray click changes nothing
  } else if (e->button() == Qt::RightButton) {
    drag_ = Drag::kRightClick;
  }
  e->accept();
}

void PlotView::mouseMoveEvent(QMouseEvent* e) {
  if (!owner_) return QChartView::mouseMoveEvent(e);
  const QPoint pos = e->position().toPoint();
  const QRectF area = owner_->plotArea();
  if (drag_ == Drag::kPan) {
    const int dx = pos.x() - last_.x();
    if (dx != 0) emit owner_->timePanRequested(-dx * owner_->timePerPixel());
    last_ = pos;
  } else if (drag_ == Drag::kClick || drag_ == Drag::kZoom) {
    if (drag_ == Drag::kClick && (pos - press_).manhattanLength() >= kDragThreshold)
      drag_ = Drag::kZoom;
    if (drag_ == Drag::kZoom) {
      QRect r = QRect(press_, pos).normalized();
      if (r.height() < kFlatDrag)  // time only: show the band over the plot's height
        r = QRect(r.left(), static_cast<int>(area.top()), r.width(),
                  static_cast<int>(area.height()));
      band_->setGeometry(r.intersected(area.toRect()));
      band_->show();
    }
  }
  const QPointF p = owner_->chartPoint(pos);
  if (drag_ == Drag::kNone || drag_ == Drag::kPan) {
    if (area.contains(p))
      emit owner_->cursorMoved(owner_->timeAt(p.x()));
    else
      emit owner_->cursorLeft();
  }
  e->accept();
}

void PlotView::mouseReleaseEvent(QMouseEvent* e) {
  if (!owner_) return QChartView::mouseReleaseEvent(e);
  const QPoint pos = e->position().toPoint();
  const QRectF area = owner_->plotArea();
  if (drag_ == Drag::kZoom) {
    band_->hide();
    const QRect r = QRect(press_, pos).normalized();
    const double t_a = owner_->timeAt(owner_->chartPoint(r.topLeft()).x());
    const double t_b = owner_->timeAt(owner_->chartPoint(r.bottomRight()).x());
    double low = std::numeric_limits<double>::quiet_NaN(), high = low;
    if (r.height() >= kFlatDrag) {
      high = owner_->valueAt(std::max(area.top(), owner_->chartPoint(r.topLeft()).y()));
      low = owner_->valueAt(std::min(area.bottom(), owner_->chartPoint(r.bottomRight()).y()));
    }
    if (t_b > t_a) emit owner_->zoomRectRequested(t_a, t_b, low, high);
  } else if (drag_ == Drag::kRightClick && e->button() == Qt::RightButton) {
    const QPointF p = owner_->chartPoint(pos);
    if (area.contains(p)) emit owner_->timeZoomRequested(owner_->timeAt(p.x()), 2.0);
  } else if (drag_ == Drag::kPan) {
    viewport()->unsetCursor();
  }
  drag_ = Drag::kNone;
  e->accept();
}

void PlotView::mouseDoubleClickEvent(QMouseEvent* e) {
  if (!owner_) return QChartView::mouseDoubleClickEvent(e);
  if (e->button() == Qt::LeftButton) emit owner_->autoRangeRequested();
  e->accept();
}

void PlotView::wheelEvent(QWheelEvent* e) {
  if (!owner_) return QChartView::wheelEvent(e);
  const int delta = e->angleDelta().y();
  const QPointF p = owner_->chartPoint(e->position().toPoint());
  if (delta != 0 && owner_->plotArea().contains(p)) {
    const double factor = std::pow(0.8, delta / 120.0);  // a notch away zooms in by 20 %
    if (e->modifiers() & Qt::ControlModifier)
      emit owner_->valueZoomRequested(owner_->valueAt(p.y()), factor);
    else
      emit owner_->timeZoomRequested(owner_->timeAt(p.x()), factor);
  }
  e->accept();
}

void PlotView::leaveEvent(QEvent* e) {
  if (owner_) emit owner_->cursorLeft();
  QChartView::leaveEvent(e);
}

// --- QtChartsTimePlot -----------------------------------------------------------------

QtChartsTimePlot::QtChartsTimePlot(const QString& title, const QString& value_label) {
  chart_ = new QChart;
  chart_->setTitle(title);
  chart_->layout()->setContentsMargins(0, 0, 0, 0);  // the white background fills the view
  chart_->setBackgroundRoundness(0);
  chart_->setAnimationOptions(QChart::NoAnimation);
  QFont title_font = chart_->titleFont();
  title_font.setBold(true);
  chart_->setTitleFont(title_font);
  QLegend* legend = chart_->legend();
  legend->setAlignment(Qt::AlignRight);
  // A legend marker drawn as a piece of the series' line, dash pattern included.
  legend->setMarkerShape(QLegend::MarkerShapeFromSeries);
  legend->detachFromChart();  // placed in the right inset by relayout()
  legend->setBackgroundVisible(false);
  // The theme's axis look, for the grid, frame, labels and titles drawn here (see above).
  auto* themed = new QValueAxis;
  chart_->addAxis(themed, Qt::AlignBottom);
  label_font_ = themed->labelsFont();
  label_brush_ = themed->labelsBrush();
  value_title_ = newLabel(themed->titleFont(), themed->titleBrush());
  value_title_->setText(value_label);
  value_title_->setRotation(-90);
  time_title_ = newLabel(themed->titleFont(), themed->titleBrush());
  time_title_->setText(QStringLiteral("t (s)"));
  QPen grid_pen = themed->gridLinePen(), axis_pen = themed->linePen();
  grid_pen.setCosmetic(true);
  axis_pen.setCosmetic(true);
  grid_ = new TickGrid(chart_, grid_pen, axis_pen);
  chart_->removeAxis(themed);
  delete themed;
  updateMargins();

  lines_ = new SeriesLayer(chart_);
  cursor_line_ = new QGraphicsLineItem(chart_);
  cursor_line_->setPen(QPen(QColor(40, 40, 40, 200), 1.0, Qt::SolidLine));
  cursor_line_->setZValue(kCursorZ);
  cursor_box_ = new QGraphicsRectItem(chart_);
  cursor_box_->setBrush(QColor(255, 255, 255, 230));
  cursor_box_->setPen(QPen(QColor(120, 120, 120), 1.0));
  cursor_box_->setZValue(kCursorZ + 0.1);
  cursor_text_ = new QGraphicsTextItem(cursor_box_);
  QFont small = chart_->font();
  small.setPointSizeF(small.pointSizeF() * 0.9);
  cursor_text_->setFont(small);
  cursor_line_->hide();
  cursor_box_->hide();

  QObject::connect(chart_, &QChart::plotAreaChanged, this, [this] { relayout(); });
  view_ = new PlotView(chart_, this);
  // The view paints the white behind the chart: Qt Charts' background item fills the whole
  // chart through the path rasterizer on every frame (7 % of the GUI thread, perf).
  chart_->setBackgroundVisible(false);
  view_->setBackgroundBrush(Qt::white);
  view_->setMinimumHeight(140);
  setTimeRange(0, 1);
  setValueRange(-1, 1);
}

int QtChartsTimePlot::addSeries(const QString& name, const QColor& color, bool dashed) {
  Series s;
  s.name = name;
  s.pen = QPen(color, 1.5);
  if (dashed) s.pen.setDashPattern({4.0, 3.0});  // short enough to show in a legend marker
  s.legend_entry = new QLineSeries;
  s.legend_entry->setName(name);
  chart_->addSeries(s.legend_entry);
  s.legend_entry->setPen(s.pen);  // after addSeries: the theme decorates a series it is given
  lines_->addSeries(s.pen);
  series_.push_back(std::move(s));
  return static_cast<int>(series_.size()) - 1;
}

void QtChartsTimePlot::setSeriesData(int series, const QVector<QPointF>& points) {
  lines_->setPieces(series, splitAtGaps(points, kMaxPieces));
}

int QtChartsTimePlot::seriesPieces(int series) const {
  return lines_->pieceCount(series);
}

void QtChartsTimePlot::setSeriesVisible(int series, bool visible) {
  series_[series].visible = visible;
  series_[series].legend_entry->setVisible(visible);
  lines_->setSeriesVisible(series, visible);
  if (!series_[series].in_legend) setSeriesInLegend(series, false);  // showing shows its marker
}

void QtChartsTimePlot::setSeriesInLegend(int series, bool in_legend) {
  Series& s = series_[series];
  s.in_legend = in_legend;
  for (QLegendMarker* m : chart_->legend()->markers(s.legend_entry))
    m->setVisible(in_legend && s.visible);
}

void QtChartsTimePlot::setSeriesName(int series, const QString& name) {
  series_[series].name = name;
  series_[series].legend_entry->setName(name);
}

void QtChartsTimePlot::mapLines() {
  lines_->setMapping(plotArea(), t0_, t1_, v0_, v1_);
}

void QtChartsTimePlot::applyRange(double low, double high, double step, double* shown_step,
                                  double* shown_low, double* shown_high) {
  // The range grows by a millionth of a step at each end, so that a tick at an end of the
  // range stays inside it whatever the rounding of k * step.
  const double eps = 1e-6 * step;
  *shown_step = step;
  *shown_low = low - 2 * eps;
  *shown_high = high + 2 * eps;
}

void QtChartsTimePlot::setTimeRange(double t_begin, double t_end) {
  if (!(t_end > t_begin)) t_end = t_begin + 1e-3;
  const int intervals = std::clamp(static_cast<int>(plotArea().width() / 90), 2, 12);
  applyRange(t_begin, t_end, niceStep(t_end - t_begin, intervals), &time_step_, &t0_, &t1_);
  mapLines();
  placeTimeLabels();
  placeOverlays();
}

void QtChartsTimePlot::setValueRange(double low, double high) {
  if (!(high > low)) high = low + 1e-9 * std::max(1.0, std::abs(low));
  const int intervals = std::clamp(static_cast<int>(plotArea().height() / 30), 2, 8);
  const double old_low = v0_, old_high = v1_;
  applyRange(low, high, niceStep(high - low, intervals), &value_step_, &v0_, &v1_);
  mapLines();
  if (v0_ != old_low || v1_ != old_high) placeValueLabels();
  placeCursor();
}

QGraphicsSimpleTextItem* QtChartsTimePlot::newLabel(const QFont& font, const QBrush& brush) {
  auto* label = new QGraphicsSimpleTextItem(chart_);
  label->setFont(font);
  label->setBrush(brush);
  return label;
}

template <typename Place>
void QtChartsTimePlot::showTickLabels(std::vector<QGraphicsSimpleTextItem*>& pool,
                                      const std::vector<double>& ticks, int decimals, Place place) {
  while (pool.size() < ticks.size()) pool.push_back(newLabel(label_font_, label_brush_));
  for (std::size_t k = 0; k < pool.size(); ++k) {
    pool[k]->setVisible(k < ticks.size());
    if (k >= ticks.size()) continue;
    pool[k]->setText(QString::number(ticks[k], 'f', decimals));
    place(pool[k], ticks[k]);
  }
}

void QtChartsTimePlot::placeValueLabels() {
  // At the ticks (multiples of the step; the grid lines), right-aligned to the plot area,
  // with the step's decimals: distinct, and never "-0".
  const QRectF area = plotArea();
  showTickLabels(value_labels_, tickValues(v0_, v1_, value_step_), stepDecimals(value_step_),
                 [&](QGraphicsSimpleTextItem* label, double v) {
                   const QRectF r = label->boundingRect();
                   label->setPos(area.left() - 6 - r.width(), toChart(0, v).y() - r.height() / 2);
                 });
  const QRectF t = value_title_->boundingRect();
  value_title_->setPos(kMargin, area.center().y() + t.width() / 2);
  placeGrid();
}

void QtChartsTimePlot::placeTimeLabels() {
  // Centred under their grid lines, with the step's decimals; the title under them.
  const QRectF area = plotArea();
  showTickLabels(time_labels_, tickValues(t0_, t1_, time_step_), stepDecimals(time_step_),
                 [&](QGraphicsSimpleTextItem* label, double t) {
                   label->setPos(toChart(t, 0).x() - label->boundingRect().width() / 2,
                                 area.bottom() + kLabelGap);
                 });
  const QRectF t = time_title_->boundingRect();
  time_title_->setPos(area.center().x() - t.width() / 2,
                      area.bottom() + kLabelGap + QFontMetricsF(label_font_).height());
  placeGrid();
}

void QtChartsTimePlot::placeGrid() {
  std::vector<double> xs, ys;
  for (const double t : tickValues(t0_, t1_, time_step_)) xs.push_back(toChart(t, 0).x());
  for (const double v : tickValues(v0_, v1_, value_step_)) ys.push_back(toChart(0, v).y());
  grid_->setLines(plotArea(), std::move(xs), std::move(ys));
}

void QtChartsTimePlot::updateMargins() {
  // Room under the plot area for the time labels, and for the title where it is shown.
  double bottom = kMargin + kLabelGap + QFontMetricsF(label_font_).height();
  if (time_title_->isVisible()) bottom += time_title_->boundingRect().height();
  chart_->setMargins(QMargins(kLeftInset, kMargin, static_cast<int>(kRightInset),
                              static_cast<int>(std::ceil(bottom))));
}

void QtChartsTimePlot::setTimeTitleVisible(bool visible) {
  time_title_->setVisible(visible);
  updateMargins();
}

void QtChartsTimePlot::relayout() {
  // The legend sits in the right margin, beside the plot area: it never covers data, and
  // its width does not change the plot area's (all plots keep the same time scale).
  const QRectF area = plotArea();
  chart_->legend()->setGeometry(
      QRectF(area.right() + 8, area.top(), kRightInset - 10, std::min(area.height(), 70.0)));
  chart_->legend()->update();
  mapLines();
  placeValueLabels();
  placeTimeLabels();
  placeOverlays();
}

void QtChartsTimePlot::setShadedIntervals(const std::vector<TimeInterval>& intervals) {
  if (intervals == intervals_) return;
  intervals_ = intervals;
  placeOverlays();
}

void QtChartsTimePlot::placeOverlays() {
  const QRectF area = plotArea();
  std::size_t used = 0;
  for (const TimeInterval& iv : intervals_) {
    double x0 = std::max(area.left(), toChart(iv.begin, 0).x());
    double x1 = std::min(area.right(), toChart(iv.end, 0).x());
    if (x1 < area.left() || x0 > area.right()) continue;
    if (x1 - x0 < 1.0) x1 = x0 + 1.0;  // a gap shorter than a pixel is still marked
    if (used == bands_.size()) {
      auto* band = new QGraphicsRectItem(chart_);
      band->setBrush(QColor(110, 110, 110, 60));
      band->setPen(Qt::NoPen);
      band->setZValue(kBandZ);
      band->setToolTip(tr("No fresh sensor data: the link was lost (nothing measured here)"));
      auto* label = new QGraphicsSimpleTextItem(tr("no data"), band);
      label->setBrush(QColor(80, 80, 80));
      QFont small = chart_->font();
      small.setPointSizeF(small.pointSizeF() * 0.85);
      label->setFont(small);
      bands_.push_back(band);
    }
    QGraphicsRectItem* band = bands_[used++];
    band->setRect(QRectF(x0, area.top(), x1 - x0, area.height()));
    band->show();
    // Named where it is wide enough to hold the words.
    auto* label = static_cast<QGraphicsSimpleTextItem*>(band->childItems().front());
    const QRectF text = label->boundingRect();
    label->setPos(x0 + (x1 - x0 - text.width()) / 2, area.bottom() - text.height() - 2);
    label->setVisible(x1 - x0 > text.width() + 6);
  }
  for (std::size_t k = used; k < bands_.size(); ++k) bands_[k]->hide();
  placeCursor();
}

void QtChartsTimePlot::showCursor(double t, const QStringList& series_values) {
  cursor_on_ = true;
  cursor_t_ = t;
  cursor_values_ = series_values;
  placeCursor();
}

void QtChartsTimePlot::hideCursor() {
  cursor_on_ = false;
  cursor_line_->hide();
  cursor_box_->hide();
}

void QtChartsTimePlot::placeCursor() {
  const QRectF area = plotArea();
  const double x = toChart(cursor_t_, 0).x();
  if (!cursor_on_ || x < area.left() || x > area.right()) {
    cursor_line_->hide();
    cursor_box_->hide();
    return;
  }
  cursor_line_->setLine(x, area.top(), x, area.bottom());
  cursor_line_->show();
  const int decimals = std::min(4, stepDecimals(time_step_) + 2);
  QString html = QStringLiteral("<b>t = %1 s</b>").arg(cursor_t_, 0, 'f', decimals);
  for (int s = 0; s < static_cast<int>(series_.size()) && s < cursor_values_.size(); ++s) {
    if (!series_[s].visible) continue;
    const bool dashed = series_[s].pen.style() != Qt::SolidLine;
    html += QStringLiteral("<br><span style='color:%1'>%2</span> %3 %4")
                .arg(series_[s].pen.color().name(),
                     dashed ? QStringLiteral("╍╍") : QStringLiteral("━━"),
                     series_[s].name.toHtmlEscaped(), cursor_values_[s].toHtmlEscaped());
  }
  cursor_text_->setHtml(html);
  const QRectF text = cursor_text_->boundingRect();
  double left = x + 8;
  if (left + text.width() > area.right()) left = x - 8 - text.width();
  cursor_box_->setRect(QRectF(0, 0, text.width(), text.height()));
  cursor_box_->setPos(std::max(area.left(), left), area.top() + 4);
  cursor_box_->show();
}

QStringList QtChartsTimePlot::tickLabels(Qt::Orientation axis) const {
  // Vertical: bottom to top; horizontal: left to right (the order they are placed in).
  QStringList out;
  for (const QGraphicsSimpleTextItem* label : axis == Qt::Vertical ? value_labels_ : time_labels_)
    if (label->isVisible()) out << label->text();
  return out;
}

}  // namespace

std::unique_ptr<TimePlot> makeTimePlot(const QString& title, const QString& value_label) {
  return std::make_unique<QtChartsTimePlot>(title, value_label);
}

}  // namespace cranelab::ui
