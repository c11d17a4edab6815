#!/usr/bin/env bash
# The documentation, checked: Sphinx with warnings as errors (into build/docs), then
# the docstring examples (tests/python/test_docstrings.py) and every python block of
# the guide (docs/run_examples.py). The gallery is not re-rendered here: the build
# includes the committed PNGs (docs/gallery/*.py make them).
# Needs the package importable (installed, or PYTHONPATH=python with a built _core)
# and the docs extra: pip install ".[docs]".
set -euo pipefail
cd "$(dirname "$0")/.."
out=${SHAPEQUERY_DOCS_OUT:-build/docs}
start=$SECONDS

echo "== sphinx (warnings are errors) -> $out"
rm -rf docs/generated  # autosummary's stubs: stale ones would outlive a removed name
python -m sphinx -W --keep-going -E -q -j auto -b html docs "$out"

if [ -z "${SHAPEQUERY_DOCTESTS_RAN:-}" ]; then  # tests/run.sh's pytest has run them already
  echo "== docstring examples"
  python -m pytest tests/python/test_docstrings.py -q -p no:cacheprovider
fi

echo "== guide examples"
python docs/run_examples.py

echo "== docs built and checked in $((SECONDS - start)) s"
