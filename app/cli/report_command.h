#pragma once
// `cranelab report`: the paper's Section 4.1 study (core/analysis/paper_study.h) run
// offline and written up, with no display (report_main.cpp picks the offscreen platform):
//
//   cranelab report [--out DIR]     DIR/report.html (self-contained: claims and verdicts, the
//                                   runs' metrics and commands, every figure inlined), and each
//                                   figure as DIR/ID.svg and DIR/ID.png; DIR defaults to
//                                   ./cranelab-report
//   cranelab report --tables FILE.md   rewrites FILE.md's generated part (BEGIN/END GENERATED
//                                   markers) with the study's tables, as `compare --out` does
//   cranelab report --check FILE.md    exit 1 if that part is not current
//
// Progress (a line per run) goes to stdout. Exit status: 0 done and every asserted claim
// holds; 1 an asserted claim does not hold (the report is written all the same), or with
// --check the document is not current; 2 bad options, or a file that cannot be written (the
// message names the path and the reason; every file is replaced atomically, so those
// written before stay whole and report.html, written last, only exists complete); 3 a run
// stopped early (the report shows where). The worst applies: 2, then 3, then 1.
//
// It runs in its own executable, cranelab-report, which `cranelab report` executes: the
// figures need Qt GUI, and linking it into cranelab would cost every command its start-up
// (app/CMakeLists.txt).
#include <ostream>
#include <string>
#include <vector>

namespace cranelab::cli {

int runReport(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace cranelab::cli
