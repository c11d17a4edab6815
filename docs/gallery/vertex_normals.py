"""Vertex normals: the angle-weighted normals of a torus, and where the weightings disagree.

Left: the lecture's method 3 (angle-weighted) normals of a coarse quad torus.
Right: trimesh's rabbit model (triangles, quads and 16-gons): the angle between the
area-weighted (method 2) and the angle-weighted normal at every vertex. They differ
where faces of very different sizes meet (the 16-gon discs), and only the angle
weighting ignores how a polygon is split.

Run: python docs/gallery/vertex_normals.py   (writes docs/_static/gallery/vertex_normals.png)
"""

import numpy as np
import shapequery as sq
from _render import data_mesh, draw_mesh, frame, plt, save

fig = plt.figure(figsize=(9, 4), dpi=100)

torus = sq.primitives.torus(1.0, 0.45, major_segments=28, minor_segments=14)
normals = sq.vertex_normals(torus)  # weighting="angle"
ax = fig.add_subplot(1, 2, 1, projection="3d")
draw_mesh(ax, torus, edges="#44556688", color="#d9e2ec")
# Arrows only where nothing can hide them: facing the viewer, on the outer or upper
# half of the tube (matplotlib draws them over the surface, not depth-sorted with it).
view = np.array([-0.45, -0.77, 0.45])
ring = np.hypot(torus.vertices[:, 0], torus.vertices[:, 1])
front = (normals @ view > 0) & ((ring > 1.0) | (torus.vertices[:, 2] > 0.3))
base, tip = torus.vertices[front], normals[front] * 0.22
ax.quiver(*base.T, *tip.T, color="#c0392b", linewidth=0.8, arrow_length_ratio=0.25)
frame(ax, torus.vertices, elev=27, azim=-120)
ax.set_title("angle-weighted vertex normals (method 3)", fontsize=10)

rabbit = data_mesh("trimesh/rabbit.obj")
angle = sq.vertex_normals(rabbit, weighting="angle")
area = sq.vertex_normals(rabbit, weighting="area")
degrees = np.degrees(np.arccos(np.clip(np.einsum("ij,ij->i", angle, area), -1, 1)))
# A face takes the mean of its vertices' values.
per_face = np.add.reduceat(degrees[rabbit.indices], rabbit.offsets[:-1]) / rabbit.face_sizes
vmax = 20.0  # most vertices lie far below; the 16-gon discs reach 70 degrees
cmap = plt.get_cmap("viridis")
ax2 = fig.add_subplot(1, 2, 2, projection="3d")
draw_mesh(ax2, rabbit, cmap(np.clip(per_face / vmax, 0, 1)), edges="#00000030",
          linewidth=0.15)
frame(ax2, rabbit.vertices, elev=15, azim=-50, zoom=1.5)
ax2.set_title("angle between area- and angle-weighted normals", fontsize=10)
mappable = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, vmax))
fig.colorbar(mappable, ax=ax2, shrink=0.55, pad=0.0, label="degrees", extend="max")
fig.subplots_adjust(left=0, right=0.97, top=0.95, bottom=0.0, wspace=0.0)
save(fig, "vertex_normals")
print(f"rabbit: max {degrees.max():.1f} deg, median {np.median(degrees):.2f} deg")
