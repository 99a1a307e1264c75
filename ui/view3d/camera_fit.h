#pragma once
// Fitting the camera to what it must show: pure geometry (Eigen only), so it is tested without GL.
#include <span>

#include <Eigen/Core>

namespace cranelab::ui::view3d {

struct CameraFit {
  Eigen::Vector3d eye, center, up;
};

/// The closest camera that looks along `direction` (from the eye into the scene), with `up` as
/// its up direction, and shows every point of `points` inside a symmetric perspective view of
/// vertical field of view `fov_y_rad` and aspect ratio `aspect` (width / height), keeping
/// `margin` (a fraction of the half-width and the half-height) free at each edge. Its centre
/// (what the trackball orbits) is the point of the view axis nearest to `pivot`.
/// Requires at least one point, `direction` not parallel to `up`, 0 < fov_y_rad < π, aspect > 0
/// and 0 <= margin < 1.
CameraFit fitCamera(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& direction,
                    const Eigen::Vector3d& up, double fov_y_rad, double aspect, double margin,
                    const Eigen::Vector3d& pivot);

}  // namespace cranelab::ui::view3d
