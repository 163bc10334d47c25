"""One run of a rheometer cell, from the command line or as a row of a yade-batch table.

    /usr/bin/python3 -m yade_scripts.shear_cell --saturation 0.1 --inertia-number 8e-3 [--case 2]
        [--n-z 1] [--normal-stress-Pa 1000] [--strain-limit 10] [--out-dir runs] [--seed 1]
    /usr/bin/python3 -m yade_scripts.shear_cell --cell periodic --n-grains 1000 --inertia-number 0.01
    make batch TABLE=yade_scripts/tables/dry_sweep.table      (yade-batch, one row a run)

Two cells: ``walls``, the paper's wall-driven shear cell (``wall_cell``), and ``periodic``, a
wall-free cell in homogeneous simple shear at constant normal stress (``periodic_cell``).

Outputs in ``<out-dir>/<run id>/``: ``params.json``; ``timeseries.csv`` (one row per strain window
of about 0.05: window means of the stresses, state at the window's end); ``profiles.csv``
(velocity profile at the end of each window, bins of one grain diameter); ``summary.json`` at the
end (steady state, see ``summarise``); ``checkpoint.yade.gz`` every ten windows, from which an
interrupted run resumes; ``lock`` while a process runs the folder. A run stops when the second
half of its windows is steady with a shear-stress standard error below ``target_rel_error``
(after ``min_strain``), or at ``strain_limit``. A run whose ``summary.json`` exists is skipped.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from contextlib import contextmanager
from pathlib import Path

sys.path.append("/usr/lib/x86_64-linux-gnu/yade-double/py")
os.environ.setdefault("OMP_NUM_THREADS", "1")  # one thread a job, jobs side by side (BENCHMARKS.md)

import pandas as pd  # noqa: E402
from yade import O  # noqa: E402

from capillary_law.yade_contact import working_directory  # noqa: E402
from base.dimensionless import inertia_number  # noqa: E402
from base.provenance import provenance, yade_version  # noqa: E402
from base.steady_state import steady_state  # noqa: E402
from yade_scripts.periodic_cell import PeriodicCell  # noqa: E402
from yade_scripts.rheometer_cell import RheometerCell  # noqa: E402
from base.run_params import RunParams, RunParamsError, read_table  # noqa: E402
from yade_scripts.wall_cell import WallCell  # noqa: E402

WINDOWS_PER_CHUNK = 10
"""Windows between progress lines, convergence tests and checkpoints."""
CHECKPOINT = "checkpoint.yade.gz"
CELL_TYPES = {"walls": WallCell, "periodic": PeriodicCell}


def _truncate_csv(path: Path, last_step: int) -> None:
    """Drop rows written after the checkpoint a run resumes from."""
    if path.exists():
        frame = pd.read_csv(path)
        frame[frame.step <= last_step].to_csv(path, index=False, float_format="%.10g")


# -- statistics -------------------------------------------------------------------------------
def summarise(cell: RheometerCell, wall_time: float, session_wall: float, steps_run: int) -> dict:
    """The summary.json of a run; its speed is that of the last session (steps it ran)."""
    p, m = cell.params, cell.material
    series = pd.read_csv(cell.run_dir / "timeseries.csv")
    profiles = pd.read_csv(cell.run_dir / "profiles.csv")
    tau = steady_state(series.strain, series.shear_stress_Pa)
    sigma = steady_state(series.strain, series.normal_stress_Pa)
    steady = series[series.strain >= tau.start_strain]
    rate = cell.shear_rate
    bulk_rate = cell.bulk_shear_rate(profiles, tau.start_strain)
    def inertia(gd):
        return inertia_number(gd, m.particle_diameter_m, p.normal_stress_Pa,
                              m.particle_density_kg_m3)
    spheres = sum(1 for b in O.bodies if not b.isClump)
    water = cell.law.water
    return {
        "cell": p.cell, "run_id": p.identifier(), "saturation": p.saturation,
        "regime": water.regime, "capillary_force_N": water.capillary_force_N,
        "rupture_distance_m": water.rupture_distance_m, "buoyancy_force_N": water.buoyancy_force_N,
        "normal_stress_Pa": p.normal_stress_Pa,
        "shear_rate_1_s": rate, "bulk_shear_rate_1_s": bulk_rate,
        "inertia_number": inertia(rate), "bulk_inertia_number": inertia(bulk_rate),
        "shear_stress_Pa": tau.mean, "shear_stress_stderr_Pa": tau.stderr,
        "friction_coefficient": tau.mean / p.normal_stress_Pa,
        "friction_coefficient_stderr": tau.stderr / p.normal_stress_Pa,
        "apparent_viscosity_Pa_s": tau.mean / rate,
        "apparent_viscosity_stderr_Pa_s": tau.stderr / rate,
        "measured_normal_stress_Pa": sigma.mean, "measured_normal_stress_stderr_Pa": sigma.stderr,
        "packing_fraction": float(steady.packing_fraction.mean()),
        "coordination_number": float(steady.coordination_number.mean()),
        "bridges": float(steady.bridges.mean()),
        "steady_from_strain": tau.start_strain, "strain": float(series.strain.iloc[-1]),
        "steady": tau.is_steady, "shear_stress_rel_error": tau.rel_error,
        "converged": tau.converged(p.target_rel_error),
        "seed": p.seed, "time_step_s": cell.time_step, "steps": int(series.step.iloc[-1]),
        "wall_time_s": wall_time, "particle_steps_per_s": spheres * steps_run / session_wall,
        **cell.summary_extras(steady),
        "provenance": provenance(p.to_dict(), yade_version=yade_version()),
    }


def _converged(cell: RheometerCell) -> bool:
    p = cell.params
    if cell.strain() < p.min_strain:
        return False
    series = pd.read_csv(cell.run_dir / "timeseries.csv")
    try:
        tau = steady_state(series.strain, series.shear_stress_Pa)
    except ValueError:  # too few windows yet
        return False
    return tau.converged(p.target_rel_error)


# -- the run ---------------------------------------------------------------------------------
def run(params: RunParams, quiet: bool = False) -> dict:
    """Run (or resume, or skip if done or held by another process) one run; return its summary."""
    # absolute: loading a checkpoint changes the working directory (capillary tables)
    run_dir = (Path(params.out_dir) / params.identifier()).resolve()
    check_folder_holds(params, run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    with run_lock(run_dir) as owned:
        if not owned:
            if not quiet:
                print(f"{run_dir}: being run by another process, skipped")
            return {"run_id": params.identifier(), "skipped": True}
        summary_path = run_dir / "summary.json"
        if summary_path.exists():
            if not quiet:
                print(f"{run_dir}: done already, skipped")
            return json.loads(summary_path.read_text())
        return _run_locked(params, run_dir, quiet)


def check_folder_holds(params: RunParams, run_dir: Path) -> None:
    """Refuse a run folder whose params.json records other physics (a reused run_id): its
    summary or checkpoint is not this run's. Raises before anything is written."""
    recorded = run_dir / "params.json"
    if recorded.exists():
        differences = params.differences(json.loads(recorded.read_text()))
        if differences:
            raise RunParamsError(f"{run_dir} holds a run with other parameters: "
                                 f"{'; '.join(differences)}; give another run_id or out_dir")


