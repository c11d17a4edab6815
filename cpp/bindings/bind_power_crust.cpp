#include "common.hpp"
#include "shapequery/power_crust.hpp"

namespace shapequery::bindings {

namespace {

template <class T>
const T* vector_of(const CArray<T>& a, index_t n, const char* name) {
  if (a.ndim() != 1 || a.shape(0) != n)
    throw InvalidInput(std::string(name) + " must have shape (" + std::to_string(n) + ",)");
  return a.data();
}

py::dict complex_dict(SimplicialComplex&& k) {
  py::dict d;
  const auto ne = static_cast<py::ssize_t>(k.n_edges()), nt = static_cast<py::ssize_t>(k.n_triangles()),
             nh = static_cast<py::ssize_t>(k.n_tetrahedra());
  d["vertices"] = to_numpy(std::move(k.vertices));
  d["edges"] = to_numpy(std::move(k.edges), {ne, 2});
  d["triangles"] = to_numpy(std::move(k.triangles), {nt, 3});
  d["tetrahedra"] = to_numpy(std::move(k.tetrahedra), {nh, 4});
  return d;
}

}  // namespace

void bind_power_crust(py::module_& m) {
  m.def(
      "power_crust",
      [](const CArray<double>& samples, const CArray<double>& centers, const CArray<double>& radii,
         const CArray<std::int64_t>& sample_poles,
         const std::optional<CArray<std::uint8_t>>& from_box,
         const std::optional<CArray<std::int8_t>>& labels, int threads, double deep_intersection,
         double box_margin, bool crust) {
        const PointsView s = as_points_view(samples, "samples");
        const PointsView c = as_points_view(centers, "centers");
        PolesView poles;
        poles.centers = c.data;
        poles.n_poles = c.n;
        poles.radii = vector_of(radii, c.n, "radii");
        if (sample_poles.ndim() != 2 || sample_poles.shape(1) != 2 || sample_poles.shape(0) != s.n)
          throw InvalidInput("sample_poles must have shape (" + std::to_string(s.n) + ", 2)");
        poles.sample_poles = sample_poles.data();
        poles.n_samples = s.n;
        if (from_box) poles.from_box = vector_of(*from_box, c.n, "from_box");
        PowerCrustOptions options;
        options.threads = threads;
        if (labels) options.labels = vector_of(*labels, c.n, "labels");
        options.deep_intersection = deep_intersection;
        options.box_margin = box_margin;
        options.crust = crust;
        PowerCrust r = without_gil([&] { return power_crust(s, poles, options); });
        py::dict d;
        const auto nv = static_cast<py::ssize_t>(r.vertices.size() / 3);
        const auto nf = static_cast<py::ssize_t>(r.face_poles.size() / 2);
        d["labels"] = to_numpy(std::move(r.labels));
        d["confidence"] = to_numpy(std::move(r.confidence));
        d["n_unlabeled"] = r.n_unlabeled;
        d["vertices"] = to_numpy(std::move(r.vertices), {nv, 3});
        d["face_offsets"] = to_numpy(std::move(r.face_offsets));
        d["face_indices"] = to_numpy(std::move(r.face_indices));
        d["face_poles"] = to_numpy(std::move(r.face_poles), {nf, 2});
        d["n_open_faces"] = r.n_open_faces;
        d["power_shape"] = complex_dict(std::move(r.power_shape));
        return d;
      },
      py::arg("samples").noconvert(), py::arg("centers").noconvert(), py::arg("radii").noconvert(),
      py::arg("sample_poles").noconvert(), py::arg("from_box").noconvert().none(true),
      py::arg("labels").noconvert().none(true), py::arg("threads"), py::arg("deep_intersection"),
      py::arg("box_margin"), py::arg("crust"));
}

}  // namespace shapequery::bindings
