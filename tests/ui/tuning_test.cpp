// The tuning panel offscreen (issue 9, items 3 to 7): the stability indicator covers K and
// eps and says what it does not cover; an unstable set is held back on real hardware and
// applied with a warning on the simulator; presets record their controller and eps; the
// knobs' sliders fit their parameter; the set-points show that they were not sent and
// stay within the travel limits. Screenshots of the warning states land in the build folder.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>

#include "config/gains_json.h"
#include "config/json_file.h"
#include "gui/preset_io.h"
#include "protocol/encoder_scale.h"
#include "runtime/loop_config.h"
#include "sim/sensor_model.h"
#include "tuning/gain_knob.h"
#include "tuning/stability_indicator.h"
#include "tuning/tuning_panel.h"

namespace cranelab::ui {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kLambda1 = 0, kLambda2 = 1, kAlpha = 3, kK = 4;

/// The program's own preset files.
PresetIo filePresets() {
  return gui::filePresetIo();
}

QString shipped(const char* name) {
  return QString(CRANELAB_SOURCE_DIR) + "/resources/gains/" + name;
}

/// The case: SMC, shipped gains, eps = 0.05, moved to x_d 0.5 m, theta_d -45 deg.
RuntimeParameters narrowSmcLayer() {
  RuntimeParameters p;
  p.controller.type = ControllerType::kSmc;
  p.controller.gains = defaultGains(ControllerType::kSmc);
  p.controller.epsilon = 0.05;
  p.setpoint = Vec2(0.5, -45 * kDeg);
  return p;
}

/// Records what the panel sends to the runtime.
struct Sent {
  explicit Sent(TuningPanel& panel) {
    QObject::connect(&panel, &TuningPanel::parametersChanged,
                     [this](const RuntimeParameters& p) { changes.push_back(p); });
    QObject::connect(&panel, &TuningPanel::moveRequested,
                     [this](const RuntimeParameters& p) { moves.push_back(p); });
  }
  std::vector<RuntimeParameters> changes, moves;
};

/// Renders the panel at the tuning dock's width and saves it next to the test binary.
void screenshot(TuningPanel& panel, const char* name) {
  QScrollArea dock;  // the main window puts the panel in a scroll area in a dock
  dock.setWidgetResizable(true);
  dock.setWidget(&panel);
  dock.resize(470, 1400);
  dock.show();
  QApplication::processEvents();
  // It must fit the dock without a horizontal scroll bar.
  EXPECT_LE(panel.minimumSizeHint().width(), 470) << name;
  const QString path = QString(CRANELAB_TEST_OUTPUT_DIR) + "/" + name;
  ASSERT_TRUE(panel.grab().save(path)) << path.toStdString();
  dock.takeWidget();
}

// ---- Item 3: the indicator covers K and eps ----------------------------------------

TEST(TuningIndicator, WarnsThatTheNarrowSmcLayerCannotBeHeld) {
  TuningPanel panel;
  panel.setParameters(narrowSmcLayer());
  StabilityIndicator* ind = panel.stabilityIndicator();
  EXPECT_TRUE(ind->warning());
  EXPECT_FALSE(ind->loopReport().layer.holds);
  EXPECT_TRUE(ind->verdictText().contains("ε = 0.05 is too small for K"))
      << ind->verdictText().toStdString();
  EXPECT_TRUE(ind->verdictText().contains("needs ε ≥ 0.49"));
  EXPECT_TRUE(ind->layerText().contains("closed loop inside the layer is stable"));
  EXPECT_TRUE(ind->layerText().contains("β encoder count"));
  EXPECT_TRUE(ind->layerText().contains("grows at +0.59 1/s"));
  EXPECT_TRUE(ind->coverageText().contains("Not covered"));
  EXPECT_TRUE(ind->coverageText().contains("outside the layer"));
  EXPECT_TRUE(ind->coverageText().contains("saturation"));
  screenshot(panel, "tuning_panel_narrow_layer_simulator.png");
}

TEST(TuningIndicator, TheShippedSetsAreGreenWithTheirMargin) {
  TuningPanel panel;
  for (int i : {0, 1}) {
    panel.controllerBox()->setCurrentIndex(i);
    for (double eps : {2.0, 0.5}) {
      panel.epsilonKnob()->spinBox()->setValue(eps);
      StabilityIndicator* ind = panel.stabilityIndicator();
      EXPECT_FALSE(ind->warning()) << "controller " << i << " eps " << eps;
      EXPECT_TRUE(ind->verdictText().startsWith("STABLE inside the boundary layer"));
      EXPECT_TRUE(ind->verdictText().contains("margin"));
      EXPECT_TRUE(ind->layerText().contains("holds the layer"));
    }
  }
}

TEST(TuningIndicator, EpsilonZeroSaysTheLinearisationDoesNotApply) {
  TuningPanel panel;
  panel.epsilonKnob()->spinBox()->setValue(0.0);
  EXPECT_TRUE(panel.stabilityIndicator()->verdictText().contains("does not apply"));
  EXPECT_TRUE(panel.stabilityIndicator()->layerText().contains("chattering"));
}

// The analysis' idea of the loop is the runtime's: period, estimator, encoders.
TEST(TuningIndicator, SampledLoopDefaultsAreTheRuntimes) {
  const SampledLoopSpec spec;
  EXPECT_EQ(spec.period_s, LoopConfig{}.period_s);
  EXPECT_EQ(spec.estimator_bandwidth_hz, EstimatorConfig{}.bandwidth_hz);
  EXPECT_EQ(spec.encoder_count, SensorModelConfig{}.resolution);
  const auto serial = protocol::kEncoderScaleV1.countSize();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(spec.encoder_count[i], serial[i], 1e-15);
}

// ---- Item 4: an unstable set on the simulator and on the crane ------------------------

TEST(TuningHold, OnTheSimulatorARedSetIsAppliedWithAWarning) {
  TuningPanel panel;
  Sent sent(panel);
  panel.knob(kAlpha, 0)->spinBox()->setValue(1.2);  // alpha_x: eq. 35 fails
  ASSERT_TRUE(panel.stabilityIndicator()->warning());
  ASSERT_FALSE(sent.changes.empty());
  EXPECT_DOUBLE_EQ(sent.changes.back().controller.gains.alpha[0], 1.2);
  EXPECT_FALSE(panel.heldBack());
  EXPECT_TRUE(panel.applyWarning()->isVisibleTo(&panel));
  EXPECT_TRUE(panel.applyWarning()->text().contains("Applied to the simulator"));
  EXPECT_FALSE(panel.applyAnywayButton()->isVisibleTo(&panel));
  screenshot(panel, "tuning_panel_red_on_simulator.png");
  panel.knob(kAlpha, 0)->spinBox()->setValue(0.55);  // green again: the line goes
  EXPECT_FALSE(panel.applyWarning()->isVisibleTo(&panel));
}

TEST(TuningHold, OnHardwareARedSetWaitsForApplyAnyway) {
  TuningPanel panel;
  panel.setOnRealHardware(true);
  Sent sent(panel);
  panel.knob(kAlpha, 0)->spinBox()->setValue(1.2);
  EXPECT_TRUE(sent.changes.empty());  // nothing reaches the runtime
  EXPECT_TRUE(panel.heldBack());
  EXPECT_DOUBLE_EQ(panel.parameters().controller.gains.alpha[0], 1.2);          // the knobs
  EXPECT_DOUBLE_EQ(panel.appliedParameters().controller.gains.alpha[0], 0.55);  // the crane
  EXPECT_TRUE(panel.applyAnywayButton()->isVisibleTo(&panel));
  EXPECT_TRUE(panel.applyWarning()->text().contains("Not applied"));
  screenshot(panel, "tuning_panel_held_on_hardware.png");
  // A Move with the red set is held as well.
  panel.requestMove();
  EXPECT_TRUE(sent.moves.empty());
  EXPECT_TRUE(panel.applyWarning()->text().contains("Move not sent"));
  QTest::mouseClick(panel.applyAnywayButton(), Qt::LeftButton);
  ASSERT_EQ(sent.moves.size(), 1u);
  EXPECT_DOUBLE_EQ(sent.moves.back().controller.gains.alpha[0], 1.2);
  EXPECT_FALSE(panel.heldBack());
  EXPECT_DOUBLE_EQ(panel.appliedParameters().controller.gains.alpha[0], 1.2);
  EXPECT_TRUE(panel.applyWarning()->text().contains("Applied anyway"));
  // Each new red set needs its own confirmation.
  panel.knob(kAlpha, 0)->spinBox()->setValue(1.3);
  EXPECT_TRUE(sent.changes.empty());
  EXPECT_TRUE(panel.heldBack());
  // "Revert to last stable" restores and applies the shipped set.
  panel.revertToLastStable();
  ASSERT_EQ(sent.changes.size(), 1u);
  EXPECT_DOUBLE_EQ(sent.changes.back().controller.gains.alpha[0], 0.55);
  EXPECT_FALSE(panel.heldBack());
  EXPECT_FALSE(panel.applyWarning()->isVisibleTo(&panel));
}

TEST(TuningHold, ConnectingToHardwareHoldsBackTheRedSetTheSimulatorRan) {
  TuningPanel panel;
  panel.setParameters(narrowSmcLayer());  // shown on the simulator: red, applied
  ASSERT_TRUE(panel.stabilityIndicator()->warning());
  EXPECT_DOUBLE_EQ(panel.appliedParameters().controller.epsilon, 0.05);
  panel.setOnRealHardware(true);
  EXPECT_TRUE(panel.heldBack());
  // The crane gets the last stable set (the shipped ISMC set of the panel's start).
  EXPECT_EQ(panel.appliedParameters().controller.type, ControllerType::kIsmc);
  EXPECT_DOUBLE_EQ(panel.appliedParameters().controller.epsilon, 2.0);
  EXPECT_TRUE(panel.applyAnywayButton()->isVisibleTo(&panel));
  screenshot(panel, "tuning_panel_narrow_layer_hardware.png");
}

// ---- Item 5: presets know their controller ------------------------------------------

TEST(TuningPresets, AnSmcFileUnderIsmcAsksAndCancelKeepsEverything) {
  TuningPanel panel;
  panel.setPresetIo(filePresets());
  QString question;
  panel.setQuestionHandler([&](const QString&, const QString& text, const QStringList&) {
    question = text;
    return -1;  // Cancel
  });
  const SlidingGains before = panel.gainsFor(ControllerType::kIsmc);
  panel.loadPreset(shipped("smc-default.json"));
  EXPECT_TRUE(question.contains("SMC gains")) << question.toStdString();
  EXPECT_TRUE(question.contains("ISMC is selected"));
  EXPECT_EQ(panel.parameters().controller.type, ControllerType::kIsmc);
  EXPECT_EQ(panel.gainsFor(ControllerType::kIsmc).K, before.K);
}

TEST(TuningPresets, SwitchingLoadsTheFileIntoItsControllerWithItsEpsilon) {
  TuningPanel panel;
  panel.setPresetIo(filePresets());
  panel.setQuestionHandler([](const QString&, const QString&, const QStringList& answers) {
    EXPECT_TRUE(answers.value(0).contains("Switch to SMC"));
    return 0;
  });
  panel.epsilonKnob()->spinBox()->setValue(0.5);
  QString message;
  QObject::connect(&panel, &TuningPanel::presetMessage, [&](const QString& m) { message = m; });
  panel.loadPreset(shipped("smc-default.json"));
  const RuntimeParameters p = panel.parameters();
  EXPECT_EQ(p.controller.type, ControllerType::kSmc);
  EXPECT_EQ(p.controller.gains.K, defaultGains(ControllerType::kSmc).K);
  EXPECT_DOUBLE_EQ(p.controller.epsilon, 2.0);  // the file's
  EXPECT_EQ(panel.gainsFor(ControllerType::kIsmc).K, defaultGains(ControllerType::kIsmc).K);
  EXPECT_TRUE(message.contains("Loaded SMC gains and ε = 2")) << message.toStdString();
}

TEST(TuningPresets, AnOldFileWithAnSmcSizedKAsksWhichController) {
  QTemporaryDir dir;
  const QString path = dir.filePath("old.json");
  config::saveGains(path.toStdString(), defaultGains(ControllerType::kSmc));  // no controller
  TuningPanel panel;
  panel.setPresetIo(filePresets());
  int asked = 0;
  panel.setQuestionHandler([&](const QString&, const QString& text, const QStringList&) {
    ++asked;
    EXPECT_TRUE(text.contains("does not say"));
    return 1;  // "Load into ISMC anyway"
  });
  panel.loadPreset(path);
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(panel.parameters().controller.type, ControllerType::kIsmc);
  EXPECT_EQ(panel.gainsFor(ControllerType::kIsmc).K, defaultGains(ControllerType::kSmc).K);
  // An old file whose K suits the selected controller loads without a question.
  config::saveGains(path.toStdString(), defaultGains(ControllerType::kIsmc));
  panel.loadPreset(path);
  EXPECT_EQ(asked, 1);
}

TEST(TuningPresets, SaveAddsJsonRecordsControllerAndEpsilonAndConfirms) {
  QTemporaryDir dir;
  TuningPanel panel;
  panel.setPresetIo(filePresets());
  panel.controllerBox()->setCurrentIndex(0);  // SMC
  panel.epsilonKnob()->spinBox()->setValue(0.5);
  QString message;
  QObject::connect(&panel, &TuningPanel::presetMessage, [&](const QString& m) { message = m; });
  panel.savePreset(dir.filePath("mine"));
  const std::string saved = dir.filePath("mine.json").toStdString();
  ASSERT_TRUE(std::filesystem::exists(saved));
  EXPECT_TRUE(message.contains("mine.json")) << message.toStdString();
  EXPECT_TRUE(message.startsWith("Saved SMC gains and ε = 0.5"));
  const config::GainsFile f = config::loadGainsFile(saved);
  EXPECT_EQ(f.controller, ControllerType::kSmc);
  ASSERT_TRUE(f.epsilon.has_value());
  EXPECT_DOUBLE_EQ(*f.epsilon, 0.5);
  panel.savePreset(dir.filePath("upper.JSON"));  // a .json suffix in any case is kept
  EXPECT_TRUE(std::filesystem::exists(dir.filePath("upper.JSON").toStdString()));
}

// ---- Item 6: knobs ---------------------------------------------------------------------

TEST(TuningKnobs, SlidersSpanAUsefulWindowCentredOnTheValue) {
  TuningPanel panel;
  GainKnob* l1x = panel.knob(kLambda1, 0);  // 4 1/s, range 0-20
  EXPECT_NEAR(l1x->sliderLow(), 2.0, 1e-12);
  EXPECT_NEAR(l1x->sliderHigh(), 6.0, 1e-12);
  // 3 % of the slider (about 6 px of a 200 px slider) moves lambda1 x by 0.12, not 16.
  l1x->slider()->setValue(l1x->slider()->value() + 30);
  EXPECT_NEAR(l1x->value(), 4.12, 1e-9);
  // Typing re-centres the window.
  l1x->spinBox()->setValue(10.0);
  EXPECT_NEAR(0.5 * (l1x->sliderLow() + l1x->sliderHigh()), 10.0, 1e-12);
  // K is logarithmic, a decade either way: ISMC's 0.0425 is in the middle of its slider.
  GainKnob* kx = panel.knob(kK, 0);
  EXPECT_NEAR(kx->sliderLow(), 0.00425, 1e-9);
  EXPECT_NEAR(kx->sliderHigh(), 0.425, 1e-9);
  EXPECT_NEAR(kx->slider()->value(), 500, 1);
  panel.controllerBox()->setCurrentIndex(0);  // SMC: K 4.1, window re-centred on it
  EXPECT_NEAR(kx->sliderLow(), 0.41, 1e-9);
  EXPECT_NEAR(kx->sliderHigh(), 20.0, 1e-9);  // capped at the range
  EXPECT_NEAR(kx->slider()->value(), 1000 * std::log(10.0) / std::log(20.0 / 0.41), 1);
  // eps too: 2 sits in [0.2, 5] (capped at the range).
  EXPECT_NEAR(panel.epsilonKnob()->sliderLow(), 0.2, 1e-12);
  EXPECT_NEAR(panel.epsilonKnob()->sliderHigh(), 5.0, 1e-12);
}

TEST(TuningKnobs, SmcGreysLambda2AndEveryFieldHasAUnit) {
  TuningPanel panel;
  EXPECT_TRUE(panel.knob(kLambda2, 0)->isEnabled());  // ISMC uses it
  panel.controllerBox()->setCurrentIndex(0);
  for (int axis = 0; axis < 2; ++axis) {
    EXPECT_FALSE(panel.knob(kLambda2, axis)->isEnabled());
    EXPECT_TRUE(panel.knob(kLambda2, axis)->toolTip().contains("ignores"));
  }
  EXPECT_TRUE(panel.knob(kLambda1, 0)->isEnabled());
  panel.controllerBox()->setCurrentIndex(1);
  EXPECT_TRUE(panel.knob(kLambda2, 1)->isEnabled());
  for (int r = 0; r < 5; ++r)
    for (int axis = 0; axis < 2; ++axis)
      EXPECT_FALSE(panel.knob(r, axis)->spinBox()->suffix().trimmed().isEmpty()) << r << axis;
  EXPECT_EQ(panel.epsilonKnob()->spinBox()->suffix(), " m/s | rad/s");
}

TEST(TuningKnobs, Eq35IsShownInReadableSymbolsWithValues) {
  TuningPanel panel;
  const QString details =
      panel.stabilityIndicator()->findChild<QLabel*>("stabilityDetails")->text();
  EXPECT_TRUE(details.contains("L²·m₂ + J₂ &gt; αx·L·m₂")) << details.toStdString();
  EXPECT_FALSE(details.contains("L^2"));
  EXPECT_FALSE(details.contains("l1x"));
  EXPECT_TRUE(details.contains("0.1 &gt; 0.088"));  // both sides for alpha_x = 0.55
}

// ---- Item 7: set-points ----------------------------------------------------------------

TEST(TuningSetpoints, AnEditNotSentIsHighlightedUntilMove) {
  TuningPanel panel;
  Sent sent(panel);
  auto* pending = panel.findChild<QLabel*>("setpointPending");
  ASSERT_NE(pending, nullptr);
  EXPECT_FALSE(panel.setpointPending());
  EXPECT_FALSE(pending->isVisibleTo(&panel));
  panel.xTargetBox()->setValue(0.45);
  EXPECT_TRUE(panel.setpointPending());
  EXPECT_TRUE(pending->isVisibleTo(&panel));
  EXPECT_FALSE(panel.xTargetBox()->styleSheet().isEmpty());
  EXPECT_TRUE(panel.thetaTargetBox()->styleSheet().isEmpty());  // only the edited box
  EXPECT_TRUE(sent.moves.empty());
  screenshot(panel, "tuning_panel_setpoint_pending.png");
  panel.requestMove();
  ASSERT_EQ(sent.moves.size(), 1u);
  EXPECT_DOUBLE_EQ(sent.moves.back().setpoint[0], 0.45);
  EXPECT_FALSE(panel.setpointPending());
  EXPECT_FALSE(pending->isVisibleTo(&panel));
  EXPECT_TRUE(panel.xTargetBox()->styleSheet().isEmpty());
}

TEST(TuningSetpoints, RangesAreTheTravelLimitsAndSaySo) {
  TuningPanel panel;
  const SafetyLimits limits;
  EXPECT_DOUBLE_EQ(panel.xTargetBox()->minimum(), limits.x_min_m);
  EXPECT_DOUBLE_EQ(panel.xTargetBox()->maximum(), limits.x_max_m);
  panel.xTargetBox()->setValue(1.0);
  EXPECT_DOUBLE_EQ(panel.xTargetBox()->value(), 0.55);
  EXPECT_NEAR(panel.thetaTargetBox()->maximum(), 180.0, 1e-9);
  const QString shown = panel.findChild<QLabel*>("setpointLimits")->text();
  EXPECT_TRUE(shown.contains("0.020–0.550 m")) << shown.toStdString();
  EXPECT_TRUE(panel.xTargetBox()->toolTip().contains("0.550"));
  // A restored set-point beyond the limits is clamped to them.
  RuntimeParameters p;
  p.setpoint[0] = 0.8;
  panel.setParameters(p);
  EXPECT_DOUBLE_EQ(panel.parameters().setpoint[0], 0.55);
  EXPECT_FALSE(panel.setpointPending());
}

}  // namespace
}  // namespace cranelab::ui

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QApplication::setOrganizationName("CraneLabTest");
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
