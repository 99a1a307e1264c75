#include "plots/live_plot_panel.h"

#include <algorithm>
#include <cmath>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QVBoxLayout>

#include "control/controller_registry.h"
#include "plots/comparison_export.h"
#include "plots/history_decimator.h"
#include "plots/nice_ticks.h"
#include "plots/pixel_simplifier.h"
#include "plots/plot_export.h"
#include "plots/shortcut_priority.h"
#include "plots/time_plot.h"
#include "units.h"

namespace cranelab::ui {
namespace {
constexpr int kInputsPlot = 3;

/// x_d and theta_d are the reference the controller follows, q_d(t): the set-point itself
/// for a step, the moving reference of an S-curve or a shaped move.
std::array<double, kChannelCount> channelValues(const TelemetrySample& s) {
  return {s.q[kX],    s.reference[0], s.q[kTheta], s.reference[1], s.q[kAlpha],
          s.q[kBeta], s.force[0],     s.force[1],  s.duty[0],      s.duty[1]};
}

/// The ghost's signals where the main crane's are, so the main series' channels read them;
/// it has no reference of its own (it follows the main one) and no duty in the telemetry.
std::array<double, kChannelCount> ghostValues(const TelemetrySample& s) {
  const double none = std::nan("");
  return {s.ghost_q[kX],
          none,
          s.ghost_q[kTheta],
          none,
          s.ghost_q[kAlpha],
          s.ghost_q[kBeta],
          s.ghost_force[0],
          s.ghost_force[1],
          none,
          none};
}

/// Tick intervals that fit a plot's height (about 30 px apart): the adapter picks its
/// value ticks the same way, so an auto-ranged axis ends on ticks.
int valueIntervals(const TimePlot& plot) {
  return std::clamp(plot.plotHeightPixels() / 30, 2, 8);
}
}  // namespace

LivePlotPanel::LivePlotPanel(QWidget* parent) : QWidget(parent), state_(4), shown_values_(4) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  auto* bar = new QWidget;
  buildToolbar(bar);
  layout->addWidget(bar);
  layout->addWidget(ghost_badge_, 0, Qt::AlignRight);

  struct Series {
    const char* name;
    const char* unit;
    QColor color;
    bool dashed;
    Channel channel;
  };
  struct Spec {
    const char* title;
    const char* axis;
    double scale, min_span;
    std::vector<Series> series;
  };
  // Minimum spans: what a flat signal's axis shows, a few times the sensor resolution.
  const Spec specs[] = {
      {"Trolley position",
       "x (m)",
       1.0,
       0.05,
       {{"x", " m", QColor(31, 119, 180), false, Channel::kX},
        {"x_d", " m", QColor(90, 90, 90), true, Channel::kXd}}},
      {"Jib rotation",
       "θ (deg)",
       units::degrees(1.0),  // angles are plotted in degrees
       2.0,
       {{"θ", "°", QColor(214, 39, 40), false, Channel::kTheta},
        {"θ_d", "°", QColor(90, 90, 90), true, Channel::kThetad}}},
      {"Payload swing",
       "angle (deg)",
       units::degrees(1.0),  // angles are plotted in degrees
       1.0,
       {{"α", "°", QColor(44, 160, 44), false, Channel::kAlpha},
        {"β", "°", QColor(148, 103, 189), false, Channel::kBeta}}},
      {"Control inputs",
       "force (N, N·m)",
       1.0,
       2.0,
       {{"F_x", " N", QColor(31, 119, 180), false, Channel::kFx},
        {"F_θ", " N·m", QColor(214, 39, 40), false, Channel::kFtheta}}},
  };
  for (const Spec& spec : specs) {
    auto plot = makeTimePlot(QString::fromUtf8(spec.title), QString::fromUtf8(spec.axis));
    PlotSpec ps;
    ps.scale = spec.scale;
    ps.min_span = spec.min_span;
    for (const Series& s : spec.series) {
      plot->addSeries(QString::fromUtf8(s.name), s.color, s.dashed);
      ps.series.push_back({QString::fromUtf8(s.name), QString::fromUtf8(s.unit), s.channel});
    }
    // The overlays' series after the main ones, hidden until a run is overlaid.
    std::vector<std::array<int, kMaxOverlays>> overlay_ids;
    for (const Series& s : spec.series) {
      std::array<int, kMaxOverlays> k{};
      k.fill(-1);
      if (!s.dashed)
        for (int i = 0; i < kMaxOverlays; ++i) {
          k[i] = plot->addSeries(QString::fromUtf8(s.name), overlayColor(i), false);
          plot->setSeriesVisible(k[i], false);
          // As the ghost's below: the legend's column holds the main signals only; the replay
          // bar names the runs, each in its colour.
          plot->setSeriesInLegend(k[i], false);
        }
      overlay_ids.push_back(k);
    }
    overlay_series_.push_back(std::move(overlay_ids));
    // The ghost's series last, hidden until it is switched on.
    std::vector<int> ghost_ids;
    for (const Series& s : spec.series) {
      ghost_ids.push_back(
          s.dashed ? -1 : plot->addSeries(QString::fromUtf8(s.name), ghostColor(), true));
      if (ghost_ids.back() < 0) continue;
      plot->setSeriesVisible(ghost_ids.back(), false);
      // The legend's narrow column has room for the main signals only: the badge above the
      // plots names the ghost's lines.
      plot->setSeriesInLegend(ghost_ids.back(), false);
    }
    ghost_series_.push_back(std::move(ghost_ids));
    drawn_ghost_.emplace_back(spec.series.size());
    layout->addWidget(plot->widget(), 1);
    drawn_.emplace_back(ps.series.size());
    specs_.push_back(std::move(ps));
    plots_.push_back(std::move(plot));
    connectGestures(static_cast<int>(plots_.size()) - 1);
  }
  // One time axis for all: its title under the lowest plot only.
  for (std::size_t p = 0; p + 1 < plots_.size(); ++p) plots_[p]->setTimeTitleVisible(false);
  buildActions();
  setWindowSeconds(30.0);
  syncControls();
}

