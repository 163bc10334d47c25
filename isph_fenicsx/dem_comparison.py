"""The continuum solver beside the DEM column collapses of the same grains.

Each finished DEM collapse (``runs/collapse_dem/<run id>/``: ``params.json``, ``summary.json``,
``timeseries.csv``, written by ``yade_scripts/column_collapse.py`` and read here as data) is run
again in the continuum solver, as the same column of the same grains:

* shape: the DEM column, L0 x H0, against the back wall (x = 0), or its trapezoid (base L0,
  the crest ``crest_length_m`` of the DEM run's summary, height H0; a rectangle in the runs made
  before trapezoids existed, whose summary does not name a crest);
* bulk density: phi0 rho_p, phi0 the DEM column's packing fraction at release (the DEM grains
  carry no water mass: the bridges are forces, Eq. 23, not mass);
* gravity: g, or g (1 - rho_w / rho_p) in a saturated run (the buoyancy of Eq. 22 on every grain
  is a uniform reduction of the weight; the inertia is the grains');
* bed: no slip (the DEM bed is a layer of fixed grains; ``cases.bed_slip_length``); the right
  wall at the end of the DEM's bed;
* law: the periodic cell's law (``results/rheology.json`` through ``file:``) at the run's
  saturation: mu(I) with the cohesion c(S) of the pendular regime, no cohesion dry or saturated
  (a saturated run takes the file's saturated row: above S_crit the law does not depend on S);
  the inertia number with the grains' diameter and density;
* mesh (``mesh_cells_per_metre``): at least ``MIN_CELLS_PER_HEIGHT`` cells over H0 and cells
  no larger than the thickest common-front thickness below (2 d), so that the thickness at
  which both fronts are read is resolved at every aspect ratio (a = 0.5, L0 = 40 d: 20 cells of
  1 d over H0; a = 1: 20 of 2 d; a = 2: 40 of 2 d); run to the DEM run's last time.

Fronts, two definitions, runout (L - L0) / L0 with each:

* each code's own: the DEM's the furthest grain tip of the deposit (``yade_scripts/
  collapse_measure.py``: the bins up to the first one thinner than half a grain), the
  continuum's the largest x of the level set's zero contour;
* one for both (``profile_front``, ``common_fronts``): where the free-surface profile h(x) first
  falls below a thickness h*, for h* = ``COMMON_FRONT_THICKNESS_D`` grain diameters, its advance
  from where the same code put it at t = 0 giving the runout; the DEM's h(x) is its
  coarse-grained thickness at the final output (``free_surface.csv``: the grain volume of each
  2 d bin over phi0 W dx, the height it fills at the column's packing fraction), the
  continuum's the height of its zero contour (the material fills it at phi0). A tail one or
  two grains thick, which the grains resolve and cells of one or two grains do not, then
  counts in neither.
Cohesion number: c / (rho_bulk g H0) (the Co of Abramian, Staron & Lagree 2020, with the bulk
density the column has).

A law scan (``law_variant``, ``campaign.sim_law_scan``) runs one DEM column's continuum twin
with the law changed: another cohesion, or a tensile strength (``rheology.Regularisation.
tensile_strength``): ``apex`` for the Drucker-Prager apex c / mu_s, ``rumpf`` for the Rumpf
stress sigma_R = phi Z_b F_cap / (pi d^2) of the law file (its ``rumpf_cohesion`` form,
c = k sigma_R: sigma_R = c / k, the wet packing's tensile strength by Rumpf's estimate); or the
cohesion curve the periodic cell measured below the law's domain (``rheology.Rheology.
cohesion_curve``, results/cohesion_curve.json of ``postprocess.low_pressure``).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from base.params_table import DEFAULT_WET_LAW, NOT_PHYSICS
from base.runout import COMMON_FRONT_THICKNESS_D
from base.saturation import SATURATED, regime

from . import cases
from .geometry import Domain, Shape, rectangle_column, trapezoid_column
from .rheology import parse_rheology
from .solver import CollapseConfig, surface_height

MIN_CELLS_PER_HEIGHT = 20   # cells over the column height H0, at least
MAX_CELL_DIAMETERS = max(COMMON_FRONT_THICKNESS_D)   # the largest cell, in grain diameters
LAW_FILE = "results/rheology.json"


class DemRunError(ValueError):
    """A DEM run folder that cannot be compared (unfinished, or missing a file)."""


@dataclass(frozen=True)
class DemCollapse:
    """What the comparison takes from one finished DEM collapse."""

    run_id: str
    aspect_ratio: float
    saturation: float
    column_length_m: float
    column_height_m: float
    crest_length_m: float
    packing_fraction: float
    grain_diameter_m: float
    grain_density_kg_m3: float
    water_density_kg_m3: float
    gravity_m_s2: float
    bed_end_m: float
    time_scale_s: float
    final_time_s: float
    runout: float
    height_ratio: float
    at_rest: bool
    wet_law: str
    """How the DEM computed its pendular law (``base.params_table.WET_LAWS``)."""
    column: tuple
    """The run's parameters but for how it computed its law and where it was written: two runs
    of one column have the same."""
    initial_profile: tuple[np.ndarray, np.ndarray]
    """(x, h) of the coarse-grained free surface at release (m)."""
    final_profile: tuple[np.ndarray, np.ndarray]
    """(x, h) of the coarse-grained free surface at the last output (m)."""

    @classmethod
    def read(cls, run_dir: Path) -> "DemCollapse":
        files = {name: run_dir / name for name in ("params.json", "summary.json")}
        missing = [str(path) for path in files.values() if not path.is_file()]
        if missing:
            raise DemRunError(f"{run_dir}: no {', '.join(missing)} (not a finished DEM collapse)")
        params, summary = (json.loads(path.read_text()) for path in files.values())
        material = params["material_values"]
        L0, H0 = float(summary["column_length_m"]), float(summary["column_height_m"])
        crest = float(summary.get("crest_length_m", L0))
        return cls(run_id=summary["run_id"], aspect_ratio=float(summary["aspect_ratio"]),
                   saturation=float(summary["saturation"]),
                   column_length_m=L0, column_height_m=H0, crest_length_m=crest,
                   packing_fraction=float(summary["packing_fraction"]),
                   grain_diameter_m=2.0 * float(material["particle_radius_m"]),
                   grain_density_kg_m3=float(material["particle_density_kg_m3"]),
                   water_density_kg_m3=float(material["water_density_kg_m3"]),
                   gravity_m_s2=float(material["gravity_m_s2"]),
                   bed_end_m=float(params["bed_end_m"]), time_scale_s=float(summary["time_scale_s"]),
                   final_time_s=_last_time(run_dir),
                   runout=float(summary["runout"]), height_ratio=float(summary["height_ratio"]),
                   at_rest=bool(summary["at_rest"]),
                   wet_law=params.get("wet_law", DEFAULT_WET_LAW),
                   column=tuple(sorted((k, repr(v)) for k, v in params.items()
                                       if k not in (*NOT_PHYSICS, "wet_law"))),
                   **_profiles(run_dir))

    @property
    def bulk_density(self) -> float:
        return self.packing_fraction * self.grain_density_kg_m3

    @property
    def gravity(self) -> float:
        """g net of buoyancy in a saturated run (Eq. 22), g otherwise."""
        if regime(self.saturation) == SATURATED:
            return self.gravity_m_s2 * (1.0 - self.water_density_kg_m3 / self.grain_density_kg_m3)
        return self.gravity_m_s2


def _last_time(run_dir: Path) -> float:
    """Time of the DEM run's last output after release (s)."""
    series = run_dir / "timeseries.csv"
    if not series.is_file():
        raise DemRunError(f"{run_dir}: no timeseries.csv")
    last = series.read_text().strip().splitlines()
    header = last[0].split(",")
    return float(last[-1].split(",")[header.index("time_s")])


