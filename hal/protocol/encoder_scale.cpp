#include "encoder_scale.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cranelab::protocol {

std::array<double, 4> EncoderScale::countsPerUnit() const {
  constexpr double kRev = 2.0 * std::numbers::pi;
  return {x_counts_per_m, theta_counts_per_rev / kRev, alpha_counts_per_rev / kRev,
          beta_counts_per_rev / kRev};
}

std::array<double, 4> EncoderScale::countSize() const {
  const std::array<double, 4> k = countsPerUnit();
  return {1.0 / k[0], 1.0 / k[1], 1.0 / k[2], 1.0 / k[3]};
}

std::array<double, 4> EncoderScale::toSi(const std::array<std::int32_t, 4>& counts) const {
  const std::array<double, 4> k = countsPerUnit();
  std::array<double, 4> si{};
  for (std::size_t i = 0; i < 4; ++i) si[i] = static_cast<double>(counts[i]) / k[i];
  return si;
}

std::array<std::int32_t, 4> EncoderScale::toCounts(const std::array<double, 4>& si) const {
  constexpr double kMin = std::numeric_limits<std::int32_t>::min();
  constexpr double kMax = std::numeric_limits<std::int32_t>::max();
  const std::array<double, 4> k = countsPerUnit();
  std::array<std::int32_t, 4> counts{};
  for (std::size_t i = 0; i < 4; ++i) {
    const double c = std::round(si[i] * k[i]);
    // NaN reads as 0: a broken sensor must not look like a limit position.
    counts[i] = std::isnan(c) ? 0 : static_cast<std::int32_t>(std::clamp(c, kMin, kMax));
  }
  return counts;
}

}  // namespace cranelab::protocol
