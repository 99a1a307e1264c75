#include "gui/drawing_ab_benchmark.h"

#include <algorithm>
#include <cstdio>

#include <QTimer>

#include "main_window.h"
#include "session/runtime_session.h"

namespace cranelab::gui {
namespace {
double median(std::vector<double> v) {  // v not empty
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string join(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : " ") + std::to_string(static_cast<long>(x));
  return out;
}
}  // namespace

DrawingAbBenchmark::DrawingAbBenchmark(ui::MainWindow& window, app::RuntimeSession& session,
                                       double block_s, QObject* parent)
    : QObject(parent), window_(window), session_(session), timer_(new QTimer(this)) {
  timer_->setInterval(static_cast<int>(block_s * 1000));
  connect(timer_, &QTimer::timeout, this, [this] { endBlock(); });
}

void DrawingAbBenchmark::start() {
  drawing_ = true;
  window_.setDrawingPaused(false);
  session_.clearLoopStatistics();
  timer_->start();
}

void DrawingAbBenchmark::endBlock() {
  const double p99 = session_.status().period.p99_us;
  (drawing_ ? p99_drawing_us_ : p99_paused_us_).push_back(p99);
  drawing_ = !drawing_;
  window_.setDrawingPaused(!drawing_);
  session_.clearLoopStatistics();
}

std::string DrawingAbBenchmark::report() const {
  const double seconds = timer_->interval() / 1000.0;
  char line[256];
  if (p99_drawing_us_.empty() || p99_paused_us_.empty()) {
    std::snprintf(line, sizeof line,
                  "drawing vs not: n/a, the run ended before one block of each kind (%.0f s)",
                  seconds);
    return line;
  }
  const double drawing = median(p99_drawing_us_), paused = median(p99_paused_us_);
  std::snprintf(line, sizeof line,
                "drawing vs not, %zu + %zu blocks of %.0f s: loop period p99 median %.0f vs "
                "%.0f us (difference %+.0f us)",
                p99_drawing_us_.size(), p99_paused_us_.size(), seconds, drawing, paused,
                drawing - paused);
  return std::string(line) + "\n  per block, drawing: " + join(p99_drawing_us_) +
         "\n  per block, not drawing: " + join(p99_paused_us_);
}

}  // namespace cranelab::gui
