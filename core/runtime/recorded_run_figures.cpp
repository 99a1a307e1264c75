#include "runtime/recorded_run_figures.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace cranelab {
namespace {

Sample toSample(const TelemetrySample& t) {
  Sample s;
  s.t = t.t_s;
  s.x = CraneState{t.q, t.qd};
  s.force = t.force;
  s.duty = t.duty;
  s.diagnostics = t.diagnostics;
  s.reference.position = t.reference;
  s.reference.velocity = t.reference_velocity;
  return s;
}

}  // namespace

RecordedFigures recordedFigures(std::span<const TelemetrySample> samples, double from_t_s,
                                double to_t_s) {
  RecordedFigures r;
  const auto first = std::lower_bound(samples.begin(), samples.end(), from_t_s,
                                      [](const TelemetrySample& s, double t) { return s.t_s < t; });
  const auto last = std::upper_bound(first, samples.end(), to_t_s,
                                     [](double t, const TelemetrySample& s) { return t < s.t_s; });
  r.rows = static_cast<std::size_t>(last - first);
  if (r.rows < 2) {
    r.why = "fewer than two rows in the window";
    return r;
  }
  std::vector<Sample> window;
  window.reserve(r.rows);
  for (auto it = first; it != last; ++it) {
    window.push_back(toSample(*it));
    r.held_rows = r.held_rows || !it->fresh;
  }
  r.start = actuated(first->q);
  r.target = (last - 1)->reference;
  r.from_t_s = first->t_s;
  r.to_t_s = (last - 1)->t_s;
  if (!r.target.allFinite()) {
    r.why = "the file has no reference (x_ref, theta_ref) nor a side file naming the set-point";
    return r;
  }
  r.figures = figuresOf(window, r.start, r.target);
  r.figures.completed = true;
  r.valid = true;
  return r;
}

}  // namespace cranelab
