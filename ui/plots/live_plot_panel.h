#pragma once
// The live plots: x with x_d, theta with theta_d (deg), alpha and beta (deg), and the
// control inputs (F_x, F_theta or the PWM duties) over a rolling window. Samples are
// appended as they are drained; refresh() redraws at frame rate from a timer, never
// per sample, decimating each series to the chart's pixel width.
#include <array>
#include <memory>
#include <vector>

#include <QWidget>

#include "plots/signal_history.h"
#include "runtime/telemetry_ring.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QPushButton;

namespace cranelab::ui {

class TimePlot;

class LivePlotPanel : public QWidget {
  Q_OBJECT
 public:
  explicit LivePlotPanel(QWidget* parent = nullptr);
  ~LivePlotPanel() override;

  void appendSamples(const std::vector<TelemetrySample>& samples);
  void clear();
  void setWindowSeconds(double seconds);
  double windowSeconds() const;
  bool paused() const;
  /// The plots as one image, for "export PNG".
  QImage renderImage();
  /// Points drawn in the last refresh (all series): the decimation's output size.
  int lastPointCount() const { return last_point_count_; }
  const SignalHistory& history() const { return history_; }

 public slots:
  void refresh();
  void setPaused(bool paused);
  void autoRange();

 private:
  struct PlotSpec;
  void buildToolbar(QWidget* bar);
  void drawPlot(int plot, double t_begin, double t_end);

  SignalHistory history_;
  std::vector<std::unique_ptr<TimePlot>> plots_;
  std::vector<std::vector<Channel>> channels_;  ///< per plot, per series
  std::vector<double> scale_;                   ///< per plot: SI -> shown unit
  QDoubleSpinBox* window_ = nullptr;
  QCheckBox* pause_ = nullptr;
  QCheckBox* auto_range_ = nullptr;
  QComboBox* inputs_ = nullptr;
  double paused_at_ = 0.0;
  int last_point_count_ = 0;
};

}  // namespace cranelab::ui
