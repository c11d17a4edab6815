// Exception translation, the mesh check shared by every mesh query, and freeze(), which
// gives a Mesh arrays of its own that no one can write.
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "common.hpp"
#include "shapequery/mesh.hpp"

namespace shapequery::bindings {

namespace {
void raise(const char* name, const char* message) {
  // Classes live in Python (shapequery._errors) so users catch one hierarchy.
  py::object cls = py::module_::import("shapequery._errors").attr(name);
  PyErr_SetString(cls.ptr(), message);
}

// Memory for a frozen copy, to release with std::free. A large one (a mesh's vertex
// or face rows, tens of MiB) on 2 MiB pages where the system allows, as numpy does
// for its own large arrays: the queries gather rows from all over it, and with 4 KiB
// pages most of those gathers also miss the TLB (cpp/src/detail/scratch.hpp does the
// same for the core's scratch arrays).
void* frozen_memory(std::size_t bytes) {
  constexpr std::size_t huge_from = std::size_t{4} << 20, huge_page = std::size_t{2} << 20;
  void* memory = nullptr;
  if (bytes >= huge_from) {
    const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
    memory = std::aligned_alloc(huge_page, rounded);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (memory) madvise(memory, rounded, MADV_HUGEPAGE);  // advice only: failure is harmless
#endif
  } else {
    memory = std::malloc(bytes > 0 ? bytes : 1);
  }
  if (!memory) throw std::bad_alloc();
  return memory;
}
}  // namespace

void bind_mesh(py::module_& m) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const NotClosed& e) {
      raise("NotClosedError", e.what());
    } catch (const DegenerateInput& e) {
      raise("DegenerateInputError", e.what());
    } catch (const InvalidInput& e) {
      raise("InvalidInputError", e.what());
    } catch (const NotSupported& e) {
      raise("NotSupportedError", e.what());
    } catch (const Error& e) {
      raise("ComputationError", e.what());
    }
  });
  m.def(
      "check_mesh",
      [](const CArray<double>& vertices, const std::optional<CArray<std::int64_t>>& offsets,
         const CArray<std::int64_t>& indices) {
        Snapshot snapshot;
        const MeshView mesh = as_mesh_view(snapshot, vertices, offsets, indices);
        without_gil([&] { check_mesh(mesh); return 0; });
      },
      SHAPEQUERY_MESH_ARGS);
  m.def(
      "freeze",
      [](const py::array& array, const py::dtype& dtype) -> py::array {
        if (array.dtype().equal(dtype) && (array.flags() & py::array::c_style) && is_frozen(array))
          return array;
        // a C-contiguous copy converted to dtype, over memory only a frozen capsule owns
        void* memory = frozen_memory(static_cast<std::size_t>(array.size() * dtype.itemsize()));
        py::capsule owner(memory, frozen_owner, [](void* p) { std::free(p); });
        std::vector<py::ssize_t> shape(array.shape(), array.shape() + array.ndim());
        py::array copy(dtype, shape, memory, owner);
        py::module_::import("numpy").attr("copyto")(copy, array, py::arg("casting") = "unsafe");
        copy.attr("setflags")(py::arg("write") = false);
        return copy;
      },
      py::arg("array"), py::arg("dtype"));
}

}  // namespace shapequery::bindings
