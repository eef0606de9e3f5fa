"""Test-session setup: figures off screen, and the ``slow`` marker set by path or by name.

``slow`` marks what needs a built book, a browser, a fresh virtual environment or minutes of repeated
executions: every test under the folders and files matched by :data:`SLOW`, so that new files there are
covered without a decorator, and the tests named in :data:`SLOW_TESTS` (wherever their file lives); a
single long test elsewhere carries ``@pytest.mark.slow`` with its reason. ``make test-fast`` runs
``pytest -m "not slow"``; ``make test`` runs all.
"""

from __future__ import annotations

import os
from fnmatch import fnmatch
from pathlib import Path

import matplotlib
import pytest
from hypothesis import settings

# On CI (``.ci/run`` exports CI=1) Hypothesis draws the same examples every run, so that a red run is one that
# any later run reproduces; at a desk it explores new examples each time (and keeps failures in .hypothesis/).
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

matplotlib.use("Agg")

TESTS = Path(__file__).resolve().parent

# paths relative to tests/ (fnmatch patterns; "*" matches "/" too)
SLOW = (
    "browser/*",          # the built site in Chromium: pages, widgets, PDF, Voilà
    "book/*",             # book builds and what they weigh
    "*page_weight*",
    "*book_build*",
    "package/test_fresh_install*",  # fresh virtual environments with pip install
    "tools/test_hardened_output_widget*",  # repeated notebook executions at the socket level
)

# test functions, by name, that are slow wherever their file is (name: why)
SLOW_TESTS = {
    "test_process_pool_and_dask_give_the_serial_result": "starts a process pool and a Dask cluster for one FEA",
}


def is_slow(path: Path) -> bool:
    """Whether the test file at ``path`` belongs to the slow set (see :data:`SLOW`)."""
    try:
        rel = path.resolve().relative_to(TESTS).as_posix()
    except ValueError:
        return False
    return any(fnmatch(rel, pattern) for pattern in SLOW)


def pytest_collection_modifyitems(config, items):
    for item in items:
        if is_slow(Path(item.path)) or getattr(item, "originalname", item.name) in SLOW_TESTS:
            item.add_marker(pytest.mark.slow)
