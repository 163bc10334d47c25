"""A rheometer run folder ``runs/<run id>/``: its files, its lock, its integrity, reading it back.

Pure (pandas), no YADE. A folder holds

- ``params.json``: the run's parameters (``RunParams``), its shear rate, time step and window
  length, and ``material_values``, the values of its material file when the run started;
- ``timeseries.csv``: one row per strain window, ``step`` strictly increasing by the window length;
- ``profiles.csv``: the velocity profile at the end of each window (not committed);
- ``summary.json``: the steady state (``base.steady_state.series_statistics``), written at the end;
- ``checkpoint.yade.gz`` while a run is interrupted, ``lock`` while a process runs it.

``check_integrity`` is the one check of a folder: used when a run resumes, by ``make check-runs``
on every committed run, and before a folder's summary is read for a figure. A damaged folder
raises ``RunFolderError`` with one line naming the file and what to do.
"""
from __future__ import annotations

import json
import os
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pandas as pd

from base.materials import read_material_file
from base.params_table import TableParams
from base.run_params import DEFAULTS, RunParams, RunParamsError
from base.steady_state import mean_profile, profile_nonlinearity, series_statistics

PARAMS, SERIES, PROFILES, SUMMARY = "params.json", "timeseries.csv", "profiles.csv", "summary.json"
CHECKPOINT, LOCK = "checkpoint.yade.gz", "lock"
RUN_RECORD = ("shear_rate_1_s", "time_step_s", "window_steps", "material_values",
              "wall_speed_m_s_used")
"""What params.json holds beside the ``RunParams`` fields, fixed when the run starts (the last is
in the one run made before the record took its present form)."""
SERIES_COLUMNS = ("step", "strain", "shear_stress_Pa", "normal_stress_Pa", "packing_fraction",
                  "coordination_number", "bridges")
RECOMPUTED_RTOL = 1e-9
"""Tolerance of a summary's numbers against their recomputation from the series (CSV rounding)."""


class RunFolderError(ValueError):
    """A run folder that is missing a file, holds a damaged one, or belongs to another run."""


def material_values(material: str) -> dict:
    """The values of a material file, as params.json records them (they identify a run)."""
    return read_material_file(material)


def append_csv(path: Path, frame: pd.DataFrame) -> None:
    frame.to_csv(path, mode="a", header=not path.exists(), index=False, float_format="%.10g")


def read_json(path: Path) -> dict:
    if not path.is_file():
        raise RunFolderError(f"{path} is missing")
    try:
        data = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise RunFolderError(f"{path} is not valid JSON ({err}); delete the folder to rerun it")
    if not isinstance(data, dict):
        raise RunFolderError(f"{path} does not hold a JSON object; delete the folder to rerun it")
    return data


def read_series(path: Path) -> pd.DataFrame:
    """A run's time series; a missing, unreadable or incomplete one raises ``RunFolderError``."""
    if not path.is_file():
        raise RunFolderError(f"{path} is missing; delete the folder {path.parent} to rerun it")
    try:
        series = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as err:
        raise RunFolderError(f"{path} is not a readable CSV ({str(err).splitlines()[0]}); "
                             f"delete the folder {path.parent} to rerun it") from None
    missing = [c for c in SERIES_COLUMNS if c not in series]
    if missing:
        raise RunFolderError(f"{path} lacks the columns {', '.join(missing)}; "
                             f"delete the folder {path.parent} to rerun it")
    if series[list(SERIES_COLUMNS)].isna().any().any() or not np.isfinite(
            series[list(SERIES_COLUMNS)].to_numpy(dtype=float)).all():
        raise RunFolderError(f"{path} holds empty or non-numeric values; "
                             f"delete the folder {path.parent} to rerun it")
    return series


def check_windows(series: pd.DataFrame, window_steps: int, path: Path) -> None:
    """Steps strictly increasing, one window apart (no repeated, missing or partial window)."""
    gaps = np.diff(series.step.to_numpy())
    bad = np.flatnonzero(gaps != window_steps)
    if bad.size:
        i = bad[0]
        what = "repeats" if gaps[i] == 0 else "is not one window after"
        raise RunFolderError(f"{path}: step {series.step.iloc[i + 1]} (row {i + 2}) {what} step "
                             f"{series.step.iloc[i]} (window {window_steps} steps); the series "
                             f"is damaged: delete the folder {path.parent} to rerun it")


