"""Command line of the collapse solver: ``/usr/bin/python3 -m isph_fenicsx <command> ...``.

Commands (``<command> --help`` lists each one's options, units and defaults):
  run        one collapse: --case fig15|fig17 or any --column L,H or --trapezoid B,C,H of a
             --material's grains (--domain L,H), --rheology PRESET, --slip-length,
             --cells-per-metre, --t-end, --saturation, --id; outputs in runs/collapse/<id>/
  sim-fig15  the Fig. 15 run, writes results/fig15.csv, fig15_surfaces.csv, provenance
  sim-fig17  the five Fig. 17 runs, writes results/fig17.csv, fig17_surfaces.csv, provenance
  sim-dem-comparison  every finished DEM collapse (runs/collapse_dem/) beside the same column
             in the continuum solver with the periodic cell's law; results/collapse_dem_vs_
             continuum.csv, _series.csv, the figure (dem_comparison.py)
  sim-dem-law-scan  one DEM collapse beside continuum runs of its law changed (other
             cohesions, a tensile strength); results/collapse_dem_law_scan<tag>.csv
  runout-law  the dry columns' runout law X = lam a^alpha refitted from the committed
             comparison: results/collapse_runout_law.csv (seconds)
  plot-fig15, plot-fig17, plot-dem-comparison, plot-dem-law-scan   figures from the committed
             results (seconds)
  demo       a coarse, short Fig. 15 collapse end to end (about a minute)

Bad input (unknown preset, slip length <= 0, --t-end 0, a column outside the domain, ...) stops
with one line `isph_fenicsx: error: ...` naming the value and exit status 2, before any mesh is
built and before anything is written.

Run folders: a collapse into a folder runs/collapse/<id>/ that exists REPLACES its outputs: once
the input is valid and the folder's lock is taken, everything in the folder is deleted, then the
run writes its files (no file of the earlier run is left beside the new ones; a run that stops
early leaves no summary.json). While a process runs a folder it holds runs/collapse/<id>/lock
(its pid); another process for the same folder stops with exit status 2; a lock whose process
is dead is taken over. Give another --id (or --tag) to keep an earlier run.

The form compiler's log (FFCx, UFL, the C compiler; a page on a cold cache) is shown only with
--verbose.
"""
from __future__ import annotations

import argparse
import logging
import os
import shutil
import sys
import time
from pathlib import Path

from mpi4py import MPI

from base.cli import DefaultsHelpFormatter, OneLineParser, finite_number
from base.materials import MaterialError

from . import campaign, cases, dem_comparison, plotting
from .geometry import Domain, GeometryError, rectangle_column, trapezoid_column
from .rheology import Regularisation, RheologyError, parse_rheology
from .solver import ConfigError

FIG15_RESOLUTION = 250.0   # cells per metre used for the committed Fig. 15 (h = 4 mm)
FIG17_RESOLUTION = 200.0   # cells per metre used for the committed Fig. 17 (h = 5 mm)
LOCK = "lock"              # runs/collapse/<id>/lock: the pid of the process running the folder
TAKEOVER = "lock.takeover"  # held while a dead process's lock is replaced
STALE_EMPTY_LOCK_S = 60.0  # an empty lock file this old is left by a process that died writing it

INPUT_ERRORS = (ConfigError, RheologyError, GeometryError, MaterialError)


class InputError(ValueError):
    """Bad input found by the command line itself (a name, a combination of options)."""


class FolderBusy(RuntimeError):
    """A run folder that another live process holds, or that cannot be used as a run folder."""


def _say_error(message: str) -> None:
    if MPI.COMM_WORLD.rank == 0:
        sys.stderr.write(f"isph_fenicsx: error: {message}\n")


class _Parser(OneLineParser):
    """Usage errors as one line from rank 0 only."""

    def say(self, message: str) -> None:
        _say_error(message)


def _positive(text: str) -> float:
    value = finite_number(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"{text} must be > 0")
    return value


SLIP_HELP = (f"Navier slip length on the bed in m, > 0, or {cases.NO_SLIP!r}: a no-slip bed "
             f"(a slip length of {cases.NO_SLIP_CELLS:g} cell sizes)")


