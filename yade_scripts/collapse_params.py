"""Parameters of one DEM column collapse: defaults, validation, run id, batch table. Pure, no YADE.

A column of the Table 1 grains, ``column_length_d`` grain diameters long (L0) and
``aspect_ratio`` L0 high (H0 = a L0), ``width_d`` diameters thick across a periodic direction,
collapses along a rough bed when its gate is removed (``yade_scripts.column_collapse``). The same
names serve the command line (``--aspect-ratio`` for ``aspect_ratio``) and the columns of a
yade-batch table (``yade_scripts/collapse/collapse_dem.table``). Every value is checked before a
simulation starts; a bad one raises ``CollapseParamsError`` naming it. What these share with the
rheometer's parameters (the type checks, the table, the record, the run-id tags, the material and
time step) is ``base.params_table``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from base.params_table import DEFAULT_WET_LAW, WET_LAW_HELP, TableParams


class CollapseParamsError(ValueError):
    pass


MIN_WIDTH_D = 4
"""Fewest grain diameters across the periodic thickness (an earlier attempt measured the dry
a = 0.5 runout 1.500 against 1.503, normalised, for W = 4 d against 6 d)."""
MIN_LENGTH_D = 4
MIN_HEIGHT_D = 4
"""Fewest grain diameters of the column height: its packing is measured one diameter away from
the bed and from the top."""
MAX_ASPECT_RATIO = 10.0
MIN_TIME_TAU = 2.0
"""A collapse runs at least the free-fall time of its column, sqrt(2) tau (tau = sqrt(H0/g))."""


@dataclass(frozen=True)
class CollapseParams(TableParams):
    """One collapse's parameters; every one is described, with its unit, in ``HELP``."""

    error = CollapseParamsError

    saturation: float = 0.0
    aspect_ratio: float = 0.5
    column_length_d: int = 40
    width_d: int = 4
    seed: int = 1
    front_angle_deg: float = 90.0
    dt_safety: float = 0.3
    max_time_tau: float = 25.0
    material: str = "table1_sand"
    wet_law: str = DEFAULT_WET_LAW
    max_wall_time_s: float = 0.0
    out_dir: str = "runs/collapse_dem"
    run_id: str = ""

    def __post_init__(self):
        bad = self.bad
        self.check_types(WHOLE_NUMBERS, strings=True)
        self.make_ints(WHOLE_NUMBERS)
        if not 0.0 <= self.saturation <= 1.0:
            bad("saturation", "must lie in [0, 1] (a fraction, 0.1 is 10 %)")
        if not 0 < self.aspect_ratio <= MAX_ASPECT_RATIO:
            bad("aspect_ratio", f"must lie in (0, {MAX_ASPECT_RATIO:g}]")
        if self.column_length_d < MIN_LENGTH_D:
            bad("column_length_d", f"must be >= {MIN_LENGTH_D}")
        if self.aspect_ratio * self.column_length_d < MIN_HEIGHT_D:
            bad("aspect_ratio", f"the column would be {self.aspect_ratio * self.column_length_d:g}"
                f" grains high (at least {MIN_HEIGHT_D}): raise it or column_length_d")
        if self.width_d < MIN_WIDTH_D:
            bad("width_d", f"must be >= {MIN_WIDTH_D}")
        if self.seed < 0:
            bad("seed", "must be >= 0")
        flattest = math.degrees(math.atan(self.aspect_ratio))
        if not flattest < self.front_angle_deg <= 90.0:
            bad("front_angle_deg", f"must lie in ({flattest:.4g}, 90] (a face from the crest to "
                "the base's end at x = L0: 90 a rectangle; atan(a) would leave no crest)")
        if not 0 < self.dt_safety <= 1:
            bad("dt_safety", "must lie in (0, 1]")
        if self.max_time_tau < MIN_TIME_TAU:
            bad("max_time_tau", f"must be >= {MIN_TIME_TAU:g}")
        if self.max_wall_time_s < 0:
            bad("max_wall_time_s", "must be >= 0 (0: no limit)")
        self.check_material()
        self.check_wet_law()

    @property
    def column_length_m(self) -> float:
        """L0."""
        return self.column_length_d * self.grain_material.particle_diameter_m

    @property
    def column_height_m(self) -> float:
        """H0 = a L0, the height the column is trimmed to."""
        return self.aspect_ratio * self.column_length_m

    @property
    def crest_length_m(self) -> float:
        """The column's top, from the back wall: L0 - H0 / tan(front angle), L0 for a rectangle
        (the front face runs straight from the crest's end down to the base's end at x = L0)."""
        if self.front_angle_deg == 90.0:
            return self.column_length_m
        return self.column_length_m - self.column_height_m / math.tan(
            math.radians(self.front_angle_deg))

    @property
    def width_m(self) -> float:
        return self.width_d * self.grain_material.particle_diameter_m

    @property
    def time_scale_s(self) -> float:
        """tau = sqrt(H0 / g), the collapse's time scale (Lajeunesse et al. 2005)."""
        return math.sqrt(self.column_height_m / self.grain_material.gravity_m_s2)

    def identifier(self) -> str:
        """The run folder name: the run_id if given, else built from the parameters, with a tag
        for each result-changing parameter off its default (``_dt0.5``, ``_tmax5``)."""
        if self.run_id:
            return self.run_id
        tags = self.number_tags(NUMBER_TAGS) + self.material_tag() + self.wet_law_tag()
        return (f"a{self.aspect_ratio:g}_S{self.saturation:.3g}_L{self.column_length_d}d_"
                f"W{self.width_d}d_seed{self.seed}{tags}")


