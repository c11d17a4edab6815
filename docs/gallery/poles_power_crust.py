"""Poles and the power crust of 30,000 samples of a knotted tube.

Left: the inner poles (the centres of the inner polar balls B_I, coloured by radius).
The largest balls (yellow) sit on the tube's core curve. The model is a faceted tube
(non-planar quads), whose medial axis also has a thin sheet running towards every
edge between facets: the smaller balls (dark) lie on those sheets.
Right: the power crust, the surface reconstructed from the samples alone (no normals,
no mesh): a closed polygon mesh of genus 1, like the knot.

Run: python docs/gallery/poles_power_crust.py   (writes docs/_static/gallery/poles_power_crust.png)
"""

import numpy as np
import shapequery as sq
from _render import data_mesh, draw_mesh, frame, plt, save

knot = data_mesh("trimesh/quadknot.obj")
points, _ = sq.sample_surface(knot, 30_000, seed=0)
scale = np.linalg.norm(knot.vertices.max(axis=0) - knot.vertices.min(axis=0))
points = points + np.random.default_rng(0).normal(scale=1e-6 * scale, size=points.shape)

crust = sq.power_crust(points)
inner = crust.labels > 0
centres, radii = crust.poles.centers[inner], crust.poles.radii[inner]
t = sq.topology(crust.mesh)
print(f"{len(points)} samples, {len(crust.labels)} poles ({inner.sum()} inner, "
      f"{crust.n_unlabeled} unlabeled); crust {crust.mesh.n_faces} faces, closed {t.is_closed}, "
      f"genus {t.genus}; power shape chi {crust.power_shape.euler_characteristic}")

fig = plt.figure(figsize=(9, 4.3), dpi=100)
ax = fig.add_subplot(1, 2, 1, projection="3d")
order = np.argsort(centres @ np.array([0.5, 0.87, -0.45]))  # far ones first
low, high = np.percentile(radii, [2, 98])
scatter = ax.scatter(*centres[order].T, c=radii[order], s=1.5, cmap="viridis", vmin=low,
                     vmax=high, depthshade=False)
fig.colorbar(scatter, ax=ax, shrink=0.55, pad=0.0, label="inner polar ball radius")
frame(ax, knot.vertices, elev=30, azim=-60, zoom=1.3)
ax.set_title(f"{inner.sum()} inner poles (B_I) of {len(points)} samples", fontsize=9.5)

ax2 = fig.add_subplot(1, 2, 2, projection="3d")
draw_mesh(ax2, crust.mesh, color="#d5dbe3", ambient=0.4)
frame(ax2, knot.vertices, elev=30, azim=-60, zoom=1.3)
ax2.set_title(f"power crust: {crust.mesh.n_faces} faces, "
              f"{'closed' if t.is_closed else 'open'}, genus {t.genus}",
              fontsize=9.5)
fig.subplots_adjust(left=0, right=1, top=0.92, bottom=0.0, wspace=0.0)
save(fig, "poles_power_crust")