LivePlotPanel::~LivePlotPanel() = default;

void LivePlotPanel::buildToolbar(QWidget* bar) {
  auto* row = new QHBoxLayout(bar);
  row->setContentsMargins(4, 2, 4, 2);
  row->addWidget(new QLabel(tr("Window")));
  window_ = new QDoubleSpinBox;
  window_->setObjectName("plotWindow");
  window_->setRange(2.0, 120.0);
  window_->setSuffix(" s");
  window_->setDecimals(0);
  window_->setToolTip(tr("Length of the rolling plot window, seconds (the whole run is kept)"));
  connect(window_, &QDoubleSpinBox::valueChanged, this, [this](double s) { setWindowSeconds(s); });
  row->addWidget(window_);
  pause_ = new QCheckBox(tr("Pause"));
  pause_->setObjectName("plotPause");
  pause_->setToolTip(
      tr("Freeze the plots to zoom and pan (Ctrl+P); recording and control go "
         "on, and the data keep coming in"));
  connect(pause_, &QCheckBox::clicked, this, &LivePlotPanel::setPaused);
  row->addWidget(pause_);
  paused_badge_ = new QLabel(tr("PAUSED"));
  paused_badge_->setObjectName("plotPausedBadge");
  paused_badge_->setStyleSheet(
      "QLabel { background: #c62828; color: white; font-weight: bold; padding: 1px 8px; "
      "border-radius: 3px; }");
  paused_badge_->setToolTip(tr("The plots are frozen; untick Pause (Ctrl+P) to go live"));
  row->addWidget(paused_badge_);
  auto_range_ = new QCheckBox(tr("Auto-range"));
  auto_range_->setObjectName("plotAutoRange");
  auto_range_->setToolTip(
      tr("Follow the newest data and fit the value axes (Ctrl+A, or double-"
         "click a plot); a zoom or pan gesture turns it off"));
  connect(auto_range_, &QCheckBox::clicked, this, [this](bool on) {
    if (on)
      state_.autoRangeAll();
    else
      state_.holdAll();
    viewChanged();
  });
  row->addWidget(auto_range_);
  inputs_ = new QComboBox;
  inputs_->addItems({tr("Inputs: force"), tr("Inputs: PWM duty")});
  inputs_->setToolTip(
      tr("Show the controller's force demand or the PWM duty written to the drives"));
  connect(inputs_, &QComboBox::currentIndexChanged, this, [this](int i) { setInputs(i == 1); });
  row->addWidget(inputs_);
  held_hint_ = new QLabel(tr("axes held: double-click a plot or Ctrl+A to follow again"));
  held_hint_->setObjectName("plotHeldHint");
  held_hint_->setStyleSheet("QLabel { color: #555; font-style: italic; }");
  // Shown when an axis is held: it may be cut, but must not widen the window.
  held_hint_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  held_hint_->setToolTip(held_hint_->text());
  row->addWidget(held_hint_);
  // A line of its own under the controls, while the ghost is on: the row has no room left,
  // and a wider row would narrow the 3D view.
  ghost_badge_ = new QLabel;
  ghost_badge_->setObjectName("plotGhostBadge");
  ghost_badge_->setStyleSheet(
      QStringLiteral("QLabel { color: %1; font-weight: bold; }").arg(ghostColor().name()));
  ghost_badge_->setToolTip(tr("The dashed orange lines are the ghost crane's (Simulator panel)"));
  ghost_badge_->hide();
  row->addStretch(1);
}

