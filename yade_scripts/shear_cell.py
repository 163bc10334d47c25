"""One run of a rheometer cell from the command line, or one row of a yade-batch table.

    /usr/bin/python3 -m yade_scripts.shear_cell --saturation 0.1 --inertia-number 8e-3 [--case 2]
        [--n-z 1] [--normal-stress-Pa 1000] [--strain-limit 10] [--out-dir runs] [--seed 1]
    /usr/bin/python3 -m yade_scripts.shear_cell --cell periodic --n-grains 1000 --inertia-number 0.01
    /usr/bin/python3 -m yade_scripts.shear_cell --check-table yade_scripts/tables/fig12.table [--lines 2-5]
    make batch TABLE=yade_scripts/tables/dry_sweep.table      (yade-batch, one row a run)

Two cells: ``walls``, the paper's wall-driven shear cell (``wall_cell``), and ``periodic``, a
wall-free cell in homogeneous simple shear at constant normal stress (``periodic_cell``). The run
itself is ``runner.run``; its folder is described in ``base.run_folder``. A bad value, a folder
of another run or a damaged one stops with one line naming it and exit status 2, before any
simulation.
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from base.cli import OneLineParser, add_table_check, one_run_main
from base.run_folder import RunFolderError
from base.run_params import DEFAULTS, HELP, RunParams, RunParamsError, read_table


def parse_cli(argv) -> dict:
    p = OneLineParser(
        prog="yade_scripts.shear_cell", formatter_class=argparse.ArgumentDefaultsHelpFormatter,
        description="One run of a rheometer cell (the wall-driven cell of the paper's Section "
                    "4.1, or the wall-free periodic cell). Outputs in OUT_DIR/<run id>/.")
    for name, default in DEFAULTS.items():
        if name == "gravity":
            p.add_argument("--no-gravity", dest="gravity", action="store_false",
                           help="switch off " + HELP[name])
            continue
        kind = type(default)
        p.add_argument("--" + name.replace("_", "-"), dest=name, type=kind, default=default,
                       help=HELP[name], metavar=name.split("_")[-1].upper() if kind is not str
                       else None)
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.add_argument("--verbose", action="store_true", help="YADE's start-up banner too")
    add_table_check(p, "shear-cell runs")
    return vars(p.parse_args(argv))


def batch_row_values(defaults: dict) -> dict:
    """Values of the yade-batch table row this process runs (YADE_BATCH='table:line')."""
    table, _ = os.environ["YADE_BATCH"].rsplit(":", 1)
    read_table(Path(table))
    from yade import utils as yade_utils
    yade_utils.readParamsFromTable(noTableOk=True, **defaults)
    import yade.params.table as row
    return {name: getattr(row, name) for name in defaults}


def main(argv=None) -> int:
    args = parse_cli(sys.argv[1:] if argv is None else argv)
    quiet, verbose = args.pop("quiet"), args.pop("verbose")
    table, lines = args.pop("check_table"), args.pop("lines")

    def start():
        batch = bool(os.environ.get("YADE_BATCH"))
        if not batch:
            params = RunParams.from_mapping(args)
        if verbose:
            os.environ["YADE_VERBOSE"] = "1"
        from yade_scripts import runner  # imports YADE
        if batch:
            params = RunParams.from_mapping(batch_row_values(args))
        runner.run(params, quiet=quiet)

    return one_run_main("shear_cell", (RunParamsError, RunFolderError), table, RunParams, start,
                        fold=False, lines=lines)


if __name__ == "__main__":
    sys.exit(main())
