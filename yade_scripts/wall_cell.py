"""The wall-driven shear cell of the paper (Section 4.1.1, Fig. 9).

The specimen (``cell_geometry``) is sheared between a fixed rough bottom wall and a rough top wall
that moves at constant speed V along x. The top wall is one rigid clump of grains: its x velocity
is held at V, it is free along y under a constant load sigma L_x L_z (its own weight cancelled),
and it cannot rotate. Gravity acts on the specimen along -y (``gravity = False`` switches it off).
Grains start on the lattice with the linear velocity profile of Section 4.1.2 plus a seeded random
perturbation of 5 % of V that breaks the lattice symmetry (``packing = 'lattice'``, the paper's
protocol). With ``packing = 'random'`` the specimen is disordered instead: a seeded random cloud
(packing fraction ``CLOUD_PACKING``) settles under gravity and under the top wall, held at zero
x speed and free along y under its load, with YADE's numerical damping ``PREPARATION_DAMPING``,
until the grains are in equilibrium and the wall at rest (``settle``); the damping is then
switched off and the shear starts from the same velocity profile. Stresses are the forces of the grains on the walls over L_x L_z; gamma_dot = V / L_y with
the nominal L_y = n_y d. At the run's end the summary takes the specimen's bond-orientational order
(``base.bond_order``: local q6, global Q6, the fraction of crystal-like grains), which tells a
crystallised specimen from a disordered one; a cell under 3 grains across (n_z = 1, 2) has too
few neighbours across its periodic width for it and records none.
"""
from __future__ import annotations

import capillary_law.yade_env  # noqa: F401  (before yade: its path, quiet import)

import math
import random

import numpy as np
import pandas as pd
from yade import (O, Bo1_Sphere_Aabb, ForceResetter, InsertionSortCollider, NewtonIntegrator,
                  PyRunner, Vector3, pack, utils)

from base.bond_order import bond_order, shortest_period
from base.dimensionless import shear_rate
from yade_scripts.rheometer_cell import RheometerCell, callback

