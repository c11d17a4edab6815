// The clipping bounds of the voronoi and power_diagram bindings.
#pragma once

#include "common.hpp"
#include "shapequery/voronoi.hpp"

namespace shapequery::bindings {

/// Bounds from Python: None, or lo and hi of the points' dimension, plus
/// optional (k, dim + 1) half-spaces.
inline VoronoiOptions voronoi_options(int threads, const std::optional<CArray<double>>& lo,
                                      const std::optional<CArray<double>>& hi,
                                      const std::optional<CArray<double>>& halfspaces, int dim) {
  VoronoiOptions o;
  o.threads = threads;
  if (lo.has_value() != hi.has_value()) throw InvalidInput("bounds need both lo and hi");
  if (lo) {
    if (lo->ndim() != 1 || lo->shape(0) != dim || hi->ndim() != 1 || hi->shape(0) != dim)
      throw InvalidInput("bounds must be (lo, hi) with " + std::to_string(dim) + " values each");
    o.clip = true;
    for (int c = 0; c < dim; ++c) {
      o.lo[c] = lo->data()[c];
      o.hi[c] = hi->data()[c];
    }
  }
  if (halfspaces) {
    if (halfspaces->ndim() != 2 || halfspaces->shape(1) != dim + 1)
      throw InvalidInput("halfspaces must have shape (k, " + std::to_string(dim + 1) + ")");
    o.halfspaces.assign(halfspaces->data(), halfspaces->data() + halfspaces->size());
  }
  return o;
}

}  // namespace shapequery::bindings

#define SHAPEQUERY_BOUNDS_ARGS                                                           \
  py::arg("lo").noconvert().none(true), py::arg("hi").noconvert().none(true),          \
      py::arg("halfspaces").noconvert().none(true)
