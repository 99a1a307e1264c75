#include "view3d/crane_view_3d.h"

#include <algorithm>
#include <cmath>

#include <QCoreApplication>
#include <QEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QOpenGLWindow>
#include <QSurfaceFormat>
#include <QTimer>
#include <QToolTip>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QtGlobal>

#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

#include "dynamics/crane_parameters.h"
#include "units.h"
#include "view3d/camera_fit.h"
#include "view3d/crane_pose.h"
#include "view3d/crane_scene.h"
#include "view3d/frame_rate_counter.h"
#include "view3d/payload_trail.h"

namespace cranelab::ui {

namespace {

constexpr double kFieldOfView_deg = 30.0;
// Free space around the fitted default view, as a fraction of its half-width and half-height.
constexpr double kHomeMargin = 0.06;
// How long the mouse rests over the view before its tool tip shows (a QWindow gets no
// QEvent::ToolTip, so the view shows the host widget's tool tip itself).
constexpr int kToolTipDelay_ms = 700;

// Qt's buttons in OSG's numbering (1 left, 2 middle, 3 right); 0 for buttons OSG ignores.
unsigned int osgButton(Qt::MouseButton button) {
  switch (button) {
    case Qt::LeftButton:
      return 1;
    case Qt::MiddleButton:
      return 2;
    case Qt::RightButton:
      return 3;
    default:
      return 0;
  }
}

osg::ref_ptr<osgGA::TrackballManipulator> makeManipulator() {
  osg::ref_ptr<osgGA::TrackballManipulator> manipulator = new osgGA::TrackballManipulator;
  // A lab tool should stay where the user left it: no spinning on after a quick drag.
  manipulator->setAllowThrow(false);
  return manipulator;
}

Eigen::Vector3d toEigen(const osg::Vec3d& v) {
  return {v.x(), v.y(), v.z()};
}

osg::Vec3d toOsg(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

std::array<Eigen::Vector3d, 2> toArray(const osg::BoundingBox& box) {
  if (!box.valid()) return {Eigen::Vector3d::Ones(), -Eigen::Vector3d::Ones()};
  return {toEigen(box._min), toEigen(box._max)};
}

}  // namespace

struct CraneView3D::Impl {
  class GlWindow;

  Impl(CraneView3D* owner, double cable_length_m)
      : view(owner), scene(cable_length_m), cable_length_m(cable_length_m) {}

  CraneView3D* view;
  // Owned by the window container (a child widget of the view), which deletes it.
  GlWindow* gl_window = nullptr;
  QWidget* container = nullptr;

  view3d::CraneScene scene;  // needs no context: it survives the viewer
  // Kept across GL contexts too, so that a new context keeps the user's camera.
  osg::ref_ptr<osgGA::TrackballManipulator> manipulator = makeManipulator();
  osg::ref_ptr<osgViewer::Viewer> viewer;
  osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window;
  bool manipulator_homed = false;
  // The user has moved the camera since it was last homed: from then on the view no longer
  // re-fits the default camera by itself (only resetView() does).
  bool camera_moved = false;
  bool home_dirty = false;  // what the default camera must show has changed
  int viewport_w = 800, viewport_h = 600;
  QOpenGLContext* watched_context = nullptr;  // whose aboutToBeDestroyed tears the viewer down

  Vec4 q = Vec4::Zero();
  double cable_length_m;  // L of the parameter set the view was given
  bool has_target = false;
  double target_x_m = 0.0;
  double target_theta_rad = 0.0;
  bool stale = false;
  bool ghost_on = false;
  Vec4 ghost_q = Vec4::Zero();
  double payload_mass_scale = 1.0;
  view3d::PayloadTrail trail;
  bool scene_dirty = true;
  bool render_posted = false;  // a renderNow() is queued

  QTimer timer;
  int frame_rate_hz = 0;
  view3d::FrameRateCounter frames;

