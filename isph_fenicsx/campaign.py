"""Simulation campaigns behind Figs 15 and 17 and the DEM comparison: run the cases, write
results/*.csv with provenance.

Definitions used in the tables:

* front_m: largest x reached by the free surface (the toe); the column's back face is at x = 0.
* runout_m: front_m minus the initial toe position (0.20 m for both shapes), the distance
  travelled by the front (the paper's X_infinity at the end of the run).
* collapsed_area_m2 (Fig. 17): area of material outside the initial shape at the end,
  int max(h_final(x) - h_initial(x), 0) dx, with h the free-surface height above the bed.
* final_time_s: time at which the largest speed in the granular cells fell below
  ``cases.FIG17_STOP_SPEED`` (after 0.1 s), or the maximum time if it never did.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from mpi4py import MPI

from base.provenance import require
from base.runout import COMMON_FRONT_THICKNESS_D, is_dry_rectangle

from . import cases, dem_comparison, runout_law
from .rheology import read_cohesion_curve
from .records import (REPO, SEGMENT_COLUMNS, read_csv, read_run_folder, segment_rows,
                      write_result, write_run_folder)
from .solver import CollapseConfig, CollapseSolver, Snapshot, surface_height

RESULTS = REPO / "results"
RUNS = REPO / "runs" / "collapse"
FIG15_COLUMNS = ["time_s", "front_m", "runout_m", "runout_exp_m", "max_height_m", "area_m2",
                 "picard_iterations"]
FIG17_COLUMNS = ["case", "saturation", "bulk_density_kg_m3", "runout_m", "front_m",
                 "collapsed_area_m2", "final_time_s", "stopped_by", "max_height_m", "area_m2",
                 "area_change_percent", "picard_unconverged_steps", "wall_time_s"]


def run_config(config: CollapseConfig, run_id: str, reuse: bool = False, prepare=None) -> dict:
    """Run one collapse with its outputs in runs/collapse/<run_id>/; returns the run record.
    ``reuse``: if that folder holds this configuration's run by the present sources
    (``reused_record``; serial processes only), its record is read back and nothing runs.
    ``prepare(folder)``, if given, is called before a run (the command line empties the
    folder it claimed)."""
    out_dir = RUNS / run_id
    record = reused_record(out_dir, config) if reuse and MPI.COMM_WORLD.size == 1 else None
    if record is not None:
        print(f"run {run_id}: reused from {out_dir} (same parameters and sources; "
              f"wall {record['wall_time_s']:.1f} s when it ran)", flush=True)
        return record
    if prepare is not None:
        prepare(out_dir)
    if MPI.COMM_WORLD.rank == 0:
        out_dir.mkdir(parents=True, exist_ok=True)
    config.out_dir = str(out_dir)
    record = CollapseSolver(config).run()
    if MPI.COMM_WORLD.rank == 0:
        write_run_folder(out_dir, record, config.describe())
        print(f"run {run_id}: {record['steps']} steps, t = {record['final_time_s']:.3f} s, "
              f"wall {record['wall_time_s']:.1f} s; outputs in {out_dir}", flush=True)
    return record


def reused_record(out_dir: Path, config: CollapseConfig) -> dict | None:
    """The record of ``CollapseSolver(config).run()`` read back from ``out_dir``
    (``read_run_folder``) with its ``final`` surface and no output ``snapshots``, or None."""
    folder = read_run_folder(out_dir, config.describe())
    if folder is None:
        return None
    final = Snapshot(folder["final_time_s"], folder.pop("final_segments"),
                     folder["final_front_m"], folder["final_area_m2"])
    return {**folder, "final": final, "reused": True}


def max_height(segments: np.ndarray) -> float:
    return float(segments[:, :, 1].max()) if len(segments) else 0.0


def sim_fig15(cells_per_metre: float, t_end: float = cases.FIG15_T_END, tag: str = "",
              **options) -> dict:
    """Dry column of Fig. 15; writes results/fig15<tag>.csv, _surfaces.csv and provenance.
    ``options`` go to ``cases.fig15_config`` (rheology, slip_length, regularisation, ...)."""
    config = cases.fig15_config(cells_per_metre, t_end, **options)
    record = run_config(config, f"fig15{tag}_n{int(cells_per_metre)}")
    if MPI.COMM_WORLD.rank != 0:
        return record
    toe = config.shape.toe
    rows = [{"time_s": 0.0, "front_m": toe, "runout_m": 0.0, "max_height_m": config.shape.height,
             "area_m2": record["initial_area_m2"], "picard_iterations": 0}]
    # the surfaces give the height at the output times; the series gives front and area per step
    for row in record["series"]:
        rows.append({**row, "runout_m": row["front_m"] - toe})
    heights = {round(s.time, 6): max_height(s.segments) for s in record["snapshots"]}
    for row in rows:
        row["max_height_m"] = heights.get(round(row["time_s"], 6), row.get("max_height_m"))
    surf = []
    for snap in record["snapshots"]:
        surf += segment_rows(snap.segments, time_s=round(snap.time, 6))
    extra = dict(steps=record["steps"], mesh_cells=record["mesh_cells"],
                 mpi_ranks=record["mpi_ranks"],
                 picard_unconverged_steps=record["picard_unconverged_steps"],
                 runout_exp_m="no measured runout-time series of Nguyen et al. (2017) was "
                              "available; see isph_fenicsx/README.md, Experimental data")
    for name, table, columns in ((f"fig15{tag}", rows, FIG15_COLUMNS),
                                 (f"fig15{tag}_surfaces", surf, ["time_s", *SEGMENT_COLUMNS])):
        write_result(RESULTS / f"{name}.csv", table, columns, config.describe(),
                     record["wall_time_s"], **extra)
    return record


def collapsed_area(config: CollapseConfig, segments: np.ndarray, samples: int = 4001) -> float:
    """int max(h_final - h_initial, 0) dx over the domain length (m^2)."""
    x = np.linspace(0.0, config.domain.length, samples)
    excess = np.maximum(surface_height(segments, x) - config.shape.surface_height(x), 0.0)
    return float(np.trapz(excess, x))


def sim_fig17(cells_per_metre: float, t_max: float = cases.FIG17_T_MAX,
              case_names=cases.FIG17_CASES, tag: str = "", **options) -> list[dict]:
    """Trapezoid of Fig. 17 for every case; writes results/fig17<tag>.csv and _surfaces.csv.
    ``options`` go to ``cases.fig17_config`` (slip_length, regularisation)."""
    rows, surf, params, wall = [], [], {}, 0.0
    for case in case_names:
        config = cases.fig17_config(case, cells_per_metre, t_max, **options)
        record = run_config(config, f"fig17{tag}_{case}_n{int(cells_per_metre)}")
        final = record["final"]
        wall += record["wall_time_s"]
        params[case] = config.describe()
        rows.append({"case": case, "saturation": config.extra["saturation"],
                     "bulk_density_kg_m3": round(config.granular_density, 3),
                     "runout_m": final.front - config.shape.toe, "front_m": final.front,
                     "collapsed_area_m2": collapsed_area(config, final.segments),
                     "final_time_s": record["final_time_s"], "stopped_by": record["stopped_by"],
                     "max_height_m": max_height(final.segments), "area_m2": final.area,
                     "area_change_percent": 100 * (final.area / record["initial_area_m2"] - 1),
                     "picard_unconverged_steps": record["picard_unconverged_steps"],
                     "wall_time_s": round(record["wall_time_s"], 1)})
        surf += segment_rows(final.segments, case=case, time_s=round(final.time, 6))
    if MPI.COMM_WORLD.rank == 0:
        for name, table, columns in ((f"fig17{tag}", rows, FIG17_COLUMNS),
                                     (f"fig17{tag}_surfaces", surf,
                                      ["case", "time_s", *SEGMENT_COLUMNS])):
            write_result(RESULTS / f"{name}.csv", table, columns, params, wall)
    return rows


DEM_RUNS = REPO / "runs" / "collapse_dem"
DEM_COLUMNS = ["run_id", "aspect_ratio", "saturation", "dem_wet_law", "column_length_m",
               "crest_length_m", "column_height_m", "grain_diameter_m",
               "packing_fraction", "bulk_density_kg_m3", "cohesion_Pa", "cohesion_number",
               "standing_face_height_low_m", "standing_face_height_high_m",
               "time_tau", "dem_at_rest", "dem_runout", "continuum_runout", "continuum_over_dem",
               *(f"{side}_h{n}d" for n in COMMON_FRONT_THICKNESS_D
                 for side in ("dem_runout", "continuum_runout", "continuum_over_dem")),
               "dem_height_ratio", "continuum_height_ratio", "dem_collapsed_area_m2",
               "continuum_collapsed_area_m2", "continuum_area_change_percent",
               "continuum_stopped_by", "cells_per_metre", "continuum_wall_time_s"]
LAW_SCAN_COLUMNS = ["run_id", "variant", "column_height_m", "cohesion_Pa",
                    "tensile_strength_Pa", "cohesion_curve_Pa", "cohesion_number", "standing_face_height_low_m",
                    "standing_face_height_high_m", "time_tau",
                    "dem_runout", "continuum_runout", "continuum_over_dem", "dem_height_ratio",
                    "continuum_height_ratio", "continuum_stopped_by", "cells_per_metre",
                    "continuum_wall_time_s"]
"""results/collapse_dem_law_scan*.csv: the comparison's columns for one DEM column and each
variant of the continuum's law (``tensile_strength_Pa`` empty: the cohesion kept in tension;
``cohesion_curve_Pa``, ``p:c`` pairs in Pa, empty: the constant ``cohesion_Pa``)."""
CURVE_BLANK_COLUMNS = ("cohesion_Pa", "cohesion_number", "standing_face_height_low_m",
                       "standing_face_height_high_m")
"""The law-scan columns of one constant cohesion, empty in a cohesion curve's row."""
DEM_SERIES_COLUMNS = ["run_id", "source", "time_tau", "runout"]
DEM_PROFILE_COLUMNS = ["run_id", "source", "time_tau", "x_m", "h_m"]


