"""The collapses of the paper's Section 4.2 as ``CollapseConfig`` objects.

* Fig. 15 (Section 4.2.1): dry collapse of a 0.20 m long, 0.10 m high column of aluminium rods
  (Table 4 material; grain scale from materials/nguyen2017_aluminium_rods.toml) with Eq. (24).
* Figs 16-17 (Section 4.2.2): a trapezoid of the Table 1 sand, dry (Eq. 24) and wet (Eq. 25 with
  Table 3), bulk density from Eq. (26).

* Any rectangular column or trapezoid of a material file's grains (``shape_config``, the ``run``
  command's ``--column`` and ``--trapezoid``).

The trapezoid of Fig. 16 is not dimensioned in the paper. This project uses: vertical back face
on the left wall, base 0.20 m on the bed, crest 0.10 m long at height 0.10 m, straight front face
from (0.10, 0.10) to (0.20, 0) m (45 degrees), i.e. the Fig. 15 column with its front corner cut.
"""
from __future__ import annotations

from base.materials import GrainMaterial, read_material_file

from .geometry import Domain, Shape, rectangle_column, trapezoid_column
from .rheology import Regularisation, bulk_density, parse_rheology
from .solver import CollapseConfig, ConfigError

SLIP_LENGTH = 0.016          # m, Section 4.2.1
NO_SLIP = "no-slip"          # a slip length given as this word: a no-slip bed (bed_slip_length)
NO_SLIP_CELLS = 2e-3         # the no-slip bed's Navier slip length, in cell sizes
DOMAIN = Domain(0.8, 0.13)         # m, Fig. 15; a run stops if the front reaches the right wall
FIG17_DOMAIN = Domain(1.6, 0.13)   # m, Fig. 17: the S >= S_crit material runs beyond 0.8 m
FIG15_TIMES = (0.0, 0.09, 0.12, 0.19, 0.24)
FIG15_T_END = 0.5
COLUMN = (0.20, 0.10)               # length, height (m): Bui et al. 2008, Nguyen et al. 2017
TRAPEZOID = (0.20, 0.10, 0.10)      # base, crest, height (m): this project's choice (see above)
FIG17_CASES = ("paper-dry", "paper-S10", "paper-S20", "paper-S30", "paper-saturated")
FIG17_T_MAX = 1.0
FIG17_STOP_SPEED = 5e-3             # m/s: the deposit is taken as at rest below this speed


def bed_slip_length(slip_length, cells_per_metre: float):
    """The Navier slip length (m) of the bed: ``slip_length`` itself, or for ``NO_SLIP`` a length
    of ``NO_SLIP_CELLS`` cell sizes (1e-5 m at h = 5 mm), far below the cell: a no-slip bed,
    whose contact line still moves (``solver.BedRowVelocity``; tests/test_isph_arrest.py)."""
    return NO_SLIP_CELLS / cells_per_metre if slip_length == NO_SLIP else slip_length


def fig15_config(cells_per_metre: float, t_end: float = FIG15_T_END, rheology: str = "paper-dry",
                 slip_length: float = SLIP_LENGTH, out_dir: str | None = None,
                 regularisation: Regularisation = Regularisation(),
                 grain_diameter_m: float | None = None) -> CollapseConfig:
    """Dry aluminium-rod column of Fig. 15; unit weight 20.4 kN/m3 (Table 4).

    I of Eq. (24) uses the rods' density and, unless ``grain_diameter_m`` is given, their mean
    diameter (materials/nguyen2017_aluminium_rods.toml).
    """
    table4 = read_material_file("table4_nguyen")
    rods = read_material_file("nguyen2017_aluminium_rods")
    law = parse_rheology(rheology, grain_diameter_m or rods["effective_diameter_m"],
                         rods["particle_density_kg_m3"]).with_regularisation(regularisation)
    return CollapseConfig(
        domain=DOMAIN, shape=rectangle_column(*COLUMN), rheology=law,
        granular_density=table4["unit_weight_N_m3"] / table4["gravity_m_s2"],
        gravity=table4["gravity_m_s2"], slip_length=bed_slip_length(slip_length, cells_per_metre),
        cells_per_metre=cells_per_metre,
        t_end=t_end, output_times=tuple(t for t in FIG15_TIMES if t <= t_end) + (t_end,),
        out_dir=out_dir, extra={"case": "fig15", "material": "table4_nguyen + nguyen2017_aluminium_rods"})


