#pragma once
// The claims of the paper's Section 4.1, each decided on the runs of the study
// (analysis/paper_study.h) with the thresholds of tests/core/reproduction_test.cpp.
#include <span>
#include <string>
#include <vector>

#include "analysis/paper_study.h"
#include "units.h"

namespace cranelab {

/// The thresholds the claims are decided by (those of tests/core/reproduction_test.cpp).
namespace claim_threshold {
inline constexpr double kIsmcMaxSse_m = 1e-3;  ///< "no" error: below
inline constexpr double kIsmcMaxSse_rad = units::radians(0.1);
inline constexpr double kMaxOvershoot_percent = 1.0;         ///< "no" overshoot: below
inline constexpr double kMinRise_s = 2.0, kMaxRise_s = 3.5;  ///< "about 2.5 s"
inline constexpr double kSmcMinSse_m = 1e-3;                 ///< "a clear" error: above
inline constexpr double kSmcMinSse_rad = units::radians(1.0);
inline constexpr double kMaxSettle_s = 25.0;  ///< swings below 0.5 deg from before this time
}  // namespace claim_threshold

struct ClaimVerdict {
  std::string id;         ///< stable, e.g. "ismc-no-steady-state-error"
  std::string claim;      ///< what Section 4.1 states
  std::string paper;      ///< the paper's own figures for it ("—" if it gives none)
  std::string criterion;  ///< how it is decided here, with the thresholds
  std::string measured;   ///< the values that decide it
  bool holds = false;
  /// tests/core/reproduction_test.cpp asserts that it holds. A claim that is not asserted is
  /// the paper's, reported as measured: it is known not to hold with the shipped gains.
  bool asserted = true;
};

/// Every claim, decided on `runs` (the study's runs, any order; each claim needs its runs,
/// std::out_of_range otherwise). A claim whose runs include one that stopped early does not
/// hold.
std::vector<ClaimVerdict> evaluatePaperClaims(std::span<const StudyRun> runs);

/// True when every asserted claim holds.
bool assertedClaimsHold(std::span<const ClaimVerdict> claims);

}  // namespace cranelab
