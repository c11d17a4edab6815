// Exception translation, the mesh check shared by every mesh query, and freeze(), which
// gives a Mesh arrays of its own that no one can write.
#include <cstddef>
#include <vector>

#include "common.hpp"
#include "shapequery/mesh.hpp"

namespace shapequery::bindings {

namespace {
void raise(const char* name, const char* message) {
  // Classes live in Python (shapequery._errors) so users catch one hierarchy.
  py::object cls = py::module_::import("shapequery._errors").attr(name);
  PyErr_SetString(cls.ptr(), message);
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
        const auto words = (static_cast<std::size_t>(array.size() * dtype.itemsize()) +
                            sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t);
        auto* memory = new std::max_align_t[words];
        py::capsule owner(memory, frozen_owner,
                          [](void* p) { delete[] static_cast<std::max_align_t*>(p); });
        std::vector<py::ssize_t> shape(array.shape(), array.shape() + array.ndim());
        py::array copy(dtype, shape, memory, owner);
        py::module_::import("numpy").attr("copyto")(copy, array, py::arg("casting") = "unsafe");
        copy.attr("setflags")(py::arg("write") = false);
        return copy;
      },
      py::arg("array"), py::arg("dtype"));
}

}  // namespace shapequery::bindings