def fig17_config(case: str, cells_per_metre: float, t_max: float = FIG17_T_MAX,
                 slip_length: float = SLIP_LENGTH, out_dir: str | None = None,
                 saturation: float | None = None,
                 regularisation: Regularisation = Regularisation()) -> CollapseConfig:
    """Trapezoid of the Table 1 sand for one rheology; the saturation of Eq. (26) is the one the
    law was fitted at (a paper preset's or a fitted file's) unless ``saturation`` is given.

    The S >= S_crit case uses S = S_crit = 34.14 % (the lowest saturation of the regime the
    Table 3 coefficients describe). A ``mu-i:`` law, a law of the saturation (results/
    rheology.json), or a file without a saturation, needs ``saturation``.
    """
    sand = GrainMaterial.load("table1_sand")
    law = parse_rheology(case, sand.particle_diameter_m, sand.particle_density_kg_m3,
                         saturation).with_regularisation(regularisation)
    if saturation is None:
        saturation = law.saturation
    if saturation is None:
        raise ConfigError(f"rheology {case!r} states no saturation: give its saturation")
    rho = bulk_density(sand.porosity, sand.particle_density_kg_m3, saturation, sand.water_density_kg_m3)
    return CollapseConfig(
        domain=FIG17_DOMAIN, shape=trapezoid_column(*TRAPEZOID), rheology=law, granular_density=rho,
        gravity=sand.gravity_m_s2, slip_length=bed_slip_length(slip_length, cells_per_metre),
        cells_per_metre=cells_per_metre,
        t_end=t_max, output_times=(0.0,), stop_speed=FIG17_STOP_SPEED, out_dir=out_dir,
        extra={"case": case, "saturation": saturation, "material": "table1_sand"})


DOMAIN_LENGTH_PER_BASE = 4.0   # the Fig. 15 box: 0.8 m for a 0.2 m column
DOMAIN_HEIGHT_PER_HEIGHT = 1.3  # and 0.13 m over a 0.1 m one


AIR_CELLS_ABOVE = 4               # at least this many cells of air above the material


def default_domain(shape: Shape, cells_per_metre: float) -> Domain:
    """A box as the Fig. 15 one is to its column: 4 bases long, 1.3 heights tall, with at
    least ``AIR_CELLS_ABOVE`` cells of air above the material (the interface needs them)."""
    points = shape.points
    height = float(points[:, 1].max())
    return Domain(DOMAIN_LENGTH_PER_BASE * float(points[:, 0].max()),
                  max(DOMAIN_HEIGHT_PER_HEIGHT * height, height + AIR_CELLS_ABOVE / cells_per_metre))


def shape_config(shape: Shape, rheology: str, material: str, saturation: float | None,
                 cells_per_metre: float, t_end: float, slip_length: float = SLIP_LENGTH,
                 domain: Domain | None = None, regularisation: Regularisation = Regularisation(),
                 stop_speed: float = FIG17_STOP_SPEED) -> CollapseConfig:
    """A collapse of ``shape`` made of ``material``'s grains (a name in materials/ or a file):
    their diameter and density in the inertia number, the bulk density of Eq. (26) at the
    saturation (the law's own unless ``saturation`` is given), a domain from
    ``default_domain`` unless given."""
    grains = GrainMaterial.load(material)
    law = parse_rheology(rheology, grains.particle_diameter_m, grains.particle_density_kg_m3,
                         saturation).with_regularisation(regularisation)
    if saturation is None:
        saturation = law.saturation
    if saturation is None:
        raise ConfigError(f"rheology {rheology!r} states no saturation: give its saturation")
    rho = bulk_density(grains.porosity, grains.particle_density_kg_m3, saturation,
                       grains.water_density_kg_m3)
    return CollapseConfig(
        domain=domain or default_domain(shape, cells_per_metre), shape=shape, rheology=law, granular_density=rho,
        gravity=grains.gravity_m_s2, slip_length=bed_slip_length(slip_length, cells_per_metre),
        cells_per_metre=cells_per_metre,
        t_end=t_end, output_times=(0.0,), stop_speed=stop_speed,
        extra={"case": shape.name, "saturation": saturation, "material": material})