@contextmanager
def run_lock(run_dir: Path):
    """Hold ``run_dir/lock`` (our pid) so that two processes never run one folder at once.

    Yields whether this process holds the lock; a lock left by a dead process is taken over.
    """
    lock = run_dir / "lock"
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


def _run_locked(params: RunParams, run_dir: Path, quiet: bool) -> dict:
    summary_path = run_dir / "summary.json"
    cell = CELL_TYPES[params.cell](params, run_dir)
    checkpoint = run_dir / CHECKPOINT
    O.reset()
    if checkpoint.exists():
        with working_directory(cell.table_dir):  # the capillary engine rereads its tables
            O.load(str(checkpoint.resolve()))
        cell.restore()
        for name in ("timeseries.csv", "profiles.csv"):
            _truncate_csv(run_dir / name, O.iter)
        if not quiet:
            print(f"{run_dir}: resumed at strain {cell.strain():.3f}")
    else:
        for name in ("timeseries.csv", "profiles.csv"):
            (run_dir / name).unlink(missing_ok=True)
        (run_dir / "params.json").write_text(json.dumps(
            {**params.to_dict(), "shear_rate_1_s": cell.shear_rate, "time_step_s": cell.time_step,
             "window_steps": cell.window_steps}, indent=2) + "\n")
        cell.build()
    cell.apply_loads()
    cell.register()
    chunk = cell.window_steps * WINDOWS_PER_CHUNK
    start_wall, start_strain = time.perf_counter(), cell.strain()
    start_iter = O.iter
    earlier_wall = float(O.tags["wall_time_s"]) if "wall_time_s" in O.tags.keys() else 0.0
    window_strain = cell.window_steps * O.dt * cell.shear_rate
    while (windows_left := math.ceil((params.strain_limit - cell.strain()) / window_strain - 1e-6)) > 0:
        O.run(min(chunk, windows_left * cell.window_steps), True)
        elapsed = time.perf_counter() - start_wall
        if not quiet:
            speed = (cell.strain() - start_strain) / elapsed
            eta = (params.strain_limit - cell.strain()) / speed
            print(f"{params.identifier()}: strain {cell.strain():.2f}/{params.strain_limit:g}, "
                  f"step {O.iter}, {elapsed:.0f} s, ETA <= {eta:.0f} s", flush=True)
        if _converged(cell):
            break
        O.tags["wall_time_s"] = str(earlier_wall + elapsed)
        O.save(str(checkpoint))
        if params.max_wall_time_s and elapsed >= params.max_wall_time_s:
            if not quiet:
                print(f"{run_dir}: wall-time limit reached, checkpoint saved; run again to resume")
            return {"run_id": params.identifier(), "interrupted": True, "strain": cell.strain()}
    session_wall = time.perf_counter() - start_wall
    summary = summarise(cell, earlier_wall + session_wall, session_wall, O.iter - start_iter)
    summary_path.write_text(json.dumps(summary, indent=2) + "\n")
    checkpoint.unlink(missing_ok=True)
    if not quiet:
        print(f"{run_dir}: tau/sigma = {summary['friction_coefficient']:.4f} +- "
              f"{summary['friction_coefficient_stderr']:.4f}, mu = "
              f"{summary['apparent_viscosity_Pa_s']:.4g} Pa s, I = {summary['inertia_number']:.3g}"
              f", converged: {summary['converged']}")
    return summary


