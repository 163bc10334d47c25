"""How the runout of a column collapse is named when the DEM and the continuum are compared, for
the code that measures it (isph_fenicsx) and the report that reads it (postprocess).

Runout X = (L - L0) / L0 by each code's own front (the result columns ``dem_runout``,
``continuum_runout``) and by the common fronts, where the free-surface profile first falls below
h* = ``COMMON_FRONT_THICKNESS_D`` grain diameters (columns suffixed ``_h1d``, ``_h2d``);
isph_fenicsx/dem_comparison.py says how each is measured.
"""
from __future__ import annotations

import math

COMMON_FRONT_THICKNESS_D = (1, 2)
"""Thicknesses h*, in grain diameters, at which both codes' fronts are also read."""
FRONTS = {"": "own fronts", **{f"_h{n}d": f"h < {n} d" for n in COMMON_FRONT_THICKNESS_D}}
"""Result-column suffix of each front definition, and its label."""

WIDE_CHANNEL_EXPONENT = (0.9, 0.1)
"""The runout exponent alpha of X ~ a^alpha in wide channels, and its spread."""
WIDE_CHANNEL_SOURCE = "Balmforth & Kerswell 2005, J. Fluid Mech. 538, 399 (abstract)"
"""Where ``WIDE_CHANNEL_EXPONENT`` is stated (its prefactor, "material dependent", is not)."""


def is_rectangle(row: dict) -> bool:
    """A rectangular column (crest = base) of a comparison row (numbers or CSV strings)."""
    return math.isclose(float(row["crest_length_m"]), float(row["column_length_m"]))


def is_dry_rectangle(row: dict) -> bool:
    """A dry rectangular column of a comparison row."""
    return float(row["saturation"]) == 0.0 and is_rectangle(row)


def critical_cohesions(row: dict) -> tuple[float, float] | None:
    """The cohesions below which the column's face may fail (the Rankine bound) and must fail
    (Culmann's wedge) for a comparison row of a cohesive law (numbers or CSV strings), else None:
    a standing height is proportional to c, so each is c H0 / that height
    (``isph_fenicsx.dem_comparison.standing_face_heights``)."""
    cohesion = float(row["cohesion_Pa"])
    if not cohesion > 0:
        return None
    height = float(row["column_height_m"])
    return tuple(cohesion * height / float(row[f"standing_face_height_{bound}_m"])
                 for bound in ("low", "high"))
