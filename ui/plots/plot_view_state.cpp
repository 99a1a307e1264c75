#include "plots/plot_view_state.h"

#include <algorithm>
#include <cmath>

namespace cranelab::ui {

PlotViewState::PlotViewState(int plots)
    : fit_(plots, true),
      held_values_(plots),
      fit_before_pause_(plots, true),
      values_before_pause_(plots),
      shown_values_(plots) {}

bool PlotViewState::autoRange() const {
  return follow_ && std::all_of(fit_.begin(), fit_.end(), [](bool f) { return f; });
}

TimeInterval PlotViewState::timeRange(double latest, double window_s) const {
  if (!follow_) return held_time_;
  // Before a window's worth of data, the window starts at 0 and fills from the left.
  const double end = std::max(paused_ ? paused_at_ : latest, window_s);
  return {end - window_s, end};
}

void PlotViewState::setShown(const TimeInterval& time, const std::vector<ValueRange>& values) {
  shown_time_ = time;
  shown_values_ = values;
}

void PlotViewState::pause(double latest) {
  if (paused_) return;
  paused_ = true;
  paused_at_ = latest;
  fit_before_pause_ = fit_;
  values_before_pause_ = held_values_;
}

void PlotViewState::resume() {
  if (!paused_) return;
  paused_ = false;
  follow_ = true;  // back to the live window, whatever zoom the pause was used for
  fit_ = fit_before_pause_;
  held_values_ = values_before_pause_;
}

void PlotViewState::autoRangeAll() {
  follow_ = true;
  std::fill(fit_.begin(), fit_.end(), true);
}

void PlotViewState::holdAll() {
  holdTime(shown_time_);
  for (std::size_t p = 0; p < fit_.size(); ++p) {
    fit_[p] = false;
    held_values_[p] = shown_values_[p];
  }
}

void PlotViewState::holdTime(const TimeInterval& t) {
  const double centre = 0.5 * (t.begin + t.end);
  const double span = std::clamp(t.span(), kMinSpan, kMaxSpan);
  follow_ = false;
  held_time_ = {centre - 0.5 * span, centre + 0.5 * span};
}

void PlotViewState::zoomToRect(int plot, const TimeInterval& time, const ValueRange* values) {
  holdTime(time);
  if (values && values->high > values->low) {
    fit_[plot] = false;
    held_values_[plot] = *values;
  }
}

void PlotViewState::zoomTime(double anchor, double factor) {
  if (!(factor > 0.0)) return;
  const TimeInterval t = follow_ ? shown_time_ : held_time_;  // wheel events between frames add up
  holdTime({anchor - (anchor - t.begin) * factor, anchor + (t.end - anchor) * factor});
}

void PlotViewState::zoomValue(int plot, double anchor, double factor) {
  if (!(factor > 0.0)) return;
  const ValueRange v = fit_[plot] ? shown_values_[plot] : held_values_[plot];
  ValueRange z{anchor - (anchor - v.low) * factor, anchor + (v.high - anchor) * factor};
  if (!(z.high - z.low > 1e-12 * std::max(1.0, std::abs(anchor)))) return;
  fit_[plot] = false;
  held_values_[plot] = z;
}

void PlotViewState::panTime(double dt) {
  const TimeInterval base = follow_ ? shown_time_ : held_time_;
  holdTime({base.begin + dt, base.end + dt});
}

}  // namespace cranelab::ui
