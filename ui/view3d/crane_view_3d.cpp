#include "view3d/crane_view_3d.h"

#include <algorithm>
#include <cmath>

#include <QCoreApplication>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWheelEvent>
#include <QtGlobal>

#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

#include "view3d/crane_pose.h"
#include "view3d/crane_scene.h"
#include "view3d/frame_rate_counter.h"
#include "view3d/payload_trail.h"

namespace cranelab::ui {

namespace {

constexpr double kFieldOfView_deg = 30.0;
constexpr double kDefaultCableLength_m = 0.5;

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
  const view3d::CameraHome home = view3d::CraneScene::home();
  manipulator->setHomePosition(home.eye, home.center, home.up, false);
  // A lab tool should stay where the user left it: no spinning on after a quick drag.
  manipulator->setAllowThrow(false);
  return manipulator;
}

}  // namespace

struct CraneView3D::Impl {
  view3d::CraneScene scene;  // needs no context: it survives the viewer
  // Kept across GL contexts too, so that re-parenting the widget keeps the user's camera.
  osg::ref_ptr<osgGA::TrackballManipulator> manipulator = makeManipulator();
  osg::ref_ptr<osgViewer::Viewer> viewer;
  osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window;
  bool manipulator_homed = false;

  Vec4 q = Vec4::Zero();
  double cable_length_m = kDefaultCableLength_m;
  bool has_target = false;
  double target_x_m = 0.0;
  double target_theta_rad = 0.0;
  view3d::PayloadTrail trail;
  bool scene_dirty = true;

  // Samples of the framebuffer Qt gave us, asked for again when Qt re-creates the context
  // (see CraneView3D::event).
  int framebuffer_samples = 0;

  QTimer timer;
  int frame_rate_hz = 0;
  view3d::FrameRateCounter frames;

  void createViewer(int width_px, int height_px);
  void resize(int width_px, int height_px);
  void setProjection(int width_px, int height_px);
  void applyStateToScene();
  osgGA::EventQueue* eventQueue() const { return window ? window->getEventQueue() : nullptr; }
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
  // Home the camera only the first time; later viewers inherit the user's view.
  viewer->setCameraManipulator(manipulator, !manipulator_homed);
  manipulator_homed = true;
  viewer->realize();
}

void CraneView3D::Impl::setProjection(int width_px, int height_px) {
  osg::Camera* camera = viewer->getCamera();
  camera->setViewport(0, 0, width_px, height_px);
  const double aspect = static_cast<double>(width_px) / std::max(1, height_px);
  camera->setProjectionMatrixAsPerspective(kFieldOfView_deg, aspect, 0.05, 50.0);
}

void CraneView3D::Impl::resize(int width_px, int height_px) {
  if (!viewer) return;
  window->resized(0, 0, width_px, height_px);
  window->getEventQueue()->windowResize(0, 0, width_px, height_px);
  setProjection(width_px, height_px);
}

void CraneView3D::Impl::applyStateToScene() {
  if (!scene_dirty) return;
  scene.setPose(view3d::cranePose(q, cable_length_m));
  if (has_target) {
    scene.setTarget(view3d::restingPayloadPosition(target_x_m, target_theta_rad, cable_length_m));
  } else {
    scene.hideTarget();
  }
  scene.setTrail(trail);
  scene_dirty = false;
}

CraneView3D::CraneView3D(QWidget* parent) : QOpenGLWidget(parent), impl_(new Impl) {
  impl_->timer.setTimerType(Qt::PreciseTimer);
  connect(&impl_->timer, &QTimer::timeout, this, qOverload<>(&QWidget::update));
  setFrameRate(60);
}

CraneView3D::~CraneView3D() {
  teardownViewer();
  // ~QOpenGLWidget destroys the context after impl_ is gone: the slot must not run then.
  if (context() != nullptr) disconnect(context(), nullptr, this, nullptr);
}

