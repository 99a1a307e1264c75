#include "wakeup_event.h"

#include <sys/eventfd.h>
#include <unistd.h>

#include <cstdint>

namespace cranelab {

WakeupEvent::WakeupEvent() : fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {}

WakeupEvent::~WakeupEvent() {
  if (fd_ >= 0) ::close(fd_);
}

void WakeupEvent::signal() {
  if (pending_.exchange(true, std::memory_order_acq_rel)) return;
  const std::uint64_t one = 1;
  // Cannot block (EFD_NONBLOCK) and cannot fill up (the counter saturates at 2^64-2).
  [[maybe_unused]] const ssize_t n = ::write(fd_, &one, sizeof one);
}

void WakeupEvent::clear() {
  std::uint64_t value = 0;
  [[maybe_unused]] const ssize_t n = ::read(fd_, &value, sizeof value);
  pending_.store(false, std::memory_order_release);
}

}  // namespace cranelab
