"""Collect run summaries (``runs/*/summary.json``) into one table, one row a run.

    /usr/bin/python3 -m postprocess.collect [--runs runs] [--out results/runs.csv]

Each row holds the summary keys (see ``yade_scripts/shear_cell.py``) plus ``git_commit`` and
``yade_version`` from the run's provenance, so every number can be traced to the run folder
``run_id`` and the code that produced it, and ``profile_nonlinearity`` of the steady velocity
profile (``steady_state.profile_nonlinearity``). A run's ``profiles.csv`` is not committed: where
it is absent, the value is the one the committed tables of ``results/`` hold for that run (same
``run_id`` and ``git_commit``), NaN only for a run none of them holds, so that a collection on a
clean clone gives back the committed tables.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from base import run_folder
from base.provenance import ROOT, stop, write_with_provenance
from base.run_params import DEFAULTS, OPTIONS

RESULTS = ROOT / "results"
RUN_KEY = ["run_id", "git_commit"]
"""The columns that name one run: its folder and the commit that ran it."""

POINT = ["saturation", "inertia_number"]
"""The columns that name a point of the rheology at one normal stress."""

STANDARD_SETTINGS = {name: DEFAULTS[name] for name in ("seed", *OPTIONS)}
"""The settings every run of the figures shares (seed 1 and every option at its default); a run
records them in its provenance."""


def committed_profile_nonlinearity(results: Path = RESULTS) -> pd.DataFrame:
    """``profile_nonlinearity`` per run (``RUN_KEY``) in the tables of ``results`` that hold it;
    tables that disagree on a run stop the command."""
    tables = [pd.read_csv(path, usecols=[*RUN_KEY, "profile_nonlinearity"]).assign(table=path.name)
              for path in sorted(Path(results).glob("*.csv"))
              if {*RUN_KEY, "profile_nonlinearity"} <= set(pd.read_csv(path, nrows=0).columns)]
    values = pd.concat(tables) if tables else pd.DataFrame(columns=[*RUN_KEY,
                                                                     "profile_nonlinearity"])
    values = values.dropna(subset=["profile_nonlinearity"])
    distinct = values.drop_duplicates([*RUN_KEY, "profile_nonlinearity"])
    clash = distinct[distinct.duplicated(RUN_KEY, keep=False)]
    if len(clash):
        stop(f"the tables {', '.join(sorted(set(clash.table)))} of {results} hold different "
             f"profile_nonlinearity for run {clash.run_id.iloc[0]}: rebuild them")
    return distinct[[*RUN_KEY, "profile_nonlinearity"]]


def load_summaries(runs_dir: Path, results: Path = RESULTS) -> pd.DataFrame:
    """The finished runs under ``runs_dir``, one row each (``base.run_folder.load_summaries``),
    with the standard settings filled in from the provenance where a summary lacks them and
    ``profile_nonlinearity``, where the run's profiles.csv is absent, from the tables of
    ``results`` (``committed_profile_nonlinearity``)."""
    frame = run_folder.load_summaries(runs_dir, tuple(STANDARD_SETTINGS))
    committed = frame[RUN_KEY].merge(committed_profile_nonlinearity(results), on=RUN_KEY,
                                     how="left")
    frame["profile_nonlinearity"] = frame.profile_nonlinearity.fillna(
        pd.Series(committed.profile_nonlinearity.to_numpy(), index=frame.index))
    return frame


def campaign_runs(frame: pd.DataFrame, vary: tuple[str, ...] = ()) -> pd.DataFrame:
    """The runs of the campaign's standard settings (``STANDARD_SETTINGS``: seed 1, the default
    time step, gravity, material and stopping rule), but for the settings named in ``vary``;
    the seed and time-step checks and diagnostic runs (without gravity, say) are kept out of
    the figures."""
    return select(frame, **{k: v for k, v in STANDARD_SETTINGS.items() if k not in vary})


def near_any(values, wanted) -> np.ndarray:
    """Per value, whether it equals one of ``wanted`` to 1e-9 relative (the float equality of
    ``select``)."""
    values, wanted = np.asarray(values, dtype=float), np.asarray(wanted, dtype=float)
    return (np.abs(values[:, None] - wanted) <= 1e-9 * np.maximum(np.abs(wanted), 1.0)).any(axis=1)


def select(frame: pd.DataFrame, **equal) -> pd.DataFrame:
    """Rows whose columns equal the given values (floats compared to 1e-9 relative)."""
    mask = pd.Series(True, index=frame.index)
    for column, value in equal.items():
        if isinstance(value, float):
            mask &= near_any(frame[column], [value])
        else:
            mask &= frame[column] == value
    return frame[mask]


def paired(a: pd.DataFrame, b: pd.DataFrame, keys: list[str], names: tuple[str, str],
           quantities: tuple[str, ...]) -> pd.DataFrame:
    """Runs of two cells at equal ``keys`` side by side (columns suffixed ``_<name>``), with the
    ratio a / b of each of ``quantities`` in ``<quantity>_ratio_<name a>_to_<name b>``."""
    first, second = names
    both = a.merge(b, on=keys, suffixes=(f"_{first}", f"_{second}"))
    for q in quantities:
        both[f"{q}_ratio_{first}_to_{second}"] = both[f"{q}_{first}"] / both[f"{q}_{second}"]
    return both


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=Path, default=ROOT / "runs")
    p.add_argument("--out", type=Path, default=ROOT / "results" / "runs.csv")
    args = p.parse_args(argv)
    frame = load_summaries(args.runs)
    write_with_provenance(frame, args.out, {"runs": str(args.runs)})
    print(f"{len(frame)} runs -> {args.out}")


if __name__ == "__main__":
    main()