def _profiles(run_dir: Path) -> dict:
    """``initial_profile`` and ``final_profile``: (x_m, thickness_m) of the DEM run's
    coarse-grained free surface at its first output (release) and its last."""
    path = run_dir / "free_surface.csv"
    if not path.is_file():
        raise DemRunError(f"{run_dir}: no free_surface.csv (the DEM run's free surface)")
    table = np.genfromtxt(path, delimiter=",", names=True)
    first, last = (table[table["step"] == step] for step in (table["step"].min(),
                                                            table["step"].max()))
    return {"initial_profile": (first["x_m"], first["thickness_m"]),
            "final_profile": (last["x_m"], last["thickness_m"])}


def dem_collapsed_area(dem: DemCollapse) -> float:
    """int max(h_final - h_release, 0) dx on the DEM's bins (m^2): the area the material moved
    into, Fig. 17's collapsed area (``campaign.collapsed_area`` for the continuum)."""
    (x, h0), (_, h1) = dem.initial_profile, dem.final_profile
    return float(np.sum(np.maximum(h1 - h0, 0.0)) * (x[1] - x[0]))


def profile_front(x: np.ndarray, h: np.ndarray, threshold: float) -> float:
    """Where the profile h(x) (x increasing) first falls below ``threshold`` beyond its thickest
    point, interpolated linearly between the samples on either side (a contour that stops short
    of the back wall does not end the deposit there); NaN if it is nowhere as thick, the last x
    if it never falls below it."""
    h = np.asarray(h)
    top = int(np.argmax(h))
    if h[top] < threshold:
        return float("nan")
    below = np.flatnonzero(h[top:] < threshold)
    if not below.size:
        return float(x[-1])
    i = top + below[0]
    return float(np.interp(threshold, [h[i], h[i - 1]], [x[i], x[i - 1]]))


