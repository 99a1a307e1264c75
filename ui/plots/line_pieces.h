#pragma once
// Splits a polyline at its gap markers (points with a NaN value) into the pieces a
// line-drawing library can draw: a chart line series joins every point it is given, so a
// gap must become the end of one series and the start of the next.
#include <vector>

#include <QPointF>
#include <QVector>

namespace cranelab::ui {

/// The runs of `points` between gap markers, in time order, at most `max_pieces` of them.
/// With more (a link that flaps faster than the plot can show), the shortest runs are
/// left out: showing less is safe, joining across a gap is not.
std::vector<QVector<QPointF>> splitAtGaps(const QVector<QPointF>& points, int max_pieces);

}  // namespace cranelab::ui
