#pragma once
// The phase portrait of one actuated axis: the tracking error e against its rate ė over the
// trace's window (the trail), the newest point marked, and the line ė = −λ1 e: the sliding
// surface s = 0 in this plane with the swing terms and ISMC's integral at zero. Painted
// with QPainter, each trail segment between two pixels once.
#include <QWidget>

#include "plots/painted_axes.h"

namespace cranelab::ui {

class SlidingModeTrace;
struct SlidingSurfaceParameters;

class PhasePortraitPlot : public QWidget {
 public:
  /// axis 0: e_x (mm) against ė_x (mm/s); 1: e_θ (°) against ė_θ (°/s).
  explicit PhasePortraitPlot(int axis, QWidget* parent = nullptr);
  void setSource(const SlidingModeTrace* trace, const SlidingSurfaceParameters* parameters);

  // What the last paint drew (tests).
  /// Segments of the trail drawn: each between two pixels once.
  int drawnSegments() const { return drawn_segments_; }
  /// The line's ends in widget pixels (clipped to the area when drawn).
  QLineF drawnLine() const { return line_; }
  const PaintedAxes& axes() const { return axes_; }
  QSize minimumSizeHint() const override { return {180, 150}; }

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
  void fitRanges(const QFontMetrics& metrics);
  void drawLine(QPainter& p);
  /// Returns the newest point drawn (NaN when none).
  QPointF drawTrail(QPainter& p);

  const int axis_;
  const SlidingModeTrace* trace_ = nullptr;
  const SlidingSurfaceParameters* parameters_ = nullptr;
  PaintedAxes axes_;
  QLineF line_;
  int drawn_segments_ = 0;
};

}  // namespace cranelab::ui