def law_saturation(saturation: float, law_file: Path) -> float:
    """The saturation at which to read the law file: the run's, or in the saturated regime the
    file's saturated row (the law does not depend on S above S_crit)."""
    if regime(saturation) != SATURATED:
        return saturation
    rows = [row["saturation"] for row in json.loads(Path(law_file).read_text())["cohesion_Pa"]
            if regime(row["saturation"]) == SATURATED]
    if not rows:
        raise DemRunError(f"{law_file} has no saturated row for the saturated run")
    return float(min(rows))


def mesh_cells_per_metre(dem: DemCollapse, cells_per_height: int | None = None) -> float:
    """The comparison's mesh (module docstring), or ``cells_per_height`` cells over H0."""
    if cells_per_height is not None:
        return cells_per_height / dem.column_height_m
    return max(MIN_CELLS_PER_HEIGHT / dem.column_height_m,
               1.0 / (MAX_CELL_DIAMETERS * dem.grain_diameter_m))


def continuum_config(dem: DemCollapse, law_file: Path = Path(LAW_FILE),
                     cells_per_height: int | None = None) -> CollapseConfig:
    """The DEM column as a continuum collapse (module docstring); ``cells_per_height`` cells
    over H0 in place of the comparison's mesh."""
    law = parse_rheology(f"file:{law_file}", dem.grain_diameter_m, dem.grain_density_kg_m3,
                         law_saturation(dem.saturation, law_file))
    cells_per_metre = mesh_cells_per_metre(dem, cells_per_height)
    L0, H0 = dem.column_length_m, dem.column_height_m
    shape = (rectangle_column(L0, H0) if dem.crest_length_m == L0
             else trapezoid_column(L0, dem.crest_length_m, H0))
    height = cases.default_domain(shape, cells_per_metre).height
    outputs = tuple(float(t) for t in np.arange(0.0, dem.final_time_s + 1e-12, dem.time_scale_s))
    return CollapseConfig(
        domain=Domain(dem.bed_end_m, height), shape=shape, rheology=law,
        granular_density=dem.bulk_density, gravity=dem.gravity,
        slip_length=cases.bed_slip_length(cases.NO_SLIP, cells_per_metre),
        cells_per_metre=cells_per_metre, t_end=dem.final_time_s, output_times=outputs,
        progress=False, extra={"case": f"dem:{dem.run_id}", "saturation": dem.saturation,
                               "material": "DEM column of runs/collapse_dem"})