  // Called by the GL window, with its context current.
  void initializeGL();
  void resizeGL(int w, int h);
  void paintGL();
  void teardownViewer();

  void createViewer(int width_px, int height_px);
  void resize(int width_px, int height_px);
  void setProjection(int width_px, int height_px);
  void applyStateToScene();
  void fitHome();
  void goHome();
  void renderFrame();
  void renderNow();
  osgGA::EventQueue* eventQueue() const { return window ? window->getEventQueue() : nullptr; }
};

// The native window OSG renders into. It renders straight into the window surface (NoPartialUpdate:
// no extra FBO, no blit), and keeps its context for its whole life, also when the container is
// re-parented into another top-level window.
class CraneView3D::Impl::GlWindow final : public QOpenGLWindow {
 public:
  explicit GlWindow(Impl* impl) : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate), impl_(impl) {
    tool_tip_timer_.setSingleShot(true);
    tool_tip_timer_.setInterval(kToolTipDelay_ms);
    QObject::connect(&tool_tip_timer_, &QTimer::timeout, this, [this] { showToolTip(); });
  }
  ~GlWindow() override {
    // Release OSG's GL objects while the context exists (~QOpenGLWindow makes it current too late
    // for objects the subclass owns). Normally ~CraneView3D has done it already.
    impl_->teardownViewer();
  }
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;

 protected:
  void initializeGL() override { impl_->initializeGL(); }
  void resizeGL(int w, int h) override { impl_->resizeGL(w, h); }
  void paintGL() override { impl_->paintGL(); }

  void mousePressEvent(QMouseEvent* event) override {
    hideToolTip();
    impl_->camera_moved = true;
    const QPointF p = event->position() * devicePixelRatio();
    if (auto* queue = impl_->eventQueue()) {
      queue->mouseButtonPress(static_cast<float>(p.x()), static_cast<float>(p.y()),
                              osgButton(event->button()));
    }
  }
  void mouseReleaseEvent(QMouseEvent* event) override {
    const QPointF p = event->position() * devicePixelRatio();
    if (auto* queue = impl_->eventQueue()) {
      queue->mouseButtonRelease(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                osgButton(event->button()));
    }
  }
  void mouseMoveEvent(QMouseEvent* event) override {
    // A QWindow sees every motion, with or without a button down.
    if (event->buttons() == Qt::NoButton) {
      tool_tip_at_ = event->globalPosition().toPoint();
      tool_tip_timer_.start();
    } else {
      hideToolTip();
    }
    const QPointF p = event->position() * devicePixelRatio();
    if (auto* queue = impl_->eventQueue()) {
      queue->mouseMotion(static_cast<float>(p.x()), static_cast<float>(p.y()));
    }
  }
  void wheelEvent(QWheelEvent* event) override {
    hideToolTip();
    const int delta = event->angleDelta().y();
    auto* queue = impl_->eventQueue();
    if (queue == nullptr || delta == 0) return;
    impl_->camera_moved = true;
    queue->mouseScroll(delta > 0 ? osgGA::GUIEventAdapter::SCROLL_UP
                                 : osgGA::GUIEventAdapter::SCROLL_DOWN);
  }
  bool event(QEvent* event) override {
    if (event->type() == QEvent::Leave) hideToolTip();
    return QOpenGLWindow::event(event);
  }

 private:
  // The mouse rested at tool_tip_at_ (a Leave stops the timer, so it is still over the view).
  void showToolTip() {
    const QString tip = impl_->view->toolTip();
    if (!tip.isEmpty()) QToolTip::showText(tool_tip_at_, tip, impl_->view);
  }
  void hideToolTip() {
    tool_tip_timer_.stop();
    if (QToolTip::isVisible()) QToolTip::hideText();
  }

