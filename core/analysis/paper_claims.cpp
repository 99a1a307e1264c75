#include "analysis/paper_claims.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/study_format.h"

namespace cranelab {
namespace {
namespace th = claim_threshold;
using Runs = std::vector<const StudyRun*>;
constexpr FrictionMode kFrictions[] = {FrictionMode::kCoulomb, FrictionMode::kStickSlip};
constexpr double kEpsilons[] = {2.0, 0.5};

const StudyRun& find(std::span<const StudyRun> runs, ControllerType type, double epsilon,
                     FrictionMode friction) {
  for (const StudyRun& r : runs)
    if (r.scenario.type == type && r.scenario.epsilon == epsilon && r.scenario.friction == friction)
      return r;
  throw std::out_of_range("a claim needs the run " + studyScenario(type, epsilon, friction).id);
}

/// The four runs of a controller (both boundary layers, both frictions).
Runs runsOf(std::span<const StudyRun> runs, ControllerType type) {
  Runs out;
  for (FrictionMode f : kFrictions)
    for (double eps : kEpsilons) out.push_back(&find(runs, type, eps, f));
  return out;
}

Runs allRuns(std::span<const StudyRun> runs) {
  Runs out = runsOf(runs, ControllerType::kIsmc);
  const Runs smc = runsOf(runs, ControllerType::kSmc);
  out.insert(out.end(), smc.begin(), smc.end());
  return out;
}

/// "stopped early: ID (why); " for each run that did not complete.
std::string stoppedRuns(const Runs& runs) {
  std::string text;
  for (const StudyRun* r : runs)
    if (!r->completed())
      text += "stopped early: " + r->scenario.id + " (" + r->outcome.message + "); ";
  return text;
}

bool allCompleted(const Runs& runs) {
  return std::all_of(runs.begin(), runs.end(), [](const StudyRun* r) { return r->completed(); });
}

/// "2.73–2.74 s" from "2.73 s" and "2.74 s" (one value when both print alike).
std::string rangeText(const std::string& low, const std::string& high) {
  if (low == high) return low;
  const auto last_digit = low.find_last_of("0123456789");
  const std::string unit = last_digit == std::string::npos ? "" : low.substr(last_digit + 1);
  const bool same_unit =
      high.size() >= unit.size() && high.compare(high.size() - unit.size(), unit.size(), unit) == 0;
  if (!same_unit) return low + " – " + high;
  return low.substr(0, last_digit + 1) + "–" + high;
}

template <typename Get, typename Format>
std::string range(const Runs& runs, Get get, Format format) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const StudyRun* r : runs) {
    low = std::min(low, get(*r));
    high = std::max(high, get(*r));
  }
  return rangeText(format(low), format(high));
}

template <typename Test>
bool every(const Runs& runs, Test test) {
  return allCompleted(runs) &&
         std::all_of(runs.begin(), runs.end(), [&](const StudyRun* r) { return test(*r); });
}

double sseX(const StudyRun& r) {
  return r.metrics.x.steady_state_error;
}
double sseTheta(const StudyRun& r) {
  return r.metrics.theta.steady_state_error;
}
double peakX(const StudyRun& r) {
  return r.metrics.x.peak_effort;
}
double peakTheta(const StudyRun& r) {
  return r.metrics.theta.peak_effort;
}
double riseX(const StudyRun& r) {
  return r.metrics.x.rise_time_s;
}
double riseTheta(const StudyRun& r) {
  return r.metrics.theta.rise_time_s;
}
std::string newtons(double v) {
  return formatFixed2(v, "N");
}
std::string newtonMetres(double v) {
  return formatFixed2(v, "N·m");
}
std::string seconds(double v) {
  return formatFixed2(v, "s");
}
std::string mm(double v) {
  return formatMillimetres(v);
}
std::string deg(double v) {
  return formatDegrees(v);
}

/// "2.43 mm, 2.17°"
std::string errors(const StudyRun& r) {
  return mm(sseX(r)) + ", " + deg(sseTheta(r));
}
/// "20.91 N, 28.84 N·m"
std::string efforts(const StudyRun& r) {
  return newtons(peakX(r)) + ", " + newtonMetres(peakTheta(r));
}

