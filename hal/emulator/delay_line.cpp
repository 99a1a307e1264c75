#include "delay_line.h"

namespace cranelab::emulator {

void DelayLine::push(std::uint64_t now_us, const std::uint8_t* bytes, std::size_t n) {
  queue_.push_back({now_us + delay_us_, std::vector<std::uint8_t>(bytes, bytes + n)});
}

void DelayLine::popDue(std::uint64_t now_us, std::vector<std::uint8_t>* out) {
  while (!queue_.empty() && queue_.front().due_us <= now_us) {
    out->insert(out->end(), queue_.front().bytes.begin(), queue_.front().bytes.end());
    queue_.pop_front();
  }
}

}  // namespace cranelab::emulator