NAMED_TENSILE_STRENGTHS = ("apex", "rumpf")
"""The tensile strengths ``tensile_strength`` derives from the law (module docstring)."""


def tensile_strength(name: str, config: CollapseConfig, law_file: Path) -> float:
    """A tensile strength in Pa: a number, or ``apex`` (c / mu_s) or ``rumpf`` (c / k of the law
    file's Rumpf form) of the configuration's law (module docstring); refused for a law without
    cohesion, where it would change nothing."""
    law = config.rheology
    if law.kind != "cohesive-mu-i" or not law.coefficients[3] > 0:
        raise ValueError(f"tensile strength {name!r}: the law {law.name} has no cohesion")
    mu_s, cohesion = law.coefficients[0], law.coefficients[3]
    if name == "apex":
        if not mu_s > 0:
            raise ValueError(f"tensile strength 'apex': the law {law.name} is frictionless "
                             "(mu_s = 0), its cone has no apex")
        return cohesion / mu_s
    if name == "rumpf":
        data = json.loads(Path(law_file).read_text())
        k = data.get("coefficients", {}).get("k", {}).get("value")
        if data.get("form") != "rumpf_cohesion" or not (isinstance(k, (int, float)) and k > 0):
            raise ValueError(f"tensile strength 'rumpf': {law_file} is not of the form "
                             f"rumpf_cohesion with a coefficient k > 0 (its form: "
                             f"{data.get('form')!r}, k = {k!r})")
        return cohesion / k
    try:
        return float(name)
    except ValueError:
        raise ValueError(f"tensile strength {name!r}: not a number of Pa or one of "
                         f"{', '.join(NAMED_TENSILE_STRENGTHS)}") from None


CURVE_SLUG = "cp"
"""The run-id part of a variant whose cohesion follows a cohesion curve c(p)."""


def variant_slug(cohesion: float | None = None, tensile_strength: float | None = None,
                 cohesion_curve: bool = False) -> str:
    """The run-id part of a law variant: ``c<Pa>``, ``cp`` (a cohesion curve), ``st<Pa>``, those
    joined, or ``law`` (as fitted)."""
    parts = ([f"c{cohesion:g}"] if cohesion is not None else []) + \
        ([CURVE_SLUG] if cohesion_curve else []) + \
        ([f"st{tensile_strength:g}"] if tensile_strength is not None else [])
    return "_".join(parts) or "law"


def law_variant(config: CollapseConfig, cohesion: float | None = None,
                tensile_strength: float | None = None,
                cohesion_curve: tuple[tuple[float, float], ...] | None = None) -> CollapseConfig:
    """``config`` with its cohesive law's cohesion replaced by a number or by a cohesion curve
    c(p), and/or a tensile strength given (its mu(I) and the rest of its regularisation kept);
    the law's name says which."""
    law = config.rheology
    if law.kind != "cohesive-mu-i":
        raise ValueError(f"the law {law.name} has no cohesion to change")
    name, coefficients = law.name, law.coefficients
    if cohesion is not None:  # its value checked by the law (Rheology)
        name, coefficients = f"{name} with c = {cohesion:g} Pa", (*coefficients[:3], cohesion)
    curve = None if cohesion is not None else law.cohesion_curve
    if cohesion_curve is not None:
        if cohesion is not None:
            raise ValueError("a law variant takes a cohesion or a cohesion curve, not both")
        if not law.coefficients[3] > 0:
            raise ValueError(f"the law {law.name} has no cohesion: a cohesion curve would give "
                             "it one")
        curve = cohesion_curve  # its points checked by the law (Rheology)
        name = f"{name} with c(p) = " + ", ".join(f"{c:.0f} Pa at {p:g} Pa" for p, c in curve)
    regularisation = law.regularisation
    if tensile_strength is not None:
        regularisation = replace(regularisation, tensile_strength=tensile_strength)
        name = f"{name} with sigma_t = {tensile_strength:g} Pa"
    return replace(config, rheology=replace(law, name=name, coefficients=coefficients,
                                            regularisation=regularisation,
                                            cohesion_curve=curve))


