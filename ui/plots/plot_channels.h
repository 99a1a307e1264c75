#pragma once
// The signals the live plots keep, and what each one is: its SI name and unit (CSV
// header), and whether it is a measurement. Only measurements go stale when the sensor
// link is lost; set-points and the controller's outputs are known whatever the link does.
#include <array>

namespace cranelab::ui {

enum class Channel : int {
  kX,
  kXd,
  kTheta,
  kThetad,
  kAlpha,
  kBeta,
  kFx,
  kFtheta,
  kUx,
  kUtheta,
  kCount
};
constexpr int kChannelCount = static_cast<int>(Channel::kCount);

struct ChannelInfo {
  const char* csv_name;  ///< header of the CSV export: name and SI unit
  bool measured;         ///< held, not measured, while the sample is not fresh
};

inline constexpr std::array<ChannelInfo, kChannelCount> kChannelInfo{{
    {"x_m", true},
    {"x_d_m", false},
    {"theta_rad", true},
    {"theta_d_rad", false},
    {"alpha_rad", true},
    {"beta_rad", true},
    {"F_x_N", false},
    {"F_theta_Nm", false},
    {"U_x_duty", false},
    {"U_theta_duty", false},
}};

constexpr const ChannelInfo& channelInfo(Channel c) {
  return kChannelInfo[static_cast<int>(c)];
}

}  // namespace cranelab::ui
