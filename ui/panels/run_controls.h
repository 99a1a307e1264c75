#pragma once
// Start / stop / reset and the emergency stop. The e-stop button is large, red and
// always enabled; Esc and Space trigger it from anywhere in the window (installed by
// the main window as application shortcuts). It stays latched until Reset.
#include <QWidget>

#include "runtime/loop_status.h"

class QLabel;
class QPushButton;

namespace cranelab::ui {

class RunControls : public QWidget {
  Q_OBJECT
 public:
  explicit RunControls(QWidget* parent = nullptr);
  void showState(bool connected, LoopState state);
  QPushButton* emergencyStopButton() const { return estop_; }
  QPushButton* startButton() const { return start_; }

 signals:
  void startRequested();
  void stopRequested();
  void resetRequested();
  void emergencyStopRequested();

 private:
  QPushButton* start_;
  QPushButton* stop_;
  QPushButton* reset_;
  QPushButton* estop_;
  QLabel* state_;
};

}  // namespace cranelab::ui
