"""The runs of the paper's geometry (Table 2 case 2, n_z = 1, wall cell) that Figs 11-13 use."""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from base.paper import paper_law_key, paper_viscosity
from postprocess.collect import campaign_runs, load_summaries, select

COLUMNS = ["run_id", "saturation", "regime", "normal_stress_Pa", "inertia_number",
           "shear_rate_1_s", "bulk_shear_rate_1_s", "shear_stress_Pa", "shear_stress_stderr_Pa",
           "friction_coefficient", "friction_coefficient_stderr", "apparent_viscosity_Pa_s",
           "apparent_viscosity_stderr_Pa_s", "packing_fraction", "coordination_number",
           "bridges", "profile_nonlinearity", "strain", "converged", "wall_time_s", "git_commit"]


def paper_cell(frame: pd.DataFrame, vary: tuple[str, ...] = ()) -> pd.DataFrame:
    """The runs of the paper's geometry at the standard settings but for ``vary``."""
    return campaign_runs(select(frame, cell="walls", case=2, n_z=1), vary=vary)


def paper_runs(runs: Path) -> pd.DataFrame:
    frame = paper_cell(load_summaries(runs))
    return frame[COLUMNS].sort_values(["normal_stress_Pa", "saturation", "inertia_number"])


def with_paper(frame: pd.DataFrame) -> pd.DataFrame:
    """Add the paper's viscosity at each run's S and I, and our ratio to it."""
    out = frame.copy()
    out["paper_law"] = [paper_law_key(s) for s in out.saturation]
    out["paper_viscosity_Pa_s"] = [float(paper_viscosity(s, i)) for s, i in
                                   zip(out.saturation, out.inertia_number)]
    out["ratio_to_paper"] = out.apparent_viscosity_Pa_s / out.paper_viscosity_Pa_s
    return out
