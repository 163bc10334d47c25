"""The water-induced forces that one saturation puts on the grains (paper Eqs 21-22).

``WaterForces.at`` evaluates the bridge theory of ``bridge.py`` for a saturation and returns what
the DEM needs: for a pendular saturation a constant attraction ``capillary_force_N`` that acts up
to a surface gap ``rupture_distance_m``; for a saturated one only the buoyancy of each grain;
for a dry one nothing. Quantities without meaning in a regime (the bridge of a saturated cell)
are ``None``; forces a regime does not have are 0.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from base import saturation
from base.materials import GrainMaterial

from . import bridge


@dataclass(frozen=True)
class WaterForces:
    saturation: float
    regime: str
    particle_radius_m: float
    contact_angle_deg: float
    surface_tension_N_m: float
    phi_deg: float | None
    meniscus_radius_m: float | None
    bridge_volume_m3: float | None
    laplace_pressure_Pa: float | None
    pressure_force_N: float
    tension_force_N: float
    capillary_force_N: float
    rupture_distance_m: float
    buoyancy_force_N: float

    @classmethod
    def at(cls, S: float, R: float = 0.5e-3, theta_deg: float = 30.0, psi: float = 0.0728,
           rho_water: float = 1000.0, g: float = 9.81) -> "WaterForces":
        """Water forces at saturation S (fraction) for grains of radius R (m)."""
        for name, value in (("radius", R), ("surface tension", psi)):
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} {value!r} must be > 0")
        if not (math.isfinite(theta_deg) and 0.0 <= theta_deg < 90.0):
            raise ValueError(f"contact angle {theta_deg!r} deg outside [0, 90) deg")
        state = saturation.regime(S)
        common = dict(saturation=S, regime=state, particle_radius_m=R,
                      contact_angle_deg=theta_deg, surface_tension_N_m=psi)
        if state == saturation.SATURATED:
            return cls(**common, phi_deg=None, meniscus_radius_m=None, bridge_volume_m3=None,
                       laplace_pressure_Pa=None, pressure_force_N=0.0, tension_force_N=0.0,
                       capillary_force_N=0.0, rupture_distance_m=0.0,
                       buoyancy_force_N=bridge.buoyancy_force(R, rho_water, g))
        if state == saturation.DRY:
            return cls(**common, phi_deg=0.0, meniscus_radius_m=0.0, bridge_volume_m3=0.0,
                       laplace_pressure_Pa=None, pressure_force_N=0.0, tension_force_N=0.0,
                       capillary_force_N=0.0, rupture_distance_m=0.0, buoyancy_force_N=0.0)
        theta = math.radians(theta_deg)
        phi = bridge.half_filling_angle(S)
        return cls(**common, phi_deg=math.degrees(phi),
                   meniscus_radius_m=bridge.meniscus_radius(phi, R, theta),
                   bridge_volume_m3=saturation.bridge_volume(phi, R),
                   laplace_pressure_Pa=bridge.laplace_pressure(phi, R, theta, psi),
                   pressure_force_N=bridge.pressure_force(phi, R, theta, psi),
                   tension_force_N=bridge.tension_force(phi, R, theta, psi),
                   capillary_force_N=bridge.capillary_force(phi, R, theta, psi),
                   rupture_distance_m=bridge.rupture_distance(phi, R, theta),
                   buoyancy_force_N=0.0)

    @classmethod
    def of_material(cls, material: GrainMaterial, S: float) -> "WaterForces":
        return cls.at(S, material.particle_radius_m, material.contact_angle_deg,
                      material.surface_tension_N_m, material.water_density_kg_m3,
                      material.gravity_m_s2)

    def to_dict(self) -> dict:
        return asdict(self)
