// The Runs panel of a replay (docs/gui.md, "Comparing runs"), offscreen in the main window:
// a run's metrics are those `cranelab simulate --metrics` computes of the same run, the
// differences are against the chosen baseline, a chosen step start re-lines the overlays,
// and the metrics CSV and the comparison (PNG, SVG, PDF) are written whole or not at all.
// The comparison's PNG lands in this build folder.
#include <gtest/gtest.h>
#include <QDockWidget>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <cmath>
#include <sstream>

#include "cli/simulate_command.h"
#include "main_window.h"
#include "offscreen_window.h"
#include "panels/runs_panel.h"
#include "plots/live_plot_panel.h"
#include "recording/replay_loader.h"
#include "session/run_comparison.h"
#include "session/runtime_session.h"

namespace cranelab::ui {
namespace {

struct Bench {
  explicit Bench(const QTemporaryDir& dir)
      : session(config(dir)), window(session, PresetIo{}, test::offscreenWindow()) {
    window.setRecordingSource(&recordings);
    window.show();
  }
  static app::SessionConfig config(const QTemporaryDir& dir) {
    app::SessionConfig c;
    c.recording_folder = dir.filePath("recordings").toStdString();
    return c;
  }
  RunsPanel& runs() { return *window.runsPanel(); }
  app::RuntimeSession session;
  recording::FileRecordingSource recordings;
  MainWindow window;
};

/// `cranelab simulate --controller NAME --duration 12 --out DIR/NAME.csv --metrics ...`;
/// returns the CSV's path and fills the metrics file's "metrics".
QString simulateRun(const QTemporaryDir& dir, const std::string& controller, QJsonObject* metrics) {
  const std::string csv = dir.filePath(QString::fromStdString(controller + ".csv")).toStdString();
  const std::string json =
      dir.filePath(QString::fromStdString(controller + "-m.json")).toStdString();
  std::ostringstream out, err;
  EXPECT_EQ(cli::runSimulate(
                {"--controller", controller, "--duration", "12", "--out", csv, "--metrics", json},
                out, err),
            0)
      << err.str();
  QFile f(QString::fromStdString(json));
  EXPECT_TRUE(f.open(QIODevice::ReadOnly));
  *metrics = QJsonDocument::fromJson(f.readAll()).object()["metrics"].toObject();
  return QString::fromStdString(csv);
}

int row(const char* name) {
  const auto& m = comparisonMetrics();
  for (std::size_t i = 0; i < m.size(); ++i)
    if (std::string(m[i].name) == name) return static_cast<int>(i);
  ADD_FAILURE() << "no metric " << name;
  return 0;
}

TEST(RunsPanel, TheMetricsAreThoseSimulateComputesAndTheDifferencesAreToTheBaseline) {
  QTemporaryDir dir;
  Bench b(dir);
  QJsonObject smc, ismc;
  const QString smc_csv = simulateRun(dir, "smc", &smc);
  const QString ismc_csv = simulateRun(dir, "ismc", &ismc);
  ASSERT_TRUE(b.window.openRecording(smc_csv));
  EXPECT_TRUE(b.window.runsDock()->isVisible()) << "shown with a replay";
  ASSERT_TRUE(b.window.overlayRecording(ismc_csv));
  const ComparisonTable& t = b.runs().table();
  ASSERT_EQ(t.runs.size(), 2u);
  EXPECT_EQ(t.alignment.describe(), "the first rows") << "a simulation is no experiment";
  for (int k = 0; k < 2; ++k) ASSERT_TRUE(t.runs[k].figures.valid) << t.runs[k].figures.why;
  // simulate's streamed accumulator against the panel's figures of the file's rows (the
  // file holds 9 significant digits).
  const QJsonObject* m[] = {&smc, &ismc};
  for (int k = 0; k < 2; ++k) {
    const QJsonObject x = (*m[k])["x"].toObject(), theta = (*m[k])["theta"].toObject();
    EXPECT_NEAR(t.value(row("rise x"), k), x["rise_time_s"].toDouble(), 2e-3) << k;
    EXPECT_NEAR(t.value(row("peak |F_θ|"), k), theta["peak_effort_Nm"].toDouble(), 1e-6) << k;
    EXPECT_NEAR(t.value(row("SSE x"), k), 1e3 * x["steady_state_error_m"].toDouble(),
                1e-4)
        << k;
  }
  // The paper's claim, visible in the table: ISMC with the smaller steady-state error.
  EXPECT_LT(t.value(row("SSE x"), 1), t.value(row("SSE x"), 0));
  const int sse = row("SSE x");
  EXPECT_DOUBLE_EQ(t.difference(sse, 1), t.value(sse, 1) - t.value(sse, 0));
  QTableWidget& table = *b.runs().metricsTable();
  EXPECT_EQ(table.columnCount(), 2);
  EXPECT_EQ(table.horizontalHeaderItem(0)->text(), "1 (baseline)");
  EXPECT_TRUE(table.item(sse, 1)->text().contains("(-"))
      << table.item(sse, 1)->text().toStdString();
  b.runs().setBaseline(1);
  EXPECT_EQ(table.horizontalHeaderItem(1)->text(), "2 (baseline)");
  EXPECT_TRUE(table.item(sse, 0)->text().contains("(+"))
      << table.item(sse, 0)->text().toStdString();
  EXPECT_FALSE(table.item(sse, 1)->text().contains("("));
  b.window.leaveReplay();
  EXPECT_FALSE(b.window.runsDock()->isVisible());
  EXPECT_EQ(b.runs().runCount(), 0);
}

/// A recording of the loop's columns, 4 s at 1 ms: x moving from 0.05 m towards x_ref = 0.2 m
/// from `move_t` on, the clock starting at `t0`; its side file has an experiment start at
/// `t0 + 0.5` and the move step's start at `move_t`.
QString writeExperimentRun(const QTemporaryDir& dir, const char* name, double t0, double move_t) {
  const QString path = dir.filePath(name);
  QFile csv(path);
  EXPECT_TRUE(csv.open(QIODevice::WriteOnly));
  csv.write(
      "t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta,"
      "diag_1,diag_2,loop_period_us,fault,fresh,controller,x_ref,theta_ref,x_ref_dot,"
      "theta_ref_dot\n");
  for (int k = 0; k <= 4000; ++k) {
    const double t = t0 + k * 0.001, moving = std::max(0.0, t - move_t);
    const double x = 0.2 - 0.15 * std::exp(-2.0 * moving);
    csv.write(QString("%1,%2,0,0,0,0,0,0,0,1,0,0.1,0,0,0,1000.0,none,1,ismc,%3,0,0,0\n")
                  .arg(t, 0, 'f', 6)
                  .arg(x, 0, 'g', 9)
                  .arg(t >= move_t ? 0.2 : 0.05)
                  .toUtf8());
  }
  QFile side(QString(path).replace(".csv", ".json"));
  EXPECT_TRUE(side.open(QIODevice::WriteOnly));
  side.write(QString(R"({"software": "CraneLab", "events": [
      {"event": "experiment_start", "t": %1},
      {"event": "step_start", "t": %1, "step": 0, "kind": "wait", "repetition": 0},
      {"event": "step_end", "t": %2, "step": 0, "kind": "wait", "repetition": 0, "outcome": "done"},
      {"event": "step_start", "t": %2, "step": 1, "kind": "move", "repetition": 0}]})")
                 .arg(t0 + 0.5)
                 .arg(move_t)
                 .toUtf8());
  return path;
}

