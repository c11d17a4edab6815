"""``shapequery report``: what shapequery can tell about one mesh, with timings."""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable
from decimal import Context, Decimal
from functools import partial
from typing import Any, TextIO

import numpy as np

from ._errors import DegenerateInputError, ShapeQueryError
from ._mesh import Mesh
from ._typing import VertexArea, Weighting
from .curvature import angle_deficits, gaussian_curvature
from .diagrams import delaunay, voronoi
from .mass import centroid, mass_properties
from .normals import face_areas, face_normals, vertex_normals
from .topology import topology


def _timed(fn: Callable[[], Any]) -> tuple[Any, float]:
    start = time.perf_counter()
    result = fn()
    return result, time.perf_counter() - start


class Units:
    """The file's units of values computed on the mesh scaled by ``2**-exponent``.

    The report works on the mesh scaled into [-1, 1] by a power of two, which is exact, so
    that no query overflows or underflows at any scale (the volume of a tetrahedron with
    coordinates of 1e-110 is 1e-330, below the smallest double) and every ratio is defined.
    A value of dimension d (length 1, area 2, volume 3) is then printed as value *
    2**(d * exponent), in decimal arithmetic where a double cannot hold it.
    """

    _DECIMAL = Context(prec=40)

    def __init__(self, exponent: int) -> None:
        self.exponent = exponent

    def __call__(self, value: float, dimension: int, spec: str) -> str:
        value, power = float(value), dimension * self.exponent
        if not math.isfinite(value) or value == 0:
            return format(value, spec)
        try:
            exact = math.ldexp(value, power)
        except OverflowError:
            exact = math.inf
        if math.isfinite(exact) and abs(exact) >= sys.float_info.min:
            return format(exact, spec)  # a double holds it (2**power is exact)
        scaled = self._DECIMAL.multiply(Decimal(value), self._DECIMAL.power(Decimal(2), power))
        # as a double's "g" would print it: mantissa digits (no trailing zeros), exponent
        width, _, digits = spec.rstrip("g").partition(".")
        exponent = scaled.adjusted()
        mantissa = format(float(scaled.scaleb(-exponent)), f".{digits}g")
        if mantissa.lstrip("-").startswith("10"):  # 9.99.. rounded up
            exponent, mantissa = exponent + 1, format(float(mantissa) / 10, f".{digits}g")
        return format(f"{mantissa}e{exponent:+03d}", f">{width or 0}")

    def point(self, p: np.ndarray) -> str:
        return "(" + ", ".join(self(x, 1, ".6g") for x in p) + ")"


def scaled_mesh(mesh: Mesh) -> tuple[Mesh, Units]:
    """``mesh`` scaled by a power of two into [-1, 1] (exactly), and its :class:`Units`."""
    largest = float(np.abs(mesh.vertices).max()) if mesh.n_vertices else 0.0
    exponent = math.frexp(largest)[1]  # largest * 2**-exponent in [0.5, 1)
    vertices = np.ldexp(mesh.vertices, -exponent)
    return Mesh.from_csr(vertices, mesh.offsets, mesh.indices), Units(exponent)


def _ratio(a: float, b: float, spec: str) -> str:
    return format(a / b, spec) if b else "undefined"


