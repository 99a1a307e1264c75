#include "panels/simulator_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace cranelab::ui {
namespace {
constexpr double kPushRadPerS = 0.35;  // ~ a 5 deg swing: visible, well inside the 30 deg limit
}

SimulatorPanel::SimulatorPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* box = new QGroupBox(tr("Simulator (teaching)"));
  auto* form = new QFormLayout(box);
  auto* push_alpha = new QPushButton(tr("Push α"));
  auto* push_beta = new QPushButton(tr("Push β"));
  push_alpha->setToolTip(
      tr("An impulse on the in-plane swing (%1 rad/s) (Ctrl+1)").arg(kPushRadPerS));
  push_beta->setToolTip(
      tr("An impulse on the out-of-plane swing (%1 rad/s) (Ctrl+2)").arg(kPushRadPerS));
  push_alpha->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
  push_beta->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_2));
  connect(push_alpha, &QPushButton::clicked, this,
          [this] { emit pushRequested(kAlpha, kPushRadPerS); });
  connect(push_beta, &QPushButton::clicked, this,
          [this] { emit pushRequested(kBeta, kPushRadPerS); });
  auto* pushes = new QHBoxLayout;
  pushes->addWidget(push_alpha);
  pushes->addWidget(push_beta);
  form->addRow(tr("Payload"), pushes);
  noise_ = new QCheckBox(tr("Sensor noise"));
  noise_->setToolTip(tr("Gaussian encoder noise on top of the quantisation"));
  friction_ = new QCheckBox(tr("Friction in the plant"));
  friction_->setChecked(true);
  friction_->setObjectName("friction");
  friction_->setToolTip(
      tr("The uncertainty of the paper's study: the controller's model has none"));
  mass_scale_ = new QDoubleSpinBox;
  mass_scale_->setRange(0.25, 4.0);
  mass_scale_->setSingleStep(0.25);
  mass_scale_->setValue(1.0);
  mass_scale_->setSuffix(" ×");
  mass_scale_->setToolTip(tr("Simulated payload mass / the controller's nominal 0.32 kg"));
  reset_crane_ = new QPushButton(tr("Reset crane to rest"));
  reset_crane_->setToolTip(
      tr("The simulated crane back to x = 0.05 m, θ = 0, no swing, at rest (when stopped)"));
  connect(reset_crane_, &QPushButton::clicked, this, &SimulatorPanel::resetCraneRequested);
  form->addRow(noise_);
  form->addRow(friction_);
  form->addRow(tr("Payload mass"), mass_scale_);
  form->addRow(reset_crane_);
  auto emit_options = [this] { emit optionsChanged(options()); };
  connect(noise_, &QCheckBox::toggled, this, emit_options);
  connect(friction_, &QCheckBox::toggled, this, emit_options);
  connect(mass_scale_, &QDoubleSpinBox::valueChanged, this, emit_options);
  layout->addWidget(box);
}

SimulatorOptions SimulatorPanel::options() const {
  return {friction_->isChecked(), mass_scale_->value(), noise_->isChecked()};
}

void SimulatorPanel::setRunning(bool running) {
  const QString why = running ? tr("Stop the run to change this") : QString();
  for (QWidget* w : {static_cast<QWidget*>(noise_), static_cast<QWidget*>(friction_),
                     static_cast<QWidget*>(mass_scale_), static_cast<QWidget*>(reset_crane_)}) {
    w->setEnabled(!running);
    w->setStatusTip(why);
  }
}

void SimulatorPanel::setOptions(const SimulatorOptions& o) {
  const QSignalBlocker b1(noise_), b2(friction_), b3(mass_scale_);
  noise_->setChecked(o.sensor_noise);
  friction_->setChecked(o.friction);
  mass_scale_->setValue(o.payload_mass_scale);
}

}  // namespace cranelab::ui
