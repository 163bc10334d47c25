"""Calculator of the water forces at one saturation (paper Eqs 2-10).

    /usr/bin/python3 -m capillary_law --saturation 0.1 [--radius 0.5e-3] [--contact-angle 30]
                                      [--surface-tension 0.0728] [--water-density 1000]
                                      [--gravity 9.81] [--json]
"""
from __future__ import annotations

import argparse
import json
import sys

from base.cli import DefaultsHelpFormatter, OneLineParser, finite_number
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


class _Parser(OneLineParser):
    label = "capillary_law"


def _ranged(low: float, high: float | None = None, low_open: bool = False,
            high_open: bool = False, unit: str = ""):
    """An argparse type: a finite number in the range given, refused with a message naming it."""
    rule = (f"in {'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"
            if high is not None else f"{'>' if low_open else '>='} {low:g}")
    rule += f" {unit}" if unit else ""

    def parse(text: str) -> float:
        value = finite_number(text)
        if (value < low or (low_open and value == low)
                or (high is not None and (value > high or (high_open and value == high)))):
            raise argparse.ArgumentTypeError(f"{text} must be {rule}")
        return value
    return parse


def parse_args(argv):
    p = _Parser(prog="python3 -m capillary_law", formatter_class=DefaultsHelpFormatter,
                description=__doc__.splitlines()[0] + "\nSI units in --json; a bad value "
                "stops with one line naming it and exit status 2.")
    p.add_argument("--saturation", type=_ranged(0.0, 1.0), required=True, metavar="S",
                   help="degree of saturation S as a fraction in [0, 1] (0.1 is 10 %%; "
                        f"S >= S_crit = {S_CRIT:.5f} is saturated)")
    p.add_argument("--radius", type=_ranged(0.0, low_open=True, unit="m"), default=0.5e-3,
                   metavar="M", help="grain radius R in m, > 0")
    p.add_argument("--contact-angle", type=_ranged(0.0, 90.0, high_open=True, unit="deg"),
                   default=30.0, metavar="DEG",
                   help="water-grain contact angle theta in degrees, in [0, 90)")
    p.add_argument("--surface-tension", type=_ranged(0.0, low_open=True, unit="N/m"),
                   default=0.0728, metavar="N_M", help="water-air surface tension in N/m, > 0")
    p.add_argument("--water-density", type=_ranged(0.0, low_open=True, unit="kg/m^3"),
                   default=1000.0, metavar="KG_M3",
                   help="water density in kg/m^3, > 0 (buoyancy, Eq. 10)")
    p.add_argument("--gravity", type=_ranged(0.0, unit="m/s^2"), default=9.81, metavar="M_S2",
                   help="gravitational acceleration in m/s^2, >= 0 (buoyancy, Eq. 10)")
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
