#include "panels/run_controls.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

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
  estop_->setMinimumSize(190, 44);
  estop_->setFocusPolicy(Qt::NoFocus);
  setFocusPolicy(Qt::StrongFocus);  // a neutral place for the focus: Space there is the e-stop
  estop_->setStyleSheet(
      "QPushButton#emergencyStop { background: #c0001a; color: white; font-weight: bold; "
      "font-size: 15px;"
      " border: 3px solid #7a0010; border-radius: 6px; }"
      "QPushButton#emergencyStop:pressed { background: #80000f; }");
  state_ = new QLabel;
  state_->setMinimumWidth(150);
  connect(start_, &QPushButton::clicked, this, &RunControls::startRequested);
  connect(stop_, &QPushButton::clicked, this, &RunControls::stopRequested);
  connect(reset_, &QPushButton::clicked, this, &RunControls::resetRequested);
  connect(estop_, &QPushButton::clicked, this, &RunControls::emergencyStopRequested);
  row->addWidget(start_);
  row->addWidget(stop_);
  row->addWidget(reset_);
  row->addSpacing(16);
  row->addWidget(state_);
  row->addStretch(1);
  row->addWidget(estop_);
  showState(false, LoopState::kIdle);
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
