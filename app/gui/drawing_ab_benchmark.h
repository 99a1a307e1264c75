#pragma once
// Benchmark of what the GUI's drawing costs the control loop, measured in one process
// so that the machine's own noise falls on both sides alike: blocks of S seconds
// alternate between drawing (plots and 3D view at frame rate) and not drawing (the
// telemetry is still drained). Each block's loop period p99 is kept; the medians of
// the two kinds are compared. On a VM that loses the CPU for tens of ms now and then,
// one long run with and one without the GUI differ by hundreds of µs from run to run;
// interleaved blocks and medians do not.
#include <string>
#include <vector>

#include <QObject>

class QTimer;

namespace cranelab::ui {
class MainWindow;
}
namespace cranelab::app {
class RuntimeSession;
}

namespace cranelab::gui {

class DrawingAbBenchmark : public QObject {
 public:
  DrawingAbBenchmark(ui::MainWindow& window, app::RuntimeSession& session, double block_s,
                     QObject* parent = nullptr);
  /// Starts with a drawing block; the loop statistics are cleared at every switch.
  void start();
  /// e.g. "drawing vs not, 6 + 6 blocks of 5 s: loop period p99 median 1012 vs 1008 us"
  std::string report() const;

 private:
  void endBlock();

  ui::MainWindow& window_;
  app::RuntimeSession& session_;
  QTimer* timer_;
  bool drawing_ = true;
  std::vector<double> p99_drawing_us_, p99_paused_us_;
};

}  // namespace cranelab::gui
