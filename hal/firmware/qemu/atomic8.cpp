// The 8-byte atomics libatomic would provide (the Cortex-M4 has no LDREXD/STREXD; the
// toolchain ships no libatomic): core/sim/simulated_crane.h keeps its pending payload
// pushes in std::atomic<double>. Single core: interrupts off is atomic.
#include <cstdint>
#include <cstring>

#include "registers.h"

extern "C" {
std::uint64_t __atomic_load_8(const volatile void* p, int) {
  cranelab::firmware::stm32f4::CriticalSection lock;
  return *static_cast<const volatile std::uint64_t*>(p);
}
void __atomic_store_8(volatile void* p, std::uint64_t v, int) {
  cranelab::firmware::stm32f4::CriticalSection lock;
  *static_cast<volatile std::uint64_t*>(p) = v;
}
std::uint64_t __atomic_exchange_8(volatile void* p, std::uint64_t v, int) {
  cranelab::firmware::stm32f4::CriticalSection lock;
  const std::uint64_t old = *static_cast<volatile std::uint64_t*>(p);
  *static_cast<volatile std::uint64_t*>(p) = v;
  return old;
}
bool __atomic_compare_exchange_8(volatile void* p, void* expected, std::uint64_t desired, bool, int,
                                 int) {
  cranelab::firmware::stm32f4::CriticalSection lock;
  auto* target = static_cast<volatile std::uint64_t*>(p);
  std::uint64_t want;
  std::memcpy(&want, expected, sizeof want);
  if (*target == want) {
    *target = desired;
    return true;
  }
  const std::uint64_t now = *target;
  std::memcpy(expected, &now, sizeof now);
  return false;
}
}
