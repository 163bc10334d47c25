"""Repair run folders made before the resume fix: drop the repeated windows, replay the stopping rule.

    /usr/bin/python3 -m postprocess.repair_runs [--runs runs] [--dry-run]

Before commit 90686a4 a run resumed from a checkpoint kept the row written at the checkpoint's step
by the killed process and wrote that window a second time from one stress sample (the partial
sums were not in the checkpoint). The first row of each repeated step is the true window mean;
the later ones are dropped. The stopping rule (``runner``: after each chunk of ten windows, once
past ``min_strain``, stop if the steady state is converged) is then replayed on the corrected
series: windows after the chunk where it stops are dropped, as the fixed code would not have
written them. The summary's series statistics are recomputed (``series_statistics``);
``bulk_shear_rate_1_s`` needs the velocity profiles, which are not committed, and is kept (the
killed and the resumed process wrote the same profile at a repeated step, from the same saved
state: the mean profile counted that snapshot twice). Each repaired summary says what was done in
its ``repair`` field. A folder without repeated steps is left untouched.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import pandas as pd

from base import run_folder
from base.provenance import ROOT, git_state
from base.run_folder import PARAMS, SERIES, SUMMARY, RunFolderError
from base.run_params import PREPARATION_CALL_STEPS, WINDOWS_PER_CHUNK
from base.steady_state import series_statistics, steady_state



def replay_stop(series: pd.DataFrame, params, window: int,
                loop_start: int | None = None) -> pd.DataFrame:
    """The rows a run of ``series`` keeps under the stopping rule: its shearing loop starts at
    ``loop_start`` (a summary's ``loop_start_step``; runs made before it was recorded: step 0 in
    the wall cell, the first multiple of ``PREPARATION_CALL_STEPS`` after the shear started in
    the periodic cell), a chunk ends every ``WINDOWS_PER_CHUNK`` windows from there (a window
    ending at a chunk's end is written after it), and the run stops at the first chunk end past
    ``min_strain`` where the rows written so far are converged."""
    shear_start = int(series.step.iloc[0]) - window
    if loop_start is not None:
        start = loop_start
    elif params.cell == "walls":
        start = 0
    else:
        start = math.ceil(shear_start / PREPARATION_CALL_STEPS) * PREPARATION_CALL_STEPS
    strain_per_step = (series.strain.iloc[-1] - series.strain.iloc[0]) / \
        (series.step.iloc[-1] - series.step.iloc[0])
    chunk = WINDOWS_PER_CHUNK * window
    for end in range(start + chunk, int(series.step.iloc[-1]) + window + 1, chunk):
        written = series[series.step < end]
        strain_at_end = series.strain.iloc[0] + strain_per_step * (end - series.step.iloc[0])
        if strain_at_end < params.min_strain:
            continue
        try:
            tau = steady_state(written.strain, written.shear_stress_Pa)
        except ValueError:
            continue
        if tau.converged(params.target_rel_error):
            return written
    return series


def repair(run_dir: Path, write: bool) -> str | None:
    """Repair one folder; return what was done, or None if it needed nothing."""
    series = run_folder.read_series(run_dir / SERIES)
    repeated = series.step.duplicated(keep="first")
    if not repeated.any():
        return None
    recorded = run_folder.check_params(run_dir)
    params = run_folder.run_params_of(recorded, run_dir / PARAMS)
    window = int(recorded["window_steps"])
    corrected = series[~repeated].reset_index(drop=True)
    run_folder.check_windows(corrected, window, run_dir / SERIES)
    summary = run_folder.read_json(run_dir / SUMMARY)
    kept = replay_stop(corrected, params, window, summary.get("loop_start_step"))
    stats = series_statistics(kept, params.normal_stress_Pa, summary["shear_rate_1_s"],
                              params.target_rel_error)
    old = {k: summary[k] for k in ("friction_coefficient", "steps", "converged")}
    dropped_steps = sorted(set(series.step[repeated].astype(int)))
    note = (f"repeated steps {', '.join(map(str, dropped_steps))}: later rows dropped; stopping rule "
            f"replayed: ends at step {int(kept.step.iloc[-1])} (was {old['steps']}); "
            f"bulk_shear_rate_1_s kept (profiles not committed); "
            f"repaired by postprocess.repair_runs at {git_state()['git_commit'][:7]}")
    summary.update(stats)
    summary["repair"] = note
    if write:
        kept.to_csv(run_dir / SERIES, index=False, float_format="%.10g")
        (run_dir / SUMMARY).write_text(json.dumps(summary, indent=2) + "\n")
        run_folder.check_integrity(run_dir)
    return (f"{run_dir.name}: tau/sigma {old['friction_coefficient']:.4f} -> "
            f"{stats['friction_coefficient']:.4f}, steps {old['steps']} -> {stats['steps']}, "
            f"converged {old['converged']} -> {stats['converged']}")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="postprocess.repair_runs", description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=Path, default=ROOT / "runs", help="folder of the run folders")
    p.add_argument("--dry-run", action="store_true", help="say what would change, write nothing")
    args = p.parse_args(argv)
    try:
        for run_dir in sorted(d for d in args.runs.iterdir() if (d / SUMMARY).exists()):
            done = repair(run_dir, write=not args.dry_run)
            if done:
                print(done)
    except RunFolderError as err:
        sys.stderr.write(f"repair_runs: error: {err}\n")
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
