"""A DEM column collapse: a quasi-2D column of the Table 1 grains released on a rough bed.

    /usr/bin/python3 -m yade_scripts.column_collapse --aspect-ratio 0.5 --saturation 0.1
        [--column-length-d 40] [--width-d 4] [--seed 1] [--out-dir runs/collapse_dem]
    /usr/bin/python3 -m yade_scripts.column_collapse --check-table TABLE [--lines LINES]
    make sim-collapse-dem     (yade-batch, one row of collapse_dem.table a run)
    make collapse-dem-quick   (a tiny column, about a minute)

Under yade-batch (``YADE_BATCH=table:line``) the row of the table gives the parameters. A bad
value, a folder of another run or a damaged one stops with one line and exit status 2 before any
simulation. The physics, the outputs and the numbers measured are in docs/dem_collapse.md.

The scene, x along the flow, y up, z across (periodic over the thickness W):

- the bed, the back wall (x = 0) and the gate (x = L0) are fixed grains of the same material on
  square lattices of spacing d: rough boundaries with the grains' own contact law. The bed's
  tops are at y = 0 and its grains at x = i d, so that its pockets, where grains come to rest,
  lie half-way between the edges of the free-surface bins (a grain at rest in a pocket on a bin
  edge would flicker between two bins). The bed runs ``runout_room`` past the gate; the cell is
  periodic along x and y too, longer and higher than the grains reach;
- the contact law of the saturation (``capillary_law.yade_contact``): Hertz-Mindlin with Coulomb
  friction and restitution (Eqs 13-20); pendular, the constant capillary force F_cap of a bridge
  formed at contact, acting up to the rupture distance (Eqs 21, 23); saturated, the buoyancy
  V_p rho_w g of every grain (Eq. 22); the pendular law from YADE's engines or, with
  ``wet_law = 'plugin'``, from the compiled Law2 of ``capillary_law/plugin`` (the same forces).
  The law acts from the first step: a wet column forms its bridges while it is deposited and
  while it rests behind the gate.

Phases (``O.tags['phase']``), run in chunks of tau / ``OUTPUTS_PER_TAU`` (tau = sqrt(H0/g)):

1. ``deposition``: a random cloud of grains (packing fraction ``CLOUD_PACKING``, no contacts)
   between the back wall and the gate falls under gravity onto the bed until the grains below
   H0 are at rest (``collapse_measure.at_rest``, after at least the cloud's free-fall time); the
   grains with centres above H0 are then retired (``retire``);
2. ``settling``: the trimmed column comes to rest again;
3. ``collapse``: the gate is retired at t = 0 (and, for a trapezoid, ``front_angle_deg`` < 90,
   the grains above its front face with it); an output each chunk (``timeseries.csv``,
   ``free_surface.csv``; a VTK file every ``VTK_EVERY``) until the grains are at rest, after at
   least the column's free-fall time sqrt(2) tau, or at ``max_time_tau``.

The run folder ``<out_dir>/<run id>/``: ``params.json``, ``timeseries.csv``,
``free_surface.csv``, ``deposit.csv`` (the grains at the end), ``vtk/`` (YADE's VTKRecorder,
for ParaView), ``summary.json``; ``checkpoint.yade.gz`` while interrupted (replaced atomically,
every ``CHECKPOINT_EVERY`` chunks and at each change of phase) and ``lock`` while a process runs
it (``yade_scripts.run_lifecycle``, as for the rheometer). A killed run resumes from its
checkpoint with the same command, the outputs written after the checkpoint dropped.
"""
from __future__ import annotations

import capillary_law.yade_env  # noqa: F401  (before yade: its path, quiet import)

import json
import math
import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yade.config
from yade import (O, Bo1_Sphere_Aabb, ForceResetter, InsertionSortCollider, NewtonIntegrator,
                  Vector3, VTKRecorder, pack, utils)

