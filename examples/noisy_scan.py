"""The power crust of a real noisy scan, PCL's milk carton, with and without sampling_ratio.

Run: python examples/noisy_scan.py [OUT.png]   (default docs/milk_crust.png; needs the
figures extra, pip install ".[figures]")

The scan (13,704 Kinect points, tests/data/meshes/derived/milk.ply) covers the carton
from one side only, with noise of a few millimetres. Left: the default crust; right: the
crust with ``sampling_ratio=0.4``, which defers the poles whose balls are small against
the sample spacing or whose labels conflict (powercrust's -R). The counts printed are
those of ``shapequery report`` on the same file.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pyvista as pv
import shapequery as sq
from paper_figures import save_png  # examples/, the script's folder

REPO = Path(__file__).resolve().parents[1]
SCAN = REPO / "tests" / "data" / "meshes" / "derived" / "milk.ply"
PANEL = (700, 700)
RATIO = 0.4


def polydata(mesh: sq.Mesh) -> pv.PolyData:
    """A polygon mesh in VTK's cell array form: [size, i0, i1, ...] per face."""
    offsets, indices = np.asarray(mesh.offsets), np.asarray(mesh.indices)
    sizes = np.diff(offsets)
    cells = np.insert(indices, offsets[:-1], sizes)
    return pv.PolyData(np.asarray(mesh.vertices), faces=cells)


def main() -> None:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "docs" / "milk_crust.png"
    points = np.asarray(sq.load(SCAN).vertices)
    plotter = pv.Plotter(off_screen=True, shape=(1, 2), border=False,
                         window_size=(2 * PANEL[0], PANEL[1]))
    lo, hi = points.min(axis=0), points.max(axis=0)
    center = (lo + hi) / 2
    eye = center + 1.6 * float(np.linalg.norm(hi - lo)) * np.array([0.35, -0.45, -0.82])
    for i, ratio in enumerate((None, RATIO)):
        ma = sq.medial_axis(points, sampling_ratio=ratio)
        t = sq.topology(ma.crust)
        option = "default" if ratio is None else f"sampling_ratio={ratio}"
        deferred = 0 if ma.deferred is None else int(ma.deferred.sum())
        print(f"{option}: {len(ma.labels)} poles ({deferred} deferred), crust {ma.crust.n_faces} "
              f"faces, closed {t.is_closed}, {t.components} components, "
              f"chi {t.euler_characteristic}; stages {ma.timings}")
        plotter.subplot(0, i)
        plotter.add_mesh(polydata(ma.crust), color="#c9d6e3", smooth_shading=False)
        plotter.add_text(f"power crust, {option}\n{ma.crust.n_faces:,} faces, "
                         f"{t.components} components", position="upper_edge", font_size=13,
                         color="black")
        plotter.camera_position = [tuple(eye), tuple(center), (0.0, -1.0, 0.0)]
        plotter.enable_lightkit()
    save_png(plotter, out)


if __name__ == "__main__":
    main()
