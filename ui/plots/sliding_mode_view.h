#pragma once
// The sliding-mode view (docs/gui.md, section 4.1): s_1(t) and s_2(t) over the last
// 10 s with the boundary layer ±ε shaded, and the phase portraits e_x–ė_x and e_θ–ė_θ with
// the line ė = −λ1 e (s = 0 with the swing terms and the integral at zero), a trail of the
// window and the newest point marked. For the controllers that have a sliding variable
// (diagnostics named s_1, s_2: SMC, ISMC); for the others it says that there is none.
//
// Fed from the telemetry (live) or a replay's samples up to the slider's time. Nothing is
// kept or drawn while the view is hidden: being shown starts the live trail afresh.
#include <span>
#include <vector>

#include <QWidget>

#include "plots/sliding_mode_trace.h"

class QLabel;

namespace cranelab::ui {

class PhasePortraitPlot;
class SlidingSurfacePlot;

class SlidingModeView : public QWidget {
  Q_OBJECT
 public:
  explicit SlidingModeView(QWidget* parent = nullptr);

  /// Live telemetry: appended to the window. Returns at once while the view is hidden.
  void appendSamples(const std::vector<TelemetrySample>& samples);
  /// Replay: the window ending at the last of `samples` (time ascending) is shown.
  void showWindow(std::span<const TelemetrySample> samples);
  void clear();
  /// A controller's current parameters (as applied): its ε and λ1 place band and line.
  void setControllerSettings(const ControllerSettings& settings);
  /// The controller to show while no sample names one (the one selected for the runtime).
  void setCurrentController(ControllerId id);
  /// Repaints what changed since the last refresh; nothing while hidden (the frame timer).
  void refresh();

  const SlidingModeTrace& trace() const { return trace_; }
  /// The controller shown (the newest sample's, else the current one) and its ε, λ1.
  const SlidingSurfaceParameters& shownParameters() const { return shown_; }
  bool showsSurface() const { return shown_.has_surface; }
  /// The line above the plots: the controller, ε and λ1, or that it has no sliding variable.
  QString captionText() const;
  SlidingSurfacePlot* surfacePlot() const { return surfaces_; }
  PhasePortraitPlot* phasePortrait(int axis) const { return portraits_[axis]; }

 signals:
  /// Shown after being hidden: a replay's owner feeds the window at its time again.
  void becameVisible();

 protected:
  void showEvent(QShowEvent* e) override;

 private:
  QWidget* buildPlots();
  /// Follows the trace's controller (or the current one) and its parameters.
  void updateShown();

  SlidingModeTrace trace_;
  std::vector<SlidingSurfaceParameters> parameters_;  ///< by ControllerId
  ControllerId current_ = 0;
  SlidingSurfaceParameters shown_;
  bool dirty_ = true;
  QLabel* caption_ = nullptr;
  QLabel* no_surface_ = nullptr;
  QWidget* plots_ = nullptr;
  SlidingSurfacePlot* surfaces_ = nullptr;
  PhasePortraitPlot* portraits_[2] = {nullptr, nullptr};
};

}  // namespace cranelab::ui