WHOLE_NUMBERS = ("column_length_d", "width_d", "seed")
"""The int parameters: a table or a mapping may give them as floats of whole value."""


HELP = {
    "saturation": "water saturation S, a fraction: 0 dry, 0 < S < S_crit = 0.3414 pendular "
                  "(capillary bridges, Eqs 21, 23), S >= S_crit saturated (buoyancy, Eq. 22)",
    "aspect_ratio": "a = H0 / L0 of the column before release",
    "column_length_d": "L0, the column's length along the flow, in grain diameters",
    "width_d": f"W, the periodic thickness across the flow, in grain diameters (>= {MIN_WIDTH_D})",
    "seed": "random seed of the grain cloud the column is deposited from",
    "front_angle_deg": "angle of the column's front face to the bed (degrees): 90 a rectangular "
                       "column, less a trapezoid whose face runs from the crest down to x = L0 "
                       "(45 with a = 0.5: the Fig. 16 trapezoid, crest L0 / 2); the grains above "
                       "the face are removed with the gate at release",
    "dt_safety": "time step as a fraction of the grains' Rayleigh time step",
    "max_time_tau": "the collapse stops at rest, or at this time after release at the latest, "
                    "in units of tau = sqrt(H0/g)",
    "material": "material file: a name in materials/ or a path to a .toml file",
    "wet_law": WET_LAW_HELP,
    "max_wall_time_s": "pause with a checkpoint after this wall time (s; 0: no limit); the same "
                       "command resumes",
    "out_dir": "folder of the collapse run folders",
    "run_id": "run folder name (default: built from the parameters)",
}
"""The description and unit of each parameter (the command line's --help)."""

DEFAULTS = CollapseParams.defaults()
NUMBER_TAGS = {"front_angle_deg": "front", "dt_safety": "dt", "max_time_tau": "tmax"}
"""Numeric parameters left out of the run id at their defaults, and their tags otherwise."""


def read_table(path: Path) -> dict[int, CollapseParams]:
    """The rows of a yade-batch table of collapses by their line number in the file (yade-batch's
    ``YADE_BATCH=table:line``), each validated; raise naming the first bad line and value
    (``TableParams.table_rows``: the values are Python literals)."""
    return dict(CollapseParams.table_rows(path))
