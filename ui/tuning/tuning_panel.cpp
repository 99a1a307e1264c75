#include "tuning/tuning_panel.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "tuning/gain_knob.h"
#include "tuning/stability_indicator.h"

namespace cranelab::ui {
namespace {
constexpr double kDeg = M_PI / 180.0;

// Rows of the gain grid: name, unit of the x and theta knob, range, help.
struct GainRow {
  const char* name;
  const char* unit_x;
  const char* unit_theta;
  double max_x, max_theta;
  const char* help;
};
const GainRow kGainRows[5] = {
    {"λ1", "1/s", "1/s", 20, 10, "proportional weight of the tracking error in s"},
    {"λ2", "1/s²", "1/s²", 30, 10, "integral weight (ISMC only; SMC ignores it)"},
    {"λ3", "m/(rad·s)", "1/s", 5, 5, "weight of the swing angle in s"},
    {"α", "m/rad", "-", 2, 2, "weight of the swing rate in s; eq. 35 needs L²m2+J2 > α L m2 (x_d)"},
    {"K", "m/s²", "rad/s²", 20, 40,
     "switching gain in s' = -K sat(s, ε); ISMC needs K above the Coulomb level A·μ"},
};

Vec2* gainField(SlidingGains& g, int row) {
  Vec2* fields[5] = {&g.lambda1, &g.lambda2, &g.lambda3, &g.alpha, &g.K};
  return fields[row];
}
}  // namespace

TuningPanel::Range TuningPanel::gainRange(int gain, int axis) {
  const GainRow& row = kGainRows[std::clamp(gain, 0, 4)];
  return {0.0, axis ? row.max_theta : row.max_x};
}

TuningPanel::TuningPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QFormLayout;
  controller_ = new QComboBox;
  controller_->addItem(tr("SMC (eq. 14)"));
  controller_->addItem(tr("ISMC (eq. 18)"));
  controller_->setCurrentIndex(1);
  controller_->setToolTip(
      tr("Each controller keeps its own gains. Switching to ISMC while running "
         "is bumpless (the integral takes over the force); to SMC the force may jump"));
  connect(controller_, &QComboBox::currentIndexChanged, this, [this](int i) {
    showGains(gains_[i]);
    reaching_free_->setEnabled(i == 1);
    emitChanged();
  });
  top->addRow(tr("Controller"), controller_);
  epsilon_ = new GainKnob({"ε", "", epsilonRange().min, epsilonRange().max, 0.05, 3,
                           tr("boundary layer of sat(s, ε), eq. 26; 0 = sign")});
  connect(epsilon_, &GainKnob::valueChanged, this, [this] { emitChanged(); });
  top->addRow(tr("Boundary layer"), epsilon_);
  reaching_free_ = new QCheckBox(tr("Reaching-free start (s(0) = 0)"));
  reaching_free_->setToolTip(
      tr("ISMC: initialise the integral so that the run starts on the surface"));
  connect(reaching_free_, &QCheckBox::toggled, this, [this] { emitChanged(); });
  top->addRow(QString(), reaching_free_);
  layout->addLayout(top);
  layout->addWidget(buildGainGrid());
  indicator_ = new StabilityIndicator;
  layout->addWidget(indicator_);
  layout->addWidget(buildSetpoints());
  layout->addWidget(buildPresetRow());
  layout->addStretch(1);
  setParameters(RuntimeParameters{});
}

QWidget* TuningPanel::buildGainGrid() {
  auto* box = new QGroupBox(tr("Gains (live)"));
  auto* grid = new QGridLayout(box);
  grid->addWidget(new QLabel(tr("<b>x (trolley)</b>")), 0, 0);
  grid->addWidget(new QLabel(tr("<b>θ (jib)</b>")), 0, 1);
  for (int r = 0; r < 5; ++r) {
    const GainRow& row = kGainRows[r];
    for (int axis = 0; axis < 2; ++axis) {
      KnobSpec spec{QString::fromUtf8(row.name) + (axis ? " θ" : " x"),
                    QString::fromUtf8(axis ? row.unit_theta : row.unit_x),
                    gainRange(r, axis).min,
                    gainRange(r, axis).max,
                    r == 4 ? 0.0001 : 0.01,
                    4,
                    QString::fromUtf8(row.help)};
      if (spec.unit == "-") spec.unit.clear();
      knobs_[r][axis] = new GainKnob(spec);
      connect(knobs_[r][axis], &GainKnob::valueChanged, this, &TuningPanel::onKnobChanged);
      grid->addWidget(knobs_[r][axis], r + 1, axis);
    }
  }
  return box;
}

