"""What the two rheometer cells share: contact law, time step, sampling windows, measurements.

A cell (``wall_cell.WallCell``, ``periodic_cell.PeriodicCell``) builds its YADE scene and
measures it. ``PyRunner`` engines call back into the cell that runs the scene (``ACTIVE``, set by
``activate``): ``sample`` every ``sample_every`` steps (stresses, averaged over a window) and
``window`` every ``window_steps`` steps (one row of ``timeseries.csv`` and one velocity profile in
``profiles.csv``). A window spans a shear strain of about ``WINDOW_STRAIN``; both numbers are
fixed when the run starts and stored in params.json. A checkpoint saves the window's partial sums
(``save_window_state``), so that a resumed run writes the window it was in as an uninterrupted
run would.
"""
from __future__ import annotations

import capillary_law.yade_env  # noqa: F401  (before yade: its path, quiet import)

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
from yade import O, PyRunner, utils

from base.run_folder import PROFILES, SERIES, append_csv
from base.run_params import PREPARATION_CALL_STEPS, RunParams, window_steps
from base.steady_state import mean_profile
from capillary_law.plugin.plugin_law import contact_law_of

TABLE_DIR = "capillary_tables"

ACTIVE: "RheometerCell | None" = None
"""The cell whose scene is in ``O`` (YADE has one scene a process); its engines call it."""


def callback(method: str) -> str:
    """The PyRunner command that calls ``method`` of the active cell (it binds no name in the
    namespace YADE runs it in)."""
    return f"__import__({__name__!r}, fromlist=['ACTIVE']).ACTIVE.{method}()"