from base import run_folder
from base.cli import (DefaultsHelpFormatter, OneLineParser, add_table_check, finite_number,
                      one_run_main)
from base.provenance import provenance
from base.run_folder import CHECKPOINT, PARAMS, SUMMARY, RunFolderError, append_csv
from capillary_law.plugin.plugin_law import contact_law_of
from yade_scripts import collapse_measure as measure
from yade_scripts.collapse_folder import (DEPOSIT, FREE_SURFACE, SERIES, TABLE_DIR, VTK_DIR,
                                          check_record)
from yade_scripts.collapse_params import (DEFAULTS, HELP, CollapseParams, CollapseParamsError,
                                          read_table)
from yade_scripts.run_lifecycle import (RunCost, load_checkpoint, run_in_folder,
                                        save_checkpoint, say)

DEPOSITION, SETTLING, COLLAPSE, DONE = "deposition", "settling", "collapse", "done"

CLOUD_PACKING = 0.25
"""Packing fraction of the random cloud the column is deposited from (makeCloud places no more
than about 0.3 in a box four grains thick)."""
PACKING_GUESS = 0.60
CLOUD_EXCESS = 1.15
"""The cloud holds this many times the grains of a column of H0 at ``PACKING_GUESS``: enough to
trim a looser deposit to H0."""
OUTPUTS_PER_TAU = 10
CHECKPOINT_EVERY = 10
"""Chunks between checkpoints (and at each change of phase)."""
VTK_EVERY = 10
"""Outputs between VTK files (and the last one)."""
BIN_WIDTH_D = 2
"""Width of the free-surface bins, in grain diameters."""
FRONT_THICKNESS_D = 0.5
"""The deposit ends at the first bin thinner than half a grain diameter."""
MAX_DEPOSITION_FALLS = 20
"""The deposition fails if not at rest within this many free-fall times of the cloud."""


GRAINS, RETIRED = 1, 2
"""Group masks: the grains of the scene, and the retired ones (they meet none of them)."""


def retire(ids: list[int], shift: float) -> None:
    """Take grains out of the scene (the trimmed ones, the gate) without erasing them: they stop,
    are moved ``shift`` up, to a band of the periodic cell that no grain reaches, and get a group
    mask of their own (no contact with the grains, not drawn). Erasing bodies from this periodic
    scene made YADE 2023.02a's collider loop forever in its periodic insertion sort."""
    for i in ids:
        for inter in O.interactions.withBody(i):
            O.interactions.erase(inter.id1, inter.id2)
        body = O.bodies[i]
        body.mask, body.dynamic = RETIRED, False
        body.state.vel, body.state.angVel = Vector3.Zero, Vector3.Zero
        body.state.pos += Vector3(0, shift, 0)


def runout_room(aspect_ratio: float) -> float:
    """Bed length past the gate, in units of L0: 2 + 2 a, above the dry quasi-2D runouts
    (L_f - L0)/L0 of the experiments (about 1.2 a for a below about 2, from memory of Lube et
    al. 2005 and Lajeunesse et al. 2005; ``grains_past_bed_end`` tells if a run outgrew it)."""
    return 2.0 + 2.0 * aspect_ratio


