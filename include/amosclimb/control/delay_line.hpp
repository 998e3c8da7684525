#pragma once
// the delay line: a ring buffer of signal vectors; tap k returns the vector k steps old.
#include <array>
#include <vector>

namespace amosclimb {

template <int N>
class DelayLine {
 public:
  using Sample = std::array<double, N>;
  DelayLine(int max_delay, const Sample& initial)
      : buffer_(static_cast<size_t>(max_delay + 1), initial) {}
  void push(const Sample& s) {
    head_ = (head_ + 1) % buffer_.size();
    buffer_[head_] = s;
  }
  const Sample& tap(int delay) const {
    const size_t n = buffer_.size();
    return buffer_[(head_ + n - static_cast<size_t>(delay) % n) % n];
  }

 private:
  std::vector<Sample> buffer_;
  size_t head_ = 0;
};

}  // namespace amosclimb
