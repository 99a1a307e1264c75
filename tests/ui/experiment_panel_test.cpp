// The GUI's Experiment panel on the real session and simulator (offscreen, no GL): load a
// file, run it to its end, abort one with emergency-stop semantics, and what the panel
// shows and offers meanwhile (docs/experiments.md, docs/gui.md). The rendered panel of a
// running experiment lands in this build folder.
#include <gtest/gtest.h>
#include <QApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>

#include "config/experiment_json.h"
#include "main_window.h"
#include "offscreen_window.h"
#include "panels/experiment_panel.h"
#include "session/runtime_session.h"

namespace cranelab::ui {
namespace {

QString writeFile(const QTemporaryDir& dir, const char* name, const char* json) {
  const QString path = dir.filePath(name);
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(json);
  return path;
}

/// Polls the event loop until `done` or `timeout_ms`.
template <typename Condition>
bool waitFor(Condition done, int timeout_ms) {
  for (int waited = 0; waited < timeout_ms; waited += 50) {
    if (done()) return true;
    QTest::qWait(50);
  }
  return done();
}

/// A session on the simulator with its recordings in `dir`, and its window.
struct Bench {
  explicit Bench(const QTemporaryDir& dir)
      : session(config(dir)), window(session, PresetIo{}, test::offscreenWindow()) {
    std::string error;
    EXPECT_TRUE(session.connect("sim", &error)) << error;
    window.show();
  }
  static app::SessionConfig config(const QTemporaryDir& dir) {
    app::SessionConfig c;
    c.recording_folder = dir.path().toStdString();
    return c;
  }
  ExperimentPanel& panel() { return *window.experimentPanel(); }
  app::RuntimeSession session;
  MainWindow window;
};

QJsonObject sideFileOf(const std::string& csv) {
  QFile f(QString::fromStdString(csv).replace(".csv", ".json"));
  EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << csv;
  return QJsonDocument::fromJson(f.readAll()).object();
}

constexpr const char* kShort = R"({"format": "cranelab-experiment", "version": 1, "name": "short",
  "steps": [{"controller": "ismc"}, {"move": {"x_m": 0.1, "theta_deg": 10}},
            {"wait": {"s": 0.6}}, {"push": {"axis": "beta", "rate_deg_s": 5}},
            {"wait": {"s": 0.6}}, {"mark": "end"}]})";

TEST(ExperimentPanel, RunsALoadedFileToItsEndAndGivesTheOperatorsSetPointBack) {
  QTemporaryDir dir;
  Bench b(dir);
  EXPECT_FALSE(b.panel().runButton()->isEnabled()) << "nothing loaded yet";
  ASSERT_TRUE(b.window.loadExperiment(writeFile(dir, "short.json", kShort)));
  ASSERT_TRUE(waitFor([&] { return b.panel().runButton()->isEnabled(); }, 1000));
  EXPECT_FALSE(b.panel().abortButton()->isEnabled());
  b.window.runExperiment();
  ASSERT_TRUE(waitFor([&] { return b.panel().abortButton()->isEnabled(); }, 2000))
      << "Abort is offered while it runs";
  EXPECT_FALSE(b.panel().runButton()->isEnabled());
  EXPECT_FALSE(b.panel().openButton()->isEnabled());
  EXPECT_TRUE(b.panel().stepLabel()->text().contains("of 6"))
      << b.panel().stepLabel()->text().toStdString();
  // A knob or set-point sent meanwhile is held, not planned as a move mid-protocol.
  const std::uint64_t version_before = b.session.status().parameter_version;
  RuntimeParameters knob = b.session.parameters();
  knob.setpoint = Vec2(0.45, 1.0);
  b.session.setParameters(knob);
  QTest::qWait(100);
  EXPECT_EQ(b.session.status().parameter_version, version_before);
  b.panel().grab().save(QString(CRANELAB_TEST_OUTPUT_DIR) + "/experiment-panel-running.png");
  const std::string recording = b.session.currentRecording();
  ASSERT_TRUE(waitFor([&] { return b.panel().stepLabel()->text() == "Completed"; }, 10000))
      << b.panel().stepLabel()->text().toStdString();
  EXPECT_EQ(b.panel().progressBar()->value(), 6);
  EXPECT_TRUE(waitFor([&] { return b.session.status().state == LoopState::kIdle; }, 2000))
      << "the run ends with the experiment (stop ramp)";
  // The experiment moved the set-point; the operator's own set goes back to the loop (a
  // new version of it) once the drives are off.
  EXPECT_TRUE(waitFor([&] { return b.session.status().parameter_version > version_before; }, 2000))
      << "version " << b.session.status().parameter_version << " after " << version_before;
  b.session.disconnect();  // closes the recording
  const QJsonObject side = sideFileOf(recording);
  EXPECT_EQ(side["experiment"].toObject()["name"].toString(), "short");
  int step_events = 0;
  for (const auto& e : side["events"].toArray()) step_events += e.toObject().contains("kind");
  EXPECT_EQ(step_events, 2 + 2 * 6) << "start and end of the experiment and of every step";
}

