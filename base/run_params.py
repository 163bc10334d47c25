"""Parameters of one rheometer run: defaults, validation, run id. Pure, no YADE.

The same names serve the command line (``--normal-stress-Pa`` for ``normal_stress_Pa``) and the
columns of a yade-batch table. Every value is checked before a simulation starts; a bad one raises
``RunParamsError`` naming it. What the collapse's parameters share with these (the type checks,
the table, the record, the run-id tags, the material and time step) is ``base.params_table``.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from base import dimensionless
from base.params_table import DEFAULT_WET_LAW, WET_LAW_HELP, TableParams
from base.paper import PAPER_NORMAL_STRESS_PA

from base.cell_geometry import TABLE2_CASES, CellGeometry


WINDOW_STRAIN = 0.05
"""Shear strain per time-series row of a run."""
MIN_WINDOWS = 20
"""A run reaches at least this many windows, so that its steady half holds enough samples."""
WINDOWS_PER_CHUNK = 10
"""Windows between a run's progress lines, stopping tests and checkpoints."""
PREPARATION_CALL_STEPS = 5000
"""Steps per call of the periodic cell's preparation loop; it ends when the shear starts (before
the loop stop was added, a run's shearing loop started at the next multiple of it)."""
SAMPLES_PER_WINDOW = 50
"""Stress samples averaged into one time-series row (one a step in windows shorter than that)."""
MIN_WINDOW_STEPS = 5
"""Fewest time steps a window may span: a faster flow is out of the cell's reach at its time step."""


