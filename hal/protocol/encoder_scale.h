#pragma once
// Encoder resolution of protocol version 1: how SensorDataFrame::counts map to SI
// units. The scale is part of the protocol (docs/serial-protocol.md, "Encoder
// scaling"), not a setting: a device with other encoders must convert to these
// counts or the protocol version must change. Defined here and nowhere else.
#include <array>
#include <cstdint>

namespace cranelab::protocol {

struct EncoderScale {
  double x_counts_per_m = 100000.0;       ///< trolley: 10 um per count
  double theta_counts_per_rev = 16384.0;  ///< jib slew, at the jib axis (0.38 mrad per count)
  double alpha_counts_per_rev = 4096.0;   ///< swing angle alpha (1.53 mrad per count)
  double beta_counts_per_rev = 4096.0;    ///< swing angle beta (1.53 mrad per count)

  /// Counts [x, theta, alpha, beta] to [m, rad, rad, rad].
  std::array<double, 4> toSi(const std::array<std::int32_t, 4>& counts) const;
  /// [m, rad, rad, rad] to the nearest counts (ties away from zero, as std::round), saturated
  /// to the i32 range; NaN to 0. Angles are not wrapped: theta is multi-turn.
  std::array<std::int32_t, 4> toCounts(const std::array<double, 4>& si) const;
  /// One count of each axis in [m, rad, rad, rad].
  std::array<double, 4> countSize() const;

 private:
  std::array<double, 4> countsPerUnit() const;
};

inline constexpr EncoderScale kEncoderScaleV1{};

}  // namespace cranelab::protocol
