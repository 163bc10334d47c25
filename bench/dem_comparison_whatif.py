"""The continuum beside one DEM collapse, finished or still running, with the law changed: a
what-if, not a result (the comparison of results/ runs the law as fitted, on finished runs).
Builds the column the comparison would (``dem_comparison.continuum_config``) from the run's
folder, runs it to the DEM's last output into runs/collapse/whatif_<run id>_<variant>/
and prints, every tenth DEM output and at the end, the DEM's runout beside the continuum's
(own fronts). ``--cohesion`` replaces the law's cohesion (e.g. the cohesion the periodic cell
measured at a lower stress); ``--tensile-strength`` gives it a tensile strength (``rheology.
Regularisation.tensile_strength``: the cohesion lost in tension; ``apex`` or ``rumpf`` as
``dem_comparison.tensile_strength`` says). For a finished run, ``make collapse-dem-law-scan``
(``sim-dem-law-scan``) makes the same runs and keeps their table.

For a run still going, the packing at release phi0, which a finished run's summary gives, is
read from the run's first free-surface output: its bins' thickness is count V / (phi0 W dx)
(``collapse_measure.free_surface``), so phi0 = count V / (thickness W dx) in every bin that holds
grains.

    PYTHONPATH=. OMP_NUM_THREADS=1 /usr/bin/python3 bench/dem_comparison_whatif.py \
        runs/collapse_dem/a2_S0.2_L40d_W4d_seed1_plugin --tensile-strength apex
"""
import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from base.cli import finite_number  # noqa: E402
from isph_fenicsx import campaign, dem_comparison  # noqa: E402


def release_packing(run_dir: Path, radius: float, width: float) -> float:
    """phi0 from the first free-surface output (module docstring); it must be one number."""
    surface = pd.read_csv(run_dir / "free_surface.csv")
    first = surface[(surface.step == surface.step.min()) & (surface.grains > 0)]
    dx = float(np.diff(np.sort(surface.x_m.unique()))[0])
    phi = first.grains * (4.0 / 3.0 * math.pi * radius ** 3) / (first.thickness_m * width * dx)
    if not np.allclose(phi, phi.iloc[0], rtol=1e-9):
        raise SystemExit(f"{run_dir}: the release profile gives no single packing fraction")
    return float(phi.iloc[0])


def unfinished_dem(run_dir: Path) -> dem_comparison.DemCollapse:
    params = json.loads((run_dir / "params.json").read_text())
    material = params["material_values"]
    if params["front_angle_deg"] != 90.0:
        raise SystemExit(f"{run_dir}: a trapezoid (only rectangles are handled here)")
    d = 2.0 * material["particle_radius_m"]
    L0 = params["column_length_d"] * d
    series = pd.read_csv(run_dir / "timeseries.csv")
    return dem_comparison.DemCollapse(
        run_id=run_dir.name, aspect_ratio=params["aspect_ratio"],
        saturation=params["saturation"], column_length_m=L0,
        column_height_m=params["aspect_ratio"] * L0, crest_length_m=L0,
        packing_fraction=release_packing(run_dir, d / 2, params["width_d"] * d),
        grain_diameter_m=d, grain_density_kg_m3=material["particle_density_kg_m3"],
        water_density_kg_m3=material["water_density_kg_m3"],
        gravity_m_s2=material["gravity_m_s2"], bed_end_m=params["bed_end_m"],
        time_scale_s=params["time_scale_s"], final_time_s=float(series.time_s.iloc[-1]),
        runout=float(series.runout.iloc[-1]), height_ratio=float(series.height_ratio.iloc[-1]),
        at_rest=False, wet_law=params["wet_law"], column=(),
        **dem_comparison._profiles(run_dir))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dem_run", type=Path)
    p.add_argument("--cohesion", type=finite_number, metavar="PA",
                   help="this cohesion in place of the law's (its mu(I) and regularisation kept)")
    p.add_argument("--tensile-strength", metavar="PA",
                   help="the law's tensile strength in Pa, 'apex' (c / mu_s) or 'rumpf' (c / k), "
                        "c the --cohesion given")
    args = p.parse_args(argv)
    finished = (args.dem_run / "summary.json").is_file()
    dem = dem_comparison.DemCollapse.read(args.dem_run) if finished else unfinished_dem(args.dem_run)
    config = dem_comparison.continuum_config(dem)
    sigma_t = None
    if args.cohesion is not None:
        config = dem_comparison.law_variant(config, cohesion=args.cohesion)
    if args.tensile_strength is not None:  # apex, rumpf: of the cohesion given
        sigma_t = dem_comparison.tensile_strength(args.tensile_strength, config,
                                                  Path(dem_comparison.LAW_FILE))
        config = dem_comparison.law_variant(config, tensile_strength=sigma_t)
    run_id = f"whatif_{dem.run_id}_{dem_comparison.variant_slug(args.cohesion, sigma_t)}"
    config.validate()
    record = campaign.run_config(config, run_id)
    L0, tau = dem.column_length_m, dem.time_scale_s
    continuum = pd.DataFrame(record["series"])
    series = pd.read_csv(args.dem_run / "timeseries.csv")
    print(f"law {config.rheology.name}, phi0 {dem.packing_fraction:.4f}, cohesion number "
          f"{dem_comparison.cohesion_number(config, dem.column_height_m):.3f}, standing face "
          f"heights {dem_comparison.standing_face_heights(config)} m, H0 {dem.column_height_m} m")
    print("t/tau,dem_runout,continuum_runout")
    shown = series.iloc[sorted({*range(0, len(series), 10), len(series) - 1})]
    for t, runout in zip(shown.time_s, shown.runout):
        at = continuum.iloc[(continuum.time_s - t).abs().argmin()]
        print(f"{t / tau:.2f},{runout:.4f},{(at.front_m - L0) / L0:.4f}")


if __name__ == "__main__":
    main()
