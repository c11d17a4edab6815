"""shapequery in a dozen lines: the lecture's vertex normals, Descartes' theorem, topology.

Run: python examples/quickstart.py [MESH]   (a PLY, OBJ, OFF or STL file; default: a torus)
"""

import sys

import numpy as np

import shapequery as sq

mesh = sq.load(sys.argv[1]) if len(sys.argv) > 1 else sq.primitives.torus()
print(mesh)

t = sq.topology(mesh)
print(f"chi = {t.euler_characteristic}, genus = {t.genus}, components = {t.components}, "
      f"boundary loops = {t.boundary_loops}, closed = {t.is_closed}")

# Descartes / Gauss-Bonnet: the deficits sum to 2 pi chi, boundary or not.
deficits = sq.angle_deficits(mesh)
print(f"sum of deficits = {deficits.sum():.9f}, 2 pi chi = {2 * np.pi * t.euler_characteristic:.9f}")

# The lecture's four vertex normals, and how far the others are from method 3.
angle = sq.vertex_normals(mesh, weighting="angle")
for weighting in ("uniform", "area", "area_per_vertex"):
    other = sq.vertex_normals(mesh, weighting=weighting)
    cos = np.clip(np.einsum("ij,ij->i", angle, other), -1, 1)
    print(f"{weighting:>16} vs angle: max {np.degrees(np.arccos(cos)).max():.3f} degrees")
