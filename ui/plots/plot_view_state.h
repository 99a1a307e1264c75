#pragma once
// What the plots show, decided in one place so that the four plots share one time axis.
//
// The time axis either follows (the rolling window ending at the newest sample, or at the
// pause) or is held where a zoom or pan put it. Each value axis either fits its data or is
// held. "Auto-range" is: time follows and every value axis fits. Only an explicit zoom or
// pan gesture holds an axis; a click does nothing. Pause freezes the following window
// where it is and remembers the value axes; resume returns to the live window with the
// value axes as they were before the pause.
#include <vector>

#include "plots/time_interval.h"

namespace cranelab::ui {

struct ValueRange {
  double low = -1.0, high = 1.0;
};

class PlotViewState {
 public:
  explicit PlotViewState(int plots);

  bool paused() const { return paused_; }
  bool followsTime() const { return follow_; }
  bool fits(int plot) const { return fit_[plot]; }
  /// Time follows and every value axis fits.
  bool autoRange() const;
  const ValueRange& heldValues(int plot) const { return held_values_[plot]; }

  /// The time range to show now, for the newest sample time and the window length.
  TimeInterval timeRange(double latest, double window_s) const;
  /// What was drawn last: the starting point of the next gesture.
  void setShown(const TimeInterval& time, const std::vector<ValueRange>& values);

  void pause(double latest);
  void resume();
  /// Auto-range on: follow the time, fit every value axis.
  void autoRangeAll();
  /// Auto-range off by hand: hold every axis where it is now.
  void holdAll();
  /// A new window length: the time axis follows again (the value axes stay as they are).
  void followTime() { follow_ = true; }

  // Gestures. Each holds the time axis (all plots) and, where it says so, one value axis.
  void zoomToRect(int plot, const TimeInterval& time, const ValueRange* values);
  void zoomTime(double anchor, double factor);
  void zoomValue(int plot, double anchor, double factor);
  void panTime(double dt);

  /// Limits of a held time range: 1 ms to 48 h wide.
  static constexpr double kMinSpan = 1e-3, kMaxSpan = 48 * 3600.0;

 private:
  void holdTime(const TimeInterval& t);

  bool paused_ = false;
  double paused_at_ = 0.0;
  bool follow_ = true;
  TimeInterval held_time_;
  std::vector<bool> fit_;
  std::vector<ValueRange> held_values_;
  // The value axes as they were when pause was pressed.
  std::vector<bool> fit_before_pause_;
  std::vector<ValueRange> values_before_pause_;
  // What was drawn last.
  TimeInterval shown_time_{0.0, 1.0};
  std::vector<ValueRange> shown_values_;
};

}  // namespace cranelab::ui
