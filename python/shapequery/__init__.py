"""shapequery: fast, exact answers to the questions one asks a mesh or a point cloud.

Every query takes a :class:`Mesh`, a ``trimesh.Trimesh`` or a ``(vertices, faces)``
pair and returns numpy arrays or frozen records. The work is done in C++
(``shapequery._core``) with the GIL released.
"""

from __future__ import annotations

from . import _core, primitives
from ._errors import (
    ComputationError,
    DegenerateInputError,
    InvalidInputError,
    NotClosedError,
    NotSupportedError,
    ShapeQueryError,
)
from ._mesh import Mesh, as_mesh
from ._shapes import Balls, SimplicialComplex, UnionMedialAxis
from .batch import batch
from .bounds import (
    AxisAlignedBox,
    Ball,
    Circle,
    Cylinder,
    OrientedBox,
    aabb,
    bounding_cylinder,
    bounding_sphere,
    minimal_enclosing_ball,
    minimal_enclosing_circle,
    oriented_bounding_box,
)
from .crust import PoleLabels, PowerCrust, label_poles, power_crust
from .curvature import angle_deficits, gaussian_curvature, vertex_areas
from .diagrams import (
    ClippedCells,
    PowerDiagram,
    Triangulation,
    delaunay,
    power_diagram,
    regular_triangulation,
    voronoi,
)
from .hull import ConvexHull, convex_hull, in_convex_hull
from .io import load, save, save_balls, save_complex
from .mass import (
    Centroid,
    ConvexDecomposition,
    MassProperties,
    centroid,
    contains,
    convex_decomposition,
    mass_properties,
    winding_number,
)
from .medial import PolarBalls, inner_balls, polar_balls, voronoi_balls
from .medial_axis import MedialAxis, medial_axis
from .normals import face_areas, face_normals, vertex_normals
from .poles import Poles, poles
from .sampling import SurfaceSamples, sample_surface
from .topology import Topology, topology
from .union import (
    UnionBoundaryDistance,
    UnionVolume,
    dual_shape,
    union_boundary_distance,
    union_distance,
    union_medial_axis,
    union_volume,
)

__version__: str = _core.__version__

__all__ = [
    "AxisAlignedBox",
    "Ball",
    "Balls",
    "Centroid",
    "Circle",
    "ClippedCells",
    "ComputationError",
    "ConvexDecomposition",
    "ConvexHull",
    "Cylinder",
    "DegenerateInputError",
    "InvalidInputError",
    "MassProperties",
    "MedialAxis",
    "Mesh",
    "NotClosedError",
    "NotSupportedError",
    "OrientedBox",
    "PolarBalls",
    "PoleLabels",
    "Poles",
    "PowerCrust",
    "PowerDiagram",
    "ShapeQueryError",
    "SurfaceSamples",
    "SimplicialComplex",
    "Topology",
    "Triangulation",
    "UnionBoundaryDistance",
    "UnionMedialAxis",
    "UnionVolume",
    "aabb",
    "angle_deficits",
    "as_mesh",
    "batch",
    "bounding_cylinder",
    "bounding_sphere",
    "centroid",
    "contains",
    "convex_decomposition",
    "convex_hull",
    "delaunay",
    "dual_shape",
    "face_areas",
    "face_normals",
    "gaussian_curvature",
    "in_convex_hull",
    "label_poles",
    "inner_balls",
    "load",
    "mass_properties",
    "medial_axis",
    "minimal_enclosing_ball",
    "minimal_enclosing_circle",
    "oriented_bounding_box",
    "power_crust",
    "polar_balls",
    "poles",
    "power_diagram",
    "primitives",
    "regular_triangulation",
    "sample_surface",
    "save",
    "save_balls",
    "save_complex",
    "topology",
    "union_boundary_distance",
    "union_distance",
    "union_medial_axis",
    "union_volume",
    "vertex_areas",
    "vertex_normals",
    "voronoi",
    "voronoi_balls",
    "winding_number",
]