def dem_comparison_cases(dem_runs: Path = DEM_RUNS, law_file: Path = REPO / dem_comparison.LAW_FILE,
                         cells_per_height: int | None = None) -> list[tuple]:
    """(folder, DemCollapse, CollapseConfig) of every finished DEM collapse under ``dem_runs``,
    each configuration validated (the comparison's mesh, or ``cells_per_height`` cells over H0);
    nothing runs."""
    folders = sorted(path.parent for path in Path(dem_runs).glob("*/summary.json"))
    if not folders:
        raise dem_comparison.DemRunError(f"no finished DEM collapse in {dem_runs} "
                                         "(make sim-collapse-dem)")
    out, columns = [], {}
    for folder in folders:
        dem = dem_comparison.DemCollapse.read(folder)
        if dem.column in columns:
            raise dem_comparison.DemRunError(
                f"{columns[dem.column]} and {folder.name} are runs of one column (their "
                f"wet_law aside): keep one of them in {dem_runs}")
        columns[dem.column] = folder.name
        config = dem_comparison.continuum_config(dem, law_file, cells_per_height)
        config.validate()
        out.append((folder, dem, config))
    return out


def _beside_dem(dem: dem_comparison.DemCollapse, config: CollapseConfig, run_id: str,
                reuse: bool) -> tuple[dict, dict]:
    """The continuum run of ``config`` in runs/collapse/<run_id>/ (``run_config``) and its row
    of the comparison beside ``dem`` (``dem_comparison.comparison_row``)."""
    record = run_config(config, run_id, reuse)
    final = record["final"].segments
    return record, dem_comparison.comparison_row(dem, config, record, max_height(final),
                                                 collapsed_area(config, final))


