#pragma once
// What report.html shows: the software, when and how it was made, the runs, the claims and
// the figures (their SVG elements inlined, so the page needs no other file).
#include <span>
#include <string>
#include <vector>

#include "analysis/paper_claims.h"
#include "report/study_figures.h"

namespace cranelab::report {

struct ReportPage {
  std::string version;       ///< CraneLab's, as `cranelab --version` prints it
  std::string generated_at;  ///< e.g. "2026-12-16 10:22:05 UTC"
  std::string command;       ///< the command that made the report
  std::span<const StudyRun> runs;
  std::span<const ClaimVerdict> claims;
  std::span<const StudyFigure> figures;
  std::vector<std::string> figure_svgs;  ///< each figure's <svg> element, in `figures` order
};

/// The page's data for programs (in a <script type="application/json">): every run's
/// metrics under the keys of `cranelab simulate --metrics`, its error at the end, outcome and
/// command; every claim's verdict; every figure's files, CSV column and runs.
std::string reportDataJson(const ReportPage& page);

/// report.html: self-contained (styles, SVGs and data inline; no scripts run, nothing loaded).
std::string reportHtml(const ReportPage& page);

}  // namespace cranelab::report