def cohesion_number(config: CollapseConfig, height: float) -> float:
    """c / (rho_bulk g H0): the cohesion over the column's weight per unit area."""
    cohesion = config.rheology.coefficients[3] if config.rheology.kind == "cohesive-mu-i" else 0.0
    return cohesion / (config.granular_density * config.gravity * height)


def standing_face_heights(config: CollapseConfig) -> tuple[float, float]:
    """The heights below which a vertical face of the law's material stands at rest, as a
    Mohr-Coulomb solid under the column's weight rho_bulk g: the textbook bounds of soil
    mechanics for an unsupported vertical cut, 2 and 4 times (c' / (rho g)) tan(pi/4 + phi/2)
    (the depth of the Rankine tension crack, a lower bound; Culmann's plane wedge, an upper
    one). Between them the face may stand or fail; a column of cohesion number
    Co = c / (rho g H0) stands for Co above cos(phi) / (4 tan(pi/4 + phi/2)) at most and surely
    for Co above twice that. (0, 0) without cohesion. A sloping face (the trapezoid's 45 deg)
    stands at least as high.

    The law's tau = c + mu p is the radius of the Mohr circle against its centre (the solver's
    deviatoric stress 2 (c + mu p) D / |gamma_dot|, |gamma_dot| = sqrt(2 D:D), whose in-plane
    Mohr radius sqrt(tau:tau / 2) is c + mu p; the rheometer's tau_xy / sigma_yy with
    sigma_xx = sigma_yy), a Drucker-Prager law, which in plane strain is Mohr-Coulomb's
    (sigma_1 - sigma_3) / 2 = c' cos(phi) + p sin(phi): sin(phi) = mu_s, c' = c / cos(phi); the
    bounds are then 2 and 4 c / (rho g (1 - mu_s)), infinite for mu_s >= 1. Both are limit
    analysis of a material of full strength down to its apex: indicative for this solver's
    incompressible, non-associated law, which by default keeps its cohesion in tension."""
    if config.rheology.kind != "cohesive-mu-i":
        return 0.0, 0.0
    mu_s, cohesion = config.rheology.coefficients[0], config.rheology.coefficients[3]
    if not mu_s < 1.0:  # tan(pi/4 + phi/2) / cos(phi) = 1 / (1 - mu_s): any face stands
        return math.inf, math.inf
    phi = math.asin(mu_s)
    scale = cohesion / math.cos(phi) / (config.granular_density * config.gravity) * math.tan(
        math.pi / 4 + phi / 2)
    return 2 * scale, 4 * scale


def common_fronts(dem: DemCollapse, segments: np.ndarray, shape: Shape) -> dict:
    """The runouts at each common thickness h* (``profile_front``), DEM and continuum, and their
    ratio: columns ``dem_runout_h1d``, ``continuum_runout_h1d``, ``continuum_over_dem_h1d``...
    Each is the advance of that code's h* front over its own initial one, over L0: the DEM's
    from its release profile (on a vertical face a 2 d bin puts it up to a bin past L0), the
    continuum's from ``shape`` (on a trapezoid's face it starts h* / tan(angle) before L0)."""
    L0, d = dem.column_length_m, dem.grain_diameter_m
    x = np.linspace(0.0, dem.bed_end_m, round(dem.bed_end_m / d) * 10 + 1)  # d / 10 apart
    profiles = {"dem": (dem.initial_profile, dem.final_profile),
                "continuum": ((x, shape.surface_height(x)), (x, surface_height(segments, x)))}
    row = {}
    for n in COMMON_FRONT_THICKNESS_D:
        runouts = {source: (profile_front(*final, n * d) - profile_front(*initial, n * d)) / L0
                   for source, (initial, final) in profiles.items()}
        row.update({f"dem_runout_h{n}d": runouts["dem"],
                    f"continuum_runout_h{n}d": runouts["continuum"],
                    f"continuum_over_dem_h{n}d": runouts["continuum"] / runouts["dem"]
                    if runouts["dem"] else math.nan})
    return row


