#include "panels/run_controls.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "runtime/safety_supervisor.h"

namespace cranelab::ui {

RunControls::RunControls(QWidget* parent) : QWidget(parent) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(4, 2, 4, 2);
  start_ = new QPushButton(tr("▶ Start"));
  start_->setToolTip(tr("Drives on, controller in command (F5)"));
  start_->setShortcut(QKeySequence(Qt::Key_F5));
  stop_ = new QPushButton(tr("■ Stop"));
  stop_->setToolTip(tr("Ramp the PWM to zero, then drives off (F6)"));
  stop_->setShortcut(QKeySequence(Qt::Key_F6));
  reset_ = new QPushButton(tr("⟲ Reset"));
  reset_->setToolTip(
      tr("Clear a fault or emergency stop; resets the integral and the estimator (F8)"));
  reset_->setShortcut(QKeySequence(Qt::Key_F8));
  estop_ = new QPushButton(tr("EMERGENCY STOP"));
  estop_->setObjectName("emergencyStop");
  estop_->setToolTip(tr("PWM to zero at once, latched until Reset (Esc or Space)"));
  estop_->setMinimumSize(170, 40);
  estop_->setFocusPolicy(Qt::NoFocus);
  setFocusPolicy(Qt::StrongFocus);  // a neutral place for the focus: Space there is the e-stop
  estop_->setStyleSheet(
      "QPushButton#emergencyStop { background: #c0001a; color: white; font-weight: bold; "
      "font-size: 15px;"
      " border: 3px solid #7a0010; border-radius: 6px; }"
      "QPushButton#emergencyStop:pressed { background: #80000f; }");
  state_ = new QLabel;
  state_->setMinimumWidth(110);
  connect(start_, &QPushButton::clicked, this, &RunControls::startRequested);
  connect(stop_, &QPushButton::clicked, this, &RunControls::stopRequested);
  connect(reset_, &QPushButton::clicked, this, &RunControls::resetRequested);
  connect(estop_, &QPushButton::clicked, this, &RunControls::emergencyStopRequested);
  held_ = new QLabel;
  held_->setObjectName("heldIndicator");
  held_->setStyleSheet(
      "QLabel#heldIndicator { background:#c06000; color:white; font-weight:bold; padding:3px; }");
  held_->setToolTip(
      tr("The safety supervisor cuts the duty towards a travel limit, and the ISMC integral of "
         "that axis is frozen (conditional integration). Move the target inside the limits."));
  held_->hide();
  // The emergency stop comes first: whatever the window's width, it is never pushed out of
  // sight (a toolbar hides what does not fit at its end).
  row->addWidget(estop_);
  row->addSpacing(12);
  row->addWidget(start_);
  row->addWidget(stop_);
  row->addWidget(reset_);
  row->addSpacing(12);
  row->addWidget(state_);
  row->addWidget(held_);
  row->addStretch(1);
  showState(false, LoopState::kIdle);
}

void RunControls::showHeld(std::uint8_t travel_inhibited) {
  QStringList axes;
  if (travel_inhibited & kInhibitXNegative) axes << tr("x at its lower limit");
  if (travel_inhibited & kInhibitXPositive) axes << tr("x at its upper limit");
  if (travel_inhibited & kInhibitThetaNegative) axes << tr("θ at its lower limit");
  if (travel_inhibited & kInhibitThetaPositive) axes << tr("θ at its upper limit");
  held_->setVisible(!axes.isEmpty());
  if (!axes.isEmpty()) held_->setText(tr("HELD: %1; integral frozen").arg(axes.join(", ")));
}

void RunControls::showState(bool connected, LoopState state) {
  start_->setEnabled(connected && state == LoopState::kIdle);
  stop_->setEnabled(connected && (state == LoopState::kRunning || state == LoopState::kStopping));
  reset_->setEnabled(connected && state != LoopState::kRunning && state != LoopState::kStopping);
  const QString name =
      connected ? QString::fromUtf8(loopStateName(state)).toUpper() : tr("DISCONNECTED");
  const char* color = state == LoopState::kRunning    ? "#106010"
                      : state == LoopState::kFault    ? "#b00000"
                      : state == LoopState::kEstopped ? "#c06000"
                                                      : "#444";
  state_->setText(QString("<b style='color:%1'>%2</b>").arg(color, name));
}

}  // namespace cranelab::ui