void LivePlotPanel::buildActions() {
  pause_action_ = new QAction(tr("Pause plots"), this);
  pause_action_->setCheckable(true);
  pause_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
  connect(pause_action_, &QAction::triggered, this, &LivePlotPanel::setPaused);
  auto_range_action_ = new QAction(tr("Auto-range plots"), this);
  auto_range_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_A));
  auto_range_action_->setToolTip(tr("Follow the newest data and fit the value axes"));
  connect(auto_range_action_, &QAction::triggered, this, &LivePlotPanel::autoRange);
  new ShortcutPriority(auto_range_action_);
}

void LivePlotPanel::connectGestures(int p) {
  TimePlot* plot = plots_[p].get();
  connect(plot, &TimePlot::cursorMoved, this, [this](double t) {
    cursor_on_ = true;
    cursor_fraction_ = (t - shown_time_.begin) / shown_time_.span();
    updateCursor();
  });
  connect(plot, &TimePlot::cursorLeft, this, &LivePlotPanel::hideCursor);
  connect(plot, &TimePlot::zoomRectRequested, this,
          [this, p](double t0, double t1, double low, double high) {
            const ValueRange values{low, high};
            state_.zoomToRect(p, {t0, t1}, std::isnan(low) ? nullptr : &values);
            viewChanged();
          });
  connect(plot, &TimePlot::timeZoomRequested, this, [this](double anchor, double factor) {
    state_.zoomTime(anchor, factor);
    viewChanged();
  });
  connect(plot, &TimePlot::valueZoomRequested, this, [this, p](double anchor, double factor) {
    state_.zoomValue(p, anchor, factor);
    viewChanged();
  });
  connect(plot, &TimePlot::timePanRequested, this, [this](double dt) {
    state_.panTime(dt);
    viewChanged();
  });
  connect(plot, &TimePlot::autoRangeRequested, this, &LivePlotPanel::autoRange);
}

void LivePlotPanel::setInputs(bool pwm) {
  PlotSpec& spec = specs_[kInputsPlot];
  spec.min_span = pwm ? 0.2 : 2.0;
  spec.series[0] = {pwm ? "U_x" : "F_x", pwm ? "" : " N", pwm ? Channel::kUx : Channel::kFx};
  spec.series[1] = {pwm ? "U_θ" : "F_θ", pwm ? "" : " N·m",
                    pwm ? Channel::kUtheta : Channel::kFtheta};
  TimePlot& plot = *plots_[kInputsPlot];
  plot.setSeriesName(0, spec.series[0].name);
  plot.setSeriesName(1, spec.series[1].name);
  plot.setValueLabel(pwm ? tr("duty (-1..1)") : QString::fromUtf8("force (N, N·m)"));
  if (inputs_->currentIndex() != (pwm ? 1 : 0)) inputs_->setCurrentIndex(pwm ? 1 : 0);
  viewChanged();
}

