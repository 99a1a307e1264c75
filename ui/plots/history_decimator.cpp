#include "plots/history_decimator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cranelab::ui {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The extremes of one pixel column and when they occurred.
struct Column {
  int index = 0;
  bool any = false;
  double t_low = 0, t_high = 0, low = 0, high = 0;

  void add(double tl, double lo, double th, double hi) {
    if (!any || lo < low) low = lo, t_low = tl;
    if (!any || hi > high) high = hi, t_high = th;
    any = true;
  }
  void flushTo(QVector<QPointF>* out) {
    if (!any) return;
    const bool low_first = t_low <= t_high;
    out->append(low_first ? QPointF(t_low, low) : QPointF(t_high, high));
    if (low != high || t_low != t_high)
      out->append(low_first ? QPointF(t_high, high) : QPointF(t_low, low));
    any = false;
  }
};

/// Calls f(level, i, is_beyond_end) for the plan's entries in time order: those in the
/// spans, plus one before t_begin and one after t_end when `neighbours`.
template <typename F>
void forEachEntry(const SignalHistory& history, const std::vector<LevelSpan>& plan, double t_end,
                  bool neighbours, F&& f) {
  for (std::size_t s = 0; s < plan.size(); ++s) {
    const HistoryLevel& level = history.level(plan[s].level);
    const bool last = s + 1 == plan.size();
    int i = level.lowerBound(plan[s].from);
    if (neighbours && s == 0 && i > 0) --i;
    for (; i < level.size(); ++i) {
      const double t = level.time(i);
      if (!last && t >= plan[s].to) break;
      const bool beyond = last && t > t_end;
      if (beyond && !neighbours) break;
      f(level, i);
      if (beyond) break;
    }
  }
}

}  // namespace

QVector<QPointF> decimateHistory(const SignalHistory& history, const std::vector<LevelSpan>& plan,
                                 Channel c, double t_begin, double t_end, int columns) {
  QVector<QPointF> out;
  if (plan.empty() || columns <= 0 || !(t_end > t_begin)) return out;
  out.reserve(2 * columns + 8);
  const double per_column = (t_end - t_begin) / columns;
  const bool measured = channelInfo(c).measured;
  Column column;
  const double latest = history.latestTime();
  forEachEntry(history, plan, t_end, true, [&](const HistoryLevel& level, int i) {
    const double t = level.time(i);
    if (measured && level.stale(i)) {
      column.flushTo(&out);
      if (!out.isEmpty() && !std::isnan(out.back().y())) out.append(QPointF(t, kNaN));
      return;
    }
    const double lo = level.low(c, i), hi = level.high(c, i);
    if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) return;  // nothing valid
    const int index = t < t_begin ? -1
                      : t > t_end
                          ? columns
                          : std::min(columns - 1, static_cast<int>((t - t_begin) / per_column));
    if (column.any && index != column.index) column.flushTo(&out);
    column.index = index;
    // A bucket's extremes at its two ends, in the order they came; a sample's at its time.
    const double end = std::min(level.endTime(i), latest);
    const bool low_first = level.lowFirst(c, i);
    column.add(low_first ? t : end, lo, low_first ? end : t, hi);
  });
  column.flushTo(&out);
  return out;
}

std::vector<TimeInterval> staleIntervals(const SignalHistory& history,
                                         const std::vector<LevelSpan>& plan, double t_begin,
                                         double t_end) {
  std::vector<TimeInterval> out;
  bool open = false;
  TimeInterval run;
  const auto close = [&] {
    run.begin = std::max(run.begin, t_begin);
    run.end = std::min(run.end, t_end);
    if (run.end < run.begin) run.end = run.begin;
    if (!out.empty() && run.begin <= out.back().end)
      out.back().end = std::max(out.back().end, run.end);
    else
      out.push_back(run);
    open = false;
  };
  forEachEntry(history, plan, t_end, false, [&](const HistoryLevel& level, int i) {
    const double t = level.time(i);
    if (level.stale(i)) {
      if (!open) run.begin = t, open = true;
      run.end = t + level.bucketSeconds();
    } else if (open) {
      run.end = t;  // up to the first fresh sample: nothing was measured in between
      close();
    }
  });
  if (open) close();
  return out;
}

}  // namespace cranelab::ui
