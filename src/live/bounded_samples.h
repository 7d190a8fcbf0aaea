// Samples of a session of any length in bounded memory, for its quantiles and the
// --stats file. Every sample is kept until `cap` are held; then every other one held is
// dropped and from then on only every 2nd sample is kept, then every 4th, and so on:
// the kept ones are always the samples whose index (0-based, in arrival order) is a
// multiple of stride(), a systematic subsample, so their quantiles estimate the whole
// session's. count(), max() and last() stay exact. Memory: at most cap values (the
// vector grows to cap, and thinning does not allocate).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sticky::live {

// The live session's caps: every physics step's lateness for about 35 min at 500 Hz
// (4 MB), every latency sample for about 18 min at 60 presents a second.
constexpr std::size_t kLatenessSamples = std::size_t{1} << 20;
constexpr std::size_t kLatencySamples = std::size_t{1} << 16;

template <class T>
class BoundedSamples {
 public:
  // cap: the most values held (rounded up to an even number, at least 2).
  explicit BoundedSamples(std::size_t cap) : cap_(std::max<std::size_t>(2, cap + cap % 2)) {}

  void push(T x) {
    const std::uint64_t i = count_++;
    max_ = i == 0 ? x : std::max(max_, x);
    last_ = x;
    if (i % stride_ != 0) return;
    if (kept_.size() == cap_) {  // thin: keep positions 0, 2, 4, ... (indices 0, 2s, 4s, ...)
      for (std::size_t k = 0; 2 * k < kept_.size(); ++k) kept_[k] = kept_[2 * k];
      kept_.resize(cap_ / 2);
      stride_ *= 2;
      if (i % stride_ != 0) return;
    }
    kept_.push_back(x);
  }

  const std::vector<T>& values() const { return kept_; }  // the kept samples, in order
  std::uint64_t count() const { return count_; }          // every sample pushed
  std::uint64_t stride() const { return stride_; }        // kept: every stride()-th
  bool empty() const { return count_ == 0; }
  T max() const { return max_; }    // the largest sample (valid when !empty())
  T last() const { return last_; }  // the latest sample (valid when !empty())

 private:
  std::size_t cap_;
  std::vector<T> kept_;
  std::uint64_t count_ = 0, stride_ = 1;
  T max_{}, last_{};
};

}  // namespace sticky::live
