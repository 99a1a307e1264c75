#include "report/study_tables.h"

#include <cmath>
#include <cstdio>

#include "analysis/study_format.h"

namespace cranelab::report {
namespace {
std::string number(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string seconds(double v) {
  return formatFixed2(v, "s");
}

std::string pairOf(const std::string& a, const std::string& b) {
  return a + " / " + b;
}

/// "stopped at 12.345 s: why", or empty for a completed run.
std::string stopNote(const StudyRun& r) {
  if (r.completed()) return {};
  return "stopped at " + number("%.3f", r.outcome.t_end_s) + " s: " + r.outcome.message;
}

/// The steady-state error, and the error at the end when it prints differently (the
/// trolley still creeps there).
std::string errorX(const StudyRun& r) {
  const std::string sse = formatMillimetres(r.metrics.x.steady_state_error);
  const std::string end = formatMillimetres(r.final_error[0], true);
  if (formatMillimetres(std::abs(r.final_error[0])) == sse || r.samples.empty()) return sse;
  return sse + " (" + end + " at " + number("%g", r.samples.back().t) + " s)";
}

/// The cells from the steady-state errors to the settling times.
std::vector<std::string> metricCells(const StudyRun& r, bool with_end_error) {
  const MoveMetrics& m = r.metrics;
  return {with_end_error ? errorX(r) : formatMillimetres(m.x.steady_state_error),
          formatDegrees(m.theta.steady_state_error),
          formatFixed2(m.x.peak_effort, "N"),
          formatFixed2(m.theta.peak_effort, "N·m"),
          pairOf(seconds(m.x.rise_time_s), seconds(m.theta.rise_time_s)),
          pairOf(formatPercent(m.x.overshoot_percent), formatPercent(m.theta.overshoot_percent)),
          pairOf(seconds(m.alpha_settle_time_s), seconds(m.beta_settle_time_s))};
}

bool sameTrajectory(const StudyRun& a, const StudyRun& b) {
  if (a.samples.size() != b.samples.size() || a.samples.empty()) return false;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    const Sample &p = a.samples[k], &q = b.samples[k];
    if (!(p.x.q == q.x.q) || !(p.x.qd == q.x.qd) || !(p.force == q.force)) return false;
  }
  return true;
}

std::vector<std::string> resultRow(const StudyRun& r, const std::string& friction) {
  std::string controller(controllerLabel(r.scenario.type));
  if (!r.completed()) controller += " (" + stopNote(r) + ")";
  std::vector<std::string> row{controller, friction, number("%g", r.scenario.epsilon)};
  for (std::string& cell : metricCells(r, true)) row.push_back(std::move(cell));
  return row;
}

const char* const kPaperRow[] = {"paper",
                                 "eq. 1",
                                 "",
                                 "SMC ε=2: 0.02 m",
                                 "SMC ε=2: 8°",
                                 "SMC 16 → ISMC 8.6 N",
                                 "SMC 30 → ISMC 17.6 N",
                                 "≈ 2.5 s",
                                 "—",
                                 "α 18 s / β 6.8 s"};
}  // namespace

Table resultsTable(std::span<const StudyRun> runs) {
  Table t{{"controller", "friction", "ε", "SSE x", "SSE θ", "peak |F_x|", "peak |F_θ|",
           "rise x / θ", "overshoot x / θ", "α / β settle"},
          {}};
  std::vector<const StudyRun*> shown;
  for (const StudyRun& r : runs) {
    bool merged = false;
    for (std::size_t k = 0; k < shown.size() && !merged; ++k) {
      const StudyScenario& s = shown[k]->scenario;
      if (s.type == r.scenario.type && s.epsilon == r.scenario.epsilon &&
          sameTrajectory(*shown[k], r)) {
        t.rows[k][1] = "both";
        merged = true;
      }
    }
    if (merged) continue;
    shown.push_back(&r);
    t.rows.push_back(resultRow(r, std::string(frictionLabel(r.scenario.friction))));
  }
  t.rows.emplace_back(std::begin(kPaperRow), std::end(kPaperRow));
  return t;
}

Table runsTable(std::span<const StudyRun> runs) {
  Table t{{"id", "run", "SSE x", "SSE θ", "peak |F_x|", "peak |F_θ|", "rise x / θ",
           "overshoot x / θ", "α / β settle", "error at the end x / θ", "outcome", "command"},
          {}};
  for (const StudyRun& r : runs) {
    std::vector<std::string> row{r.scenario.id, r.scenario.title};
    for (std::string& cell : metricCells(r, false)) row.push_back(std::move(cell));
    row.push_back(
        pairOf(formatMillimetres(r.final_error[0], true), formatDegrees(r.final_error[1], true)));
    row.push_back(r.completed() ? "completed" : stopNote(r));
    row.push_back(studyCommand(r.scenario));
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string verdictText(const ClaimVerdict& c) {
  const std::string verdict = c.holds ? "holds" : "does not hold";
  if (c.asserted) return verdict;
  return verdict + " (not asserted: one gain set per controller; the paper's are not published)";
}

Table claimsTable(std::span<const ClaimVerdict> claims) {
  Table t{{"claim of Section 4.1", "the paper", "decided by", "here", "verdict"}, {}};
  for (const ClaimVerdict& c : claims)
    t.rows.push_back({c.claim, c.paper, c.criterion, c.measured, verdictText(c)});
  return t;
}

std::string markdownTable(const Table& t) {
  auto line = [](const std::vector<std::string>& cells) {
    std::string out = "|";
    for (const std::string& cell : cells) {
      std::string escaped;
      for (char ch : cell) escaped += ch == '|' ? std::string("\\|") : std::string(1, ch);
      out += escaped.empty() ? " |" : " " + escaped + " |";
    }
    return out + "\n";
  };
  std::string out = line(t.header) + "|";
  for (std::size_t k = 0; k < t.header.size(); ++k) out += "---|";
  out += "\n";
  for (const auto& row : t.rows) out += line(row);
  return out;
}

std::string reproductionTables(std::span<const StudyRun> runs,
                               std::span<const ClaimVerdict> claims) {
  return markdownTable(resultsTable(runs)) +
         "\n## Which claims hold\n\n"
         "Each claim is decided on the runs above with the thresholds of "
         "`tests/core/reproduction_test.cpp` (`core/analysis/paper_claims.cpp`). That test "
         "asserts on every build that each claim holds whose verdict does not say \"not "
         "asserted\" (those are the paper's, reported as measured); `cranelab report` exits "
         "with status 1 if an asserted claim does not hold.\n\n" +
         markdownTable(claimsTable(claims));
}

}  // namespace cranelab::report