bool riseWithinBounds(const StudyRun& r) {
  for (double rise : {riseX(r), riseTheta(r)})
    if (!(rise >= th::kMinRise_s && rise <= th::kMaxRise_s)) return false;
  return true;
}

std::string riseRanges(const Runs& runs) {
  return "x " + range(runs, riseX, seconds) + ", θ " + range(runs, riseTheta, seconds);
}

ClaimVerdict ismcNoSteadyStateError(std::span<const StudyRun> all) {
  const Runs runs = runsOf(all, ControllerType::kIsmc);
  return {"ismc-no-steady-state-error",
          "ISMC leaves no steady-state error on the trolley and the jib",
          "no steady-state error",
          "steady-state error (mean |e| over the last second) below 1 mm and 0.1° in "
          "every ISMC run",
          stoppedRuns(runs) + "x " + range(runs, sseX, mm) + ", θ " + range(runs, sseTheta, deg),
          every(runs, [](const StudyRun& r) {
            return sseX(r) < th::kIsmcMaxSse_m && sseTheta(r) < th::kIsmcMaxSse_rad;
          })};
}

ClaimVerdict ismcNoOvershoot(std::span<const StudyRun> all) {
  const Runs runs = runsOf(all, ControllerType::kIsmc);
  auto ox = [](const StudyRun& r) { return r.metrics.x.overshoot_percent; };
  auto ot = [](const StudyRun& r) { return r.metrics.theta.overshoot_percent; };
  return {"ismc-no-overshoot",
          "ISMC reaches the targets without overshoot",
          "—",
          "overshoot below 1 % of the move on both axes in every ISMC run",
          stoppedRuns(runs) + "x " + range(runs, ox, formatPercent) + ", θ " +
              range(runs, ot, formatPercent),
          every(runs, [&](const StudyRun& r) {
            return ox(r) < th::kMaxOvershoot_percent && ot(r) < th::kMaxOvershoot_percent;
          })};
}

ClaimVerdict ismcRiseTime(std::span<const StudyRun> all) {
  const Runs runs = runsOf(all, ControllerType::kIsmc);
  return {"ismc-rise-time",
          "ISMC's rise time is about 2.5 s: a fast manoeuvre",
          "≈ 2.5 s",
          "rise time (10–90 % of the move) within 2–3.5 s on both axes in every ISMC run",
          stoppedRuns(runs) + riseRanges(runs),
          every(runs, riseWithinBounds)};
}

ClaimVerdict smcWideLayerError(std::span<const StudyRun> all) {
  Runs runs;
  std::string measured;
  for (FrictionMode f : kFrictions) {
    runs.push_back(&find(all, ControllerType::kSmc, 2.0, f));
    measured += (measured.empty() ? "" : "; ") + std::string(frictionLabel(f)) + ": " +
                errors(*runs.back());
  }
  return {"smc-wide-layer-error",
          "SMC with the boundary layer ε = 2 keeps a steady-state error",
          "0.02 m, 8°",
          "SMC, ε = 2: steady-state error above 1 mm and 1° under both frictions",
          stoppedRuns(runs) + measured,
          every(runs, [](const StudyRun& r) {
            return sseX(r) > th::kSmcMinSse_m && sseTheta(r) > th::kSmcMinSse_rad;
          })};
}

ClaimVerdict smcNarrowLayerTradeOff(std::span<const StudyRun> all) {
  Runs runs;
  std::string measured;
  bool holds = true;
  for (FrictionMode f : kFrictions) {
    const StudyRun& wide = find(all, ControllerType::kSmc, 2.0, f);
    const StudyRun& narrow = find(all, ControllerType::kSmc, 0.5, f);
    runs.insert(runs.end(), {&wide, &narrow});
    holds = holds && sseX(narrow) < sseX(wide) && sseTheta(narrow) < sseTheta(wide) &&
            peakX(narrow) > peakX(wide) && peakTheta(narrow) > peakTheta(wide);
    measured += (measured.empty() ? "" : "; ") + std::string(frictionLabel(f)) + ": " +
                errors(narrow) + " at " + efforts(narrow) + " (ε = 2: " + errors(wide) + " at " +
                efforts(wide) + ")";
  }
  return {"smc-narrow-layer-trade-off",
          "A smaller boundary layer (ε = 0.5) removes most of SMC's error, at a higher control "
          "effort (Figures 2–5)",
          "error \"successfully eliminated\"; effort increased",
          "SMC under each friction: ε = 0.5 has the smaller steady-state error and the larger "
          "peak |F| on both axes",
          stoppedRuns(runs) + measured,
          holds && allCompleted(runs)};
}

