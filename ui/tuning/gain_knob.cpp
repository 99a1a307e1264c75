#include "tuning/gain_knob.h"

#include <algorithm>
#include <cmath>

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>

namespace cranelab::ui {
namespace {
constexpr int kSliderSteps = 1000;
}

GainKnob::GainKnob(const KnobSpec& spec, QWidget* parent) : QWidget(parent), spec_(spec) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  auto* label = new QLabel(spec.name);
  label->setMinimumWidth(44);
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setRange(0, kSliderSteps);
  spin_ = new QDoubleSpinBox;
  spin_->setRange(spec.min, spec.max);
  spin_->setSingleStep(spec.step);
  spin_->setDecimals(spec.decimals);
  spin_->setSuffix(spec.unit.isEmpty() ? QString() : " " + spec.unit);
  spin_->setKeyboardTracking(false);  // apply on Enter / focus out, not per keystroke
  spin_->setMinimumWidth(110);
  const QString tip = QString("%1 [%2]: %3 to %4, step %5. %6")
                          .arg(spec.name, spec.unit.isEmpty() ? "-" : spec.unit)
                          .arg(spec.min)
                          .arg(spec.max)
                          .arg(spec.step)
                          .arg(spec.help);
  setToolTip(tip);
  row->addWidget(label);
  row->addWidget(slider_, 1);
  row->addWidget(spin_);

  connect(slider_, &QSlider::valueChanged, this, [this](int pos) {
    const double v = spec_.min + (spec_.max - spec_.min) * pos / kSliderSteps;
    const double snapped = std::round(v / spec_.step) * spec_.step;
    spin_->setValue(std::clamp(snapped, spec_.min, spec_.max));
  });
  connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    const QSignalBlocker block(slider_);
    slider_->setValue(sliderPosition(v));
    emit valueChanged(v);
  });
}

int GainKnob::sliderPosition(double v) const {
  return static_cast<int>(std::lround((v - spec_.min) / (spec_.max - spec_.min) * kSliderSteps));
}

double GainKnob::value() const {
  return spin_->value();
}

void GainKnob::setValueSilently(double v) {
  const QSignalBlocker b1(spin_), b2(slider_);
  spin_->setValue(std::clamp(v, spec_.min, spec_.max));
  slider_->setValue(sliderPosition(spin_->value()));
}

}  // namespace cranelab::ui
