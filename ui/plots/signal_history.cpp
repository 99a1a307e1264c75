#include "plots/signal_history.h"

#include <algorithm>

namespace cranelab::ui {

SignalHistory::SignalHistory(int capacity) : capacity_(std::max(1, capacity)) {}

void SignalHistory::setCapacity(int capacity) {
  capacity_ = std::max(1, capacity);
  if (size() > capacity_) head_ = static_cast<int>(t_.size()) - capacity_;
  compact();
}

void SignalHistory::append(double t, const std::array<double, kChannelCount>& values) {
  t_.push_back(t);
  for (int c = 0; c < kChannelCount; ++c) data_[c].push_back(values[c]);
  if (size() > capacity_) ++head_;
  // Erasing the front costs O(n): do it once per capacity's worth of samples, so the
  // amortised cost per sample stays O(1) and the arrays stay contiguous.
  if (head_ >= capacity_) compact();
}

void SignalHistory::clear() {
  head_ = 0;
  t_.clear();
  for (auto& d : data_) d.clear();
}

void SignalHistory::compact() {
  if (head_ == 0) return;
  t_.erase(t_.begin(), t_.begin() + head_);
  for (auto& d : data_) d.erase(d.begin(), d.begin() + head_);
  head_ = 0;
}

}  // namespace cranelab::ui