void LivePlotPanel::appendSamples(const std::vector<TelemetrySample>& samples) {
  for (const TelemetrySample& s : samples) {
    if (!history_.empty() && s.t_s < history_.latestTime()) restartClock();  // a new loop
    history_.append(s.t_s, channelValues(s), s.fresh);
    if (s.ghost_on || ghost_was_on_) appendGhost(s);
  }
}

void LivePlotPanel::appendGhost(const TelemetrySample& s) {
  // Switched off: one unmeasured entry ends its lines there (no line across the off time).
  ghost_was_on_ = s.ghost_on;
  ghost_history_.append(s.t_s, ghostValues(s), s.ghost_on && !s.ghost_stopped);
  if (s.ghost_on && (!ghost_shown_ || s.ghost_controller != ghost_id_))
    showGhostSeries(true, s.ghost_controller);
}

void LivePlotPanel::showGhostSeries(bool shown, ControllerId id) {
  ghost_shown_ = shown;
  ghost_id_ = id;
  const QString name = shown ? QString::fromUtf8(controllerInfo(id).name).toUpper() : QString();
  ghost_badge_->setText(tr("- - - ghost crane: %1").arg(name));
  ghost_badge_->setVisible(shown);
  for (int p = 0; p < plotCount(); ++p)
    for (std::size_t s = 0; s < specs_[p].series.size(); ++s)
      if (const int series = ghost_series_[p][s]; series >= 0) {
        plots_[p]->setSeriesName(series, specs_[p].series[s].name + " ghost " + name);
        plots_[p]->setSeriesVisible(series, shown);
        if (!shown) drawn_ghost_[p][s].clear();
      }
}

QColor LivePlotPanel::ghostColor() {
  return QColor(230, 110, 0);  // orange, apart from every main series; the 3D ghost's hue
}

void LivePlotPanel::restartClock() {
  history_.clear();
  ghost_history_.clear();
  ghost_was_on_ = false;
  if (ghost_shown_) showGhostSeries(false, -1);
  ++clock_epoch_;
  state_.resume();  // a frozen view of the old clock's times means nothing now
  state_.followTime();
  syncControls();
}

void LivePlotPanel::clear() {
  restartClock();
  refresh();
}

void LivePlotPanel::setWindowSeconds(double seconds) {
  if (window_->value() != seconds) {
    window_->setValue(seconds);  // comes back here through valueChanged
    return;
  }
  state_.followTime();  // show the new window's worth of what is there
  viewChanged();
}

double LivePlotPanel::windowSeconds() const {
  return window_->value();
}

bool LivePlotPanel::paused() const {
  return state_.paused();
}

bool LivePlotPanel::autoRangeOn() const {
  return state_.autoRange();
}

void LivePlotPanel::setPaused(bool paused) {
  if (paused)
    state_.pause(history_.latestTime());
  else
    state_.resume();
  viewChanged();
}

void LivePlotPanel::autoRange() {
  state_.autoRangeAll();
  viewChanged();
}

void LivePlotPanel::viewChanged() {
  ++view_generation_;
  syncControls();
  refresh();
}

void LivePlotPanel::syncControls() {
  const bool paused = state_.paused(), automatic = state_.autoRange();
  for (QObject* o : std::initializer_list<QObject*>{pause_, auto_range_, pause_action_})
    if (o) o->blockSignals(true);
  pause_->setChecked(paused);
  auto_range_->setChecked(automatic);
  if (pause_action_) pause_action_->setChecked(paused);
  for (QObject* o : std::initializer_list<QObject*>{pause_, auto_range_, pause_action_})
    if (o) o->blockSignals(false);
  paused_badge_->setVisible(paused);
  held_hint_->setVisible(!automatic);
}

