"""The whole medial-axis pipeline in one call: :func:`medial_axis`.

poles -> labels (the power crust's propagation, or a closed mesh, or oriented normals)
-> the power crust and the power shape (one regular triangulation of the poles) ->
the inner balls B_I -> their dual shape (the weighted alpha shape at alpha = 0) and
the exact medial axis M_I of their union.
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import TextIO, TypeVar

import numpy as np
from numpy.typing import ArrayLike

from . import _scale
from ._errors import DegenerateInputError
from ._mesh import Mesh
from ._shapes import Balls, SimplicialComplex, UnionMedialAxis
from ._typing import BoolArray, Float64Array, Int8Array, MeshLike
from ._validate import flag, points_array, progress_stream
from .crust import power_crust
from .io import save, save_balls, save_complex
from .poles import Poles
from .poles import poles as compute_poles
from .topology import topology
from .union import dual_shape, union_medial_axis

__all__ = ["MedialAxis", "medial_axis"]

T = TypeVar("T")

#: A stage running longer than this (seconds) gets a progress line on stderr.
PROGRESS_AFTER = 1.0


@dataclass(frozen=True)
class MedialAxis:
    """The medial-axis approximations of a surface sample (see :func:`medial_axis`).

    Attributes
    ----------
    points : (n, 3) float64
        The samples.
    poles : Poles
        The poles (``centers``, ``radii``, ``sample_poles``, ``from_box``).
    labels : (m,) int8
        Per pole: +1 inner, -1 outer, 0 unlabeled.
    confidence : (m,) float64
        The labeling's confidence per pole, in [0, 1].
    label_method : {"power_crust", "mesh", "normals"}
    inner_balls : Balls
        B_I: the inner polar balls (the discrete medial axis transform).
    power_shape : SimplicialComplex
        The regular triangulation of the poles restricted to the inner poles (over
        ``poles.centers``): powercrust's simplified medial axis.
    dual_shape : SimplicialComplex
        The dual complex of the union of the inner balls (over ``inner_balls.centers``),
        homotopy equivalent to the union (Amenta & Kolluri, Theorem 14); empty when
        the inner balls do not span 3-D (fewer than 4, or coplanar).
    union_medial_axis : UnionMedialAxis or None
        M_I, the exact medial axis of the union of the inner balls (its sheets as
        polygons, each point with its medial radius), homotopy equivalent to the
        solid on a dense sample (Theorem 14), the paper's Figure 2 (right); only with
        ``union_axis=True`` (None otherwise: its Euler characteristic on some polar
        balls is still off by one or two, an open defect).
    crust : Mesh
        The power crust: polygons between inner and outer power cells.
    timings : dict of str to float
        Seconds per stage, in order.
    deferred : (m,) bool or None
        The poles ``sampling_ratio`` deferred (see :func:`shapequery.power_crust`): not
        in ``inner_balls``, the power shape or the crust. None without it.
    """

    points: Float64Array
    poles: Poles
    labels: Int8Array
    confidence: Float64Array
    label_method: str
    inner_balls: Balls
    power_shape: SimplicialComplex
    dual_shape: SimplicialComplex
    union_medial_axis: UnionMedialAxis | None
    crust: Mesh
    timings: dict[str, float] = field(default_factory=dict)
    deferred: BoolArray | None = None

    @property
    def n_unlabeled(self) -> int:
        """Poles left unlabeled (0 on a good sample)."""
        return int(np.count_nonzero(self.labels == 0))

    def summary(self, indent: str = "") -> str:
        """Counts, Euler characteristics, the crust's topology and the timings, one per line.

        Shared by ``shapequery medial-axis`` and ``shapequery report``.
        """
        labels = self.labels
        t = topology(self.crust)
        genus = t.genus if t.genus is not None else "undefined"
        rows = [
            ("samples", f"{len(self.points)}"),
            ("poles", f"{len(labels)} ({int((labels > 0).sum())} inner, "
                      f"{int((labels < 0).sum())} outer, {self.n_unlabeled} unlabeled; "
                      f"labels by {self.label_method}"
                      + ("" if self.deferred is None
                         else f"; {int(np.count_nonzero(self.deferred))} deferred") + ")"),
            ("inner balls B_I", f"{len(self.inner_balls)}"),
        ]
        for label, k in (("power shape", self.power_shape), ("dual shape", self.dual_shape)):
            rows.append((label, f"{len(k.vertices)} V, {len(k.edges)} E, {len(k.triangles)} F, "
                                f"{len(k.tetrahedra)} T: chi {k.euler_characteristic}"))
        m = self.union_medial_axis
        if m is not None:
            rows.append(("medial axis M_I", f"{len(m.points)} V, {len(m.edges)} E, "
                                            f"{m.n_polygons} polygons ({len(m.triangles)} F): "
                                            f"chi {m.euler_characteristic}"))
        rows.append(("power crust", f"{t.faces} faces, closed {t.is_closed}, {t.components} "
                                    f"components, genus {genus}, chi {t.euler_characteristic}"))
        rows.append(("stages", ", ".join(f"{k} {v:.3f} s" for k, v in self.timings.items())))
        return "\n".join(f"{indent}{label:<18} {text}" for label, text in rows)

    def save(self, outdir: str | os.PathLike[str]) -> dict[str, str]:
        """Write the results for viewers into ``outdir`` (created if needed).

        Files: ``inner_balls.ply`` (centres with a ``radius`` property), ``poles.ply``
        (every pole with ``radius``, ``label``, ``confidence``, ``from_box``),
        ``power_shape.ply``, ``dual_shape.ply`` and, when computed,
        ``union_medial_axis.ply`` (vertices, edges, triangles; the axis's polygons
        fanned), ``crust.ply`` (the polygon mesh);
        with ``sampling_ratio``, ``poles.ply`` also has ``deferred``.

        Returns
        -------
        dict of str to str
            File kind -> path written.
        """
        os.makedirs(outdir, exist_ok=True)
        paths = {k: os.path.join(os.fspath(outdir), f"{k}.ply")
                 for k in ("inner_balls", "poles", "power_shape", "dual_shape",
                           "union_medial_axis", "crust")
                 if k != "union_medial_axis" or self.union_medial_axis is not None}
        save_balls(paths["inner_balls"], self.inner_balls)
        properties = {"label": self.labels, "confidence": self.confidence,
                      "from_box": np.asarray(self.poles.from_box, dtype=bool)}
        if self.deferred is not None:
            properties["deferred"] = self.deferred
        save_balls(paths["poles"], Balls(self.poles.centers, self.poles.radii),
                   properties=properties)
        save_complex(paths["power_shape"], self.power_shape)
        save_complex(paths["dual_shape"], self.dual_shape)
        if self.union_medial_axis is not None:
            save_complex(paths["union_medial_axis"], self.union_medial_axis)
        save(paths["crust"], self.crust)
        return paths


def medial_axis(
    points: ArrayLike,
    *,
    mesh: MeshLike | None = None,
    normals: ArrayLike | None = None,
    threads: int | None = None,
    progress: bool | TextIO = False,
    sampling_ratio: float | None = None,
    union_axis: bool = False,
) -> MedialAxis:
    """Poles, labels, inner balls, power crust, power shape, dual shape and M_I of a sample.

    Parameters
    ----------
    points : (n, 3) float array-like
        Samples of a closed surface (at least 5, not coplanar, no exact duplicates);
        a little noise avoids the exact-arithmetic slow path of cospherical input.
    mesh : Mesh, optional
        A closed mesh the samples lie on: poles are labeled by the point-in-mesh test.
    normals : (n, 3) float array-like, optional
        Oriented outward normals at the samples: poles are labeled by the side of the
        sample's tangent plane. With neither, the power crust's labeling is used.
    threads : int, optional
        Worker threads of the triangulations (None: all cores).
    progress : bool or text stream
        Report the stages that take longer than a second (on stderr, or the stream).
    sampling_ratio : float, optional
        For noisy samples: defer the poles whose balls are small against the sample
        spacing or whose labels conflict, as :func:`shapequery.power_crust` does (0.4
        suits noise up to a fifth of the spacing); the deferred poles are left out of
        ``inner_balls`` and the dual shape too. None (default): none deferred.
    union_axis : bool
        Also compute M_I (:func:`shapequery.union_medial_axis` of the inner balls).
        Off by default: on some polar balls its Euler characteristic is still off by
        one or two (sphere and torus at 3,000 samples; an open defect).

    Returns
    -------
    MedialAxis
        With ``timings`` per stage: ``poles``, ``power_crust`` (labels, crust and power
        shape from one regular triangulation of the poles), ``inner_balls``,
        ``dual_shape``, and ``union_medial_axis`` when computed.

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> rng = np.random.default_rng(0)                     # 3000 samples of a torus
    >>> u, v = rng.random((2, 3000)) * 2 * np.pi              # (R = 1, r = 0.4)
    >>> points = np.column_stack([(1 + 0.4 * np.cos(v)) * np.cos(u),
    ...                           (1 + 0.4 * np.cos(v)) * np.sin(u), 0.4 * np.sin(v)])
    >>> ma = sq.medial_axis(points + rng.normal(scale=1e-5, size=points.shape))
    >>> b = ma.inner_balls                                    # near the core circle, radius r
    >>> core = np.hypot(np.hypot(b.centers[:, 0], b.centers[:, 1]) - 1, b.centers[:, 2])
    >>> bool(np.median(core) < 1e-3), bool(np.median(np.abs(b.radii - 0.4)) < 1e-3)
    (True, True)
    >>> ma.dual_shape.euler_characteristic, sq.topology(ma.crust).genus   # a solid torus
    (0, 1)
    """
    samples = points_array(points, "points")
    union_axis = flag(union_axis, "union_axis")
    stream: TextIO | None = progress_stream(progress)
    timings: dict[str, float] = {}
    stages = 5 if union_axis else 4

    def stage(k: int, name: str, fn: Callable[[], T]) -> T:
        with _progress(stream, f"[{k}/{stages}] {name}") as done:
            start = time.perf_counter()
            result = fn()
            timings[name] = time.perf_counter() - start
            done(timings[name])
        return result

    p = stage(1, "poles", lambda: compute_poles(samples, threads=threads))
    crust = stage(2, "power_crust", lambda: power_crust(
        samples, poles=p, mesh=mesh, normals=normals, threads=threads,
        sampling_ratio=sampling_ratio))
    method = "mesh" if mesh is not None else "normals" if normals is not None else "power_crust"

    def inner() -> Balls:
        keep = np.flatnonzero((crust.labels > 0) & ~crust.deferred)
        return Balls(np.ascontiguousarray(p.centers[keep]), np.ascontiguousarray(p.radii[keep]))

    balls = stage(3, "inner_balls", inner)
    def make_dual() -> SimplicialComplex:
        try:
            # at the samples' scale near 1: radii of samples beyond about 1e154 square to
            # inf (the combinatorics do not depend on the scale)
            k = _scale.exponent(samples)
            d = dual_shape(_scale.down(balls.centers, k), _scale.down(balls.radii, k))
            return d if not k else SimplicialComplex(balls.centers, d.vertices, d.edges,
                                                      d.triangles, d.tetrahedra)
        except DegenerateInputError:  # fewer than 4 inner balls, or coplanar ones
            return _empty_complex(balls.centers)

    dual = stage(4, "dual_shape", make_dual)
    axis = (stage(5, "union_medial_axis", lambda: union_medial_axis(balls.centers, balls.radii))
            if union_axis else None)
    return MedialAxis(samples, p, crust.labels, crust.confidence, method, balls,
                      crust.power_shape, dual, axis, crust.mesh, timings,
                      None if sampling_ratio is None else crust.deferred)


def _empty_complex(points: Float64Array) -> SimplicialComplex:
    return SimplicialComplex(points, np.zeros(0, np.int64), np.zeros((0, 2), np.int64),
                             np.zeros((0, 3), np.int64), np.zeros((0, 4), np.int64))


@contextmanager
def _progress(stream: TextIO | None, label: str) -> Iterator[Callable[[float], None]]:
    """A line on ``stream`` for a stage that runs longer than PROGRESS_AFTER seconds:
    the elapsed time, refreshed while the (GIL-free) C++ work runs, then the total."""
    if stream is None:
        yield lambda seconds: None
        return
    stop = threading.Event()
    shown = threading.Event()
    start = time.perf_counter()
    frames = "|/-\\"

    def tick() -> None:
        if stop.wait(PROGRESS_AFTER):
            return
        shown.set()
        i = 0
        while not stop.wait(0.2):
            stream.write(f"\r{label} {frames[i % 4]} {time.perf_counter() - start:6.1f} s")
            stream.flush()
            i += 1

    worker = threading.Thread(target=tick, daemon=True)
    worker.start()
    seconds: list[float] = []
    try:
        yield seconds.append
    finally:
        stop.set()
        worker.join()
        if shown.is_set():
            total = seconds[0] if seconds else time.perf_counter() - start
            stream.write(f"\r{label} done in {total:.1f} s\n")
            stream.flush()
