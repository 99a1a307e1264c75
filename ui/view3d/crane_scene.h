#pragma once
// The OpenSceneGraph scene of the crane: the static parts (floor, base, tower) built once, and
// handles on the transforms and geometries that follow the state. It needs no GL context, so it
// outlives the viewer when the widget's context is destroyed and rebuilt (re-parenting).
#include <osg/Geometry>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/Vec3d>
#include <osg/ref_ptr>

#include <Eigen/Core>

#include "view3d/crane_pose.h"
#include "view3d/payload_trail.h"

namespace cranelab::ui::view3d {

struct CameraHome {
  osg::Vec3d eye, center, up;
};

class CraneScene {
 public:
  CraneScene();

  osg::Group* root() const { return root_.get(); }
  /// The default camera: a three-quarter view of the whole crane and its working area.
  static CameraHome home();
  /// The clear colour: light, so that the crane and the trail stand out.
  static osg::Vec4 background();

  void setPose(const CranePose& pose);
  /// Shows the target marker around the payload's resting position under the trolley target.
  void setTarget(const Eigen::Vector3d& resting_payload);
  void hideTarget();
  void setTrail(const PayloadTrail& trail);

 private:
  void addStaticParts();
  void addMovingParts();
  void addTarget();
  void addTrail();

  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::MatrixTransform> slewing_;  // rotates by θ about the tower axis
  osg::ref_ptr<osg::MatrixTransform> trolley_;  // child of slewing_, moves by x along the jib
  osg::ref_ptr<osg::MatrixTransform> cable_;    // unit cable scaled to L along the pendulum
  osg::ref_ptr<osg::MatrixTransform> payload_;  // the pendulum frame at the payload
  osg::ref_ptr<osg::MatrixTransform> shadow_;   // a soft disc on the floor under the payload
  osg::ref_ptr<osg::MatrixTransform> target_floor_;
  osg::ref_ptr<osg::MatrixTransform> target_ring_;
  osg::ref_ptr<osg::Geometry> trail_;
};

}  // namespace cranelab::ui::view3d
