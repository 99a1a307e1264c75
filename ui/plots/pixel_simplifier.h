#pragma once
// Removes the points of a polyline that the eye cannot see: after min/max decimation a
// smooth or flat signal still has ~2 points per pixel column, and Qt Charts strokes
// every one of them (the series' hit-test shape is built with QPainterPathStroker on each
// update, one atan2 per vertex). Ramer-Douglas-Peucker in pixel units drops each point
// that lies within `tolerance_px` of the chord between the points kept around it, so a
// set-point line becomes a handful of points and a noisy signal keeps its envelope.
#include <QPointF>
#include <QVector>

namespace cranelab::ui {

struct PixelScale {
  double px_per_x = 1.0;  ///< plot width in pixels / time span shown
  double px_per_y = 1.0;  ///< plot height in pixels / value span shown
};

/// The polyline with every point removed whose removal moves the drawn line by at most
/// `tolerance_px` pixels. The first and last points are always kept; order is kept.
/// Gap markers (a NaN value) are kept, and the pieces between them simplified apart.
QVector<QPointF> simplifyForPixels(const QVector<QPointF>& points, PixelScale scale,
                                   double tolerance_px = 0.25);

}  // namespace cranelab::ui
