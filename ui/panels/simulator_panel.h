#pragma once
// Teaching extras of the built-in simulator: push the payload (an impulse on the swing),
// sensor noise, friction in the plant and a payload mass scale (model mismatch).
#include <QWidget>

#include "dynamics/types.h"
#include "session/runtime_link.h"

class QCheckBox;
class QDoubleSpinBox;
class QPushButton;

namespace cranelab::ui {

class SimulatorPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SimulatorPanel(QWidget* parent = nullptr);
  SimulatorOptions options() const;
  void setOptions(const SimulatorOptions& o);
  /// While the drives are on the switches cannot change (the simulator restarts with them):
  /// they are greyed, not refused after the click. Pushes stay available.
  void setRunning(bool running);
  QPushButton* resetCraneButton() const { return reset_crane_; }

 signals:
  void pushRequested(cranelab::Coord axis, double delta_rad_per_s);
  void optionsChanged(const cranelab::ui::SimulatorOptions& options);
  /// "Reset crane to rest": the simulated crane back to its start pose, at rest.
  void resetCraneRequested();

 private:
  QPushButton* reset_crane_;
  QCheckBox* noise_;
  QCheckBox* friction_;
  QDoubleSpinBox* mass_scale_;
};

}  // namespace cranelab::ui
