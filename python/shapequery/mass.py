"""Mass properties, centroids (the lecture's methods 1-4), convex decomposition and
point-in-solid tests."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any, cast

import numpy as np
from numpy.typing import ArrayLike

from . import _core, _scale
from ._mesh import Mesh, as_mesh
from ._dask import is_dask_array, map_point_chunks
from ._errors import InvalidInputError
from ._typing import BoolArray, CentroidMethod, Closure, Float64Array, InsideMethod, MeshLike
from ._validate import (
    allocation,
    choice,
    flag,
    float_array,
    integer,
    points_array,
    real,
    rng_seed,
)

__all__ = [
    "Centroid",
    "ConvexDecomposition",
    "MassProperties",
    "centroid",
    "contains",
    "convex_decomposition",
    "mass_properties",
    "winding_number",
]

_CLOSURE = {
    "manifold": _core.Closure.manifold,
    "cycle": _core.Closure.cycle,
    "none": _core.Closure.none,
}
_METHOD = {
    "volume": _core.CentroidMethod.volume,
    "surface": _core.CentroidMethod.surface,
    "vertices": _core.CentroidMethod.vertices,
    "monte_carlo": _core.CentroidMethod.monte_carlo,
    "convex_decomposition": _core.CentroidMethod.convex_decomposition,
}


def _readonly(array: Float64Array) -> Float64Array:
    array.flags.writeable = False
    return array


@dataclass(frozen=True)
class MassProperties:
    """Mass properties of the solid a closed mesh bounds.

    Attributes
    ----------
    volume : float
        Enclosed volume, positive whatever the orientation (see ``inverted``).
    mass : float
        ``density * volume``.
    density : float
    area : float
        Surface area.
    center_of_mass : (3,) float64
    inertia : (3, 3) float64
        Inertia tensor about the centre of mass,
        ``I = density * integral of (|r|^2 E - r r^T) dV`` with ``r`` measured
        from the centre of mass. Diagonal entries are the moments of inertia
        (``I_xx = density * integral of (y^2 + z^2) dV``); off-diagonal entries
        are *minus* the products of inertia (``I_xy = -density * integral of x y dV``),
        the convention of trimesh and libigl.
    principal_moments : (3,) float64
        Eigenvalues of ``inertia``, ascending.
    principal_axes : (3, 3) float64
        Row ``i`` is the unit axis of ``principal_moments[i]``; the rows form a
        right-handed orthonormal frame (determinant +1), so
        ``inertia == principal_axes.T @ diag(principal_moments) @ principal_axes``.
    surface_centroid : (3,) float64
        Area-weighted mean of the surface (the lecture's centroid method 2).
    inverted : bool
        The faces are wound inward (the signed volume was negative); the values
        are those of the solid with the orientation flipped.
    is_solid : bool
        The closure check passed. With ``closure="none"`` it is the verdict of
        the cheap edge fingerprint (every directed edge matched by its
        reverse); False means the numbers are not a solid's.
    components : tuple of MassProperties or None
        With ``per_component=True``, one record per vertex-connected component
        (numbered as ``topology(mesh).face_components``), each by its own
        orientation; a component enclosing no volume has NaN centre and inertia.
    boundary_edges, non_manifold_edges : int or None
        The edge counts, when they were made (``closure="manifold"``: 0 and 0
        when it passed).
    """

    volume: float
    mass: float
    density: float
    area: float
    center_of_mass: Float64Array
    inertia: Float64Array
    principal_moments: Float64Array
    principal_axes: Float64Array
    surface_centroid: Float64Array
    inverted: bool
    is_solid: bool
    components: tuple[MassProperties, ...] | None = field(default=None, repr=False)
    boundary_edges: int | None = None
    non_manifold_edges: int | None = None

    @classmethod
    def _from_core(cls, d: _core.MassProperties, density: float) -> MassProperties:
        inertia = np.asarray(d.inertia)
        if np.all(np.isfinite(inertia)):
            moments, vectors = np.linalg.eigh(inertia)
            axes = np.ascontiguousarray(vectors.T)
            if np.linalg.det(axes) < 0:
                axes[2] *= -1
        else:
            moments, axes = np.full(3, np.nan), np.full((3, 3), np.nan)
        return cls(
            volume=float(d.volume),
            mass=float(d.mass),
            density=float(density),
            area=float(d.area),
            center_of_mass=_readonly(d.center_of_mass),
            inertia=_readonly(inertia),
            principal_moments=_readonly(moments),
            principal_axes=_readonly(axes),
            surface_centroid=_readonly(d.surface_centroid),
            inverted=bool(d.inverted),
            is_solid=bool(d.is_solid),
        )

    def _scaled(self, k: int) -> MassProperties:
        """The record of the mesh times 2**k, from that of the mesh (see _scale)."""
        if not k:
            return self

        # sizes may not round to 0; the entries of a tensor or a point may (noise about 0)
        def up(value: Any, power: int, what: str, size: bool = False) -> Any:
            scaled = _scale.up(value, power * k, what, size=size)
            return _readonly(scaled) if isinstance(scaled, np.ndarray) else scaled

        return replace(
            self,
            volume=up(self.volume, 3, "the volume", size=True),
            mass=up(self.mass, 3, "the mass", size=True),
            area=up(self.area, 2, "the area", size=True),
            center_of_mass=up(self.center_of_mass, 1, "the centre of mass"),
            inertia=up(self.inertia, 5, "the inertia"),
            principal_moments=up(self.principal_moments, 5, "the inertia"),
            surface_centroid=up(self.surface_centroid, 1, "the surface centroid"),
        )

    def inertia_about(self, point: ArrayLike) -> Float64Array:
        """Inertia tensor about another point, by the parallel-axis theorem.

        ``I_p = I + mass * (|d|^2 E - d d^T)`` with ``d = center_of_mass - point``;
        ``inertia_about([0, 0, 0])`` is the tensor about the origin.
        """
        p = float_array(point, "point", columns=None)
        if p.shape != (3,):
            raise InvalidInputError(f"point must have shape (3,), got {p.shape}")
        if not np.all(np.isfinite(p)):
            raise InvalidInputError(f"point is not finite: {p.tolist()}")
        d = self.center_of_mass - p
        about: Float64Array = self.inertia + self.mass * (np.dot(d, d) * np.eye(3) - np.outer(d, d))
        return about


def mass_properties(
    mesh: MeshLike,
    *,
    density: float = 1.0,
    closure: Closure = "manifold",
    per_component: bool = False,
) -> MassProperties:
    """Volume, mass, area, centre of mass and inertia of the solid a mesh bounds.

    Mirtich's method (1996): the divergence theorem turns the volume integrals
    into surface integrals, projection and Green's theorem turn those into
    sums over the edges. Planar polygons are integrated directly; a non-planar
    polygon as the fan of triangles about its vertex centroid (the rule every
    shapequery query uses). The integrals are taken about a vertex of the mesh
    in one pass over the faces, so a mesh far from the origin keeps its
    relative accuracy.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)
    density : float, default 1.0
        Mass per unit volume; finite and positive.
    closure : {"manifold", "cycle", "none"}, default "manifold"
        What the mesh must be before its integrals are taken as a solid's.
        ``"manifold"``: every edge in exactly two faces, once in each direction:
        the fingerprint of ``"cycle"`` and, when it is zero, a counting sort of
        the directed edges by source proving that none is used twice (so each
        edge has exactly its two opposite copies); open, non-manifold and
        inconsistently oriented meshes raise :class:`NotClosedError` with the
        counts (an exact edge count, made only then). ``"cycle"``: every directed
        edge matched by its reverse, checked by a 64-bit fingerprint fused
        into the integration pass (an unmatched edge goes unnoticed with
        probability about 2**-64); this accepts balanced non-manifold edges
        (two cubes sharing an edge), where the integrals are those of the
        winding-number field, exact for the union. ``"none"``: integrate
        anyway; ``is_solid`` then says whether the fingerprint found the
        surface closed.
    per_component : bool, default False
        Also return one record per vertex-connected component in ``components``.

    Returns
    -------
    MassProperties
        Of the union of the components, each counted with its orientation: a
        component wound against the whole (a cavity) is subtracted, nested or
        overlapping outward components add up (their winding number). An
        inward-wound mesh gives its positive volume with ``inverted=True``.

    Raises
    ------
    NotClosedError
        The closure check failed (an :class:`InvalidInputError`).
    DegenerateInputError
        No faces, or no enclosed volume (the centre of mass is undefined).

    Examples
    --------
    >>> import shapequery as sq
    >>> p = sq.mass_properties(sq.primitives.icosphere(4))
    >>> round(p.volume, 3), float(abs(p.center_of_mass).max()) < 1e-12, p.inverted
    (4.18, True, False)
    >>> box = sq.Mesh([[x, y, z] for x in (0, 1) for y in (0, 2) for z in (0, 3)],
    ...               [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1],
    ...                [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]])
    >>> sq.mass_properties(box).inertia.round(12).tolist()
    [[6.5, 0.0, 0.0], [0.0, 5.0, 0.0], [0.0, 0.0, 2.5]]
    """
    m = as_mesh(mesh)
    c = choice(closure, "closure", _CLOSURE)
    k = _scale.exponent(m.vertices)
    d = _core.mass_properties(*_scale.mesh_args(m, k),
                              real(density, "density", minimum=0, open_minimum=True),
                              c, flag(per_component, "per_component"))
    total = MassProperties._from_core(d.total, density)._scaled(k)
    components = (
        tuple(MassProperties._from_core(c, density)._scaled(k) for c in d.components)
        if per_component
        else None
    )
    edges = {"boundary_edges": d.boundary_edges, "non_manifold_edges": d.non_manifold_edges}
    count = {k: (None if n < 0 else int(n)) for k, n in edges.items()}
    return MassProperties(**{**total.__dict__, "components": components, **count})


@dataclass(frozen=True)
class Centroid:
    """A centroid and, for the Monte Carlo method, its uncertainty.

    Attributes
    ----------
    point : (3,) float64
    method : str
    standard_error : (3,) float64
        ``"monte_carlo"``: the standard error of each coordinate (standard
        deviation of the inside samples over the square root of their count);
        zeros for the deterministic methods.
    samples, inside : int
        ``"monte_carlo"``: points drawn in the bounding box, and how many fell
        inside; 0 otherwise.
    """

    point: Float64Array
    method: str
    standard_error: Float64Array
    samples: int
    inside: int


def centroid(
    mesh: MeshLike,
    *,
    method: CentroidMethod = "volume",
    samples: int = 100_000,
    seed: int = 0,
    closure: Closure = "manifold",
) -> Centroid:
    """The centroid of a mesh by one of the lecture's methods.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)
    method : {"volume", "surface", "vertices", "monte_carlo", "convex_decomposition"}, default "volume"
        ``"vertices"`` (method 1): the mean of the vertices used by a face,
        skewed where vertices are dense. ``"surface"`` (method 2): the
        area-weighted mean of the faces' centroids, the centroid of a thin
        shell; any mesh, open or not. ``"monte_carlo"`` (method 3a): the mean
        of ``samples`` points drawn uniformly in the bounding box that
        :func:`contains` finds inside, with its standard error.
        ``"convex_decomposition"`` (method 3b): the volume-weighted mean of the
        exact centres of the convex pieces of :func:`convex_decomposition`,
        which is the solid's centre of mass; costly (seconds for a few hundred
        faces, see there), and the lecture's variant, method 2 on each piece,
        is that function's ``surface_center``. ``"volume"`` (method 4): the
        centre of mass of the solid, exact, from :func:`mass_properties`.
    samples : int, default 100000
        ``"monte_carlo"``: points drawn (at least 1).
    seed : int, default 0
        ``"monte_carlo"``: generator seed (a 64-bit mt19937); same seed, same answer.
    closure : {"manifold", "cycle", "none"}, default "manifold"
        ``"volume"``: the closure check of :func:`mass_properties`.
        (``"convex_decomposition"`` always needs a closed manifold.)

    Returns
    -------
    Centroid

    Examples
    --------
    >>> import numpy as np
    >>> import shapequery as sq
    >>> mesh = sq.primitives.torus()
    >>> bool(np.allclose(sq.centroid(mesh).point, 0, atol=1e-12))
    True
    >>> c = sq.centroid(mesh, method="monte_carlo", samples=20000, seed=1)
    >>> bool(abs(c.point[2]) < 4 * c.standard_error[2])
    True
    """
    m = as_mesh(mesh)
    code = choice(method, "method", _METHOD)
    c = choice(closure, "closure", _CLOSURE)
    n_samples = allocation(integer(samples, "samples", minimum=1), "samples",
                           bytes_each=25, what="Monte Carlo points")
    k = _scale.exponent(m.vertices)
    d = _core.centroid(*_scale.mesh_args(m, k), code, n_samples, rng_seed(seed), c)
    return Centroid(
        point=_readonly(_scale.up(d.point, k)),
        method=str(method),
        standard_error=_readonly(_scale.up(d.standard_error, k)),
        samples=int(d.samples),
        inside=int(d.inside),
    )


@dataclass(frozen=True)
class ConvexDecomposition:
    """The solid of a closed mesh as convex pieces (the lecture's centroid method 3b).

    Attributes
    ----------
    pieces : tuple of Mesh
        Closed convex triangle meshes, outward, over their own vertices (each
        vertex an extreme point of its piece before rounding); their interiors
        are disjoint and their union is the solid.
    volumes : (k,) float64
        Of every piece; they sum to ``volume``.
    centers : (k, 3) float64
        The exact centre of mass of every piece.
    surface_centers : (k, 3) float64
        The lecture's method 2 on every piece: the area-weighted mean of its
        faces' centroids, the centre of its surface (equal to ``centers`` for a
        centrally symmetric piece only).
    center : (3,) float64
        ``volumes @ centers / volume``: the solid's centre of mass.
    surface_center : (3,) float64
        ``volumes @ surface_centers / volume``: method 3b as the lecture states it,
        an approximation.
    volume : float
        The solid's volume.
    slivers : int
        Pieces left out as slivers: of a volume, from their rounded vertices, at
        most 1e-14 of the solid's. An edge that is reflex by a rounding error
        (two faces of a rotated mesh that were coplanar) raises a wall like any
        other, and walls meeting at such angles cut cells a rounding error
        thick; the exact pieces of a floating-point mesh are therefore more, and
        thinner, than its ideal shape needs.
    """

    pieces: tuple[Mesh, ...] = field(repr=False)
    volumes: Float64Array
    centers: Float64Array
    surface_centers: Float64Array
    center: Float64Array
    surface_center: Float64Array
    volume: float
    slivers: int


def convex_decomposition(mesh: MeshLike) -> ConvexDecomposition:
    """Cut the solid a closed mesh bounds into convex pieces, exactly.

    CGAL's Nef polyhedra over exact rationals and their ``convex_decomposition_3``
    (Hachenberger 2009): walls are raised from every reflex edge (an edge whose
    faces make more than 180 degrees inside the solid) until every cell is
    convex, giving O(r^2) pieces for r reflex edges. Polygons are first fanned
    about their vertex centroid (as :func:`mass_properties` integrates a
    non-planar one; the fans of a planar polygon merge again), or, where that
    fan folds (a non-convex polygon), about the first of their vertices from
    which they are star-shaped; a non-planar polygon fanned so bounds a
    slightly different solid from the one :func:`mass_properties` integrates.
    Each piece is returned as the exact convex hull of its cell's vertices,
    rounded to double.

    Cost: exact rational arithmetic on one core (the GIL released), dominated
    by the reflex edges. Measured (CPU time, benchmarks/bench_convex_decomposition.py):
    an L-shaped or notched prism in milliseconds; an icosphere of 1280
    triangles (convex: one piece) 0.15 s; tori of 32, 128, 512 and 1152 planar
    quads 0.64, 5.5, 27 and 103 s (62, 340, 1292 and 3163 pieces); the vendored
    genus-2 mesh of 220 polygons 13 s (871 pieces). 20-90 ms per polygon of
    curved surface, more per polygon as the mesh grows; peak memory 219 MB at
    1152 quads. Practical up to about a thousand polygons of curved surface
    (a minute or two); beyond that, minutes. Convex meshes and boxy CAD shapes (few reflex edges)
    go much further. The lecture's 3b (``surface_center``) is off by 2e-5 to
    1e-3 diagonals on these; ``center`` agrees with :func:`mass_properties` to
    rounding.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)
        Closed, edge- and vertex-manifold, consistently oriented (inward meshes
        are turned), without self-intersections or zero-area faces. Several
        components are fine, and a component wound against its enclosing one is
        a cavity. A polygon star-shaped from neither its vertex centroid nor
        one of its vertices is refused: triangulate it first.

    Returns
    -------
    ConvexDecomposition

    Raises
    ------
    NotClosedError
        Boundary or non-manifold edges, or inconsistent orientation (the counts).
    InvalidInputError
        A non-manifold vertex, a polygon that cannot be fanned, a zero-area
        face, two faces that intersect (each named), or components oriented
        against each other other than as cavities.
    DegenerateInputError
        No faces.

    Examples
    --------
    >>> import numpy as np
    >>> import shapequery as sq
    >>> # an L prism: the 2 x 2 square without its quarter x > 1, y > 1, one unit thick
    >>> v = [[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [1, 2, 0], [0, 2, 0]]
    >>> v += [[x, y, 1] for x, y, _ in v]
    >>> faces = [[5, 4, 3, 2, 1, 0], [6, 7, 8, 9, 10, 11]]  # the L-shaped bottom and top
    >>> faces += [[i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6] for i in range(6)]
    >>> d = sq.convex_decomposition(sq.Mesh(v, faces))
    >>> len(d.pieces), round(d.volume, 12), d.center.round(12).tolist()
    (2, 3.0, [0.833333333333, 0.833333333333, 0.5])
    """
    m = as_mesh(mesh)
    d = _core.convex_decomposition(*m._core_args)
    vertices, triangles = np.asarray(d.vertices), np.asarray(d.triangles)
    vertex_offsets, triangle_offsets = np.asarray(d.vertex_offsets), np.asarray(d.triangle_offsets)
    pieces = tuple(
        Mesh(vertices[vertex_offsets[i]:vertex_offsets[i + 1]].copy(),
             triangles[triangle_offsets[i]:triangle_offsets[i + 1]] - vertex_offsets[i])
        for i in range(len(vertex_offsets) - 1)
    )
    return ConvexDecomposition(
        pieces=pieces,
        volumes=_readonly(np.asarray(d.volumes)),
        centers=_readonly(np.asarray(d.centers)),
        surface_centers=_readonly(np.asarray(d.surface_centers)),
        center=_readonly(np.asarray(d.center)),
        surface_center=_readonly(np.asarray(d.surface_center)),
        volume=float(d.volume),
        slivers=int(d.slivers),
    )


_INSIDE = {
    "auto": _core.InsideMethod.automatic,
    "parity": _core.InsideMethod.parity,
    "winding_number": _core.InsideMethod.winding_number,
}


def _beta(beta: Any) -> float:
    return real(beta, "beta", minimum=0)


def contains(
    mesh: MeshLike, points: ArrayLike, *, method: InsideMethod = "auto", beta: float = 2.0
) -> BoolArray:
    """Which points lie inside the solid a mesh bounds.

    Two methods, chosen by ``method``:

    * ``"parity"``: a ray-parity test with exact predicates: a vertical ray
      against a uniform grid of the triangles (CGAL's orientation predicates),
      and, when that ray meets an edge or a vertex, the ray cast of CGAL's
      ``Side_of_triangle_mesh`` over an AABB tree. Built once per call and
      queried on all cores. A point is inside when a ray from it crosses
      the surface an odd number of times; a ray through an edge or a vertex is
      replaced by another. Exact for any closed mesh (every edge in an even
      number of faces), whatever its orientation, non-manifold ones too;
      nested shells alternate inside/outside. **Points on the surface count as
      inside.** A mesh with an edge of an odd number of faces (a boundary) has
      no inside, and raises :class:`NotClosedError` naming its boundary edges.
    * ``"winding_number"``: ``|winding_number(mesh, points)| >= 1/2`` (see
      :func:`winding_number`), which degrades gracefully on meshes with holes:
      a slightly open surface still separates inside from outside away from
      its holes. The hierarchical evaluation is within about ``1e-2`` of the
      exact winding number at ``beta=2`` (``beta=0`` is exact), so the answer
      is right except very near the surface; points on the surface (winding
      number 1/2) may go either way.
    * ``"auto"`` (default): ``"parity"`` when every edge has an even number of
      faces (a 64-bit fingerprint fused into one pass), else ``"winding_number"``.

    Polygons are split into the fan of triangles about their vertex centroid,
    the surface :func:`mass_properties` integrates.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)
    points : (n, 3) float array-like
        Or a ``dask.array`` of them: the result is then a lazy dask array, each
        chunk of rows one call (the mesh sent once to the workers).
    method : {"auto", "parity", "winding_number"}, default "auto"
    beta : float, default 2.0
        ``"winding_number"``: the accuracy parameter of :func:`winding_number`.

    Returns
    -------
    inside : (n,) bool

    Examples
    --------
    >>> import shapequery as sq
    >>> cube = sq.Mesh([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)],
    ...                [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1],
    ...                 [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]])
    >>> sq.contains(cube, [[0.5, 0.5, 0.5], [2, 0, 0], [1, 0.5, 0.5]]).tolist()
    [True, False, True]
    >>> open_box = sq.Mesh(cube.vertices, cube.faces[1:])  # the face x = 0 removed
    >>> sq.contains(open_box, [[0.5, 0.5, 0.5], [0.5, 2, 0.5]]).tolist()  # winding numbers
    [True, False]
    """
    m = as_mesh(mesh)
    code = choice(method, "method", _INSIDE)
    if is_dask_array(points):
        _beta(beta)
        # a dask.array.Array when the points are one (dask has no type stubs)
        return cast(BoolArray, map_point_chunks(contains, m, points, "points", np.bool_, method=method, beta=beta))
    p = points_array(points, "points")
    k = _scale.exponent(m.vertices, p)
    inside = _core.contains(*_scale.mesh_args(m, k), _scale.down(p, k), code, _beta(beta))
    return inside.view(np.bool_)


def winding_number(mesh: MeshLike, points: ArrayLike, *, beta: float = 2.0) -> Float64Array:
    """Generalised winding number of a mesh at each point (Jacobson et al. 2013).

    The sum of the triangles' signed solid angles at the point over 4 pi: 1
    inside a closed outward-oriented surface, 0 outside, -1 inside an inward
    one, 1/2 on the surface, and in between, smoothly, near holes. Evaluated
    hierarchically (Barill et al. 2018): a tree over the triangles is built
    once per call; a cluster farther than ``beta`` times its radius
    contributes its dipole, near triangles their exact solid angle (Van
    Oosterom and Strackee); a far cluster contributes its Taylor expansion
    to second order (dipole, first and second moments). At the default
    ``beta=2`` the result is within about ``1e-2`` of the exact sum near the
    surface and ``1e-3`` typically, like libigl's ``fast_winding_number``;
    ``beta=4`` gives about ``3e-4`` at four times the cost. Polygons are split into the fan of
    triangles about their vertex centroid.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)
    points : (n, 3) float array-like
        Or a ``dask.array`` of them: the result is then a lazy dask array, each
        chunk of rows one call (the mesh sent once to the workers).
    beta : float, default 2.0
        Larger is more accurate and slower; 0 sums every triangle exactly.

    Returns
    -------
    w : (n,) float64

    Examples
    --------
    >>> import shapequery as sq
    >>> w = sq.winding_number(sq.primitives.icosphere(2), [[0, 0, 0], [3, 0, 0]], beta=0)
    >>> [round(float(x), 12) for x in w]
    [1.0, 0.0]
    """
    m = as_mesh(mesh)
    if is_dask_array(points):
        _beta(beta)
        # a dask.array.Array when the points are one (dask has no type stubs)
        return cast(Float64Array, map_point_chunks(winding_number, m, points, "points", np.float64, beta=beta))
    p = points_array(points, "points")
    k = _scale.exponent(m.vertices, p)
    return _core.winding_number(*_scale.mesh_args(m, k), _scale.down(p, k), _beta(beta))