def run_params_of(recorded: dict, path: Path) -> RunParams:
    """The ``RunParams`` a params.json records (its run-record keys aside)."""
    try:
        return RunParams.from_mapping({k: v for k, v in recorded.items() if k not in RUN_RECORD})
    except RunParamsError as err:
        raise RunFolderError(f"{path}: {err}") from None


def folder_of(params: TableParams) -> Path:
    """A run's folder, ``<out_dir>/<run id>``, absolute."""
    return (Path(params.out_dir) / params.identifier()).resolve()


def is_done(params: TableParams) -> bool:
    """The run has finished: its folder holds its summary."""
    return (folder_of(params) / SUMMARY).exists()


def check_runnable_unless_done(params: TableParams) -> None:
    """``params.check_runnable()`` for a run not done yet: a done run is skipped wherever it is
    asked for, on any machine."""
    if not is_done(params):
        params.check_runnable()


def check_folder_holds(params: RunParams, run_dir: Path) -> None:
    """Refuse a folder whose params.json records other physics (a reused run_id) or other values
    of the material file: its summary or checkpoint is not this run's. Writes nothing."""
    path = run_dir / PARAMS
    if not path.exists():
        return
    recorded = read_json(path)
    differences = params.differences(recorded)
    if "material_values" in recorded:
        now = material_values(params.material)
        differences += [f"material {params.material} {key} = {recorded['material_values'].get(key)!r} "
                        f"(now {now.get(key)!r})" for key in sorted(set(now) | set(recorded["material_values"]))
                        if recorded["material_values"].get(key) != now.get(key)]
    if differences:
        raise RunFolderError(f"{run_dir} holds a run with other parameters: "
                             f"{'; '.join(differences)}; give another run_id or out_dir")


def check_params(run_dir: Path) -> dict:
    """params.json present, valid and naming this folder; return it."""
    path = Path(run_dir) / PARAMS
    recorded = read_json(path)
    missing = [k for k in ("time_step_s", "window_steps") if k not in recorded]
    if missing:
        raise RunFolderError(f"{path} lacks {', '.join(missing)}; delete the folder to rerun it")
    params = run_params_of(recorded, path)
    if params.identifier() != Path(run_dir).name:
        raise RunFolderError(f"{path} describes run {params.identifier()}, not "
                             f"{Path(run_dir).name}: the folder was renamed or its params.json "
                             "replaced")
    return recorded


def check_integrity(run_dir: Path) -> dict:
    """Check one run folder and return its params.json.

    params.json present, valid and naming this folder; timeseries.csv present (once a window is
    written: a summary or a checkpoint exists) with one row per window; a summary.json whose
    steady-state numbers are those recomputed from the series."""
    run_dir = Path(run_dir)
    recorded = check_params(run_dir)
    params = run_params_of(recorded, run_dir / PARAMS)
    series_path = run_dir / SERIES
    has_summary, has_checkpoint = (run_dir / SUMMARY).exists(), (run_dir / CHECKPOINT).exists()
    if not (has_summary or has_checkpoint or series_path.exists()):
        return recorded
    series = read_series(series_path)
    check_windows(series, int(recorded["window_steps"]), series_path)
    if has_summary:
        check_summary(read_json(run_dir / SUMMARY), series, params, run_dir / SUMMARY)
    return recorded


def check_summary(summary: dict, series: pd.DataFrame, params: RunParams, path: Path) -> None:
    expected = series_statistics(series, params.normal_stress_Pa, summary["shear_rate_1_s"],
                                 params.target_rel_error)
    wrong = [f"{k} = {summary.get(k)!r} (series: {v!r})" for k, v in expected.items()
             if not _same(summary.get(k), v)]
    if wrong:
        raise RunFolderError(f"{path} does not follow from its time series: {'; '.join(wrong[:3])}"
                             "; rebuild it (python -m postprocess.repair_runs) or rerun the run")


