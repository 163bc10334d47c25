"""The dimensionless numbers of dense granular flow, written once.

Inertia number (GDR MiDi 2004; the paper's Eq. 24): I = gamma_dot d / sqrt(sigma / rho_p), with
gamma_dot the shear rate (1/s), d the grain diameter (m), sigma the normal stress (Pa) and rho_p
the grain density (kg/m3). ``shear_rate`` is its inverse at given sigma.
"""
from __future__ import annotations

import math


def inertia_number(shear_rate_1_s: float, diameter_m: float, normal_stress_Pa: float,
                   density_kg_m3: float) -> float:
    """I = gamma_dot d / sqrt(sigma / rho_p)."""
    return shear_rate_1_s * diameter_m / math.sqrt(normal_stress_Pa / density_kg_m3)


def shear_rate(inertia: float, diameter_m: float, normal_stress_Pa: float,
               density_kg_m3: float) -> float:
    """gamma_dot = I sqrt(sigma / rho_p) / d, the shear rate of inertia number I at sigma."""
    return inertia * math.sqrt(normal_stress_Pa / density_kg_m3) / diameter_m
