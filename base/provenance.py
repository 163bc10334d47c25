"""Provenance of a result file: git commit, date, software versions and parameters.

Every ``results/<name>.csv`` (and other result file) gets a sidecar
``results/<name>.provenance.json`` so that a number in a table can be traced to the code and the
inputs that produced it. A result rebuilt with the same content leaves its file and its sidecar
untouched. A missing input stops a command with exit status 2 and one line naming it.
"""
from __future__ import annotations

import datetime as _dt
import functools
import json
import os
import platform
import subprocess
import sys
from pathlib import Path
from typing import NoReturn

ROOT = Path(__file__).resolve().parent.parent
OUTPUTS = ("results", "figures", "runs", "REPORT.md", "REPORT.html")
"""What the code writes (folders and the report, ``make report``): changes there do not make the
code that wrote them dirty."""


@functools.cache
def git_state() -> dict:
    """The commit and dirtiness of the code this process runs: read once, at the first call (a
    long run calls it as it starts, so that a commit made while it runs is not recorded as its
    code)."""
    def git(*args):
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    commit = git("rev-parse", "HEAD") or "unknown"
    # untracked code counts (it may have made the result); outputs do not
    dirty = bool(git("status", "--porcelain", "--", ".", *(f":!{d}" for d in OUTPUTS)))
    return {"git_commit": commit, "git_dirty": dirty}


def provenance(parameters: dict | None = None, **extra) -> dict:
    record = {**git_state(),
              "date_utc": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
              "python": platform.python_version(),
              "host_cpu_count": os.cpu_count()}
    if parameters is not None:
        record["parameters"] = parameters
    record.update(extra)
    return record


def write_if_changed(path: Path, content: str | bytes) -> bool:
    """Write ``content`` (text as UTF-8) to ``path`` unless the file already holds exactly it
    (then its bytes and mtime stay); return whether it was written."""
    path = Path(path)
    data = content.encode() if isinstance(content, str) else content
    if path.is_file() and path.read_bytes() == data:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)
    return True


def write_text_with_provenance(text: str, path: Path, parameters: dict | None = None,
                               **extra) -> Path:
    """Write ``text`` to ``path`` and its provenance to ``<path stem>.provenance.json``; return
    the sidecar path.

    A file that already holds ``text`` and has its sidecar is left untouched, both of them: the
    sidecar keeps the commit and date that first produced this content (and its parameters), so
    a rebuild from unchanged inputs changes no file. Any change of the content rewrites both."""
    sidecar = Path(path).with_suffix(".provenance.json")
    if write_if_changed(path, text) or not sidecar.exists():
        write_if_changed(sidecar, json.dumps(provenance(parameters, **extra), indent=2) + "\n")
    return sidecar


def write_with_provenance(frame, csv_path: Path, parameters: dict | None = None, **extra) -> Path:
    """Write a pandas frame as CSV to ``csv_path`` with its provenance beside it
    (``write_text_with_provenance``: an unchanged table leaves both files untouched); return the
    sidecar path."""
    return write_text_with_provenance(frame.to_csv(index=False, float_format="%.10g"), csv_path,
                                      parameters, **extra)


def stop(message: str) -> NoReturn:
    """End the command: ``error: <message>`` on one line to stderr, exit status 2 (an input is
    missing or unusable)."""
    print(f"error: {' '.join(message.split())}", file=sys.stderr)
    raise SystemExit(2)


def shown(path: Path) -> str:
    """``path`` relative to the project when inside it."""
    path = Path(path).resolve()
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)


def require(path: Path, built_by: str) -> Path:
    """``path`` if it exists; otherwise ``stop`` naming it and ``built_by``, what builds it."""
    if not Path(path).exists():
        stop(f"{shown(path)} is missing: build it with {built_by}")
    return Path(path)


def read_result(csv_path: Path, built_by: str | None = None):
    """A committed result table; a missing one stops (``require``) with what builds it, by
    default ``make sim-<name>`` or ``python -m postprocess.<name> --collect``."""
    import pandas as pd
    stem = Path(csv_path).stem
    return pd.read_csv(require(csv_path, built_by or f"make sim-{stem.replace('_', '-')} (or "
                                                     f"python -m postprocess.{stem} --collect)"))
