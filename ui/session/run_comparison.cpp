#include "session/run_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "units.h"

namespace cranelab::ui {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double degrees(double rad) {
  return units::degrees(rad);
}

/// The figure's value, NaN where the window could not be measured.
template <typename F>
double when(const RecordedFigures& f, F&& get) {
  return f.valid ? get(f.figures) : kNaN;
}

std::string number(double v) {
  if (std::isnan(v)) return "—";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

std::string csvCell(double v) {
  if (std::isnan(v)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

/// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csvText(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

const std::vector<ComparisonMetric>& comparisonMetrics() {
  using F = const RecordedFigures&;
  static const std::vector<ComparisonMetric> metrics{
      {"rise x", "s", [](F f) { return when(f, [](auto& r) { return r.move.x.rise_time_s; }); }},
      {"rise θ", "s",
       [](F f) { return when(f, [](auto& r) { return r.move.theta.rise_time_s; }); }},
      {"overshoot x", "%",
       [](F f) { return when(f, [](auto& r) { return r.move.x.overshoot_percent; }); }},
      {"overshoot θ", "%",
       [](F f) { return when(f, [](auto& r) { return r.move.theta.overshoot_percent; }); }},
      {"SSE x", "mm",
       [](F f) { return when(f, [](auto& r) { return 1e3 * r.move.x.steady_state_error; }); }},
      {"SSE θ", "°",
       [](F f) {
         return when(f, [](auto& r) { return degrees(r.move.theta.steady_state_error); });
       }},
      {"peak |F_x|", "N",
       [](F f) { return when(f, [](auto& r) { return r.move.x.peak_effort; }); }},
      {"peak |F_θ|", "N·m",
       [](F f) { return when(f, [](auto& r) { return r.move.theta.peak_effort; }); }},
      {"α settle", "s",
       [](F f) { return when(f, [](auto& r) { return r.move.alpha_settle_time_s; }); }},
      {"β settle", "s",
       [](F f) { return when(f, [](auto& r) { return r.move.beta_settle_time_s; }); }},
      {"max swing", "°",
       [](F f) { return when(f, [](auto& r) { return degrees(r.max_swing_rad); }); }},
      {"swing, last 5 s", "°",
       [](F f) { return when(f, [](auto& r) { return degrees(r.settled_swing_rad); }); }},
      {"∫F_x² dt", "N²·s", [](F f) { return when(f, [](auto& r) { return r.input_energy[0]; }); }},
      {"∫F_θ² dt", "N²·m²·s",
       [](F f) { return when(f, [](auto& r) { return r.input_energy[1]; }); }},
      {"window", "s", [](F f) { return f.rows >= 2 ? f.to_t_s - f.from_t_s : kNaN; }},
  };
  return metrics;
}

ComparedRun compareRun(const ReplayRun& run, const Alignment& a) {
  ComparedRun c;
  c.title = run.title;
  const double first = run.samples.empty() ? 0.0 : run.samples.front().t_s;
  const double last = run.samples.empty() ? 0.0 : run.samples.back().t_s;
  const auto at = alignmentTime(a, run.events, first);
  c.has_alignment = at.has_value();
  c.align_t_s = at.value_or(first);
  // The response ends just before the next move's start: that row belongs to the next move.
  const double end = nextMoveStart(run.events, c.align_t_s).value_or(last + 1.0) - 1e-9;
  c.figures = recordedFigures(run.samples, c.align_t_s, end);
  return c;
}

ComparisonTable compareRuns(const std::vector<const ReplayRun*>& runs, const Alignment& a,
                            int baseline) {
  ComparisonTable t;
  t.alignment = a;
  t.baseline = runs.empty() ? 0 : std::clamp(baseline, 0, static_cast<int>(runs.size()) - 1);
  for (const ReplayRun* run : runs) t.runs.push_back(compareRun(*run, a));
  return t;
}

double ComparisonTable::value(int m, int k) const {
  return comparisonMetrics()[static_cast<std::size_t>(m)].value(
      runs[static_cast<std::size_t>(k)].figures);
}

std::string ComparisonTable::cellText(int m, int k) const {
  std::string text = number(value(m, k));
  if (k == baseline || std::isnan(value(m, k))) return text;
  const double d = difference(m, k);
  if (std::isnan(d)) return text;
  return text + " (" + (d >= 0 ? "+" : "") + number(d) + ")";
}

std::string ComparisonTable::csv() const {
  std::string out = "# CraneLab run comparison, aligned at " + alignment.describe() +
                    "; differences against run " + std::to_string(baseline + 1) + "\n";
  out += "metric,unit";
  for (const ComparedRun& r : runs) out += "," + csvText(r.title);
  for (int k = 0; k < static_cast<int>(runs.size()); ++k)
    if (k != baseline)
      out += "," + csvText(runs[k].title + " - " + runs[static_cast<std::size_t>(baseline)].title);
  out += "\n";
  const auto& metrics = comparisonMetrics();
  for (int m = 0; m < static_cast<int>(metrics.size()); ++m) {
    out += csvText(metrics[m].name) + "," + csvText(metrics[m].unit);
    for (int k = 0; k < static_cast<int>(runs.size()); ++k) out += "," + csvCell(value(m, k));
    for (int k = 0; k < static_cast<int>(runs.size()); ++k)
      if (k != baseline) out += "," + csvCell(difference(m, k));
    out += "\n";
  }
  return out;
}

}  // namespace cranelab::ui