def _slip_length(text: str):
    return cases.NO_SLIP if text == cases.NO_SLIP else finite_number(text)


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text} must be >= 1")
    return value


def _numbers(count: int, form: str):
    """``count`` positive numbers separated by commas (a shape's or a box's sizes, m)."""
    def parse(text: str) -> tuple:
        parts = text.split(",")
        if len(parts) != count:
            raise argparse.ArgumentTypeError(f"{text!r} is not {form} ({count} numbers)")
        return tuple(_positive(part) for part in parts)
    return parse


def _cohesions(text: str) -> list[float]:
    """Cohesions in Pa separated by commas (each checked by the law it goes into)."""
    return [finite_number(part) for part in text.split(",")]


def _name(what: str, allow_empty: bool = False):
    """A folder or file-name part: one path component (no '/', not '.' or '..')."""
    def parse(text: str) -> str:
        if text == "" and allow_empty:
            return text
        if text in ("", ".", "..") or "/" in text or "\0" in text:
            raise argparse.ArgumentTypeError(
                f"{text!r} is not a valid {what}: one file-name part, no '/', not '.' or '..'")
        return text
    return parse


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="python3 -m isph_fenicsx", description=__doc__, formatter_class=DefaultsHelpFormatter)
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--verbose", action="store_true",
                        help="show the form compiler's log (FFCx, UFL, C compiler)")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def command(name, help, description):
        return sub.add_parser(name, help=help, description=description, formatter_class=DefaultsHelpFormatter,
                              parents=[common])

    run = command("run", "one collapse", "One collapse; outputs in RUNS_DIR/<id>/ (fields.xdmf, "
                  "series.csv, surfaces.csv, summary.json). An existing folder of that id is "
                  "emptied and rerun (its earlier outputs are deleted: give another --id to keep "
                  "them); a folder another live process runs is refused with exit status 2.")
    run.add_argument("--case", choices=("fig15", "fig17"), default="fig15",
                     help="fig15: rod column (0.20 x 0.10 m); fig17: sand trapezoid")
    shape = run.add_mutually_exclusive_group()
    shape.add_argument("--column", type=_numbers(2, "L,H"), default=None, metavar="L,H",
                       help="instead of --case: a rectangular column L long and H high (m) of "
                            "--material's grains")
    shape.add_argument("--trapezoid", type=_numbers(3, "BASE,CREST,HEIGHT"), default=None,
                       metavar="BASE,CREST,HEIGHT",
                       help="instead of --case: a trapezoid (m), vertical back face on the wall")
    run.add_argument("--domain", type=_numbers(2, "LENGTH,HEIGHT"), default=None,
                     metavar="LENGTH,HEIGHT",
                     help="with --column/--trapezoid: the box in m (default: 4 bases long, 1.3 "
                          "heights tall, as Fig. 15's)")
    run.add_argument("--material", default="table1_sand",
                     help="with --column/--trapezoid: the grains, a name in materials/ or a "
                          ".toml file (diameter and density in I, porosity in Eq. (26))")
    run.add_argument("--rheology", default="paper-dry",
                     help="paper-dry, paper-S10/S20/S30, paper-saturated, file:<path>, "
                          "mu-i:<mu_s>,<mu_2>,<I0>")
    run.add_argument("--slip-length", type=_slip_length, default=cases.SLIP_LENGTH, metavar="M",
                     help=SLIP_HELP)
    run.add_argument("--cells-per-metre", type=finite_number, default=FIG15_RESOLUTION, metavar="N",
                     help="mesh resolution in cells per metre (h = 1/N m), >= 20")
    run.add_argument("--t-end", type=finite_number, default=None, metavar="S",
                     help=f"end time in s, > 0 (default: {cases.FIG15_T_END} for fig15; "
                          f"{cases.FIG17_T_MAX}, the maximum time, for fig17)")
    run.add_argument("--saturation", type=finite_number, default=None, metavar="S",
                     help="fig17, --column, --trapezoid: saturation (fraction in [0, 1]) for "
                          "the bulk density of Eq. (26) and a law of the saturation (file:"
                          "results/rheology.json); needed when the rheology states none "
                          "(default: the preset's saturation)")
    run.add_argument("--stop-speed", type=finite_number, default=None, metavar="M_S",
                     help="stop when the granular mass is slower than this, m/s, >= 0; 0 runs to "
                          f"--t-end (default: {cases.FIG17_STOP_SPEED} for fig17, 0 for fig15)")
    run.add_argument("--id", type=_name("--id"), default=None,
                     help="run folder name under RUNS_DIR (default: <case>_<rheology>)")
    run.add_argument("--runs-dir", type=Path, default=campaign.RUNS, metavar="RUNS_DIR",
                     help="folder of the run folders")
    _add_regularisation(run)
    for name, res, t_end, what in (
            ("sim-fig15", FIG15_RESOLUTION, cases.FIG15_T_END, "end time in s, > 0"),
            ("sim-fig17", FIG17_RESOLUTION, cases.FIG17_T_MAX, "maximum time of each run in s, > 0")):
        cmd = command(name, f"rerun {name[4:]} and write its results/ tables",
                      f"Rerun the collapse(s) of {name[4:].replace('fig', 'Fig. ')}; run folders "
                      "runs/collapse/fig<N><tag>_..._n<cells>/ are emptied and rerun (see `run "
                      "--help`); then results/<fig><tag>.csv, _surfaces.csv and provenance, and "
                      "the figure.")
        cmd.add_argument("--cells-per-metre", type=finite_number, default=res, metavar="N",
                         help="mesh resolution in cells per metre (h = 1/N m), >= 20")
        cmd.add_argument("--t-end", type=finite_number, default=t_end, metavar="S", help=what)
        cmd.add_argument("--tag", type=_name("--tag", allow_empty=True), default="",
                         help="suffix of the result files and run folders (e.g. _n150)")
        cmd.add_argument("--slip-length", type=_slip_length, default=cases.SLIP_LENGTH, metavar="M",
                         help=SLIP_HELP)
        _add_regularisation(cmd)
    sub.choices["sim-fig15"].add_argument(
        "--grain-diameter", type=_positive, default=None, metavar="M",
        help="grain diameter d in I of Eq. (24), m, > 0 (default: the rods' mean, "
             "materials/nguyen2017_aluminium_rods.toml)")
    sub.choices["sim-fig15"].add_argument("--rheology", default="paper-dry",
                                          help="as for `run`")
    sub.choices["sim-fig17"].add_argument("--cases", default=",".join(cases.FIG17_CASES),
                                          help="comma-separated subset of the Fig. 17 cases")
    dem = command("sim-dem-comparison", "the DEM collapses beside the continuum solver",
                  "Every finished DEM collapse under DEM_RUNS run again as the same column in the "
                  "continuum solver (isph_fenicsx/dem_comparison.py says how: density, gravity, "
                  "no-slip bed, law, mesh) in runs/collapse/dem_<run id>/, unless that folder "
                  "holds the same column's run by the present sources (read back; --rerun: "
                  "always run); then results/collapse_dem_vs_continuum.csv, _series.csv and "
                  "the figure.")
    dem.add_argument("--dem-runs", type=Path, default=campaign.DEM_RUNS, metavar="DEM_RUNS",
                     help="folder of the DEM collapse run folders")
    dem.add_argument("--rerun", action="store_true",
                     help="run every continuum column again, also one already run with the same "
                          "parameters by the present sources")
    dem.add_argument("--law-file", type=Path, default=Path(dem_comparison.LAW_FILE),
                     help="the rheology file of the law (schema 2, kind cohesive-mu-i)")
    dem.add_argument("--cells-per-height", type=_positive_int, default=None, metavar="N",
                     help="mesh cells over the column height H0 (default: at least "
                          f"{dem_comparison.MIN_CELLS_PER_HEIGHT}, cells no larger than "
                          f"{dem_comparison.MAX_CELL_DIAMETERS} grain diameters)")
    scan = command("sim-dem-law-scan", "one DEM collapse beside its law changed",
                   "One finished DEM collapse beside the continuum run as sim-dem-comparison "
                   "runs it, with the law as fitted and changed: each of --cohesions, each of "
                   "--tensile-strengths, --cohesion-curve (dem_comparison.py, law scan), in runs/collapse/"
                   "scan_<run id>_<variant>/ (read back as sim-dem-comparison does; --rerun: "
                   "always run); then results/collapse_dem_law_scan<tag>.csv.")
    scan.add_argument("--dem-run", type=Path, required=True, metavar="RUN_DIR",
                      help="the DEM collapse's run folder")
    scan.add_argument("--cohesions", type=_cohesions, default=[], metavar="PA,...",
                      help="cohesions in Pa in place of the law's (kept in tension)")
    scan.add_argument("--cohesion-curve", type=Path, default=None, metavar="JSON",
                      help="a variant whose cohesion follows the curve c(p) of this file "
                           "(results/cohesion_curve.json: make cohesion-vs-stress)")
    scan.add_argument("--tensile-strengths", type=lambda text: text.split(","), default=[],
                      metavar="PA|apex|rumpf,...",
                      help="tensile strengths of the law: Pa, apex (c / mu_s), rumpf (the law "
                           "file's Rumpf stress c / k)")
    scan.add_argument("--law-file", type=Path, default=Path(dem_comparison.LAW_FILE),
                      help="the rheology file of the law (schema 2, kind cohesive-mu-i)")
    scan.add_argument("--tag", type=_name("--tag", allow_empty=True), default="",
                      help="suffix of the result file")
    scan.add_argument("--rerun", action="store_true",
                      help="run every variant again, also one already run by the present sources")
    command("plot-dem-comparison", "the DEM comparison figure from the committed results",
            "Figure from results/collapse_dem_vs_continuum*.csv and collapse_runout_law.csv; "
            "runs no simulation.")
    command("runout-law", "the dry columns' runout law from the committed comparison",
            "results/collapse_runout_law.csv refitted from results/collapse_dem_vs_continuum.csv "
            "(runout_law.py); runs no simulation.")
    command("plot-dem-law-scan", "the law scan's figure from the committed results",
            "Figure from results/collapse_dem_law_scan<tag>.csv; runs no simulation."
            ).add_argument("--tag", type=_name("--tag", allow_empty=True), default="",
                           help="suffix of the result file")
    for name in ("plot-fig15", "plot-fig17"):
        command(name, f"{name[5:].replace('fig', 'Fig. ')} from the committed results (seconds)",
                "Figure from results/<fig><tag>.csv (and _surfaces.csv); runs no simulation."
                ).add_argument("--tag", type=_name("--tag", allow_empty=True), default="",
                               help="suffix of the result files (e.g. _n150)")
    command("demo", "a coarse (h = 1 cm), 0.1 s Fig. 15 collapse end to end",
            "A coarse (h = 1 cm), 0.1 s Fig. 15 collapse into runs/collapse/demo/ (emptied "
            "and rerun if it exists).")
    return parser