def _same(recorded, value) -> bool:
    if isinstance(value, (bool, np.bool_)) or recorded is None:
        return recorded == value
    return bool(np.isclose(recorded, value, rtol=RECOMPUTED_RTOL, atol=0.0))


@contextmanager
def run_lock(run_dir: Path):
    """Hold ``run_dir/lock`` (our pid) so that two processes never run one folder at once.

    Yields whether this process holds the lock; a lock left by a dead process is taken over.
    """
    lock = Path(run_dir) / LOCK
    for _ in range(2):
        try:
            handle = os.open(lock, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
        except FileExistsError:
            if _lock_holder_alive(lock):
                yield False
                return
            lock.unlink(missing_ok=True)
            continue
        with os.fdopen(handle, "w") as fh:
            fh.write(str(os.getpid()))
        try:
            yield True
        finally:
            lock.unlink(missing_ok=True)
        return
    yield False


def _lock_holder_alive(lock: Path) -> bool:
    try:
        os.kill(int(lock.read_text()), 0)
    except ProcessLookupError:
        return False
    except (ValueError, FileNotFoundError, PermissionError):
        return True  # being written by its holder, or held by another user
    return True


def truncate_to_checkpoint(run_dir: Path, checkpoint_step: int, rows_at_checkpoint: int,
                           window_steps: int) -> None:
    """Drop the rows written after a checkpoint (their step is >= the checkpoint's: the window
    ending at the checkpoint's step is written after it is saved) and check what is left: the
    ``rows_at_checkpoint`` windows the run had written when it saved the checkpoint."""
    series_path = Path(run_dir) / SERIES
    if rows_at_checkpoint == 0 and not series_path.exists():
        return
    series = read_series(series_path)
    kept = series[series.step < checkpoint_step]
    if len(kept) != rows_at_checkpoint:
        raise RunFolderError(f"{series_path} holds {len(kept)} windows before the checkpoint's "
                             f"step {checkpoint_step}, the checkpoint expects {rows_at_checkpoint}:"
                             f" the series is damaged; delete the folder {run_dir} to rerun it")
    check_windows(kept, window_steps, series_path)
    kept.to_csv(series_path, index=False, float_format="%.10g")
    profiles_path = Path(run_dir) / PROFILES
    if profiles_path.exists():
        profiles = pd.read_csv(profiles_path)
        profiles[profiles.step < checkpoint_step].to_csv(profiles_path, index=False,
                                                          float_format="%.10g")


def steady_profile_nonlinearity(run_dir: Path, summary: dict) -> float:
    """``profile_nonlinearity`` of a run's steady profile; NaN where profiles.csv (not committed)
    is absent."""
    profiles = Path(run_dir) / PROFILES
    if not profiles.exists():
        return float("nan")
    profile = mean_profile(pd.read_csv(profiles), summary["steady_from_strain"])
    return profile_nonlinearity(profile, summary["shear_rate_1_s"])


def load_summaries(runs_dir: Path, settings: tuple[str, ...] = ()) -> pd.DataFrame:
    """One row per finished run under ``runs_dir``: its summary keys, ``git_commit``,
    ``yade_version`` and ``date_utc`` of its provenance, the parameters named in ``settings``
    (from the provenance where the summary lacks them, their default where it lacks them too:
    they were added since) and ``profile_nonlinearity``."""
    rows = []
    for path in sorted(Path(runs_dir).glob(f"*/{SUMMARY}")):
        summary = read_json(path)
        prov = summary.pop("provenance", {})
        summary["git_commit"] = prov.get("git_commit")
        summary["yade_version"] = prov.get("yade_version")
        summary["date_utc"] = prov.get("date_utc")
        parameters = prov.get("parameters", {})
        for name in settings:  # a parameter added since the run was made had its default
            summary.setdefault(name, parameters.get(name, DEFAULTS.get(name)))
        summary["profile_nonlinearity"] = steady_profile_nonlinearity(path.parent, summary)
        rows.append(summary)
    if not rows:
        raise RunFolderError(f"no run summaries under {runs_dir}/*/{SUMMARY}")
    return pd.DataFrame(rows)
