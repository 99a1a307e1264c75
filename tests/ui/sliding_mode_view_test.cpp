// The sliding-mode view (docs/gui.md, section 4.1), offscreen: its data model (which
// controllers have a sliding variable, e and ė from the samples, the window), band and line
// following ε and λ1 (also from the tuning panel through the main window), the chattering
// of a thin boundary layer on the core simulation and what the view draws of it, the dock
// remembered with the window's layout, and the replay's window at the slider's time. The
// view of both runs (sliding-mode-eps-2.png, sliding-mode-eps-0.001.png) and the replaying
// window (sliding-mode-replay.png) land in this build folder.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include "config/gains_json.h"
#include "fake_runtime_link.h"
#include "main_window.h"
#include "offscreen_window.h"
#include "panels/replay_bar.h"
#include "plots/phase_portrait_plot.h"
#include "plots/sliding_mode_trace.h"
#include "plots/sliding_mode_view.h"
#include "plots/sliding_surface_plot.h"
#include "recording/replay_loader.h"
#include "sim/closed_loop_simulation.h"
#include "tuning/gain_knob.h"
#include "tuning/tuning_panel.h"
#include "ui_settings.h"

namespace cranelab::ui {
namespace {

ControllerId id(const char* name) {
  return findController(name);
}

/// A controller's defaults with one parameter's components replaced.
ControllerSettings withValue(const char* controller, const char* key, double v0, double v1 = NAN) {
  ControllerSettings s = defaultControllerSettings(id(controller));
  const int at = parameterOffset(controllerInfo(s.controller).parameters, key);
  s.values[at] = v0;
  if (!std::isnan(v1)) s.values[at + 1] = v1;
  return s;
}

TelemetrySample sampleAt(double t, double x, double x_dot, double s1) {
  TelemetrySample s;
  s.t_s = t;
  s.q = Vec4(x, 1.0, 0.0, 0.0);
  s.qd = Vec4(x_dot, 0.2, 0.0, 0.0);
  s.reference = Vec2(0.3, 1.5);
  s.reference_velocity = Vec2(0.05, 0.1);
  s.diagnostics.head<2>() = Vec2(s1, -s1);
  s.fresh = true;
  s.state = LoopState::kRunning;
  s.controller = id("smc");
  return s;
}

TEST(SlidingModeModel, OnlyControllersWithSOneAndSTwoHaveASlidingVariable) {
  EXPECT_TRUE(hasSlidingVariable(id("smc")));
  EXPECT_TRUE(hasSlidingVariable(id("ismc")));
  for (const char* other : {"pid", "lqr", "none"}) EXPECT_FALSE(hasSlidingVariable(id(other)));
  const SlidingSurfaceParameters p =
      slidingSurfaceParameters(withValue("ismc", "lambda1", 3.0, 0.8));
  EXPECT_TRUE(p.has_surface);
  EXPECT_EQ(p.lambda1, Vec2(3.0, 0.8));
  EXPECT_DOUBLE_EQ(p.epsilon, 2.0) << "the shipped ε";
  EXPECT_DOUBLE_EQ(slidingSurfaceParameters(withValue("smc", "epsilon", 0.01)).epsilon, 0.01);
  EXPECT_FALSE(slidingSurfaceParameters(defaultControllerSettings(id("pid"))).has_surface);
  // The line s = 0 in the (e, ė) plane: ė = −λ1 e, per axis.
  EXPECT_DOUBLE_EQ(slidingLineRate(p, 0, 0.01), -0.03);
  EXPECT_DOUBLE_EQ(slidingLineRate(p, 1, -0.5), 0.4);
}

TEST(SlidingModeModel, ErrorsAndRatesComeFromTheSamplesAndUnknownsAreNaN) {
  const SlidingPoint p = slidingPointOf(sampleAt(1.0, 0.25, 0.02, 0.4));
  EXPECT_NEAR(p.e[0], -0.05, 1e-15);  // q − q_d
  EXPECT_NEAR(p.e[1], -0.5, 1e-15);
  EXPECT_NEAR(p.e_dot[0], -0.03, 1e-15);  // q̇ − q̇_d
  EXPECT_NEAR(p.e_dot[1], 0.1, 1e-15);
  EXPECT_EQ(p.s, Vec2(0.4, -0.4));
  TelemetrySample idle = sampleAt(1.0, 0.25, 0.02, 0.0);
  idle.state = LoopState::kIdle;  // the loop reports s = 0 then: not a sliding variable
  EXPECT_TRUE(std::isnan(slidingPointOf(idle).s[0]));
  EXPECT_FALSE(std::isnan(slidingPointOf(idle).e[0]));
  TelemetrySample held = sampleAt(1.0, 0.25, 0.02, 0.1);
  held.fresh = false;
  EXPECT_TRUE(std::isnan(slidingPointOf(held).e[0])) << "held, not measured";
  TelemetrySample no_reference = sampleAt(1.0, 0.25, 0.02, 0.1);
  no_reference.reference = Vec2(NAN, NAN);  // a simulation CSV without x_ref
  EXPECT_TRUE(std::isnan(slidingPointOf(no_reference).e[1]));
}

TEST(SlidingModeModel, TheTraceHoldsTheWindowAndStartsAfreshOnANewClock) {
  SlidingModeTrace trace(2.0);
  trace.append(std::vector{sampleAt(5.0, 0.3, 0.0, 0.0), sampleAt(6.0, 0.3, 0.0, 0.0)});
  EXPECT_EQ(trace.timeRange(), (TimeInterval{5.0, 7.0})) << "filling from the left";
  trace.clear();
  std::vector<TelemetrySample> samples;
  for (int k = 0; k <= 500; ++k)  // 5 s at 100 Hz, s alternating every 10 ms after 4 s
    samples.push_back(sampleAt(k * 0.01, 0.3, 0.0, k < 400 ? 0.5 : (k % 2 ? 0.01 : -0.01)));
  trace.append(samples);
  EXPECT_EQ(trace.size(), 201u) << "[3, 5] s";
  EXPECT_DOUBLE_EQ(trace.timeRange().begin, 3.0);
  EXPECT_EQ(trace.signChanges(0), 101) << "0.5 to -0.01 at 4 s, then every sample";
  EXPECT_EQ(trace.layerCrossings(0, 0.005), 101) << "each across a layer of ±0.005";
  EXPECT_EQ(trace.layerCrossings(0, 0.02), 0) << "inside ±0.02 it only wanders";
  EXPECT_DOUBLE_EQ(trace.largestSurface(0), 0.5);
  EXPECT_EQ(trace.controller(), id("smc"));
  trace.append(std::vector{sampleAt(0.0, 0.3, 0.0, 0.0)});  // a reconnect: t from 0 again
  EXPECT_EQ(trace.size(), 1u);
  trace.assign({samples.data(), 301});  // a replay at t = 3 s: [1, 3] s
  EXPECT_EQ(trace.size(), 201u);
  EXPECT_DOUBLE_EQ(trace[0].t_s, 1.0);
  EXPECT_DOUBLE_EQ(trace.newest().t_s, 3.0);
}

/// The view alone, shown at a size like the dock's.
struct ShownView {
  ShownView() {
    view.resize(1100, 300);
    view.show();
  }
  void paint() {
    view.grab();  // paints every plot now
  }
  SlidingModeView view;
};

TEST(SlidingModeView, BandAndLineFollowEpsilonAndLambdaOne) {
  ShownView v;
  std::vector<TelemetrySample> samples;
  for (int k = 0; k <= 1000; ++k)
    samples.push_back(
        sampleAt(k * 0.001, 0.29 + 0.01 * k / 1000.0, 0.01, 0.1 * std::sin(k * 0.01)));
  v.view.setControllerSettings(withValue("smc", "epsilon", 0.2));
  v.view.appendSamples(samples);
  v.paint();
  SlidingSurfacePlot& s1 = *v.view.surfacePlot();
  const double area = s1.axes(0).area.height();
  // s within ±0.1 m/s, the band ±0.2 m/s: the band is most of the axis.
  EXPECT_GT(s1.bandPixels(0), 0.8 * area);
  v.view.setControllerSettings(withValue("smc", "epsilon", 0.02));
  v.paint();
  const double thin = s1.bandPixels(0);
  EXPECT_LT(thin, 0.25 * area) << "ε 0.02 of an s of 0.1";
  EXPECT_GT(thin, 0.0);
  v.view.setControllerSettings(withValue("smc", "epsilon", 0.0));
  v.paint();
  EXPECT_EQ(s1.bandPixels(0), 0.0) << "ε = 0: sgn, no layer";
  EXPECT_TRUE(v.view.captionText().contains("sgn")) << v.view.captionText().toStdString();
  // The line's slope, read back in data units from the pixels drawn: −λ1.
  for (double l1 : {4.0, 1.5}) {
    v.view.setControllerSettings(withValue("smc", "lambda1", l1, 0.6));
    v.paint();
    const PhasePortraitPlot& px = *v.view.phasePortrait(0);
    const QLineF line = px.drawnLine();
    const PaintedAxes& a = px.axes();
    const double de = (line.dx() / a.area.width()) * (a.h.high - a.h.low);
    const double drate = (-line.dy() / a.area.height()) * (a.v.high - a.v.low);
    EXPECT_NEAR(drate / de, -l1, 1e-6 * l1);
    EXPECT_GT(px.drawnSegments(), 10) << "the trail";
  }
}

TEST(SlidingModeView, OtherControllersAreToldToHaveNoSlidingVariable) {
  ShownView v;
  v.view.setCurrentController(id("pid"));
  EXPECT_FALSE(v.view.showsSurface());
  EXPECT_TRUE(v.view.captionText().contains("PID: no sliding variable"));
  EXPECT_FALSE(v.view.surfacePlot()->isVisible());
  // A sample names the controller that produced it: that one is shown.
  v.view.appendSamples({sampleAt(0.0, 0.3, 0.0, 0.0)});
  EXPECT_TRUE(v.view.showsSurface());
  EXPECT_TRUE(v.view.surfacePlot()->isVisible());
}

TEST(SlidingModeView, NothingIsKeptWhileHidden) {
  SlidingModeView view;  // never shown
  view.appendSamples({sampleAt(0.0, 0.3, 0.0, 0.1), sampleAt(0.001, 0.3, 0.0, 0.1)});
  EXPECT_TRUE(view.trace().empty());
}

// ---- Chattering: the core simulation of the paper's SMC, with a wide and a thin layer.

struct ChatterRun {
  std::vector<TelemetrySample> samples;
  int s1_sign_changes_last_5s = 0;
  int fx_sign_changes_last_5s = 0;
};

int signChanges(const std::vector<double>& v) {
  int n = 0;
  for (std::size_t k = 1; k < v.size(); ++k)
    if (v[k] * v[k - 1] < 0.0) ++n;
  return n;
}

/// SMC (eq. 14, friction in the plant only), x 0 -> 0.3 m, θ 0 -> 135°, 15 s at 1 ms.
ChatterRun runSmc(double epsilon) {
  SimulationConfig c;
  c.controller = withValue("smc", "epsilon", epsilon);
  c.duration_s = 15.0;
  ChatterRun run;
  std::vector<double> s1, fx;
  ClosedLoopSimulation sim(c);
  const SimulationOutcome outcome = sim.run([&](const Sample& k) {
    TelemetrySample s;
    s.t_s = k.t;
    s.q = k.x.q;
    s.qd = k.x.qd;
    s.reference = k.reference.position;
    s.reference_velocity = k.reference.velocity;
    s.force = k.force;
    s.diagnostics = k.diagnostics;
    s.fresh = true;
    s.state = LoopState::kRunning;
    s.controller = id("smc");
    run.samples.push_back(s);
    if (k.t >= 10.0) {
      s1.push_back(k.diagnostics[0]);
      fx.push_back(k.force[0]);
    }
  });
  EXPECT_TRUE(outcome.completed()) << outcome.message;
  run.s1_sign_changes_last_5s = signChanges(s1);
  run.fx_sign_changes_last_5s = signChanges(fx);
  return run;
}

TEST(SlidingModeChattering, AThinLayerChattersAWideOneDoesNotAndTheViewDrawsIt) {
  const ChatterRun wide = runSmc(2.0), thin = runSmc(0.001);
  std::printf("s_1 sign changes in the last 5 s: eps 2: %d, eps 0.001: %d (F_x: %d, %d)\n",
              wide.s1_sign_changes_last_5s, thin.s1_sign_changes_last_5s,
              wide.fx_sign_changes_last_5s, thin.fx_sign_changes_last_5s);
  EXPECT_EQ(wide.s1_sign_changes_last_5s, 0) << "inside a wide layer s settles";
  EXPECT_EQ(wide.fx_sign_changes_last_5s, 0);
  EXPECT_GE(thin.s1_sign_changes_last_5s, 500) << "a thin layer: s switches (5000: every step)";
  EXPECT_GE(thin.fx_sign_changes_last_5s, 500) << "and so does the force";

  double band[2] = {0, 0}, area[2] = {0, 0};
  int changes[2] = {0, 0}, crossings[2] = {0, 0};
  double largest_s1[2] = {0, 0};
  int index = 0;
  for (const ChatterRun* run : {&wide, &thin}) {
    ShownView v;
    v.view.setControllerSettings(withValue("smc", "epsilon", run == &wide ? 2.0 : 0.001));
    v.view.appendSamples(run->samples);
    v.paint();
    EXPECT_EQ(v.view.trace().size(), 10001u) << "the last 10 s at 1 kHz";
    SlidingSurfacePlot& s1 = *v.view.surfacePlot();
    band[index] = s1.bandPixels(0);
    area[index] = s1.axes(0).area.height();
    changes[index] = v.view.trace().signChanges(0);
    crossings[index] = v.view.trace().layerCrossings(0, run == &wide ? 2.0 : 0.001);
    largest_s1[index] = v.view.trace().largestSurface(0);
    EXPECT_GT(s1.drawnPoints(0), 200) << "a point or two per pixel column";
    EXPECT_GT(v.view.phasePortrait(0)->drawnSegments(), 20);
    v.view.grab().save(QString(CRANELAB_TEST_OUTPUT_DIR) +
                       (run == &wide ? "/sliding-mode-eps-2.png" : "/sliding-mode-eps-0.001.png"));
    ++index;
  }
  // The view counts the sign changes of its window (10 s) as the test does of the last 5 s.
  EXPECT_GE(changes[1], thin.s1_sign_changes_last_5s);
  EXPECT_LE(changes[0], 2);
  // What the strip's title counts: s jumping from one edge of the layer to beyond the other.
  EXPECT_EQ(crossings[0], 0);
  EXPECT_GE(crossings[1], 2000) << "most steps of the window (8864 of 10000 when written)";
  EXPECT_GT(band[0], 0.9 * area[0]) << "ε = 2: s never leaves the band";
  // ε = 0.001: a sliver about zero, which the chattering s overshoots (K·dt > ε).
  EXPECT_LT(band[1], 0.35 * area[1]);
  EXPECT_GT(band[1], 0.0);
  EXPECT_GT(largest_s1[1], 2 * 0.001);
}

// ---- In the main window: the tuning panel's values and the replay's time.

TEST(SlidingModeInTheWindow, ADockHiddenAtFirstThatFollowsTheTuningPanel) {
  test::FakeRuntimeLink link;
  link.connect("sim", nullptr);
  MainWindow window(link, PresetIo{}, test::offscreenWindow());
  window.show();
  QDockWidget* dock = window.slidingModeDock();
  ASSERT_NE(dock, nullptr);
  EXPECT_EQ(dock->objectName(), "slidingModeDock") << "saved with the window state";
  EXPECT_FALSE(dock->isVisible()) << "hidden by default";
  dock->toggleViewAction()->trigger();  // View → Panels → Sliding mode
  EXPECT_TRUE(dock->isVisible());
  SlidingModeView& view = *window.slidingModeView();
  EXPECT_EQ(view.shownParameters().controller, id("ismc")) << "the shipped controller";
  window.tuningPanel()->knob("epsilon")->spinBox()->setValue(0.5);
  EXPECT_DOUBLE_EQ(view.shownParameters().epsilon, 0.5) << "a knob moves the band";
  window.tuningPanel()->knob("lambda1", 1)->spinBox()->setValue(1.1);
  EXPECT_DOUBLE_EQ(view.shownParameters().lambda1[1], 1.1) << "and the line";
  window.tuningPanel()->selectController(id("lqr"));
  EXPECT_FALSE(view.showsSurface());
  EXPECT_TRUE(view.captionText().contains("LQR: no sliding variable"));
  window.tuningPanel()->selectController(id("smc"));
  EXPECT_TRUE(view.showsSurface());
  EXPECT_DOUBLE_EQ(view.shownParameters().epsilon, 2.0) << "SMC's own ε";
}

TEST(SlidingModeInTheWindow, TheDockIsRememberedWithTheWindowsLayout) {
  QFile::remove(settingsFilePath());
  MainWindowOptions o = test::offscreenWindow();
  o.restore_settings = true;
  {
    test::FakeRuntimeLink link;
    MainWindow window(link, PresetIo{}, o);
    window.show();
    window.slidingModeDock()->show();
    window.close();  // saves the settings
  }
  test::FakeRuntimeLink link;
  MainWindow window(link, PresetIo{}, o);
  window.show();
  EXPECT_TRUE(window.slidingModeDock()->isVisible()) << "shown at the last close";
  window.slidingModeDock()->hide();
  window.close();
  MainWindow again(link, PresetIo{}, o);
  again.show();
  EXPECT_FALSE(again.slidingModeDock()->isVisible()) << "hidden at the last close";
  QFile::remove(settingsFilePath());
}

/// A recording of 3 s at 1 ms whose x approaches x_ref = 0.3 m; s_1 as the diag_1 column.
QString writeRecording(const QTemporaryDir& dir) {
  const QString path = dir.filePath("run.csv");
  QFile csv(path);
  EXPECT_TRUE(csv.open(QIODevice::WriteOnly));
  csv.write(
      "t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta,"
      "diag_1,diag_2,loop_period_us,fault,fresh,controller,x_ref,theta_ref\n");
  for (int k = 0; k <= 3000; ++k) {
    const double t = k * 0.001, e = -0.1 * std::exp(-t), e_dot = 0.1 * std::exp(-t);
    csv.write(QString("%1,%2,1,0,0,%3,0,0,0,1,0,0.1,0,%4,0,1000.0,none,1,smc,0.3,1\n")
                  .arg(t, 0, 'f', 6)
                  .arg(0.3 + e, 0, 'g', 12)
                  .arg(e_dot, 0, 'g', 12)
                  .arg(e_dot + 4.0 * e, 0, 'g', 12)
                  .toUtf8());
  }
  return path;
}

TEST(SlidingModeInTheWindow, AReplayShowsTheWindowUpToTheSlidersTime) {
  QTemporaryDir dir;
  test::FakeRuntimeLink link;
  recording::FileRecordingSource recordings;
  MainWindow window(link, PresetIo{}, test::offscreenWindow());
  window.setRecordingSource(&recordings);
  window.show();
  window.slidingModeDock()->show();
  ASSERT_TRUE(window.openRecording(writeRecording(dir)));
  const SlidingModeTrace& trace = window.slidingModeView()->trace();
  ASSERT_EQ(trace.size(), 1u) << "at the replay's start";
  window.replayBar()->setTime(1.5);
  EXPECT_EQ(trace.size(), 1501u) << "the samples up to the slider, [0, 1.5] s";
  EXPECT_DOUBLE_EQ(trace.newest().t_s, 1.5);
  EXPECT_EQ(trace.controller(), id("smc")) << "the recording's controller";
  EXPECT_NEAR(trace.newest().e[0], -0.1 * std::exp(-1.5), 1e-9);
  EXPECT_NEAR(trace.newest().e_dot[0], 0.1 * std::exp(-1.5), 1e-6) << "q̇ − dx_ref/dt (= 0)";
  EXPECT_NEAR(trace.newest().s[0], -0.3 * std::exp(-1.5), 1e-9);
  // The recording's controller with the panel's values for it: a knob moves the band.
  window.tuningPanel()->selectController(id("smc"));
  window.tuningPanel()->knob("epsilon")->spinBox()->setValue(0.25);
  EXPECT_DOUBLE_EQ(window.slidingModeView()->shownParameters().epsilon, 0.25);
  // Hidden and shown again at another time: the window there, not what it had.
  window.slidingModeDock()->hide();
  window.replayBar()->setTime(2.0);
  EXPECT_DOUBLE_EQ(trace.newest().t_s, 1.5) << "hidden: nothing done";
  window.slidingModeDock()->show();
  EXPECT_DOUBLE_EQ(trace.newest().t_s, 2.0);
  window.grab().save(QString(CRANELAB_TEST_OUTPUT_DIR) + "/sliding-mode-replay.png");
  window.leaveReplay();
  EXPECT_TRUE(trace.empty());
}

/// The side file of run.csv: SMC with ε = 0.7 at the start, a knob step to ε = 1.2 at 1.5 s.
void writeSideFileWithGains(const QTemporaryDir& dir) {
  ControllerSettings smc = defaultControllerSettings(id("smc"));
  const auto gains = [&](double epsilon) {
    QJsonObject g = config::parametersToJson(smc);
    g["epsilon"] = epsilon;
    return QJsonObject{{"controller", "smc"}, {"gains", g}};
  };
  const QJsonObject side{
      {"software", "CraneLab"},
      {"parameters", gains(0.7)},
      {"events", QJsonArray{QJsonObject{{"t_s", 1.5}, {"event", "parameters"},
                                        {"detail", gains(1.2)}}}}};
  QFile f(dir.filePath("run.json"));
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(QJsonDocument(side).toJson());
}

TEST(SlidingModeInTheWindow, AReplayTakesTheGainsItsSideFileRecordedAtEachTime) {
  QTemporaryDir dir;
  test::FakeRuntimeLink link;
  recording::FileRecordingSource recordings;
  MainWindow window(link, PresetIo{}, test::offscreenWindow());
  window.setRecordingSource(&recordings);
  window.show();
  window.slidingModeDock()->show();
  const QString csv = writeRecording(dir);
  writeSideFileWithGains(dir);
  window.tuningPanel()->selectController(id("smc"));
  window.tuningPanel()->knob("epsilon")->spinBox()->setValue(0.25);
  ASSERT_TRUE(window.openRecording(csv));
  const SlidingModeView& view = *window.slidingModeView();
  window.replayBar()->setTime(1.0);
  EXPECT_DOUBLE_EQ(view.shownParameters().epsilon, 0.7) << "the side file's, not the panel's";
  window.replayBar()->setTime(2.0);
  EXPECT_DOUBLE_EQ(view.shownParameters().epsilon, 1.2) << "the knob step at 1.5 s";
  window.tuningPanel()->knob("epsilon")->spinBox()->setValue(0.3);
  EXPECT_DOUBLE_EQ(view.shownParameters().epsilon, 1.2) << "the recording's values stand";
  window.replayBar()->setTime(1.0);
  EXPECT_DOUBLE_EQ(view.shownParameters().epsilon, 0.7) << "back before the step";
  window.leaveReplay();
  EXPECT_DOUBLE_EQ(view.shownParameters().epsilon, 0.3) << "live: the panel's again";
}

}  // namespace
}  // namespace cranelab::ui

int main(int argc, char** argv) {
  const QTemporaryDir config_home;  // the window's settings are never the user's
  qputenv("XDG_CONFIG_HOME", config_home.path().toUtf8());
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QApplication::setOrganizationName("CraneLabSlidingModeTest");
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
