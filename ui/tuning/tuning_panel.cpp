#include "tuning/tuning_panel.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "tuning/gain_knob.h"
#include "tuning/stability_indicator.h"

namespace cranelab::ui {
namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr int kLambda2 = 1;
const char* const kPendingStyle = "QDoubleSpinBox { background: #fff0a0; }";

// Rows of the gain grid: name, unit of the x and theta knob, range, slider, help.
struct GainRow {
  const char* name;
  const char* unit_x;
  const char* unit_theta;
  double max_x, max_theta;
  KnobScale scale;
  double span_x, span_theta;  ///< linear: the slider's width; log: the factor each way
  double step;
  const char* help;
};
// The slider spans are about the useful sweep around the shipped values (docs/gui.md §5).
// K is logarithmic: ISMC's K (0.04, 0.12) and SMC's (4.1, 10.2) are two decades apart.
const GainRow kGainRows[5] = {
    {"λ1", "1/s", "1/s", 20, 10, KnobScale::kLinear, 4, 1.2, 0.01,
     "proportional weight of the tracking error in s"},
    {"λ2", "1/s²", "1/s²", 30, 10, KnobScale::kLinear, 6, 2, 0.01,
     "integral weight (ISMC only; SMC ignores it)"},
    {"λ3", "m/(rad·s)", "1/s", 5, 5, KnobScale::kLinear, 1, 0.4, 0.01,
     "weight of the swing angle in s"},
    {"α", "m/rad", "rad/rad", 2, 2, KnobScale::kLinear, 0.5, 1, 0.01,
     "weight of the swing rate in s; eq. 35 needs L²·m₂ + J₂ > α·L·m₂ (θ: ·x_d)"},
    {"K", "m/s²", "rad/s²", 20, 40, KnobScale::kLog, 10, 10, 0.0001,
     "switching gain in s' = −K sat(s, ε); ISMC needs K above the Coulomb level A·μ"},
};

Vec2* gainField(SlidingGains& g, int row) {
  Vec2* fields[5] = {&g.lambda1, &g.lambda2, &g.lambda3, &g.alpha, &g.K};
  return fields[row];
}

QString controllerName(ControllerType t) {
  return t == ControllerType::kIsmc ? "ISMC" : "SMC";
}

QString pairText(const Vec2& v) {
  return QString("%1, %2").arg(v[0], 0, 'g', 4).arg(v[1], 0, 'g', 4);
}

bool sameController(const ControllerConfig& a, const ControllerConfig& b) {
  return a.type == b.type && a.epsilon == b.epsilon && a.reaching_free == b.reaching_free &&
         a.gains.lambda1 == b.gains.lambda1 && a.gains.lambda2 == b.gains.lambda2 &&
         a.gains.lambda3 == b.gains.lambda3 && a.gains.alpha == b.gains.alpha &&
         a.gains.K == b.gains.K;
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
    updateIgnoredKnobs();
    emitChanged();
  });
  top->addRow(tr("Controller"), controller_);
  // s has the units of a velocity per axis (m/s for x, rad/s for theta), and one epsilon
  // serves both rows of sat(s, eps): its unit is that of each row's s.
  epsilon_ = new GainKnob({"ε", "m/s | rad/s", epsilonRange().min, epsilonRange().max, 0.01, 3,
                           tr("boundary layer of sat(s, ε), eq. 26, in the units of s (m/s in "
                              "the x row, rad/s in the θ row); 0 = sign function"),
                           KnobScale::kLog, 10});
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
  layout->addWidget(buildApplyRow());
  // The set-points and Move come first: the operator's most used control must be on the
  // screen without scrolling, also on a 1366×768 laptop.
  layout->insertWidget(0, buildSetpoints());
  layout->addWidget(buildPresetRow());
  layout->addStretch(1);
  setParameters(RuntimeParameters{});
}