INITIAL_PERTURBATION = 0.05
"""Random velocity perturbation of the initial profile, as a fraction of V."""
CLOUD_PACKING = 0.2
"""Packing fraction of the random cloud a disordered specimen settles from."""
PREPARATION_DAMPING = 0.4
"""YADE's non-viscous damping of the grains' and the wall's accelerations while the cloud settles."""
SETTLED_INERTIA = 1e-4
"""The specimen is settled when the top wall moves slower than the nominal height per unit
strain at this inertia number (and the unbalanced force is below 0.05)."""
PREPARATION_MAX_STEPS = 1_000_000
SETTLE_EVERY = 100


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
        O.materials.append(law.material)
        R = m.particle_radius_m
        lift = self.cloud_lift() if self.prepares() else 0.0
        O.cell.setBox(g.cell_size[0], g.cell_size[1] + lift, g.cell_size[2])
        for c in self.specimen_sites(lift):
            O.bodies.append(utils.sphere(c, R, material=law.material))
        for c in g.bottom_wall_sites():
            O.bodies.append(utils.sphere(c, R, material=law.material, fixed=True))
        O.bodies.appendClumped([utils.sphere((x, y + lift, z), R, material=law.material)
                                for x, y, z in g.top_wall_sites()])
        gravity = (0, -m.gravity_m_s2, 0) if self.has_gravity() else (0, 0, 0)
        O.engines = [ForceResetter(),
                     InsertionSortCollider([Bo1_Sphere_Aabb()], allowBiggerThanPeriod=True),
                     law.interaction_loop, *law.after_interactions,
                     NewtonIntegrator(damping=PREPARATION_DAMPING if self.prepares() else 0.0,
                                      gravity=gravity),
                     PyRunner(iterPeriod=SETTLE_EVERY, command=callback("settle"), dead=True),
                     *self.recorders()]
        O.dt = self.time_step
        self.restore()
        if not self.prepares():
            self.set_shear_velocities()
            return
        self.apply_loads()
        O.bodies[self.top_clump].state.blockedDOFs = "xzXYZ"
        self.settling_engine().dead = False
        for runner in self.recorder_engines():
            runner.dead = True
        self.prepare(PREPARATION_MAX_STEPS, f"the settling of the random cloud under "
                                            f"sigma = {self.params.normal_stress_Pa} Pa")

    def prepares(self) -> bool:
        return self.params.packing == "random"

    @staticmethod
    def settling_engine() -> PyRunner:
        return next(e for e in O.engines if isinstance(e, PyRunner) and "settle" in e.command)

    def cloud_lift(self) -> float:
        """How much higher than on the lattice the top wall starts above the random cloud."""
        g = self.geometry
        lattice_packing = math.pi / 6
        return g.height_y * (lattice_packing / CLOUD_PACKING - 1)

    def specimen_sites(self, lift: float) -> list:
        """The lattice sites, or a seeded random cloud in the lattice's box raised by ``lift``."""
        g = self.geometry
        if not self.prepares():
            return g.specimen_sites()
        d = g.diameter
        cloud = pack.SpherePack()
        cloud.makeCloud(Vector3(0, self.bottom_y + 0.5 * d, 0),
                        Vector3(g.length_x, self.bottom_y + 0.5 * d + g.height_y + lift, g.width_z),
                        rMean=self.material.particle_radius_m, rRelFuzz=0, num=g.n_particles,
                        periodic=False, seed=self.params.seed)
        if len(cloud) != g.n_particles:
            raise RuntimeError(f"the random cloud holds {len(cloud)} of {g.n_particles} grains")
        return [tuple(centre) for centre, _ in cloud]

    def set_shear_velocities(self) -> None:
        """The top wall at V along x and free along y; the grains on the linear profile between
        the walls plus the seeded perturbation (Section 4.1.2)."""
        top = O.bodies[self.top_clump].state
        top.blockedDOFs = "xzXYZ"
        top.vel = Vector3(self.speed, 0, 0)
        rng = random.Random(self.params.seed)
        y0, y1 = self.bottom_y, O.bodies[self.top[0]].state.pos[1]
        for i in self.free_grains():
            s = O.bodies[i].state
            jitter = [INITIAL_PERTURBATION * self.speed * rng.uniform(-1, 1) for _ in range(3)]
            if self.geometry.n_z == 1:
                jitter[2] = 0.0
            s.vel = Vector3(self.speed * (s.pos[1] - y0) / (y1 - y0) + jitter[0], jitter[1],
                            jitter[2])

    def settle(self) -> None:
        """While a random cloud settles: once the grains are in equilibrium and the top wall at
        rest, the damping goes and the shear starts."""
        m = self.material
        settled = self.geometry.height_y * shear_rate(SETTLED_INERTIA, m.particle_diameter_m,
                                                      self.params.normal_stress_Pa,
                                                      m.particle_density_kg_m3)
        if (abs(O.bodies[self.top_clump].state.vel[1]) < settled
                and utils.unbalancedForce() < 0.05):
            self.settling_engine().dead = True
            next(e for e in O.engines if isinstance(e, NewtonIntegrator)).damping = 0.0
            self.set_shear_velocities()
            self.start_shear()

    def restore(self) -> None:
        super().restore()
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
        return {"wall_speed_m_s": self.speed, "packing": self.params.packing,
                "bottom_shear_stress_Pa": float(steady.bottom_shear_stress_Pa.mean()),
                "n_particles": g.n_particles, "n_wall_grains": 2 * g.n_wall_grains,
                "n_z": g.n_z, "n_x": g.n_x, "n_y": g.n_y, "case": self.params.case,
                "stress_area_m2": g.wall_area, **self.specimen_order()}

    def specimen_order(self) -> dict:
        """The bond-orientational order of the specimen's grains now (module docstring), with
        their neighbours among themselves across the periodic length and width; {} in a cell
        narrower than two neighbour distances."""
        g = self.geometry
        if g.width_z < shortest_period(g.diameter):
            return {}
        positions = np.array([tuple(O.bodies[i].state.pos) for i in self.free_grains()])
        return bond_order(positions, g.diameter, (O.cell.hSize[0, 0], None, O.cell.hSize[2, 2]))
