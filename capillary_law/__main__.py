"""Calculator of the water forces at one saturation (paper Eqs 2-10).

    /usr/bin/python3 -m capillary_law --saturation 0.1 [--radius 0.5e-3] [--contact-angle 30]
                                      [--surface-tension 0.0728] [--json]
"""
from __future__ import annotations

import argparse
import json
import math
import sys

from base.saturation import S_CRIT

from .water_forces import WaterForces

ROWS = [  # key, label, unit, scale to the unit shown
    ("regime", "regime", "", None),
    ("phi_deg", "half filling angle phi", "deg", 1.0),
    ("meniscus_radius_m", "meniscus radius r (Eq. 2)", "mm", 1e3),
    ("bridge_volume_m3", "bridge volume V_W (Eq. 3)", "mm^3", 1e9),
    ("laplace_pressure_Pa", "Laplace pressure (Eq. 5)", "Pa", 1.0),
    ("pressure_force_N", "pressure term F_dP (Eq. 6)", "mN", 1e3),
    ("tension_force_N", "tension term F_S (Eq. 7)", "mN", 1e3),
    ("capillary_force_N", "capillary force F_cap (Eq. 8)", "mN", 1e3),
    ("rupture_distance_m", "rupture distance (Eq. 9)", "mm", 1e3),
    ("buoyancy_force_N", "buoyancy F_B (Eq. 10)", "mN", 1e3),
]


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        sys.stderr.write(f"capillary_law: error: {message}\n")
        raise SystemExit(2)


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def parse_args(argv):
    p = _Parser(prog="python3 -m capillary_law", description=__doc__.splitlines()[0])
    p.add_argument("--saturation", type=_number, required=True,
                   help="degree of saturation S as a fraction in [0, 1] (0.1 is 10 %%)")
    p.add_argument("--radius", type=_number, default=0.5e-3, help="grain radius R in m")
    p.add_argument("--contact-angle", type=_number, default=30.0,
                   help="water-grain contact angle theta in degrees, [0, 90)")
    p.add_argument("--surface-tension", type=_number, default=0.0728,
                   help="water-air surface tension in N/m")
    p.add_argument("--water-density", type=_number, default=1000.0, help="kg/m^3")
    p.add_argument("--gravity", type=_number, default=9.81, help="m/s^2")
    p.add_argument("--json", action="store_true", help="print one JSON object in SI units")
    return p.parse_args(argv)


def table(forces: WaterForces) -> str:
    d = forces.to_dict()
    lines = [f"saturation S = {100 * forces.saturation:.4g} %  (S_crit = {100 * S_CRIT:.3f} %)",
             f"grain radius R = {1e3 * forces.particle_radius_m:.4g} mm, contact angle = "
             f"{forces.contact_angle_deg:.4g} deg, surface tension = "
             f"{forces.surface_tension_N_m:.4g} N/m"]
    for key, label, unit, scale in ROWS:
        value = d[key]
        shown = value if scale is None else ("-" if value is None else f"{value * scale:.6g}")
        lines.append(f"  {label:<32s} {shown:>14s} {unit}")
    return "\n".join(lines)


def main(argv=None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        forces = WaterForces.at(args.saturation, args.radius, args.contact_angle,
                                args.surface_tension, args.water_density, args.gravity)
    except ValueError as err:
        sys.stderr.write(f"capillary_law: error: {err}\n")
        return 2
    print(json.dumps(forces.to_dict(), indent=2) if args.json else table(forces))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