ClaimVerdict ismcLessEffort(std::span<const StudyRun> all) {
  const Runs ismc = runsOf(all, ControllerType::kIsmc), smc = runsOf(all, ControllerType::kSmc);
  bool holds = allCompleted(ismc) && allCompleted(smc);
  for (std::size_t k = 0; k < ismc.size(); ++k)  // the same epsilon and friction
    holds = holds && peakX(*ismc[k]) < peakX(*smc[k]) && peakTheta(*ismc[k]) < peakTheta(*smc[k]);
  return {"ismc-less-effort",
          "ISMC needs less control effort than SMC",
          "trolley 16 N → 8.6 N, jib 30 N·m → 17.6 N·m",
          "peak |F| of ISMC below SMC's at the same ε and friction, on both axes",
          stoppedRuns(allRuns(all)) + "ISMC " + range(ismc, peakX, newtons) + ", " +
              range(ismc, peakTheta, newtonMetres) + "; SMC " + range(smc, peakX, newtons) + ", " +
              range(smc, peakTheta, newtonMetres),
          holds};
}

ClaimVerdict swingsSettle(std::span<const StudyRun> all) {
  auto alpha = [](const StudyRun& r) { return r.metrics.alpha_settle_time_s; };
  auto beta = [](const StudyRun& r) { return r.metrics.beta_settle_time_s; };
  std::string measured;
  for (ControllerType type : {ControllerType::kIsmc, ControllerType::kSmc}) {
    const Runs runs = runsOf(all, type);
    measured += (measured.empty() ? "" : "; ") + std::string(controllerLabel(type)) + " α " +
                range(runs, alpha, seconds) + ", β " + range(runs, beta, seconds);
  }
  const Runs runs = allRuns(all);
  return {"swings-settle",
          "Both controllers damp the payload's swings at the destination (Figures 6 and 7)",
          "α damped after 18 s, β after 6.8 s",
          "in every run α and β stay below 0.5° from a time before 25 s",
          stoppedRuns(runs) + measured,
          every(runs, [&](const StudyRun& r) {
            return alpha(r) < th::kMaxSettle_s && beta(r) < th::kMaxSettle_s;  // NaN: never
          })};
}

ClaimVerdict bothRiseTimes(std::span<const StudyRun> all) {
  const Runs runs = allRuns(all);
  ClaimVerdict c{"rise-time-both-controllers",
                 "The rise time of both controllers, with either boundary layer, is about 2.5 s",
                 "≈ 2.5 s",
                 "rise time within 2–3.5 s on both axes in every run",
                 stoppedRuns(runs) + "ISMC " + riseRanges(runsOf(all, ControllerType::kIsmc)) +
                     "; SMC " + riseRanges(runsOf(all, ControllerType::kSmc)),
                 every(runs, riseWithinBounds)};
  c.asserted = false;  // one gain set per controller here; the paper's gains are unpublished
  return c;
}
}  // namespace

std::vector<ClaimVerdict> evaluatePaperClaims(std::span<const StudyRun> runs) {
  return {ismcNoSteadyStateError(runs), ismcNoOvershoot(runs),        ismcRiseTime(runs),
          smcWideLayerError(runs),      smcNarrowLayerTradeOff(runs), ismcLessEffort(runs),
          swingsSettle(runs),           bothRiseTimes(runs)};
}

bool assertedClaimsHold(std::span<const ClaimVerdict> claims) {
  return std::all_of(claims.begin(), claims.end(),
                     [](const ClaimVerdict& c) { return c.holds || !c.asserted; });
}

}  // namespace cranelab
