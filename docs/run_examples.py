"""Run every ```python block of the documentation pages, so the guide cannot rot.

The blocks of one page run in order in one namespace (a page reads as one
session); a block that raises fails the run with its page and line. Blocks
fenced as anything other than ``python`` (sh, cpp, cmake, text) are not run.

Run: python docs/run_examples.py [PAGE.md ...]   (default: every page under docs/)
"""

from __future__ import annotations

import re
import sys
import time
import traceback
from pathlib import Path

DOCS = Path(__file__).resolve().parent
FENCE = re.compile(r"^```python[ \t]*\n(.*?)^```[ \t]*$", re.MULTILINE | re.DOTALL)


def blocks(page: Path) -> list[tuple[int, str]]:
    text = page.read_text()
    return [(text.count("\n", 0, m.start()) + 2, m.group(1)) for m in FENCE.finditer(text)]


def run_page(page: Path) -> bool:
    namespace: dict[str, object] = {"__name__": f"docs.{page.stem}"}
    start = time.perf_counter()
    found = blocks(page)
    for line, code in found:
        try:
            exec(compile(code, f"{page}:{line}", "exec"), namespace)  # noqa: S102
        except Exception:
            print(f"FAILED {page.relative_to(DOCS.parent)}, block at line {line}:")
            traceback.print_exc(file=sys.stdout)
            return False
    if found:
        print(f"ok {page.relative_to(DOCS.parent)}: {len(found)} blocks, "
              f"{time.perf_counter() - start:.1f} s")
    return True


def main(argv: list[str]) -> int:
    pages = [Path(a).resolve() for a in argv] or sorted(
        p for p in DOCS.rglob("*.md") if "generated" not in p.parts
    )
    ran = [run_page(p) for p in pages]
    print(f"{sum(ran)} passed, {len(ran) - sum(ran)} failed")
    return 0 if all(ran) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
