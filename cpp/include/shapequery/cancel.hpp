// Stopping a running query from another thread (the Python binding does it on Ctrl-C).
#pragma once

#include <atomic>

#include "shapequery/error.hpp"
#include "shapequery/export.hpp"

namespace shapequery {

/// Thrown by a query whose cancellation flag was raised while it ran. The query
/// has freed what it allocated and joined the threads it started.
class SHAPEQUERY_EXPORT Cancelled : public Error {
 public:
  Cancelled();
  ~Cancelled() override;
};

/// While a CancelScope lives, the queries called on its thread (and the worker
/// threads they start) check `flag` between small slices of their work and
/// throw Cancelled soon after it becomes true (milliseconds, not seconds).
/// Scopes nest: the inner flag rules until it ends. The flag must outlive the scope.
///
///     std::atomic<bool> stop{false};   // another thread sets it to true
///     shapequery::CancelScope scope(stop);
///     auto t = shapequery::delaunay(points);   // may throw shapequery::Cancelled
class SHAPEQUERY_EXPORT CancelScope {
 public:
  explicit CancelScope(const std::atomic<bool>& flag) noexcept;
  ~CancelScope();
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;

 private:
  const std::atomic<bool>* previous_;
};

}  // namespace shapequery
