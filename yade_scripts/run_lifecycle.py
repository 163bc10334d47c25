"""The life of one run in its folder, the same for the rheometer (``yade_scripts.runner``) and the
column collapse (``yade_scripts.column_collapse``): the folder checked, created and locked; a run
that is done, or held by another process, skipped; its checkpoint saved atomically and loaded back;
its cost over its sessions (``RunCost``).

What a run does in its folder is its own; the folder's files, lock and checks are
``base.run_folder``.
"""
from __future__ import annotations

import capillary_law.yade_env  # noqa: F401  (before yade: its path, quiet import)

import os
import time
from pathlib import Path
from typing import Callable

from yade import O

from base import run_folder
from base.params_table import TableParams
from base.provenance import git_state
from base.run_folder import CHECKPOINT, SUMMARY, RunFolderError
from capillary_law.plugin.plugin_law import LAW2, plugin_available
from capillary_law.yade_contact import working_directory


def say(quiet: bool, line: str) -> None:
    """Print a progress line, unless ``quiet``."""
    if not quiet:
        print(line, flush=True)


def run_in_folder(params: TableParams, run_locked: Callable[[TableParams, Path, bool], dict],
                  quiet: bool) -> dict:
    """Return ``run_locked(params, run_dir, quiet)``, called while this process holds the run's
    folder ``run_dir`` = ``<out_dir>/<run id>`` (``run_folder.run_lock``); or skip the run:
    ``{"run_id": ..., "skipped": True}`` if another process holds the folder, its summary if it
    is done already.

    Raises ``RunFolderError`` before any simulation for a folder of another run
    (``run_folder.check_folder_holds``), and the parameters' error if a run not done yet cannot
    run here (``check_runnable``)."""
    run_dir = run_folder.folder_of(params)
    run_folder.check_folder_holds(params, run_dir)
    check_runnable(params)
    git_state()  # the code of this session, as its summary's provenance will record it
    run_dir.mkdir(parents=True, exist_ok=True)
    with run_folder.run_lock(run_dir) as owned:
        if not owned:
            say(quiet, f"{run_dir}: being run by another process, skipped")
            return {"run_id": params.identifier(), "skipped": True}
        if (run_dir / SUMMARY).exists():
            say(quiet, f"{run_dir}: done already, skipped")
            return run_folder.read_json(run_dir / SUMMARY)
        return run_locked(params, run_dir, quiet)


def check_runnable(params: TableParams) -> None:
    """Raise the parameters' error, naming ``wet_law``, for a run not done yet that this machine
    cannot run: the plugin's library not under ``YADE_PREFIX`` (``TableParams.check_runnable``)
    or there but not loaded by this YADE (a build for another YADE)."""
    if run_folder.is_done(params):
        return  # done: skipped
    params.check_runnable()
    if params.wet_law == "plugin" and not plugin_available():
        params.bad("wet_law", f"YADE did not load {LAW2} from YADE_PREFIX = "
                   f"{os.environ.get('YADE_PREFIX')!r} (built for another YADE? rebuild it with "
                   "capillary_law/plugin/build.sh)")


def save_checkpoint(run_dir: Path) -> None:
    """Save the scene of ``O`` as the run's checkpoint, through a partial file that replaces it:
    a process killed while saving leaves the last checkpoint."""
    checkpoint = Path(run_dir) / CHECKPOINT
    partial = checkpoint.with_name("partial." + checkpoint.name)  # same extension: same format
    O.save(str(partial))
    os.replace(partial, checkpoint)


def load_checkpoint(checkpoint: Path, table_dir: Path, restart: str) -> None:
    """Load a run's checkpoint into ``O``, from ``table_dir`` (the capillary engine rereads its
    tables). One that cannot be loaded raises ``RunFolderError`` in one line, ``...; delete it to
    <restart>``."""
    try:
        with working_directory(table_dir):
            O.load(str(checkpoint))
    except Exception as err:  # YADE raises RuntimeError or boost errors for a bad archive
        raise RunFolderError(f"{checkpoint} cannot be loaded ({str(err).splitlines()[0]}); "
                             f"delete it to {restart}") from None


class RunCost:
    """A run's wall time, CPU time and particle-steps over its sessions: those of the earlier
    sessions read from ``O.tags`` (as ``keep`` left them with the last checkpoint; what a
    session ran after its last checkpoint is lost with it), plus this session's so far. A run
    resumed from a checkpoint that kept its wall time but not the others (written before they
    were kept) has them unknown: None."""

    NAMES = ("wall_time_s", "cpu_time_s", "particle_steps")

    def __init__(self):
        tags = O.tags.keys()
        resumed = "wall_time_s" in tags
        self.earlier = {name: float(O.tags[name]) if name in tags else (None if resumed else 0.0)
                        for name in self.NAMES}
        self.start_wall, self.start_cpu = time.perf_counter(), time.process_time()
        self.particle_steps = 0

    def session(self) -> dict:
        """This session's wall time, CPU time and particle-steps so far."""
        return {"wall_time_s": time.perf_counter() - self.start_wall,
                "cpu_time_s": time.process_time() - self.start_cpu,
                "particle_steps": self.particle_steps}

    def totals(self, session: dict) -> dict:
        """The run's cost over its sessions, with ``session`` this one's (None where unknown)."""
        return {name: None if self.earlier[name] is None else self.earlier[name] + session[name]
                for name in self.NAMES}

    def keep(self) -> None:
        """Put the run's cost so far in ``O.tags``, to be saved with the next checkpoint."""
        for name, value in self.totals(self.session()).items():
            if value is not None:
                O.tags[name] = repr(value)
