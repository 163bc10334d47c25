"""Every committed run's steady-state numbers can be traced to its committed time series.

``summary.json`` holds the statistics a run computed at its end (``shear_cell.summarise``);
recomputing them from the run's ``timeseries.csv`` with ``base.steady_state`` must give the
same values, so the campaign's figures and fits rest on the window means kept in the repository.
"""
import json

import numpy as np
import pandas as pd
import pytest

from base.steady_state import steady_state
from base.run_params import WINDOWS_PER_CHUNK
from tests.conftest import ROOT

SUMMARIES = sorted((ROOT / "runs").glob("*/summary.json"))


@pytest.mark.skipif(not SUMMARIES, reason="no run summaries in runs/")
def test_each_summary_is_recomputed_from_its_time_series():
    mismatches = []
    for path in SUMMARIES:
        summary = json.loads(path.read_text())
        series_path = path.parent / "timeseries.csv"
        assert series_path.exists(), f"{path.parent.name}: summary.json without timeseries.csv"
        series = pd.read_csv(series_path)
        tau = steady_state(series.strain, series.shear_stress_Pa)
        target = summary["provenance"]["parameters"]["target_rel_error"]
        recomputed = {
            "shear_stress_Pa": tau.mean, "shear_stress_stderr_Pa": tau.stderr,
            "friction_coefficient": tau.mean / summary["normal_stress_Pa"],
            "apparent_viscosity_Pa_s": tau.mean / summary["shear_rate_1_s"],
            "steady_from_strain": tau.start_strain, "strain": series.strain.iloc[-1],
            "steps": series.step.iloc[-1]}
        mismatches += [f"{path.parent.name}: {k} {summary[k]!r} != {v!r}"
                       for k, v in recomputed.items() if not np.isclose(summary[k], v, rtol=1e-9)]
        converged = tau.converged(target)
        if converged != summary["converged"]:
            mismatches.append(f"{path.parent.name}: converged {summary['converged']} != {converged}")
    assert not mismatches, "\n".join(mismatches)


LONG_RUNS = sorted((ROOT / "runs").glob("*_minstrain10/summary.json"))


@pytest.mark.skipif(not LONG_RUNS, reason="no long runs in runs/")
def test_a_long_run_repeats_its_standard_run_up_to_the_first_checkpoint():
    """Same seed, same physics: the windows before the first checkpoint (where a resume could
    start) are identical; a resumed run may depart from an uninterrupted one after its resume."""
    for path in LONG_RUNS:
        standard = path.parent.with_name(path.parent.name.removesuffix("_minstrain10"))
        first_chunk = WINDOWS_PER_CHUNK
        a = pd.read_csv(standard / "timeseries.csv").iloc[:first_chunk]
        b = pd.read_csv(path.parent / "timeseries.csv").iloc[:first_chunk]
        assert len(a) == first_chunk and a.equals(b), path.parent.name


@pytest.mark.skipif(not SUMMARIES, reason="no run summaries in runs/")
def test_every_committed_run_folder_passes_the_integrity_check():
    from base.run_folder import RunFolderError, check_integrity
    failures = []
    for path in SUMMARIES:
        try:
            check_integrity(path.parent)
        except RunFolderError as err:
            failures.append(str(err))
    assert not failures, "\n".join(failures)


@pytest.mark.skipif(not SUMMARIES, reason="no run summaries in runs/")
def test_the_replayed_stopping_rule_ends_every_unrepaired_run_where_it_ended():
    """The repair's replay of the stopping rule (``postprocess.repair_runs``) is checked on the
    runs that needed no repair: it must stop each at the window the runner stopped it."""
    from base import run_folder
    from postprocess.repair_runs import replay_stop
    wrong = []
    for path in SUMMARIES:
        if "repair" in json.loads(path.read_text()):
            continue
        recorded = run_folder.check_params(path.parent)
        params = run_folder.run_params_of(recorded, path.parent / "params.json")
        series = pd.read_csv(path.parent / "timeseries.csv")
        summary = json.loads(path.read_text())
        kept = replay_stop(series, params, int(recorded["window_steps"]),
                           summary.get("loop_start_step"))
        if len(kept) != len(series):
            wrong.append(f"{path.parent.name}: replay stops after {len(kept)} of {len(series)}")
    assert not wrong, "\n".join(wrong)
