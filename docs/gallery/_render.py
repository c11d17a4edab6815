"""Shared helpers of the gallery scripts: a headless shaded renderer and the PNG writer.

matplotlib's 3-D axes draw polygons in depth order (painter's algorithm); each face
gets Lambert shading from one light, which is enough for the convex-ish shapes shown.
"""

from __future__ import annotations

import io
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import shapequery as sq  # noqa: E402
from matplotlib.colors import to_rgba  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection  # noqa: E402
from PIL import Image  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
OUT = REPO / "docs" / "_static" / "gallery"
LIGHT = np.array([0.35, -0.55, 0.75]) / np.linalg.norm([0.35, -0.55, 0.75])
MAX_BYTES = 150_000


def data_mesh(name: str) -> sq.Mesh:
    """A vendored test mesh by its name in the mesh folder, e.g. "trimesh/quadknot.obj"."""
    folders = [REPO / "tests" / "data" / "meshes",  # the vendored copies
               REPO.parent / "shared" / "data" / "meshes",  # beside a checkout
               REPO.parents[1] / "shared" / "data" / "meshes"]  # beside a worktree folder
    for folder in folders:
        if (folder / name).is_file():
            return sq.load(folder / name)
    sys.exit(f"{name} not found in any of {[str(f) for f in folders]}")


def shade(normals: np.ndarray, colors: np.ndarray, ambient: float = 0.35) -> np.ndarray:
    """RGBA colours lit by LIGHT: ambient + diffuse * max(0, n . light), both sides lit."""
    lambert = np.abs(normals @ LIGHT)
    k = ambient + (1 - ambient) * lambert
    out = np.array(colors, dtype=float, copy=True)
    out[:, :3] = np.clip(out[:, :3] * k[:, None], 0, 1)
    return out


def draw_mesh(ax, mesh: sq.Mesh, face_colors=None, *, color="#c9d6e3", edges=None,
              alpha: float = 1.0, linewidth: float = 0.2, ambient: float = 0.35) -> None:
    """Shaded polygons of `mesh` on a 3-D axes; `face_colors` (m, 4) override `color`."""
    polygons = [mesh.vertices[f] for f in mesh.faces]
    base = (np.tile(to_rgba(color), (mesh.n_faces, 1)) if face_colors is None
            else np.asarray(face_colors, dtype=float))
    rgba = shade(sq.face_normals(mesh), base, ambient)
    rgba[:, 3] = alpha
    ax.add_collection3d(Poly3DCollection(polygons, facecolors=rgba,
                                         edgecolors=edges or "none", linewidths=linewidth))


def draw_segments(ax, segments: np.ndarray, color, linewidth: float = 1.0) -> None:
    ax.add_collection3d(Line3DCollection(segments, colors=color, linewidths=linewidth))


def frame(ax, points: np.ndarray, *, elev: float = 28, azim: float = -60,
          margin: float = 0.02, zoom: float = 1.25) -> None:
    """Equal scale on all axes around `points`, no axes drawn."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2 * (1 + margin)
    for set_lim, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        set_lim(c - half, c + half)
    ax.set_box_aspect((1, 1, 1), zoom=zoom)
    ax.view_init(elev=elev, azim=azim)
    ax.set_axis_off()


def save(fig, name: str) -> Path:
    """Write docs/_static/gallery/<name>.png and check its size.

    Full colour when that fits in MAX_BYTES, else quantized to 256 colours.
    """
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=fig.dpi, facecolor="white")
    plt.close(fig)
    image = Image.open(buffer).convert("RGB")
    OUT.mkdir(parents=True, exist_ok=True)
    path = OUT / f"{name}.png"
    image.save(path, optimize=True)
    if path.stat().st_size > MAX_BYTES:
        image.quantize(colors=256, method=Image.Quantize.MEDIANCUT).save(path, optimize=True)
    size = path.stat().st_size
    print(f"wrote {path.relative_to(REPO)} ({size // 1000} kB)")
    if size > MAX_BYTES:
        sys.exit(f"{path} is {size} bytes, above the gallery's {MAX_BYTES}")
    return path