void LivePlotPanel::refresh() {
  const TimeInterval time = state_.timeRange(history_.latestTime(), windowSeconds());
  const int columns = plots_[0]->plotWidthPixels();
  const std::vector<LevelSpan> plan = history_.plan(time.begin, time.end, time.span() / columns);
  // Nothing to redraw when nothing shown can have changed: same view, and either no new
  // sample or only samples beyond the shown range (paused). Spares the paused GUI's CPU.
  std::vector<double> key{
      time.begin,
      time.end,
      static_cast<double>(columns),
      static_cast<double>(view_generation_),
      static_cast<double>(clock_epoch_),
      history_.latestTime() > time.end + 1.0 ? -1.0 : static_cast<double>(history_.revision())};
  for (const auto& plot : plots_) key.push_back(plot->plotHeightPixels());
  for (const LevelSpan& s : plan) key.insert(key.end(), {double(s.level), s.from, s.to});
  if (key == last_key_) return;
  last_key_ = std::move(key);

  const std::vector<TimeInterval> stale = staleIntervals(history_, plan, time.begin, time.end);
  last_point_count_ = 0;
  for (int p = 0; p < plotCount(); ++p) shown_values_[p] = drawPlot(p, plan, time, stale, columns);
  shown_time_ = time;
  state_.setShown(time, shown_values_);
  updateCursor();
}

ValueRange LivePlotPanel::drawPlot(int p, const std::vector<LevelSpan>& plan,
                                   const TimeInterval& time, const std::vector<TimeInterval>& stale,
                                   int columns) {
  TimePlot& plot = *plots_[p];
  const PlotSpec& spec = specs_[p];
  const int series_count = static_cast<int>(spec.series.size());
  std::vector<QVector<QPointF>> series(series_count);
  double lo = INFINITY, hi = -INFINITY;
  for (int s = 0; s < series_count; ++s) {
    series[s] =
        decimateHistory(history_, plan, spec.series[s].channel, time.begin, time.end, columns);
    for (QPointF& pt : series[s]) {
      pt.setY(pt.y() * spec.scale);
      // The neighbours outside the range only carry the line to the edge; gap markers
      // (NaN) and held values are not data.
      if (pt.x() < time.begin || pt.x() > time.end || std::isnan(pt.y())) continue;
      lo = std::min(lo, pt.y());
      hi = std::max(hi, pt.y());
    }
  }
  std::vector<QVector<QPointF>> overlay_points;
  drawOverlays(p, time, columns, &lo, &hi, &overlay_points);
  if (ghost_shown_) drawGhost(p, time, columns, &lo, &hi);
  ValueRange range = state_.heldValues(p);
  if (state_.fits(p)) {
    const NiceRange nice = niceAutoRange(lo, hi, spec.min_span, valueIntervals(plot));
    range = {nice.low, nice.high};
  }
  plot.setTimeRange(time.begin, time.end);
  plot.setValueRange(range.low, range.high);
  plot.setShadedIntervals(stale);
  const PixelScale scale{plot.plotWidthPixels() / time.span(),
                         plot.plotHeightPixels() / (range.high - range.low)};
  for (int s = 0; s < series_count; ++s) {
    drawn_[p][s] = simplifyForPixels(series[s], scale);
    last_point_count_ +=
        static_cast<int>(std::count_if(drawn_[p][s].begin(), drawn_[p][s].end(),
                                       [](const QPointF& q) { return !std::isnan(q.y()); }));
    plot.setSeriesData(s, drawn_[p][s]);
  }
  for (int s = 0; ghost_shown_ && s < series_count; ++s)
    if (const int id = ghost_series_[p][s]; id >= 0) {
      drawn_ghost_[p][s] = simplifyForPixels(drawn_ghost_[p][s], scale);
      plot.setSeriesData(id, drawn_ghost_[p][s]);
    }
  // Overlay points in the order drawOverlays() made them: overlay by overlay, series by series.
  std::size_t next = 0;
  for (int k = 0; k < overlayCount(); ++k)
    for (int s = 0; s < series_count; ++s)
      if (const int id = overlay_series_[p][s][k]; id >= 0)
        plot.setSeriesData(id, simplifyForPixels(overlay_points[next++], scale));
  return range;
}

void LivePlotPanel::drawOverlays(int p, const TimeInterval& time, int columns, double* lo,
                                 double* hi, std::vector<QVector<QPointF>>* points) {
  const PlotSpec& spec = specs_[p];
  for (int k = 0; k < overlayCount(); ++k) {
    const SignalHistory& h = overlays_[k]->history;
    const std::vector<LevelSpan> plan = h.plan(time.begin, time.end, time.span() / columns);
    for (std::size_t s = 0; s < spec.series.size(); ++s) {
      if (overlay_series_[p][s][k] < 0) continue;
      QVector<QPointF> pts =
          decimateHistory(h, plan, spec.series[s].channel, time.begin, time.end, columns);
      for (QPointF& pt : pts) {
        pt.setY(pt.y() * spec.scale);
        if (pt.x() < time.begin || pt.x() > time.end || std::isnan(pt.y())) continue;
        *lo = std::min(*lo, pt.y());
        *hi = std::max(*hi, pt.y());
      }
      points->push_back(std::move(pts));
    }
  }
}

