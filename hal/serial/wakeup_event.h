#pragma once
// Wakes the port thread from the control loop without a lock or an allocation:
// a queued Qt invocation would allocate an event and take the receiver thread's
// event-queue mutex on every command. Here the loop writes 8 bytes to a
// non-blocking eventfd, which the port thread watches with a QSocketNotifier, and
// an atomic flag coalesces wake-ups the port thread has not handled yet.
#include <atomic>

namespace cranelab {

class WakeupEvent {
 public:
  WakeupEvent();
  ~WakeupEvent();
  WakeupEvent(const WakeupEvent&) = delete;
  WakeupEvent& operator=(const WakeupEvent&) = delete;

  bool valid() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  /// Any thread, never blocks: makes fd() readable unless a wake-up is pending.
  void signal();
  /// Port thread: clears the event. Call before looking for work, so that work
  /// queued after this call signals again.
  void clear();

 private:
  int fd_ = -1;
  std::atomic<bool> pending_{false};
};

}  // namespace cranelab
