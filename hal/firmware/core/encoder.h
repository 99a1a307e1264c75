#pragma once
// Encoder counts of a board -> the protocol's counts (docs/serial-protocol.md 5,
// hal/protocol/encoder_scale.h): 100 000 per metre of x, 16 384 per revolution of theta,
// 4 096 per revolution of alpha and beta, 0 at the model's origin. Integer arithmetic only
// (the Cortex-M4's FPU has no double).
#include <array>
#include <cstdint>

namespace cranelab::firmware {

/// protocol = offset + round(raw * numerator / denominator), ties away from zero (as C's
/// round(), the protocol's rule), saturated to the i32 range. The offset references the
/// axis: the protocol count at raw count 0 (e.g. the home position's count).
struct AxisScale {
  std::int32_t numerator = 1;
  std::int32_t denominator = 1;  ///< > 0
  std::int32_t offset = 0;
};

using EncoderScaling = std::array<AxisScale, 4>;

std::int32_t scaleCount(std::int32_t raw, const AxisScale& scale);
std::array<std::int32_t, 4> scaleCounts(const std::array<std::int32_t, 4>& raw,
                                        const EncoderScaling& scaling);

/// A 16-bit timer in encoder mode (STM32 TIM3/TIM4) extended to 32 bits: update() must be
/// called at least once per 32 767 counts of travel (at 1 kHz: up to 32 M counts/s).
class EncoderExtender16 {
 public:
  explicit EncoderExtender16(std::uint16_t raw_now = 0) : last_(raw_now) {}
  std::int32_t update(std::uint16_t raw) {
    const auto delta = static_cast<std::int16_t>(static_cast<std::uint16_t>(raw - last_));
    last_ = raw;
    value_ = static_cast<std::int32_t>(static_cast<std::uint32_t>(value_) +
                                       static_cast<std::uint32_t>(std::int32_t{delta}));
    return value_;
  }
  std::int32_t value() const { return value_; }

 private:
  std::uint16_t last_;
  std::int32_t value_ = 0;
};

}  // namespace cranelab::firmware
