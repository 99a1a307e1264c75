#pragma once
// Where the moving parts of the crane are, in the world frame of the 3-D view. Pure geometry
// (Eigen only, no OSG, no Qt) so that it is checked against docs/model.md without a GL context.
//
// World frame: z up, the tower's vertical axis through the origin, the floor at z = 0, θ = 0
// pointing the jib along +x. The jib frame rotates with θ: e_r along the jib, e_t towards +θ,
// e_z up. Relative to the rail height H the trolley is at x·e_r and the payload at
// (x + L sin α)·e_r + L cos α sin β·e_t − L cos α cos β·e_z (docs/model.md).
#include <Eigen/Core>

#include "dynamics/types.h"

namespace cranelab::ui::view3d {

/// Height of the trolley rail above the floor (m): the cable's pivot, at the top of the tower.
inline constexpr double kRailHeight_m = 1.0;

struct CranePose {
  Eigen::Matrix3d jib_rotation;      ///< world <- jib frame; columns e_r, e_t, e_z
  Eigen::Vector3d trolley;           ///< the cable's pivot on the trolley (m)
  Eigen::Vector3d payload;           ///< the payload's point mass, at the cable's end (m)
  Eigen::Matrix3d payload_rotation;  ///< world <- pendulum frame; its −z runs along the cable
};

/// The pose for q = [x, θ, α, β] (m, rad) and the cable length L (m).
CranePose cranePose(const Vec4& q, double cable_length_m, double rail_height_m = kRailHeight_m);

/// The payload's rest position (α = β = 0) under the trolley target (x_d, θ_d).
Eigen::Vector3d restingPayloadPosition(double x_m, double theta_rad, double cable_length_m,
                                       double rail_height_m = kRailHeight_m);

}  // namespace cranelab::ui::view3d