class ColumnCollapse:
    """The scene of one collapse in ``O`` and what it measures."""

    def __init__(self, params: CollapseParams, run_dir: Path):
        self.params, self.run_dir = params, run_dir
        m = self.material = params.grain_material
        self.law = contact_law_of(params.wet_law)(m, params.saturation, run_dir / TABLE_DIR)
        self.R, self.d = m.particle_radius_m, m.particle_diameter_m
        self.L0, self.H0, self.W = params.column_length_m, params.column_height_m, params.width_m
        self.tau = params.time_scale_s
        self.time_step = params.time_step()
        self.output_steps = max(1, round(self.tau / OUTPUTS_PER_TAU / self.time_step))
        self.grain_volume = 4.0 / 3.0 * math.pi * self.R ** 3
        self.grain_mass = self.grain_volume * m.particle_density_kg_m3
        # g net of buoyancy (Eq. 22): the weight per unit mass a grain feels
        self.gravity = m.gravity_m_s2 - self.law.buoyancy.norm() / self.grain_mass
        column_grains = PACKING_GUESS * self.L0 * self.H0 * self.W / self.grain_volume
        self.cloud_grains = round(CLOUD_EXCESS * column_grains)
        self.cloud_height = (self.cloud_grains * self.grain_volume
                             / (CLOUD_PACKING * (self.L0 - self.d) * self.W))
        room_d = math.ceil(runout_room(params.aspect_ratio) * params.column_length_d)
        self.bed_end = self.L0 + room_d * self.d
        self.edges = np.arange(0.0, self.bed_end + 0.5 * self.d, BIN_WIDTH_D * self.d)
        self.recorder = VTKRecorder(fileName=str(run_dir / VTK_DIR / "collapse-"),
                                    recorders=["spheres", "velocity"], compress=True,
                                    mask=GRAINS)

    @property
    def table_dir(self) -> Path:
        """Where the capillary engine reads its tables (the run folder when there are none)."""
        return self.run_dir / TABLE_DIR if self.law.after_interactions else self.run_dir

    @property
    def phase(self) -> str:
        return O.tags["phase"]

    # -- the scene ---------------------------------------------------------------------------
    def build(self) -> None:
        """The boundaries, the cloud and the engines; the deposition starts."""
        R, d, W = self.R, self.d, self.W
        lattice_z = [R + k * d for k in range(self.params.width_d)]
        wall_y = [R + j * d for j in range(math.ceil(self.cloud_height / d) + 1)]
        O.periodic = True  # along y: the scene below, the retired grains above (retire)
        bed_x = [i * d for i in range(-1, round(self.bed_end / d) + 1)]
        O.cell.setBox(len(bed_x) * d, 2 * wall_y[-1] + 6 * d, W)
        O.tags["retire_shift"] = repr(wall_y[-1] + 2 * d)
        O.materials.append(self.law.material)
        bed = [(x, -R, z) for x in bed_x for z in lattice_z]
        back_wall = [(-R, y, z) for y in wall_y for z in lattice_z]
        gate = [(self.L0 + R, y, z) for y in wall_y for z in lattice_z]
        fixed = [O.bodies.append(utils.sphere(centre, R, material=self.law.material, fixed=True,
                                              mask=GRAINS)) for centre in bed + back_wall + gate]
        O.tags["gate"] = json.dumps(fixed[len(bed) + len(back_wall):])
        cloud = pack.SpherePack()
        placed = cloud.makeCloud(Vector3(R, R, 0), Vector3(self.L0 - R, self.cloud_height, W),
                                 rMean=R, rRelFuzz=0, num=self.cloud_grains, periodic=True,
                                 seed=self.params.seed)
        if placed != self.cloud_grains:
            raise RuntimeError(f"makeCloud placed {placed} of {self.cloud_grains} grains: lower "
                               "CLOUD_PACKING")
        for centre, _ in cloud:
            O.bodies.append(utils.sphere(centre, R, material=self.law.material, mask=GRAINS))
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                     self.law.interaction_loop, *self.law.after_interactions,
                     NewtonIntegrator(damping=0.0, gravity=(0, -self.material.gravity_m_s2, 0))]
        O.dt = self.time_step
        O.tags["series_rows"] = "0"
        self.start_phase(DEPOSITION)

    def apply_loads(self) -> None:
        """Buoyancy on every free grain (saturated regime, Eq. 22; nothing otherwise), after a
        build or a resume (permanent forces are not saved with a scene)."""
        self.law.apply_buoyancy(O, self.free_grains())

    def start_phase(self, phase: str) -> None:
        O.tags["phase"] = phase
        O.tags["phase_start_time"] = repr(O.time)
        O.tags["phase_start_step"] = str(O.iter)

    def phase_chunks(self) -> int:
        """Chunks run since the phase started."""
        return (O.iter - int(O.tags["phase_start_step"])) // self.output_steps

    def phase_time(self) -> float:
        return O.time - float(O.tags["phase_start_time"])

    def free_grains(self) -> list[int]:
        return [b.id for b in O.bodies if b.dynamic]

    def moving_bodies(self) -> int:
        """The bodies a step handles: the grains and the boundaries (not the retired grains)."""
        return sum(1 for b in O.bodies if b.mask == GRAINS)

    def positions(self) -> np.ndarray:
        """Centres of the free grains (n x 3)."""
        return np.array([tuple(O.bodies[i].state.pos) for i in self.free_grains()])

    def kinetic_energy(self, below: float = math.inf) -> tuple[float, int]:
        """Kinetic energy of the free grains with centres below ``below``, and their number."""
        states = [O.bodies[i].state for i in self.free_grains()]
        states = [s for s in states if s.pos[1] <= below]
        return measure.kinetic_energy(np.array([tuple(s.vel) for s in states]),
                                      np.array([tuple(s.angVel) for s in states]),
                                      self.grain_mass, self.R), len(states)

    def at_rest(self, min_time: float, below: float = math.inf) -> bool:
        """``collapse_measure.at_rest`` for the grains below ``below``, once the phase has lasted
        ``min_time``."""
        kinetic, grains = self.kinetic_energy(below)
        return self.phase_time() >= min_time and measure.at_rest(
            kinetic, grains * self.grain_mass, self.gravity, self.H0)

    # -- the phases --------------------------------------------------------------------------
    def advance(self) -> None:
        """Run one chunk and take the phase's next step."""
        O.run(self.output_steps, True)
        if self.phase == DEPOSITION:
            fall_time = math.sqrt(2.0 * self.cloud_height / self.material.gravity_m_s2)
            if self.at_rest(fall_time, below=self.H0):  # the grains that will be the column
                self.trim()
                self.start_phase(SETTLING)
            elif self.phase_time() > MAX_DEPOSITION_FALLS * fall_time:
                raise RuntimeError(f"the deposit is not at rest after {self.phase_time():.3g} s")
        elif self.phase == SETTLING:
            if self.at_rest(0.0):
                self.release()
        elif self.phase == COLLAPSE:
            self.record()
            at_rest = self.at_rest(math.sqrt(2.0) * self.tau)  # the column's free-fall time
            if at_rest or self.phase_time() >= self.params.max_time_tau * self.tau:
                O.tags["at_rest"] = str(at_rest)
                self.start_phase(DONE)

    def trim(self) -> None:
        """Remove the grains with centres above H0; the deposit must reach H0 everywhere."""
        centres = self.positions()
        column = measure.free_surface(centres[:, 0], centres[:, 1], self.R, self.edges, self.W,
                                      PACKING_GUESS)
        lowest = column.top_m[column.x_m < self.L0].min()
        if lowest < self.H0:
            raise RuntimeError(f"the deposit is {lowest / self.d:.1f} d high in places, below "
                               f"H0 = {self.H0 / self.d:.1f} d: raise CLOUD_EXCESS")
        retire([i for i in self.free_grains() if O.bodies[i].state.pos[1] > self.H0],
               float(O.tags["retire_shift"]))

    def release(self) -> None:
        """Measure the column at rest (its packing fraction in the rectangle it was deposited
        as), cut its front face if it is a trapezoid (``cut_front_face``), remove the gate (t = 0
        of the collapse), first output."""
        centres = self.positions()
        packing = measure.packing_fraction(centres, self.grain_volume, (self.d, self.d),
                                           (self.L0 - self.d, self.H0 - self.d), self.W)
        if self.params.front_angle_deg < 90.0:
            self.cut_front_face()
            centres = self.positions()
        profile = self.profile(centres, packing)
        O.tags["column"] = json.dumps({
            "packing_fraction": packing, "n_grains": len(centres),
            "potential_energy_J": self.potential_energy(centres),
            "front_m": self.front(centres, profile),
            "height_m": float(profile.thickness_m.max()),
            "release_step": O.iter, "bridges": self.bridges()})
        retire(json.loads(O.tags["gate"]), float(O.tags["retire_shift"]))
        self.start_phase(COLLAPSE)
        self.record()

    def cut_front_face(self) -> None:
        """Retire the grains with centres above the front face, the plane through (L0, 0) at
        ``front_angle_deg`` to the bed: y > (L0 - x) tan(angle)."""
        slope = math.tan(math.radians(self.params.front_angle_deg))
        retire([i for i in self.free_grains()
                if O.bodies[i].state.pos[1] > (self.L0 - O.bodies[i].state.pos[0]) * slope],
               float(O.tags["retire_shift"]))

    @property
    def column(self) -> dict:
        """The column at release: packing fraction, grains, potential energy, front, height."""
        return json.loads(O.tags["column"])

    # -- measurements ------------------------------------------------------------------------
    def potential_energy(self, centres: np.ndarray) -> float:
        return float(self.grain_mass * self.gravity * centres[:, 1].sum())

    def bridges(self) -> int:
        return sum(1 for i in O.interactions if i.isReal and getattr(i.phys, "meniscus", False))

    def profile(self, centres: np.ndarray, packing: float) -> pd.DataFrame:
        return measure.free_surface(centres[:, 0], centres[:, 1], self.R, self.edges, self.W,
                                    packing)

    def front(self, centres: np.ndarray, profile: pd.DataFrame) -> float:
        return measure.front_position(centres[:, 0], self.R, self.edges,
                                      profile.thickness_m.to_numpy(), FRONT_THICKNESS_D * self.d)

    def record(self) -> None:
        """One output: a time-series row, the free surface, every ``VTK_EVERY`` a VTK file."""
        centres, column, t = self.positions(), self.column, self.phase_time()
        profile = self.profile(centres, column["packing_fraction"])
        front, height = self.front(centres, profile), float(profile.thickness_m.max())
        kinetic, _ = self.kinetic_energy()
        row = {"step": O.iter, "time_s": t, "time_tau": t / self.tau, "front_m": front,
               "runout": (front - self.L0) / self.L0, "height_m": height,
               "height_ratio": height / column["height_m"],
               "kinetic_energy_J": kinetic,
               "potential_energy_drop_J": column["potential_energy_J"]
               - self.potential_energy(centres),
               "grains": len(centres),
               "grains_past_bed_end": int((centres[:, 0] + self.R > self.bed_end).sum()),
               "bridges": self.bridges()}
        append_csv(self.run_dir / SERIES, pd.DataFrame([row]))
        profile.insert(0, "time_s", t)
        profile.insert(0, "step", O.iter)
        append_csv(self.run_dir / FREE_SURFACE, profile)
        rows = int(O.tags["series_rows"])
        if rows % VTK_EVERY == 0:
            self.recorder()
        O.tags["series_rows"] = str(rows + 1)

    def finish(self) -> None:
        """The final deposit: its grains (deposit.csv) and a last VTK file."""
        centres = self.positions()
        pd.DataFrame({"x_m": centres[:, 0], "y_m": centres[:, 1], "z_m": centres[:, 2],
                      "radius_m": self.R}).to_csv(self.run_dir / DEPOSIT, index=False,
                                                  float_format="%.10g")
        self.recorder()

    def summary(self, cost: dict, session: dict) -> dict:
        """summary.json; ``cost``: the run's wall and CPU time and particle-steps over all its
        sessions, ``session`` those of the last one (``run_lifecycle.RunCost``)."""
        p, water = self.params, self.law.water
        series = pd.read_csv(self.run_dir / SERIES)
        last, column = series.iloc[-1], self.column
        at_rest = O.tags["at_rest"] == "True"
        return {
            "run_id": p.identifier(), "saturation": p.saturation, "regime": water.regime,
            "aspect_ratio": p.aspect_ratio, "front_angle_deg": p.front_angle_deg,
            "column_length_m": self.L0, "crest_length_m": p.crest_length_m,
            "column_height_m": self.H0, "width_m": self.W,
            "packing_fraction": column["packing_fraction"], "n_grains": column["n_grains"],
            "n_boundary_grains": self.moving_bodies() - column["n_grains"],
            "bridges_at_release": column["bridges"],
            "column_height_measured_m": column["height_m"], "front_initial_m": column["front_m"],
            "final_front_m": float(last.front_m), "runout": float(last.runout),
            "final_height_m": float(last.height_m), "height_ratio": float(last.height_ratio),
            "at_rest": bool(at_rest), "time_to_rest_s": float(last.time_s) if at_rest else None,
            "time_to_rest_tau": float(last.time_tau) if at_rest else None,
            "rest_criterion": f"kinetic energy < {measure.REST_ENERGY_FRACTION:g} M g H0 (g net "
                              "of buoyancy), after the free-fall time sqrt(2 H0/g)",
            "time_scale_s": self.tau, "grains_past_bed_end": int(series.grains_past_bed_end.max()),
            "capillary_force_N": water.capillary_force_N,
            "rupture_distance_m": water.rupture_distance_m,
            "buoyancy_force_N": water.buoyancy_force_N, "time_step_s": self.time_step,
            "preparation_steps": column["release_step"],
            "collapse_steps": O.iter - column["release_step"],
            **cost, "particle_steps_per_cpu_s": _ratio(cost["particle_steps"], cost["cpu_time_s"]),
            "session_cpu_time_s": session["cpu_time_s"],
            "particle_steps_per_s": session["particle_steps"] / session["wall_time_s"],
            "session_particle_steps_per_cpu_s": session["particle_steps"] / session["cpu_time_s"],
            "provenance": provenance(p.to_dict(), yade_version=yade.config.version),
        }


