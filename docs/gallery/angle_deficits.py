"""Angle deficits as colour: a closed knotted tube and an open head scan.

The deficit of a vertex is 2*pi (pi on the boundary) minus the sum of its corner
angles: positive where the surface curves like a sphere, negative at saddles. Their sum
is 2*pi*chi (Descartes / Gauss-Bonnet), which each title checks: 0 for the genus-1
knot, -8*pi for the open head with its six boundary loops (the boundary rule, pi minus
the angle sum there, is what makes the sum exact on an open mesh). Both models are
made of non-planar quads, whose corner angles need not add up to 2*pi, so each quad is
split into two (planar) triangles first; the theorem then holds to rounding.

Run: python docs/gallery/angle_deficits.py   (writes docs/_static/gallery/angle_deficits.png)
"""

import numpy as np
import shapequery as sq
from _render import data_mesh, draw_mesh, frame, plt, save

fig = plt.figure(figsize=(9, 4.2), dpi=95)
cmap = plt.get_cmap("RdBu_r")

# (model, a rotation that puts its up axis on z, the view's elevation and azimuth)
upright = np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]])  # y up -> z up, face to -y
models = [("trimesh/quadknot.obj", np.eye(3), (30, -60)),
          ("trimesh/target.obj", upright, (12, -65))]
for column, (name, rotation, view) in enumerate(models):
    quads = data_mesh(name)
    mesh = sq.Mesh(quads.vertices @ rotation.T, [f[[0, k, k + 1]] for f in quads.faces
                                                 for k in range(1, len(f) - 1)])
    deficits = sq.angle_deficits(mesh)
    chi = sq.topology(mesh).euler_characteristic
    per_face = np.add.reduceat(deficits[mesh.indices], mesh.offsets[:-1]) / mesh.face_sizes
    limit = float(np.percentile(np.abs(deficits), 98))
    ax = fig.add_subplot(1, 2, column + 1, projection="3d")
    draw_mesh(ax, mesh, cmap(0.5 + 0.5 * np.clip(per_face / limit, -1, 1)),
              ambient=0.55)
    frame(ax, mesh.vertices, elev=view[0], azim=view[1], zoom=1.35)
    ax.set_title(f"{name.split('/')[1]}: \u03c7 = {chi}, sum of deficits = {deficits.sum():.6g}"
                 f"\n2\u03c0\u03c7 = {2 * np.pi * chi:.6g}", fontsize=9.5)
    mappable = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(-limit, limit))
    fig.colorbar(mappable, ax=ax, shrink=0.5, pad=0.0, extend="both",
                 label="angle deficit (radians)")
    print(f"{name}: chi {chi}, sum {deficits.sum():.3e}, 2 pi chi {2 * np.pi * chi:.6g}")

fig.subplots_adjust(left=0, right=0.97, top=0.94, bottom=0.0, wspace=0.05)
save(fig, "angle_deficits")
