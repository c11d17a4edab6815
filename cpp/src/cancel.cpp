#include "shapequery/cancel.hpp"

#include "detail/cancel.hpp"

namespace shapequery {

Cancelled::Cancelled() : Error("the query was cancelled") {}
Cancelled::~Cancelled() = default;

CancelScope::CancelScope(const std::atomic<bool>& flag) noexcept
    : previous_(detail::cancel_flag()) {
  detail::cancel_flag() = &flag;
}

CancelScope::~CancelScope() { detail::cancel_flag() = previous_; }

namespace detail {

const std::atomic<bool>*& cancel_flag() noexcept {
  thread_local const std::atomic<bool>* flag = nullptr;
  return flag;
}

}  // namespace detail
}  // namespace shapequery
