"""Amenta & Kolluri's Figures 1 and 2, reproduced on samples of a real mesh.

Run: python examples/paper_figures.py [OUTDIR]   (default docs/; needs the figures extra,
pip install ".[figures]": pyvista and scipy, rendering offscreen through VTK's EGL or OSMesa)

Figure 1 (docs/paper_figure1.png): left, the union of all inner Voronoi balls B_V (every
Voronoi vertex of the samples inside the mesh, with its Voronoi ball); right, the union of
the inner polar balls B_I alone. The balls of B_V that stick out of the union of B_I are
drawn in orange: small balls centred near the surface, on the circumcentres of flat
Delaunay tetrahedra, the "warts" of the paper's caption. They come from the discretisation,
not from noise (the samples here are exact), and appear at any sampling density.

Figure 2 (docs/paper_figure2.png): the dual shape of B_I, Edelsbrunner's weighted alpha
shape at alpha = 0, homotopy equivalent to the solid (Theorem 14): its triangles shaded,
its edges that bound no triangle drawn as lines. Each panel is one function of
(plotter, Scene); a figure is a list of panels, so a panel is added in a few lines.

The model is Keenan Crane's cow "spot" (public domain, tests/data/meshes/common3d), its
surface sampled area-uniformly; B_I is labelled by the point-in-mesh test, as B_V is.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyvista as pv
import shapequery as sq
from PIL import Image
from scipy.spatial import cKDTree

REPO = Path(__file__).resolve().parents[1]
MESH = REPO / "tests" / "data" / "meshes" / "common3d" / "spot_quadrangulated.obj"
SAMPLES = 3000
#: Pixels of one panel; the README shows the figures at about 900 pixels wide.
PANEL = (800, 700)
#: Seen from the cow's left and a little in front and above (the model is y-up, facing +z).
VIEW = np.array([0.85, 0.3, 0.45])
DISTANCE = 3.7
BALL = "#d9c6a5"
WART = "#e8743b"
SHAPE = "#9fb8d3"


@dataclass(frozen=True)
class Scene:
    """What the panels draw: the samples, B_V and B_I."""

    points: np.ndarray
    voronoi_balls: sq.Balls
    inner_balls: sq.Balls


def scene(mesh: sq.Mesh, count: int = SAMPLES) -> Scene:
    points = sq.sample_surface(mesh, count, seed=0).points
    return Scene(np.asarray(points), sq.voronoi_balls(points, mesh),
                 sq.inner_balls(points, mesh=mesh))


def _spheres(balls: sq.Balls, resolution: int = 20) -> pv.PolyData:
    """One triangulated sphere per ball: the z-buffer draws their union's boundary."""
    cloud = pv.PolyData(np.asarray(balls.centers))
    cloud["radius"] = np.asarray(balls.radii)
    unit = pv.Sphere(radius=1.0, theta_resolution=resolution, phi_resolution=resolution)
    return cloud.glyph(scale="radius", orient=False, geom=unit)


def _warts(bv: sq.Balls, bi: sq.Balls, directions: int = 48) -> np.ndarray:
    """Which balls of B_V stick out of the union of B_I by more than 0.2% of the diagonal
    (tested at ``directions`` points of each sphere, a Fibonacci lattice)."""
    k = np.arange(directions) + 0.5
    z = 1 - 2 * k / directions
    phi = np.pi * (1 + 5**0.5) * k
    unit = np.column_stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z])
    centers, radii = np.asarray(bv.centers), np.asarray(bv.radii)
    probes = (centers[:, None, :] + radii[:, None, None] * unit[None]).reshape(-1, 3)
    # outside the union: outside each of the 32 balls of B_I with the nearest centres (the
    # exact union_distance takes minutes on half a million probes)
    near = cKDTree(np.asarray(bi.centers)).query(probes, k=32)[1]
    gap = np.linalg.norm(probes[:, None, :] - np.asarray(bi.centers)[near], axis=2)
    outside = (gap - np.asarray(bi.radii)[near]).min(axis=1).reshape(len(radii), directions)
    diagonal = float(np.linalg.norm(np.ptp(centers, axis=0)))
    return np.asarray(outside.max(axis=1) > 2e-3 * diagonal)