def report(mesh: Mesh, name: str, out: TextIO) -> None:
    """Writes the report of ``mesh`` (called ``name``) to ``out``."""
    mesh, units = scaled_mesh(mesh)
    timings: list[tuple[str, float]] = []

    def run(label: str, fn: Callable[[], Any]) -> Any:
        result, seconds = _timed(fn)
        timings.append((label, seconds))
        return result

    w = out.write
    sizes, counts = np.unique(mesh.face_sizes, return_counts=True)
    w(f"shapequery report: {name}\n")
    w(f"  {mesh.n_vertices} vertices, {mesh.n_faces} faces")
    w(" (sizes: " + ", ".join(f"{s}-gon x {c}" for s, c in zip(sizes, counts)) + ")\n")
    if units.exponent:
        w(f"  computed on the mesh scaled by 2**{-units.exponent} (exact); values in the "
          "file's units, messages in the scaled mesh's\n")
    w("\n")

    t = run("topology", lambda: topology(mesh))
    w("Topology\n")
    w(f"  V - E + F          {t.vertices} - {t.edges} + {t.faces} = {t.euler_characteristic}\n")
    w(f"  components         {t.components} (edge-connected: {t.edge_connected_components})\n")
    w(f"  boundary           {t.boundary_edges} edges in {t.boundary_loops} loops\n")
    w(f"  closed             {t.is_closed}\n")
    w(f"  manifold           edges {t.is_edge_manifold} ({t.non_manifold_edges} bad), "
      f"vertices {t.is_vertex_manifold} ({t.non_manifold_vertices} bad)\n")
    w(f"  oriented           {t.is_oriented}\n")
    w(f"  genus              {t.genus if t.genus is not None else 'undefined (not an oriented manifold)'}\n")
    w(f"  unreferenced       {t.unreferenced_vertices} vertices\n\n")

    deficits = run("angle_deficits", lambda: angle_deficits(mesh))
    closed_rule = run("angle_deficits (boundary='ignore')",
                      lambda: angle_deficits(mesh, boundary="ignore"))
    target = 2 * np.pi * t.euler_characteristic
    w("Descartes / Gauss-Bonnet: sum of angle deficits against 2*pi*chi\n")
    w(f"  2*pi*chi           {target:.12g}\n")
    w(f"  sum (gauss_bonnet) {deficits.sum():.12g}   error {deficits.sum() - target:.3g}\n")
    w(f"  sum (ignore)       {closed_rule.sum():.12g}   error {closed_rule.sum() - target:.3g}"
      "   (the closed-mesh rule of trimesh and libigl)\n")
    # Mixed Voronoi areas are defined on triangles; polygons use barycentric ones.
    area: VertexArea = "voronoi" if mesh.is_triangle_mesh else "barycentric"
    k = run(f"gaussian_curvature (area={area!r})", lambda: gaussian_curvature(mesh, area=area))
    finite = k[np.isfinite(k)]
    if finite.size:
        w(f"  gaussian curvature ({area} areas) min {units(finite.min(), -2, '.4g')}, "
          f"median {units(np.median(finite), -2, '.4g')}, max {units(finite.max(), -2, '.4g')}\n")
    w("\n")

    run("face_normals", lambda: face_normals(mesh))
    areas = run("face_areas", lambda: face_areas(mesh))
    normals: dict[str, np.ndarray] = {}
    weightings: tuple[Weighting, ...] = ("angle", "uniform", "area", "area_per_vertex")
    for weighting in weightings:
        normals[weighting] = run(f"vertex_normals ({weighting})",
                                 partial(vertex_normals, mesh, weighting=weighting))
    w("Normals\n")
    w(f"  surface area       {units(areas.sum(), 2, '.10g')} ({int((areas == 0).sum())} "
      "zero-area faces)\n")
    reference = normals["angle"]
    used = np.linalg.norm(reference, axis=1) > 0
    w(f"  zero vertex normals {int((~used).sum())}\n")
    for weighting in ("uniform", "area", "area_per_vertex"):
        cos = np.clip(np.einsum("ij,ij->i", normals[weighting][used], reference[used]), -1, 1)
        degrees = np.degrees(np.arccos(cos)) if cos.size else np.zeros(1)
        w(f"  {weighting:<18} vs angle: mean {degrees.mean():.3f} deg, max {degrees.max():.3f} deg\n")
    w("\n")

    _mass_section(mesh, w, run, units)
    _bounding_volumes(mesh, run, w, units)
    _diagrams_section(mesh, w, run, units)
    _medial_axis_section(mesh, w, run)

    w("Timings\n")
    for label, seconds in timings:
        w(f"  {label:<40} {seconds * 1e3:9.3f} ms\n")