def sim_dem_comparison(comparison_cases: list[tuple], law_file: Path, dem_runs: Path,
                       results: Path = RESULTS, reuse: bool = True) -> list[dict]:
    """Each DEM collapse of ``dem_comparison_cases`` beside its continuum run (``dem_comparison``);
    writes results/collapse_dem_vs_continuum.csv, _series.csv and _profiles.csv (the final free
    surfaces h(x), the continuum's at the DEM's bin centres). ``reuse``: a continuum run already
    made with the same configuration and sources is read back (``run_config``); the provenance
    names those runs, and ``wall_time_s`` is the runs' own wall time, reused ones included."""
    rows, series, profiles, params, wall, reused = [], [], [], {}, 0.0, []
    for folder, dem, config in comparison_cases:
        record, row = _beside_dem(dem, config, f"dem_{dem.run_id}", reuse)
        if record.get("reused"):
            reused.append(dem.run_id)
        wall += record["wall_time_s"]
        params[dem.run_id] = config.describe()
        rows.append(row)
        final = record["final"].segments
        dem_series = np.genfromtxt(folder / "timeseries.csv", delimiter=",", names=True)
        series += [{"run_id": dem.run_id, "source": "dem", "time_tau": t, "runout": r}
                   for t, r in zip(dem_series["time_tau"], dem_series["runout"])]
        L0 = dem.column_length_m
        series += [{"run_id": dem.run_id, "source": "continuum", "time_tau": 0.0, "runout": 0.0}]
        series += [{"run_id": dem.run_id, "source": "continuum",
                    "time_tau": row["time_s"] / dem.time_scale_s,
                    "runout": (row["front_m"] - L0) / L0} for row in record["series"]]
        x, h_dem = dem.final_profile
        h_continuum = surface_height(final, x)
        time_tau = dem.final_time_s / dem.time_scale_s
        profiles += [{"run_id": dem.run_id, "source": source, "time_tau": time_tau, "x_m": xi,
                      "h_m": hi} for source, h in (("dem", h_dem), ("continuum", h_continuum))
                     for xi, hi in zip(x, h)]
    if MPI.COMM_WORLD.rank == 0:
        for name, table, columns in (("collapse_dem_vs_continuum", rows, DEM_COLUMNS),
                                     ("collapse_dem_vs_continuum_series", series, DEM_SERIES_COLUMNS),
                                     ("collapse_dem_vs_continuum_profiles", profiles,
                                      DEM_PROFILE_COLUMNS)):
            write_result(Path(results) / f"{name}.csv", table, columns, params, wall,
                         law_file=str(law_file), dem_runs=str(dem_runs),
                         reused_continuum_runs=reused)
        write_runout_law(rows, results)
        for name, source in (("fig17_dem", "dem"), ("fig17_own_law", "continuum")):
            fig17 = dem_comparison.fig17_rows(rows, source)
            if fig17:
                write_result(Path(results) / f"{name}.csv", fig17, dem_comparison.FIG17_COLUMNS,
                             {r["run_id"]: params[r["run_id"]] for r in fig17}, wall,
                             law_file=str(law_file), dem_runs=str(dem_runs))
    return rows


