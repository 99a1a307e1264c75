#pragma once
// The stability of the gains as they are set, recomputed on every change (a few
// microseconds): the eq. 35 conditions with both sides, and the eigenvalues of the
// linearised closed loop with the verdict. A failure turns the box red with a plain
// warning; the change is still applied (the operator decides).
#include <memory>

#include <QWidget>

#include "control/stability.h"

class QLabel;

namespace cranelab::ui {

class StabilityIndicator : public QWidget {
  Q_OBJECT
 public:
  explicit StabilityIndicator(QWidget* parent = nullptr);
  ~StabilityIndicator() override;
  /// The nominal model the analysis uses (default: paper model, built-in parameters).
  void setModel(ModelKind kind, const CraneParameters& params);
  void analyse(const SlidingGains& gains, ControllerType type, double x_d_m);
  const StabilityReport& report() const { return report_; }
  /// True when eq. 35 or the eigenvalue test fails.
  bool warning() const { return !report_.conditions_pass || !report_.hurwitz; }
  QString verdictText() const;

 private:
  std::unique_ptr<PlantModel> model_;
  StabilityReport report_;
  QLabel* verdict_;
  QLabel* details_;
};

}  // namespace cranelab::ui