def comparison_row(dem: DemCollapse, config: CollapseConfig, record: dict, max_height: float,
                   collapsed_area: float) -> dict:
    """One row of results/collapse_dem_vs_continuum.csv (``collapsed_area``: the continuum's)."""
    L0, H0 = dem.column_length_m, dem.column_height_m
    runout = (record["final"].front - L0) / L0
    return {"run_id": dem.run_id, "aspect_ratio": dem.aspect_ratio, "saturation": dem.saturation,
            "dem_wet_law": dem.wet_law, "column_length_m": L0,
            "crest_length_m": dem.crest_length_m, "column_height_m": H0,
            "grain_diameter_m": dem.grain_diameter_m,
            "packing_fraction": dem.packing_fraction,
            "bulk_density_kg_m3": round(config.granular_density, 3),
            "cohesion_Pa": config.rheology.coefficients[3] if config.rheology.kind == "cohesive-mu-i" else 0.0,
            "cohesion_number": cohesion_number(config, H0),
            **dict(zip(("standing_face_height_low_m", "standing_face_height_high_m"),
                       standing_face_heights(config))),
            "time_tau": dem.final_time_s / dem.time_scale_s, "dem_at_rest": dem.at_rest,
            "dem_runout": dem.runout, "continuum_runout": runout,
            "continuum_over_dem": runout / dem.runout if dem.runout else math.nan,
            **common_fronts(dem, record["final"].segments, config.shape),
            "dem_height_ratio": dem.height_ratio, "continuum_height_ratio": max_height / H0,
            "dem_collapsed_area_m2": dem_collapsed_area(dem),
            "continuum_collapsed_area_m2": collapsed_area,
            "continuum_area_change_percent": 100 * (record["final"].area / record["initial_area_m2"] - 1),
            "continuum_stopped_by": record["stopped_by"],
            "cells_per_metre": config.cells_per_metre,
            "continuum_wall_time_s": round(record["wall_time_s"], 1)}


FIG17_COLUMNS = ["case", "saturation", "run_id", "runout_m", "runout_h1d_m", "runout_h2d_m",
                 "collapsed_area_m2", "resolution_m"]
"""results/fig17_dem.csv and fig17_own_law.csv: runout X = L - L0 by the own and the common
fronts, the collapsed area; ``resolution_m`` the grain diameter (DEM) or the cell (continuum)."""


def is_fig17(row: dict) -> bool:
    """A comparison row of the Fig. 16 trapezoid: base : crest : height = 2 : 1 : 1."""
    L0 = row["column_length_m"]
    return math.isclose(row["crest_length_m"], L0 / 2) and math.isclose(row["column_height_m"], L0 / 2)


def fig17_rows(rows: list[dict], source: str) -> list[dict]:
    """The Fig. 17 trapezoids of ``rows`` (comparison rows) as seen by ``source`` ("dem" or
    "continuum"), in metres: X = runout L0, one row per saturation, driest first."""
    out = []
    for row in sorted(filter(is_fig17, rows), key=lambda r: r["saturation"]):
        L0 = row["column_length_m"]
        out.append({"case": _case(row["saturation"]), "saturation": row["saturation"],
                    "run_id": row["run_id"], "runout_m": row[f"{source}_runout"] * L0,
                    **{f"runout_h{n}d_m": row[f"{source}_runout_h{n}d"] * L0
                       for n in COMMON_FRONT_THICKNESS_D},
                    "collapsed_area_m2": row[f"{source}_collapsed_area_m2"],
                    "resolution_m": (row["grain_diameter_m"] if source == "dem"
                                     else 1.0 / row["cells_per_metre"])})
    return out


def _case(saturation: float) -> str:
    """dry, S10, S20, S30 or saturated (the labels of Fig. 17)."""
    if saturation == 0.0:
        return "dry"
    return "saturated" if regime(saturation) == SATURATED else f"S{100 * saturation:g}"
