// Replaying a recording in the main window (docs/gui.md, "Replaying a recording"),
// offscreen on the real session: the live loop is disconnected and it shows, the plots hold
// the whole file, the slider and play move the replay's clock at the chosen speed, a run
// in progress refuses it, older files without some columns open, a bad file is named, and
// "Back to live" connects again. The replaying window lands in this build folder.
#include <gtest/gtest.h>
#include <QFile>
#include <QPushButton>
#include <QSlider>
#include <QStatusBar>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>
#include <QTextDocument>
#include <cmath>

#include "main_window.h"
#include "offscreen_window.h"
#include "panels/replay_bar.h"
#include "plots/live_plot_panel.h"
#include "recording/replay_loader.h"
#include "session/runtime_session.h"

namespace cranelab::ui {
namespace {

/// A recording of the loop's columns, 3 s at 1 ms: the trolley moving 0.05 -> 0.35 m.
QString writeRecording(const QTemporaryDir& dir, bool with_side_file = true) {
  const QString path = dir.filePath("run.csv");
  QFile csv(path);
  EXPECT_TRUE(csv.open(QIODevice::WriteOnly));
  csv.write(
      "t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta,"
      "diag_1,diag_2,loop_period_us,fault,fresh,controller,x_ref,theta_ref\n");
  for (int k = 0; k <= 3000; ++k) {
    const double t = k * 0.001, x = 0.05 + 0.1 * t;
    csv.write(QString("%1,%2,0,%3,0,0.1,0,0,0,1,0,0.1,0,0,0,1000.0,none,1,ismc,%4,0\n")
                  .arg(t, 0, 'f', 6)
                  .arg(x, 0, 'g', 9)
                  .arg(0.01 * std::sin(6.0 * t), 0, 'g', 9)
                  .arg(std::min(0.35, x + 0.01), 0, 'g', 9)
                  .toUtf8());
  }
  if (with_side_file) {
    QFile side(dir.filePath("run.json"));
    EXPECT_TRUE(side.open(QIODevice::WriteOnly));
    side.write(R"({"software": "CraneLab", "backend": "simulator", "samples": 3001,
      "parameters": {"controller": "ismc"}, "events": [{"event": "step_end", "t": 1.5,
      "step": 2, "kind": "mark", "label": "half", "outcome": "done", "repetition": 0}]})");
  }
  return path;
}

struct Bench {
  explicit Bench(const QTemporaryDir& dir)
      : session(config(dir)), window(session, PresetIo{}, options()) {
    window.setRecordingSource(&recordings);
    window.show();
  }
  static app::SessionConfig config(const QTemporaryDir& dir) {
    app::SessionConfig c;
    c.recording_folder = dir.filePath("recordings").toStdString();
    return c;
  }
  static MainWindowOptions options() {
    MainWindowOptions o = test::offscreenWindow();
    o.connect_simulator = true;  // live on the simulator, as the GUI starts
    return o;
  }
  app::RuntimeSession session;
  recording::FileRecordingSource recordings;
  MainWindow window;
};

TEST(Replay, ARecordingReplacesTheLiveViewAndTheLoopIsDisconnected) {
  QTemporaryDir dir;
  Bench b(dir);
  ASSERT_TRUE(b.session.connected());
  ASSERT_TRUE(b.window.openRecording(writeRecording(dir)));
  EXPECT_TRUE(b.window.replaying());
  EXPECT_FALSE(b.session.connected()) << "the live loop is not touched while replaying";
  EXPECT_TRUE(b.window.replayBar()->isVisible());
  EXPECT_TRUE(b.window.statusBar()->currentMessage().contains("the live loop is disconnected"));
  EXPECT_TRUE(b.window.statusBar()->currentMessage().contains("ismc, simulator"));
  const SignalHistory& h = b.window.plots()->history();
  ASSERT_EQ(h.size(), 3001) << "every row of the file";
  EXPECT_DOUBLE_EQ(h.time(1500), 1.5);
  EXPECT_NEAR(h.channel(Channel::kX)[3000], 0.35, 1e-6);  // the history keeps floats
  EXPECT_NEAR(h.channel(Channel::kXd)[0], 0.06, 1e-6) << "the reference column";
  b.window.plots()->refresh();
  const TimeInterval shown = b.window.plots()->shownTimeRange();
  EXPECT_LE(shown.begin, 0.0);
  EXPECT_GE(shown.end, 3.0) << "the whole recording is shown";
  b.window.grab().save(QString(CRANELAB_TEST_OUTPUT_DIR) + "/replay-window.png");
}

TEST(Replay, TheSliderAndPlayMoveTheClockAtTheChosenSpeed) {
  QTemporaryDir dir;
  Bench b(dir);
  ASSERT_TRUE(b.window.openRecording(writeRecording(dir)));
  ReplayBar& bar = *b.window.replayBar();
  EXPECT_DOUBLE_EQ(bar.time(), 0.0);
  bar.slider()->setValue(bar.slider()->maximum() / 2);
  EXPECT_NEAR(bar.time(), 1.5, 1e-3);
  bar.setTime(0.0);
  bar.setSpeed(4.0);
  QTest::mouseClick(bar.playButton(), Qt::LeftButton);
  // The button says what a click does next, with the style's icon (no font glyph needed).
  EXPECT_EQ(bar.playButton()->text(), "Pause");
  EXPECT_FALSE(bar.playButton()->icon().isNull());
  QTest::qWait(400);
  bar.setPlaying(false);
  EXPECT_EQ(bar.playButton()->text(), "Play");
  // 0.4 s of wall time at 4x: 1.6 s of the recording (timers on a shared machine: +-0.6 s).
  EXPECT_NEAR(bar.time(), 1.6, 0.6);
  bar.setTime(2.9);
  bar.setPlaying(true);
  QTest::qWait(300);
  EXPECT_FALSE(bar.playing()) << "stops at the end";
  EXPECT_DOUBLE_EQ(bar.time(), 3.0);
}

/// A copy of the recording at `path` with its times shifted by `shift_s` and x offset by
/// `dx` (another run of the same protocol that started later), with an experiment start.
QString shiftedCopy(const QTemporaryDir& dir, const QString& path, const char* name, double shift_s,
                    double dx, double experiment_start_s) {
  QFile in(path);
  EXPECT_TRUE(in.open(QIODevice::ReadOnly));
  const QString out_path = dir.filePath(name);
  QFile out(out_path);
  EXPECT_TRUE(out.open(QIODevice::WriteOnly));
  out.write(in.readLine());  // the header
  while (!in.atEnd()) {
    QStringList cells = QString::fromUtf8(in.readLine()).trimmed().split(',');
    cells[0] = QString::number(cells[0].toDouble() + shift_s, 'f', 6);
    cells[1] = QString::number(cells[1].toDouble() + dx, 'g', 9);
    out.write((cells.join(',') + "\n").toUtf8());
  }
  QFile side(QString(out_path).replace(".csv", ".json"));
  EXPECT_TRUE(side.open(QIODevice::WriteOnly));
  side.write(
      QString(R"({"events": [{"event": "experiment_start", "t": %1, "kind": "experiment"}]})")
          .arg(experiment_start_s)
          .toUtf8());
  return out_path;
}

TEST(Replay, OverlaidRunsAreDrawnAlignedAtTheExperimentsStartUpToSixRuns) {
  QTemporaryDir dir;
  Bench b(dir);
  const QString first = writeRecording(dir);
  // The main run's experiment starts at 0.5 s; the other's at 2.5 s, its rows 2 s later.
  QFile side(dir.filePath("run.json"));
  ASSERT_TRUE(side.open(QIODevice::WriteOnly));
  side.write(R"({"events": [{"event": "experiment_start", "t": 0.5, "kind": "experiment"}]})");
  side.close();
  const QString later = shiftedCopy(dir, first, "later.csv", 2.0, 0.02, 2.5);
  EXPECT_FALSE(b.window.overlayRecording(later)) << "only over a replay";
  ASSERT_TRUE(b.window.openRecording(first));
  ASSERT_TRUE(b.window.overlayRecording(later));
  const QString message = b.window.statusBar()->currentMessage();
  EXPECT_TRUE(message.contains("aligned at the experiment's start")) << message.toStdString();
  EXPECT_TRUE(message.contains("shifted -2.000 s")) << message.toStdString();
  LivePlotPanel& plots = *b.window.plots();
  EXPECT_EQ(plots.overlayCount(), 1);
  EXPECT_TRUE(b.window.replayBar()->overlaysText().contains("2: later.csv"));
  plots.refresh();
  // Aligned, the overlaid x is the main one 2 cm higher over the same times: its top
  // (0.37 m) widens the axis above the main run's 0.35 m.
  EXPECT_GE(plots.shownValueRange(0).high, 0.37) << plots.shownValueRange(0).high;
  // The SVG export draws the overlay, in its colour (orange).
  const QString svg = dir.filePath("overlay.svg");
  ASSERT_EQ(plots.exportSvg(svg), "");
  QFile svg_file(svg);
  ASSERT_TRUE(svg_file.open(QIODevice::ReadOnly));
  EXPECT_TRUE(svg_file.readAll().contains(LivePlotPanel::overlayColor(0).name().toUtf8()));
  for (int k = 1; k < LivePlotPanel::kMaxOverlays; ++k)
    ASSERT_TRUE(b.window.overlayRecording(later));
  EXPECT_EQ(plots.overlayCount(), 5);
  EXPECT_FALSE(b.window.overlayRecording(later)) << "six runs at most";
  EXPECT_TRUE(b.window.statusBar()->currentMessage().contains("6 runs are shown already"));
  b.window.grab().save(QString(CRANELAB_TEST_OUTPUT_DIR) + "/replay-overlay-window.png");
  b.window.leaveReplay();
  EXPECT_EQ(plots.overlayCount(), 0);
}

TEST(Replay, BackToLiveConnectsAgain) {
  QTemporaryDir dir;
  Bench b(dir);
  ASSERT_TRUE(b.window.openRecording(writeRecording(dir)));
  QTest::mouseClick(b.window.replayBar()->liveButton(), Qt::LeftButton);
  EXPECT_FALSE(b.window.replaying());
  EXPECT_TRUE(b.session.connected());
  EXPECT_FALSE(b.window.replayBar()->isVisible());
  EXPECT_LT(b.window.plots()->history().size(), 3001) << "the recording's samples are gone";
}

TEST(Replay, RefusedWhileTheDrivesAreOn) {
  QTemporaryDir dir;
  Bench b(dir);
  std::string why;
  ASSERT_TRUE(b.session.start(&why)) << why;
  for (int i = 0; i < 40 && b.session.status().state != LoopState::kRunning; ++i) QTest::qWait(25);
  EXPECT_FALSE(b.window.openRecording(writeRecording(dir)));
  EXPECT_TRUE(b.session.connected());
  EXPECT_TRUE(b.window.statusBar()->currentMessage().contains("the drives are on"));
}

TEST(Replay, AnOlderFileWithoutSideFileOrLoopColumnsOpens) {
  QTemporaryDir dir;
  Bench b(dir);
  // `cranelab simulate --out` of a plain step: s_1,s_2, no fresh/fault/controller/reference.
  const QString path = dir.filePath("sim.csv");
  QFile csv(path);
  ASSERT_TRUE(csv.open(QIODevice::WriteOnly));
  csv.write(
      "t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta,s_1,s_2\n"
      "0.000000,0,0,0,0,0,0,0,0,1,2,0.1,0.2,0.5,0.6\n"
      "0.001000,0.001,0,0,0,0,0,0,0,1,2,0.1,0.2,0.5,0.6\n");
  csv.close();
  ASSERT_TRUE(b.window.openRecording(path));
  EXPECT_EQ(b.window.plots()->history().size(), 2);
  EXPECT_TRUE(b.window.statusBar()->currentMessage().contains("no side file"));
}

TEST(Replay, ABadFileIsNamedAndTheLiveViewStays) {
  QTemporaryDir dir;
  Bench b(dir);
  const QString path = dir.filePath("bad.csv");
  QFile csv(path);
  ASSERT_TRUE(csv.open(QIODevice::WriteOnly));
  csv.write("t,x\n0,abc\n");
  csv.close();
  EXPECT_FALSE(b.window.openRecording(path));
  EXPECT_TRUE(b.session.connected());
  EXPECT_FALSE(b.window.replaying());
  const QString message = b.window.statusBar()->currentMessage();
  EXPECT_TRUE(message.contains("line 2, column 'x'")) << message.toStdString();
}

/// The overlays' line as the user reads it: the text without its colour spans.
QString shownText(const ReplayBar& bar) {
  QTextDocument doc;
  doc.setHtml(bar.overlaysText());
  return doc.toPlainText();
}

TEST(Replay, TheBarNamesEveryOverlaidRunWithinItsWidth) {
  ReplayBar bar;
  const QList<QColor> colours{Qt::red, Qt::green, Qt::blue, Qt::cyan, Qt::magenta};
  const QFontMetrics metrics = bar.fontMetrics();
  // Short names: whole, each after its number.
  bar.setOverlays({"a.csv", "b.csv"}, colours);
  EXPECT_EQ(shownText(bar), "■ 2: a.csv ■ 3: b.csv");
  // Longer names that do not fit together: elided alike, every run still there.
  const QStringList medium{"ismc-step-2026-12-16-a.csv", "ismc-step-2026-12-16-b.csv",
                           "smc-step-2026-12-16-c.csv"};
  bar.setOverlays(medium, colours);
  QString shown = shownText(bar);
  EXPECT_TRUE(shown.contains("…")) << shown.toStdString();
  for (const char* n : {"■ 2: ", "■ 3: ", "■ 4: "}) EXPECT_TRUE(shown.contains(n)) << n;
  EXPECT_LE(metrics.horizontalAdvance(shown), 360) << shown.toStdString();
  // Five runs (six with the replayed one): numbers only rather than names cut to nothing;
  // before, the fifth and sixth fell off the end of the bar.
  QStringList five;
  for (int k = 2; k <= 6; ++k) five << QString("recording-of-the-afternoon-run-%1.csv").arg(k);
  bar.setOverlays(five, colours);
  shown = shownText(bar);
  EXPECT_EQ(shown, "■ 2 ■ 3 ■ 4 ■ 5 ■ 6");
  EXPECT_LE(metrics.horizontalAdvance(shown), 360);
  // The tooltip has every name whole, numbered.
  const QStringList tip = bar.overlaysToolTip().split('\n');
  ASSERT_EQ(tip.size(), 5);
  EXPECT_EQ(tip[4], "6: recording-of-the-afternoon-run-6.csv");
  EXPECT_TRUE(bar.overlaysText().contains(QColor(Qt::magenta).name())) << "in the runs' colours";
}

}  // namespace
}  // namespace cranelab::ui
