#pragma once
// Teaching extras of the built-in simulator: push the payload (an impulse on the swing),
// sensor noise, friction in the plant and a payload mass scale (model mismatch).
#include <QWidget>

#include "dynamics/types.h"
#include "session/runtime_link.h"

class QCheckBox;
class QDoubleSpinBox;

namespace cranelab::ui {

class SimulatorPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SimulatorPanel(QWidget* parent = nullptr);
  SimulatorOptions options() const;
  void setOptions(const SimulatorOptions& o);

 signals:
  void pushRequested(cranelab::Coord axis, double delta_rad_per_s);
  void optionsChanged(const cranelab::ui::SimulatorOptions& options);

 private:
  QCheckBox* noise_;
  QCheckBox* friction_;
  QDoubleSpinBox* mass_scale_;
};

}  // namespace cranelab::ui
