#pragma once
// The report's figures: for each boundary layer and friction form of the paper's study,
// x, theta, alpha, beta and the inputs F_x, F_theta against time, SMC against ISMC on the
// same axes (the paper's Figures 2-7, one plot per signal and variant).
#include <span>
#include <string>
#include <vector>

#include "analysis/paper_study.h"
#include "report/plot_scene.h"

namespace cranelab::report {

struct StudyFigure {
  std::string id;          ///< the files' stem, e.g. "x-eps2-coulomb"
  std::string caption;     ///< e.g. "x, trolley position: ε = 2, coulomb (eq. 1)"
  std::string variant_id;  ///< the boundary layer and friction, e.g. "eps2-coulomb"
  std::string variant;     ///< the same for a reader: "ε = 2, coulomb (eq. 1)"
  std::string csv_column;  ///< the column of `cranelab simulate --out` it plots
  std::string csv_unit;    ///< that column's unit when the plot shows another ("rad": plot in °)
  const StudyRun* ismc = nullptr;
  const StudyRun* smc = nullptr;
  PlotSpec plot;
};

/// Every figure, friction by friction, boundary layer by boundary layer, in the signal
/// order x, theta, alpha, beta, F_x, F_theta. `runs` must hold the whole study (and outlive
/// the figures, which point into it).
std::vector<StudyFigure> studyFigures(std::span<const StudyRun> runs);

}  // namespace cranelab::report
