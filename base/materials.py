"""Material files: the one source of the material constants (``materials/*.toml``).

A material is named by the stem of its file in ``materials/`` (``table1_sand``) or given as a
path to a TOML file. All values are SI. ``GrainMaterial`` is the DEM material of the paper's
Table 1; other consumers (the collapse solver's Table 4 material) read the raw mapping.
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, fields
from pathlib import Path

MATERIALS_DIR = Path(__file__).resolve().parent.parent / "materials"


class MaterialError(ValueError):
    """A material file that is missing, unreadable or holds a bad value."""


def available_materials() -> list[str]:
    return sorted(p.stem for p in MATERIALS_DIR.glob("*.toml"))


def read_material_file(name_or_path: str | Path) -> dict:
    """Return the mapping stored in a material file, found by name or by path."""
    path = Path(name_or_path)
    if path.suffix != ".toml":
        path = MATERIALS_DIR / f"{name_or_path}.toml"
    if not path.is_file():
        raise MaterialError(
            f"unknown material {str(name_or_path)!r}: no file {path}; "
            f"known materials: {', '.join(available_materials())}")
    try:
        with path.open("rb") as fh:
            return tomllib.load(fh)
    except tomllib.TOMLDecodeError as err:
        raise MaterialError(f"material file {path} is not valid TOML: {err}") from err


@dataclass(frozen=True)
class GrainMaterial:
    """Monodisperse spherical grains and their pore water (paper Table 1, SI units)."""

    name: str
    particle_radius_m: float
    particle_density_kg_m3: float
    porosity: float
    youngs_modulus_Pa: float
    poisson_ratio: float
    friction_angle_deg: float
    restitution: float
    contact_angle_deg: float
    surface_tension_N_m: float
    water_density_kg_m3: float
    gravity_m_s2: float

    def __post_init__(self):
        positive = ("particle_radius_m", "particle_density_kg_m3", "youngs_modulus_Pa",
                    "surface_tension_N_m", "water_density_kg_m3")
        for key in positive:
            value = getattr(self, key)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise MaterialError(f"material {self.name}: {key} = {value!r} must be > 0")
        checks = {
            "porosity": 0 < self.porosity < 1,
            "poisson_ratio": -1 < self.poisson_ratio < 0.5,
            "friction_angle_deg": 0 <= self.friction_angle_deg < 90,
            "restitution": 0 < self.restitution <= 1,
            "contact_angle_deg": 0 <= self.contact_angle_deg < 90,
            "gravity_m_s2": self.gravity_m_s2 >= 0,
        }
        for key, ok in checks.items():
            if not ok:
                raise MaterialError(f"material {self.name}: {key} = {getattr(self, key)!r} "
                                    "is outside its physical range")

    @property
    def particle_diameter_m(self) -> float:
        return 2.0 * self.particle_radius_m

    @property
    def rayleigh_time_step_s(self) -> float:
        """Rayleigh-wave time step pi R sqrt(rho/G) / (0.1631 nu + 0.8766), the Hertz stability
        bound of a DEM time step (G the shear modulus)."""
        nu = self.poisson_ratio
        shear_modulus = self.youngs_modulus_Pa / (2.0 * (1.0 + nu))
        return (math.pi * self.particle_radius_m
                * math.sqrt(self.particle_density_kg_m3 / shear_modulus) / (0.1631 * nu + 0.8766))

    @property
    def friction_coefficient(self) -> float:
        """Coulomb coefficient mu_C = tan(zeta) (paper, after Eq. 20)."""
        return math.tan(math.radians(self.friction_angle_deg))

    @classmethod
    def load(cls, name_or_path: str | Path = "table1_sand") -> "GrainMaterial":
        data = read_material_file(name_or_path)
        names = [f.name for f in fields(cls)]
        missing = [n for n in names if n not in data]
        if missing:
            raise MaterialError(f"material {name_or_path}: missing keys {', '.join(missing)}")
        return cls(**{n: data[n] for n in names})
