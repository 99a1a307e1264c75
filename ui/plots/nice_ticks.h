#pragma once
// Round axis ticks: steps of 1, 2 or 5 x 10^k, labels with exactly the decimals the step
// needs (so two ticks never print alike), and auto-ranges that end on a tick and never
// collapse to a sliver for a flat signal.
namespace cranelab::ui {

/// The smallest step of 1, 2 or 5 x 10^k that divides `span` into at most `max_intervals`.
double niceStep(double span, int max_intervals);
/// Decimals that print every multiple of `step` exactly (0.5 -> 1, 20 -> 0).
int stepDecimals(double step);

struct NiceRange {
  double low = 0, high = 1, step = 0.5;
};
/// The value range auto-range shows for data in [low, high]: at least `min_span` wide
/// (a flat signal is centred in it), a small margin, both ends on multiples of the step.
/// No data (low > high): [-min_span/2, min_span/2].
NiceRange niceAutoRange(double low, double high, double min_span, int max_intervals);

}  // namespace cranelab::ui