def _add_regularisation(cmd) -> None:
    defaults = Regularisation()
    cmd.add_argument("--mu-max", type=finite_number, default=defaults.mu_max, metavar="PA_S",
                     help="viscosity cap in Pa s, > 0")
    cmd.add_argument("--inertia-min", type=finite_number, default=defaults.inertia_min, metavar="I",
                     help="floor on the inertia number I, >= 0 (0: off)")
    cmd.add_argument("--gamma-dot-min", type=finite_number, default=defaults.gamma_dot_min,
                     metavar="PER_S", help="floor on the shear rate in 1/s, > 0")
    cmd.add_argument("--p-min", type=finite_number, default=defaults.p_min, metavar="PA",
                     help="floor on the pressure in the inertia number, Pa, > 0")
    cmd.add_argument("--tensile-strength", type=finite_number, default=None, metavar="PA",
                     help="a cohesive law's tensile strength sigma_t in Pa, > 0: its cohesion "
                          "lost linearly from p = 0 to p = -sigma_t (default: kept in tension)")


def _regularisation(args) -> Regularisation:
    return Regularisation(gamma_dot_min=args.gamma_dot_min, p_min=args.p_min,
                          mu_max=args.mu_max, inertia_min=args.inertia_min,
                          tensile_strength=args.tensile_strength)


