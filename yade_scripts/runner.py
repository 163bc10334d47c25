"""Run one rheometer run to its end: build or resume the scene, shear window by window, checkpoint,
stop by the steady-state rule, write the summary.

    runner.run(RunParams(...))     (the command line is ``yade_scripts.shear_cell``)

The run folder (``base.run_folder``) is locked while a process runs it; a folder with a summary is
skipped (``yade_scripts.run_lifecycle``, as for the column collapse); a folder with a checkpoint
resumes from it after an integrity check (the rows written after the checkpoint are dropped, those
before it must be intact). A run stops when the second half of its windows is steady with a
shear-stress standard error below ``target_rel_error`` (after ``min_strain``), or at
``strain_limit``.
"""
from __future__ import annotations

import capillary_law.yade_env  # noqa: F401  (before yade: its path, quiet import)

import json
import math
from pathlib import Path

from yade import O

from base import run_folder
from base.run_folder import CHECKPOINT, PARAMS, SERIES, SUMMARY
from base.run_params import WINDOWS_PER_CHUNK, RunParams
from base.steady_state import steady_state
from yade_scripts.periodic_cell import PeriodicCell
from yade_scripts.rheometer_cell import RheometerCell
from yade_scripts.run_lifecycle import RunCost, load_checkpoint, run_in_folder, save_checkpoint
from yade_scripts.run_summary import summarise
from yade_scripts.wall_cell import WallCell

CELL_TYPES = {"walls": WallCell, "periodic": PeriodicCell}


def run(params: RunParams, quiet: bool = False) -> dict:
    """Run (or resume, or skip if done or held by another process) one run; return its summary.

    Raises ``RunFolderError`` (before any simulation) for a folder of another run or a damaged
    one, and ``RunParamsError`` for a run not done that cannot run here (``run_in_folder``)."""
    return run_in_folder(params, _run_locked, quiet)


def _start_or_resume(params: RunParams, run_dir: Path, quiet: bool) -> RheometerCell:
    cell = CELL_TYPES[params.cell](params, run_dir)
    checkpoint = run_dir / CHECKPOINT
    O.reset()
    if checkpoint.exists():
        recorded = run_folder.check_params(run_dir)
        load_checkpoint(checkpoint, cell.table_dir, "restart the run from strain 0")
        cell.restore()
        rows = cell.load_window_state()
        run_folder.truncate_to_checkpoint(run_dir, O.iter, rows, int(recorded["window_steps"]))
        if not quiet:
            print(f"{run_dir}: resumed at strain {cell.strain():.3f}")
    else:
        for name in (SERIES, run_folder.PROFILES):
            (run_dir / name).unlink(missing_ok=True)
        (run_dir / PARAMS).write_text(json.dumps(
            {**params.to_dict(), "shear_rate_1_s": cell.shear_rate, "time_step_s": cell.time_step,
             "window_steps": cell.window_steps,
             "material_values": run_folder.material_values(params.material)}, indent=2) + "\n")
        cell.build()
        O.tags["loop_start_step"] = str(O.iter)
    cell.apply_loads()
    cell.activate()
    return cell


def _converged(cell: RheometerCell) -> bool:
    p = cell.params
    if cell.strain() < p.min_strain:
        return False
    series = run_folder.read_series(cell.run_dir / SERIES)
    try:
        tau = steady_state(series.strain, series.shear_stress_Pa)
    except ValueError:  # too few windows yet
        return False
    return tau.converged(p.target_rel_error)


def _run_locked(params: RunParams, run_dir: Path, quiet: bool) -> dict:
    cell = _start_or_resume(params, run_dir, quiet)
    chunk = cell.window_steps * WINDOWS_PER_CHUNK
    cost, start_strain = RunCost(), cell.strain()
    spheres = cell.spheres()  # the steps a chunk runs, times these, are its particle-steps
    window_strain = cell.window_steps * O.dt * cell.shear_rate
    while (windows_left := math.ceil((params.strain_limit - cell.strain()) / window_strain - 1e-6)) > 0:
        steps = min(chunk, windows_left * cell.window_steps)
        O.run(steps, True)
        cost.particle_steps += spheres * steps
        elapsed = cost.session()["wall_time_s"]
        if not quiet:
            speed = (cell.strain() - start_strain) / elapsed
            eta = max(0.0, params.strain_limit - cell.strain()) / speed
            print(f"{params.identifier()}: strain {cell.strain():.2f}/{params.strain_limit:g}, "
                  f"step {O.iter}, {elapsed:.0f} s, at most {eta:.0f} s left", flush=True)
        if _converged(cell):
            break
        cost.keep()
        cell.save_window_state()
        save_checkpoint(run_dir)
        if params.max_wall_time_s and elapsed >= params.max_wall_time_s:
            if not quiet:
                print(f"{run_dir}: wall-time limit reached, checkpoint saved; run again to resume")
            return {"run_id": params.identifier(), "interrupted": True, "strain": cell.strain()}
    session = cost.session()
    summary = summarise(cell, cost.totals(session), session)
    (run_dir / SUMMARY).write_text(json.dumps(summary, indent=2) + "\n")
    (run_dir / CHECKPOINT).unlink(missing_ok=True)
    if not quiet:
        print(f"{run_dir}: tau/sigma = {summary['friction_coefficient']:.4f} +- "
              f"{summary['friction_coefficient_stderr']:.4f}, mu = "
              f"{summary['apparent_viscosity_Pa_s']:.4g} Pa s, I = {summary['inertia_number']:.3g}"
              f", converged: {summary['converged']}")
    return summary
