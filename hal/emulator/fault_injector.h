#pragma once
// Deliberate link faults on the sensor stream, so that tests can compare the
// host's loss and corruption counters with what was injected.
#include <cstdint>
#include <random>
#include <span>

namespace cranelab::emulator {

enum class FrameFate { kSend, kDrop, kCorrupt };

struct InjectedCounts {
  std::uint64_t dropped = 0;
  std::uint64_t corrupted = 0;
  std::uint64_t garbage_bytes = 0;  ///< random bytes sent in place of frames (garble())
};

class FaultInjector {
 public:
  FaultInjector(double drop_fraction, double corrupt_fraction, std::uint64_t seed);

  /// Decides the fate of one wire frame (COBS body + 0x00 delimiter). For kCorrupt
  /// one body byte has been changed to another non-zero value, so the host sees
  /// exactly one bad frame (a new 0x00 would split it into two).
  FrameFate apply(std::span<std::uint8_t> wire_frame);
  /// Overwrites every byte (delimiter included) with a random one: what the host
  /// receives from a device whose encoding is broken, or at a wrong baud rate.
  void garble(std::span<std::uint8_t> bytes);
  const InjectedCounts& counts() const { return counts_; }

 private:
  double drop_fraction_;
  double corrupt_fraction_;
  std::mt19937_64 rng_;
  InjectedCounts counts_;
};

}  // namespace cranelab::emulator
