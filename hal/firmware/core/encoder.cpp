#include "encoder.h"

namespace cranelab::firmware {

std::int32_t scaleCount(std::int32_t raw, const AxisScale& scale) {
  const std::int64_t num = static_cast<std::int64_t>(raw) * scale.numerator;
  const std::int64_t den = scale.denominator > 0 ? scale.denominator : 1;
  // Round half away from zero: |num| / den rounded, with the sign put back.
  const std::int64_t magnitude = ((num < 0 ? -num : num) * 2 + den) / (2 * den);
  std::int64_t counts = (num < 0 ? -magnitude : magnitude) + scale.offset;
  if (counts > INT32_MAX) counts = INT32_MAX;
  if (counts < INT32_MIN) counts = INT32_MIN;
  return static_cast<std::int32_t>(counts);
}

std::array<std::int32_t, 4> scaleCounts(const std::array<std::int32_t, 4>& raw,
                                        const EncoderScaling& scaling) {
  std::array<std::int32_t, 4> out{};
  for (std::size_t i = 0; i < 4; ++i) out[i] = scaleCount(raw[i], scaling[i]);
  return out;
}

}  // namespace cranelab::firmware
