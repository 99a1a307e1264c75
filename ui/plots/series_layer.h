#pragma once
// The lines of a time plot, drawn by one graphics item over the chart's plot area instead of
// by Qt Charts' line series.
//
// Why: a QLineSeries rebuilds, on every change of its points or of the axes' ranges, a
// stroked outline of its whole line (QPainterPathStroker with miter joins, for mouse
// hit-testing we never use) and strokes a 1.5 px pen through QStroker: per series and frame
// ~2 ms + ~5 ms for 2 400 points, an atan2 per vertex. The live plots change both every
// frame. On screen this layer maps the points through the painter's transform and draws them
// with a cosmetic 1 px antialiased pen, twice 0.7 px apart, which looks like the 1.5 px line
// (smoother) at a tenth of the cost. Into a vector file (SVG, PDF) or a scaled image (a PNG
// export at 2x, a high-DPI screen) it draws each piece once with the series' own pen, as Qt
// Charts did.
#include <vector>

#include <QGraphicsItem>
#include <QPen>
#include <QPointF>
#include <QRectF>
#include <QVector>

namespace cranelab::ui {

class SeriesLayer final : public QGraphicsItem {
 public:
  explicit SeriesLayer(QGraphicsItem* parent);

  /// A new series drawn in `pen`'s colour and dash pattern (its width is the look to match);
  /// returns its index. Drawn in the order added.
  int addSeries(const QPen& pen);
  void setSeriesVisible(int series, bool visible);
  /// The series' line pieces in data coordinates (t, value), each drawn as one polyline.
  void setPieces(int series, std::vector<QVector<QPointF>> pieces);
  /// Number of non-empty pieces of the series.
  int pieceCount(int series) const;
  /// Where the data go: the plot area (item coordinates) shows t in [t0, t1] and values in
  /// [v0, v1] (v1 at the top).
  void setMapping(const QRectF& plot_area, double t0, double t1, double v0, double v1);

  QRectF boundingRect() const override { return area_; }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  struct Series {
    QPen pen;         ///< the series' own (vector output)
    QPen screen_pen;  ///< cosmetic, 1 px, the series' colour and dashes
    bool visible = true;
    std::vector<QVector<QPointF>> pieces;
  };
  std::vector<Series> series_;
  QRectF area_;
  double t0_ = 0, t1_ = 1, v0_ = 0, v1_ = 1;
};

}  // namespace cranelab::ui
