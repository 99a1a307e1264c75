#pragma once
// CraneView3D: the 3-D view of the tower crane (OpenSceneGraph inside a QOpenGLWidget).
//
// The main window feeds it the latest sample at frame rate (setCraneState); the view places the
// jib, trolley, cable and payload exactly as in docs/model.md, draws the payload's recent trail
// and a marker at the target. Orbit with the left mouse button, pan with the middle one, zoom
// with the right one or the wheel; resetView() returns to the default camera.
//
// OpenSceneGraph stays behind the pimpl: including this header costs Qt Widgets and Eigen/Core,
// not <osgViewer/Viewer>.
#include <memory>

#include <QOpenGLWidget>

#include "dynamics/types.h"

class QMouseEvent;
class QWheelEvent;

namespace cranelab::ui {

class CraneView3D : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit CraneView3D(QWidget* parent = nullptr);
  ~CraneView3D() override;

  /// Sets the default QSurfaceFormat the view needs: OpenSceneGraph 3.6 (Debian) is
  /// fixed-function GL, so a compatibility profile (2.1), depth 24, stencil 8, and `samples`
  /// for multisample antialiasing (0 to disable). Call it before the QApplication exists.
  /// The environment variable CRANELAB_GL_SAMPLES, when set to an integer, overrides `samples`
  /// (on llvmpipe 4 samples cost ~3x the CPU time per frame of none).
  static void installDefaultSurfaceFormat(int samples = 4);

  /// The latest sample: q = [x (m), θ (rad), α (rad), β (rad)] at time_s (s, the sample's own
  /// clock). Also extends the payload trail; a time earlier than the previous one restarts it.
  /// Non-finite states are ignored (the previous pose stays).
  void setCraneState(const Vec4& q, double time_s);
  /// The target of the trolley (x_d in m, θ_d in rad); the marker sits at the payload's resting
  /// position under it. Hidden until first set.
  void setTarget(double x_d_m, double theta_d_rad);
  void clearTarget();
  /// Cable length L in m (default 0.5); ignored unless positive and finite.
  void setCableLength(double L_m);
  /// The trail covers this many seconds of sample time (default 5); ignored unless positive.
  void setTrailSeconds(double seconds);
  void clearTrail();
  /// Redraw rate in Hz (default 60); 0 stops the timer (the view then redraws only when Qt
  /// asks it to, e.g. on resize).
  void setFrameRate(int hz);
  int frameRate() const;
  /// Frames actually rendered during the last second.
  double measuredFps() const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 public slots:
  /// Back to the default camera.
  void resetView();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  bool event(QEvent* event) override;

 private:
  void teardownViewer();

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cranelab::ui