def law_scan_run_id(dem_run_id: str, slug: str) -> str:
    """The run folder (under runs/collapse/) of one variant of a law scan."""
    return f"scan_{dem_run_id}_{slug}"


def law_scan_cases(dem_run: Path, cohesions: list[float], tensile_strengths: list[str],
                   law_file: Path = REPO / dem_comparison.LAW_FILE,
                   cohesion_curve_file: Path | None = None) -> tuple:
    """(DemCollapse, [(slug, label, CollapseConfig)]) of a law scan on one finished DEM
    collapse (``dem_comparison.law_variant``): the law as fitted, each cohesion (Pa, the
    cohesion kept in tension), the cohesion curve of ``cohesion_curve_file``
    (``rheology.read_cohesion_curve``, at the column's saturation), each tensile strength
    (``dem_comparison.tensile_strength``: Pa, ``apex`` or ``rumpf``; the law's cohesion); two
    variants of one law are refused; each configuration validated, nothing runs."""
    dem = dem_comparison.DemCollapse.read(Path(dem_run))
    fitted = dem_comparison.continuum_config(dem, law_file)
    variants = [("law", "as fitted", fitted)]
    variants += [(dem_comparison.variant_slug(cohesion=c), f"c = {c:g} Pa",
                  dem_comparison.law_variant(fitted, cohesion=c)) for c in cohesions]
    if cohesion_curve_file is not None:
        curve = read_cohesion_curve(cohesion_curve_file, fitted.rheology.saturation)
        if not math.isclose(curve[-1][1], fitted.rheology.coefficients[3], rel_tol=1e-9):
            raise ValueError(f"the cohesion curve of {cohesion_curve_file} ends at c = "
                             f"{curve[-1][1]:g} Pa, the law of {law_file} has c = "
                             f"{fitted.rheology.coefficients[3]:g} Pa: rebuild the curve "
                             "(make cohesion-vs-stress)")
        variants.append((dem_comparison.variant_slug(cohesion_curve=True),
                         f"c(p) of {Path(cohesion_curve_file).name}",
                         dem_comparison.law_variant(fitted, cohesion_curve=curve)))
    for name in tensile_strengths:
        sigma = dem_comparison.tensile_strength(name, fitted, law_file)
        named = name in dem_comparison.NAMED_TENSILE_STRENGTHS
        label = f"sigma_t = {sigma:g} Pa" + (f" ({name})" if named else "")
        variants.append((dem_comparison.variant_slug(tensile_strength=sigma), label,
                         dem_comparison.law_variant(fitted, tensile_strength=sigma)))
    laws = {}
    for i, (_, label, config) in enumerate(variants):
        law = config.rheology
        first = laws.setdefault((law.coefficients, law.regularisation, law.cohesion_curve), i)
        if first != i:
            raise ValueError(f"law scan: {label} is the law of {variants[first][1]} again")
        config.validate()
    return dem, variants


