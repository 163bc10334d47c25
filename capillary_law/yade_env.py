"""YADE in a plain Python process: where Debian installs it, one thread a job, no banner.

Import this module before ``yade`` (every module of the project that imports YADE does). Debian's
``python3-yade`` link is broken, so the package directory goes on ``sys.path`` here, the one place
it is written. YADE prints a start-up line on import; it is silenced unless the environment sets
``YADE_VERBOSE=1`` (the command lines' ``--verbose``). OpenMP is held to one thread a job, as
jobs run side by side (BENCHMARKS.md), unless ``OMP_NUM_THREADS`` says otherwise.
"""
from __future__ import annotations

import os
import sys
from contextlib import contextmanager

YADE_PY = "/usr/lib/x86_64-linux-gnu/yade-double/py"
"""Debian 12's YADE 2023.02a (double precision) Python package directory."""

os.environ.setdefault("OMP_NUM_THREADS", "1")
if YADE_PY not in sys.path:
    sys.path.append(YADE_PY)


@contextmanager
def _stdout_silenced():
    """Send file descriptor 1 (YADE writes its banner from C++ too) to /dev/null for a block."""
    sys.stdout.flush()
    saved = os.dup(1)
    with open(os.devnull, "w") as null:
        os.dup2(null.fileno(), 1)
    try:
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


if "yade" not in sys.modules:
    if os.environ.get("YADE_VERBOSE") == "1":
        import yade  # noqa: F401
    else:
        with _stdout_silenced():
            import yade  # noqa: F401
