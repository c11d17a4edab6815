// The cancellation flag of the calling thread (see shapequery/cancel.hpp) and
// the polls that long loops make on it.
#pragma once

#include <atomic>

#include "shapequery/cancel.hpp"

namespace shapequery::detail {

/// The flag of this thread's innermost CancelScope, or null. parallel_for
/// copies it into its workers.
SHAPEQUERY_EXPORT const std::atomic<bool>*& cancel_flag() noexcept;

/// Throws Cancelled when the calling thread's flag is raised. Costs a TLS read
/// and a relaxed load: call it every few thousand cheap iterations, or use
/// CancelPoll inside hot loops.
inline void check_cancelled() {
  const std::atomic<bool>* flag = cancel_flag();
  if (flag != nullptr && flag->load(std::memory_order_relaxed)) throw Cancelled();
}

/// The flag read once, for polling in a loop: poll() is one relaxed load, and
/// every(i) polls on every `Stride`-th i only.
class CancelPoll {
 public:
  CancelPoll() noexcept : flag_(cancel_flag()) {}
  void poll() const {
    if (flag_ != nullptr && flag_->load(std::memory_order_relaxed)) throw Cancelled();
  }
  template <unsigned Stride = 1024, class Int>
  void every(Int i) const {
    if ((static_cast<unsigned long long>(i) % Stride) == 0) poll();
  }

 private:
  const std::atomic<bool>* flag_;
};

}  // namespace shapequery::detail
