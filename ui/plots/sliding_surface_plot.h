#pragma once
// The two sliding variables over the trace's time window, s_1 (x row, in mm/s) above s_2
// (θ row, in °/s) on one time axis, each with its boundary layer ±ε shaded, painted with
// QPainter: per pixel column the smallest and largest s there, so a chattering s (a sign
// change every few milliseconds) fills its column from end to end instead of being thinned.
#include <array>

#include <QWidget>

#include "plots/painted_axes.h"

namespace cranelab::ui {

class SlidingModeTrace;
struct SlidingSurfaceParameters;

class SlidingSurfacePlot : public QWidget {
 public:
  explicit SlidingSurfacePlot(QWidget* parent = nullptr);
  /// What to draw; both outlive the plot (the view owns them).
  void setSource(const SlidingModeTrace* trace, const SlidingSurfaceParameters* parameters);

  // What the last paint drew, per axis (tests).
  int drawnPoints(int axis) const { return drawn_points_[axis]; }
  /// Height of the shaded band in pixels (0 for ε = 0).
  double bandPixels(int axis) const { return band_pixels_[axis]; }
  const PaintedAxes& axes(int axis) const { return axes_[axis]; }
  QSize minimumSizeHint() const override { return {240, 170}; }

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
  NiceRange valueRange(int axis) const;
  QString title(int axis) const;
  void layoutStrips(const QFontMetrics& metrics);
  void drawStrip(QPainter& p, int axis);
  void drawBand(QPainter& p, int axis, bool edges);
  void drawSurface(QPainter& p, int axis);

  const SlidingModeTrace* trace_ = nullptr;
  const SlidingSurfaceParameters* parameters_ = nullptr;
  std::array<PaintedAxes, 2> axes_;
  std::array<int, 2> drawn_points_{};
  std::array<double, 2> band_pixels_{};
};

}  // namespace cranelab::ui