def _mass_section(mesh: Mesh, w: Callable[[str], Any],
                  run: Callable[[str, Callable[[], Any]], Any], units: Units) -> None:
    """Mass properties and the lecture's centroid comparison (true centroid vs average of
    vertices vs bounding-box centre, plus the surface and Monte Carlo centroids)."""
    w("Mass properties (Mirtich; density 1)\n")
    solid = True
    try:
        p = run("mass_properties", lambda: mass_properties(mesh))
    except ShapeQueryError as exc:
        w(f"  {exc}\n")
        solid = False
        try:
            p = run("mass_properties (closure='none')", lambda: mass_properties(mesh, closure="none"))
        except ShapeQueryError as exc2:
            w(f"  {exc2}\n\n")
            return
        if p.is_solid:
            w("  integrated anyway (closure='none'): every directed edge is matched by its\n"
              "  reverse, so these are the values of the solid its winding number defines\n")
        else:
            w("  integrated anyway (closure='none'): NOT a solid's values\n")

    def fmt(a: np.ndarray, dimension: int = 1) -> str:
        return "(" + ", ".join(units(x, dimension, ".6g") for x in a) + ")"

    w(f"  volume             {units(p.volume, 3, '.10g')}"
      f"{' (faces wound inward: inverted)' if p.inverted else ''}\n")
    w(f"  surface area       {units(p.area, 2, '.10g')}\n")
    w(f"  center of mass     {fmt(p.center_of_mass)}\n")
    w(f"  principal moments  {fmt(p.principal_moments, 5)} (inertia about the centre of mass)\n")
    for i, axis in enumerate(p.principal_axes):
        w(f"  principal axis {i}   {fmt(axis, 0)}\n")
    w("\nCentroids (the lecture's methods; distance to the true centroid in units of the\n"
      "bounding-box diagonal)\n")
    lo, hi = mesh.vertices.min(axis=0), mesh.vertices.max(axis=0)
    diagonal = float(np.linalg.norm(hi - lo)) or 1.0
    true = p.center_of_mass
    rows: list[tuple[str, np.ndarray, str]] = [
        ("volume (method 4)" + ("" if solid else ", not a solid"), true, ""),
        ("vertices (method 1)", run("centroid (vertices)", lambda: centroid(mesh, method="vertices")).point, ""),
    ]
    try:  # a surface of zero area has none
        rows.append(("surface (method 2)", run("centroid (surface)",
                                               lambda: centroid(mesh, method="surface")).point, ""))
    except ShapeQueryError as exc:
        w(f"  surface (method 2): {exc}\n")
    rows.append(("bounding-box centre", (lo + hi) / 2, ""))
    if solid:
        try:
            mc = run("centroid (monte_carlo, 100000 samples)", lambda: centroid(mesh, method="monte_carlo"))
            rows.append(("Monte Carlo (method 3a)", mc.point,
                         f"  +- {fmt(mc.standard_error)} (1 s.e., {mc.inside} of {mc.samples} "
                         "inside)"))
        except ShapeQueryError as exc:
            w(f"  Monte Carlo: {exc}\n")
        _convex_decomposition_rows(mesh, rows, w, run)
    for label, point, note in rows:
        w(f"  {label:<28} {fmt(point)}  {np.linalg.norm(point - true) / diagonal:.3g}{note}\n")
    w("\n")


# The exact decomposition costs about 10-50 ms a triangle of curved surface here: the
# report runs it on meshes up to this many fan triangles (a few seconds at most).
REPORT_DECOMPOSITION_TRIANGLES = 600


def _convex_decomposition_rows(mesh: Mesh, rows: list[tuple[str, np.ndarray, str]],
                               w: Callable[[str], Any],
                               run: Callable[[str, Callable[[], Any]], Any]) -> None:
    """Method 3b, both ways: exact piece centres, and the lecture's method 2 per piece."""
    from .mass import convex_decomposition

    sizes = mesh.face_sizes
    n_triangles = int(np.where(sizes == 3, 1, sizes).sum())
    if n_triangles > REPORT_DECOMPOSITION_TRIANGLES:
        w(f"  convex decomposition (method 3b): skipped, {n_triangles} triangles (the report "
          f"decomposes up to {REPORT_DECOMPOSITION_TRIANGLES}; sq.convex_decomposition has no limit)\n")
        return
    try:
        d = run("convex_decomposition", lambda: convex_decomposition(mesh))
    except ShapeQueryError as exc:
        w(f"  convex decomposition (method 3b): {exc}\n")
        return
    note = f"  ({len(d.pieces)} convex pieces)"
    rows.append(("convex pieces (method 3b)", d.center, note))
    rows.append(("3b, method 2 per piece", d.surface_center, note))


