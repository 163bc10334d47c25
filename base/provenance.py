"""Provenance of a result file: git commit, date, software versions and parameters.

Every ``results/<name>.csv`` gets a sidecar ``results/<name>.provenance.json`` so that a number in
a table can be traced to the code and the inputs that produced it.
"""
from __future__ import annotations

import datetime as _dt
import json
import os
import platform
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUTPUT_DIRS = ("results", "figures", "runs")
"""What the code writes: changes there do not make the code that wrote them dirty."""


def git_state() -> dict:
    def git(*args):
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    commit = git("rev-parse", "HEAD") or "unknown"
    # untracked code counts (it may have made the result); outputs do not
    dirty = bool(git("status", "--porcelain", "--", ".", *(f":!{d}" for d in OUTPUT_DIRS)))
    return {"git_commit": commit, "git_dirty": dirty}


def yade_version() -> str | None:
    try:
        import yade.config
        return yade.config.version
    except ImportError:
        return None


def provenance(parameters: dict | None = None, **extra) -> dict:
    record = {**git_state(),
              "date_utc": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
              "python": platform.python_version(),
              "host_cpu_count": os.cpu_count()}
    if parameters is not None:
        record["parameters"] = parameters
    record.update(extra)
    return record


def write_with_provenance(frame, csv_path: Path, parameters: dict | None = None, **extra) -> Path:
    """Write a pandas frame to ``csv_path`` and its provenance beside it; return the sidecar path."""
    csv_path = Path(csv_path)
    csv_path.parent.mkdir(parents=True, exist_ok=True)
    frame.to_csv(csv_path, index=False, float_format="%.10g")
    sidecar = csv_path.with_suffix(".provenance.json")
    sidecar.write_text(json.dumps(provenance(parameters, **extra), indent=2) + "\n")
    return sidecar


def read_result(csv_path: Path):
    """A committed result table; a missing one stops with the make target that builds it."""
    import pandas as pd
    csv_path = Path(csv_path)
    if not csv_path.exists():
        raise SystemExit(f"{csv_path} does not exist yet: run its simulations "
                         f"(make sim-{csv_path.stem.replace('_', '-')}) or rebuild it from run folders with "
                         f"`python -m postprocess.{csv_path.stem} --collect`")
    return pd.read_csv(csv_path)