/// (event, step, kind, repetition, outcome) and the time from the experiment's start.
std::vector<std::pair<std::string, double>> relativeEvents(const QJsonObject& side) {
  std::vector<std::pair<std::string, double>> out;
  double t0 = 0.0;
  for (const auto& v : side["events"].toArray()) {
    const QJsonObject e = v.toObject();
    if (!e.contains("kind")) continue;
    if (e["event"] == "experiment_start") t0 = e["t"].toDouble();
    const QString key =
        QString("%1 %2 %3 %4 %5")
            .arg(e["event"].toString(), QString::number(e["step"].toInt(-1)), e["kind"].toString(),
                 QString::number(e["repetition"].toInt()), e["outcome"].toString());
    out.emplace_back(key.toStdString(), e["t"].toDouble() - t0);
  }
  return out;
}

/// The offline runner in-process: `cranelab simulate --experiment`'s session (free-running
/// loop on the simulator, drives on at the first step) to its end; its side file.
QJsonObject offlineRun(const QTemporaryDir& dir, const std::string& path) {
  app::SessionConfig c = Bench::config(dir);
  c.loop.timing = LoopTiming::kFreeRun;
  c.loop.free_run_waits_for_telemetry = true;
  c.loop.start_at_launch = true;
  Experiment plan = config::loadExperiment(path, c.params);
  const auto nominal = makePlantModel(c.loop.nominal_model, c.params);
  const RuntimeParameters p;
  EXPECT_EQ(prepareExperiment(&plan, *nominal, p.controller, p.setpoint), "");
  ExperimentSequencer sequencer(plan);
  app::RuntimeSession session(c);
  session.setExperiment(&sequencer);
  const std::string csv = dir.filePath("offline.csv").toStdString();
  session.recordNextRunTo(csv);
  std::string error;
  EXPECT_TRUE(session.connect("sim", &error)) << error;
  EXPECT_TRUE(session.start(&error)) << error;
  std::vector<TelemetrySample> discard;
  while (!sequencer.finished()) {
    discard.clear();
    session.drainTelemetry(&discard);
    QTest::qWait(5);
  }
  session.disconnect();
  return sideFileOf(csv);
}

