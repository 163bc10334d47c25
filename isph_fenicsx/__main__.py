"""Command line of the collapse solver: ``/usr/bin/python3 -m isph_fenicsx <command> ...``.

Commands:
  run        one collapse: --case fig15|fig17, --rheology PRESET, --slip-length, --cells-per-metre,
             --t-end, --saturation (fig17 with a non-paper rheology), --id; outputs in
             runs/collapse/<id>/
  sim-fig15  the Fig. 15 run, writes results/fig15.csv, fig15_surfaces.csv, provenance
  sim-fig17  the five Fig. 17 runs, writes results/fig17.csv, fig17_surfaces.csv, provenance
  plot-fig15, plot-fig17   figures from the committed results (seconds)
  demo       a coarse, short Fig. 15 collapse end to end (about a minute)

Bad input (unknown preset, slip length <= 0, a column outside the domain, ...) stops with a
one-line message naming the value and exit status 2, before any mesh is built.
"""
from __future__ import annotations

import argparse
import sys

from base.materials import MaterialError

from . import campaign, cases, plotting
from .geometry import GeometryError
from .rheology import Regularisation, RheologyError
from .solver import ConfigError

FIG15_RESOLUTION = 250.0   # cells per metre used for the committed Fig. 15 (h = 4 mm)
FIG17_RESOLUTION = 200.0   # cells per metre used for the committed Fig. 17 (h = 5 mm)


def _positive(text: str) -> float:
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"{text} must be > 0")
    return value


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python3 -m isph_fenicsx", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="one collapse")
    run.add_argument("--case", choices=("fig15", "fig17"), default="fig15")
    run.add_argument("--rheology", default=None,
                     help="paper-dry, paper-S10/S20/S30, paper-saturated, file:<path>, mu-i:<mu_s>,<mu_2>,<I0>")
    run.add_argument("--slip-length", type=float, default=cases.SLIP_LENGTH, help="m")
    run.add_argument("--cells-per-metre", type=float, default=FIG15_RESOLUTION)
    run.add_argument("--t-end", type=float, default=None, help="s")
    run.add_argument("--saturation", type=float, default=None,
                     help="fig17 only: saturation for Eq. (26) when the rheology is not a paper preset")
    run.add_argument("--id", default=None, help="run folder name under runs/collapse/")
    run.add_argument("--stop-speed", type=float, default=None,
                     help="m/s: stop when the granular mass is slower (fig17 default "
                          f"{cases.FIG17_STOP_SPEED}; 0 runs to --t-end)")
    _add_regularisation(run)
    for name, res in (("sim-fig15", FIG15_RESOLUTION), ("sim-fig17", FIG17_RESOLUTION)):
        cmd = sub.add_parser(name)
        cmd.add_argument("--cells-per-metre", type=_positive, default=res)
        cmd.add_argument("--t-end", type=_positive, default=None, help="s (fig17: maximum time)")
        cmd.add_argument("--tag", default="", help="suffix of the result files (e.g. _n150)")
        cmd.add_argument("--slip-length", type=float, default=cases.SLIP_LENGTH, help="m")
        _add_regularisation(cmd)
    sub.choices["sim-fig15"].add_argument("--grain-diameter", type=_positive, default=None,
                                          help="m, d in I of Eq. (24) (default: rods' mean)")
    sub.choices["sim-fig15"].add_argument("--rheology", default="paper-dry")
    sub.choices["sim-fig17"].add_argument("--cases", default=",".join(cases.FIG17_CASES),
                                          help="comma-separated subset of the Fig. 17 cases")
    for name in ("plot-fig15", "plot-fig17"):
        sub.add_parser(name).add_argument("--tag", default="")
    sub.add_parser("demo")
    return parser


def _add_regularisation(cmd) -> None:
    defaults = Regularisation()
    cmd.add_argument("--mu-max", type=float, default=defaults.mu_max, help="Pa s, viscosity cap")
    cmd.add_argument("--inertia-min", type=float, default=defaults.inertia_min,
                     help="floor on I (0: off)")
    cmd.add_argument("--gamma-dot-min", type=float, default=defaults.gamma_dot_min, help="1/s")
    cmd.add_argument("--p-min", type=float, default=defaults.p_min, help="Pa")


def _regularisation(args) -> Regularisation:
    return Regularisation(gamma_dot_min=args.gamma_dot_min, p_min=args.p_min,
                          mu_max=args.mu_max, inertia_min=args.inertia_min)


def _run(args) -> None:
    if args.case == "fig15":
        config = cases.fig15_config(args.cells_per_metre, args.t_end or cases.FIG15_T_END,
                                    args.rheology or "paper-dry", args.slip_length,
                                    regularisation=_regularisation(args))
    else:
        config = cases.fig17_config(args.rheology or "paper-dry", args.cells_per_metre,
                                    args.t_end or cases.FIG17_T_MAX, args.slip_length,
                                    saturation=args.saturation, regularisation=_regularisation(args))
    if args.stop_speed is not None:
        config.stop_speed = args.stop_speed
    config.validate()
    campaign.run_config(config, args.id or f"{args.case}_{config.rheology.name.replace(':', '_').replace('/', '_')}")


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "run":
            _run(args)
        elif args.command == "sim-fig15":
            campaign.sim_fig15(args.cells_per_metre, args.t_end or cases.FIG15_T_END, args.tag,
                               rheology=args.rheology, slip_length=args.slip_length,
                               regularisation=_regularisation(args), grain_diameter_m=args.grain_diameter)
            print("\n".join(map(str, plotting.plot_fig15(tag=args.tag))))
        elif args.command == "sim-fig17":
            campaign.sim_fig17(args.cells_per_metre, args.t_end or cases.FIG17_T_MAX,
                               case_names=args.cases.split(","), tag=args.tag,
                               slip_length=args.slip_length, regularisation=_regularisation(args))
            print("\n".join(map(str, plotting.plot_fig17(tag=args.tag))))
        elif args.command == "plot-fig15":
            paths = plotting.plot_fig15(tag=args.tag) + plotting.plot_fig15_variants()
            print("\n".join(map(str, paths)))
        elif args.command == "plot-fig17":
            print("\n".join(map(str, plotting.plot_fig17(tag=args.tag))))
        elif args.command == "demo":
            config = cases.fig15_config(cells_per_metre=100.0, t_end=0.1)
            campaign.run_config(config, "demo")
    except (ConfigError, RheologyError, GeometryError, MaterialError, FileNotFoundError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