class RheometerCell:
    """Base of the rheometer cells; a subclass defines the scene and the stress it samples."""

    SAMPLED: tuple[str, ...] = ()
    """Names of the quantities ``sample_values`` returns, averaged per window."""

    def __init__(self, params: RunParams, run_dir: Path):
        self.params = params
        self.run_dir = run_dir
        self.material = params.grain_material
        self.law = contact_law_of(params.wet_law)(self.material, params.saturation,
                                                  run_dir / TABLE_DIR)
        self.time_step = params.time_step()
        self.shear_rate = self.nominal_shear_rate()
        self.sample_every, self.window_steps = window_steps(self.shear_rate, self.time_step)
        self._sums = np.zeros(len(self.SAMPLED))
        self._count = 0
        self._rows = 0

    @property
    def table_dir(self) -> Path:
        """Where the capillary engine reads its tables (the run folder when there are none)."""
        return self.run_dir / TABLE_DIR if self.law.after_interactions else self.run_dir

    # -- to define in a cell ---------------------------------------------------------------------
    def nominal_shear_rate(self) -> float:
        raise NotImplementedError

    def has_gravity(self) -> bool:
        raise NotImplementedError

    def build(self) -> None:
        """Create the scene in ``O`` (after ``O.reset()``), engines included."""
        raise NotImplementedError

    def sample_values(self) -> tuple[float, ...]:
        raise NotImplementedError

    def window_row(self, means: dict) -> dict:
        """The cell's columns of a time-series row from the window means of ``SAMPLED``."""
        raise NotImplementedError

    def profile_samples(self) -> tuple[np.ndarray, np.ndarray, float, int]:
        """Positions across the flow, x velocities, the bin origin and the number of bins."""
        raise NotImplementedError

    def summary_extras(self, steady: pd.DataFrame) -> dict:
        return {}

    # -- shared ----------------------------------------------------------------------------------
    def recorders(self) -> list:
        """The engines that sample the stresses and write a window's row."""
        return [PyRunner(iterPeriod=self.sample_every, command=callback("sample")),
                PyRunner(iterPeriod=self.window_steps, command=callback("window"))]

    def apply_loads(self) -> None:
        """Permanent forces after a build or a resume: buoyancy (and a cell's own).

        Buoyancy (Eq. 22) is the water's answer to gravity: without gravity it is left out, for
        on its own it would be a net body force pushing every grain the same way."""
        if self.has_gravity():
            self.law.apply_buoyancy(O, self.free_grains())

    def spheres(self) -> int:
        """The spheres a time step moves or touches (the grains, the wall grains; not a clump's
        own body): what its particle-steps count."""
        return sum(1 for b in O.bodies if not b.isClump)

    def free_grains(self) -> list[int]:
        """The grains that move by themselves (walls and the top-wall clump excluded)."""
        return [b.id for b in O.bodies if b.dynamic and not (b.isClump or b.isClumpMember)]

    def activate(self) -> None:
        """Make the scene's PyRunner engines call this cell (after a build or a resume)."""
        global ACTIVE
        ACTIVE = self

    def save_window_state(self) -> None:
        """Put the window's partial sums and the rows written so far into the scene's tags, for
        a checkpoint (the window ending at the checkpoint's step is written after it)."""
        O.tags["window_sums"] = json.dumps([float(s) for s in self._sums])
        O.tags["window_count"] = str(self._count)
        O.tags["series_rows"] = str(self._rows)

    def load_window_state(self) -> int:
        """Recover the partial sums saved with a checkpoint; return the rows written by then."""
        self._sums = np.array(json.loads(O.tags["window_sums"]), dtype=float)
        self._count = int(O.tags["window_count"])
        self._rows = int(O.tags["series_rows"])
        return self._rows

    def restore(self) -> None:
        """Recover what ``build`` knew after a checkpoint was loaded into ``O``; a cell calls
        this first. The shear starts at build (the time stays 0) or when a preparation ends
        (``start_shear`` records the time in the scene's tags)."""
        self.shearing = not self.prepares() or "shear_start_time" in O.tags.keys()
        self.shear_start_time = (float(O.tags["shear_start_time"]) if self.prepares() and
                                 self.shearing else 0.0)

    def prepares(self) -> bool:
        """Whether the specimen is prepared at rest before the shear starts."""
        return False

    def prepare(self, max_steps: int, what: str) -> None:
        """Run the preparation engines until they call ``start_shear`` (which pauses YADE)."""
        self.restore()
        self.activate()
        while not self.shearing:
            if O.iter > max_steps:
                raise RuntimeError(f"{what} did not end in {O.iter} steps")
            O.run(PREPARATION_CALL_STEPS, True)

    def start_shear(self) -> None:
        """End the preparation: the sampling engines start, the shear start time is recorded and
        the preparation's ``O.run`` stops here, so the runner's chunks start with the shear."""
        O.tags["shear_start_time"] = repr(O.time)
        for runner in self.recorder_engines():
            runner.dead = False
            runner.iterLast = O.iter
        self.restore()
        O.pause()

    def recorder_engines(self) -> list:
        """The scene's sampling engines (the last two, as ``recorders`` puts them)."""
        return O.engines[-2:]

    def strain(self) -> float:
        return self.shear_rate * (O.time - self.shear_start_time)

    def sample(self) -> None:
        self._sums += self.sample_values()
        self._count += 1

    def grain_volume(self, count: int) -> float:
        return count * 4.0 / 3.0 * math.pi * self.material.particle_radius_m ** 3

    def contacts(self, grains: set[int]) -> tuple[float, int]:
        """Coordination number of ``grains`` (touching pairs only) and the liquid bridges."""
        touching, bridges = 0, 0
        for inter in O.interactions:
            if not inter.isReal:
                continue
            if getattr(inter.phys, "meniscus", False):
                bridges += 1
            if inter.geom.penetrationDepth > 0:
                touching += (inter.id1 in grains) + (inter.id2 in grains)
        return touching / len(grains), bridges

    def profile(self) -> pd.DataFrame:
        """Mean x velocity per bin of one grain diameter across the flow."""
        y, vx, origin, bins = self.profile_samples()
        d = self.material.particle_diameter_m
        layer = np.floor((y - origin) / d).astype(int)
        rows = []
        for k in range(bins):
            inside = layer == k
            if inside.any():
                rows.append({"layer": k, "y_m": origin + (k + 0.5) * d,
                             "vx_m_s": float(vx[inside].mean()), "grains": int(inside.sum())})
        return pd.DataFrame(rows)

    def window(self) -> None:
        means = dict(zip(self.SAMPLED, self._sums / max(self._count, 1)))
        self._sums[:] = 0.0
        self._count = 0
        free = self.free_grains()
        coordination, bridges = self.contacts(set(free))
        row = {"step": O.iter, "time_s": O.time, "strain": self.strain(), **self.window_row(means),
               "kinetic_energy_J": utils.kineticEnergy(), "coordination_number": coordination,
               "bridges": bridges, "n_specimen": len(free)}
        append_csv(self.run_dir / SERIES, pd.DataFrame([row]))
        self._rows += 1
        prof = self.profile()
        prof.insert(0, "strain", row["strain"])
        prof.insert(0, "step", O.iter)
        append_csv(self.run_dir / PROFILES, prof)

    def bulk_shear_rate(self, profiles: pd.DataFrame, start_strain: float) -> float:
        """Slope of the steady mean velocity profile over the bins ``core_layers`` keeps."""
        mean = mean_profile(profiles, start_strain)
        core = mean[self.core_layers(mean.index)]
        return float(np.polyfit(core.y, core.vx, 1)[0])

    def core_layers(self, layers: pd.Index) -> np.ndarray:
        return np.ones(len(layers), dtype=bool)
