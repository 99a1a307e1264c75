#pragma once
// The grid of a time plot and its frame (the left and bottom axis lines), drawn by one
// graphics item. Qt Charts draws each grid line, tick mark and axis line as an item of its
// own and lays out every label as a rich-text document; a live plot moves all of them every
// frame (perf: 12 % of the GUI thread for the four plots). Here one drawLines call draws them.
#include <vector>

#include <QGraphicsItem>
#include <QPen>
#include <QRectF>

namespace cranelab::ui {

class TickGrid final : public QGraphicsItem {
 public:
  TickGrid(QGraphicsItem* parent, const QPen& grid_pen, const QPen& axis_pen);

  /// The plot area (item coordinates) and the item positions of its grid lines: `xs` vertical
  /// lines, `ys` horizontal ones.
  void setLines(const QRectF& plot_area, std::vector<double> xs, std::vector<double> ys);

  QRectF boundingRect() const override { return area_.adjusted(-1, -1, 1, 1); }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  QPen grid_pen_, axis_pen_;
  QRectF area_;
  std::vector<double> xs_, ys_;
};

/// The multiples of `step` in [low, high] (none for a step that is not positive, or one that
/// would give more than `max_ticks`).
std::vector<double> tickValues(double low, double high, double step, int max_ticks = 50);

}  // namespace cranelab::ui