def window_steps(shear_rate: float, time_step: float) -> tuple[int, int]:
    """(steps between stress samples, steps per window) for windows of shear strain WINDOW_STRAIN."""
    steps = round(WINDOW_STRAIN / shear_rate / time_step)
    sample_every = max(1, steps // SAMPLES_PER_WINDOW)
    return sample_every, sample_every * min(SAMPLES_PER_WINDOW, steps)


CELLS = {"walls": ("lattice", "random"), "periodic": ("random", "lattice")}
"""Cell types and the initial packings each takes, its default first."""


class RunParamsError(ValueError):
    pass


@dataclass(frozen=True)
class RunParams(TableParams):
    """One run's parameters; every one is described, with its unit, in ``HELP``."""

    error = RunParamsError

    saturation: float = 0.0
    normal_stress_Pa: float = PAPER_NORMAL_STRESS_PA
    inertia_number: float = 0.0
    wall_speed_m_s: float = 0.0
    case: int = 2
    n_z: int = 1
    strain_limit: float = 10.0
    min_strain: float = 3.0
    target_rel_error: float = 0.03
    gravity: bool = True
    dt_safety: float = 0.3
    seed: int = 1
    max_wall_time_s: float = 0.0
    material: str = "table1_sand"
    cell: str = "walls"
    n_grains: int = 1000
    packing: str = ""
    wet_law: str = DEFAULT_WET_LAW
    out_dir: str = "runs"
    run_id: str = ""

    def __post_init__(self):
        bad = self.bad
        self.check_types(WHOLE_NUMBERS, strings=False)
        if not 0.0 <= self.saturation <= 1.0:
            bad("saturation", "must lie in [0, 1] (a fraction, 0.1 is 10 %)")
        if not self.normal_stress_Pa > 0:
            bad("normal_stress_Pa", "must be > 0")
        if self.inertia_number < 0:
            bad("inertia_number", "must be >= 0")
        if self.wall_speed_m_s < 0:
            bad("wall_speed_m_s", "must be >= 0")
        if (self.inertia_number > 0) == (self.wall_speed_m_s > 0):
            bad("inertia_number", f"give exactly one of inertia_number and wall_speed_m_s "
                f"(wall_speed_m_s = {self.wall_speed_m_s!r})")
        if int(self.case) not in TABLE2_CASES:
            bad("case", f"must be one of the Table 2 cases {sorted(TABLE2_CASES)}")
        if int(self.n_z) < 1:
            bad("n_z", "must be >= 1")
        if self.strain_limit < MIN_WINDOWS * WINDOW_STRAIN:
            bad("strain_limit", f"must be >= {MIN_WINDOWS * WINDOW_STRAIN:g} "
                f"({MIN_WINDOWS} windows of strain {WINDOW_STRAIN:g})")
        if not 0 < self.min_strain <= self.strain_limit:
            bad("min_strain", f"must lie in (0, strain_limit = {self.strain_limit!r}]")
        if self.max_wall_time_s < 0:
            bad("max_wall_time_s", "must be >= 0 (0: no limit)")
        if not 0 < self.target_rel_error < 1:
            bad("target_rel_error", "must lie in (0, 1)")
        if not 0 < self.dt_safety <= 1:
            bad("dt_safety", "must lie in (0, 1]")
        if self.cell not in CELLS:
            bad("cell", f"must be one of {', '.join(CELLS)}")
        if not self.packing:
            object.__setattr__(self, "packing", CELLS[self.cell][0])
        if self.packing not in CELLS[self.cell]:
            bad("packing", f"a {self.cell} cell takes {' or '.join(CELLS[self.cell])}")
        if self.cell == "periodic":
            if self.wall_speed_m_s > 0:
                bad("wall_speed_m_s", "a periodic cell has no wall: give inertia_number")
            if not 100 <= self.n_grains:
                bad("n_grains", "must be >= 100")
        self.check_wet_law()
        if not isinstance(self.gravity, bool):
            bad("gravity", "must be True or False")
        self.check_material()
        self.make_ints(WHOLE_NUMBERS)
        window = WINDOW_STRAIN / self.shear_rate() / self.time_step()
        if window < MIN_WINDOW_STEPS:
            drive = "inertia_number" if self.inertia_number > 0 else "wall_speed_m_s"
            bad(drive, f"a window of shear strain {WINDOW_STRAIN:g} would span {window:.2g} time "
                f"steps (at least {MIN_WINDOW_STEPS}): the flow is too fast for the time step "
                f"(lower {drive} or dt_safety)")

    @property
    def geometry(self) -> CellGeometry:
        return CellGeometry.table2(self.case, self.n_z, self.grain_material.particle_diameter_m)

    def shear_rate(self) -> float:
        """Nominal gamma_dot: V / L_y when V is given, else I sqrt(sigma/rho_p) / d."""
        if self.wall_speed_m_s > 0:
            return self.wall_speed_m_s / self.geometry.height_y
        m = self.grain_material
        return dimensionless.shear_rate(self.inertia_number, m.particle_diameter_m,
                                        self.normal_stress_Pa, m.particle_density_kg_m3)

    def wall_speed(self) -> float:
        """V: as given, or from the target inertia number, V = gamma_dot L_y."""
        if self.wall_speed_m_s > 0:
            return self.wall_speed_m_s
        return self.shear_rate() * self.geometry.height_y

    def identifier(self) -> str:
        """The run folder name: the run_id if given, else one built from the parameters, with a
        tag for each result-changing parameter that is not at its default (``_nogravity``,
        ``_dt0.5``, ...), so that two runs of different physics never share a folder."""
        if self.run_id:
            return self.run_id
        drive = (f"I{self.inertia_number:.3g}" if self.inertia_number > 0
                 else f"V{self.wall_speed_m_s:.4g}")
        shape = (f"case{self.case}_nz{self.n_z}" if self.cell == "walls"
                 else f"N{self.n_grains}_{self.packing}")
        if self.cell == "walls" and self.packing != CELLS["walls"][0]:
            shape += f"_{self.packing}"
        tags = self.number_tags(NUMBER_TAGS)
        tags += "" if self.gravity else "_nogravity"
        tags += self.material_tag()
        tags += self.wet_law_tag()
        return (f"{self.cell}_{shape}_S{self.saturation:.3g}_"
                f"sig{self.normal_stress_Pa:.4g}_{drive}_seed{self.seed}{tags}")


WHOLE_NUMBERS = ("case", "n_z", "seed", "n_grains")
"""The int parameters: a table or a mapping may give them as floats of whole value."""

HELP = {
    "saturation": "water saturation S, a fraction: 0 dry, 0 < S < S_crit = 0.3414 pendular, "
                  "S >= S_crit saturated",
    "normal_stress_Pa": "applied normal stress sigma (Pa)",
    "inertia_number": "target inertia number I = gamma_dot d / sqrt(sigma / rho_p); give it or "
                      "wall_speed_m_s",
    "wall_speed_m_s": "top-wall speed V (m/s, wall cell only); give it or inertia_number",
    "case": "Table 2 case of the wall cell: 1, 2 or 3 (25x12, 50x25, 100x50 grains)",
    "n_z": "grain layers of the wall cell across the neutral direction z (1: the paper's cell)",
    "strain_limit": "shear strain gamma_dot t at which a run stops at the latest",
    "min_strain": "shear strain before the steady-state rule may stop the run",
    "target_rel_error": "stop once the steady shear stress is steady with this relative "
                        "standard error",
    "gravity": "gravity along -y on the wall cell's specimen (the periodic cell has none)",
    "dt_safety": "time step as a fraction of the grains' Rayleigh time step",
    "seed": "random seed of the initial state",
    "max_wall_time_s": "pause with a checkpoint after this wall time (s; 0: no limit); "
                       "the same command resumes",
    "material": "material file: a name in materials/ or a path to a .toml file",
    "cell": "walls (the paper's wall-driven cell) or periodic (the wall-free rheometer)",
    "n_grains": "grains of the periodic cell (the wall cell counts them from case and n_z)",
    "packing": "initial packing: lattice (the walls' default, the paper's protocol) or random "
               "(the periodic cell's default; in the wall cell a cloud settled under the load)",
    "wet_law": WET_LAW_HELP,
    "out_dir": "folder of the run folders",
    "run_id": "run folder name (default: built from the parameters)",
}
"""The description and unit of each parameter (the command line's --help)."""

DEFAULTS = RunParams.defaults()
NUMBER_TAGS = {"dt_safety": "dt", "strain_limit": "strain", "min_strain": "minstrain",
               "target_rel_error": "err"}
"""Numeric parameters left out of the run id at their defaults, and their tags otherwise."""
OPTIONS = (*NUMBER_TAGS, "gravity", "material", "wet_law")
"""Every result-changing parameter the run id leaves out at its default (it tags the others)."""


def read_table(path: Path) -> list[RunParams]:
    """The rows of a yade-batch table, each validated; raise naming the first bad row and value
    (``TableParams.table_rows``: the values are Python literals)."""
    return [params for _, params in RunParams.table_rows(path)]
