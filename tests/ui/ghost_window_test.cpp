// The ghost crane in the main window (docs/gui.md 11.2), on the built-in simulator: switched
// on from the Simulator panel it gives ghost samples, dashed orange series "x ghost ISMC", …
// under a "ghost ISMC" badge in the plots, and (under Xvfb, real GL) a translucent ghost crane in
// the 3D view; a screenshot of the window, SMC main and ISMC ghost after a move and a push, lands
// in the build folder.
#include <gtest/gtest.h>

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineSeries>
#include <QTemporaryDir>
#include <QTest>

#include "main_window.h"
#include "panels/simulator_panel.h"
#include "plots/live_plot_panel.h"
#include "session/runtime_session.h"
#include "tuning/tuning_panel.h"
#include "view3d/crane_view_3d.h"

namespace cranelab::ui {
namespace {

/// The chart series called `name` in the plots, or nullptr.
QLineSeries* seriesNamed(LivePlotPanel* plots, const QString& name) {
  for (QChartView* view : plots->findChildren<QChartView*>())
    for (QAbstractSeries* s : view->chart()->series())
      if (s->name() == name) return qobject_cast<QLineSeries*>(s);
  return nullptr;
}

struct GhostRun {
  QTemporaryDir dir;
  app::RuntimeSession session{[this] {
    app::SessionConfig config;
    config.recording_folder = dir.path().toStdString();
    return config;
  }()};
};

/// SMC drives the crane, the panel's ghost ISMC; a move to the shipped targets, a push at 3 s.
void runSmcAgainstIsmcGhost(MainWindow& window, app::RuntimeSession& session) {
  ASSERT_TRUE(session.connected());
  window.tuningPanel()->selectController(findController("smc"));
  SimulatorPanel* panel = window.simulatorPanel();
  panel->ghostControllerBox()->setCurrentIndex(
      panel->ghostControllerBox()->findData(findController("ismc")));
  panel->ghostBox()->setChecked(true);
  EXPECT_TRUE(panel->ghostLabel()->text().contains("Ghost runs ISMC"))
      << panel->ghostLabel()->text().toStdString();
  window.tuningPanel()->requestMove();  // shipped targets: x 0.3 m, θ 135°
  QTest::qWait(3000);
  session.simulatorControls()->pushPayload(kAlpha, 0.35);
  QTest::qWait(2500);
}

void expectGhostInThePlots(MainWindow& window) {
  LivePlotPanel* plots = window.plots();
  plots->refresh();
  EXPECT_TRUE(plots->ghostShown());
  EXPECT_FALSE(plots->ghostHistory().empty()) << "ghost samples reached the plots";
  const auto* badge = plots->findChild<QLabel*>("plotGhostBadge");
  ASSERT_NE(badge, nullptr);
  EXPECT_TRUE(badge->isVisible());
  EXPECT_EQ(badge->text(), "- - - ghost crane: ISMC");
  EXPECT_GT(badge->width(), badge->fontMetrics().horizontalAdvance(badge->text()) - 2);
  for (const char* name : {"x ghost ISMC", "θ ghost ISMC", "α ghost ISMC", "β ghost ISMC",
                           "F_x ghost ISMC", "F_θ ghost ISMC"}) {
    QLineSeries* s = seriesNamed(plots, QString::fromUtf8(name));
    ASSERT_NE(s, nullptr) << name;
    EXPECT_TRUE(s->isVisible()) << name;
    EXPECT_EQ(s->pen().style(), Qt::CustomDashLine) << name << " is dashed";
    EXPECT_EQ(s->pen().color(), LivePlotPanel::ghostColor()) << name;
  }
  for (int p = 0; p < 3; ++p) EXPECT_GT(plots->drawnGhostPoints(p, 0).size(), 10) << "plot " << p;
}

TEST(GhostWindow, TheSimulatorPanelSwitchesTheGhostOnAndThePlotsDrawIt) {
  GhostRun run;
  MainWindowOptions options;
  options.restore_settings = false;
  options.with_3d_view = false;  // offscreen: no GL
  MainWindow window(run.session, PresetIo{}, options);
  window.show();
  runSmcAgainstIsmcGhost(window, run.session);
  expectGhostInThePlots(window);
  // Off again: the loop's samples say so, the row says so.
  window.simulatorPanel()->ghostBox()->setChecked(false);
  QTest::qWait(300);
  std::vector<TelemetrySample> after;
  run.session.drainTelemetry(&after);
  ASSERT_FALSE(after.empty());
  EXPECT_FALSE(after.back().ghost_on);
  EXPECT_TRUE(window.simulatorPanel()->ghostLabel()->text().startsWith("Ghost off"));
  window.close();
  QTRY_VERIFY_WITH_TIMEOUT(!run.session.connected(), 3000);
}

TEST(GhostWindowUnderXvfb, TheGhostCraneIsDrawnTranslucentBesideTheCrane) {
  if (QGuiApplication::platformName() != "xcb") GTEST_SKIP() << "needs a real X server (xvfb-run)";
  GhostRun run;
  MainWindowOptions options;
  options.restore_settings = false;
  MainWindow window(run.session, PresetIo{}, options);
  window.resize(1500, 950);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  runSmcAgainstIsmcGhost(window, run.session);
  expectGhostInThePlots(window);
  CraneView3D* view = window.view3d();
  ASSERT_NE(view, nullptr);
  EXPECT_TRUE(view->ghostShown());
  const auto ghost = view->ghostPayloadBounds(), crane = view->payloadBounds();
  EXPECT_LE(ghost[0].x(), ghost[1].x()) << "the ghost's payload is drawn";
  // Both near the target after the move: the same model, each at its own pose.
  EXPECT_LT((0.5 * (ghost[0] + ghost[1]) - 0.5 * (crane[0] + crane[1])).norm(), 0.2);
  ASSERT_TRUE(window.screenshot().save(QString(CRANELAB_TEST_OUTPUT_DIR) + "/ghost-window.png"));
  window.close();
  QTRY_VERIFY_WITH_TIMEOUT(!run.session.connected(), 3000);
}

}  // namespace
}  // namespace cranelab::ui

int main(int argc, char** argv) {
  cranelab::ui::CraneView3D::installDefaultSurfaceFormat(0);
  QApplication app(argc, argv);
  QApplication::setOrganizationName("CraneLabTest");
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