TEST(ExperimentPanel, TheGuiRunGivesTheEventsOfTheOfflineRunner) {
  QTemporaryDir dir;
  const std::string protocol =
      std::string(CRANELAB_SOURCE_DIR) + "/tests/cli/experiments/short-protocol.json";
  const auto offline = relativeEvents(offlineRun(dir, protocol));
  Bench b(dir);
  ASSERT_TRUE(b.window.loadExperiment(QString::fromStdString(protocol)));
  b.window.runExperiment();
  ASSERT_TRUE(waitFor([&] { return b.panel().abortButton()->isEnabled(); }, 2000));
  const std::string recording = b.session.currentRecording();
  ASSERT_TRUE(waitFor([&] { return b.panel().stepLabel()->text() == "Completed"; }, 30000));
  const std::uint64_t overruns = b.session.status().overruns;
  b.session.disconnect();
  const auto gui = relativeEvents(sideFileOf(recording));
  ASSERT_EQ(gui.size(), offline.size());
  // One step (1 ms) when the real-time loop kept time; else 5 ms more per overrun, as the
  // command line's test allows (tests/cli/experiment_test.py).
  const double tolerance = 0.001 + 0.005 * static_cast<double>(overruns) + 1e-9;
  for (std::size_t i = 0; i < gui.size(); ++i) {
    EXPECT_EQ(gui[i].first, offline[i].first) << i;
    EXPECT_NEAR(gui[i].second, offline[i].second, tolerance) << gui[i].first;
  }
}

TEST(ExperimentPanel, AbortIsAnEmergencyStopAndTheExperimentEndsAborted) {
  QTemporaryDir dir;
  Bench b(dir);
  ASSERT_TRUE(b.window.loadExperiment(writeFile(dir, "long.json", R"({"format":
      "cranelab-experiment", "version": 1, "steps": [{"move": {"x_m": 0.2, "theta_deg": 30}},
      {"wait": {"s": 60}}]})")));
  b.window.runExperiment();
  ASSERT_TRUE(waitFor([&] { return b.panel().abortButton()->isEnabled(); }, 2000));
  QTest::mouseClick(b.panel().abortButton(), Qt::LeftButton);
  EXPECT_TRUE(waitFor([&] { return b.session.status().state == LoopState::kEstopped; }, 1000))
      << "latched until Reset";
  EXPECT_TRUE(waitFor(
      [&] { return b.panel().stepLabel()->text() == "Did not complete: stopped in step 2 of 2"; },
      1000))
      << b.panel().stepLabel()->text().toStdString();
  EXPECT_EQ(b.panel().progressBar()->value(), 1) << "the move was done, the wait was not";
  EXPECT_FALSE(b.panel().runButton()->isEnabled()) << "not while the e-stop is latched";
}

TEST(ExperimentPanel, ABadFileIsShownWithItsStepAndFieldAndTheLoadedOneStays) {
  QTemporaryDir dir;
  Bench b(dir);
  ASSERT_TRUE(b.window.loadExperiment(writeFile(dir, "short.json", kShort)));
  EXPECT_FALSE(b.window.loadExperiment(writeFile(dir, "bad.json", R"({"format":
      "cranelab-experiment", "version": 1, "steps": [{"wait": {"s": -1}}]})")));
  const QList<QLabel*> labels = b.panel().findChildren<QLabel*>();
  const bool shown = std::any_of(labels.begin(), labels.end(), [](QLabel* l) {
    return l->text().contains("step 0 (wait): field 's' must be seconds in [0, 86400], not -1");
  });
  EXPECT_TRUE(shown);
  EXPECT_TRUE(std::any_of(labels.begin(), labels.end(), [](QLabel* l) {
    return l->text().startsWith("short (6 steps)");
  })) << "the file loaded before stays";
}

TEST(ExperimentPanel, RunIsRefusedWhileTheDrivesAreOn) {
  QTemporaryDir dir;
  Bench b(dir);
  ASSERT_TRUE(b.window.loadExperiment(writeFile(dir, "short.json", kShort)));
  std::string why;
  ASSERT_TRUE(b.session.start(&why)) << why;
  ASSERT_TRUE(waitFor([&] { return b.session.status().state == LoopState::kRunning; }, 1000));
  ExperimentControls* controls = b.session.experimentControls();
  ASSERT_NE(controls, nullptr);
  EXPECT_FALSE(controls->run(&why));
  EXPECT_EQ(why, "the drives are on (or a fault is latched): stop or reset first");
}

}  // namespace
}  // namespace cranelab::ui

int main(int argc, char** argv) {
  const QTemporaryDir config_home;
  qputenv("XDG_CONFIG_HOME", config_home.path().toUtf8());
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