def _ratio(a, b):
    """a / b, None if either is unknown."""
    return None if a is None or b is None else a / b


# --- the run: folder, lock, checkpoint -----------------------------------------------------------
def run(params: CollapseParams, quiet: bool = False) -> dict:
    """Run (or resume, or skip if done or held by another process) one collapse; return its
    summary. Raises ``RunFolderError`` before any simulation for a folder of another run, and
    ``CollapseParamsError`` for a run not done that cannot run here (``run_in_folder``)."""
    return run_in_folder(params, _run_locked, quiet)


def _start_or_resume(params: CollapseParams, run_dir: Path, quiet: bool) -> ColumnCollapse:
    scene = ColumnCollapse(params, run_dir)
    checkpoint = run_dir / CHECKPOINT
    O.reset()
    if checkpoint.exists():
        check_record(run_dir)
        load_checkpoint(checkpoint, scene.table_dir, "restart the run")
        _truncate_outputs(run_dir, O.iter, int(O.tags["series_rows"]))
        say(quiet, f"{run_dir}: resumed in phase {scene.phase} at step {O.iter}")
    else:
        for name in (SERIES, FREE_SURFACE, DEPOSIT):
            (run_dir / name).unlink(missing_ok=True)
        (run_dir / PARAMS).write_text(json.dumps(
            {**params.to_dict(), "time_step_s": scene.time_step,
             "output_steps": scene.output_steps, "time_scale_s": scene.tau,
             "bed_end_m": scene.bed_end, "cloud_grains": scene.cloud_grains,
             "material_values": run_folder.material_values(params.material)}, indent=2) + "\n")
        (run_dir / VTK_DIR).mkdir(exist_ok=True)
        scene.build()
    scene.apply_loads()
    return scene


