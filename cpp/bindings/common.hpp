// Conversions shared by the bindings: numpy arrays in (no cast: the Python layer
// canonicalises) as views when no one can write them during the call and as copies
// otherwise (Snapshot), owning results out without a copy: a result record becomes a
// Python object of its bound class (records.cpp), whose array properties are read-only
// numpy views of the record's own storage.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <exception>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "shapequery/cancel.hpp"
#include "shapequery/error.hpp"
#include "shapequery/points.hpp"
#include "shapequery/types.hpp"

namespace shapequery::bindings {

namespace py = pybind11;

/// C-contiguous arrays of exactly this dtype; with .noconvert() anything else is a TypeError.
template <class T>
using CArray = py::array_t<T, py::array::c_style>;

/// Moves an owning vector to the heap and gives numpy a capsule as the array's base.
template <class T>
py::array_t<T> to_numpy(std::vector<T>&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule base(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(std::move(shape), owned->data(), base);
}

template <class T>
py::array_t<T> to_numpy(std::vector<T>&& values) {
  const auto n = static_cast<py::ssize_t>(values.size());
  return to_numpy(std::move(values), {n});
}

template <class T, int Cols>
py::array_t<T> to_numpy(Matrix<T, Cols>&& matrix) {
  const auto rows = static_cast<py::ssize_t>(matrix.rows);
  return to_numpy(std::move(matrix.data), {rows, static_cast<py::ssize_t>(Cols)});
}

/// The name of the capsules that own memory no one can write: the storage of a
/// result record (handed out only as read-only views) or a copy made by freeze().
inline constexpr const char* frozen_owner = "shapequery.frozen";

/// True when no one can write `array`'s memory while the core reads it: a read-only
/// array over a bytes object or a frozen capsule. An ndarray that owns its memory does
/// not count, read-only or not: anyone can set its flag back, and views of it taken
/// before stay writeable.
inline bool is_frozen(const py::array& array) {
  if (array.writeable()) return false;
  py::object base = array.base();
  while (base && py::isinstance<py::array>(base)) {  // a view of a view: find the owner
    const auto owner = py::reinterpret_borrow<py::array>(base);
    if (owner.owndata()) return false;
    base = owner.base();
  }
  return base && (PyBytes_CheckExact(base.ptr()) || PyCapsule_IsValid(base.ptr(), frozen_owner));
}

/// The memory one core call reads: every array argument itself when it is frozen, else
/// a copy taken here, with the GIL held. Another thread that writes the caller's arrays
/// during the call changes nothing the core sees, so a check the core makes in one pass
/// holds for all its later passes.
class Snapshot {
 public:
  template <class T>
  const T* operator()(const CArray<T>& array) {
    const auto n = static_cast<std::size_t>(array.size());
    if (n == 0 || is_frozen(array)) return array.data();
    std::shared_ptr<T[]> copy(new T[n]);
    std::memcpy(copy.get(), array.data(), n * sizeof(T));
    copies_.push_back(copy);
    return copy.get();
  }

 private:
  std::vector<std::shared_ptr<const void>> copies_;
};

/// A read-only numpy array over `data` without a copy; its base, a frozen capsule,
/// keeps `owner` (the Python object that holds the record) alive as long as the array.
template <class T>
py::array_t<T> view_of(const py::handle& owner, const T* data, std::vector<py::ssize_t> shape) {
  auto* keep = new py::object(py::reinterpret_borrow<py::object>(owner));
  py::capsule base(keep, frozen_owner, [](void* p) { delete static_cast<py::object*>(p); });
  py::array_t<T> view(std::move(shape), data, base);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

// pybind11's classes are hidden; a class derived from one must be too.
#if defined(__GNUC__) || defined(__clang__)
#define SHAPEQUERY_HIDDEN __attribute__((visibility("hidden")))
#else
#define SHAPEQUERY_HIDDEN
#endif

/// py::class_ for a result record: every field read-only, arrays as views.
template <class Record>
class SHAPEQUERY_HIDDEN RecordClass : public py::class_<Record> {
 public:
  RecordClass(py::handle scope, const char* name) : py::class_<Record>(scope, name) {}

  /// A scalar, or a nested record (kept alive by and keeping alive its parent).
  template <class T>
  RecordClass& value(const char* name, T Record::*field) {
    this->def_readonly(name, field);
    return *this;
  }
  /// A computed property: fn(self) or fn(const Record&).
  template <class Fn>
  RecordClass& property(const char* name, Fn&& fn) {
    this->def_property_readonly(name, std::forward<Fn>(fn));
    return *this;
  }
  template <class T, int Cols>
  RecordClass& matrix(const char* name, Matrix<T, Cols> Record::*field) {
    this->def_property_readonly(name, [field](const py::object& self) {
      const Matrix<T, Cols>& m = self.cast<const Record&>().*field;
      return view_of(self, m.data.data(), {static_cast<py::ssize_t>(m.rows), Cols});
    });
    return *this;
  }
  template <class T>
  RecordClass& vector(const char* name, std::vector<T> Record::*field) {
    this->def_property_readonly(name, [field](const py::object& self) {
      const std::vector<T>& v = self.cast<const Record&>().*field;
      return view_of(self, v.data(), {static_cast<py::ssize_t>(v.size())});
    });
    return *this;
  }
  /// A fixed-size field, as a vector or (with `shape`) a small matrix.
  template <class T, std::size_t N>
  RecordClass& array(const char* name, std::array<T, N> Record::*field,
                     std::vector<py::ssize_t> shape = {static_cast<py::ssize_t>(N)}) {
    this->def_property_readonly(name, [field, shape](const py::object& self) {
      return view_of(self, (self.cast<const Record&>().*field).data(), shape);
    });
    return *this;
  }
  /// A variable-width table stored flat: `columns(record)` values per row.
  template <class T, class Columns>
  RecordClass& table(const char* name, std::vector<T> Record::*field, Columns columns) {
    this->def_property_readonly(name, [field, columns](const py::object& self) {
      const Record& r = self.cast<const Record&>();
      const std::vector<T>& v = r.*field;
      const auto k = static_cast<py::ssize_t>(columns(r));
      return view_of(self, v.data(), {k > 0 ? static_cast<py::ssize_t>(v.size()) / k : 0, k});
    });
    return *this;
  }
};

/// Rows of the arrays (and items asked for, see expect_work) of the binding
/// call being prepared on this thread: the view helpers below add to it and
/// without_gil reads and clears it. A call on fewer than `small_call_rows` runs
/// on the calling thread: it ends in milliseconds, and a thread of its own
/// would cost more than the call (20 us quiet, 150-300 us on a loaded machine).
inline thread_local index_t pending_rows = 0;
constexpr index_t small_call_rows = 4096;

/// Counts `items` of work that no array's length tells (e.g. Monte Carlo samples).
inline void expect_work(index_t items) { pending_rows += items; }

/// Checks dimensions only (contents are checked by the core's check_mesh) and
/// returns a view over `snapshot`'s memory for the arrays.
inline MeshView as_mesh_view(Snapshot& snapshot, const CArray<double>& vertices,
                             const std::optional<CArray<std::int64_t>>& offsets,
                             const CArray<std::int64_t>& indices) {
  if (vertices.ndim() != 2 || vertices.shape(1) != 3)
    throw InvalidInput("vertices must have shape (n, 3)");
  expect_work(vertices.shape(0) + indices.shape(0));
  if (!offsets) {
    if (indices.ndim() != 2 || indices.shape(1) != 3)
      throw InvalidInput("faces must have shape (m, 3) when offsets is None");
    return triangle_mesh_view(snapshot(vertices), vertices.shape(0), snapshot(indices),
                              indices.shape(0));
  }
  if (offsets->ndim() != 1 || offsets->shape(0) < 1)
    throw InvalidInput("offsets must have shape (m + 1,)");
  if (indices.ndim() != 1) throw InvalidInput("indices must be one-dimensional");
  const index_t n_faces = offsets->shape(0) - 1;
  const std::int64_t* offset = snapshot(*offsets);
  const index_t last = offset[n_faces];
  if (last != indices.shape(0))
    throw InvalidInput("offsets[-1] must equal len(indices) = " +
                       std::to_string(indices.shape(0)) + ", got " + std::to_string(last));
  return polygon_mesh_view(snapshot(vertices), vertices.shape(0), offset, snapshot(indices),
                           n_faces);
}

/// A view of an (n, 2) or (n, 3) float64 array (`dims` lists the allowed
/// column counts); contents are checked by the core's check_points.
inline PointsView as_points_view(Snapshot& snapshot, const CArray<double>& points,
                                 const char* name, std::initializer_list<int> dims = {3}) {
  bool ok = points.ndim() == 2;
  if (ok) {
    ok = false;
    for (int d : dims) ok = ok || points.shape(1) == d;
  }
  if (!ok) {
    std::string allowed;
    for (int d : dims) allowed += (allowed.empty() ? "" : " or ") + std::to_string(d);
    throw InvalidInput(std::string(name) + " must have shape (n, " + allowed + ")");
  }
  expect_work(points.shape(0));
  return points_view(snapshot(points), points.shape(0), static_cast<int>(points.shape(1)));
}

/// A view of a 1-D array with one entry per point, ball or pole (`per` names
/// it, as in the core's check_length message); `n` is the required length.
template <class T>
VectorView<T> vector_of(Snapshot& snapshot, const CArray<T>& values, index_t n, const char* name,
                        const char* per) {
  if (values.ndim() != 1)
    throw InvalidInput(std::string(name) + " must have shape (" + std::to_string(n) +
                       ",): one entry per " + per + ", got " + std::to_string(values.ndim()) +
                       " dimensions");
  check_length(name, n, per, values.shape(0));
  expect_work(values.shape(0));
  return VectorView<T>{snapshot(values), values.shape(0)};
}

/// Balls from (n, 3) centres and (n,) radii.
inline BallsView as_balls_view(Snapshot& snapshot, const CArray<double>& centers,
                               const CArray<double>& radii) {
  const PointsView c = as_points_view(snapshot, centers, "centers");
  return BallsView{c, vector_of(snapshot, radii, c.n, "radii", "center")};
}

/// Python's main thread, the one that runs signal handlers (set when the module is imported).
inline unsigned long main_thread_ident = 0;

inline bool on_main_thread() { return PyThread_get_thread_ident() == main_thread_ident; }

/// Runs fn() with the GIL released; the core touches no Python objects.
/// On Python's main thread fn runs on a thread of its own while this one
/// wakes every 50 ms to run Python's signal handlers: when one raises (Ctrl-C:
/// KeyboardInterrupt), fn is cancelled through a CancelScope, waited for (it
/// unwinds in milliseconds, freeing its memory and joining its workers), and
/// the handler's exception propagates. Elsewhere, for small calls (see
/// pending_rows), or when no thread can be started, fn runs on the calling thread.
template <class Fn>
auto without_gil(Fn&& fn) {
  using Result = std::invoke_result_t<Fn&>;
  if constexpr (std::is_void_v<Result>) {
    without_gil([&] {
      fn();
      return 0;
    });
  } else {
    const index_t rows = std::exchange(pending_rows, 0);
    if (!on_main_thread() || rows < small_call_rows) {
      py::gil_scoped_release release;
      return fn();
    }
    std::atomic<bool> cancel{false};
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    std::optional<Result> result;
    std::exception_ptr error;
    std::thread worker;
    try {
      worker = std::thread([&] {
        const CancelScope scope(cancel);
        try {
          result.emplace(fn());
        } catch (...) {
          error = std::current_exception();
        }
        const std::lock_guard<std::mutex> lock(mutex);
        done = true;
        finished.notify_one();
      });
    } catch (const std::system_error&) {
      py::gil_scoped_release release;
      return fn();
    }
    const auto wait = [&](auto slice) {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(mutex);
      return finished.wait_for(lock, slice, [&] { return done; });
    };
    bool interrupted = false;
    while (!wait(std::chrono::milliseconds(50))) {
      if (PyErr_CheckSignals() != 0) {  // a handler raised: its exception is pending
        interrupted = true;
        cancel.store(true, std::memory_order_relaxed);
        while (!wait(std::chrono::hours(1))) {
        }
        break;
      }
    }
    worker.join();
    if (interrupted) throw py::error_already_set();
    if (error) std::rethrow_exception(error);
    return std::move(*result);
  }
}

}  // namespace shapequery::bindings

#define SHAPEQUERY_MESH_ARGS                                                   \
  py::arg("vertices").noconvert(), py::arg("offsets").noconvert().none(true), \
      py::arg("indices").noconvert()
