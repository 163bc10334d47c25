"""Test set-up: the project on sys.path; ``yade`` is imported through ``capillary_law.yade_env``
(its path on Debian, quietly), so a test that needs YADE skips cleanly where it is absent."""
import os
import sys
from pathlib import Path

import pytest

os.environ.setdefault("OMP_NUM_THREADS", "1")  # before any test imports YADE or dolfinx (OpenMP)

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: longer than a CI budget allows; run with -m slow")


def require_yade():
    """Import YADE (Debian's, on the path ``capillary_law.yade_env`` gives) or skip the test."""
    pytest.importorskip("capillary_law.yade_env")
    return pytest.importorskip("yade")


@pytest.fixture
def omega():
    """YADE's one Omega of this process, emptied before and after the test."""
    yade = require_yade()
    yade.O.reset()
    yield yade.O
    yade.O.reset()
