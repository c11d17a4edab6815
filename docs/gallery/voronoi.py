"""Clipped Voronoi diagrams: cells as closed convex polygons and polyhedra.

Left: the Voronoi diagram of 150 random points clipped to a hexagon (a square cut by
two half-spaces), cells coloured by area; the areas sum to the hexagon's. Points
outside the hexagon keep the part of their cell inside it (often empty).
Right: the 3-D Voronoi cells of 24 random points clipped to a cube with one corner cut
off, each shrunk towards its centroid so that the cells stand apart.

Run: python docs/gallery/voronoi.py   (writes docs/_static/gallery/voronoi.png)
"""

import numpy as np
import shapequery as sq
from _render import frame, plt, save, shade
from matplotlib.collections import PolyCollection
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

rng = np.random.default_rng(3)
fig = plt.figure(figsize=(9, 4.3), dpi=100)

# 2-D: the unit square cut by x + y <= 1.6 and x - y <= 0.7 (rows a . x <= b)
points = rng.random((150, 2))
v = sq.voronoi(points, bounds=([0, 0], [1, 1]), halfspaces=[[1, 1, 1.6], [1, -1, 0.7]])
cells = v.cells
polygons, areas = [], []
for i in range(len(points)):
    corners = cells.vertices[cells.vertex_offsets[i]:cells.vertex_offsets[i + 1]]
    if len(corners) >= 3:  # points outside the hexagon have empty cells
        centre = corners.mean(axis=0)
        order = np.argsort(np.arctan2(*(corners - centre).T[::-1]))  # convex: sort by angle
        polygons.append(corners[order])
        areas.append(cells.volumes[i])
ax = fig.add_subplot(1, 2, 1)
collection = PolyCollection(polygons, array=np.array(areas), cmap="YlGnBu",
                            edgecolors="#1b2631", linewidths=0.6)
ax.add_collection(collection)
inside = np.isin(np.arange(len(points)), np.flatnonzero(cells.volumes > 0))
ax.plot(*points[inside].T, ".", color="#922b21", markersize=3)
ax.set_xlim(-0.02, 1.02), ax.set_ylim(-0.02, 1.02), ax.set_aspect("equal"), ax.set_axis_off()
fig.colorbar(collection, ax=ax, shrink=0.6, pad=0.02, label="cell area")
ax.set_title(f"2-D, clipped to a hexagon: areas sum to {cells.volumes.sum():.12g}\n"
             f"(the hexagon: {1 - 0.4**2 / 2 - 0.3**2 / 2:.12g})", fontsize=9.5)

# 3-D: the unit cube without the corner x + y + z > 2.2
seeds = rng.random((24, 3))
v3 = sq.voronoi(seeds, bounds=([0, 0, 0], [1, 1, 1]), halfspaces=[[1, 1, 1, 2.2]])
c3 = v3.cells
ax2 = fig.add_subplot(1, 2, 2, projection="3d")
elev, azim = np.radians(24), np.radians(-58)
eye = np.array([np.cos(elev) * np.cos(azim), np.cos(elev) * np.sin(azim), np.sin(elev)])
palette = plt.get_cmap("tab20")
for i in range(len(seeds)):
    if c3.volumes[i] == 0:
        continue
    # One collection per cell, its back faces culled: matplotlib then orders whole
    # cells by depth, which is right for convex cells that stand apart.
    centroid = c3.centroids[i]
    faces, normals = [], []
    for face in c3.faces(i):
        polygon = centroid + 0.7 * (c3.vertices[face] - centroid)
        n = np.cross(polygon[1] - polygon[0], polygon[2] - polygon[0])  # outward: ccw outside
        if n @ eye > 0:
            faces.append(polygon)
            normals.append(n / np.linalg.norm(n))
    colours = np.tile(palette(i % 20), (len(faces), 1))
    ax2.add_collection3d(Poly3DCollection(faces, facecolors=shade(np.array(normals), colours, 0.45),
                                          edgecolors="#00000055", linewidths=0.3))
frame(ax2, np.array([[0, 0, 0], [1, 1, 1]]), elev=24, azim=-58, zoom=1.25)
ax2.set_title(f"3-D, {len(seeds)} cells clipped to a cube with a corner cut off:\n"
              f"volumes sum to {c3.volumes.sum():.12g} (1 - 0.8\u00b3/6 = {1 - 0.8**3 / 6:.12g})",
              fontsize=9.5)
fig.subplots_adjust(left=0.01, right=0.99, top=0.88, bottom=0.02, wspace=0.05)
save(fig, "voronoi")
