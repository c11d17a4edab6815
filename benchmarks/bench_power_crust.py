#!/usr/bin/env python
"""Benchmark the power crust: pole labeling, crust and power shape, against their floor.

    python benchmarks/bench_power_crust.py [--sizes 1e4,1e5] [--mesh libigl/bunny.off]
                                           [--threads 1] [--repeat 1] [--json OUT]

On noisy area-uniform samples of a torus and of a real mesh's surface (each size of
``--sizes``), in one run: ``poles`` (part of the pipeline, for scale), then on those
poles ``regular_triangulation`` (the floor: every labeling and crust needs it),
``power_diagram`` (the triangulation plus all its ridges, for reference),
``label_poles`` and ``power_crust`` (labels, crust and power shape from one
triangulation, worked on in place), and ``power_crust`` with ``merge_degenerate=False``
(faces, vertices and zero-area faces of both). Prints the times, the ratios to the floor, the crust's topology and
the label agreement with the point-in-mesh test (for the real mesh). No other
library labels poles: powercrust (the C program) is measured end to end by
``bench_medial_axis.py``. See benchmarks/README.md.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np
from _common import best_of, loadavg, machine_facts, machine_line  # benchmarks/ is on sys.path
from _samples import DATA, VENDORED, find_mesh, torus_samples

# Sampled where the --mesh is absent: vendored, closed (so the labels have an oracle).
STAND_IN = "trimesh/fixed_top.ply"


def mesh_samples(mesh: Any, n: int, seed: int = 2, noise: float = 1e-4) -> np.ndarray:
    """Area-uniform samples of a mesh (``sq.sample_surface``), noise relative to its diagonal."""
    import shapequery as sq

    p = sq.sample_surface(mesh, n, seed=seed).points
    v = np.asarray(mesh.vertices)
    diag = np.linalg.norm(v.max(0) - v.min(0))
    return p + np.random.default_rng(seed).normal(scale=noise * diag, size=p.shape)


def zero_area_faces(mesh: Any, diagonal: float) -> int:
    """Faces of area below 1e-12 of the squared diagonal (the issue's measure)."""
    import shapequery as sq

    return int(np.sum(sq.face_areas(mesh) < 1e-12 * diagonal**2))


def run(sq: Any, name: str, samples: np.ndarray, mesh: Any, threads: int | None,
        repeat: int) -> dict:
    row: dict[str, Any] = {"dataset": name, "n": len(samples), "load": loadavg()}
    t_poles, poles = best_of(lambda: sq.poles(samples, threads=threads), repeat)
    used = np.unique(poles.sample_poles)
    centers, weights = poles.centers[used], poles.radii[used] ** 2
    row["poles"] = t_poles
    row["n_poles"] = len(used)
    row["regular_triangulation"], _ = best_of(
        lambda: sq.regular_triangulation(centers, weights, threads=threads), repeat)
    row["power_diagram"], _ = best_of(
        lambda: sq.power_diagram(centers, weights, threads=threads), repeat)
    row["label_poles"], labels = best_of(
        lambda: sq.label_poles(samples, poles, threads=threads), repeat)
    row["power_crust"], pc = best_of(
        lambda: sq.power_crust(samples, poles=poles, threads=threads), repeat)
    row["power_crust_unmerged"], raw = best_of(
        lambda: sq.power_crust(samples, poles=poles, threads=threads, merge_degenerate=False),
        repeat)
    diagonal = float(np.linalg.norm(samples.max(0) - samples.min(0)))
    t, t_raw = sq.topology(pc.mesh), sq.topology(raw.mesh)
    row.update(crust_faces_unmerged=raw.mesh.n_faces, crust_vertices=len(pc.mesh.vertices),
               crust_vertices_unmerged=len(raw.mesh.vertices),
               zero_area_faces=zero_area_faces(pc.mesh, diagonal),
               zero_area_faces_unmerged=zero_area_faces(raw.mesh, diagonal),
               genus_unmerged=t_raw.genus, closed_unmerged=bool(t_raw.is_closed),
               area=float(sq.mass_properties(pc.mesh).area),
               area_unmerged=float(sq.mass_properties(raw.mesh).area))
    row.update(crust_faces=pc.mesh.n_faces, closed=bool(t.is_closed), genus=t.genus,
               n_unlabeled=labels.n_unlabeled, power_shape_chi=pc.power_shape.euler_characteristic)
    if mesh is not None:
        inside = sq.contains(mesh, poles.centers[used])
        oracle = np.where(inside, 1, -1)
        oracle[poles.from_box[used]] = -1
        row["label_agreement"] = float(np.mean(labels.labels[used] == oracle))
    return row


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", default="1e4,1e5", help="sample counts")
    ap.add_argument("--mesh", default="libigl/bunny.off",
                    help="real mesh under tests/data/meshes or $SHAPEQUERY_TEST_DATA "
                         f"('' to skip; {STAND_IN} where it is absent)")
    ap.add_argument("--threads", type=int, default=None, help="None = one per core")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--json", help="write all figures here")
    args = ap.parse_args(argv)

    import shapequery as sq

    sizes = [int(float(s)) for s in args.sizes.split(",") if s]
    print(f"shapequery {sq.__version__}, {machine_line()}, load {loadavg()}")
    mesh = None
    if args.mesh:
        path = find_mesh(args.mesh) or find_mesh(STAND_IN)
        if path is None:
            print(f"{args.mesh}: skipped (neither it nor {STAND_IN} under {VENDORED} or {DATA})")
        else:
            if not path.match(args.mesh):
                print(f"{args.mesh}: not found under {VENDORED} or {DATA}; sampling {STAND_IN}")
            mesh = sq.load(path)
    rows = []
    for n in sizes:
        datasets = [("torus", torus_samples(n), None)]
        if mesh is not None:
            datasets.append((path.stem, mesh_samples(mesh, n), mesh))
        for name, samples, m in datasets:
            row = run(sq, name, samples, m, args.threads, args.repeat)
            rows.append(row)
            floor = row["regular_triangulation"]
            print(f"\n{name}, n = {n}: {row['n_poles']} poles (load {row['load']})")
            for stage in ("poles", "regular_triangulation", "power_diagram", "label_poles",
                          "power_crust", "power_crust_unmerged"):
                print(f"  {stage:22s} {row[stage]:9.3f} s   {row[stage] / floor:6.2f}x floor")
            extra = (f"  crust: {row['crust_faces']} faces, closed {row['closed']}, genus "
                     f"{row['genus']}; unlabeled {row['n_unlabeled']}; power shape chi "
                     f"{row['power_shape_chi']}")
            extra += (f"\n  merge_degenerate: faces {row['crust_faces_unmerged']} -> "
                      f"{row['crust_faces']}, vertices {row['crust_vertices_unmerged']} -> "
                      f"{row['crust_vertices']}, zero-area faces {row['zero_area_faces_unmerged']}"
                      f" -> {row['zero_area_faces']}, area {row['area_unmerged']:.6f} -> "
                      f"{row['area']:.6f}; unmerged closed {row['closed_unmerged']}, genus "
                      f"{row['genus_unmerged']}")
            if "label_agreement" in row:
                extra += f"; labels = point-in-mesh on {row['label_agreement']:.4f}"
            print(extra)
    print("\nratio power_crust / regular_triangulation (the floor):")
    for row in rows:
        print(f"  {row['dataset']:10s} n={row['n']:>8d}  labels {row['label_poles'] / row['regular_triangulation']:5.2f}x"
              f"  crust+shape {row['power_crust'] / row['regular_triangulation']:5.2f}x")
    if args.json:
        meta = {"machine": machine_facts(), "python": sys.version.split()[0]}
        Path(args.json).write_text(json.dumps({"meta": meta, "rows": rows}, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
