#include "panels/simulator_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "control/controller_registry.h"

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
  buildGhostRow(form);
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

namespace cranelab::ui {

void SimulatorPanel::buildGhostRow(QFormLayout* form) {
  for (ControllerId id = 0; id < static_cast<ControllerId>(controllerRegistry().size()); ++id) {
    ghost_gains_.push_back(defaultControllerSettings(id));
    ghost_source_.push_back(tr("shipped gains"));
  }
  ghost_ = new QCheckBox(tr("Ghost crane"));
  ghost_->setObjectName("ghostCrane");
  ghost_->setToolTip(
      tr("A second simulated crane, identical, run by the controller chosen here on the same "
         "moves and pushes: a translucent orange crane in the 3D view, dashed orange lines in "
         "the plots"));
  ghost_controller_ = new QComboBox;
  ghost_controller_->setObjectName("ghostController");
  for (ControllerId id = 0; id < static_cast<ControllerId>(controllerRegistry().size()); ++id)
    ghost_controller_->addItem(QString::fromUtf8(controllerInfo(id).name).toUpper(), id);
  ghost_controller_->setCurrentIndex(
      std::max(0, ghost_controller_->findData(findController("smc"))));
  ghost_controller_->setToolTip(tr("The ghost's controller (every registered one)"));
  auto* copy = new QPushButton(tr("Copy gains"));
  copy->setObjectName("ghostCopyGains");
  copy->setToolTip(tr("The ghost's controller with the gains the tuning panel holds for it"));
  connect(copy, &QPushButton::clicked, this,
          [this] { emit ghostGainsRequested(ghost_controller_->currentData().toInt()); });
  auto* row = new QHBoxLayout;
  row->addWidget(ghost_);
  row->addWidget(ghost_controller_, 1);
  row->addWidget(copy);
  form->addRow(row);
  ghost_label_ = new QLabel;
  ghost_label_->setObjectName("ghostLabel");
  ghost_label_->setWordWrap(true);
  form->addRow(ghost_label_);
  const auto changed = [this] {
    ghost_stopped_ = false;
    showGhostLabel();
    emit ghostChanged(ghost());
  };
  connect(ghost_, &QCheckBox::toggled, this, changed);
  connect(ghost_controller_, &QComboBox::currentIndexChanged, this, changed);
  showGhostLabel();
}

GhostSettings SimulatorPanel::ghost() const {
  const ControllerId id = ghost_controller_->currentData().toInt();
  return {ghost_->isChecked(), ghost_gains_[static_cast<std::size_t>(id)]};
}

void SimulatorPanel::setGhostGains(const ControllerSettings& settings, const QString& source) {
  const auto id = static_cast<std::size_t>(settings.controller);
  if (id >= ghost_gains_.size()) return;
  ghost_gains_[id] = settings;
  ghost_source_[id] = source;
  showGhostLabel();
  if (ghost_controller_->currentData().toInt() == settings.controller) emit ghostChanged(ghost());
}

void SimulatorPanel::setGhostChecked(bool on) {
  const QSignalBlocker block(ghost_);
  ghost_->setChecked(on);
  showGhostLabel();
}

void SimulatorPanel::showGhostState(bool on, bool stopped) {
  if (stopped == ghost_stopped_ || !on) return;
  ghost_stopped_ = stopped;
  showGhostLabel();
}

void SimulatorPanel::showGhostLabel() {
  const ControllerId id = ghost_controller_->currentData().toInt();
  const QString what = tr("%1, %2").arg(ghost_controller_->currentText(),
                                        ghost_source_[static_cast<std::size_t>(id)]);
  if (!ghost_->isChecked()) {
    ghost_label_->setText(tr("Ghost off (would run %1)").arg(what));
    ghost_label_->setStyleSheet({});
  } else if (ghost_stopped_) {
    ghost_label_->setText(tr("Ghost STOPPED: it diverged (%1). Switch it off and on, or start "
                             "the next run, to restart it")
                              .arg(what));
    ghost_label_->setStyleSheet("color:#b00000; font-weight:bold;");
  } else {
    ghost_label_->setText(tr("Ghost runs %1").arg(what));
    ghost_label_->setStyleSheet("color:#b35600; font-weight:bold;");
  }
}

}  // namespace cranelab::ui