void CraneView3D::installDefaultSurfaceFormat(int samples) {
  if (QCoreApplication::instance() != nullptr) {
    qWarning("CraneView3D::installDefaultSurfaceFormat: call it before the QApplication exists");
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

void CraneView3D::setTarget(double x_d_m, double theta_d_rad) {
  if (!std::isfinite(x_d_m) || !std::isfinite(theta_d_rad)) return;
  impl_->has_target = true;
  impl_->target_x_m = x_d_m;
  impl_->target_theta_rad = theta_d_rad;
  impl_->scene_dirty = true;
}

void CraneView3D::clearTarget() {
  impl_->has_target = false;
  impl_->scene_dirty = true;
}

void CraneView3D::setCableLength(double L_m) {
  if (!(L_m > 0.0) || !std::isfinite(L_m)) return;
  impl_->cable_length_m = L_m;
  impl_->scene_dirty = true;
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

QSize CraneView3D::sizeHint() const {
  return {800, 600};
}

QSize CraneView3D::minimumSizeHint() const {
  return {200, 150};
}

void CraneView3D::resetView() {
  impl_->manipulator->home(0.0);
  update();
}

void CraneView3D::initializeGL() {
  const double ratio = devicePixelRatioF();
  impl_->createViewer(qRound(width() * ratio), qRound(height() * ratio));
  // Re-parenting destroys the context and calls initializeGL again with a new one: release the
  // GL objects while the old context still exists, then rebuild the viewer here.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &CraneView3D::teardownViewer,
          Qt::DirectConnection);
}

void CraneView3D::resizeGL(int w, int h) {
  const double ratio = devicePixelRatioF();
  impl_->resize(qRound(w * ratio), qRound(h * ratio));
  // Qt has just (re)created and bound the widget's framebuffer.
  GLint samples = 0;
  context()->functions()->glGetIntegerv(GL_SAMPLES, &samples);
  impl_->framebuffer_samples = samples;
}

void CraneView3D::paintGL() {
  if (!impl_->viewer) return;
  impl_->applyStateToScene();
  // QOpenGLWidget renders into its own FBO, whose id can change (resize, multisampling).
  impl_->window->setDefaultFboId(defaultFramebufferObject());
  impl_->viewer->frame();
  impl_->frames.addFrame(view3d::FrameRateCounter::Clock::now());
}

void CraneView3D::teardownViewer() {
  if (!impl_ || !impl_->viewer) return;
  makeCurrent();
  // close() deletes the scene's GL objects in this context (the embedded window's makeCurrent is
  // a no-op, hence makeCurrent above), so a later context can reuse the scene.
  impl_->window->close();
  impl_->viewer = nullptr;
  impl_->window = nullptr;
  doneCurrent();
}

bool CraneView3D::event(QEvent* event) {
  const bool result = QOpenGLWidget::event(event);
  // Qt 6.4 clears the sample count of the requested format when it creates the context, so the
  // context it re-creates after re-parenting would render without multisampling. When the
  // window change left the view uninitialized (it is hidden until shown again), ask again.
  if (event->type() == QEvent::WindowChangeInternal && !isValid() &&
      impl_->framebuffer_samples > 0) {
    QSurfaceFormat requested = format();
    requested.setSamples(impl_->framebuffer_samples);
    setFormat(requested);
  }
  return result;
}

void CraneView3D::mousePressEvent(QMouseEvent* event) {
  const QPointF p = event->position() * devicePixelRatioF();
  if (auto* queue = impl_->eventQueue()) {
    queue->mouseButtonPress(static_cast<float>(p.x()), static_cast<float>(p.y()),
                            osgButton(event->button()));
  }
}

void CraneView3D::mouseReleaseEvent(QMouseEvent* event) {
  const QPointF p = event->position() * devicePixelRatioF();
  if (auto* queue = impl_->eventQueue()) {
    queue->mouseButtonRelease(static_cast<float>(p.x()), static_cast<float>(p.y()),
                              osgButton(event->button()));
  }
}

void CraneView3D::mouseMoveEvent(QMouseEvent* event) {
  const QPointF p = event->position() * devicePixelRatioF();
  if (auto* queue = impl_->eventQueue()) {
    queue->mouseMotion(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
}

void CraneView3D::wheelEvent(QWheelEvent* event) {
  const int delta = event->angleDelta().y();
  auto* queue = impl_->eventQueue();
  if (queue == nullptr || delta == 0) return;
  queue->mouseScroll(delta > 0 ? osgGA::GUIEventAdapter::SCROLL_UP
                               : osgGA::GUIEventAdapter::SCROLL_DOWN);
}

}  // namespace cranelab::ui
