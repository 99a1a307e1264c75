#pragma once
// The few POSIX timing calls the loop needs, on CLOCK_MONOTONIC (never stepped
// by NTP or the user, unlike the wall clock).
#include <cstdint>

namespace cranelab {

/// Nanoseconds on the monotonic clock.
std::int64_t monotonicNowNs();
/// Sleeps until the absolute monotonic time deadline_ns (clock_nanosleep with
/// TIMER_ABSTIME: a late wake-up does not shift later deadlines). Resumes after signals.
void sleepUntilNs(std::int64_t deadline_ns);
/// CPU time the calling thread has used, in seconds.
double threadCpuSeconds();
/// Tries to run the calling thread under SCHED_FIFO at `priority` (1..99); false when
/// not permitted (no CAP_SYS_NICE / RLIMIT_RTPRIO) or out of range.
bool trySetRealtimePriority(int priority);

}  // namespace cranelab
