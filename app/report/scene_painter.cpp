#include "report/scene_painter.h"

#include <cmath>

#include <QBuffer>
#include <QFont>
#include <QFontMetricsF>
#include <QImage>
#include <QPainter>
#include <QPolygonF>

namespace cranelab::report {
namespace {
QColor colour(Rgb c) {
  return QColor(c.r, c.g, c.b);
}

void drawLine(QPainter& p, const SceneLine& l) {
  QPen pen(colour(l.colour), l.width, Qt::SolidLine, Qt::FlatCap, Qt::RoundJoin);
  if (l.dashed) pen.setDashPattern({6.0 / l.width, 4.0 / l.width});  // in pen widths
  p.setPen(pen);
  QPolygonF polygon;
  polygon.reserve(static_cast<qsizetype>(l.points.size()));
  for (const Point& pt : l.points) polygon << QPointF(pt.x, pt.y);
  p.drawPolyline(polygon);
}

void drawText(QPainter& p, const SceneText& t) {
  QFont font(QStringLiteral("DejaVu Sans"));
  font.setPixelSize(static_cast<int>(std::lround(t.size)));
  font.setBold(t.bold);
  p.setFont(font);
  const QString text = QString::fromStdString(t.text);
  const double w = QFontMetricsF(font).horizontalAdvance(text);
  const double dx = t.anchor == SceneText::Anchor::kStart    ? 0.0
                    : t.anchor == SceneText::Anchor::kMiddle ? -0.5 * w
                                                             : -w;
  p.save();
  p.translate(t.at.x, t.at.y);
  if (t.vertical) p.rotate(-90.0);
  p.drawText(QPointF(dx, 0.0), text);
  p.restore();
}
}  // namespace

void paintScene(QPainter& p, const Scene& s) {
  p.setRenderHint(QPainter::Antialiasing);
  p.setRenderHint(QPainter::TextAntialiasing);
  p.fillRect(QRectF(0, 0, s.width, s.height), Qt::white);
  for (const SceneLine& l : s.grid) drawLine(p, l);
  p.setPen(QPen(colour(s.ink), 1.0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(QRectF(QPointF(s.frame_top_left.x, s.frame_top_left.y),
                    QPointF(s.frame_bottom_right.x, s.frame_bottom_right.y)));
  for (const SceneLine& l : s.lines) drawLine(p, l);
  p.setPen(colour(s.ink));
  for (const SceneText& t : s.texts) drawText(p, t);
}

QByteArray pngOf(const Scene& s, double scale) {
  QImage image(static_cast<int>(std::lround(s.width * scale)),
               static_cast<int>(std::lround(s.height * scale)), QImage::Format_RGB32);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    painter.scale(scale, scale);
    paintScene(painter, s);
  }
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) return {};
  return bytes;
}

}  // namespace cranelab::report
