"""Fig. 6: saturation of the cubic cell against the half filling angle (Eq. 4), zones E to I.

The paper's panel is S(phi) for theta = 30 deg. A second panel, beyond the paper, shows what the
DEM receives at each pendular saturation: the capillary force (Eq. 8) and the rupture distance
(Eq. 9). Writes ``figures/fig6.png``, ``figures/fig6.pdf`` and ``results/fig6.csv``.

    /usr/bin/python3 -m postprocess.fig6 [--material table1_sand] [--points 91] [--out-dir .]
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from base import saturation
from base.figures import save_figure
from base.materials import GrainMaterial
from base.provenance import ROOT, write_with_provenance
from capillary_law import bridge


def fig6_table(material: GrainMaterial, points: int) -> pd.DataFrame:
    R, psi = material.particle_radius_m, material.surface_tension_N_m
    theta = math.radians(material.contact_angle_deg)
    rows = []
    for phi_deg in np.linspace(0.0, 45.0, points):
        phi = math.radians(phi_deg)
        rows.append({"phi_deg": phi_deg, "saturation": saturation.saturation(phi),
                     "bridge_volume_m3": saturation.bridge_volume(phi, R),
                     "capillary_force_N": bridge.capillary_force(phi, R, theta, psi),
                     "rupture_distance_m": bridge.rupture_distance(phi, R, theta)})
    return pd.DataFrame(rows)


def plot(table: pd.DataFrame, material: GrainMaterial, stem) -> None:
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    left.plot(table.phi_deg, 100 * table.saturation, "k-")
    left.axhline(100 * saturation.S_CRIT, color="0.5", ls="--", lw=0.8)
    left.annotate(f"S_crit = {100 * saturation.S_CRIT:.2f} % (zone D; paper: 34.2 %)",
                  (2, 100 * saturation.S_CRIT + 1))
    left.set(xlabel="half filling angle phi (deg)", ylabel="saturation S (%)", xlim=(0, 45),
             ylim=(0, 40), title=f"Eq. 4, theta = {material.contact_angle_deg:g} deg (zones E-I)")
    wet = table[table.saturation > 0]
    right.plot(100 * wet.saturation, 1e3 * wet.capillary_force_N, "b-", label="F_cap (Eq. 8)")
    right.set(xlabel="saturation S (%)", ylabel="capillary force (mN)", xlim=(0, 35))
    twin = right.twinx()
    twin.plot(100 * wet.saturation, 1e3 * wet.rupture_distance_m, "r--",
              label="rupture distance (Eq. 9)")
    twin.set_ylabel("rupture distance (mm)")
    right.set_title(f"R = {1e3 * material.particle_radius_m:g} mm, "
                    f"psi = {material.surface_tension_N_m:g} N/m")
    handles = right.get_legend_handles_labels()[0] + twin.get_legend_handles_labels()[0]
    right.legend(handles, [h.get_label() for h in handles], loc="center right")
    save_figure(fig, stem)


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--material", default="table1_sand")
    p.add_argument("--points", type=int, default=91)
    p.add_argument("--out-dir", type=Path, default=ROOT,
                   help="write figures/ and results/ under this folder (default: the project)")
    args = p.parse_args(argv)
    material = GrainMaterial.load(args.material)
    table = fig6_table(material, args.points)
    plot(table, material, args.out_dir / "figures" / "fig6")
    write_with_provenance(table, args.out_dir / "results" / "fig6.csv",
                          {"material": args.material, "points": args.points,
                           "contact_angle_deg": material.contact_angle_deg})
    print(f"fig6: {args.out_dir}/figures/fig6.png and .pdf, {args.out_dir}/results/fig6.csv "
          f"(S_crit = {100 * saturation.S_CRIT:.3f} %)")


if __name__ == "__main__":
    main()
