#pragma once
// Teaching extras of the built-in simulator: push the payload (an impulse on the swing),
// sensor noise, friction in the plant and a payload mass scale (model mismatch); and the
// ghost crane: a second controller on an identical simulated crane (docs/gui.md 11).
#include <vector>

#include <QWidget>

#include "dynamics/types.h"
#include "session/runtime_link.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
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

  /// The ghost crane as the row says: on or off, its controller with its gains (the
  /// shipped ones until others are given).
  GhostSettings ghost() const;
  /// Gains for the ghost's controller `settings.controller` (e.g. the tuning panel's), with
  /// where they come from for the label; sent on at once when that controller is selected.
  void setGhostGains(const ControllerSettings& settings, const QString& source);
  /// The check box without a signal (a refused switch-on is shown as off).
  void setGhostChecked(bool on);
  /// What the ghost does now (from the telemetry): stopped after diverging, or not.
  void showGhostState(bool on, bool stopped);
  QCheckBox* ghostBox() const { return ghost_; }
  QComboBox* ghostControllerBox() const { return ghost_controller_; }
  QLabel* ghostLabel() const { return ghost_label_; }

 signals:
  void pushRequested(cranelab::Coord axis, double delta_rad_per_s);
  void optionsChanged(const cranelab::ui::SimulatorOptions& options);
  /// "Reset crane to rest": the simulated crane back to its start pose, at rest.
  void resetCraneRequested();
  /// The ghost row changed: switched, another controller, other gains.
  void ghostChanged(const cranelab::GhostSettings& ghost);
  /// "Copy gains from the panel": the controller whose tuning-panel gains the ghost wants.
  void ghostGainsRequested(cranelab::ControllerId controller);

 private:
  QPushButton* reset_crane_;
  QCheckBox* noise_;
  QCheckBox* friction_;
  QDoubleSpinBox* mass_scale_;

  void buildGhostRow(QFormLayout* form);
  void showGhostLabel();
  QCheckBox* ghost_;
  QComboBox* ghost_controller_;
  QLabel* ghost_label_;
  std::vector<ControllerSettings> ghost_gains_;  ///< per registered controller
  std::vector<QString> ghost_source_;            ///< where each one's gains come from
  bool ghost_stopped_ = false;
};

}  // namespace cranelab::ui
