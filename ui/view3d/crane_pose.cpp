#include "view3d/crane_pose.h"

#include <Eigen/Geometry>

namespace cranelab::ui::view3d {

namespace {

Eigen::Matrix3d jibRotation(double theta_rad) {
  return Eigen::AngleAxisd(theta_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

CranePose cranePose(const Vec4& q, double cable_length_m, double rail_height_m) {
  const double x = q[kX];
  const double alpha = q[kAlpha];
  const double beta = q[kBeta];
  CranePose pose;
  pose.jib_rotation = jibRotation(q[kTheta]);
  const Eigen::Vector3d rail(0.0, 0.0, rail_height_m);
  pose.trolley = rail + pose.jib_rotation * Eigen::Vector3d(x, 0.0, 0.0);
  // In the jib frame, the cable direction (sin α, cos α sin β, −cos α cos β) is −e_z turned
  // by −α about e_t (the in-plane swing), then by β about e_r (the out-of-plane swing).
  const Eigen::Matrix3d swing =
      Eigen::AngleAxisd(beta, Eigen::Vector3d::UnitX()).toRotationMatrix() *
      Eigen::AngleAxisd(-alpha, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.payload_rotation = pose.jib_rotation * swing;
  pose.payload = pose.trolley + pose.payload_rotation * Eigen::Vector3d(0.0, 0.0, -cable_length_m);
  return pose;
}

Eigen::Vector3d restingPayloadPosition(double x_m, double theta_rad, double cable_length_m,
                                       double rail_height_m) {
  return jibRotation(theta_rad) * Eigen::Vector3d(x_m, 0.0, 0.0) +
         Eigen::Vector3d(0.0, 0.0, rail_height_m - cable_length_m);
}

}  // namespace cranelab::ui::view3d
