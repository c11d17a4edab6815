"""Command line: ``shapequery report [MESH]``, ``shapequery --cmake-dir``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def cmake_dir() -> Path:
    """Folder of the installed ``shapequeryConfig.cmake`` (for ``-Dshapequery_DIR=``)."""
    return _PACKAGE / "lib" / "cmake" / "shapequery"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="shapequery", description=__doc__)
    parser.add_argument("--version", action="store_true", help="print the version and exit")
    parser.add_argument("--cmake-dir", action="store_true",
                        help="print the folder of shapequeryConfig.cmake and exit")
    parser.add_argument("--prefix", action="store_true",
                        help="print the C++ package's install prefix (for CMAKE_PREFIX_PATH)")
    parser.add_argument("--include-dir", action="store_true",
                        help="print the folder of the C++ headers and exit")
    commands = parser.add_subparsers(dest="command")
    report_parser = commands.add_parser("report", help="report on a mesh file (or the demo shape)")
    report_parser.add_argument("mesh", nargs="?", help="PLY, OBJ, OFF or STL file; "
                               "omitted: the bundled demo torus")
    args = parser.parse_args(argv)

    if args.version or args.cmake_dir or args.prefix or args.include_dir:
        import shapequery

        for flag, value in (("version", shapequery.__version__), ("prefix", _PACKAGE),
                            ("cmake_dir", cmake_dir()), ("include_dir", _PACKAGE / "include")):
            if getattr(args, flag):
                print(value)
        return 0
    if args.command == "report":
        import shapequery
        from shapequery._report import report

        if args.mesh is None:
            mesh, name = shapequery.primitives.torus(), "demo torus (48 x 24 planar quads)"
        else:
            try:
                mesh, name = shapequery.load(args.mesh), args.mesh
            except (OSError, shapequery.InvalidInputError) as exc:
                print(f"shapequery report: {exc}", file=sys.stderr)
                return 2
        report(mesh, name, sys.stdout)
        return 0
    parser.print_help()
    return 1


if __name__ == "__main__":
    sys.exit(main())