# --- configurations: built and validated before any folder is touched -------------------------
def _check_rheology(spec: str) -> None:
    """Read --rheology once; an error the reader does not word itself gets the option's name."""
    try:
        parse_rheology(spec)
    except RheologyError:
        raise
    except (ValueError, TypeError, OSError) as err:  # e.g. a file: JSON of the wrong shape
        raise InputError(f"--rheology {spec}: {type(err).__name__}: {err}") from None


def _run_config(args):
    _check_rheology(args.rheology)
    t_end, case = args.t_end, args.case
    if args.column or args.trapezoid:
        shape = rectangle_column(*args.column) if args.column else trapezoid_column(*args.trapezoid)
        config = cases.shape_config(
            shape, args.rheology, args.material, args.saturation, args.cells_per_metre,
            cases.FIG17_T_MAX if t_end is None else t_end, args.slip_length,
            domain=Domain(*args.domain) if args.domain else None,
            regularisation=_regularisation(args))
        case = shape.name
    elif args.domain is not None:
        raise InputError("--domain applies to --column or --trapezoid only")
    elif args.case == "fig15":
        if args.saturation is not None:
            raise InputError(f"--saturation {args.saturation:g} applies to --case fig17 only "
                             "(the Fig. 15 rods are dry)")
        config = cases.fig15_config(args.cells_per_metre,
                                    cases.FIG15_T_END if t_end is None else t_end,
                                    args.rheology, args.slip_length,
                                    regularisation=_regularisation(args))
    else:
        config = cases.fig17_config(args.rheology, args.cells_per_metre,
                                    cases.FIG17_T_MAX if t_end is None else t_end,
                                    args.slip_length, saturation=args.saturation,
                                    regularisation=_regularisation(args))
    if args.stop_speed is not None:
        config.stop_speed = args.stop_speed
    config.validate()
    run_id = args.id
    if run_id is None:
        run_id = f"{case}_{config.rheology.name.replace(':', '_').replace('/', '_')}"
    return config, run_id


