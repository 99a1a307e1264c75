#pragma once
// The live plots: x with x_d, theta with theta_d (deg), alpha and beta (deg), and the
// control inputs (F_x, F_theta or the PWM duties), on one shared time axis. Samples are
// appended as they are drained and kept for the whole run (SignalHistory); refresh()
// redraws at frame rate from a timer, never per sample, reading per pixel column only
// what the screen can show. Zoom, pan, pause, the cursor readout and the exports are
// described in docs/gui.md section 4.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <QPointF>
#include <QVector>
#include <QWidget>

#include "plots/plot_view_state.h"
#include "plots/signal_history.h"
#include "runtime/telemetry_ring.h"

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QMenu;

namespace cranelab::ui {

class TimePlot;

class LivePlotPanel : public QWidget {
  Q_OBJECT
 public:
  explicit LivePlotPanel(QWidget* parent = nullptr);
  ~LivePlotPanel() override;

  void appendSamples(const std::vector<TelemetrySample>& samples);
  void clear();
  void setWindowSeconds(double seconds);
  double windowSeconds() const;
  bool paused() const;
  /// The time axis follows the newest data and every value axis fits its data.
  bool autoRangeOn() const;
  /// The plots as one image, as on screen.
  QImage renderImage();
  /// Points drawn in the last refresh (all series): the decimation's output size.
  int lastPointCount() const { return last_point_count_; }
  const SignalHistory& history() const { return history_; }

  // Exports. Each returns an empty string on success, or "cannot write '<path>': <reason>";
  // a failed export leaves no file under `path`.
  /// The panel (control row and plots) at `scale` x its size in pixels.
  QString exportPng(const QString& path, double scale = 1.0);
  /// The panel as a vector drawing: a group of strokes per drawn line piece.
  QString exportSvg(const QString& path);
  /// The panel as a one-page PDF of its size (vector strokes and text).
  QString exportPdf(const QString& path);
  /// The samples of the shown time range (plot_export.h: columns and units).
  QString exportVisibleCsv(const QString& path) const;
  /// Adds "Export plots as PNG…" (Ctrl+E, asks for the scale), "… as SVG…", "… as PDF…"
  /// and "Export visible window as CSV…" to `menu`; failures are shown in a message box.
  void addExportActions(QMenu* menu);
  /// Checkable "Pause plots" (Ctrl+P) and "Auto-range plots" (Ctrl+A). Ctrl+A works even
  /// while a number box has the focus (it would select the box's text otherwise), in the
  /// window the action is added to. Not added to any widget here: the owner puts them in
  /// its menus, in place of its own.
  QAction* pauseAction() const { return pause_action_; }
  QAction* autoRangeAction() const { return auto_range_action_; }

  // What the plots show (tests, exports).
  int plotCount() const { return static_cast<int>(plots_.size()); }
  TimePlot& plot(int index) { return *plots_[index]; }
  TimeInterval shownTimeRange() const { return shown_time_; }
  ValueRange shownValueRange(int plot) const { return shown_values_[plot]; }
  /// The points last given to a series, in shown units; NaN values mark gaps.
  const QVector<QPointF>& drawnPoints(int plot, int series) const { return drawn_[plot][series]; }
  /// The cursor line and readout at time t on every plot (what hovering does).
  void showCursorAt(double t);
  /// Holds the time axis on [begin, end] s (a replay shows its whole recording).
  void showTimeRange(double begin_s, double end_s);

  /// Overlays (a replay's comparison, docs/gui.md 12.1): another run's measured signals (x,
  /// θ, α, β and the inputs; not its reference), each run in its own colour, its times
  /// shifted by `shift_s`. At most kMaxOverlays; returns the overlay's index, or -1 when
  /// that many are shown already.
  static constexpr int kMaxOverlays = 5;  // = kMaxOverlayRuns (session/recording_source.h)
  int addOverlay(const QString& name, const std::vector<TelemetrySample>& samples, double shift_s);
  void clearOverlays();
  int overlayCount() const { return static_cast<int>(overlays_.size()); }
  /// The colour of overlay k (its lines and legend entries).
  static QColor overlayColor(int k);
  void hideCursor();

