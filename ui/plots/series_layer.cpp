#include "plots/series_layer.h"

#include <algorithm>

#include <QPaintEngine>
#include <QPainter>
#include <QPolygonF>
#include <QTransform>

namespace cranelab::ui {
namespace {

// The second pass's offset (px): two antialiased 1 px lines this far apart read as one line
// of ~1.5 px, the width the plots had when Qt Charts drew them.
constexpr double kSecondPassOffset = 0.7;

}  // namespace

SeriesLayer::SeriesLayer(QGraphicsItem* parent) : QGraphicsItem(parent) {
  // Qt Charts draws its series at z 4, under the legend (5): the lines take their place.
  setZValue(4.0);
  setFlag(QGraphicsItem::ItemClipsToShape, false);
}

int SeriesLayer::addSeries(const QPen& pen) {
  Series s;
  s.pen = pen;
  s.screen_pen = QPen(pen.color(), 1.0);
  s.screen_pen.setCosmetic(true);
  s.screen_pen.setCapStyle(Qt::FlatCap);
  if (pen.style() != Qt::SolidLine) {
    // A dash pattern is in units of the pen's width: keep the dashes' length in pixels.
    QVector<qreal> dashes = pen.dashPattern();
    for (qreal& d : dashes) d *= pen.widthF();
    s.screen_pen.setDashPattern(dashes);
  }
  series_.push_back(std::move(s));
  update();
  return static_cast<int>(series_.size()) - 1;
}

void SeriesLayer::setSeriesVisible(int series, bool visible) {
  if (series_[series].visible == visible) return;
  series_[series].visible = visible;
  update();
}

void SeriesLayer::setPieces(int series, std::vector<QVector<QPointF>> pieces) {
  series_[series].pieces = std::move(pieces);
  update();
}

int SeriesLayer::pieceCount(int series) const {
  const auto& pieces = series_[series].pieces;
  return static_cast<int>(std::count_if(pieces.begin(), pieces.end(),
                                        [](const QVector<QPointF>& p) { return !p.isEmpty(); }));
}

void SeriesLayer::setMapping(const QRectF& plot_area, double t0, double t1, double v0, double v1) {
  if (plot_area == area_ && t0 == t0_ && t1 == t1_ && v0 == v0_ && v1 == v1_) return;
  if (plot_area != area_) prepareGeometryChange();
  area_ = plot_area;
  t0_ = t0;
  t1_ = t1;
  v0_ = v0;
  v1_ = v1;
  update();
}

void SeriesLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  if (area_.isEmpty() || !(t1_ > t0_) || !(v1_ > v0_)) return;
  painter->save();
  painter->setClipRect(area_);
  painter->setRenderHint(QPainter::Antialiasing, true);
  // Data to item coordinates; the pens are cosmetic, so the scaling leaves their width alone.
  const double sx = area_.width() / (t1_ - t0_);
  const double sy = -area_.height() / (v1_ - v0_);
  const QTransform data(sx, 0, 0, sy, area_.left() - t0_ * sx, area_.top() - v1_ * sy);
  // The fast look only where a pixel is a pixel: a vector file, or an image drawn scaled (an
  // export at 2x, a high-DPI screen), gets the series' own pen, which scales with it.
  const QPaintEngine* engine = painter->paintEngine();
  const QTransform device = painter->deviceTransform();
  const bool to_screen = engine != nullptr && engine->type() == QPaintEngine::Raster &&
                         device.isAffine() && device.m11() == 1.0 && device.m22() == 1.0 &&
                         device.m12() == 0.0 && device.m21() == 0.0;
  const QTransform base = painter->transform();
  for (const Series& s : series_) {
    if (!s.visible) continue;
    if (!to_screen) {  // a vector file: one stroke per piece, in item coordinates
      painter->setPen(s.pen);
      for (const QVector<QPointF>& piece : s.pieces)
        if (piece.size() >= 2) painter->drawPolyline(data.map(QPolygonF(piece)));
      continue;
    }
    painter->setPen(s.screen_pen);
    for (const double dy : {0.0, kSecondPassOffset}) {
      painter->setTransform(data * QTransform::fromTranslate(0, dy) * base);
      for (const QVector<QPointF>& piece : s.pieces)
        if (piece.size() >= 2) painter->drawPolyline(piece.constData(), piece.size());
    }
  }
  painter->restore();
}

}  // namespace cranelab::ui