void LivePlotPanel::drawGhost(int p, const TimeInterval& time, int columns, double* lo,
                              double* hi) {
  const PlotSpec& spec = specs_[p];
  const std::vector<LevelSpan> plan =
      ghost_history_.plan(time.begin, time.end, time.span() / columns);
  for (std::size_t s = 0; s < spec.series.size(); ++s) {
    if (ghost_series_[p][s] < 0) continue;
    QVector<QPointF> pts = decimateHistory(ghost_history_, plan, spec.series[s].channel, time.begin,
                                           time.end, columns);
    for (QPointF& pt : pts) {
      pt.setY(pt.y() * spec.scale);
      if (pt.x() < time.begin || pt.x() > time.end || std::isnan(pt.y())) continue;
      *lo = std::min(*lo, pt.y());
      *hi = std::max(*hi, pt.y());
    }
    drawn_ghost_[p][s] = std::move(pts);
  }
}

QColor LivePlotPanel::overlayColor(int k) {
  // Apart from the main run's per-signal colours: orange, teal, magenta, olive, brown.
  static const QColor kColours[kMaxOverlays] = {QColor(255, 127, 14), QColor(23, 190, 207),
                                                QColor(227, 119, 194), QColor(188, 189, 34),
                                                QColor(140, 86, 75)};
  return kColours[k % kMaxOverlays];
}

int LivePlotPanel::addOverlay(const QString& name, const std::vector<TelemetrySample>& samples,
                              double shift_s) {
  if (overlayCount() >= kMaxOverlays) return -1;
  auto overlay = std::make_unique<Overlay>();
  overlay->name = name;  // kept for who asks; the legend uses the number
  for (const TelemetrySample& s : samples)
    overlay->history.append(s.t_s + shift_s, channelValues(s), s.fresh);
  const int k = overlayCount();
  overlays_.push_back(std::move(overlay));
  for (int p = 0; p < plotCount(); ++p)
    for (std::size_t s = 0; s < specs_[p].series.size(); ++s)
      if (const int id = overlay_series_[p][s][k]; id >= 0) {
        // The signal and the run's number (the main run is 1), as the replay bar numbers the
        // runs (not in the legend: see above).
        plots_[p]->setSeriesName(id, specs_[p].series[s].name + " " + QString::number(k + 2));
        plots_[p]->setSeriesVisible(id, true);
      }
  viewChanged();
  return k;
}

void LivePlotPanel::clearOverlays() {
  for (int p = 0; p < plotCount(); ++p)
    for (const auto& ids : overlay_series_[p])
      for (const int id : ids)
        if (id >= 0) plots_[p]->setSeriesVisible(id, false);
  overlays_.clear();
  viewChanged();
}

void LivePlotPanel::showCursorAt(double t) {
  cursor_on_ = true;
  cursor_fraction_ = (t - shown_time_.begin) / shown_time_.span();
  updateCursor();
}

void LivePlotPanel::showTimeRange(double begin_s, double end_s) {
  state_.zoomToRect(0, TimeInterval{begin_s, end_s}, nullptr);
  viewChanged();
}

void LivePlotPanel::hideCursor() {
  cursor_on_ = false;
  for (auto& plot : plots_) plot->hideCursor();
}

void LivePlotPanel::updateCursor() {
  if (!cursor_on_) return;
  const double t = shown_time_.begin + cursor_fraction_ * shown_time_.span();
  // Within a few pixel columns: farther than that there is no sample under the mouse.
  const double tolerance = std::max(0.005, 3.0 * shown_time_.span() / plots_[0]->plotWidthPixels());
  for (int p = 0; p < plotCount(); ++p) {
    QStringList values;
    for (int s = 0; s < static_cast<int>(specs_[p].series.size()); ++s)
      values << readout(p, s, t, tolerance);
    plots_[p]->showCursor(t, values);
  }
}

