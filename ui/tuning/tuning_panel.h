#pragma once
// Knobs for the controller: SMC/ISMC, the boundary layer epsilon and every gain per axis,
// applied live; the set-points with an explicit "Move"; gain presets (save, load, and the
// shipped "known good" sets). Each controller keeps its own gain set, so switching
// SMC <-> ISMC never hands one controller the other's K (they differ by two orders).
#include <array>
#include <cmath>
#include <functional>

#include <QWidget>

#include "runtime/parameter_exchange.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace cranelab::ui {

class GainKnob;
class StabilityIndicator;

/// Reading and writing preset files (the command line's gains format), provided by app/.
struct PresetIo {
  /// Throws nothing: returns false and a message on failure.
  std::function<bool(const QString& path, SlidingGains* out, QString* error)> load;
  std::function<bool(const QString& path, const SlidingGains& gains, QString* error)> save;
};

class TuningPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TuningPanel(QWidget* parent = nullptr);

  /// Shows a parameter set (start-up, restored settings) without emitting.
  void setParameters(const RuntimeParameters& p);
  /// The set the knobs describe, with the set-point of the last "Move".
  RuntimeParameters parameters() const;
  SlidingGains gainsFor(ControllerType type) const { return gains_[index(type)]; }
  void setGainsFor(ControllerType type, const SlidingGains& g);
  void setPresetIo(PresetIo io) { preset_io_ = std::move(io); }
  void setPresetFolder(const QString& folder) { preset_folder_ = folder; }
  StabilityIndicator* stabilityIndicator() const { return indicator_; }

  /// The knobs' ranges: values outside them are not applied (e.g. restored settings).
  struct Range {
    double min, max;
    bool contains(double v) const { return v >= min && v <= max; }  ///< false for NaN
  };
  static Range gainRange(int gain, int axis);  ///< gain: lambda1, lambda2, lambda3, alpha, K
  static Range epsilonRange() { return {0.0, 5.0}; }
  static Range xTargetRange() { return {0.0, 1.0}; }         ///< m
  static Range thetaTargetRange() { return {-M_PI, M_PI}; }  ///< rad

  // For tests and keyboard users: the widgets themselves.
  GainKnob* knob(int gain, int axis) const { return knobs_[gain][axis]; }
  GainKnob* epsilonKnob() const { return epsilon_; }
  QComboBox* controllerBox() const { return controller_; }

 public slots:
  void resetToKnownGood();
  void loadPreset(const QString& path);
  void savePreset(const QString& path);
  void requestMove();

 signals:
  /// A knob changed: apply live.
  void parametersChanged(const RuntimeParameters& p);
  /// The operator asked to move to the set-points now shown.
  void moveRequested(const RuntimeParameters& p);
  /// A preset could not be loaded or saved (shown once, by the window).
  void presetError(const QString& message);

 private:
  static int index(ControllerType t) { return t == ControllerType::kIsmc ? 1 : 0; }
  QWidget* buildGainGrid();
  QWidget* buildSetpoints();
  QWidget* buildPresetRow();
  void showGains(const SlidingGains& g);
  void onKnobChanged();
  void emitChanged();

  std::array<SlidingGains, 2> gains_{defaultGains(ControllerType::kSmc),
                                     defaultGains(ControllerType::kIsmc)};
  RuntimeParameters applied_;  ///< the last set-points moved to, limits, reaching_free
  QComboBox* controller_ = nullptr;
  GainKnob* epsilon_ = nullptr;
  QCheckBox* reaching_free_ = nullptr;
  std::array<std::array<GainKnob*, 2>, 5> knobs_{};
  QDoubleSpinBox* x_d_ = nullptr;
  QDoubleSpinBox* theta_d_ = nullptr;
  StabilityIndicator* indicator_ = nullptr;
  PresetIo preset_io_;
  QString preset_folder_;
};

}  // namespace cranelab::ui
