#pragma once
// Reads the plot history for one frame: min/max per pixel column (PlotJuggler /
// oscilloscope style, so every spike stays visible) from the levels a plan names, and
// the stretches without fresh samples. A frame reads at most a few entries per column
// and series, whatever the window's length.
#include <vector>

#include <QPointF>
#include <QVector>

#include "plots/signal_history.h"
#include "plots/time_interval.h"

namespace cranelab::ui {

/// Channel c over [t_begin, t_end] in `columns` pixel columns: per column its minimum and
/// maximum in the order they occurred. A point with a NaN value marks a gap (a measured
/// channel without fresh samples there): no line may join its neighbours, and the held
/// values are not in the output at all. One entry before t_begin and one after t_end are
/// included so that the line reaches the plot's edges.
QVector<QPointF> decimateHistory(const SignalHistory& history, const std::vector<LevelSpan>& plan,
                                 Channel c, double t_begin, double t_end, int columns);

/// The stretches of [t_begin, t_end] whose samples are not fresh, merged, in time order.
std::vector<TimeInterval> staleIntervals(const SignalHistory& history,
                                         const std::vector<LevelSpan>& plan, double t_begin,
                                         double t_end);

}  // namespace cranelab::ui
