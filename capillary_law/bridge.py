"""Pendular liquid bridge between two equal spheres in a simple cubic cell (paper Eqs 2-10).

Pure functions, SI units, angles in radians unless a name ends in ``_deg``. ``phi`` is the half
filling angle of a bridge on a grain of radius ``R``; ``theta`` is the water-grain contact angle;
``psi`` is the water-air surface tension (the paper's psi_WA).

The bridge volume (Eq. 3), the saturation of the cubic cell (Eq. 4), S_crit and the regime of a
saturation are in ``base.saturation``; this module inverts Eq. 4 and gives the forces.
"""
from __future__ import annotations

import math

from scipy.optimize import brentq

from base.saturation import PHI_CRIT, S_CRIT, bridge_volume, check_saturation, saturation


def meniscus_radius(phi: float, R: float, theta: float) -> float:
    """Meniscus curvature radius r of the toroidal approximation (Eq. 2).

    ``r = 2 R sin^2(phi/2) / cos(phi + theta)``. The meniscus is concave only while
    ``phi + theta < 90 deg``; beyond that Eq. 2 has no physical meaning.
    """
    if phi + theta >= math.pi / 2:
        raise ValueError(
            f"half filling angle {math.degrees(phi):.2f} deg + contact angle "
            f"{math.degrees(theta):.2f} deg >= 90 deg: the meniscus of Eq. 2 is not concave")
    return 2.0 * R * math.sin(phi / 2.0) ** 2 / math.cos(phi + theta)


def half_filling_angle(S: float) -> float:
    """Inverse of Eq. 4 on the pendular range: the phi in [0, 45 deg] with saturation(phi) = S."""
    check_saturation(S)
    if S > S_CRIT:
        raise ValueError(f"saturation {S!r} is above S_crit = {S_CRIT:.4f}: no pendular bridge")
    if S == 0.0:
        return 0.0
    if S == S_CRIT:
        return PHI_CRIT
    return brentq(lambda phi: saturation(phi) - S, 0.0, PHI_CRIT, xtol=1e-15, rtol=1e-15)


def laplace_pressure(phi: float, R: float, theta: float, psi: float) -> float:
    """Pressure jump across the meniscus, Delta P = 2 psi / r (Eq. 5)."""
    return 2.0 * psi / meniscus_radius(phi, R, theta)


def pressure_force(phi: float, R: float, theta: float, psi: float) -> float:
    """Laplace-pressure term on the wetted disc of radius R sin(phi) (Eq. 6)."""
    return laplace_pressure(phi, R, theta, psi) * math.pi * R**2 * math.sin(phi) ** 2


def tension_force(phi: float, R: float, theta: float, psi: float) -> float:
    """Axial component of the surface tension on the wetting line (Eq. 7)."""
    return 2.0 * math.pi * R * psi * math.sin(phi) * math.cos(math.pi / 2 - phi - theta)


def capillary_force(phi: float, R: float, theta: float, psi: float) -> float:
    """Attraction of one bridge, F_cap = F_dP + F_S (Eq. 8).

    Its limit for a vanishing bridge (phi -> 0) is 4 pi R psi cos(theta): Eq. 5 takes both
    principal curvatures as 1/r, which doubles the classical 2 pi R psi cos(theta).
    """
    if phi == 0.0:
        return 4.0 * math.pi * R * psi * math.cos(theta)
    return pressure_force(phi, R, theta, psi) + tension_force(phi, R, theta, psi)


def rupture_distance(phi: float, R: float, theta: float) -> float:
    """Surface separation at which the bridge breaks, V_W^(1/3) (1 + theta/2) (Eq. 9, theta in rad)."""
    return bridge_volume(phi, R) ** (1.0 / 3.0) * (1.0 + theta / 2.0)


def grain_volume(R: float) -> float:
    return 4.0 / 3.0 * math.pi * R**3


def buoyancy_force(R: float, rho_water: float, g: float) -> float:
    """Archimedes force on a submerged grain, V_p rho_w g (Eq. 10, A_particle read as the grain volume)."""
    return grain_volume(R) * rho_water * g
