// The main window under Xvfb (real GL) with the Sliding mode dock shown, on the simulator:
// SMC with the paper's narrow layer (ε = 0.5) moves to the shipped targets; the screenshot of
// the whole window, and of the dock alone, land in the build folder, and the view has drawn
// the move: both sliding variables, the band, the trails.
#include <gtest/gtest.h>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include "main_window.h"
#include "plots/phase_portrait_plot.h"
#include "plots/sliding_mode_view.h"
#include "plots/sliding_surface_plot.h"
#include "session/runtime_session.h"
#include "tuning/gain_knob.h"
#include "tuning/tuning_panel.h"
#include "view3d/crane_view_3d.h"

namespace cranelab::ui {
namespace {

TEST(SlidingModeWindowUnderXvfb, TheDockShowsAMoveOfTheSmc) {
  if (QGuiApplication::platformName() != "xcb") GTEST_SKIP() << "needs a real X server (xvfb-run)";
  QTemporaryDir dir;
  app::SessionConfig config;
  config.recording_folder = dir.path().toStdString();
  app::RuntimeSession session(config);
  MainWindowOptions options;
  options.restore_settings = false;
  MainWindow window(session, PresetIo{}, options);
  window.resize(1500, 950);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(session.connected());
  window.tuningPanel()->selectController(findController("smc"));
  window.tuningPanel()->knob("epsilon")->spinBox()->setValue(0.5);
  window.slidingModeDock()->show();     // as View → Panels → Sliding mode
  window.tuningPanel()->requestMove();  // shipped targets: x 0.3 m, θ 135°
  QTest::qWait(5000);

  SlidingModeView& view = *window.slidingModeView();
  ASSERT_TRUE(
      window.screenshot().save(QString(CRANELAB_TEST_OUTPUT_DIR) + "/sliding-mode-window.png"));
  ASSERT_TRUE(view.grab().save(QString(CRANELAB_TEST_OUTPUT_DIR) + "/sliding-mode-dock.png"));
  EXPECT_TRUE(view.showsSurface());
  EXPECT_DOUBLE_EQ(view.shownParameters().epsilon, 0.5);
  EXPECT_GT(view.trace().size(), 3000u) << "the telemetry reached the view";
  for (int axis = 0; axis < 2; ++axis) {
    EXPECT_GT(view.surfacePlot()->drawnPoints(axis), 100) << "s of axis " << axis;
    EXPECT_GT(view.surfacePlot()->bandPixels(axis), 2.0) << "the band of axis " << axis;
    EXPECT_GT(view.phasePortrait(axis)->drawnSegments(), 50) << "the trail of axis " << axis;
  }
  window.close();  // stops the crane first (the ramp), then closes
  QTRY_VERIFY_WITH_TIMEOUT(!session.connected(), 3000);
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
