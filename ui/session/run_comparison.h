#pragma once
// The comparison of replayed runs (docs/gui.md, "Comparing runs"): every run lined up at one
// alignment (the first rows, the experiment's start or one step's start, chosen from the
// first run's events), and measured over the response that follows it: from the alignment
// to the next move's start, or the run's end. A run without that event is lined up at its
// first rows and says so. The table has one column per run; the columns after the chosen
// baseline's also hold the difference to it. Qt-free: the Runs panel shows it, the metrics
// CSV and the comparison exports write it.
#include <string>
#include <vector>

#include "analysis/run_events.h"
#include "runtime/recorded_run_figures.h"
#include "session/recording_source.h"

namespace cranelab::ui {

struct ComparedRun {
  std::string title;
  double align_t_s = 0.0;     ///< the alignment's time in this run's clock
  bool has_alignment = true;  ///< false: the run lacks the event; lined up at its first rows
  RecordedFigures figures;    ///< from align_t_s to the next move's start (or the end)
};

/// One measured quantity of the table, in the unit it is shown in.
struct ComparisonMetric {
  const char* name;  ///< "rise x"; SSE = steady-state error (mean |e| over the last second)
  const char* unit;  ///< "s"
  double (*value)(const RecordedFigures&);
};

/// The table's rows, in order.
const std::vector<ComparisonMetric>& comparisonMetrics();

/// Lines up and measures `run` at `a`.
ComparedRun compareRun(const ReplayRun& run, const Alignment& a);

struct ComparisonTable {
  Alignment alignment;
  int baseline = 0;  ///< the column the differences are taken against
  std::vector<ComparedRun> runs;

  /// The shift that draws run k over run 0 on run 0's clock (run 0's alignment - run k's).
  double shiftOf(int k) const { return runs[0].align_t_s - runs[k].align_t_s; }
  /// Metric m of run k, NaN where it is not defined (a window without a reference, a
  /// move below the minimum for rise and overshoot, a swing still above the threshold).
  double value(int m, int k) const;
  /// value(m, k) - value(m, baseline).
  double difference(int m, int k) const { return value(m, k) - value(m, baseline); }
  /// The cell's text: "2.741", "2.741 (-0.081)" beside the baseline, "—" for NaN.
  std::string cellText(int m, int k) const;
  /// The metrics as CSV: `metric,unit,<run 1>,...`, then `<run k> - <baseline>` columns;
  /// a header comment line names the alignment and the baseline. Empty cells for NaN.
  std::string csv() const;
};

ComparisonTable compareRuns(const std::vector<const ReplayRun*>& runs, const Alignment& a,
                            int baseline);

}  // namespace cranelab::ui
