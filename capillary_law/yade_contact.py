"""What a YADE scene needs for one material and one saturation (paper Eqs 11-23).

``contact_law(material, S, table_dir)`` returns a ``YadeContactLaw`` with the grain material, the
``InteractionLoop``, the capillary engine (pendular regime only) and the buoyancy of a grain
(saturated regime only). The script that builds a scene puts them in ``O.engines`` in the order
``ForceResetter, collider, interaction_loop, *after_interactions, NewtonIntegrator`` and calls
``apply_buoyancy`` on its free grains.

Contact behaviour, all in C++:
- every regime: Hertz-Mindlin (``Ip2_FrictMat_FrictMat_MindlinPhys``) with normal and tangential
  viscous damping from the restitution coefficient (the paper's beta_n, beta_t) and Coulomb
  friction tan(zeta) (Eqs 13-20);
- pendular (0 < S < S_crit): a bridge forms when two grains touch. While they overlap the contact
  force plus the constant attraction F_cap acts; once separated F_cap alone acts until the surface
  gap exceeds the rupture distance (Eq. 9), where the bridge breaks (Eq. 23). Grains that come
  close without touching feel nothing (the bridge history of Eq. 23 and Section 2.3). This is
  YADE's tabulated capillary engine fed with the tables of ``capillary_tables``; Mindlin keeps the
  separated interactions alive (``neverErase``) and the capillary engine erases them at rupture.
  Interaction detection stays at the touching distance (factor 1) because bridges form at contact.
- saturated (S >= S_crit): no capillary force; every free grain carries the constant buoyancy
  V_p rho_w g against gravity (Eqs 10, 22), as a permanent force.
"""
from __future__ import annotations

import capillary_law.yade_env  # noqa: F401  (before yade: its path, quiet import)

import math
from contextlib import contextmanager
from dataclasses import dataclass, field
import os
from pathlib import Path

from yade import (FrictMat, Ig2_Sphere_Sphere_ScGeom, InteractionLoop,
                  Ip2_FrictMat_FrictMat_MindlinCapillaryPhys, Ip2_FrictMat_FrictMat_MindlinPhys,
                  Law2_ScGeom_CapillaryPhys_Capillarity, Law2_ScGeom_MindlinPhys_Mindlin,
                  MatchMaker, Vector3)

from base.materials import GrainMaterial
from base.saturation import PENDULAR, SATURATED

from .capillary_tables import write_tables
from .water_forces import WaterForces

TABLE_SUFFIX = ".rheometer"


def frict_material(material: GrainMaterial, label: str = "grains") -> FrictMat:
    return FrictMat(young=material.youngs_modulus_Pa, poisson=material.poisson_ratio,
                    density=material.particle_density_kg_m3,
                    frictionAngle=math.radians(material.friction_angle_deg), label=label)


@contextmanager
def working_directory(path: Path):
    """Run a block in ``path``: YADE's capillary engine opens its tables in the working directory."""
    previous = os.getcwd()
    os.chdir(path)
    try:
        yield
    finally:
        os.chdir(previous)


@dataclass
class YadeContactLaw:
    water: WaterForces
    material: FrictMat
    interaction_loop: InteractionLoop
    after_interactions: list = field(default_factory=list)
    buoyancy: Vector3 = field(default_factory=lambda: Vector3(0, 0, 0))

    def apply_buoyancy(self, omega, body_ids) -> None:
        """Give each listed body the permanent buoyancy force of the regime (zero if not saturated)."""
        if self.buoyancy.norm() == 0:
            return
        for body_id in body_ids:
            omega.forces.setPermF(body_id, self.buoyancy)


def contact_law(material: GrainMaterial, saturation: float, table_dir: Path | None = None,
                gravity_direction=(0.0, -1.0, 0.0)) -> YadeContactLaw:
    """Materials, functors and engines of the wet (or dry) contact law at ``saturation``.

    ``table_dir`` receives the capillary tables in the pendular regime; the engine reads them
    there when it is built (and again when a saved scene is loaded from that directory).
    """
    water = WaterForces.of_material(material, saturation)
    restitution = MatchMaker(algo="val", val=material.restitution)
    geometry = [Ig2_Sphere_Sphere_ScGeom()]
    law = YadeContactLaw(water=water, material=frict_material(material),
                         interaction_loop=InteractionLoop())
    if water.regime == PENDULAR:
        if table_dir is None:
            raise ValueError("a pendular saturation needs a directory for the capillary tables")
        table_dir = Path(table_dir).resolve()
        write_tables(table_dir, TABLE_SUFFIX, radius=material.particle_radius_m,
                     surface_tension=material.surface_tension_N_m,
                     suction=water.laplace_pressure_Pa, capillary_force=water.capillary_force_N,
                     rupture_distance=water.rupture_distance_m,
                     bridge_volume=water.bridge_volume_m3, phi_deg=water.phi_deg)
        law.interaction_loop = InteractionLoop(
            geometry, [Ip2_FrictMat_FrictMat_MindlinCapillaryPhys(en=restitution, es=restitution)],
            [Law2_ScGeom_MindlinPhys_Mindlin(neverErase=True)])
        with working_directory(table_dir):
            law.after_interactions = [Law2_ScGeom_CapillaryPhys_Capillarity(
                capillaryPressure=water.laplace_pressure_Pa,
                surfaceTension=material.surface_tension_N_m, suffCapFiles=TABLE_SUFFIX,
                label="capillary")]
    else:
        law.interaction_loop = InteractionLoop(
            geometry, [Ip2_FrictMat_FrictMat_MindlinPhys(en=restitution, es=restitution)],
            [Law2_ScGeom_MindlinPhys_Mindlin()])
        if water.regime == SATURATED:
            down = Vector3(*gravity_direction).normalized()
            law.buoyancy = -water.buoyancy_force_N * down
    return law