  Impl* impl_;
  QTimer tool_tip_timer_;
  QPoint tool_tip_at_;
};

void CraneView3D::Impl::createViewer(int width_px, int height_px) {
  viewer = new osgViewer::Viewer;
  window = viewer->setUpViewerAsEmbeddedInWindow(0, 0, width_px, height_px);
  // Qt owns the context and the thread: OSG must render in paintGL, on the GUI thread.
  viewer->setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
  viewer->setKeyEventSetsDone(0);  // Escape must not stop an embedded viewer
  viewer->setQuitEventSetsDone(false);
  viewer->setLightingMode(osg::View::NO_LIGHT);  // the scene carries its own world-fixed lights
  viewer->getCamera()->setClearColor(view3d::CraneScene::background());
  setProjection(width_px, height_px);
  viewer->setSceneData(scene.root());
  applyStateToScene();
  fitHome();
  // Home the camera only the first time; later viewers inherit the user's view.
  viewer->setCameraManipulator(manipulator, !manipulator_homed);
  manipulator_homed = true;
  viewer->realize();
}

void CraneView3D::Impl::setProjection(int width_px, int height_px) {
  viewport_w = std::max(1, width_px);
  viewport_h = std::max(1, height_px);
  osg::Camera* camera = viewer->getCamera();
  camera->setViewport(0, 0, width_px, height_px);
  const double aspect = static_cast<double>(viewport_w) / viewport_h;
  camera->setProjectionMatrixAsPerspective(kFieldOfView_deg, aspect, 0.05, 50.0);
  scene.setViewportSize(viewport_w, viewport_h);
}

// The default camera for what the scene must show now, in the viewport's aspect ratio.
void CraneView3D::Impl::fitHome() {
  const std::vector<Eigen::Vector3d> points = scene.framingPoints(cable_length_m);
  const view3d::CameraFit fit =
      view3d::fitCamera(points, toEigen(view3d::CraneScene::homeViewDirection()),
                        toEigen(view3d::CraneScene::homeUp()), units::radians(kFieldOfView_deg),
                        static_cast<double>(viewport_w) / viewport_h, kHomeMargin,
                        toEigen(view3d::CraneScene::homePivot()));
  manipulator->setHomePosition(toOsg(fit.eye), toOsg(fit.center), toOsg(fit.up), false);
  home_dirty = false;
}

void CraneView3D::Impl::goHome() {
  fitHome();
  manipulator->home(0.0);
  camera_moved = false;
}

void CraneView3D::Impl::resize(int width_px, int height_px) {
  if (!viewer) return;
  window->resized(0, 0, width_px, height_px);
  window->getEventQueue()->windowResize(0, 0, width_px, height_px);
  setProjection(width_px, height_px);
  home_dirty = true;  // a new aspect ratio
}

void CraneView3D::Impl::applyStateToScene() {
  if (!scene_dirty) return;
  scene.setPayloadSize(std::cbrt(payload_mass_scale));  // volume follows the mass
  scene.setStale(stale);
  scene.setPose(view3d::cranePose(q, cable_length_m));
  if (ghost_on)
    scene.setGhostPose(view3d::cranePose(ghost_q, cable_length_m));
  else
    scene.hideGhost();
  if (has_target) {
    scene.setTarget(view3d::restingPayloadPosition(target_x_m, target_theta_rad, cable_length_m));
  } else {
    scene.hideTarget();
  }
  scene.setTrail(trail);
  scene_dirty = false;
}

void CraneView3D::Impl::initializeGL() {
  const double ratio = gl_window->devicePixelRatio();
  createViewer(qRound(gl_window->width() * ratio), qRound(gl_window->height() * ratio));
  // A QOpenGLWindow destroys its context only with itself, but should Qt ever replace it, release
  // the GL objects while the old context still exists; the next paintGL rebuilds.
  QOpenGLContext* context = gl_window->context();
  if (context != watched_context) {
    watched_context = context;
    QObject::connect(
        context, &QOpenGLContext::aboutToBeDestroyed, gl_window,
        [this] {
          teardownViewer();
          watched_context = nullptr;
        },
        Qt::DirectConnection);
  }
}

void CraneView3D::Impl::resizeGL(int w, int h) {
  const double ratio = gl_window->devicePixelRatio();
  resize(qRound(w * ratio), qRound(h * ratio));
}

void CraneView3D::Impl::renderFrame() {
  applyStateToScene();
  // Until the user takes the camera, the view keeps to its default camera.
  if (home_dirty && !camera_moved) goHome();
  // The window surface's framebuffer (0 on X11), bound by OSG after render-to-texture passes.
  window->setDefaultFboId(gl_window->defaultFramebufferObject());
  viewer->frame();
  frames.addFrame(view3d::FrameRateCounter::Clock::now());
}

void CraneView3D::Impl::renderNow() {
  render_posted = false;
  if (!gl_window->isExposed()) return;  // the next expose paints
  if (!gl_window->isValid()) {
    gl_window->update();  // Qt's path creates the context
    return;
  }
  gl_window->makeCurrent();
  if (!viewer) initializeGL();
  renderFrame();
  gl_window->context()->swapBuffers(gl_window);
}

void CraneView3D::Impl::paintGL() {
  if (!viewer) {
    // The context was replaced: rebuild the viewer in the current one.
    initializeGL();
  }
  renderFrame();
}

void CraneView3D::Impl::teardownViewer() {
  if (!viewer || gl_window == nullptr) return;
  gl_window->makeCurrent();  // works even when the native window is already gone
  // close() deletes the scene's GL objects in this context (the embedded window's makeCurrent is
  // a no-op, hence makeCurrent above), so a later context can reuse the scene.
  window->close();
  viewer = nullptr;
  window = nullptr;
  gl_window->doneCurrent();
}

// The built-in parameter set's L: a view made without one still draws the lab crane.
CraneView3D::CraneView3D(QWidget* parent) : CraneView3D(CraneParameters{}.cable_length_m, parent) {}

CraneView3D::CraneView3D(double cable_length_m, QWidget* parent)
    : QWidget(parent),
      impl_(new Impl(this, cable_length_m > 0.0 && std::isfinite(cable_length_m)
                               ? cable_length_m
                               : CraneParameters{}.cable_length_m)) {
  impl_->gl_window = new Impl::GlWindow(impl_.get());
  impl_->container = QWidget::createWindowContainer(impl_->gl_window, this);
  impl_->container->setObjectName(QStringLiteral("craneView3DContainer"));
  impl_->container->setMinimumSize(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(impl_->container);

  impl_->timer.setTimerType(Qt::PreciseTimer);
  connect(&impl_->timer, &QTimer::timeout, this, &CraneView3D::requestRender);
  setFrameRate(60);
}

CraneView3D::~CraneView3D() {
  impl_->timer.stop();
  teardownViewer();
  // The container deletes the GL window (and with it the context); the window refers to impl_, so
  // it must go while impl_ still exists, not later in ~QWidget.
  delete impl_->container;
  impl_->container = nullptr;
  impl_->gl_window = nullptr;
}

void CraneView3D::installDefaultSurfaceFormat(int samples) {
  if (QCoreApplication::instance() != nullptr) {
    qWarning(
        "CraneView3D::installDefaultSurfaceFormat: call it before the "
        "QApplication exists");
  }
  // Multisampling triples llvmpipe's CPU time per frame: let a benchmark or a software-rendered
  // machine switch it without a rebuild.
  bool from_environment = false;
  const int env_samples = qEnvironmentVariableIntValue("CRANELAB_GL_SAMPLES", &from_environment);
  if (from_environment) samples = env_samples;
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  // A core profile renders only the clear colour: OSG 3.6 here uses fixed-function GL.
  format.setProfile(QSurfaceFormat::CompatibilityProfile);
  format.setVersion(2, 1);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(std::max(0, samples));
  QSurfaceFormat::setDefaultFormat(format);
}

void CraneView3D::setCraneState(const Vec4& q, double time_s) {
  if (!q.allFinite() || !std::isfinite(time_s)) return;
  impl_->q = q;
  impl_->trail.append(time_s, view3d::cranePose(q, impl_->cable_length_m).payload);
  impl_->scene_dirty = true;
}

void CraneView3D::setGhostState(const Vec4& q) {
  if (!q.allFinite()) return;
  impl_->ghost_on = true;
  impl_->ghost_q = q;
  impl_->scene_dirty = true;
}

void CraneView3D::hideGhost() {
  if (!impl_->ghost_on) return;
  impl_->ghost_on = false;
  impl_->scene_dirty = true;
}

bool CraneView3D::ghostShown() const {
  impl_->applyStateToScene();
  return impl_->scene.ghostShown();
}

std::array<Eigen::Vector3d, 2> CraneView3D::ghostPayloadBounds() const {
  impl_->applyStateToScene();
  return toArray(impl_->scene.ghostPayloadBounds());
}

void CraneView3D::setStale(bool stale) {
  if (stale == impl_->stale) return;
  impl_->stale = stale;
  impl_->scene_dirty = true;
}

bool CraneView3D::isStale() const {
  return impl_->stale;
}

void CraneView3D::setPayloadMassScale(double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) return;
  impl_->payload_mass_scale = scale;
  impl_->scene_dirty = true;
  impl_->home_dirty = true;
}

double CraneView3D::payloadMassScale() const {
  return impl_->payload_mass_scale;
}

void CraneView3D::setTarget(double x_d_m, double theta_d_rad) {
  if (!std::isfinite(x_d_m) || !std::isfinite(theta_d_rad)) return;
  impl_->has_target = true;
  impl_->target_x_m = x_d_m;
  impl_->target_theta_rad = theta_d_rad;
  impl_->scene_dirty = true;
  impl_->home_dirty = true;
}

void CraneView3D::clearTarget() {
  impl_->has_target = false;
  impl_->scene_dirty = true;
  impl_->home_dirty = true;
}

void CraneView3D::setCableLength(double L_m) {
  if (!(L_m > 0.0) || !std::isfinite(L_m)) return;
  impl_->cable_length_m = L_m;
  impl_->scene_dirty = true;
  impl_->home_dirty = true;
}

double CraneView3D::cableLength() const {
  return impl_->cable_length_m;
}

void CraneView3D::setTrailSeconds(double seconds) {
  impl_->trail.setWindow(seconds);
  impl_->scene_dirty = true;
}

void CraneView3D::clearTrail() {
  impl_->trail.clear();
  impl_->scene_dirty = true;
}

void CraneView3D::setFrameRate(int hz) {
  impl_->frame_rate_hz = std::max(0, hz);
  if (impl_->frame_rate_hz == 0) {
    impl_->timer.stop();
    return;
  }
  // Round the interval down: 60 Hz asks for 16 ms, so that timer jitter does not drop below 60.
  impl_->timer.start(std::max(1, 1000 / impl_->frame_rate_hz));
}

int CraneView3D::frameRate() const {
  return impl_->frame_rate_hz;
}

double CraneView3D::measuredFps() const {
  return impl_->frames.fps(view3d::FrameRateCounter::Clock::now());
}

QImage CraneView3D::grabFramebuffer() {
  Impl::GlWindow* gl_window = impl_->gl_window;
  if (gl_window == nullptr || !gl_window->isValid()) return {};
  gl_window->makeCurrent();
  if (!impl_->viewer) impl_->initializeGL();
  // Render into the back buffer and read it before any swap: with NoPartialUpdate the back buffer's
  // content after a swap is undefined.
  impl_->renderFrame();
  const double ratio = gl_window->devicePixelRatio();
  const int w = qRound(gl_window->width() * ratio);
  const int h = qRound(gl_window->height() * ratio);
  QOpenGLFunctions* gl = gl_window->context()->functions();
  QImage image;
  if (QOpenGLFramebufferObject::hasOpenGLFramebufferBlit()) {
    // Resolve through a single-sample FBO: Mesa's glReadPixels on a multisampled window framebuffer
    // returns one sample per pixel, not the antialiased picture on the screen.
    QOpenGLFramebufferObject resolved(w, h);
    const QRect rect(0, 0, w, h);
    QOpenGLFramebufferObject::blitFramebuffer(&resolved, rect, nullptr, rect, GL_COLOR_BUFFER_BIT,
                                              GL_NEAREST);
    image = resolved.toImage();  // top-down already
  } else {
    image = QImage(w, h, QImage::Format_RGBA8888);
    gl->glBindFramebuffer(GL_FRAMEBUFFER, gl_window->defaultFramebufferObject());
    gl->glPixelStorei(GL_PACK_ALIGNMENT, 4);
    gl->glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, image.bits());
    image = image.mirrored();  // GL's rows run bottom-up
  }
  // Let the screen show the frame just grabbed too.
  gl->glBindFramebuffer(GL_FRAMEBUFFER, gl_window->defaultFramebufferObject());
  if (gl_window->isExposed()) gl_window->context()->swapBuffers(gl_window);
  gl_window->doneCurrent();
  // The window's alpha is not transparency.
  return image.convertToFormat(QImage::Format_RGB32);
}