  /// The ghost crane (docs/gui.md 4), live only: its x, θ, α, β and inputs as dashed lines
  /// in ghostColor(), named "<signal> ghost <controller>" (the readout, the exports) and
  /// shown in the legend as one line "- - - ghost crane: <controller>" above the plots (the
  /// legend's narrow column has no room), from the first ghost sample until clear().
  /// Nothing is stored or drawn for it while it is off.
  static QColor ghostColor();
  bool ghostShown() const { return ghost_shown_; }
  const SignalHistory& ghostHistory() const { return ghost_history_; }
  /// The points last given to the ghost series of main series `series` (empty if none).
  const QVector<QPointF>& drawnGhostPoints(int plot, int series) const {
    return drawn_ghost_[plot][series];
  }

 public slots:
  void refresh();
  void setPaused(bool paused);
  void autoRange();

 private:
  struct SeriesSpec {
    QString name;
    QString unit;  ///< of the readout
    Channel channel;
  };
  struct PlotSpec {
    double scale = 1.0;     ///< SI -> shown unit
    double min_span = 1.0;  ///< auto-range of a flat signal: at least this wide
    std::vector<SeriesSpec> series;
  };
  void buildToolbar(QWidget* bar);
  void buildActions();
  void connectGestures(int plot);
  void setInputs(bool pwm);
  void viewChanged();
  void syncControls();
  void restartClock();
  ValueRange drawPlot(int plot, const std::vector<LevelSpan>& plan, const TimeInterval& time,
                      const std::vector<TimeInterval>& stale, int columns);
  void updateCursor();
  QString readout(int plot, int series, double t, double tolerance_s) const;
  void exportInteractively(int kind);

  SignalHistory history_;
  struct Overlay {
    QString name;
    SignalHistory history;
  };
  std::vector<std::unique_ptr<Overlay>> overlays_;
  /// Per plot, per main series (-1 for a reference), the TimePlot series of each overlay.
  std::vector<std::vector<std::array<int, kMaxOverlays>>> overlay_series_;
  /// Draws the overlays of plot p; widens [lo, hi] to their values in the shown range.
  void drawOverlays(int p, const TimeInterval& time, int columns, double* lo, double* hi,
                    std::vector<QVector<QPointF>>* points);
  void appendGhost(const TelemetrySample& s);
  void showGhostSeries(bool shown, ControllerId id);
  /// Draws the ghost's series of plot p; widens [lo, hi] to its values in the shown range.
  void drawGhost(int p, const TimeInterval& time, int columns, double* lo, double* hi);
  SignalHistory ghost_history_;  ///< the ghost's signals in the main channels' places
  std::vector<std::vector<int>> ghost_series_;  ///< per plot, per main series: its ghost's, or -1
  std::vector<std::vector<QVector<QPointF>>> drawn_ghost_;
  bool ghost_shown_ = false;
  bool ghost_was_on_ = false;
  ControllerId ghost_id_ = -1;
  PlotViewState state_;
  std::vector<std::unique_ptr<TimePlot>> plots_;
  std::vector<PlotSpec> specs_;
  std::vector<std::vector<QVector<QPointF>>> drawn_;
  TimeInterval shown_time_{0.0, 1.0};
  std::vector<ValueRange> shown_values_;
  QDoubleSpinBox* window_ = nullptr;
  QCheckBox* pause_ = nullptr;
  QCheckBox* auto_range_ = nullptr;
  QLabel* paused_badge_ = nullptr;
  QLabel* held_hint_ = nullptr;
  QLabel* ghost_badge_ = nullptr;  ///< names the ghost's lines while they are shown
  QComboBox* inputs_ = nullptr;
  QAction* pause_action_ = nullptr;
  QAction* auto_range_action_ = nullptr;
  bool cursor_on_ = false;
  double cursor_fraction_ = 0.0;  ///< of the shown time range: stays under a still mouse
  int last_point_count_ = 0;
  // Skips a redraw that would draw the same (paused, nothing new in range).
  std::uint64_t view_generation_ = 0;
  std::uint64_t clock_epoch_ = 0;
  std::vector<double> last_key_;
};

}  // namespace cranelab::ui
