"""The wall-driven shear cell of the paper (Section 4.1.1, Fig. 9).

The specimen (``cell_geometry``) is sheared between a fixed rough bottom wall and a rough top wall
that moves at constant speed V along x. The top wall is one rigid clump of grains: its x velocity
is held at V, it is free along y under a constant load sigma L_x L_z (its own weight cancelled),
and it cannot rotate. Gravity acts on the specimen along -y (``gravity = False`` switches it off).
Grains start on the lattice with the linear velocity profile of Section 4.1.2 plus a seeded random
perturbation of 5 % of V that breaks the lattice symmetry. Stresses are the forces of the grains
on the walls over L_x L_z; gamma_dot = V / L_y with the nominal L_y = n_y d.
"""
from __future__ import annotations

import capillary_law.yade_env  # noqa: F401  (before yade: its path, quiet import)

import random

import numpy as np
import pandas as pd
from yade import (O, Bo1_Sphere_Aabb, ForceResetter, InsertionSortCollider, NewtonIntegrator,
                  Vector3, utils)

from yade_scripts.rheometer_cell import RheometerCell

INITIAL_PERTURBATION = 0.05
"""Random velocity perturbation of the initial profile, as a fraction of V."""


class WallCell(RheometerCell):
    SAMPLED = ("fx_top", "fy_top", "fx_bottom", "top_y")

    def __init__(self, params, run_dir):
        self.geometry = params.geometry
        self.speed = params.wall_speed()
        super().__init__(params, run_dir)

    def nominal_shear_rate(self) -> float:
        return self.speed / self.geometry.height_y

    def build(self) -> None:
        g, m, law = self.geometry, self.material, self.law
        O.periodic = True
        O.cell.setBox(*g.cell_size)
        O.materials.append(law.material)
        R = m.particle_radius_m
        specimen = [O.bodies.append(utils.sphere(c, R, material=law.material))
                    for c in g.specimen_sites()]
        for c in g.bottom_wall_sites():
            O.bodies.append(utils.sphere(c, R, material=law.material, fixed=True))
        clump, _ = O.bodies.appendClumped(
            [utils.sphere(c, R, material=law.material) for c in g.top_wall_sites()])
        top = O.bodies[clump].state
        top.blockedDOFs = "xzXYZ"
        top.vel = Vector3(self.speed, 0, 0)
        rng = random.Random(self.params.seed)
        y0, y1 = self.bottom_y, g.top_wall_sites()[0][1]
        for i in specimen:
            s = O.bodies[i].state
            jitter = [INITIAL_PERTURBATION * self.speed * rng.uniform(-1, 1) for _ in range(3)]
            if g.n_z == 1:
                jitter[2] = 0.0
            s.vel = Vector3(self.speed * (s.pos[1] - y0) / (y1 - y0) + jitter[0], jitter[1],
                            jitter[2])
        gravity = (0, -m.gravity_m_s2, 0) if self.has_gravity() else (0, 0, 0)
        O.engines = [ForceResetter(),
                     InsertionSortCollider([Bo1_Sphere_Aabb()], allowBiggerThanPeriod=True),
                     law.interaction_loop, *law.after_interactions,
                     NewtonIntegrator(damping=0.0, gravity=gravity), *self.recorders()]
        O.dt = self.time_step
        self.restore()

    def restore(self) -> None:
        self.top_clump = next(b.id for b in O.bodies if b.isClump)
        self.top = [b.id for b in O.bodies if b.isClumpMember]
        self.bottom = [b.id for b in O.bodies if not b.dynamic and not b.isClumpMember
                       and not b.isClump]

    @property
    def bottom_y(self) -> float:
        return self.geometry.bottom_wall_sites()[0][1]

    def has_gravity(self) -> bool:
        return self.params.gravity

    def apply_loads(self) -> None:
        """The top wall's normal load (its weight cancelled), and buoyancy."""
        top = O.bodies[self.top_clump].state
        weight = top.mass * self.material.gravity_m_s2 if self.has_gravity() else 0.0
        O.forces.setPermF(self.top_clump, Vector3(
            0, -self.params.normal_stress_Pa * self.geometry.wall_area + weight, 0))
        super().apply_loads()

    def _force_sum(self, ids) -> Vector3:
        total = Vector3(0, 0, 0)
        for i in ids:
            total += O.forces.f(i)
        return total

    def sample_values(self):
        top, bottom = self._force_sum(self.top), self._force_sum(self.bottom)
        return top[0], top[1], bottom[0], O.bodies[self.top_clump].state.pos[1]

    def window_row(self, means: dict) -> dict:
        area = self.geometry.wall_area
        gap = means["top_y"] - self.bottom_y
        height = self.geometry.wall_gap_to_height(gap)
        return {"shear_stress_Pa": -means["fx_top"] / area,
                "normal_stress_Pa": means["fy_top"] / area,
                "bottom_shear_stress_Pa": means["fx_bottom"] / area,
                "wall_centre_gap_m": gap, "height_m": height,
                "packing_fraction": self.grain_volume(self.geometry.n_particles) / (height * area)}

    def profile_samples(self):
        grains = self.free_grains()
        y = np.array([O.bodies[i].state.pos[1] for i in grains])
        vx = np.array([O.bodies[i].state.vel[0] for i in grains])
        d = self.material.particle_diameter_m
        return y, vx, self.bottom_y + 0.5 * d, self.geometry.n_y + 1

    def core_layers(self, layers):
        n_y = self.geometry.n_y
        return (layers >= n_y // 4) & (layers < n_y - n_y // 4)

    def summary_extras(self, steady: pd.DataFrame) -> dict:
        g = self.geometry
        return {"wall_speed_m_s": self.speed,
                "bottom_shear_stress_Pa": float(steady.bottom_shear_stress_Pa.mean()),
                "n_particles": g.n_particles, "n_wall_grains": 2 * g.n_wall_grains,
                "n_z": g.n_z, "n_x": g.n_x, "n_y": g.n_y, "case": self.params.case,
                "stress_area_m2": g.wall_area}