QOpenGLWindow* CraneView3D::renderWindow() const {
  return impl_->gl_window;
}

std::optional<QPointF> CraneView3D::projectToView(const Eigen::Vector3d& world) const {
  if (!impl_->viewer) return std::nullopt;
  const osg::Camera* camera = impl_->viewer->getCamera();
  // The manipulator's matrix, not the camera's: the camera takes it only at the next frame.
  const osg::Matrixd view = impl_->manipulator->getInverseMatrix();
  const osg::Vec3d p = toOsg(world);
  if ((p * view).z() >= 0.0) return std::nullopt;  // OSG's eye looks down its −z
  const osg::Vec3d window =
      p * view * camera->getProjectionMatrix() * camera->getViewport()->computeWindowMatrix();
  return QPointF(window.x(), impl_->viewport_h - window.y());  // GL's window y runs up
}

std::array<Eigen::Vector3d, 2> CraneView3D::craneBounds() const {
  impl_->applyStateToScene();
  return toArray(impl_->scene.craneBounds());
}

std::array<Eigen::Vector3d, 2> CraneView3D::targetBounds() const {
  impl_->applyStateToScene();
  return toArray(impl_->scene.targetBounds());
}

std::array<Eigen::Vector3d, 2> CraneView3D::cableBounds() const {
  impl_->applyStateToScene();
  return toArray(impl_->scene.cableBounds());
}

std::array<Eigen::Vector3d, 2> CraneView3D::payloadBounds() const {
  impl_->applyStateToScene();
  return toArray(impl_->scene.payloadBounds());
}

void CraneView3D::update() {
  requestRender();
}

void CraneView3D::requestRender() {
  // Not QOpenGLWindow::update(): it paints only after QPlatformWindow's 5 ms update timer, and the
  // main window's next frame tick often lands before that timer fires, merging two frames into one
  // (measured: 35-41 3-D frames/s for 56 requests/s). A queued call renders at the next turn of the
  // event loop, once however often it was requested before.
  if (impl_->gl_window == nullptr || impl_->render_posted) return;
  impl_->render_posted = true;
  QMetaObject::invokeMethod(
      impl_->gl_window, [impl = impl_.get()] { impl->renderNow(); }, Qt::QueuedConnection);
}

QSize CraneView3D::sizeHint() const {
  return {800, 600};
}

QSize CraneView3D::minimumSizeHint() const {
  return {200, 150};
}

void CraneView3D::resetView() {
  impl_->applyStateToScene();
  impl_->goHome();
  requestRender();
}

void CraneView3D::teardownViewer() {
  if (impl_) impl_->teardownViewer();
}

}  // namespace cranelab::ui