def voronoi_balls_panel(plotter: pv.Plotter, s: Scene) -> str:
    """Figure 1, left: the union of all inner Voronoi balls; orange where it sticks out of
    the union of B_I."""
    wart = _warts(s.voronoi_balls, s.inner_balls)
    bv = s.voronoi_balls
    plotter.add_mesh(_spheres(sq.Balls(bv.centers[~wart], bv.radii[~wart])), color=BALL,
                     smooth_shading=True)
    plotter.add_mesh(_spheres(sq.Balls(bv.centers[wart], bv.radii[wart])), color=WART,
                     smooth_shading=True)
    return (f"all {len(bv):,} inner Voronoi balls B_V\n"
            f"(orange: the {int(wart.sum()):,} outside the union of B_I, the warts)")


def inner_balls_panel(plotter: pv.Plotter, s: Scene) -> str:
    """Figure 1, right: the union of the inner polar balls B_I."""
    plotter.add_mesh(_spheres(s.inner_balls), color=BALL, smooth_shading=True)
    return f"the {len(s.inner_balls):,} inner polar balls B_I"


def dual_shape_panel(plotter: pv.Plotter, s: Scene) -> str:
    """Figure 2, left: the dual shape of B_I (triangles shaded, free edges as lines)."""
    k = sq.dual_shape(s.inner_balls.centers, s.inner_balls.radii)
    points = np.asarray(k.points)
    triangles = np.asarray(k.triangles)
    if len(triangles):
        faces = np.hstack([np.full((len(triangles), 1), 3), triangles]).ravel()
        plotter.add_mesh(pv.PolyData(points, faces=faces), color=SHAPE, smooth_shading=False)
    covered = {tuple(sorted(e)) for t in triangles.tolist()
               for e in ((t[0], t[1]), (t[1], t[2]), (t[0], t[2]))}
    free = np.array([e for e in np.asarray(k.edges).tolist() if tuple(sorted(e)) not in covered],
                    dtype=np.int64).reshape(-1, 2)
    if len(free):
        lines = np.hstack([np.full((len(free), 1), 2), free]).ravel()
        plotter.add_mesh(pv.PolyData(points, lines=lines), color="#33485e", line_width=2)
    return (f"dual shape of B_I: {len(k.vertices):,} V, {len(k.edges):,} E, "
            f"{len(k.triangles):,} F, {len(k.tetrahedra):,} T\n"
            f"Euler characteristic {k.euler_characteristic} (a ball: 1)")


Panel = Callable[[pv.Plotter, Scene], str]
FIGURE_1: list[Panel] = [voronoi_balls_panel, inner_balls_panel]
FIGURE_2: list[Panel] = [dual_shape_panel]


def render(panels: list[Panel], s: Scene, path: Path) -> None:
    plotter = pv.Plotter(off_screen=True, shape=(1, len(panels)), border=False,
                         window_size=(PANEL[0] * len(panels), PANEL[1]))
    lo, hi = s.points.min(axis=0), s.points.max(axis=0)
    center = (lo + hi) / 2
    eye = center + DISTANCE * float(np.linalg.norm(hi - lo)) / 2 * VIEW / np.linalg.norm(VIEW)
    for i, panel in enumerate(panels):
        plotter.subplot(0, i)
        title = panel(plotter, s)
        plotter.add_text(title, position="upper_edge", font_size=13, color="black")
        plotter.camera_position = [tuple(eye), tuple(center), (0.0, 1.0, 0.0)]  # same in each
        plotter.enable_lightkit()
    save_png(plotter, path)


def save_png(plotter: pv.Plotter, path: Path) -> None:
    """The plotter's picture on white, in 256 colours (a third of the bytes, the same look)."""
    plotter.set_background("white")
    image = Image.fromarray(plotter.screenshot(return_img=True))
    plotter.close()
    image.quantize(colors=256).save(path, optimize=True)
    print(f"wrote {path} ({path.stat().st_size:,} bytes)")


def main() -> None:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "docs"
    out.mkdir(parents=True, exist_ok=True)
    s = scene(sq.load(MESH))
    print(f"{len(s.points)} samples of {MESH.name}: {len(s.voronoi_balls)} inner Voronoi balls "
          f"B_V against {len(s.inner_balls)} inner polar balls B_I "
          f"({len(s.voronoi_balls) / len(s.inner_balls):.2f}x; the paper: 10,093 against 2,931)")
    render(FIGURE_1, s, out / "paper_figure1.png")
    render(FIGURE_2, s, out / "paper_figure2.png")


if __name__ == "__main__":
    main()
