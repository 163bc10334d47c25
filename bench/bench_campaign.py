"""Elapsed time of one small table with the two campaign engines, side by side in one run.

The same table of quick rows (Table 2 case 1, dry, I = 0.05, strain 3, one seed a row) runs into
a fresh temporary folder of run folders with each engine in turn:

- ``yade-batch -j 2``: the local engine, one YADE process per row, two at once;
- ``dask LocalCluster x2``: ``python -m yade_scripts.campaign --workers 2``, an embedded
  LocalCluster of two single-threaded workers, one child process per row (what ``make batch``
  runs), its start-up included.

Elapsed is the wall time of the whole command. Writes ``results/bench_campaign.csv`` (engine, rows,
elapsed_s) with its provenance (``--out`` to change it); the load average before each run is in
the provenance's parameters, since a busy machine slows both engines.

    /usr/bin/python3 bench/bench_campaign.py [--rows 4] [--strain 3] [--repeats 1]
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT)]

from base.provenance import write_with_provenance  # noqa: E402

PYTHON = "/usr/bin/python3"
ENV = dict(os.environ, PYTHONPATH=str(ROOT), OMP_NUM_THREADS="1", PYTHONUNBUFFERED="1")


def write_table(path: Path, rows: int, strain: float) -> Path:
    path.write_text("# bench/bench_campaign.py: quick rows, one seed a row\n"
                    "description case inertia_number strain_limit min_strain seed\n"
                    + "".join(f"seed{s} 1 0.05 {strain} {strain} {s}\n" for s in range(1, rows + 1)))
    return path


def engines(table: Path, work: Path) -> dict:
    """Command and working directory of each engine; the table's rows go to <work>/runs."""
    return {
        "yade-batch -j 2": ["yade-batch", "-j", "2", "--job-threads", "1", "--log",
                            str(work / "logs" / "@.log"), str(table),
                            str(ROOT / "yade_scripts" / "shear_cell.py")],
        "dask LocalCluster x2": [PYTHON, "-m", "yade_scripts.campaign", str(table), "--workers",
                                 "2", "--out-dir", str(work / "runs"), "--progress-s", "600"],
    }


def run_engine(name: str, table: Path, rows: int) -> tuple[float, float]:
    """(elapsed s, load average before) of one engine on the table, in a fresh folder."""
    with tempfile.TemporaryDirectory(prefix="bench_campaign_") as tmp:
        work = Path(tmp)
        (work / "logs").mkdir()
        command = engines(table, work)[name]
        load = os.getloadavg()[0]
        start = time.perf_counter()
        proc = subprocess.run(command, cwd=work, env=ENV, capture_output=True, text=True)
        elapsed = time.perf_counter() - start
        done = sorted(p.parent.name for p in (work / "runs").glob("*/summary.json"))
        if proc.returncode != 0 or len(done) != rows:
            sys.exit(f"bench_campaign: {name} failed (exit status {proc.returncode}, {len(done)} "
                     f"of {rows} rows done):\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    return elapsed, load


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--rows", type=int, default=4)
    p.add_argument("--strain", type=float, default=3.0, help="strain limit (= min_strain) of a row")
    p.add_argument("--repeats", type=int, default=1, help="runs of each engine, alternating")
    p.add_argument("--out", type=Path, default=ROOT / "results" / "bench_campaign.csv")
    args = p.parse_args(argv)
    import pandas as pd
    records, loads = [], {}
    with tempfile.TemporaryDirectory(prefix="bench_campaign_table_") as tmp:
        table = write_table(Path(tmp) / "bench_campaign.table", args.rows, args.strain)
        for repeat in range(args.repeats):
            for name in engines(table, Path(tmp)):
                elapsed, load = run_engine(name, table, args.rows)
                print(f"{name}: {args.rows} rows in {elapsed:.1f} s (load average before: "
                      f"{load:.2f})", flush=True)
                records.append({"engine": name, "rows": args.rows, "elapsed_s": round(elapsed, 2)})
                loads[f"{name} #{repeat + 1}"] = round(load, 2)
    write_with_provenance(pd.DataFrame(records), args.out,
                          {"rows": args.rows, "row": f"case 1, dry, I = 0.05, strain_limit = "
                           f"min_strain = {args.strain:g}, seeds 1-{args.rows}",
                           "repeats": args.repeats, "load_average_before": loads})
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