# -- interfaces ------------------------------------------------------------------------------
def parse_cli(argv) -> dict:
    defaults = RunParams.__dataclass_fields__
    p = argparse.ArgumentParser(prog="yade_scripts.shear_cell",
                                description="One run of the wall-driven shear cell.")
    for name, f in defaults.items():
        if name == "gravity":
            p.add_argument("--no-gravity", dest="gravity", action="store_false")
            continue
        kind = {"float": float, "int": int, "str": str}[f.type]
        p.add_argument("--" + name.replace("_", "-"), dest=name, type=kind, default=f.default)
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--check-table", type=Path, metavar="TABLE",
                   help="validate every row of a yade-batch table and exit")
    return vars(p.parse_args(argv))


def batch_row_values(defaults: dict) -> dict:
    """Values of the yade-batch table row this process runs (YADE_BATCH='table:line')."""
    table, line = os.environ["YADE_BATCH"].rsplit(":", 1)
    read_table(Path(table))
    from yade import utils as yade_utils
    yade_utils.readParamsFromTable(noTableOk=True, **defaults)
    import yade.params.table as row
    return {name: getattr(row, name) for name in defaults}


def main(argv=None) -> int:
    args = parse_cli(sys.argv[1:] if argv is None else argv)
    quiet, table = args.pop("quiet"), args.pop("check_table")
    try:
        if table:
            rows = read_table(table)
            print(f"{table}: {len(rows)} rows, all valid")
            return 0
        values = batch_row_values(args) if os.environ.get("YADE_BATCH") else args
        params = RunParams.from_mapping(values)
    except RunParamsError as err:
        sys.stderr.write(f"shear_cell: error: {err}\n")
        return 2
    run(params, quiet=quiet)
    return 0


if __name__ == "__main__":
    status = main()
    if status:
        sys.exit(status)
