#include "fault_injector.h"

namespace cranelab::emulator {

FaultInjector::FaultInjector(double drop_fraction, double corrupt_fraction, std::uint64_t seed)
    : drop_fraction_(drop_fraction), corrupt_fraction_(corrupt_fraction), rng_(seed) {}

FrameFate FaultInjector::apply(std::span<std::uint8_t> wire_frame) {
  const double r = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
  if (r < drop_fraction_) {
    ++counts_.dropped;
    return FrameFate::kDrop;
  }
  if (r >= drop_fraction_ + corrupt_fraction_ || wire_frame.size() < 2) return FrameFate::kSend;
  std::uint8_t& byte = wire_frame[rng_() % (wire_frame.size() - 1)];
  std::uint8_t mask = 0;
  do {
    mask = static_cast<std::uint8_t>(1 + rng_() % 255);
  } while ((byte ^ mask) == 0);
  byte ^= mask;
  ++counts_.corrupted;
  return FrameFate::kCorrupt;
}

void FaultInjector::garble(std::span<std::uint8_t> bytes) {
  for (std::uint8_t& byte : bytes) byte = static_cast<std::uint8_t>(rng_());
  counts_.garbage_bytes += bytes.size();
}

}  // namespace cranelab::emulator
