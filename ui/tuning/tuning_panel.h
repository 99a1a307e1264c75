#pragma once
// Knobs for the controller: SMC/ISMC, the boundary layer epsilon and every gain per axis,
// applied live; the set-points with an explicit "Move"; gain presets (save, load, and the
// shipped "known good" sets). Each controller keeps its own gain set, so switching
// SMC <-> ISMC never hands one controller the other's K (they differ by two orders), and a
// preset records the controller it was tuned for.
//
// A set the stability indicator calls unstable (red) is applied on the simulator with a
// visible warning; on real hardware (setOnRealHardware) it is held back: nothing reaches
// the runtime until "Apply anyway" (or the set turns green again, or "Revert" restores the
// set that is applied). appliedParameters() is always the set the runtime should have.
#include <array>
#include <cmath>
#include <functional>
#include <optional>

#include <QStringList>
#include <QWidget>

#include "runtime/parameter_exchange.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace cranelab::ui {

class GainKnob;
class StabilityIndicator;

/// The contents of a preset file: the gains, and what they were tuned for (absent in files
/// written before presets recorded it). It derives from SlidingGains so that PresetIo
/// callbacks written for gains alone still fit.
struct Preset : SlidingGains {
  std::optional<ControllerType> controller;
  std::optional<double> epsilon;
};

/// Reading and writing preset files (the command line's gains format), provided by app/.
struct PresetIo {
  /// Throws nothing: returns false and a message on failure.
  std::function<bool(const QString& path, Preset* out, QString* error)> load;
  std::function<bool(const QString& path, const Preset& preset, QString* error)> save;
};

/// Asks the operator: returns the index of the chosen answer, or -1 for Cancel (also the
/// Escape key). Replaceable so that tests can answer.
using QuestionHandler =
    std::function<int(const QString& title, const QString& text, const QStringList& answers)>;

class TuningPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TuningPanel(QWidget* parent = nullptr);

  /// Shows a parameter set (start-up, restored settings) without emitting. The set-points
  /// are clamped to the set's travel limits.
  void setParameters(const RuntimeParameters& p);
  /// The set the knobs describe, with the set-point of the last "Move".
  RuntimeParameters parameters() const;
  /// The set the runtime should have: parameters(), except that on real hardware a held-back
  /// (unstable) gain set is replaced by the controller set last applied.
  RuntimeParameters appliedParameters() const;
  SlidingGains gainsFor(ControllerType type) const { return gains_[index(type)]; }
  void setGainsFor(ControllerType type, const SlidingGains& g);
  void setPresetIo(PresetIo io) { preset_io_ = std::move(io); }
  void setPresetFolder(const QString& folder) { preset_folder_ = folder; }
  void setQuestionHandler(QuestionHandler ask) { ask_ = std::move(ask); }
  StabilityIndicator* stabilityIndicator() const { return indicator_; }

  /// Real hardware (serial backend): unstable sets are held back until "Apply anyway".
  /// Simulator: applied with a warning. Switching to hardware while the applied set is
  /// unstable holds it back too (the runtime gets the last stable set).
  void setOnRealHardware(bool on);
  bool onRealHardware() const { return on_hardware_; }
  /// A set (a knob change or a Move) is waiting for "Apply anyway".
  bool heldBack() const { return held_.has_value(); }
  /// The set-point boxes differ from the last Move.
  bool setpointPending() const;

  /// The knobs' ranges: values outside them are not applied (e.g. restored settings).
  struct Range {
    double min, max;
    bool contains(double v) const { return v >= min && v <= max; }  ///< false for NaN
  };
  static Range gainRange(int gain, int axis);  ///< gain: lambda1, lambda2, lambda3, alpha, K
  static Range epsilonRange() { return {0.0, 5.0}; }
  /// What a restored set-point may be; the boxes then clamp it to the travel limits of the
  /// set shown (SafetyLimits: x 0.02-0.55 m by default).
  static Range xTargetRange() { return {0.0, 1.0}; }         ///< m
  static Range thetaTargetRange() { return {-M_PI, M_PI}; }  ///< rad

  // For tests and keyboard users: the widgets themselves.
  GainKnob* knob(int gain, int axis) const { return knobs_[gain][axis]; }
  GainKnob* epsilonKnob() const { return epsilon_; }
  QComboBox* controllerBox() const { return controller_; }
  QDoubleSpinBox* xTargetBox() const { return x_d_; }
  QDoubleSpinBox* thetaTargetBox() const { return theta_d_; }
  QPushButton* applyAnywayButton() const { return apply_anyway_; }
  /// The line under the indicator: why a set is held back, or that it runs although red.
  QLabel* applyWarning() const { return apply_warning_; }

 public slots:
  void resetToKnownGood();
  void loadPreset(const QString& path);
  /// Saves to `path`, adding ".json" when it has no such suffix; confirms by presetMessage.
  void savePreset(const QString& path);
  void requestMove();
  /// Releases the held-back set (the operator's explicit confirmation).
  void applyAnyway();
  /// Drops a held-back set and shows and applies the last set the indicator called stable.
  void revertToLastStable();

 signals:
  /// A knob changed: apply live.
  void parametersChanged(const RuntimeParameters& p);
  /// The operator asked to move to the set-points now shown.
  void moveRequested(const RuntimeParameters& p);
  /// A preset could not be loaded or saved (shown once, by the window).
  void presetError(const QString& message);
  /// A preset was saved or loaded: a confirmation for the status bar.
  void presetMessage(const QString& message);

 private:
  struct Held {
    RuntimeParameters params;
    bool move = false;  ///< held from "Move" (emit moveRequested on release)
  };
  static int index(ControllerType t) { return t == ControllerType::kIsmc ? 1 : 0; }
  ControllerType selectedType() const;
  QWidget* buildGainGrid();
  QWidget* buildSetpoints();
  QWidget* buildPresetRow();
  QWidget* buildApplyRow();
  void showGains(const SlidingGains& g);
  void showController(ControllerType type);
  void updateIgnoredKnobs();
  void onKnobChanged();
  void emitChanged();
  /// Emits p (as a change or a move) unless it must be held back; updates the warning line.
  void release(const RuntimeParameters& p, bool move);
  void emitReleased(const RuntimeParameters& p, bool move);
  void updateApplyWarning();
  void updateSetpointLimits(const SafetyLimits& limits);
  void updateSetpointPending();
  /// The controller a preset without "controller" seems to be for, judged by its K.
  ControllerType likelyController(const SlidingGains& g) const;
  int ask(const QString& title, const QString& text, const QStringList& answers);

  std::array<SlidingGains, 2> gains_{defaultGains(ControllerType::kSmc),
                                     defaultGains(ControllerType::kIsmc)};
  RuntimeParameters applied_;      ///< the last set-points moved to, limits, reaching_free
  ControllerConfig released_;      ///< the controller set the runtime has (last emitted)
  bool released_warning_ = false;  ///< ... and the indicator called it unstable
  ControllerConfig last_stable_;   ///< the last released set that was not red
  std::optional<Held> held_;
  bool on_hardware_ = false;
  Vec2 moved_boxes_ = Vec2::Zero();  ///< the set-point boxes' values at the last Move
  QComboBox* controller_ = nullptr;
  GainKnob* epsilon_ = nullptr;
  QCheckBox* reaching_free_ = nullptr;
  std::array<std::array<GainKnob*, 2>, 5> knobs_{};
  QDoubleSpinBox* x_d_ = nullptr;
  QDoubleSpinBox* theta_d_ = nullptr;
  QLabel* setpoint_limits_ = nullptr;
  QLabel* setpoint_pending_ = nullptr;
  StabilityIndicator* indicator_ = nullptr;
  QWidget* apply_row_ = nullptr;
  QLabel* apply_warning_ = nullptr;
  QPushButton* apply_anyway_ = nullptr;
  QPushButton* revert_ = nullptr;
  PresetIo preset_io_;
  QuestionHandler ask_;
  QString preset_folder_;
};

}  // namespace cranelab::ui
