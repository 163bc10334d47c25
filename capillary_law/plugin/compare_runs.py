"""Two sets of finished runs of the same points side by side: the steady means of tau/sigma,
packing fraction, coordination and bridges, each with its batch-means standard error
(``base.steady_state``, over the steady part the summary uses), and the difference over the
combined error sqrt(se_a^2 + se_b^2); wall time and particle-steps/s from the summaries.

    /usr/bin/python3 capillary_law/plugin/compare_runs.py RUNS_A RUNS_B RUN_ID [RUN_ID ...] \
        [--suffix-b _plugin]
(run folder ``RUNS_A/RUN_ID`` against ``RUNS_B/RUN_ID<suffix-b>``).
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import pandas as pd

sys.path[:0] = [str(Path(__file__).resolve().parents[2])]
from base.steady_state import steady_state  # noqa: E402

QUANTITIES = {"tau/sigma": "shear_stress_Pa", "phi": "packing_fraction", "Z": "coordination_number",
              "bridges": "bridges"}


def steady(run_dir: Path) -> dict:
    summary = json.loads((run_dir / "summary.json").read_text())
    series = pd.read_csv(run_dir / "timeseries.csv")
    out = {"wall_time_s": summary["wall_time_s"], "particle_steps_per_s": summary["particle_steps_per_s"],
           "strain": summary["strain"], "converged": summary["converged"]}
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
    args = p.parse_args(argv)
    for run_id in args.run_ids:
        a, b = steady(args.runs_a / run_id), steady(args.runs_b / (run_id + args.suffix_b))
        print(run_id)
        for name in QUANTITIES:
            (ma, sa), (mb, sb) = a[name], b[name]
            print(f"  {name:9} {ma:9.4g} +- {sa:7.2g}   {mb:9.4g} +- {sb:7.2g}   "
                  f"diff {mb - ma:+9.3g} = {(mb - ma) / math.hypot(sa, sb):+5.2f} combined errors")
        print(f"  strain {a['strain']:.2f} / {b['strain']:.2f}, converged {a['converged']} / "
              f"{b['converged']}, wall {a['wall_time_s']:.0f} s / {b['wall_time_s']:.0f} s, "
              f"particle-steps/s {a['particle_steps_per_s']:.3g} / {b['particle_steps_per_s']:.3g}")


if __name__ == "__main__":
    main()
