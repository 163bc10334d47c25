"""The water content of the paper's simple cubic cell (Eqs 3-4) and the regime it puts grains in.

Pure functions, SI units, angles in radians. ``phi`` is the half filling angle of a bridge. The
cubic cell of the paper's Fig. 5 holds twelve quarter bridges around a pore of volume
``8 R^3 - (4/3) pi R^3``; its saturation (Eq. 4) depends neither on ``R`` nor on the contact
angle. Neighbouring bridges meet at ``phi = 45 deg``, which defines the critical saturation
``S_CRIT = S(45 deg) = 0.34144`` (the paper rounds it to 34.2 %), the one place this number is
defined. Above it the pore water is continuous: no capillary force, buoyancy only (Eqs 21-22).
"""
from __future__ import annotations

import math

PHI_CRIT = math.pi / 4.0
"""Half filling angle at which the bridges of the cubic cell touch (paper zone D)."""


DRY, PENDULAR, SATURATED = "dry", "pendular", "saturated"


def bridge_volume(phi: float, R: float) -> float:
    """Water volume of one bridge: a cylinder minus two spherical caps (Eq. 3)."""
    c = math.cos(phi)
    cylinder = math.pi * R**2 * math.sin(phi) ** 2 * 2.0 * R * (1.0 - c)
    caps = 2.0 * math.pi / 3.0 * R**3 * (2.0 + c) * (1.0 - c) ** 2
    return cylinder - caps


def pore_volume(R: float) -> float:
    """Pore volume of the cubic cell of side 2R: the cube less eight eighth-spheres (Eq. 4)."""
    return 8.0 * R**3 - 4.0 / 3.0 * math.pi * R**3


def saturation(phi: float) -> float:
    """Saturation of the cubic cell, twelve quarter bridges over the pore (Eq. 4, Box I)."""
    if not 0.0 <= phi <= PHI_CRIT:
        raise ValueError(f"half filling angle {math.degrees(phi)!r} deg outside [0, 45] deg")
    return 12.0 * bridge_volume(phi, 1.0) / 4.0 / pore_volume(1.0)


S_CRIT = saturation(PHI_CRIT)
"""Critical saturation, S(45 deg) = 0.34144 (paper: 34.2 %)."""


def check_saturation(S: float) -> None:
    """Raise ValueError unless S is a finite fraction in [0, 1]."""
    if not (isinstance(S, (int, float)) and math.isfinite(S) and 0.0 <= S <= 1.0):
        raise ValueError(f"saturation {S!r} outside [0, 1]")


def regime(S: float) -> str:
    """Water regime of a saturation: dry (S = 0), pendular (0 < S < S_crit), saturated (S >= S_crit)."""
    check_saturation(S)
    if S == 0.0:
        return DRY
    return PENDULAR if S < S_CRIT else SATURATED