/// The same run's CSV without a side file: no events at all.
QString writeRecordingWithoutEvents(const QTemporaryDir& dir) {
  const QString path = writeExperimentRun(dir, "plain.csv", 0.0, 1.0);
  QFile::remove(dir.filePath("plain.json"));
  return path;
}

TEST(RunsPanel, AChosenStepStartRelinesTheOverlaysAndMeasuresFromThere) {
  QTemporaryDir dir;
  Bench b(dir);
  // Run 2 starts 2 s later and waits 1.2 s longer before its move.
  ASSERT_TRUE(b.window.openRecording(writeExperimentRun(dir, "a.csv", 0.0, 1.0)));
  ASSERT_TRUE(b.window.overlayRecording(writeExperimentRun(dir, "b.csv", 2.0, 4.2)));
  RunsPanel& runs = b.runs();
  EXPECT_EQ(runs.table().alignment.describe(), "the experiment's start") << "the default";
  EXPECT_NEAR(runs.table().shiftOf(1), -2.0, 1e-12);
  EXPECT_TRUE(b.window.statusBar()->currentMessage().contains("the experiment's start"));
  const QStringList offered = runs.alignmentNames();
  ASSERT_EQ(offered, (QStringList{"the first rows", "the experiment's start", "step 0 (wait) start",
                                  "step 1 (move) start"}));
  runs.setAlignment(3);
  EXPECT_NEAR(runs.table().shiftOf(1), 1.0 - 4.2, 1e-12);
  EXPECT_EQ(b.window.plots()->overlayCount(), 1) << "re-drawn, not added";
  // Aligned at the move, both runs made the same move: the same rise time.
  const int rise = row("rise x");
  EXPECT_NEAR(runs.table().value(rise, 0), std::log(9.0) / 2.0, 2e-3);  // 10 % -> 90 %
  EXPECT_NEAR(runs.table().value(rise, 1), runs.table().value(rise, 0), 1e-9);
  EXPECT_NEAR(runs.table().runs[1].figures.from_t_s, 4.2, 1e-9);
  // A run without the step falls back to its first row, and says so.
  ASSERT_TRUE(b.window.overlayRecording(writeRecordingWithoutEvents(dir)));
  EXPECT_FALSE(runs.table().runs[2].has_alignment);
  EXPECT_EQ(runs.table().alignment.describe(), "step 1 (move) start") << "kept";
  EXPECT_TRUE(runs.runsTable()->item(2, 2)->text().contains("first row"));
}

