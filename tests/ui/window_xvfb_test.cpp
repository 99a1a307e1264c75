// The whole window under Xvfb (real GL): opens on the simulator, runs a move for a few
// seconds, saves a screenshot into the build folder, and checks by pixel statistics that
// the 3D view is not blank and that the plots show the motion.
#include <cmath>
#include <set>

#include <gtest/gtest.h>
#include <QApplication>
#include <QTemporaryDir>
#include <QTest>

#include "config/gains_json.h"
#include "main_window.h"
#include "plots/live_plot_panel.h"
#include "session/runtime_session.h"
#include "tuning/tuning_panel.h"
#include "view3d/crane_view_3d.h"

namespace cranelab::ui {
namespace {

struct PixelStats {
  int distinct_colours = 0;
  double luminance_stddev = 0.0;
};

PixelStats pixelStats(const QImage& image) {
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  std::set<QRgb> colours;
  double sum = 0, sum2 = 0;
  const double n = static_cast<double>(img.width()) * img.height();
  for (int y = 0; y < img.height(); ++y) {
    const QRgb* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = 0; x < img.width(); ++x) {
      colours.insert(row[x]);
      const double l = 0.299 * qRed(row[x]) + 0.587 * qGreen(row[x]) + 0.114 * qBlue(row[x]);
      sum += l;
      sum2 += l * l;
    }
  }
  return {static_cast<int>(colours.size()),
          std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)))};
}

TEST(MainWindowUnderXvfb, RunsAMoveOnTheSimulatorAndShowsIt) {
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
  ASSERT_TRUE(session.connected()) << "the window connects to the simulator at start-up";
  window.tuningPanel()->requestMove();  // shipped targets: x 0.3 m, theta 135 deg
  QTest::qWait(4000);

  const QImage shot = window.screenshot();
  ASSERT_TRUE(shot.save(QString(CRANELAB_TEST_OUTPUT_DIR) + "/cranelab-window.png"));

  const PixelStats view = pixelStats(window.view3d()->grabFramebuffer());
  EXPECT_GT(view.distinct_colours, 500) << "the 3D view looks blank";
  EXPECT_GT(view.luminance_stddev, 10.0) << "the 3D view looks blank";

  const SignalHistory& h = window.plots()->history();
  ASSERT_GT(h.size(), 2000);
  const double x_first = h.channel(Channel::kX)[0], x_last = h.channel(Channel::kX)[h.size() - 1];
  const double th_last = h.channel(Channel::kTheta)[h.size() - 1];
  EXPECT_GT(x_last - x_first, 0.15) << "the trolley moved towards 0.3 m";
  EXPECT_GT(th_last, 1.5) << "the jib turned towards 135 deg";
  EXPECT_GT(window.plots()->lastPointCount(), 100) << "the plots drew the motion";
  const PixelStats plots = pixelStats(window.plots()->renderImage());
  EXPECT_GT(plots.distinct_colours, 50);
  // Closing while the drives are on stops the crane first, with the event loop running
  // (so the emergency stop still works); the window closes once the loop is idle.
  window.close();
  EXPECT_TRUE(session.connected()) << "the close waits for the stop ramp";
  QTRY_VERIFY_WITH_TIMEOUT(!session.connected(), 3000);
  EXPECT_FALSE(window.isVisible());
  EXPECT_EQ(session.status().state, LoopState::kIdle) << "stopped by the ramp, not faulted";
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