QWidget* TuningPanel::buildGainGrid() {
  auto* box = new QGroupBox(tr("Gains (live)"));
  auto* grid = new QGridLayout(box);
  grid->setVerticalSpacing(8);
  grid->addWidget(new QLabel(tr("<b>x (trolley)</b>")), 0, 0);
  grid->addWidget(new QLabel(tr("<b>θ (jib)</b>")), 0, 1);
  for (int r = 0; r < 5; ++r) {
    const GainRow& row = kGainRows[r];
    for (int axis = 0; axis < 2; ++axis) {
      const KnobSpec spec{QString::fromUtf8(row.name) + (axis ? " θ" : " x"),
                          QString::fromUtf8(axis ? row.unit_theta : row.unit_x),
                          gainRange(r, axis).min,
                          gainRange(r, axis).max,
                          row.step,
                          4,
                          QString::fromUtf8(row.help),
                          row.scale,
                          axis ? row.span_theta : row.span_x};
      knobs_[r][axis] = new GainKnob(spec);
      connect(knobs_[r][axis], &GainKnob::valueChanged, this, &TuningPanel::onKnobChanged);
      grid->addWidget(knobs_[r][axis], r + 1, axis);
    }
  }
  return box;
}

QWidget* TuningPanel::buildApplyRow() {
  apply_row_ = new QWidget;
  auto* column = new QVBoxLayout(apply_row_);
  column->setContentsMargins(0, 0, 0, 0);
  apply_warning_ = new QLabel;
  apply_warning_->setObjectName("applyWarning");
  apply_warning_->setWordWrap(true);
  apply_warning_->setStyleSheet("color: #a00000; font-weight: bold;");
  apply_anyway_ = new QPushButton(tr("Apply anyway"));
  apply_anyway_->setToolTip(
      tr("Send this set to the crane although the indicator calls it "
         "unstable"));
  revert_ = new QPushButton(tr("Revert to last stable"));
  revert_->setToolTip(tr("Show and apply the last set the indicator called stable"));
  connect(apply_anyway_, &QPushButton::clicked, this, &TuningPanel::applyAnyway);
  connect(revert_, &QPushButton::clicked, this, &TuningPanel::revertToLastStable);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(apply_anyway_);
  buttons->addWidget(revert_);
  buttons->addStretch(1);
  column->addWidget(apply_warning_);
  column->addLayout(buttons);
  apply_row_->hide();
  return apply_row_;
}

QWidget* TuningPanel::buildSetpoints() {
  auto* box = new QGroupBox(tr("Set-points"));
  auto* column = new QVBoxLayout(box);
  auto* row = new QHBoxLayout;
  x_d_ = new QDoubleSpinBox;
  x_d_->setDecimals(3);
  x_d_->setSingleStep(0.01);
  x_d_->setSuffix(" m");
  theta_d_ = new QDoubleSpinBox;
  theta_d_->setDecimals(1);
  theta_d_->setSuffix(" °");
  auto* move = new QPushButton(tr("Move"));
  move->setToolTip(tr("Send the crane to these set-points (Ctrl+M)"));
  move->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
  connect(move, &QPushButton::clicked, this, &TuningPanel::requestMove);
  connect(x_d_, &QDoubleSpinBox::valueChanged, this, [this] { updateSetpointPending(); });
  connect(theta_d_, &QDoubleSpinBox::valueChanged, this, [this] { updateSetpointPending(); });
  row->addWidget(new QLabel("x_d"));
  row->addWidget(x_d_, 1);
  row->addWidget(new QLabel(QString::fromUtf8("θ_d")));
  row->addWidget(theta_d_, 1);
  row->addWidget(move);
  setpoint_limits_ = new QLabel;
  setpoint_limits_->setObjectName("setpointLimits");
  setpoint_limits_->setWordWrap(true);
  setpoint_limits_->setStyleSheet("color: #505050; font-size: small;");
  setpoint_pending_ = new QLabel(tr("● Not sent yet — press Move"));
  setpoint_pending_->setObjectName("setpointPending");
  setpoint_pending_->setStyleSheet("background: #fff0a0; padding: 2px;");
  setpoint_pending_->hide();
  column->addLayout(row);
  column->addWidget(setpoint_pending_);
  column->addWidget(setpoint_limits_);
  return box;
}

