#include "plots/live_plot_panel.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QVBoxLayout>

#include "plots/min_max_decimator.h"
#include "plots/pixel_simplifier.h"
#include "plots/time_plot.h"

namespace cranelab::ui {
namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
constexpr int kInputsPlot = 3;

std::array<double, kChannelCount> channelValues(const TelemetrySample& s) {
  return {s.q[kX],    s.setpoint[0], s.q[kTheta], s.setpoint[1], s.q[kAlpha],
          s.q[kBeta], s.force[0],    s.force[1],  s.duty[0],     s.duty[1]};
}
}  // namespace

LivePlotPanel::LivePlotPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* bar = new QWidget;
  buildToolbar(bar);
  layout->addWidget(bar);

  struct Spec {
    const char* title;
    const char* unit;
    double scale;
    std::vector<std::tuple<const char*, QColor, bool, Channel>> series;
  };
  const Spec specs[] = {
      {"Trolley position",
       "x (m)",
       1.0,
       {{"x", QColor(31, 119, 180), false, Channel::kX},
        {"x_d", QColor(120, 120, 120), true, Channel::kXd}}},
      {"Jib rotation",
       "θ (deg)",
       kRadToDeg,
       {{"θ", QColor(214, 39, 40), false, Channel::kTheta},
        {"θ_d", QColor(120, 120, 120), true, Channel::kThetad}}},
      {"Payload swing",
       "angle (deg)",
       kRadToDeg,
       {{"α", QColor(44, 160, 44), false, Channel::kAlpha},
        {"β", QColor(148, 103, 189), false, Channel::kBeta}}},
      {"Control inputs",
       "force (N, N·m)",
       1.0,
       {{"F_x", QColor(31, 119, 180), false, Channel::kFx},
        {"F_θ", QColor(214, 39, 40), false, Channel::kFtheta}}},
  };
  for (const Spec& spec : specs) {
    auto plot = makeTimePlot(spec.title, spec.unit);
    std::vector<Channel> chans;
    for (const auto& [name, color, dashed, channel] : spec.series) {
      plot->addSeries(QString::fromUtf8(name), color, dashed);
      chans.push_back(channel);
    }
    connect(plot.get(), &TimePlot::userZoomed, this, [this] { auto_range_->setChecked(false); });
    layout->addWidget(plot->widget(), 1);
    plots_.push_back(std::move(plot));
    channels_.push_back(chans);
    scale_.push_back(spec.scale);
  }
  setWindowSeconds(30.0);
}

LivePlotPanel::~LivePlotPanel() = default;

void LivePlotPanel::buildToolbar(QWidget* bar) {
  auto* row = new QHBoxLayout(bar);
  row->setContentsMargins(4, 2, 4, 2);
  row->addWidget(new QLabel(tr("Window")));
  window_ = new QDoubleSpinBox;
  window_->setRange(2.0, 120.0);
  window_->setSuffix(" s");
  window_->setDecimals(0);
  window_->setToolTip(tr("Length of the rolling plot window, seconds"));
  connect(window_, &QDoubleSpinBox::valueChanged, this, [this](double s) { setWindowSeconds(s); });
  row->addWidget(window_);
  pause_ = new QCheckBox(tr("Pause"));
  pause_->setToolTip(tr("Freeze the plots (recording goes on)"));
  connect(pause_, &QCheckBox::toggled, this, &LivePlotPanel::setPaused);
  row->addWidget(pause_);
  auto_range_ = new QCheckBox(tr("Auto-range"));
  auto_range_->setChecked(true);
  auto_range_->setToolTip(tr("Fit the value axes to the data; a mouse zoom turns it off"));
  row->addWidget(auto_range_);
  inputs_ = new QComboBox;
  inputs_->addItems({tr("Inputs: force"), tr("Inputs: PWM duty")});
  inputs_->setToolTip(
      tr("Show the controller's force demand or the PWM duty written to the drives"));
  connect(inputs_, &QComboBox::currentIndexChanged, this, [this](int i) {
    const bool pwm = i == 1;
    channels_[kInputsPlot] = pwm ? std::vector{Channel::kUx, Channel::kUtheta}
                                 : std::vector{Channel::kFx, Channel::kFtheta};
    plots_[kInputsPlot]->setSeriesName(0, pwm ? "U_x" : "F_x");
    plots_[kInputsPlot]->setSeriesName(1, pwm ? "U_θ" : QString::fromUtf8("F_θ"));
    plots_[kInputsPlot]->setValueLabel(pwm ? tr("duty (-1..1)")
                                           : QString::fromUtf8("force (N, N·m)"));
    refresh();
  });
  row->addWidget(inputs_);
  row->addStretch(1);
}

