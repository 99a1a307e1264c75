#pragma once
// Decimation for live plots (PlotJuggler / oscilloscope style): a window of N samples
// is reduced to at most two points per pixel column, the column's minimum and maximum
// in the order they occurred, so every spike stays visible and the chart draws
// ~2 x width points instead of 30 000.
#include <QPointF>
#include <QVector>

namespace cranelab::ui {

/// Samples (t ascending) in [t_begin, t_end] reduced to <= 2 points per column.
/// `t` and `v` have equal length. Non-finite values are skipped.
QVector<QPointF> decimateMinMax(const double* t, const double* v, int n, double t_begin,
                                double t_end, int columns);

}  // namespace cranelab::ui