def _truncate_outputs(run_dir: Path, checkpoint_step: int, rows_at_checkpoint: int) -> None:
    """Drop the output rows written after the checkpoint; the rows before it must be intact."""
    for name in (SERIES, FREE_SURFACE):
        path = run_dir / name
        if not path.exists():
            continue
        frame = pd.read_csv(path)
        frame = frame[frame.step <= checkpoint_step]
        outputs = frame.step.nunique()
        if outputs != rows_at_checkpoint:
            raise RunFolderError(f"{path} holds {outputs} outputs up to the checkpoint's step "
                                 f"{checkpoint_step}, the checkpoint expects "
                                 f"{rows_at_checkpoint}: delete the folder {run_dir} to rerun it")
        frame.to_csv(path, index=False, float_format="%.10g")


def _run_locked(params: CollapseParams, run_dir: Path, quiet: bool) -> dict:
    scene = _start_or_resume(params, run_dir, quiet)
    cost = RunCost()
    while scene.phase != DONE:
        phase, bodies = scene.phase, scene.moving_bodies()
        scene.advance()
        cost.particle_steps += bodies * scene.output_steps
        elapsed = cost.session()["wall_time_s"]
        if scene.phase != phase or scene.phase_chunks() % CHECKPOINT_EVERY == 0:
            cost.keep()
            save_checkpoint(run_dir)
            say(quiet, f"{params.identifier()}: {scene.phase}, t = {O.time:.4f} s, "
                       f"step {O.iter}, {elapsed:.0f} s")
            if params.max_wall_time_s and elapsed >= params.max_wall_time_s:
                say(quiet, f"{run_dir}: wall-time limit reached, checkpoint saved; run again "
                           "to resume")
                return {"run_id": params.identifier(), "interrupted": True, "phase": scene.phase}
    scene.finish()
    session = cost.session()
    summary = scene.summary(cost.totals(session), session)
    (run_dir / SUMMARY).write_text(json.dumps(summary, indent=2) + "\n")
    (run_dir / CHECKPOINT).unlink(missing_ok=True)
    say(quiet, f"{run_dir}: runout (L_f - L0)/L0 = {summary['runout']:.3f}, H_f/H0 = "
               f"{summary['height_ratio']:.3f}, packing {summary['packing_fraction']:.3f}, "
               f"at rest: {summary['at_rest']}, {summary['wall_time_s']:.0f} s")
    return summary