QString LivePlotPanel::readout(int p, int s, double t, double tolerance_s) const {
  const PlotSpec& spec = specs_[p];
  const HistoryReading r = history_.readingAt(spec.series[s].channel, t, tolerance_s);
  if (!r.valid) return QStringLiteral("–");
  if (r.stale) return tr("no data");  // held, not measured: not shown as a value
  // Enough decimals to tell the axis' tick values apart, and two more.
  const ValueRange& shown = shown_values_[p];
  const int decimals =
      std::clamp(2 - static_cast<int>(std::floor(std::log10(shown.high - shown.low))), 1, 6);
  const QString unit = spec.series[s].unit;
  const double low = r.low * spec.scale, high = r.high * spec.scale;
  if (high - low < 0.5 * std::pow(10.0, -decimals))
    return QString::number(0.5 * (low + high), 'f', decimals) + unit;
  return QStringLiteral("%1…%2%3").arg(QString::number(low, 'f', decimals),
                                       QString::number(high, 'f', decimals), unit);
}

QImage LivePlotPanel::renderImage() {
  refresh();
  return grab().toImage();
}

QString LivePlotPanel::exportPng(const QString& path, double scale) {
  refresh();
  return exportWidgetPng(this, path, scale);
}

QString LivePlotPanel::exportSvg(const QString& path) {
  refresh();
  return exportWidgetSvg(this, path, tr("CraneLab plots"));
}

QString LivePlotPanel::exportPdf(const QString& path) {
  refresh();
  return exportWidgetPdf(this, path, tr("CraneLab plots"));
}

QString LivePlotPanel::exportVisibleCsv(const QString& path) const {
  return exportHistoryCsv(history_, shown_time_, path);
}

void LivePlotPanel::addExportActions(QMenu* menu) {
  QAction* png = menu->addAction(tr("Export plots as PNG…"));
  png->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  connect(png, &QAction::triggered, this, [this] { exportInteractively(0); });
  QAction* svg = menu->addAction(tr("Export plots as SVG…"));
  connect(svg, &QAction::triggered, this, [this] { exportInteractively(1); });
  QAction* pdf = menu->addAction(tr("Export plots as PDF…"));
  connect(pdf, &QAction::triggered, this, [this] { exportInteractively(3); });
  QAction* csv = menu->addAction(tr("Export visible window as CSV…"));
  connect(csv, &QAction::triggered, this, [this] { exportInteractively(2); });
}

void LivePlotPanel::exportInteractively(int kind) {
  static const char* const kTitles[] = {"Export plots as PNG", "Export plots as SVG",
                                        "Export visible window as CSV", "Export plots as PDF"};
  const QString title = tr(kTitles[kind]);
  double scale = 1.0;
  if (kind == 0) {
    const QStringList choices{tr("1× (%1 × %2 px)").arg(width()).arg(height()),
                              tr("2× (%1 × %2 px)").arg(2 * width()).arg(2 * height()),
                              tr("3× (%1 × %2 px)").arg(3 * width()).arg(3 * height()),
                              tr("4× (%1 × %2 px)").arg(4 * width()).arg(4 * height())};
    bool ok = false;
    const QString choice =
        QInputDialog::getItem(this, title, tr("Resolution:"), choices, 1, false, &ok);
    if (!ok) return;
    scale = choices.indexOf(choice) + 1.0;
  }
  static const char* const kNames[] = {"cranelab-plots.png", "cranelab-plots.svg",
                                       "cranelab-plots.csv", "cranelab-plots.pdf"};
  static const char* const kFilters[] = {"PNG (*.png)", "SVG (*.svg)", "CSV (*.csv)",
                                         "PDF (*.pdf)"};
  const QString path = QFileDialog::getSaveFileName(this, title, kNames[kind], tr(kFilters[kind]));
  if (path.isEmpty()) return;
  const QString error = kind == 0   ? exportPng(path, scale)
                        : kind == 1 ? exportSvg(path)
                        : kind == 3 ? exportPdf(path)
                                    : exportVisibleCsv(path);
  if (!error.isEmpty()) QMessageBox::warning(this, title, error);
}

}  // namespace cranelab::ui
