"""Level-set interface between granular material (phi > 0) and air (phi < 0).

The level set phi is a continuous P1 field. It is

* advected by the flow with a Crank-Nicolson / SUPG Galerkin scheme (``LevelSetAdvector``);
* reinitialised to a signed distance by direct geometric redistancing (``redistance``): the
  zero contour of the P1 field is extracted exactly (marching triangles, one straight segment per
  cut cell), gathered on every rank, and each node gets its distance to that polyline with the
  sign it had before, followed by a global constant shift that restores the area enclosed before
  the call. The interface stays where it was to interpolation accuracy (tested in
  tests/test_isph_levelset.py);
* measured exactly: the area of {phi > 0} of the P1 field per triangle in closed form
  (``material_area``), and the free-surface polyline (``interface_segments``).

Density and viscosity are blended across the interface with a smoothed Heaviside of half width
eps (``smoothed_heaviside``).
"""
from __future__ import annotations

import numpy as np
import ufl
import dolfinx.fem.petsc  # noqa: F401  (registers fem.petsc)
from dolfinx import fem
from mpi4py import MPI

from .geometry import distance_to_segments


def smoothed_heaviside(phi, eps: float):
    """H_eps(phi): 0 in air, 1 in the granular material, sine ramp over |phi| < eps (UFL)."""
    ramp = 0.5 * (1.0 + phi / eps + ufl.sin(np.pi * phi / eps) / np.pi)
    return ufl.conditional(ufl.lt(phi, -eps), 0.0, ufl.conditional(ufl.gt(phi, eps), 1.0, ramp))


def smoothed_heaviside_array(phi: np.ndarray, eps: float) -> np.ndarray:
    """Same function as ``smoothed_heaviside`` on numpy values."""
    ramp = 0.5 * (1.0 + phi / eps + np.sin(np.pi * phi / eps) / np.pi)
    return np.where(phi < -eps, 0.0, np.where(phi > eps, 1.0, ramp))


def _owned_cell_values(phi: fem.Function):
    """Vertex coordinates (n, 3, 2) and P1 values (n, 3) of the cells owned by this rank."""
    space = phi.function_space
    mesh = space.mesh
    n_owned = mesh.topology.index_map(mesh.topology.dim).size_local
    dofs = space.dofmap.list.array.reshape(-1, 3)[:n_owned]
    coords = space.tabulate_dof_coordinates()[:, :2]
    return coords[dofs], phi.x.array[dofs]


def material_area(phi: fem.Function) -> float:
    """Exact area of {phi > 0} for the P1 field phi, summed over all ranks (m^2)."""
    xy, val = _owned_cell_values(phi)
    e1 = xy[:, 1] - xy[:, 0]
    e2 = xy[:, 2] - xy[:, 0]
    cell_area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    positive = val > 0
    n_pos = positive.sum(axis=1)
    fraction = np.where(n_pos == 3, 1.0, 0.0)
    # One vertex of opposite sign: its corner triangle has area fraction a^2 / ((a - b)(a - c)).
    for lonely_sign, n_match in ((True, 1), (False, 2)):
        rows = np.flatnonzero(n_pos == n_match)
        if rows.size == 0:
            continue
        v = val[rows]
        k = np.argmax(positive[rows] == lonely_sign, axis=1)
        a = v[np.arange(rows.size), k]
        b = v[np.arange(rows.size), (k + 1) % 3]
        c = v[np.arange(rows.size), (k + 2) % 3]
        corner = a * a / ((a - b) * (a - c))
        fraction[rows] = corner if lonely_sign else 1.0 - corner
    local = float(np.sum(fraction * cell_area))
    return phi.function_space.mesh.comm.allreduce(local, op=MPI.SUM)


def interface_segments(phi: fem.Function) -> np.ndarray:
    """Zero contour of the P1 field as segments (m, 2, 2), gathered from all ranks."""
    xy, val = _owned_cell_values(phi)
    positive = val > 0
    points = []
    for i, j in ((0, 1), (1, 2), (2, 0)):
        cut = positive[:, i] != positive[:, j]
        t = np.where(cut, val[:, i] / np.where(cut, val[:, i] - val[:, j], 1.0), 0.0)
        points.append((cut, xy[:, i] + t[:, None] * (xy[:, j] - xy[:, i])))
    cut_cells = points[0][0] | points[1][0] | points[2][0]
    segs = []
    for cell in np.flatnonzero(cut_cells):
        ends = [p[cell] for cut, p in points if cut[cell]]
        if len(ends) == 2:
            segs.append(ends)
    local = np.asarray(segs, dtype=float).reshape(-1, 2, 2)
    gathered = phi.function_space.mesh.comm.allgather(local)
    return np.concatenate(gathered, axis=0)


def redistance(phi: fem.Function, corrections: int = 2) -> None:
    """Replace phi by the signed distance to its own zero contour (sign kept).

    The nodal distances to the inscribed P1 contour move the new contour slightly inwards on
    convex parts, a second-order bias (0.1 % of the area per call on a disk of 10 cells radius,
    0.4 % at 5 cells). A global
    correction removes this bias: phi is shifted by a constant c, with Newton steps
    c += (A_before - A(phi + c)) / perimeter, so the area inside is the area before the call.
    Advection errors are not corrected (the target is the area before this call, not the
    initial one).
    """
    segments = interface_segments(phi)
    if len(segments) == 0:
        return
    area_before = material_area(phi)
    coords = phi.function_space.tabulate_dof_coordinates()[:, :2]
    dist = distance_to_segments(coords, segments)
    phi.x.array[:] = np.where(phi.x.array > 0, dist, -dist)
    perimeter = float(np.sum(np.linalg.norm(segments[:, 1] - segments[:, 0], axis=1)))
    for _ in range(corrections):
        phi.x.array[:] += (area_before - material_area(phi)) / perimeter


class LevelSetAdvector:
    """d phi/dt + u . grad phi = 0, Crank-Nicolson in time, SUPG-stabilised P1 in space.

    ``velocity`` is a vector Function or a UFL vector expression of Functions (the collapse
    solver passes ``solver.BedRowVelocity.velocity``); ``advance(dt)`` moves ``phi`` one step
    with the velocity it holds at that moment (the caller sets it, e.g. to the last solved
    velocity).
    """

    def __init__(self, phi: fem.Function, velocity: fem.Function):
        space = phi.function_space
        self.phi = phi
        self.phi_old = fem.Function(space)
        self.dt = fem.Constant(space.mesh, 1.0)
        trial = ufl.TrialFunction(space)
        test = ufl.TestFunction(space)
        u = velocity
        h = ufl.CellDiameter(space.mesh)
        speed = ufl.sqrt(ufl.dot(u, u) + 1e-12)
        tau = 1.0 / ufl.sqrt((2.0 / self.dt) ** 2 + (2.0 * speed / h) ** 2)
        weight = test + tau * ufl.dot(u, ufl.grad(test))
        a = (trial / self.dt + 0.5 * ufl.dot(u, ufl.grad(trial))) * weight * ufl.dx
        rhs = (self.phi_old / self.dt - 0.5 * ufl.dot(u, ufl.grad(self.phi_old))) * weight * ufl.dx
        self.problem = fem.petsc.LinearProblem(
            a, rhs, bcs=[], u=phi,
            petsc_options={"ksp_type": "gmres", "pc_type": "bjacobi", "ksp_rtol": 1e-10})

    def advance(self, dt: float) -> None:
        self.phi_old.x.array[:] = self.phi.x.array
        self.dt.value = dt
        self.problem.solve()
        self.phi.x.scatter_forward()
