"""Mesh files: :func:`shapequery.load` reads OBJ, OFF, PLY and STL; :func:`shapequery.save`
writes PLY and OFF. One module per format (``obj``, ``off``, ``ply``, ``stl``), as
trimesh's ``exchange/`` does; ``read`` and ``write`` hold the entry points.

Which reader handles which format, and why
------------------------------------------
The rule is to use a maintained I/O library where it reads the file as it is, and to
write a reader only where none does. meshio 5.3.5 and trimesh 5.2.4 were run on every
mesh of the test data (``shared/data/meshes``); what was found:

* **STL** -> own reader (``io/stl.py``). meshio's (5.3.5) was used until it was the
  only reason meshio was a dependency: it reads ASCII STL without looking at its
  structure (any four numeric lines make a facet), and under numpy 2 its binary/ASCII
  test overflows a ``uint32`` scalar. Ours tells binary from ASCII by the file size as
  meshio did (a binary file whose header starts with ``solid`` works), checks the
  keywords of every facet, and merges exactly equal positions with ``np.unique`` in
  order of first occurrence, meshio's policy.
* **OBJ** -> own reader. meshio's fails on every file whose ``vt``/``vn`` count differs
  from its ``v`` count (beast, spot_quadrangulated, quadknot, rabbit, joined_tetrahedra),
  fails on line continuations (wallhole) and turns negative (relative) indices into
  wrong ones without an error. trimesh fan-triangulates polygons, splits vertices by
  ``vt``/``vn`` unless ``maintain_order=True``, and needs Pillow for any file with ``vt``.
* **OFF** -> own reader. meshio's reads triangles only (it fails on halftunnel,
  double-torus-example, non_manifold_face_graph) and reads the data as one token
  stream, so per-face colours break it. trimesh triangulates in ``load_off`` and fails
  on double-torus-example under numpy 2.
* **PLY** -> own reader. meshio's binary reader fails when a face has scalar properties
  besides its index list (cycloidal, fixed_top: "buffer size must be a multiple of
  element size"), rejects elements other than vertex and face, and walks ragged lists
  in Python (0.4 s for the 1.4 M-triangle test file, against 0.05 s here).
  trimesh triangulates (``_elements_to_kwargs``). plyfile, not a dependency, is correct
  but takes 2.6 s on the 1.4 M-face test file unless told the list length.

The readers are vectorised: regular expressions pick the OBJ lines, token counts per
line are computed on the byte array, and binary PLY rows of one layout are read with a
single structured ``np.frombuffer``; a Python loop over rows remains only for binary PLY
faces of varying size (about 0.2 us a face).
"""

from __future__ import annotations

from .read import SUPPORTED_FORMATS, load
from .write import WRITE_FORMATS, save, save_balls, save_complex

__all__ = ["SUPPORTED_FORMATS", "WRITE_FORMATS", "load", "save", "save_balls", "save_complex"]