QWidget* TuningPanel::buildPresetRow() {
  auto* box = new QGroupBox(tr("Presets"));
  auto* row = new QHBoxLayout(box);
  auto* load = new QPushButton(tr("Load…"));
  auto* save = new QPushButton(tr("Save…"));
  auto* good = new QPushButton(tr("Known good"));
  load->setToolTip(tr("Load a gains file; a file for the other controller asks first"));
  save->setToolTip(tr("Save this controller's gains with the controller and ε"));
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

ControllerType TuningPanel::selectedType() const {
  return controller_->currentIndex() == 1 ? ControllerType::kIsmc : ControllerType::kSmc;
}

void TuningPanel::showGains(const SlidingGains& g) {
  SlidingGains copy = g;
  for (int r = 0; r < 5; ++r)
    for (int axis = 0; axis < 2; ++axis)
      knobs_[r][axis]->setValueSilently((*gainField(copy, r))[axis]);
}

void TuningPanel::showController(ControllerType type) {
  {
    const QSignalBlocker block(controller_);
    controller_->setCurrentIndex(index(type));
  }
  reaching_free_->setEnabled(type == ControllerType::kIsmc);
  showGains(gains_[index(type)]);
  updateIgnoredKnobs();
}

void TuningPanel::updateIgnoredKnobs() {
  const bool smc = selectedType() == ControllerType::kSmc;
  for (int axis = 0; axis < 2; ++axis)
    knobs_[kLambda2][axis]->setIgnored(smc, tr("SMC (eq. 14) has no integral term: it ignores "
                                               "λ2. The value is kept for ISMC-style files."));
}

void TuningPanel::onKnobChanged() {
  SlidingGains& g = gains_[controller_->currentIndex()];
  for (int r = 0; r < 5; ++r)
    for (int axis = 0; axis < 2; ++axis) (*gainField(g, r))[axis] = knobs_[r][axis]->value();
  emitChanged();
}

void TuningPanel::emitChanged() {
  const RuntimeParameters p = parameters();
  indicator_->analyse(p.controller, p.setpoint);
  release(p, false);
}

void TuningPanel::release(const RuntimeParameters& p, bool move) {
  if (on_hardware_ && indicator_->warning()) {
    held_ = Held{p, move};  // a knob change replaces a held Move: Move again to send it
    updateApplyWarning();
    return;
  }
  held_.reset();
  emitReleased(p, move);
}

void TuningPanel::emitReleased(const RuntimeParameters& p, bool move) {
  released_ = p.controller;
  released_warning_ = indicator_->warning();
  if (!released_warning_) last_stable_ = p.controller;
  if (move) {
    applied_.setpoint = p.setpoint;
    moved_boxes_ = Vec2(p.setpoint[0], p.setpoint[1] / kDeg);
    updateSetpointPending();
  }
  updateApplyWarning();
  if (move)
    emit moveRequested(p);
  else
    emit parametersChanged(p);
}

void TuningPanel::applyAnyway() {
  if (!held_) return;
  const Held h = *held_;
  held_.reset();
  emitReleased(h.params, h.move);
}

void TuningPanel::revertToLastStable() {
  held_.reset();
  const ControllerConfig& c = last_stable_;
  gains_[index(c.type)] = c.gains;
  epsilon_->setValueSilently(c.epsilon);
  {
    const QSignalBlocker block(reaching_free_);
    reaching_free_->setChecked(c.reaching_free);
  }
  showController(c.type);
  emitChanged();
}

void TuningPanel::updateApplyWarning() {
  QString text;
  if (held_) {
    text = held_->move ? tr("⚠ Move not sent: the indicator is red for this set at the new "
                            "set-point. The crane keeps its target and the applied set.")
                       : tr("⚠ Not applied: the indicator is red for this set. The crane "
                            "keeps the set applied before (%1, ε = %2).")
                             .arg(controllerName(released_.type))
                             .arg(released_.epsilon);
  } else if (released_warning_) {
    text = on_hardware_ ? tr("⚠ Applied anyway: the crane runs a set the indicator is red "
                             "for.")
                        : tr("⚠ Applied to the simulator although the indicator is red: expect "
                             "it to misbehave. On the crane it would be held back until "
                             "confirmed.");
  }
  apply_warning_->setText(text);
  apply_anyway_->setVisible(held_.has_value());
  revert_->setVisible(!text.isEmpty() && !sameController(last_stable_, parameters().controller));
  apply_row_->setVisible(!text.isEmpty());
}

void TuningPanel::setOnRealHardware(bool on) {
  on_hardware_ = on;
  if (on && released_warning_ && !held_) {
    // The set running on the simulator is unstable: the crane gets the last stable one.
    held_ = Held{parameters(), false};
    released_ = last_stable_;
    released_warning_ = false;
  }
  updateApplyWarning();
}

RuntimeParameters TuningPanel::parameters() const {
  RuntimeParameters p = applied_;
  p.controller.type = selectedType();
  p.controller.gains = gains_[controller_->currentIndex()];
  p.controller.epsilon = epsilon_->value();
  p.controller.reaching_free =
      reaching_free_->isChecked() && p.controller.type == ControllerType::kIsmc;
  return p;
}

RuntimeParameters TuningPanel::appliedParameters() const {
  RuntimeParameters p = parameters();
  p.controller = released_;
  return p;
}

void TuningPanel::setParameters(const RuntimeParameters& p) {
  applied_ = p;
  updateSetpointLimits(p.limits);
  applied_.setpoint[0] = std::clamp(p.setpoint[0], p.limits.x_min_m, p.limits.x_max_m);
  applied_.setpoint[1] = std::clamp(p.setpoint[1], p.limits.theta_min_rad, p.limits.theta_max_rad);
  gains_[index(p.controller.type)] = p.controller.gains;
  epsilon_->setValueSilently(p.controller.epsilon);
  {
    const QSignalBlocker block(reaching_free_);
    reaching_free_->setChecked(p.controller.reaching_free);
  }
  showController(p.controller.type);
  {
    const QSignalBlocker bx(x_d_), bt(theta_d_);
    x_d_->setValue(applied_.setpoint[0]);
    theta_d_->setValue(applied_.setpoint[1] / kDeg);
  }
  moved_boxes_ = Vec2(x_d_->value(), theta_d_->value());
  updateSetpointPending();
  const RuntimeParameters shown = parameters();
  indicator_->analyse(shown.controller, shown.setpoint);
  // Shown, not emitted: the caller writes the set to the runtime (appliedParameters()).
  held_.reset();
  released_ = shown.controller;
  released_warning_ = indicator_->warning();
  if (!released_warning_) last_stable_ = shown.controller;
  if (on_hardware_ && released_warning_) {
    held_ = Held{shown, false};
    released_ = last_stable_;
    released_warning_ = false;
  }
  updateApplyWarning();
}

void TuningPanel::updateSetpointLimits(const SafetyLimits& limits) {
  const QSignalBlocker bx(x_d_), bt(theta_d_);
  x_d_->setRange(limits.x_min_m, limits.x_max_m);
  theta_d_->setRange(limits.theta_min_rad / kDeg, limits.theta_max_rad / kDeg);
  const QString x_text =
      tr("%1–%2 m").arg(limits.x_min_m, 0, 'f', 3).arg(limits.x_max_m, 0, 'f', 3);
  const QString theta_text = tr("%1…%2°").arg(
      QString::number(limits.theta_min_rad / kDeg, 'g', 4).replace('-', QChar(0x2212)),
      QString::number(limits.theta_max_rad / kDeg, 'g', 4));
  setpoint_limits_->setText(
      tr("Travel limits (safety supervisor): x_d %1, θ_d %2").arg(x_text, theta_text));
  x_d_->setToolTip(tr("Trolley target x_d, within the travel limits %1. Editing sends nothing: "
                      "press Move.")
                       .arg(x_text));
  theta_d_->setToolTip(
      tr("Jib target θ_d, within the slew limits %1. Editing sends nothing: press Move.")
          .arg(theta_text));
}

bool TuningPanel::setpointPending() const {
  return std::abs(x_d_->value() - moved_boxes_[0]) > 1e-9 ||
         std::abs(theta_d_->value() - moved_boxes_[1]) > 1e-9;
}

void TuningPanel::updateSetpointPending() {
  const bool x_pending = std::abs(x_d_->value() - moved_boxes_[0]) > 1e-9;
  const bool theta_pending = std::abs(theta_d_->value() - moved_boxes_[1]) > 1e-9;
  x_d_->setStyleSheet(x_pending ? kPendingStyle : "");
  theta_d_->setStyleSheet(theta_pending ? kPendingStyle : "");
  setpoint_pending_->setVisible(x_pending || theta_pending);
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

ControllerType TuningPanel::likelyController(const SlidingGains& g) const {
  // Distance in decades between K and each controller's shipped K (they are ~2 apart).
  auto distance = [&](ControllerType t) {
    const Vec2 ref = defaultGains(t).K;
    double d = 0.0;
    for (int i = 0; i < 2; ++i) d += std::abs(std::log10(std::max(g.K[i], 1e-12) / ref[i]));
    return d;
  };
  return distance(ControllerType::kSmc) < distance(ControllerType::kIsmc) ? ControllerType::kSmc
                                                                          : ControllerType::kIsmc;
}

int TuningPanel::ask(const QString& title, const QString& text, const QStringList& answers) {
  if (ask_) return ask_(title, text, answers);
  QMessageBox box(QMessageBox::Question, title, text, QMessageBox::Cancel, this);
  QList<QPushButton*> buttons;
  for (const QString& a : answers) buttons << box.addButton(a, QMessageBox::AcceptRole);
  box.setDefaultButton(QMessageBox::Cancel);
  box.exec();
  return static_cast<int>(buttons.indexOf(qobject_cast<QPushButton*>(box.clickedButton())));
}

void TuningPanel::loadPreset(const QString& path) {
  Preset preset;
  QString error;
  if (!preset_io_.load || !preset_io_.load(path, &preset, &error)) {
    emit presetError(tr("Could not load the preset: %1").arg(error));
    return;  // the knobs keep their values
  }
  const SlidingGains& gains = preset;
  const QString file = QFileInfo(path).fileName();
  const ControllerType selected = selectedType();
  ControllerType target = preset.controller.value_or(selected);
  if (preset.controller && *preset.controller != selected) {
    const QString other = controllerName(*preset.controller);
    const int answer =
        ask(tr("Preset for %1").arg(other),
            tr("“%1” holds %2 gains (K = %3), but %4 is selected (K = %5). Each controller keeps "
               "its own gains: load it into %2 and switch to %2?")
                .arg(file, other, pairText(gains.K), controllerName(selected),
                     pairText(gains_[index(selected)].K)),
            {tr("Switch to %1 and load").arg(other)});
    if (answer != 0) return;
  } else if (!preset.controller && likelyController(gains) != selected) {
    // An old file does not say; a K a hundred times off is a file for the other controller.
    const ControllerType likely = likelyController(gains);
    const int answer = ask(
        tr("Which controller?"),
        tr("“%1” does not say which controller it is for, and its K (%2) looks like a %3 set "
           "(shipped %3 K: %4; %5 K: %6).")
            .arg(file, pairText(gains.K), controllerName(likely), pairText(defaultGains(likely).K),
                 controllerName(selected), pairText(defaultGains(selected).K)),
        {tr("Load into %1").arg(controllerName(likely)),
         tr("Load into %1 anyway").arg(controllerName(selected))});
    if (answer < 0) return;
    target = answer == 0 ? likely : selected;
  }
  gains_[index(target)] = gains;
  if (preset.epsilon) epsilon_->setValueSilently(*preset.epsilon);
  showController(target);
  emitChanged();
  QString what = tr("Loaded %1 gains").arg(controllerName(target));
  if (preset.epsilon) {
    what += tr(" and ε = %1").arg(epsilon_->value());
    if (epsilon_->value() != *preset.epsilon)
      what += tr(" (the file's %1 is outside %2–%3)")
                  .arg(*preset.epsilon)
                  .arg(epsilonRange().min)
                  .arg(epsilonRange().max);
  }
  emit presetMessage(tr("%1 from %2").arg(what, path));
}

void TuningPanel::savePreset(const QString& requested) {
  QString path = requested;
  if (!path.endsWith(".json", Qt::CaseInsensitive)) path += ".json";
  const RuntimeParameters p = parameters();
  Preset preset;
  static_cast<SlidingGains&>(preset) = p.controller.gains;
  preset.controller = p.controller.type;
  preset.epsilon = p.controller.epsilon;
  QString error;
  if (!preset_io_.save || !preset_io_.save(path, preset, &error)) {
    emit presetError(tr("Could not save the preset: %1").arg(error));
    return;
  }
  emit presetMessage(tr("Saved %1 gains and ε = %2 to %3")
                         .arg(controllerName(p.controller.type))
                         .arg(p.controller.epsilon)
                         .arg(path));
}

void TuningPanel::requestMove() {
  RuntimeParameters p = parameters();
  p.setpoint = Vec2(x_d_->value(), theta_d_->value() * kDeg);
  indicator_->analyse(p.controller, p.setpoint);
  release(p, true);
}

}  // namespace cranelab::ui
