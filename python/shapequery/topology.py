"""Combinatorial topology: Euler characteristic, components, boundary, manifoldness, genus."""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any, Optional

import numpy as np

from . import _core
from ._mesh import as_mesh
from ._typing import Int64Array, MeshLike

__all__ = ["Topology", "topology"]


@dataclass(frozen=True)
class Topology:
    """Counts and flags of a polygon mesh, counted on the polygons as given.

    Attributes
    ----------
    vertices : int
        Vertices used by at least one face.
    edges : int
        Distinct unordered pairs of consecutive face corners (a repeated
        consecutive vertex gives an edge (a, a)).
    faces : int
        Faces as given; polygons are never triangulated.
    euler_characteristic : int
        vertices - edges + faces.
    components : int
        Faces connected through shared vertices.
    edge_connected_components : int
        Faces connected through shared edges (more than ``components`` when
        pieces touch at a vertex only).
    boundary_edges : int
        Edges of exactly one face.
    boundary_loops : int
        Connected components of the graph of boundary edges.
    non_manifold_edges : int
        Edges of three or more faces.
    non_manifold_vertices : int
        Vertices whose faces form more than one fan (faces around a vertex
        linked through edges at that vertex).
    unreferenced_vertices : int
        Vertices used by no face (not counted in ``vertices``).
    is_closed : bool
        At least one face, and every edge has exactly two faces.
    is_edge_manifold, is_vertex_manifold : bool
        No non-manifold edge; no non-manifold vertex.
    is_oriented : bool
        Consistent winding: no directed edge (a -> b) is used by two faces.
    genus : int or None
        Sum over components of (2 - chi_c - b_c) / 2, b_c being the component's
        boundary loops; None unless the mesh is edge- and vertex-manifold and
        oriented.
    face_components : (m,) int64
        Component (vertex-connected) of every face, numbered by first vertex.
    """

    vertices: int
    edges: int
    faces: int
    euler_characteristic: int
    components: int
    edge_connected_components: int
    boundary_edges: int
    boundary_loops: int
    non_manifold_edges: int
    non_manifold_vertices: int
    unreferenced_vertices: int
    is_closed: bool
    is_edge_manifold: bool
    is_vertex_manifold: bool
    is_oriented: bool
    genus: int | None
    face_components: Int64Array

    @property
    def is_manifold(self) -> bool:
        """Edge- and vertex-manifold."""
        return self.is_edge_manifold and self.is_vertex_manifold


def topology(mesh: MeshLike) -> Topology:
    """Topology of a polygon mesh.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)

    Returns
    -------
    Topology
        See :class:`Topology` for the definitions. An empty mesh has all counts
        0 and is not closed. Non-manifold and non-orientable meshes get answers.

    Examples
    --------
    >>> import shapequery as sq
    >>> t = sq.topology(sq.primitives.torus())
    >>> t.euler_characteristic, t.genus, t.is_closed
    (0, 1, True)
    """
    t = _core.topology(*as_mesh(mesh)._core_args)
    return Topology(**{f.name: getattr(t, f.name) for f in fields(Topology)})
