#pragma once
// One tunable value: a slider for quick sweeps and a spin box for exact entry, with
// units, range and step (QGroundControl's Fact: name, units, min, max, increment,
// decimals). The value is clamped to the range before it leaves the knob.
#include <QWidget>

class QDoubleSpinBox;
class QSlider;

namespace cranelab::ui {

struct KnobSpec {
  QString name;  ///< e.g. "λ1 x"
  QString unit;  ///< e.g. "1/s"
  double min = 0, max = 1, step = 0.01;
  int decimals = 3;
  QString help;  ///< what the gain does, for the tooltip
};

class GainKnob : public QWidget {
  Q_OBJECT
 public:
  explicit GainKnob(const KnobSpec& spec, QWidget* parent = nullptr);
  double value() const;
  /// Sets without emitting valueChanged (loading a preset is not an operator's edit).
  void setValueSilently(double v);
  QDoubleSpinBox* spinBox() const { return spin_; }
  QSlider* slider() const { return slider_; }

 signals:
  void valueChanged(double value);

 private:
  int sliderPosition(double v) const;
  KnobSpec spec_;
  QSlider* slider_;
  QDoubleSpinBox* spin_;
};

}  // namespace cranelab::ui