QByteArray contentsOf(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

TEST(RunsPanel, TheMetricsCsvAndTheComparisonAreWrittenWholeOrNotAtAll) {
  QTemporaryDir dir;
  Bench b(dir);
  ASSERT_TRUE(b.window.openRecording(writeExperimentRun(dir, "a.csv", 0.0, 1.0)));
  ASSERT_TRUE(b.window.overlayRecording(writeExperimentRun(dir, "b.csv", 2.0, 4.2)));
  b.runs().setAlignment(3);  // step 1 (move) start
  const QString csv = dir.filePath("metrics.csv");
  ASSERT_EQ(b.runs().exportMetricsCsv(csv), "");
  const QList<QByteArray> lines = contentsOf(csv).trimmed().split('\n');
  ASSERT_EQ(lines.size(), 2 + static_cast<int>(comparisonMetrics().size()));
  EXPECT_EQ(lines[0],
            "# CraneLab run comparison, aligned at step 1 (move) start; differences "
            "against run 1");
  EXPECT_EQ(lines[1], "metric,unit,a.csv,b.csv,b.csv - a.csv");
  const QList<QByteArray> rise = lines[2 + row("rise x")].split(',');
  ASSERT_EQ(rise.size(), 5);
  EXPECT_EQ(rise[0], "rise x");
  EXPECT_NEAR(rise[2].toDouble(), rise[3].toDouble(), 1e-9);
  EXPECT_NEAR(rise[4].toDouble(), 0.0, 1e-9) << "the difference";
  // A failed write names the path and leaves the file there as it was.
  const QString blocked = dir.filePath("no-such-dir/metrics.csv");
  EXPECT_TRUE(b.runs().exportMetricsCsv(blocked).startsWith("cannot write '" + blocked + "'"));
  QFile::setPermissions(csv, QFileDevice::ReadOwner);
  const QByteArray before = contentsOf(csv);
  if (!QFile(csv).open(QIODevice::WriteOnly)) {  // as root, read-only files are writable
    EXPECT_NE(b.runs().exportMetricsCsv(csv), "");
    EXPECT_EQ(contentsOf(csv), before);
  }
  // The comparison: the plots with the table beneath, in each format.
  const QString png = QString(CRANELAB_TEST_OUTPUT_DIR) + "/runs-comparison.png";
  ASSERT_EQ(b.window.exportComparisonTo(png), "");
  const QImage image(png);
  EXPECT_EQ(image.width(), b.window.plots()->width());
  EXPECT_GT(image.height(), b.window.plots()->height() + 200) << "the table beneath";
  const QString svg = dir.filePath("c.svg"), pdf = dir.filePath("c.pdf");
  ASSERT_EQ(b.window.exportComparisonTo(svg), "");
  EXPECT_TRUE(contentsOf(svg).contains("rise x [s]"));
  EXPECT_TRUE(contentsOf(svg).contains(LivePlotPanel::overlayColor(0).name().toUtf8()));
  ASSERT_EQ(b.window.exportComparisonTo(pdf), "");
  EXPECT_TRUE(contentsOf(pdf).startsWith("%PDF-"));
  EXPECT_GT(contentsOf(pdf).size(), 2000);
  EXPECT_TRUE(b.window.exportComparisonTo(dir.filePath("c.txt")).contains("must end in"));
  EXPECT_FALSE(QFile::exists(dir.filePath("c.txt")));
  EXPECT_EQ(b.window.plots()->exportPdf(dir.filePath("plots.pdf")), "");
  EXPECT_TRUE(contentsOf(dir.filePath("plots.pdf")).startsWith("%PDF-"));
}

}  // namespace
}  // namespace cranelab::ui
