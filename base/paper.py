"""The paper's published numbers that the project compares with: Eq. 24 and Table 3.

Each is written here once. Table 2 (the cell sizes) is ``base.cell_geometry.TABLE2_CASES``;
the critical saturation is derived, not copied (``base.saturation.S_CRIT``).
"""
from __future__ import annotations

import numpy as np

from base.saturation import S_CRIT

PAPER_POWER_LAWS = {
    "paper-dry": (0.49, 0.936),
    "paper-S10": (9e-4, 2.39),
    "paper-S20": (4.2e-4, 2.58),
    "paper-S30": (1.3e-4, 2.84),
    "paper-saturated": (0.17, 0.85),
}
"""(A, B) of the apparent viscosity mu = A I^-B (Pa s): Eq. 24 (dry) and Eq. 25 with Table 3."""

PAPER_SATURATIONS = {"paper-dry": 0.0, "paper-S10": 0.10, "paper-S20": 0.20, "paper-S30": 0.30,
                     "paper-saturated": S_CRIT}
"""Saturation (fraction) each law was fitted at; the saturated law holds for S >= S_crit."""

PAPER_NORMAL_STRESS_PA = 1000.0
"""The normal stress of the paper's Figs 11-12 and of the runs at the standard settings."""


def paper_law_key(saturation: float) -> str | None:
    """The paper's law for a saturation: Eq. 24 dry, Table 3 at 10/20/30 % and S >= S_crit;
    None where the paper gives none."""
    if saturation >= S_CRIT:
        return "paper-saturated"
    return {s: key for key, s in PAPER_SATURATIONS.items()}.get(round(saturation, 6))


def paper_viscosity(saturation: float, inertia) -> np.ndarray:
    """The paper's mu = A I^-B (Pa s) at ``inertia`` (NaN where the paper gives no law for S)."""
    key = paper_law_key(saturation)
    inertia = np.asarray(inertia, dtype=float)
    if key is None:
        return np.full_like(inertia, np.nan)
    A, B = PAPER_POWER_LAWS[key]
    return A * inertia ** -B
