#pragma once
// CraneView3D: the 3-D view of the tower crane (OpenSceneGraph in a native QOpenGLWindow).
//
// The main window feeds it the latest measured sample at frame rate (setCraneState); the view
// places the jib, trolley, cable and payload exactly as in docs/model.md, draws the payload's
// recent trail and a marker at the target. When the samples stop being measured (a lost link),
// setStale(true) keeps the crane at its last measured pose and draws it grey and translucent
// under a "NO SIGNAL" banner. Orbit with the left mouse button, pan with the middle one, zoom
// with the right one or the wheel; resetView() returns to the default camera, which shows the
// whole crane at any θ and the target marker.
//
// CraneView3D is a plain QWidget hosting a QOpenGLWindow through QWidget::createWindowContainer:
// GL draws only the view's own pixels, and the rest of the top-level window stays on Qt's
// raster backing store. (A QOpenGLWidget instead makes Qt compose the whole top-level window
// through GL on every frame, which with software GL costs more than the 3-D scene itself.)
// Consequences of the native child window:
// - QWidget::grab() of an ancestor does not contain the 3-D pixels: use grabFramebuffer(), or
//   QScreen::grabWindow(topLevel->winId()), which reads the X server's screen and does.
// - Mouse events go to the GL window (renderWindow()), not to this widget.
//
// OpenSceneGraph stays behind the pimpl: including this header costs Qt Widgets and Eigen/Core,
// not <osgViewer/Viewer>.
#include <array>
#include <memory>
#include <optional>

#include <QImage>
#include <QPointF>
#include <QWidget>

#include "dynamics/types.h"

class QOpenGLWindow;

namespace cranelab::ui {

class CraneView3D : public QWidget {
  Q_OBJECT

 public:
  /// On the built-in parameter set's cable length (CraneParameters).
  explicit CraneView3D(QWidget* parent = nullptr);
  /// On the cable length L (m) of the parameter set the crane runs with; a value that is not
  /// positive and finite falls back to the built-in one.
  explicit CraneView3D(double cable_length_m, QWidget* parent = nullptr);
  ~CraneView3D() override;

  /// Sets the default QSurfaceFormat the view needs: OpenSceneGraph 3.6 (Debian) is
  /// fixed-function GL, so a compatibility profile (2.1), depth 24, stencil 8, and `samples`
  /// for multisample antialiasing (0 to disable). Call it before the QApplication exists.
  /// The environment variable CRANELAB_GL_SAMPLES, when set to an integer, overrides `samples`
  /// (on llvmpipe 4 samples cost ~3x the CPU time per frame of none).
  static void installDefaultSurfaceFormat(int samples = 4);

  /// The latest measured sample: q = [x (m), θ (rad), α (rad), β (rad)] at time_s (s, the
  /// sample's own clock). Also extends the payload trail; a time earlier than the previous one
  /// restarts it. Non-finite states are ignored (the previous pose stays). Pass only measured
  /// samples (TelemetrySample::fresh): the view draws what it is given as the crane's pose.
  void setCraneState(const Vec4& q, double time_s);
  /// Stale (no measured sample any more): the crane stays at the last pose given, drawn grey
  /// and translucent with its trail, under a "NO SIGNAL" banner. It only changes the look; the
  /// next setCraneState still moves the crane.
  void setStale(bool stale);
  bool isStale() const;
  /// The ghost crane (a second controller on the simulator, docs/gui.md 3) at q, drawn
  /// translucent over the crane with the same model; non-finite states are ignored.
  void setGhostState(const Vec4& q);
  void hideGhost();
  bool ghostShown() const;
  /// For tests: the ghost's payload as drawn now, {min, max}; min > max while it is hidden.
  std::array<Eigen::Vector3d, 2> ghostPayloadBounds() const;
  /// The payload's mass as a multiple of the nominal one (the simulator's mass switch). The
  /// drawn payload's volume follows it: its size scales by the cube root. Ignored unless
  /// positive and finite; default 1.
  void setPayloadMassScale(double scale);
  double payloadMassScale() const;
  /// The target of the trolley (x_d in m, θ_d in rad); the marker sits at the payload's resting
  /// position under it. Hidden until first set.
  void setTarget(double x_d_m, double theta_d_rad);
  void clearTarget();
  /// Cable length L in m (default: the constructor's); ignored unless positive and finite.
  void setCableLength(double L_m);
  double cableLength() const;
  /// The trail covers this many seconds of sample time (default 5); ignored unless positive.
  void setTrailSeconds(double seconds);
  void clearTrail();
  /// Redraw rate in Hz (default 60); 0 stops the timer (the view then redraws only when Qt
  /// asks it to, e.g. on expose or resize, or when update()/requestRender() is called).
  void setFrameRate(int hz);
  int frameRate() const;
  /// Frames actually rendered during the last second.
  double measuredFps() const;

  /// Renders a frame now and returns it (the GL window's pixels, in device pixels); a null
  /// image while the view has never been exposed.
  QImage grabFramebuffer();
  /// The native GL window that shows the scene and receives the mouse (for tests and tools).
  QOpenGLWindow* renderWindow() const;
  /// For tests and tools: where a world point (m) appears with the current camera, in device
  /// pixels from the top left of the view; empty behind the camera or before the first frame.
  std::optional<QPointF> projectToView(const Eigen::Vector3d& world) const;
  /// For tests and tools: the world-frame bounds (m) of the crane as drawn now, and of the
  /// target marker, as {min, max}; min > max when there is nothing (a hidden target).
  std::array<Eigen::Vector3d, 2> craneBounds() const;
  std::array<Eigen::Vector3d, 2> targetBounds() const;
  std::array<Eigen::Vector3d, 2> cableBounds() const;
  std::array<Eigen::Vector3d, 2> payloadBounds() const;

  /// Renders a frame of the GL window at the next turn of the event loop (coalesced: several
  /// calls before it renders give one frame). Hides QWidget::update(), which would repaint only
  /// this (empty) host widget, so callers holding a CraneView3D* keep writing view->update().
  /// Through a QWidget* it is QWidget::update() again; the QRect/QRegion overloads stay
  /// QWidget's.
  using QWidget::update;
  void update();

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 public slots:
  /// Back to the default camera: the closest view from the default direction that shows the
  /// whole crane at any θ (with the hook at its lowest) and the target marker, in the view's
  /// current aspect ratio. Until the user moves the camera the view keeps to it by itself
  /// (resizes, a new target, cable length or payload size).
  void resetView();
  /// Same as update(): schedules a frame of the GL window.
  void requestRender();

 private:
  void teardownViewer();

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cranelab::ui