def _sim_configs(args) -> list:
    """Every configuration a sim-fig15/sim-fig17 command will run, validated (nothing runs yet)."""
    if args.command == "sim-fig15":
        _check_rheology(args.rheology)
        configs = [cases.fig15_config(args.cells_per_metre, args.t_end, rheology=args.rheology,
                                      slip_length=args.slip_length,
                                      regularisation=_regularisation(args),
                                      grain_diameter_m=args.grain_diameter)]
    else:
        names = args.cases.split(",")
        repeated = sorted({n for n in names if names.count(n) > 1})
        if repeated:
            raise InputError(f"--cases {args.cases!r} names {', '.join(repeated)} more than once")
        configs = [cases.fig17_config(name, args.cells_per_metre, args.t_end,
                                      slip_length=args.slip_length,
                                      regularisation=_regularisation(args)) for name in names]
    for config in configs:
        config.validate()
    return configs


# --- run folders: lock and replacement ---------------------------------------------------------
def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # a process of another user
    return True


def _lock_pid(lock: Path):
    """The pid in a lock file; None while it is being written (empty), 'gone' if it vanished."""
    try:
        text = lock.read_text().strip()
    except FileNotFoundError:
        return "gone"
    try:
        pid = int(text)
    except ValueError:
        return None
    return pid if pid > 0 else None  # kill(0 or -n, 0) would ask a process group


def _stale(lock: Path, pid) -> bool:
    if pid is None:  # empty or unreadable: being written, or its writer died at once
        try:
            return time.time() - lock.stat().st_mtime > STALE_EMPTY_LOCK_S
        except FileNotFoundError:
            return False
    return not _pid_alive(pid)


