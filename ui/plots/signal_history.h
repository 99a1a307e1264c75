#pragma once
// Rolling history of the plotted signals: fixed capacity, oldest samples dropped,
// stored contiguously (time and each channel) so the decimator reads plain arrays.
// GUI thread only.
#include <array>
#include <vector>

namespace cranelab::ui {

enum class Channel : int {
  kX,
  kXd,
  kTheta,
  kThetad,
  kAlpha,
  kBeta,
  kFx,
  kFtheta,
  kUx,
  kUtheta,
  kCount
};
constexpr int kChannelCount = static_cast<int>(Channel::kCount);

class SignalHistory {
 public:
  explicit SignalHistory(int capacity = 120000);
  void setCapacity(int capacity);  ///< keeps the newest samples that fit
  void append(double t, const std::array<double, kChannelCount>& values);
  void clear();

  int size() const { return static_cast<int>(t_.size()) - head_; }
  const double* time() const { return t_.data() + head_; }
  const double* channel(Channel c) const { return data_[static_cast<int>(c)].data() + head_; }
  double latestTime() const { return size() ? t_.back() : 0.0; }

 private:
  void compact();
  int capacity_;
  int head_ = 0;  ///< index of the oldest live sample; compacted lazily
  std::vector<double> t_;
  std::array<std::vector<double>, kChannelCount> data_;
};

}  // namespace cranelab::ui
