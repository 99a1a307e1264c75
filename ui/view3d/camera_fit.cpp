#include "view3d/camera_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace cranelab::ui::view3d {

namespace {

// Along one screen axis (coordinate a of a point, its depth z along the view, the half-angle's
// tangent t), a point is inside when |a − a_eye| <= (z − z_eye)·t. For a given a_eye the eye may
// come as close as min over the points of z − |a − a_eye|/t: the lower envelope of two families
// of lines in a_eye, A − a_eye/t and B + a_eye/t. Its maximum, the closest eye, lies where the
// two meet.
struct AxisFit {
  double lateral;  // a_eye
  double depth;    // z_eye
};

AxisFit fitAxis(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& axis,
                const Eigen::Vector3d& forward, double tangent) {
  double a_min = std::numeric_limits<double>::infinity();
  double b_min = a_min;
  for (const Eigen::Vector3d& p : points) {
    const double a = p.dot(axis), z = p.dot(forward);
    a_min = std::min(a_min, z + a / tangent);
    b_min = std::min(b_min, z - a / tangent);
  }
  return {tangent * (a_min - b_min) / 2.0, (a_min + b_min) / 2.0};
}

}  // namespace

CameraFit fitCamera(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& direction,
                    const Eigen::Vector3d& up, double fov_y_rad, double aspect, double margin,
                    const Eigen::Vector3d& pivot) {
  const Eigen::Vector3d forward = direction.normalized();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  const Eigen::Vector3d screen_up = right.cross(forward);
  const double tan_y = std::tan(fov_y_rad / 2.0) * (1.0 - margin);
  const double tan_x = std::tan(fov_y_rad / 2.0) * aspect * (1.0 - margin);
  const AxisFit horizontal = fitAxis(points, right, forward, tan_x);
  const AxisFit vertical = fitAxis(points, screen_up, forward, tan_y);
  // The tighter axis sets the distance; the other keeps its centring and has room to spare
  // (moving the eye back only widens the view).
  const double depth = std::min(horizontal.depth, vertical.depth);
  CameraFit fit;
  fit.eye = horizontal.lateral * right + vertical.lateral * screen_up + depth * forward;
  fit.center = fit.eye + forward * (pivot - fit.eye).dot(forward);
  fit.up = screen_up;
  return fit;
}

}  // namespace cranelab::ui::view3d
