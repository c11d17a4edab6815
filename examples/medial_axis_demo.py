"""The medial axis of a torus from 20,000 surface samples; renders docs/medial_axis_torus.png.

Run: python examples/medial_axis_demo.py [OUT.png]   (needs matplotlib)

Left: the inner polar balls B_I (centres, coloured by radius): they gather on the torus's
core circle (radius R = 1) with radii near r = 0.4. Right: the power crust, the
reconstructed surface, a closed genus-1 polygon mesh.
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

import shapequery as sq  # noqa: E402

R, r, n = 1.0, 0.4, 20_000
rng = np.random.default_rng(0)
u, v = rng.random((2, 4 * n)) * 2 * np.pi
keep = rng.random(4 * n) < (R + r * np.cos(v)) / (R + r)  # area-uniform on the torus
u, v = u[keep][:n], v[keep][:n]
points = np.column_stack([(R + r * np.cos(v)) * np.cos(u), (R + r * np.cos(v)) * np.sin(u),
                          r * np.sin(v)]) + rng.normal(scale=1e-5, size=(n, 3))

ma = sq.medial_axis(points)
balls = ma.inner_balls
core = np.hypot(np.hypot(balls.centers[:, 0], balls.centers[:, 1]) - R, balls.centers[:, 2])
t = sq.topology(ma.crust)
print(f"{len(balls)} inner balls: distance to the core circle median {np.median(core):.2g}, "
      f"radius median {np.median(balls.radii):.4f} (r = {r})")
print(f"power crust: {ma.crust.n_faces} faces, closed {t.is_closed}, genus {t.genus}; "
      f"dual shape chi = {ma.dual_shape.euler_characteristic}; timings {ma.timings}")

fig = plt.figure(figsize=(9, 4.2), dpi=90)
ax = fig.add_subplot(1, 2, 1, projection="3d")
order = np.argsort(balls.centers[:, 1])
sc = ax.scatter(*balls.centers[order].T, c=balls.radii[order], s=2, cmap="viridis",
                vmin=0.38, vmax=0.41, depthshade=False)
fig.colorbar(sc, ax=ax, shrink=0.6, label="inner ball radius")
ax.set_title(f"inner polar balls B_I ({len(balls)})", fontsize=10)

ax2 = fig.add_subplot(1, 2, 2, projection="3d")
faces = [ma.crust.vertices[f] for f in ma.crust.faces]
normals = sq.face_normals(ma.crust)
shade = 0.35 + 0.65 * np.clip(normals @ np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8]), 0, 1)
ax2.add_collection3d(Poly3DCollection(faces, facecolors=plt.cm.Greys(1 - 0.8 * shade),
                                      edgecolors="none"))
ax2.set_title(f"power crust ({ma.crust.n_faces} faces, genus {t.genus})", fontsize=10)
for a in (ax, ax2):
    a.set_xlim(-1.4, 1.4), a.set_ylim(-1.4, 1.4), a.set_zlim(-1.4, 1.4)
    a.view_init(elev=35, azim=-60)
    a.set_axis_off()
fig.tight_layout()
out = sys.argv[1] if len(sys.argv) > 1 else "docs/medial_axis_torus.png"
fig.savefig(out, dpi=90)
print(f"wrote {out}")