# --- the command line ----------------------------------------------------------------------------
def parse_cli(argv) -> dict:
    p = OneLineParser(prog="yade_scripts.column_collapse", formatter_class=DefaultsHelpFormatter,
                      description="One DEM column collapse (docs/dem_collapse.md). Outputs in "
                                  "OUT_DIR/<run id>/.")
    p.label = "column_collapse"
    for name, default in DEFAULTS.items():
        kind = finite_number if isinstance(default, float) else type(default)
        metavar = None if kind is str else name.split("_")[-1].upper()
        p.add_argument("--" + name.replace("_", "-"), dest=name, type=kind, default=default,
                       help=HELP[name], metavar=metavar)
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    add_table_check(p, "collapses")
    return vars(p.parse_args(argv))


def batch_row() -> CollapseParams:
    """The row of the yade-batch table this process runs (YADE_BATCH='table:line')."""
    table, line = os.environ["YADE_BATCH"].rsplit(":", 1)
    return read_table(Path(table))[int(line)]


def main(argv=None) -> int:
    args = parse_cli(sys.argv[1:] if argv is None else argv)
    quiet, table, lines = args.pop("quiet"), args.pop("check_table"), args.pop("lines")

    def start():
        params = batch_row() if os.environ.get("YADE_BATCH") else CollapseParams.from_mapping(args)
        run(params, quiet=quiet)

    return one_run_main("column_collapse", (CollapseParamsError, RunFolderError), table,
                        CollapseParams, start, fold=True, lines=lines)


if __name__ == "__main__":
    sys.exit(main())
