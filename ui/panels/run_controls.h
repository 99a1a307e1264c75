#pragma once
// Start / stop / reset and the emergency stop. The e-stop button is large, red, first in
// the row (so it is visible at any window width) and always enabled; Esc and Space trigger it from
// anywhere in the window (installed by the main window as application shortcuts). It stays latched
// until Reset.
#include <cstdint>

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
  /// Shows "HELD …" while the supervisor cuts the duty at a travel limit (TravelInhibit bits
  /// of LoopStatus::travel_inhibited); hidden at 0.
  void showHeld(std::uint8_t travel_inhibited);
  QLabel* heldIndicator() const { return held_; }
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
  QLabel* held_;
};

}  // namespace cranelab::ui
