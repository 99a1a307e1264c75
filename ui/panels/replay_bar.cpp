#include "panels/replay_bar.h"

#include <QComboBox>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <utility>

namespace cranelab::ui {
namespace {
constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0};
constexpr int kTickMs = 20;          // the clock's step while playing; the frame timer redraws
constexpr int kOverlaysWidth = 360;  // px: the overlays' line never widens the bar beyond it

/// Below this a name elided to its share of the line says nothing ("r…v"): numbers only.
constexpr int kShortestNamePx = 48;

/// "■ 2: name ■ 3: name …" in the runs' colours, within `width_px`: the names elided alike
/// when they do not all fit, and only the numbers ("■ 2 ■ 3 …") when even that would not.
QString overlayLine(const QStringList& names, const QList<QColor>& colours,
                    const QFontMetrics& metrics, int width_px) {
  const auto line = [&](int name_px, bool with_names) {
    QStringList plain, html;
    for (int i = 0; i < names.size(); ++i) {
      // name_px < 0: whole (elidedText's width must stay small: it is fixed point inside).
      const QString shown =
          name_px < 0 ? names[i] : metrics.elidedText(names[i], Qt::ElideMiddle, name_px);
      const QString name = with_names ? ": " + shown : QString();
      plain << QString("■ %1%2").arg(i + 2).arg(name);
      html << QString("<span style='color:%1'>■ %2%3</span>")
                  .arg(colours.value(i).name())
                  .arg(i + 2)
                  .arg(name.toHtmlEscaped());
    }
    return std::pair{metrics.horizontalAdvance(plain.join(" ")), html.join(" ")};
  };
  if (const auto full = line(-1, true); full.first <= width_px) return full.second;
  const auto numbers = line(0, false);
  const int n = static_cast<int>(names.size());
  // Each name's share of what the numbers leave ("■ 2" plus ": " and a space).
  const int share = (width_px - numbers.first - n * metrics.horizontalAdvance(": ")) / n;
  if (share < kShortestNamePx) return numbers.second;
  return line(share, true).second;
}
}  // namespace

ReplayBar::ReplayBar(QWidget* parent) : QWidget(parent) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(6, 2, 6, 2);
  title_ = new QLabel;
  title_->setStyleSheet("font-weight: bold; color: #1a5fb4;");
  title_->setMaximumWidth(280);  // a long file name must not widen the window (elided)
  overlays_ = new QLabel;
  overlays_->setTextFormat(Qt::RichText);
  overlays_->setMaximumWidth(kOverlaysWidth);
  play_ = new QPushButton(tr("Play"));
  play_->setCheckable(true);
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setRange(0, kSliderSteps);
  slider_->setMinimumWidth(120);
  clock_ = new QLabel;
  clock_->setMinimumWidth(130);
  speed_ = new QComboBox;
  for (const double s : kSpeeds) speed_->addItem(QString("%1×").arg(s), s);
  speed_->setCurrentIndex(2);
  speed_->setToolTip(tr("Replay speed"));
  live_ = new QPushButton(tr("Back to live"));
  live_->setToolTip(tr("Leave the replay and connect to the crane again"));
  row->addWidget(title_);
  row->addWidget(overlays_);
  row->addWidget(play_);
  row->addWidget(slider_, 1);
  row->addWidget(clock_);
  row->addWidget(speed_);
  row->addWidget(live_);
  timer_ = new QTimer(this);
  timer_->setInterval(kTickMs);
  connect(timer_, &QTimer::timeout, this, &ReplayBar::tick);
  connect(play_, &QPushButton::toggled, this, &ReplayBar::setPlaying);
  connect(slider_, &QSlider::valueChanged, this,
          [this](int v) { setTime(t0_s_ + (t1_s_ - t0_s_) * v / kSliderSteps); });
  connect(live_, &QPushButton::clicked, this, &ReplayBar::liveRequested);
}

void ReplayBar::setRun(const QString& title, const QString& summary, double t0_s, double t1_s) {
  setPlaying(false);
  const QString text = tr("Replaying 1: %1").arg(title);
  title_->setText(title_->fontMetrics().elidedText(text, Qt::ElideMiddle, 280));
  setOverlays({}, {});
  title_->setToolTip(summary);
  setToolTip(summary);
  t0_s_ = t0_s;
  t1_s_ = std::max(t1_s, t0_s + 1e-3);
  setTime(t0_s);
}

void ReplayBar::setTime(double t_s) {
  const double t = std::clamp(t_s, t0_s_, t1_s_);
  t_s_ = t;
  {
    const QSignalBlocker quiet(slider_);
    slider_->setValue(static_cast<int>(std::lround((t - t0_s_) / (t1_s_ - t0_s_) * kSliderSteps)));
  }
  showTime();
  emit timeChanged(t);
}

bool ReplayBar::playing() const {
  return timer_->isActive();
}

void ReplayBar::setPlaying(bool on) {
  if (on && t_s_ >= t1_s_) setTime(t0_s_);  // Play at the end starts over
  {
    const QSignalBlocker quiet(play_);
    play_->setChecked(on);
  }
  // The style's media icons, not text glyphs: common fonts (DejaVu) have no ⏸.
  play_->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  play_->setText(on ? tr("Pause") : tr("Play"));
  if (on) {
    wall_.start();
    timer_->start();
  } else {
    timer_->stop();
  }
}

void ReplayBar::setOverlays(const QStringList& names, const QList<QColor>& colours) {
  overlays_->setText(overlayLine(names, colours, overlays_->fontMetrics(), kOverlaysWidth));
  QStringList numbered;  // the whole names, whatever the line could show
  for (int i = 0; i < names.size(); ++i) numbered << QString("%1: %2").arg(i + 2).arg(names[i]);
  overlays_->setToolTip(numbered.join("\n"));
  overlays_->setVisible(!names.isEmpty());
}

QString ReplayBar::overlaysText() const {
  return overlays_->text();
}

QString ReplayBar::overlaysToolTip() const {
  return overlays_->toolTip();
}

double ReplayBar::speed() const {
  return speed_->currentData().toDouble();
}

void ReplayBar::setSpeed(double factor) {
  const int i = speed_->findData(factor);
  if (i >= 0) speed_->setCurrentIndex(i);
}

void ReplayBar::tick() {
  // The wall clock, not the timer's count: a late tick does not slow the replay down.
  const double dt = wall_.restart() / 1000.0;
  setTime(t_s_ + dt * speed());
  if (t_s_ >= t1_s_) setPlaying(false);
}

void ReplayBar::showTime() {
  clock_->setText(tr("t %1 s of %2 s").arg(t_s_, 0, 'f', 2).arg(t1_s_, 0, 'f', 1));
}

}  // namespace cranelab::ui
