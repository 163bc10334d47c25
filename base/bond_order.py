"""Bond-orientational order of a packing of equal spheres: is a specimen crystallised?

Pure (numpy, scipy), no YADE. The neighbours of a grain are the grains whose centres lie closer
than ``NEIGHBOUR_CUTOFF_D`` grain diameters (minimum image along the periodic axes). With
Y_6m the spherical harmonics of the bond directions r_ij (Steinhardt, Nelson & Ronchetti 1983):

* local q6(i) = sqrt(4 pi / 13 sum_m |q_6m(i)|^2), q_6m(i) = (1 / N_b(i)) sum_j Y_6m(r_ij): the
  symmetry of one grain's shell, 0.575 in a face-centred cubic crystal, 0.485 hexagonal close
  packed, 0.354 simple cubic, about 0.35-0.40 in a random dense packing;
* global Q6, the same with the q_6m summed over every bond of the packing: about zero when the
  grains' shells point every way (1 / sqrt(bonds) for random directions), near the crystal's
  q6 when they share one orientation;
* crystal-like grains (ten Wolde, Ruiz-Montero & Frenkel 1996): a bond is solid when the
  normalised q_6 vectors of its two grains have Re(q6(i) . q6(j)*) above ``SOLID_BOND_PRODUCT``
  (0.7), a grain crystal-like with at least ``SOLID_BONDS`` (7) solid bonds; their fraction is
  about 1 in a close-packed crystal and a few per cent in a random packing. A grain with fewer
  neighbours than that (a simple cubic one, a grain on a free surface) cannot count.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree
from scipy.special import sph_harm

DEGREE = 6
NEIGHBOUR_CUTOFF_D = 1.2
"""Neighbour distance in grain diameters: the contacts and the first shell's near neighbours, not
the second shell (sqrt(2) d in the close-packed crystals and in the simple cubic one)."""
SOLID_BOND_PRODUCT = 0.7
SOLID_BONDS = 7


def shortest_period(diameter: float) -> float:
    """The shortest periodic length the neighbour search takes: two cutoffs (below it a grain
    would meet its own image)."""
    return 2 * NEIGHBOUR_CUTOFF_D * diameter


def neighbour_bonds(positions: np.ndarray, diameter: float,
                    periods: tuple[float | None, float | None, float | None]
                    ) -> tuple[np.ndarray, np.ndarray]:
    """The pairs (i, j) and bond vectors r_j - r_i of the centres closer than
    ``NEIGHBOUR_CUTOFF_D`` d; ``periods`` the box length along each axis, None where the axis is
    not periodic. A periodic length below ``shortest_period`` is refused."""
    cutoff = NEIGHBOUR_CUTOFF_D * diameter
    pos = np.array(positions, dtype=float)
    span = np.ptp(pos, axis=0) + 4 * cutoff
    box = np.array([span[k] if L is None else L for k, L in enumerate(periods)])
    for k, L in enumerate(periods):
        if L is not None and L < shortest_period(diameter):
            raise ValueError(f"periodic length {L!r} along axis {k} is below twice the neighbour "
                             f"cutoff {shortest_period(diameter)!r}")
        if L is None:  # not periodic: a box wide enough that no pair wraps
            pos[:, k] -= pos[:, k].min() - 2 * cutoff
    pos %= box
    pairs = cKDTree(pos, boxsize=box).query_pairs(cutoff, output_type="ndarray")
    vectors = pos[pairs[:, 1]] - pos[pairs[:, 0]]
    vectors -= box * np.round(vectors / box)
    return pairs, vectors


def bond_order(positions: np.ndarray, diameter: float,
               periods: tuple[float | None, float | None, float | None]) -> dict:
    """Mean local q6, global Q6 and the fraction of crystal-like grains (module docstring) of
    the grains at ``positions`` (n x 3), over the grains with at least one neighbour."""
    pairs, vectors = neighbour_bonds(positions, diameter, periods)
    n = len(positions)
    r = np.linalg.norm(vectors, axis=1)
    polar = np.arccos(np.clip(vectors[:, 2] / r, -1.0, 1.0))
    azimuth = np.arctan2(vectors[:, 1], vectors[:, 0])
    # Y_6m(-r) = Y_6m(r) (even degree): a bond adds the same harmonics to both its grains
    harmonics = np.stack([sph_harm(m, DEGREE, azimuth, polar)
                          for m in range(-DEGREE, DEGREE + 1)], axis=1)
    sums, bonds = np.zeros((n, 2 * DEGREE + 1), complex), np.zeros(n)
    for end in (0, 1):
        np.add.at(sums, pairs[:, end], harmonics)
        np.add.at(bonds, pairs[:, end], 1.0)
    has = bonds > 0
    norm = 4 * np.pi / (2 * DEGREE + 1)
    local = np.sqrt(norm * (np.abs(sums[has] / bonds[has, None]) ** 2).sum(axis=1))
    total = sums[has].sum(axis=0) / bonds[has].sum()
    unit = np.zeros_like(sums)
    unit[has] = sums[has] / np.linalg.norm(sums[has], axis=1)[:, None]
    product = np.real((unit[pairs[:, 0]] * np.conj(unit[pairs[:, 1]])).sum(axis=1))
    solid = np.zeros(n)
    for end in (0, 1):
        np.add.at(solid, pairs[product > SOLID_BOND_PRODUCT, end], 1.0)
    return {"bond_order_q6": float(local.mean()),
            "global_bond_order_Q6": float(np.sqrt(norm * (np.abs(total) ** 2).sum())),
            "crystal_fraction": float(np.mean(solid[has] >= SOLID_BONDS)),
            "neighbours_per_grain": float(bonds[has].mean())}
