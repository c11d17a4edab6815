"""The convex hull of a knotted tube, with its minimum-volume box and minimal ball.

Left: the knot inside its convex hull (CGAL quickhull, exact predicates).
Right: the exact minimum-volume oriented box (O'Rourke's theorem), the axis-aligned
box for comparison, and the exact minimal enclosing ball with its support points
(the vertices on its sphere that determine it).

Run: python docs/gallery/bounding_volumes.py   (writes docs/_static/gallery/bounding_volumes.png)
"""

import numpy as np
import shapequery as sq
from _render import data_mesh, draw_mesh, draw_segments, frame, plt, save

knot = data_mesh("trimesh/quadknot.obj")
points = knot.vertices
hull = sq.convex_hull(points)
box = sq.oriented_bounding_box(points)
aabb = sq.aabb(points)
ball = sq.minimal_enclosing_ball(points)


def box_edges(corners: np.ndarray) -> np.ndarray:
    """The 12 edges of a box whose corner i has bit k set when it is on the + side of axis k."""
    return np.array([[corners[i], corners[i | 1 << k]] for i in range(8) for k in range(3)
                     if not i >> k & 1])


def sphere_circles(center: np.ndarray, radius: float, count: int = 7) -> np.ndarray:
    """Segments of the sphere's meridians and parallels, for a wireframe."""
    t = np.linspace(0, 2 * np.pi, 97)
    lines = []
    for phi in np.linspace(0, np.pi, count, endpoint=False):  # meridians
        lines.append(np.column_stack([np.cos(t) * np.cos(phi), np.cos(t) * np.sin(phi), np.sin(t)]))
    for z in np.linspace(-0.75, 0.75, 5):  # parallels
        r = np.sqrt(1 - z * z)
        lines.append(np.column_stack([r * np.cos(t), r * np.sin(t), np.full_like(t, z)]))
    return np.concatenate([np.stack([c[:-1], c[1:]], axis=1) for c in lines]) * radius + center


lo, hi = aabb.lower, aabb.upper
aabb_corners = np.array([[(hi if i >> k & 1 else lo)[k] for k in range(3)] for i in range(8)])

fig = plt.figure(figsize=(9, 4.3), dpi=100)
ax = fig.add_subplot(1, 2, 1, projection="3d")
draw_mesh(ax, knot, color="#e0b36a", ambient=0.45)
draw_mesh(ax, hull.mesh, color="#4a7fb5", alpha=0.18, edges="#1f3b5c66", linewidth=0.4)
frame(ax, hull.vertices, elev=30, azim=-60, zoom=1.3)
ax.set_title(f"convex hull: {hull.mesh.n_faces} triangles, volume {hull.volume:.3g}\n"
             f"(the knot: {sq.mass_properties(knot).volume:.3g})", fontsize=9.5)

ax2 = fig.add_subplot(1, 2, 2, projection="3d")
draw_mesh(ax2, knot, color="#e0b36a", ambient=0.45)
draw_segments(ax2, box_edges(box.corners), "#c0392b", 1.6)
draw_segments(ax2, box_edges(aabb_corners), "#7f8c8d", 0.8)
draw_segments(ax2, sphere_circles(ball.center, ball.radius), "#2e86c1", 0.5)
ax2.scatter(*points[ball.support].T, color="#1b4f72", s=18, depthshade=False)
frame(ax2, np.vstack([box.corners, aabb_corners]), elev=30, azim=-60, zoom=1.65)
ax2.set_title(f"minimal box (red) {box.volume:.3g}, axis-aligned (grey) {aabb.volume:.3g}\n"
              f"minimal ball (blue) radius {ball.radius:.3g}, {len(ball.support)} support points",
              fontsize=9.5)
fig.subplots_adjust(left=0, right=1, top=0.9, bottom=0.0, wspace=0.0)
save(fig, "bounding_volumes")
