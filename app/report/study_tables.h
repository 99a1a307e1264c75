#pragma once
// The paper study's tables as cells (Qt-free), and as Markdown: the generated part of
// docs/reproduction.md (`cranelab report --tables/--check`). report.html draws the same
// cells as HTML tables.
#include <span>
#include <string>
#include <vector>

#include "analysis/paper_claims.h"
#include "analysis/paper_study.h"

namespace cranelab::report {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

/// docs/reproduction.md's results: a row per run in the study's order, but one row "both"
/// for a controller and boundary layer whose runs are identical sample for sample under the
/// two frictions (ISMC's axes never come to rest, so the static hold never acts); the
/// paper's own figures last.
Table resultsTable(std::span<const StudyRun> runs);
/// report.html's: every run with its id, the error at the end, the outcome and the command.
Table runsTable(std::span<const StudyRun> runs);
/// Claim, the paper's figures, how it is decided, the measured values, the verdict.
Table claimsTable(std::span<const ClaimVerdict> claims);
/// "holds", "does not hold", and for a claim that is not asserted why.
std::string verdictText(const ClaimVerdict& c);

/// A Markdown table ('|' in a cell escaped).
std::string markdownTable(const Table& t);
/// The generated part of docs/reproduction.md: the results and the claims.
std::string reproductionTables(std::span<const StudyRun> runs,
                               std::span<const ClaimVerdict> claims);

}  // namespace cranelab::report
