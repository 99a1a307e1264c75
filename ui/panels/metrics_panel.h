#pragma once
// Metrics of the last move: rise time, overshoot, steady-state error, peak efforts and
// swing settling time (core/analysis/metrics.h), shown in the UI's units.
#include <QWidget>

#include "analysis/metrics.h"

class QLabel;

namespace cranelab::ui {

class MetricsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit MetricsPanel(QWidget* parent = nullptr);
  /// `elapsed_s`: how long the move has been running (the steady-state window is its last second).
  void showMetrics(const MoveMetrics& m, double elapsed_s);
  void clearMetrics();
  QString text() const;

 private:
  QLabel* table_;
};

}  // namespace cranelab::ui
