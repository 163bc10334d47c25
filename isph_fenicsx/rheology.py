"""Granular rheologies of the collapse solver: the paper's Eqs. (24)-(25), mu(I), cohesive mu(I).

A rheology maps the local strain-rate invariant |gamma_dot| = sqrt(2 D:D) and the local pressure p
to an apparent viscosity mu (Pa s). The inertia number is Eq. (24)'s

    I = |gamma_dot| d / sqrt(p / rho_p),

with d and rho_p the grain diameter and grain density that defined I when the law was fitted.

Presets (``parse_rheology``):

* ``paper-dry``        mu = 0.49 I^-0.936                              (Eq. 24)
* ``paper-S10``, ``paper-S20``, ``paper-S30``, ``paper-saturated``
                       mu = A I^-B with A, B of Table 3                 (Eq. 25)
* ``file:<path>``      a fitted law: the project's ``results/rheology.json`` (schema 2, kind
                       ``cohesive-mu-i``: mu(I) and the cohesion c(S) per saturation, taken at the
                       run's saturation, linearly between the fitted ones, refused outside them),
                       or a power law mu = A I^-B with keys A, B, grain_diameter_m,
                       grain_density_kg_m3 (``results/rheology/S*.json``, the wall cell's)
* ``mu-i:<mu_s>,<mu_2>,<I0>``  the friction law mu(I) = mu_s + (mu_2 - mu_s) / (I0 / I + 1)
                       with viscosity mu(I) p / |gamma_dot| (Jop, Forterre & Pouliquen 2006,
                       Nature 441:727; Lagree, Staron & Popinet 2011, J. Fluid Mech. 686:378).
* ``cohesive-mu-i:<mu_s>,<mu_2>,<I0>,<c>``  tau = c + mu(I) p (c in Pa), viscosity
                       (c + mu(I) p) / |gamma_dot| (the cohesive law of Abramian, Staron &
                       Lagree 2020, J. Rheol. 64; the wall-free cell's law, results/rheology.json).
                       Optionally (``cohesion_curve``) c depends on the pressure: c(p) linear
                       between measured (sigma, c) pairs, held beyond the first and the last
                       (the periodic cell below P* = 2, results/cohesion_curve.json,
                       ``read_cohesion_curve``); the cell's normal stress sigma is taken for
                       the solver's pressure p, as the mu(I) law takes it.

The paper's laws were fitted with p in Pa on the Table 1 sand (d = 1 mm, rho_p = 2660 kg/m3);
the preset laws carry those values unless the caller gives others (the dry check of Fig. 15 does).

Regularisation (static zones and vanishing pressure), applied identically to every law:

* |gamma_dot| is replaced by sqrt(|gamma_dot|^2 + gamma_dot_min^2): I never vanishes, and the
  yield stress c + mu_s p of a cohesive or frictional law is reached smoothly (below
  gamma_dot_min the material is a fluid of viscosity (c + mu p) / gamma_dot_min, capped);
* p is replaced by max(p, p_min): I stays finite at the free surface and in tension;
* tension (p < 0), where no law was measured: by default a cohesive law keeps its whole cohesion,
  its yield stress c + mu p_min. With a tensile strength sigma_t (``tensile_strength``, Pa) the
  cohesion is lost linearly in tension, c (1 + p / sigma_t) for -sigma_t < p < 0 and none below
  -sigma_t (a tension cut-off: a material that cracks), the friction term mu p_min kept (a few
  Pa). sigma_t = c / mu_s makes the yield stress the Drucker-Prager cone's c + mu_s p down to
  its apex; a smaller sigma_t cuts the cone off, which lowers a cohesive face's critical height
  from Culmann's bound towards Rankine's (``dem_comparison.standing_face_heights``); a larger
  one lies above the cone. Only a cohesive law takes one;
* the viscosity is clipped to [0, mu_max]: a static zone is a very viscous, slowly creeping fluid;
* optionally (``inertia_min`` > 0) I is floored at inertia_min: the law is not extrapolated below
  the smallest inertia number it was fitted at, which gives each law its own static viscosity
  A inertia_min^-B (below mu_max). Off by default.

For B > 1 (Table 3, S = 10-30 %) the shear stress mu |gamma_dot| = A I^-B |gamma_dot| decreases
with the shear rate: the law has no stable flowing branch, and which regularisation bound is
active decides how such a material moves (README, Known limitations).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from base.paper import PAPER_POWER_LAWS, PAPER_SATURATIONS
from base.saturation import regime

KINDS = ("power", "mu-i", "cohesive-mu-i")
"""mu = A I^-B; the friction law mu(I) p / |gamma_dot|; the same with a cohesion c added to the
shear stress."""


class RheologyError(ValueError):
    """A rheology specification that cannot be used."""


@dataclass(frozen=True)
class Regularisation:
    """Floors and cap that keep the viscosity finite, and the treatment of tension (see the
    module docstring)."""

    gamma_dot_min: float = 1e-3  # 1/s
    p_min: float = 10.0          # Pa
    mu_max: float = 1e4          # Pa s
    inertia_min: float = 0.0     # optional floor on I (0: off); see the module docstring
    tensile_strength: float | None = None  # Pa; None: the cohesion kept in tension (docstring)

    def __post_init__(self):
        for key in ("gamma_dot_min", "p_min", "mu_max"):
            value = getattr(self, key)
            if not (math.isfinite(value) and value > 0):
                raise RheologyError(f"regularisation {key} = {value!r} must be > 0")
        if not (math.isfinite(self.inertia_min) and self.inertia_min >= 0):
            raise RheologyError(f"regularisation inertia_min = {self.inertia_min!r} must be >= 0")
        sigma_t = self.tensile_strength
        if sigma_t is not None and not (math.isfinite(sigma_t) and sigma_t > 0):
            raise RheologyError(f"regularisation tensile_strength = {sigma_t!r} must be > 0 (Pa)")

    def cohesion_at(self, cohesion, pressure):
        """The cohesion c (Pa, a number or one per point) kept at the pressure p (Pa, numpy
        array): c itself, or with a tensile strength sigma_t, c clip(1 + p / sigma_t, 0, 1) per
        point (the module docstring)."""
        if self.tensile_strength is None:
            return cohesion
        return cohesion * np.clip(1.0 + np.asarray(pressure, dtype=float) / self.tensile_strength,
                                  0.0, 1.0)

    def describe(self) -> dict:
        """The settings given (an option left off, None, is not recorded: a record made before
        it existed was made without it, as its absence says)."""
        return {key: value for key, value in vars(self).items() if value is not None}


@dataclass(frozen=True)
class Rheology:
    """A granular viscosity law with the grain scale that defines its inertia number.

    ``kind`` is ``"power"`` (mu = A I^-B, Eqs. 24-25; ``coefficients`` = (A, B)) or ``"mu-i"``
    (friction law; ``coefficients`` = (mu_s, mu_2, I0)).
    """

    name: str
    kind: str
    coefficients: tuple
    grain_diameter_m: float
    grain_density_kg_m3: float
    regularisation: Regularisation = Regularisation()
    saturation: float | None = None
    """The saturation the law was fitted at (a paper preset's, or a fitted file's), if known."""
    normal_stresses_Pa: tuple[float, float] | None = None
    """The range of normal stress the law was measured over (a fitted file's validity), if
    known."""
    cohesion_curve: tuple[tuple[float, float], ...] | None = None
    """A cohesive law's cohesion against pressure, ((p, c), ...) in Pa at increasing p > 0, in
    place of the constant c of ``coefficients`` (module docstring); None: the constant c."""

    def __post_init__(self):
        if self.kind not in KINDS:
            raise RheologyError(f"rheology {self.name}: unknown kind {self.kind!r}")
        for key in ("grain_diameter_m", "grain_density_kg_m3"):
            value = getattr(self, key)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise RheologyError(f"rheology {self.name}: {key} = {value!r} must be > 0")
        if self.kind == "power":
            a, b = self.coefficients
            if not (a > 0 and b >= 0):
                raise RheologyError(f"rheology {self.name}: need A > 0 and B >= 0, got A={a}, B={b}")
        else:
            mu_s, mu_2, i0 = self.coefficients[:3]
            if not (0 <= mu_s <= mu_2 and i0 > 0):
                raise RheologyError(f"rheology {self.name}: need 0 <= mu_s <= mu_2 and I0 > 0, "
                                    f"got {mu_s}, {mu_2}, {i0}")
            if self.kind == "cohesive-mu-i" and not self.coefficients[3] >= 0:
                raise RheologyError(f"rheology {self.name}: need a cohesion c >= 0 (Pa), got "
                                    f"{self.coefficients[3]}")
        if self.regularisation.tensile_strength is not None and self.kind != "cohesive-mu-i":
            raise RheologyError(f"rheology {self.name}: a tensile strength applies to a cohesive "
                                f"law only (this one is {self.kind})")
        if self.cohesion_curve is not None:
            object.__setattr__(self, "cohesion_curve",
                               tuple(tuple(map(float, point)) for point in self.cohesion_curve))
            self._check_cohesion_curve()

    def _check_cohesion_curve(self):
        if self.kind != "cohesive-mu-i":
            raise RheologyError(f"rheology {self.name}: a cohesion curve applies to a cohesive "
                                f"law only (this one is {self.kind})")
        pairs = all(len(point) == 2 for point in self.cohesion_curve)
        pressures = [point[0] for point in self.cohesion_curve] if pairs else []
        cohesions = [point[-1] for point in self.cohesion_curve] if pairs else []
        if not (pressures and all(math.isfinite(v) for v in pressures + cohesions)
                and pressures[0] > 0 and all(b > a for a, b in zip(pressures, pressures[1:]))
                and min(cohesions) >= 0):
            raise RheologyError(f"rheology {self.name}: a cohesion curve needs pressures > 0 in "
                                f"increasing order and cohesions >= 0 (Pa), got "
                                f"{self.cohesion_curve!r}")

    def cohesion(self, pressure):
        """The law's cohesion at the pressure p (Pa, numpy array) before the treatment of
        tension: the constant c, or the cohesion curve at p (held beyond its ends)."""
        if self.cohesion_curve is None:
            return self.coefficients[3]
        pressures, cohesions = zip(*self.cohesion_curve)
        return np.interp(np.asarray(pressure, dtype=float), pressures, cohesions)

    def with_grains(self, diameter_m: float, density_kg_m3: float) -> "Rheology":
        return replace(self, grain_diameter_m=diameter_m, grain_density_kg_m3=density_kg_m3)

    def with_regularisation(self, regularisation: Regularisation) -> "Rheology":
        return replace(self, regularisation=regularisation)

    def inertia_number(self, gamma_dot, pressure):
        """I of Eq. (24) from regularised |gamma_dot| (1/s) and pressure (Pa); numpy arrays."""
        reg = self.regularisation
        gd = np.sqrt(np.asarray(gamma_dot, dtype=float) ** 2 + reg.gamma_dot_min ** 2)
        p = np.maximum(np.asarray(pressure, dtype=float), reg.p_min)
        return np.maximum(gd * self.grain_diameter_m / np.sqrt(p / self.grain_density_kg_m3),
                          reg.inertia_min)

    def viscosity(self, gamma_dot, pressure):
        """Apparent viscosity (Pa s), Eq. (24)/(25) or mu(I) p / |gamma_dot|, regularised."""
        reg = self.regularisation
        inertia = self.inertia_number(gamma_dot, pressure)
        if self.kind == "power":
            a, b = self.coefficients
            mu = a * inertia ** (-b)
        else:
            mu_s, mu_2, i0 = self.coefficients[:3]
            cohesion = reg.cohesion_at(self.cohesion(pressure), pressure) \
                if self.kind == "cohesive-mu-i" else 0.0
            friction = mu_s + (mu_2 - mu_s) / (i0 / inertia + 1.0)
            gd = np.sqrt(np.asarray(gamma_dot, dtype=float) ** 2 + reg.gamma_dot_min ** 2)
            mu = (cohesion + friction * np.maximum(np.asarray(pressure, dtype=float), reg.p_min)) / gd
        return np.minimum(mu, reg.mu_max)

    def extrapolation(self, largest_pressure_Pa: float) -> str | None:
        """Why the law is used outside the normal stresses it was measured at, for a flow whose
        pressures reach ``largest_pressure_Pa`` (a column's rho g H0); None if it is not, or if
        the range is unknown. Only the lower end is checked: a column's pressure falls to zero at
        its free surface, so a range that starts above that one's base misses the whole column."""
        if self.normal_stresses_Pa is None:
            return None
        low, high = self.normal_stresses_Pa
        if largest_pressure_Pa >= low:
            return None
        return (f"{self.name} was measured at normal stresses {low:g}-{high:g} Pa; this column's "
                f"largest hydrostatic pressure is {largest_pressure_Pa:.0f} Pa: the law is "
                "extrapolated below its range everywhere")

    def describe(self) -> dict:
        """The law's settings (a cohesion curve only where one is given: a record made before
        it existed was made without it)."""
        curve = {} if self.cohesion_curve is None else \
            {"cohesion_curve_Pa": [list(point) for point in self.cohesion_curve]}
        return {"name": self.name, "kind": self.kind, "coefficients": list(self.coefficients),
                "grain_diameter_m": self.grain_diameter_m,
                "grain_density_kg_m3": self.grain_density_kg_m3,
                "regularisation": self.regularisation.describe(), **curve}


def _read_fit_file(path: Path, saturation: float | None) -> Rheology:
    if not path.is_file():
        raise RheologyError(f"rheology file {str(path)!r} does not exist")
    try:
        data = json.loads(path.read_text())
    except json.JSONDecodeError as err:
        raise RheologyError(f"rheology file {path} is not valid JSON: {err}") from err
    if data.get("kind") == "cohesive-mu-i":
        return _cohesive_law(path, data, saturation)
    missing = [k for k in ("A", "B", "grain_diameter_m", "grain_density_kg_m3") if k not in data]
    if missing:
        raise RheologyError(f"rheology file {path}: missing keys {', '.join(missing)}")
    return Rheology(name=f"file:{path}", kind="power", coefficients=(float(data["A"]), float(data["B"])),
                    grain_diameter_m=float(data["grain_diameter_m"]),
                    grain_density_kg_m3=float(data["grain_density_kg_m3"]),
                    saturation=float(data["saturation"]) if "saturation" in data else None)


def _cohesive_law(path: Path, data: dict, saturation: float | None) -> Rheology:
    """The law of a schema-2 rheology file at ``saturation``: its mu(I), and the cohesion
    interpolated linearly between the saturations of the same regime (dry, pendular, saturated)
    it was fitted at; refused outside them."""
    if saturation is None:
        raise RheologyError(f"rheology file {path} holds a law of the saturation: give the "
                            "saturation (--saturation)")
    wanted = regime(saturation)
    table = sorted((row["saturation"], row["cohesion_Pa"]) for row in data["cohesion_Pa"]
                   if regime(row["saturation"]) == wanted)
    fitted = [s for s, _ in table]
    if not fitted or not fitted[0] <= saturation <= fitted[-1]:
        raise RheologyError(f"saturation {saturation:g} ({wanted}) is outside the saturations "
                            f"{path} was fitted at in that regime ({', '.join(map('{:g}'.format, fitted)) or 'none'})")
    cohesion = float(np.interp(saturation, fitted, [c for _, c in table]))
    coefficients = data["coefficients"]
    return Rheology(name=f"file:{path}@S={saturation:g}", kind="cohesive-mu-i",
                    coefficients=(*(float(coefficients[k]["value"]) for k in ("mu_s", "mu_2", "I0")),
                                  cohesion),
                    grain_diameter_m=float(data["grain_diameter_m"]),
                    grain_density_kg_m3=float(data["grain_density_kg_m3"]), saturation=saturation,
                    normal_stresses_Pa=_normal_stresses(data))


def read_cohesion_curve(path: Path, saturation: float | None) -> tuple[tuple[float, float], ...]:
    """The cohesion curve ((p, c), ...) of ``path`` (results/cohesion_curve.json, written by
    ``postprocess.low_pressure``), measured at ``saturation``: refused for a law of another
    saturation, or a file without such a curve."""
    if not Path(path).is_file():
        raise RheologyError(f"cohesion curve file {str(path)!r} does not exist (make "
                            "cohesion-vs-stress builds results/cohesion_curve.json)")
    try:
        data = json.loads(Path(path).read_text())
        measured_at, curve = float(data["saturation"]), data["cohesion_curve_Pa"]
        points = tuple((float(p), float(c)) for p, c in curve)
    except (json.JSONDecodeError, KeyError, TypeError, ValueError) as err:
        raise RheologyError(f"cohesion curve file {path}: no saturation and cohesion_curve_Pa "
                            f"[[p, c], ...] ({err!r})") from err
    if saturation is None or not math.isclose(saturation, measured_at):
        raise RheologyError(f"cohesion curve file {path} was measured at S = {measured_at:g}, "
                            f"the law is at S = {saturation}")
    return points


def _normal_stresses(data: dict) -> tuple[float, float] | None:
    """A rheology file's measured range of normal stress (its ``validity``), if it gives one."""
    stresses = data.get("validity", {}).get("normal_stress_Pa")
    return None if stresses is None else (float(stresses[0]), float(stresses[1]))


def _parse_friction_law(spec: str, grain_diameter_m: float, grain_density_kg_m3: float) -> Rheology:
    """``mu-i:<mu_s>,<mu_2>,<I0>`` or ``cohesive-mu-i:<mu_s>,<mu_2>,<I0>,<c>``."""
    kind, _, numbers = spec.partition(":")
    expected = {"mu-i": "<mu_s>,<mu_2>,<I0> with three numbers",
                "cohesive-mu-i": "<mu_s>,<mu_2>,<I0>,<c> with four numbers"}[kind]
    try:
        values = tuple(float(f) for f in numbers.split(","))
    except ValueError:
        values = ()
    if len(values) != (3 if kind == "mu-i" else 4):
        raise RheologyError(f"rheology {spec!r}: expected {kind}:{expected}")
    return Rheology(name=spec, kind=kind, coefficients=values, grain_diameter_m=grain_diameter_m,
                    grain_density_kg_m3=grain_density_kg_m3)


def parse_rheology(spec: str, grain_diameter_m: float = 1.0e-3,
                   grain_density_kg_m3: float = 2660.0, saturation: float | None = None) -> Rheology:
    """Rheology from a preset name, ``file:<path>`` or ``mu-i:<mu_s>,<mu_2>,<I0>``.

    ``grain_diameter_m`` and ``grain_density_kg_m3`` define I for the presets and mu-i (defaults:
    the Table 1 sand); a fitted file carries its own.
    """
    if spec in PAPER_POWER_LAWS:
        return Rheology(name=spec, kind="power", coefficients=PAPER_POWER_LAWS[spec],
                        grain_diameter_m=grain_diameter_m, grain_density_kg_m3=grain_density_kg_m3,
                        saturation=PAPER_SATURATIONS[spec])
    if spec.startswith("file:"):
        return _read_fit_file(Path(spec[len("file:"):]), saturation)
    if spec.startswith(("mu-i:", "cohesive-mu-i:")):
        return _parse_friction_law(spec, grain_diameter_m, grain_density_kg_m3)
    known = ", ".join(list(PAPER_POWER_LAWS) + ["file:<path>", "mu-i:<mu_s>,<mu_2>,<I0>",
                                                "cohesive-mu-i:<mu_s>,<mu_2>,<I0>,<c>"])
    raise RheologyError(f"unknown rheology {spec!r}; known: {known}")


def bulk_density(porosity: float, grain_density: float, saturation: float,
                 water_density: float) -> float:
    """Bulk density of a wet granular material, Eq. (26): (1 - kappa) rho + kappa S rho_w."""
    if not 0 < porosity < 1:
        raise RheologyError(f"porosity {porosity!r} must be in (0, 1)")
    if not 0 <= saturation <= 1:
        raise RheologyError(f"saturation {saturation!r} must be in [0, 1]")
    return (1.0 - porosity) * grain_density + porosity * saturation * water_density