QWidget* TuningPanel::buildSetpoints() {
  auto* box = new QGroupBox(tr("Set-points"));
  auto* row = new QHBoxLayout(box);
  x_d_ = new QDoubleSpinBox;
  x_d_->setRange(xTargetRange().min, xTargetRange().max);
  x_d_->setDecimals(3);
  x_d_->setSingleStep(0.01);
  x_d_->setSuffix(" m");
  x_d_->setToolTip(tr("Trolley target x_d in metres (the safety limits still apply)"));
  theta_d_ = new QDoubleSpinBox;
  theta_d_->setRange(thetaTargetRange().min / kDeg, thetaTargetRange().max / kDeg);
  theta_d_->setDecimals(1);
  theta_d_->setSuffix(" °");
  theta_d_->setToolTip(tr("Jib target θ_d in degrees"));
  auto* move = new QPushButton(tr("Move"));
  move->setToolTip(tr("Send the crane to these set-points (Ctrl+M)"));
  move->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
  connect(move, &QPushButton::clicked, this, &TuningPanel::requestMove);
  row->addWidget(new QLabel("x_d"));
  row->addWidget(x_d_);
  row->addWidget(new QLabel(QString::fromUtf8("θ_d")));
  row->addWidget(theta_d_);
  row->addWidget(move);
  return box;
}

QWidget* TuningPanel::buildPresetRow() {
  auto* box = new QGroupBox(tr("Presets"));
  auto* row = new QHBoxLayout(box);
  auto* load = new QPushButton(tr("Load…"));
  auto* save = new QPushButton(tr("Save…"));
  auto* good = new QPushButton(tr("Known good"));
  good->setToolTip(tr("Reset this controller's gains and ε to the shipped, checked defaults"));
  connect(load, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Load gains"), preset_folder_, "Gains (*.json)");
    if (!path.isEmpty()) loadPreset(path);
  });
  connect(save, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save gains"), preset_folder_, "Gains (*.json)");
    if (!path.isEmpty()) savePreset(path);
  });
  connect(good, &QPushButton::clicked, this, &TuningPanel::resetToKnownGood);
  row->addWidget(load);
  row->addWidget(save);
  row->addWidget(good);
  return box;
}

void TuningPanel::showGains(const SlidingGains& g) {
  SlidingGains copy = g;
  for (int r = 0; r < 5; ++r)
    for (int axis = 0; axis < 2; ++axis)
      knobs_[r][axis]->setValueSilently((*gainField(copy, r))[axis]);
}

void TuningPanel::onKnobChanged() {
  SlidingGains& g = gains_[controller_->currentIndex()];
  for (int r = 0; r < 5; ++r)
    for (int axis = 0; axis < 2; ++axis) (*gainField(g, r))[axis] = knobs_[r][axis]->value();
  emitChanged();
}

void TuningPanel::emitChanged() {
  const RuntimeParameters p = parameters();
  indicator_->analyse(p.controller.gains, p.controller.type, p.setpoint[0]);
  emit parametersChanged(p);
}

void TuningPanel::setParameters(const RuntimeParameters& p) {
  applied_ = p;
  gains_[index(p.controller.type)] = p.controller.gains;
  {
    const QSignalBlocker block(controller_);
    controller_->setCurrentIndex(index(p.controller.type));
  }
  epsilon_->setValueSilently(p.controller.epsilon);
  {
    const QSignalBlocker block(reaching_free_);
    reaching_free_->setChecked(p.controller.reaching_free);
    reaching_free_->setEnabled(p.controller.type == ControllerType::kIsmc);
  }
  showGains(p.controller.gains);
  x_d_->setValue(p.setpoint[0]);
  theta_d_->setValue(p.setpoint[1] / kDeg);
  indicator_->analyse(p.controller.gains, p.controller.type, p.setpoint[0]);
}

RuntimeParameters TuningPanel::parameters() const {
  RuntimeParameters p = applied_;
  p.controller.type =
      controller_->currentIndex() == 1 ? ControllerType::kIsmc : ControllerType::kSmc;
  p.controller.gains = gains_[controller_->currentIndex()];
  p.controller.epsilon = epsilon_->value();
  p.controller.reaching_free =
      reaching_free_->isChecked() && p.controller.type == ControllerType::kIsmc;
  return p;
}

void TuningPanel::setGainsFor(ControllerType type, const SlidingGains& g) {
  gains_[index(type)] = g;
  if (index(type) == controller_->currentIndex()) {
    showGains(g);
    emitChanged();
  }
}

void TuningPanel::resetToKnownGood() {
  const ControllerType type = parameters().controller.type;
  epsilon_->setValueSilently(2.0);
  setGainsFor(type, defaultGains(type));
}

void TuningPanel::loadPreset(const QString& path) {
  SlidingGains g;
  QString error;
  if (!preset_io_.load || !preset_io_.load(path, &g, &error)) {
    emit presetError(tr("Could not load the preset: %1").arg(error));
    return;  // the knobs keep their values
  }
  setGainsFor(parameters().controller.type, g);
}

void TuningPanel::savePreset(const QString& path) {
  QString error;
  if (!preset_io_.save || !preset_io_.save(path, parameters().controller.gains, &error))
    emit presetError(tr("Could not save the preset: %1").arg(error));
}

void TuningPanel::requestMove() {
  applied_.setpoint = Vec2(x_d_->value(), theta_d_->value() * kDeg);
  const RuntimeParameters p = parameters();
  indicator_->analyse(p.controller.gains, p.controller.type, p.setpoint[0]);
  emit moveRequested(p);
}

}  // namespace cranelab::ui