void LivePlotPanel::appendSamples(const std::vector<TelemetrySample>& samples) {
  for (const TelemetrySample& s : samples) {
    if (history_.size() && s.t_s < history_.latestTime()) history_.clear();  // a new loop clock
    history_.append(s.t_s, channelValues(s));
  }
}

void LivePlotPanel::clear() {
  history_.clear();
  refresh();
}

void LivePlotPanel::setWindowSeconds(double seconds) {
  if (window_->value() != seconds) window_->setValue(seconds);
  // Keep 4x the window so that zooming out and pausing still find data (1 kHz).
  history_.setCapacity(static_cast<int>(std::ceil(seconds * 1000.0 * 4)));
}

double LivePlotPanel::windowSeconds() const {
  return window_->value();
}
bool LivePlotPanel::paused() const {
  return pause_->isChecked();
}

void LivePlotPanel::setPaused(bool paused) {
  if (pause_->isChecked() != paused) pause_->setChecked(paused);
  paused_at_ = history_.latestTime();
}

void LivePlotPanel::autoRange() {
  auto_range_->setChecked(true);
  refresh();
}

void LivePlotPanel::refresh() {
  const double t_end = std::max(paused() ? paused_at_ : history_.latestTime(), windowSeconds());
  const double t_begin = t_end - windowSeconds();
  last_point_count_ = 0;
  for (int p = 0; p < static_cast<int>(plots_.size()); ++p) drawPlot(p, t_begin, t_end);
}

void LivePlotPanel::drawPlot(int plot, double t_begin, double t_end) {
  TimePlot& tp = *plots_[plot];
  const int series_count = static_cast<int>(channels_[plot].size());
  std::vector<QVector<QPointF>> series(series_count);
  double lo = INFINITY, hi = -INFINITY;
  for (int s = 0; s < series_count; ++s) {
    series[s] = decimateMinMax(history_.time(), history_.channel(channels_[plot][s]),
                               history_.size(), t_begin, t_end, tp.plotWidthPixels());
    for (QPointF& p : series[s]) {
      p.setY(p.y() * scale_[plot]);
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
  }
  const bool auto_range = auto_range_->isChecked();
  if (auto_range) {
    if (!(hi >= lo)) lo = -1, hi = 1;
    const double margin = std::max(0.08 * (hi - lo), 1e-3 * std::max(1.0, std::abs(hi)));
    lo -= margin, hi += margin;
    tp.setTimeRange(t_begin, t_end);
    tp.setValueRange(lo, hi);
  }
  // Only when the shown ranges are the ones just set: a mouse zoom magnifies the data,
  // and what was invisible at the window's scale may not be at the zoomed one.
  const PixelScale scale{tp.plotWidthPixels() / (t_end - t_begin),
                         tp.plotHeightPixels() / (hi - lo)};
  for (int s = 0; s < series_count; ++s) {
    if (auto_range) series[s] = simplifyForPixels(series[s], scale);
    last_point_count_ += static_cast<int>(series[s].size());
    tp.setSeriesData(s, series[s]);
  }
}

QImage LivePlotPanel::renderImage() {
  return grab().toImage();
}

}  // namespace cranelab::ui
