#pragma once
// The OpenSceneGraph scene of the crane: the static parts (floor, base, tower) built once, and
// handles on the transforms and geometries that follow the state. It needs no GL context, so it
// outlives the viewer when the widget's context is destroyed and rebuilt (re-parenting).
#include <vector>

#include <osg/BoundingBox>
#include <osg/Camera>
#include <osg/Geometry>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/Vec3d>
#include <osg/ref_ptr>

#include <Eigen/Core>

#include "view3d/crane_pose.h"
#include "view3d/payload_trail.h"

namespace cranelab::ui::view3d {

class CraneScene {
 public:
  /// Built hanging straight down on a cable of `cable_length_m` (the parameter set's L); every
  /// later pose brings its own length (CranePose).
  explicit CraneScene(double cable_length_m);

  osg::Group* root() const { return root_.get(); }
  /// The direction the default camera looks in (a three-quarter view from the −y side, ~30°
  /// down) and its up direction; the distance comes from fitting framingPoints().
  static osg::Vec3d homeViewDirection();
  static osg::Vec3d homeUp();
  /// What the default camera orbits: the tower axis at about half the crane's height.
  static osg::Vec3d homePivot();
  /// The clear colour: light, so that the crane and the trail stand out.
  static osg::Vec4 background();

  void setPose(const CranePose& pose);
  /// Shows the target marker around the payload's resting position under the trolley target.
  void setTarget(const Eigen::Vector3d& resting_payload);
  void hideTarget();
  void setTrail(const PayloadTrail& trail);
  /// Stale: the crane (and its trail) drawn grey and translucent, with a "NO SIGNAL" banner.
  void setStale(bool stale);
  bool stale() const { return stale_; }
  /// The payload's drawn size, as a factor on its length (1 = nominal).
  void setPayloadSize(double linear_scale);
  /// The ghost crane (docs/gui.md 3): the jib, trolley, cable and payload drawn again at
  /// `pose`, translucent orange, after the crane and without writing depth, so the crane
  /// shows through it. Hidden until set; hideGhost() hides it again.
  void setGhostPose(const CranePose& pose);
  void hideGhost();
  bool ghostShown() const;
  /// Bounds of the ghost's payload as drawn now (invalid while hidden), for tests.
  osg::BoundingBox ghostPayloadBounds() const;
  /// The viewport in pixels, for the banner's screen-space camera.
  void setViewportSize(int width_px, int height_px);

  /// Points the default camera must show (world frame, m): the corners of the crane's bounds
  /// at every θ (5° steps), the hook hanging at its lowest anywhere along the jib on a cable
  /// of `cable_length_m`, and the corners of the target marker when it is shown.
  std::vector<Eigen::Vector3d> framingPoints(double cable_length_m) const;
  /// Bounds of what is drawn now (world frame; labels excluded): the crane and the target
  /// marker (invalid while hidden).
  osg::BoundingBox craneBounds() const;
  osg::BoundingBox targetBounds() const;
  /// Bounds of the cable and of the payload as drawn now (world frame), for tests and tools.
  osg::BoundingBox cableBounds() const;
  osg::BoundingBox payloadBounds() const;

 private:
  void addStaticParts();
  void addMovingParts();
  void addTarget();
  void addTrail();
  void addLabels();
  void addBanner();
  void addGhost();
  void measureRigidParts();

  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::Group> crane_;              // every part of the crane (greyed when stale)
  osg::ref_ptr<osg::Group> structure_;          // base, mast, slewing ring (static)
  osg::ref_ptr<osg::Group> jib_;                // the jib assembly, in the jib frame
  osg::ref_ptr<osg::MatrixTransform> slewing_;  // rotates by θ about the tower axis
  osg::ref_ptr<osg::MatrixTransform> trolley_;  // child of slewing_, moves by x along the jib
  osg::ref_ptr<osg::MatrixTransform> cable_;    // unit cable scaled to L along the pendulum
  osg::ref_ptr<osg::MatrixTransform> payload_;  // the pendulum frame at the payload
  osg::ref_ptr<osg::MatrixTransform> shadow_;   // a soft disc on the floor under the payload
  osg::ref_ptr<osg::MatrixTransform> target_floor_;
  osg::ref_ptr<osg::MatrixTransform> target_ring_;
  osg::ref_ptr<osg::Geometry> trail_;
  osg::ref_ptr<osg::StateSet> stale_state_;
  // The ghost: transforms of its own over the crane's shared geometry.
  osg::ref_ptr<osg::Group> ghost_;
  osg::ref_ptr<osg::MatrixTransform> ghost_slewing_, ghost_trolley_, ghost_cable_, ghost_payload_;
  osg::ref_ptr<osg::Camera> banner_camera_;
  osg::ref_ptr<osg::MatrixTransform> banner_;
  double banner_width_px_ = 0.0;  ///< the banner text at scale 1

  CranePose pose_;
  bool stale_ = false;
  double payload_size_ = 1.0;
  osg::BoundingBox structure_box_;  // world frame
  osg::BoundingBox jib_box_;        // jib frame: jib assembly and the trolley anywhere on it
};

}  // namespace cranelab::ui::view3d