def sim_law_scan(dem: dem_comparison.DemCollapse, variants: list[tuple], law_file: Path,
                 tag: str = "", results: Path = RESULTS, reuse: bool = True,
                 cohesion_curve_file: Path | None = None) -> list[dict]:
    """Each variant of ``law_scan_cases`` run (runs/collapse/``law_scan_run_id``/, read back
    as ``run_config`` says) beside the one DEM collapse; writes results/collapse_dem_law_scan
    <tag>.csv (``LAW_SCAN_COLUMNS``; a cohesion curve's row has no one cohesion, cohesion number
    or standing heights: those columns empty), its provenance naming the curve's file."""
    rows, params, wall, reused = [], {}, 0.0, []
    for slug, label, config in variants:
        record, row = _beside_dem(dem, config, law_scan_run_id(dem.run_id, slug), reuse)
        if record.get("reused"):
            reused.append(slug)
        wall += record["wall_time_s"]
        params[slug] = config.describe()
        curve = config.rheology.cohesion_curve
        if curve is not None:
            row = {**row, **dict.fromkeys(CURVE_BLANK_COLUMNS)}
        rows.append({**row, "variant": label,
                     "tensile_strength_Pa": config.rheology.regularisation.tensile_strength,
                     "cohesion_curve_Pa": " ".join(f"{p:.0f}:{c:.0f}" for p, c in curve or ())})
    if MPI.COMM_WORLD.rank == 0:
        write_result(Path(results) / f"collapse_dem_law_scan{tag}.csv", rows, LAW_SCAN_COLUMNS,
                     params, wall, law_file=str(law_file), dem_run=dem.run_id,
                     reused_continuum_runs=reused,
                     **({} if cohesion_curve_file is None
                        else {"cohesion_curve_file": str(cohesion_curve_file)}))
    return rows


def write_runout_law(rows: list[dict], results: Path = RESULTS) -> None:
    """results/collapse_runout_law.csv: the dry columns' runout law of ``rows`` (comparison rows,
    ``runout_law.runout_laws``), its provenance naming the comparison table it was fitted on."""
    source = Path(results) / "collapse_dem_vs_continuum.csv"
    write_result(Path(results) / "collapse_runout_law.csv", runout_law.runout_laws(rows),
                 runout_law.LAW_COLUMNS, {"fitted_on": str(source.relative_to(REPO))
                                          if source.is_relative_to(REPO) else str(source),
                                          "runs": [r["run_id"] for r in rows
                                                   if is_dry_rectangle(r)]}, 0.0)


def runout_law_from_results(results: Path = RESULTS) -> Path:
    """The runout law refitted from the committed results/collapse_dem_vs_continuum.csv
    (seconds, no simulation; a missing comparison stops, naming it); returns the table written."""
    comparison = require(Path(results) / "collapse_dem_vs_continuum.csv",
                         "make collapse-dem-vs-continuum")
    write_runout_law(read_csv(comparison), results)
    return Path(results) / "collapse_runout_law.csv"
