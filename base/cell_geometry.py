"""Geometry of the wall-driven shear cell (paper Section 4.1.1, Fig. 9, Table 2). Pure, no YADE.

Grains of diameter d sit on a simple cubic lattice of ``n_x * n_y * n_z`` sites with spacing d
(Fig. 1). x is the shear direction, y the wall-normal direction, z the neutral direction; x and z
are periodic. Below the specimen a rough bottom wall, above it a rough top wall, each one lattice
layer of ``n_x * n_z`` grains of the same kind (the paper's "walls made of the same particles").
The lattice puts the wall layers' centres one spacing below the first and above the last
specimen layer, so the specimen height is ``L_y = n_y d`` between the walls' grain surfaces.

Table 2 counts only specimen grains: case 2 is 50 x 25 x 1 = 1250 grains in L_x = 50 mm,
L_y = 25 mm; the cell is one grain thick along z (n_z = 1) and stresses are forces over
``L_x * L_z`` with ``L_z = n_z d``. Any ``n_z > 1`` gives a true 3D cell.
"""
from __future__ import annotations

from dataclasses import dataclass

TABLE2_CASES = {1: (25, 12), 2: (50, 25), 3: (100, 50)}
"""Table 2: case -> (n_x, n_y), with L_x = n_x d and L_y = n_y d (d = 1 mm: 25 x 12 mm, ...)."""

HEADROOM_LAYERS = 12
"""Empty lattice layers above the top wall: y is periodic in YADE, this keeps its image away."""


@dataclass(frozen=True)
class CellGeometry:
    n_x: int
    n_y: int
    n_z: int
    diameter: float

    def __post_init__(self):
        for name in ("n_x", "n_y", "n_z"):
            value = getattr(self, name)
            if not (isinstance(value, int) and value >= 1):
                raise ValueError(f"{name} = {value!r} must be a whole number >= 1")
        if self.n_y < 3:
            raise ValueError(f"n_y = {self.n_y} must be >= 3 for a velocity profile")
        if not self.diameter > 0:
            raise ValueError(f"grain diameter {self.diameter!r} must be > 0")

    @classmethod
    def table2(cls, case: int, n_z: int, diameter: float) -> "CellGeometry":
        if case not in TABLE2_CASES:
            raise ValueError(f"case {case!r} is not a Table 2 case (1, 2 or 3)")
        n_x, n_y = TABLE2_CASES[case]
        return cls(n_x, n_y, n_z, diameter)

    @property
    def n_particles(self) -> int:
        """Specimen grains (Table 2's count), walls excluded."""
        return self.n_x * self.n_y * self.n_z

    @property
    def n_wall_grains(self) -> int:
        """Grains of one wall."""
        return self.n_x * self.n_z

    @property
    def length_x(self) -> float:
        return self.n_x * self.diameter

    @property
    def height_y(self) -> float:
        """Nominal specimen height L_y between the walls (gamma_dot = V / L_y)."""
        return self.n_y * self.diameter

    @property
    def width_z(self) -> float:
        return self.n_z * self.diameter

    @property
    def wall_area(self) -> float:
        return self.length_x * self.width_z

    @property
    def cell_size(self) -> tuple[float, float, float]:
        """Periodic cell: exact periods along x and z; along y the walls plus headroom."""
        return (self.length_x, (self.n_y + 2 + HEADROOM_LAYERS) * self.diameter, self.width_z)

    def _site(self, i: int, layer: int, k: int) -> tuple[float, float, float]:
        d = self.diameter
        return ((i + 0.5) * d, (layer + 0.5) * d, (k + 0.5) * d)

    def specimen_sites(self) -> list[tuple[float, float, float]]:
        return [self._site(i, j + 1, k) for j in range(self.n_y) for i in range(self.n_x)
                for k in range(self.n_z)]

    def bottom_wall_sites(self) -> list[tuple[float, float, float]]:
        return [self._site(i, 0, k) for i in range(self.n_x) for k in range(self.n_z)]

    def top_wall_sites(self) -> list[tuple[float, float, float]]:
        return [self._site(i, self.n_y + 1, k) for i in range(self.n_x) for k in range(self.n_z)]

    def wall_gap_to_height(self, centre_gap: float) -> float:
        """Specimen height between the walls' grain surfaces for a distance of wall-layer centres."""
        return centre_gap - self.diameter
