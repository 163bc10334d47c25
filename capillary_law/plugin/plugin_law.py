"""The project's contact law with the compiled ConstantBridge Law2 in place of the two engines.

Needs the plugin loaded (``export YADE_PREFIX=<BUILD_DIR>/prefix`` after ``build.sh``). Outside the
pendular regime the law is ``capillary_law.yade_contact.contact_law``'s, unchanged.
"""
from __future__ import annotations

import capillary_law.yade_env  # noqa: F401  (before yade: its path, quiet import)

import yade

from base.saturation import PENDULAR
from capillary_law.yade_contact import contact_law

LAW2 = "Law2_ScGeom_MindlinCapillaryPhys_ConstantBridge"


def plugin_available() -> bool:
    return hasattr(yade, LAW2)


def plugin_contact_law(material, saturation, table_dir=None, gravity_direction=(0.0, -1.0, 0.0)):
    """``contact_law``'s materials and buoyancy; in the pendular regime one InteractionLoop whose
    Law2 applies Hertz-Mindlin plus the constant F_cap up to the rupture distance (Eq. 23)."""
    if not plugin_available():
        raise RuntimeError(f"{LAW2} is not loaded: build capillary_law/plugin and set YADE_PREFIX")
    law = contact_law(material, saturation, table_dir, gravity_direction)
    if law.water.regime == PENDULAR:
        restitution = yade.MatchMaker(algo="val", val=material.restitution)
        law.interaction_loop = yade.InteractionLoop(
            [yade.Ig2_Sphere_Sphere_ScGeom()],
            [yade.Ip2_FrictMat_FrictMat_MindlinCapillaryPhys(en=restitution, es=restitution)],
            [getattr(yade, LAW2)(capillaryForce=law.water.capillary_force_N,
                                 ruptureDistance=law.water.rupture_distance_m, label="wet_law")])
        law.after_interactions = []
    return law


def contact_law_of(wet_law: str):
    """The builder of a run's contact law by its parameter ``wet_law``
    (``base.params_table.WET_LAWS``): ``contact_law`` (YADE's engines) or ``plugin_contact_law``."""
    return plugin_contact_law if wet_law == "plugin" else contact_law