def _bounding_volumes(mesh: Mesh, run: Callable[[str, Callable[[], Any]], Any],
                      w: Callable[[str], Any], units: Units) -> None:
    """The hull of the vertices and every bounding volume, with its ratio to the hull."""
    from ._errors import DegenerateInputError
    from .bounds import (
        aabb,
        bounding_cylinder,
        bounding_sphere,
        minimal_enclosing_ball,
        oriented_bounding_box,
    )
    from .hull import convex_hull

    w("Convex hull and bounding volumes (of the vertices)\n")
    if mesh.n_vertices == 0:
        w("  no vertices\n\n")
        return
    try:
        hull = run("convex_hull", lambda: convex_hull(mesh))
    except DegenerateInputError as exc:
        w(f"  convex hull        none: {exc}\n\n")
        return
    w(f"  convex hull        {len(hull.vertex_indices)} vertices, {len(hull.triangles)} triangles, "
      f"volume {units(hull.volume, 3, '.10g')}, area {units(hull.area, 2, '.10g')}\n")
    volumes: list[tuple[str, float]] = [
        ("aabb", run("aabb", lambda: aabb(mesh)).volume),
        ("sphere (centroid)", run("bounding_sphere (centroid)",
                                  lambda: bounding_sphere(mesh, method="centroid")).volume),
        ("sphere (ritter)", run("bounding_sphere (ritter)",
                                lambda: bounding_sphere(mesh, method="ritter")).volume),
        ("minimal ball", run("minimal_enclosing_ball",
                             lambda: minimal_enclosing_ball(mesh)).volume),
        ("box (pca)", run("oriented_bounding_box (pca)",
                          lambda: oriented_bounding_box(mesh, method="pca")).volume),
        ("box (fast)", run("oriented_bounding_box (fast)",
                           lambda: oriented_bounding_box(mesh, method="fast")).volume),
        ("box (search)", run("oriented_bounding_box (search)",
                             lambda: oriented_bounding_box(mesh, method="search")).volume),
        ("box (exact)", run("oriented_bounding_box (exact)",
                            lambda: oriented_bounding_box(mesh, method="exact")).volume),
        ("cylinder (search)", run("bounding_cylinder", lambda: bounding_cylinder(mesh)).volume),
    ]
    w(f"  {'volume':<18} {'':>16}  / hull\n")
    w(f"  {'convex hull':<18} {units(hull.volume, 3, '16.10g')}  1.000\n")
    for label, volume in volumes:
        w(f"  {label:<18} {units(volume, 3, '16.10g')}  {_ratio(volume, hull.volume, '.3f')}\n")


#: Above this many vertices the report skips clipping the Voronoi cells (seconds per 10^5).
CLIP_MAX_POINTS = 200_000


def _diagrams_section(mesh: Mesh, w: Callable[[str], Any], run: Callable[..., Any],
                      units: Units) -> None:
    """Delaunay tetrahedralization of the vertices and the Voronoi diagram's summary."""
    points = mesh.vertices
    w("Delaunay tetrahedralization of the vertices\n")
    try:
        t = run("delaunay", lambda: delaunay(points))
    except DegenerateInputError as exc:
        w(f"  not defined: {exc}\n\n")
        return
    merged = len(points) - t.n_vertices
    w(f"  vertices           {t.n_vertices} ({merged} duplicates merged)\n")
    w(f"  tetrahedra         {t.n_simplices}\n")
    w(f"  hull triangles     {len(t.hull_facets)}\n")
    w(f"  memory             {t.nbytes / 1e6:.1f} MB\n")
    v = run("voronoi", lambda: voronoi(points))
    unbounded = int(v.cell_unbounded.sum())
    sizes = np.diff(v.cell_offsets)
    w("Voronoi diagram of the vertices\n")
    w(f"  vertices           {len(v.vertices)} (circumcentres)\n")
    w(f"  cells              {t.n_vertices - unbounded} bounded, {unbounded} unbounded (hull)\n")
    w(f"  ridges             {len(v.ridge_points)}\n")
    if sizes.size and sizes.max() > 0:
        w(f"  cell vertices      mean {sizes[sizes > 0].mean():.2f}, max {int(sizes.max())}\n")
    if len(points) <= CLIP_MAX_POINTS:
        lo, hi = points.min(axis=0), points.max(axis=0)
        clipped = run("voronoi (clipped to the bounding box)",
                      lambda: voronoi(points, bounds=(lo, hi)))
        box = float(np.prod(hi - lo))
        total = float(clipped.cells.volumes.sum())
        w(f"  clipped to the bounding box: volumes sum {units(total, 3, '.10g')} of "
          f"{units(box, 3, '.10g')} (error {units(total - box, 3, '.3g')})\n")
    else:
        w(f"  (cells not clipped: more than {CLIP_MAX_POINTS} vertices)\n")
    w("\n")