def _remove_stale_lock(folder: Path, seen) -> None:
    """Delete the lock of a dead process, under a takeover guard: of several processes that
    found it stale, one deletes it (after reading it again) and all retry the O_EXCL create."""
    lock, guard = folder / LOCK, folder / TAKEOVER
    try:
        fd = os.open(guard, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
    except FileExistsError:
        try:  # a guard left by a process that died while taking over
            if time.time() - guard.stat().st_mtime > STALE_EMPTY_LOCK_S:
                guard.unlink()
        except FileNotFoundError:
            pass
        time.sleep(0.05)
        return
    try:
        os.write(fd, f"{os.getpid()}\n".encode())
        os.close(fd)
        now = _lock_pid(lock)
        if now == seen and _stale(lock, now):
            lock.unlink(missing_ok=True)
    finally:
        guard.unlink(missing_ok=True)


class RunFolders:
    """The run folders this process holds: locked (O_EXCL lock file with our pid) and, just
    before their run, emptied. All on MPI rank 0; the outcome is broadcast to every rank.
    ``hint`` is the option that names another folder (--id, --tag) for the messages."""

    def __init__(self, hint: str = "--id"):
        self.hint = hint
        self.held: list[Path] = []
        self.created: set[Path] = set()   # made by the claim (removed again if never run)
        self.emptied: set[Path] = set()

    def _collective(self, action, folder: Path) -> None:
        comm = MPI.COMM_WORLD
        message = None
        if comm.rank == 0:
            try:
                action(folder)
            except (FolderBusy, OSError) as err:
                message = str(err)
            except Exception as err:  # never leave the other ranks waiting in bcast
                message = f"{folder}: {type(err).__name__}: {err}"
        message = comm.bcast(message, root=0)
        if message:
            raise FolderBusy(message)

    def claim(self, folder: Path) -> None:
        folder = Path(folder).absolute()
        if folder not in self.held:
            self._collective(self._lock, folder)
            self.held.append(folder)

    def prepare(self, folder: Path) -> None:
        """Claim the folder and delete the outputs of an earlier run in it (once)."""
        folder = Path(folder).absolute()
        self.claim(folder)
        if folder not in self.emptied:
            self._collective(self._empty, folder)
            self.emptied.add(folder)

    def _lock(self, folder: Path) -> None:
        if folder.is_symlink() or (folder.exists() and not folder.is_dir()):
            raise FolderBusy(f"{folder} is not a plain folder; give another {self.hint} or "
                             "delete it")
        if not folder.exists():
            folder.mkdir(parents=True, exist_ok=True)
            self.created.add(folder)
        lock = folder / LOCK
        for _ in range(50):
            try:
                fd = os.open(lock, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            except FileExistsError:
                pid = _lock_pid(lock)
                if pid == "gone":
                    continue
                if not _stale(lock, pid):
                    raise FolderBusy(
                        f"{folder} is being run by process {pid if pid is not None else '?'} "
                        f"(lock {lock}); wait for it to end or give another {self.hint}") from None
                _remove_stale_lock(folder, pid)
                continue
            os.write(fd, f"{os.getpid()}\n".encode())
            os.close(fd)
            return
        raise FolderBusy(f"could not take the lock {lock}; another process keeps taking it")

    @staticmethod
    def _empty(folder: Path) -> None:
        for entry in folder.iterdir():
            if entry.name in (LOCK, TAKEOVER):
                continue
            if entry.is_dir() and not entry.is_symlink():
                shutil.rmtree(entry)
            else:
                entry.unlink()

    def release(self) -> None:
        """Unlock; a folder this process made and never ran in is removed again."""
        if MPI.COMM_WORLD.rank == 0:
            for folder in self.held:
                lock = folder / LOCK
                if _lock_pid(lock) == os.getpid():
                    lock.unlink(missing_ok=True)
                if folder in self.created and folder not in self.emptied:
                    try:
                        folder.rmdir()
                    except OSError:
                        pass
        self.held.clear()


def _run_folder(run_id: str) -> Path:
    return campaign.RUNS / run_id


def _claiming_run_config(folders: RunFolders, run_config):
    """campaign.run_config in a claimed folder, emptied before its run (a reused run is read)."""
    def run_config_in_claimed_folder(config, run_id, reuse=False):
        return run_config(config, run_id, reuse, prepare=folders.prepare)
    return run_config_in_claimed_folder


def _quiet(verbose: bool) -> None:
    """Silence INFO logging (FFCx/UFL and the C compiler's "running build_ext", "gcc ..."):
    ffcx calls logging.basicConfig() and distutils resets the root level to INFO on every
    compile, so a logger level does not stick; logging.disable does. Warnings still show."""
    if not verbose:
        logging.disable(logging.INFO)
        for name in ("ffcx", "FFCx", "UFL", "ufl"):
            logging.getLogger(name).setLevel(logging.WARNING)


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    _quiet(args.verbose)
    folders = RunFolders("--tag" if args.command.startswith("sim-") else "--id")
    run_config = campaign.run_config
    try:
        try:  # the input: every value checked, nothing written
            if args.command == "run":
                config, run_id = _run_config(args)
                folder = Path(args.runs_dir) / run_id
            elif args.command in ("sim-fig15", "sim-fig17"):
                _sim_configs(args)
            elif args.command == "sim-dem-comparison":
                comparison = campaign.dem_comparison_cases(args.dem_runs, args.law_file,
                                                           args.cells_per_height)  # every run of the command validated before the first starts
            elif args.command == "sim-dem-law-scan":
                scanned, variants = campaign.law_scan_cases(args.dem_run, args.cohesions,
                                                            args.tensile_strengths, args.law_file,
                                                            args.cohesion_curve)
            elif args.command == "demo":
                config, run_id = cases.fig15_config(cells_per_metre=100.0, t_end=0.1), "demo"
                config.validate()
                folder = _run_folder(run_id)
        except (ValueError, TypeError, OSError) as err:  # bad input (a rheology file, ...)
            _say_error(str(err))
            return 2
        try:
            if args.command in ("run", "demo"):
                folders.prepare(folder)
                if args.command == "run" and args.runs_dir != campaign.RUNS:
                    run_id = str(folder.absolute())  # run_config's RUNS / run_id is then folder
                campaign.run_config(config, run_id)
            elif args.command == "sim-fig15":
                folders.claim(_run_folder(f"fig15{args.tag}_n{int(args.cells_per_metre)}"))
                campaign.run_config = _claiming_run_config(folders, run_config)
                campaign.sim_fig15(args.cells_per_metre, args.t_end, args.tag,
                                   rheology=args.rheology, slip_length=args.slip_length,
                                   regularisation=_regularisation(args),
                                   grain_diameter_m=args.grain_diameter)
                print("\n".join(map(str, plotting.plot_fig15(tag=args.tag))))
            elif args.command == "sim-fig17":
                names = args.cases.split(",")
                for name in names:  # all at once: a busy folder stops the command before any run
                    folders.claim(_run_folder(f"fig17{args.tag}_{name}_n{int(args.cells_per_metre)}"))
                campaign.run_config = _claiming_run_config(folders, run_config)
                campaign.sim_fig17(args.cells_per_metre, args.t_end, case_names=names,
                                   tag=args.tag, slip_length=args.slip_length,
                                   regularisation=_regularisation(args))
                print("\n".join(map(str, plotting.plot_fig17(tag=args.tag))))
            elif args.command == "sim-dem-comparison":
                for _, dem_run, _ in comparison:  # all at once, as for sim-fig17
                    folders.claim(_run_folder(f"dem_{dem_run.run_id}"))
                campaign.run_config = _claiming_run_config(folders, run_config)
                campaign.sim_dem_comparison(comparison, args.law_file, args.dem_runs,
                                            reuse=not args.rerun)
                print("\n".join(map(str, plotting.plot_dem_comparison())))
            elif args.command == "sim-dem-law-scan":
                for slug, _, _ in variants:
                    folders.claim(_run_folder(campaign.law_scan_run_id(scanned.run_id, slug)))
                campaign.run_config = _claiming_run_config(folders, run_config)
                campaign.sim_law_scan(scanned, variants, args.law_file, args.tag,
                                      reuse=not args.rerun,
                                      cohesion_curve_file=args.cohesion_curve)
                print("\n".join(map(str, plotting.plot_law_scan(tag=args.tag))))
            elif args.command == "plot-dem-law-scan":
                print("\n".join(map(str, plotting.plot_law_scan(tag=args.tag))))
            elif args.command == "runout-law":
                print(campaign.runout_law_from_results())
            elif args.command == "plot-dem-comparison":
                print("\n".join(map(str, plotting.plot_dem_comparison())))
            elif args.command == "plot-fig15":
                paths = plotting.plot_fig15(tag=args.tag) + plotting.plot_fig15_variants()
                print("\n".join(map(str, paths)))
            elif args.command == "plot-fig17":
                print("\n".join(map(str, plotting.plot_fig17(tag=args.tag))))
        except (*INPUT_ERRORS, FolderBusy, FileNotFoundError) as err:
            _say_error(str(err))
            return 2
    finally:
        campaign.run_config = run_config
        folders.release()
    return 0


if __name__ == "__main__":
    sys.exit(main())
