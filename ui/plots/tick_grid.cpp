#include "plots/tick_grid.h"

#include <cmath>

#include <QLineF>
#include <QPainter>
#include <QVector>

namespace cranelab::ui {

TickGrid::TickGrid(QGraphicsItem* parent, const QPen& grid_pen, const QPen& axis_pen)
    : QGraphicsItem(parent), grid_pen_(grid_pen), axis_pen_(axis_pen) {
  // Qt Charts' grid sits at z 2 and its axes at 3 (ChartPresenter): under the lines (4).
  setZValue(2.0);
}

void TickGrid::setLines(const QRectF& plot_area, std::vector<double> xs, std::vector<double> ys) {
  if (plot_area == area_ && xs == xs_ && ys == ys_) return;
  if (plot_area != area_) prepareGeometryChange();
  area_ = plot_area;
  xs_ = std::move(xs);
  ys_ = std::move(ys);
  update();
}

void TickGrid::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  if (area_.isEmpty()) return;
  QVector<QLineF> lines;
  lines.reserve(static_cast<qsizetype>(xs_.size() + ys_.size()));
  for (const double x : xs_) lines.append(QLineF(x, area_.top(), x, area_.bottom()));
  for (const double y : ys_) lines.append(QLineF(area_.left(), y, area_.right(), y));
  painter->save();
  painter->setRenderHint(QPainter::Antialiasing, false);
  painter->setPen(grid_pen_);
  painter->drawLines(lines);
  painter->setPen(axis_pen_);
  painter->drawLine(area_.bottomLeft(), area_.topLeft());
  painter->drawLine(area_.bottomLeft(), area_.bottomRight());
  painter->restore();
}

std::vector<double> tickValues(double low, double high, double step, int max_ticks) {
  std::vector<double> ticks;
  if (!(step > 0.0) || !(high >= low) || (high - low) / step > max_ticks) return ticks;
  for (double k = std::ceil(low / step); k * step <= high; k += 1.0)
    ticks.push_back(k == 0.0 ? 0.0 : k * step);  // never -0
  return ticks;
}

}  // namespace cranelab::ui