#: Surface samples the report's medial-axis section draws (area-uniform, seed 0).
MEDIAL_SAMPLES = 10_000
#: Gaussian noise added to them, in units of their bounding-box diagonal.
MEDIAL_NOISE = 1e-7


#: The sampling ratio of the second medial axis of a point cloud (powercrust's -R).
NOISY_SAMPLING_RATIO = 0.4


def _point_cloud_medial_axis(points: np.ndarray, w: Callable[[str], Any],
                             run: Callable[..., Any]) -> None:
    """A file of points alone (a scan): the pipeline on the points, as they are and with
    the poles of noise deferred."""
    from .medial_axis import medial_axis

    for ratio in (None, NOISY_SAMPLING_RATIO):
        option = "default" if ratio is None else f"sampling_ratio={ratio}"
        w(f"Medial axis of the {len(points)} points ({option})\n")
        try:
            ma = run(f"medial_axis ({option})",
                     partial(medial_axis, points, sampling_ratio=ratio))
        except ShapeQueryError as exc:
            w(f"  not defined: {exc}\n\n")
            return
        w(ma.summary(indent="  ") + "\n\n")


def _medial_axis_section(mesh: Mesh, w: Callable[[str], Any], run: Callable[..., Any]) -> None:
    """The medial-axis pipeline on area-uniform samples of the surface: B_I against B_V
    (Amenta & Kolluri's Figure 1), and the power crust's topology against the input's."""
    from .medial import voronoi_balls
    from .medial_axis import medial_axis
    from .sampling import sample_surface

    if mesh.n_faces == 0:
        _point_cloud_medial_axis(mesh.vertices, w, run)
        return

    w(f"Medial axis ({MEDIAL_SAMPLES} area-uniform surface samples, seed 0, noise "
      f"{MEDIAL_NOISE:g} of the diagonal)\n")
    try:
        points = run("sample_surface", lambda: sample_surface(mesh, MEDIAL_SAMPLES, seed=0)).points
        # Samples of one planar face are exactly coplanar: a degenerate Delaunay input
        # (flat cells). Noise of 1e-7 of the diagonal breaks the ties.
        diagonal = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))
        points = points + np.random.default_rng(0).normal(scale=MEDIAL_NOISE * diagonal,
                                                          size=points.shape)
        ma = run("medial_axis", lambda: medial_axis(points))
    except ShapeQueryError as exc:
        w(f"  not defined: {exc}\n\n")
        return
    w(ma.summary(indent="  ") + "\n")
    t = topology(mesh)
    if t.is_closed:
        try:
            bv = run("voronoi_balls", lambda: voronoi_balls(points, mesh))
            w(f"  Voronoi balls B_V  {len(bv)} (every Voronoi vertex inside the mesh; "
              f"B_V / B_I = {len(bv) / max(len(ma.inner_balls), 1):.2f})\n")
        except ShapeQueryError as exc:
            w(f"  Voronoi balls B_V  not defined: {exc}\n")
    else:
        w("  Voronoi balls B_V  not defined (the mesh is not closed)\n")

    def genus(g: int | None) -> int | str:
        return g if g is not None else "undefined"

    w(f"  input surface      closed {t.is_closed}, {t.components} components, "
      f"genus {genus(t.genus)}, chi {t.euler_characteristic}\n")
    w("\n")
