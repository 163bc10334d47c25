"""Two sets of finished runs of the same points side by side: the steady means of tau/sigma,
packing fraction, coordination and bridges, each with its batch-means standard error
(``base.steady_state``, over the steady part the summary uses), and the difference over the
combined error sqrt(se_a^2 + se_b^2); wall time and particle-steps/s from the summaries.

    /usr/bin/python3 capillary_law/plugin/compare_runs.py RUNS_A RUNS_B RUN_ID [RUN_ID ...] \
        [--suffix-b _plugin] [--csv results/plugin_check.csv]
(run folder ``RUNS_A/RUN_ID`` against ``RUNS_B/RUN_ID<suffix-b>``); ``--csv`` also writes one row
per run and quantity, with the provenance of both sets of runs.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import pandas as pd

sys.path[:0] = [str(Path(__file__).resolve().parents[2])]
from base.provenance import write_with_provenance  # noqa: E402
from base.steady_state import steady_state  # noqa: E402

QUANTITIES = {"tau/sigma": "shear_stress_Pa", "phi": "packing_fraction", "Z": "coordination_number",
              "bridges": "bridges"}


def steady(run_dir: Path) -> dict:
    summary = json.loads((run_dir / "summary.json").read_text())
    series = pd.read_csv(run_dir / "timeseries.csv")
    out = {"provenance": summary.get("provenance", {}), "wall_time_s": summary["wall_time_s"],
           "particle_steps_per_s": summary["particle_steps_per_s"], "strain": summary["strain"], "converged": summary["converged"]}
    for name, column in QUANTITIES.items():
        s = steady_state(series.strain, series[column])
        scale = summary["normal_stress_Pa"] if name == "tau/sigma" else 1.0
        out[name] = (s.mean / scale, s.stderr / scale)
    return out


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs_a", type=Path)
    p.add_argument("runs_b", type=Path)
    p.add_argument("run_ids", nargs="+")
    p.add_argument("--suffix-b", default="")
    p.add_argument("--csv", type=Path, help="also write the comparison here")
    args = p.parse_args(argv)
    rows, sources = [], {}
    for run_id in args.run_ids:
        a, b = steady(args.runs_a / run_id), steady(args.runs_b / (run_id + args.suffix_b))
        print(run_id)
        for name in QUANTITIES:
            (ma, sa), (mb, sb) = a[name], b[name]
            z = (mb - ma) / math.hypot(sa, sb)
            print(f"  {name:9} {ma:9.4g} +- {sa:7.2g}   {mb:9.4g} +- {sb:7.2g}   "
                  f"diff {mb - ma:+9.3g} = {z:+5.2f} combined errors")
            rows.append({"run_id": run_id, "quantity": name, "mean_a": ma, "stderr_a": sa,
                         "mean_b": mb, "stderr_b": sb, "difference": mb - ma,
                         "combined_errors": z, "wall_time_a_s": a["wall_time_s"],
                         "wall_time_b_s": b["wall_time_s"]})
        print(f"  strain {a['strain']:.2f} / {b['strain']:.2f}, converged {a['converged']} / "
              f"{b['converged']}, wall {a['wall_time_s']:.0f} s / {b['wall_time_s']:.0f} s, "
              f"particle-steps/s {a['particle_steps_per_s']:.3g} / {b['particle_steps_per_s']:.3g}")
        sources[run_id] = {side: {k: r["provenance"].get(k) for k in ("git_commit", "git_dirty", "date_utc")}
                           for side, r in (("a", a), ("b", b))}
    if args.csv:
        write_with_provenance(pd.DataFrame(rows), args.csv,
                              {"runs_a": str(args.runs_a), "runs_b": str(args.runs_b),
                               "suffix_b": args.suffix_b}, runs=sources)


if __name__ == "__main__":
    main()
