"""Figures 15 and 17 from the committed tables in results/ (no simulation, seconds).

Fig. 15: free surfaces of the dry column at t = 0.09, 0.12, 0.19, 0.24 s, the front runout
against time, and the highest point of the surface against time beside the experimental
statement available for this geometry (see ``references.py``).
Fig. 17: final shapes of the trapezoid for dry, S = 10, 20, 30 % and S >= S_crit, with runout and
collapsed area per case.
"""
from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection

from base.figures import save_figure
from base.provenance import require
from base.runout import (FRONTS, WIDE_CHANNEL_EXPONENT, WIDE_CHANNEL_SOURCE, critical_cohesions,
                         is_dry_rectangle, is_rectangle)
from base.targets import DRY_RUNOUT_TOLERANCE

from . import cases, dem_comparison
from .geometry import rectangle_column, trapezoid_column
from .records import REPO, read_csv, segments_from_rows
from .references import NGUYEN2015_CITATION, NGUYEN2015_FINAL_HEIGHT_RATIO, NGUYEN2015_LOW_A_LIMIT

FIGURES = REPO / "figures"
RESULTS = REPO / "results"


def _save(fig, name: str) -> list[Path]:
    return save_figure(fig, FIGURES / name, bbox_inches="tight")


def _tables(results: Path, name: str, tag: str) -> tuple[list[dict], list[dict]]:
    """The rows of ``<name><tag>.csv`` and ``<name><tag>_surfaces.csv``; a missing one stops
    with the command that writes it."""
    command = f"make sim-{name}" if not tag else f"python3 -m isph_fenicsx sim-{name} --tag {tag}"
    return tuple(read_csv(require(results / f"{name}{tag}{part}.csv", command))
                 for part in ("", "_surfaces"))


def _outline(ax, shape, **style):
    pts = np.vstack([shape.points, shape.points[:1]])
    ax.plot(pts[:, 0], pts[:, 1], **style)


def _floats(rows, key):
    return np.array([float(r[key]) if r[key] != "" else np.nan for r in rows])


def plot_fig15(results: Path = RESULTS, tag: str = "") -> list[Path]:
    series, surfaces = _tables(results, "fig15", tag)
    column = rectangle_column(*cases.COLUMN)
    fig = plt.figure(figsize=(15, 7.5))
    grid = fig.add_gridspec(4, 2, width_ratios=[1.5, 1])
    for row, (t, label) in enumerate(zip(cases.FIG15_TIMES[1:], "abcd")):
        ax = fig.add_subplot(grid[row, 0])
        rows = [r for r in surfaces if abs(float(r["time_s"]) - t) < 1e-6]
        _outline(ax, column, color="0.6", ls="--", lw=1, label="initial column")
        ax.add_collection(LineCollection(segments_from_rows(rows), colors="C0", lw=1.5,
                                         label="free surface (this solver)"))
        ax.set(xlim=(0, 0.6), ylim=(0, 0.12), aspect="equal", ylabel="y (m)")
        ax.text(0.99, 0.85, f"({label}) t = {t:.2f} s", transform=ax.transAxes, ha="right")
        if row == 0:
            ax.legend(loc="lower right", fontsize=8)
    ax.set_xlabel("x (m)")
    t = _floats(series, "time_s")
    ax = fig.add_subplot(grid[:2, 1])
    ax.plot(t, _floats(series, "runout_m"), color="C0", label="runout, this solver")
    exp = _floats(series, "runout_exp_m")
    if np.isfinite(exp).any():
        ax.plot(t, exp, "ks", label="measured")
    else:
        ax.text(0.03, 0.95, "no measured runout-time data available\n(see README, Experimental data)",
                transform=ax.transAxes, fontsize=8, va="top")
    for tt in cases.FIG15_TIMES[1:]:
        ax.axvline(tt, color="0.85", lw=0.8, zorder=0)
    ax.set(xlabel="t (s)", ylabel="runout x_front - L0 (m)", title="(e) runout against time")
    ax.legend(loc="lower right", fontsize=8)
    ax = fig.add_subplot(grid[2:, 1])
    heights = _floats(series, "max_height_m")
    ok = np.isfinite(heights)
    ax.plot(t[ok], heights[ok] / column.height, "o-", color="C0", label="h_max / h0, this solver")
    ax.axhline(NGUYEN2015_FINAL_HEIGHT_RATIO, color="k", ls="--",
               label=f"final h/h0 = 1 measured for a <= {NGUYEN2015_LOW_A_LIMIT}\n" + NGUYEN2015_CITATION)
    ax.set(xlabel="t (s)", ylabel="h_max / h0", ylim=(0, 1.1), title="(f) highest surface point")
    ax.legend(loc="lower left", fontsize=7)
    fig.suptitle("Fig. 15: dry aluminium-rod column (0.20 m x 0.10 m), Eq. (24), l_s = 0.016 m")
    fig.tight_layout()
    return _save(fig, f"fig15{tag}")


def plot_fig15_variants(results: Path = RESULTS) -> list[Path]:
    """Runout against time of every committed Fig. 15 variant (mesh, slip length, d, mu(I))."""
    files = sorted(results.glob("fig15*.csv"))
    files = [f for f in files if not f.stem.endswith("_surfaces")]
    if len(files) < 2:
        return []
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for path in files:
        series = read_csv(path)
        label = path.stem.replace("fig15", "") or "committed Fig. 15 (h = 4 mm)"
        ax.plot(_floats(series, "time_s"), _floats(series, "runout_m"), label=label.lstrip("_"))
    ax.set(xlabel="t (s)", ylabel="runout x_front - L0 (m)",
           title="Fig. 15 variants: mesh (_nN cells/m), slip length, d in I, mu(I)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return _save(fig, "fig15_variants")


def plot_fig17(results: Path = RESULTS, tag: str = "") -> list[Path]:
    table, surfaces = _tables(results, "fig17", tag)
    trapezoid = trapezoid_column(*cases.TRAPEZOID)
    fig, (ax, ax_r, ax_a) = plt.subplots(1, 3, figsize=(16, 4.2),
                                         gridspec_kw={"width_ratios": [2.6, 1, 1]})
    _outline(ax, trapezoid, color="0.5", ls="--", lw=1, label="initial trapezoid")
    labels = []
    for i, row in enumerate(table):
        segs = segments_from_rows([r for r in surfaces if r["case"] == row["case"]])
        label = f"{row['case']} (S = {100 * float(row['saturation']):.1f} %)"
        labels.append(row["case"].replace("paper-", ""))
        ax.add_collection(LineCollection(segs, colors=f"C{i}", lw=1.5, label=label))
    x_max = min(cases.FIG17_DOMAIN.length, 0.05 + max(_floats(table, "front_m")))
    ax.set(xlim=(0, x_max), ylim=(0, 0.12), aspect="equal", xlabel="x (m)",
           ylabel="y (m)", title="final shapes")
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.45), ncol=3)
    colours = [f"C{i}" for i in range(len(table))]
    for axis, key, scale, title in ((ax_r, "runout_m", 1.0, "runout X (m)"),
                                    (ax_a, "collapsed_area_m2", 1e4, "collapsed area (cm^2)")):
        values = _floats(table, key) * scale
        axis.bar(labels, values, color=colours)
        for i, value in enumerate(values):
            axis.text(i, value, f"{value:.2g}", ha="center", va="bottom", fontsize=8)
        axis.set(yscale="log", ylabel=title, title=title.split(" (")[0] + " (log scale)")
    fig.suptitle("Fig. 17: trapezoid of the Table 1 sand, Eqs. (24)-(26), l_s = 0.016 m")
    fig.tight_layout()
    return _save(fig, f"fig17{tag}")


def plot_dem_comparison(results: Path = RESULTS) -> list[Path]:
    """Runout (L - L0)/L0 against t / tau of every DEM collapse beside the continuum solver's
    run of the same column, the final free surfaces h(x) / H0, and the final runouts by each
    code's own front and by the common fronts (results/collapse_dem_vs_continuum*.csv), the
    dry rectangles' runout against a with their fitted laws (results/collapse_runout_law.csv),
    and every column's runout against its cohesion number (``_plot_cohesion_number``)."""
    command = "make collapse-dem-vs-continuum"
    table, series, profiles = (
        read_csv(require(results / f"collapse_dem_vs_continuum{part}.csv", command))
        for part in ("", "_series", "_profiles"))
    laws = read_csv(require(results / "collapse_runout_law.csv", command))
    fig, (ax, ax_h, ax_f, ax_a, ax_c) = plt.subplots(1, 5, figsize=(26, 6.0))
    styles = (("dem", "-"), ("continuum", "--"))
    colours = [plt.cm.tab20(i % 20) for i in range(len(table))]  # one a column, 20 distinct
    for i, row in enumerate(table):
        label = (f"a = {float(row['aspect_ratio']):g}, S = {100 * float(row['saturation']):g} %"
                 + ("" if is_rectangle(row) else ", trapezoid"))
        L0, H0 = float(row["column_length_m"]), float(row["column_height_m"])
        for source, style in styles:
            rows = [r for r in series if r["run_id"] == row["run_id"] and r["source"] == source]
            ax.plot(_floats(rows, "time_tau"), _floats(rows, "runout"), style, color=colours[i],
                    label=label if source == "dem" else None)
            rows = [r for r in profiles if r["run_id"] == row["run_id"] and r["source"] == source]
            ax_h.plot(_floats(rows, "x_m") / L0, _floats(rows, "h_m") / H0, style, color=colours[i])
    ax.set(xlabel="t / tau, tau = sqrt(H0 / g)", ylabel="runout (L - L0) / L0",
           title="front against time: DEM (solid), continuum (dashed)")
    ax_h.set(xlabel="x / L0", ylabel="h / H0", ylim=(0, None),
             title="final free surface (DEM: 2 d bins at phi0)")
    # one colour a column in the first two panels, named once below them
    fig.legend(*ax.get_legend_handles_labels(), loc="lower left", ncol=6, fontsize=7,
               title="column (colour of the first two panels)", title_fontsize=7)
    top = 0.0
    for (suffix, label), marker in zip(FRONTS.items(), "os^"):
        dem = _floats(table, f"dem_runout{suffix}")
        continuum = _floats(table, f"continuum_runout{suffix}")
        ax_f.scatter(dem, continuum, c=colours, marker=marker,
                     label=f"front: {label}", zorder=3)
        top = max(top, 1.1 * np.nanmax(np.r_[dem, continuum]))
    ax_f.plot([0, top], [0, top], color="0.5", lw=1, label="equal")
    ax_f.fill_between([0, top], [0, (1 - DRY_RUNOUT_TOLERANCE) * top],
                      [0, (1 + DRY_RUNOUT_TOLERANCE) * top], color="0.9",
                      label=f"within {100 * DRY_RUNOUT_TOLERANCE:g} %")
    ax_f.set(xlim=(0, top), ylim=(0, top), xlabel="DEM final runout", ylabel="continuum final runout",
             title="final runout")
    ax_f.legend(fontsize=8)
    _plot_runout_law(ax_a, [r for r in table if is_dry_rectangle(r)], laws)
    _plot_cohesion_number(ax_c, table)
    fig.tight_layout(rect=(0, 0.22, 1, 1))
    return _save(fig, "collapse_dem_vs_continuum")


def plot_law_scan(results: Path = RESULTS, tag: str = "") -> list[Path]:
    """The continuum's final runout against the cohesion of its law for one DEM column
    (results/collapse_dem_law_scan<tag>.csv): the cohesion variants (the cohesion kept in
    tension), the tensile-strength variants at the law's cohesion, a cohesion curve c(p)'s
    runout (a horizontal line: it has no one cohesion), the DEM's runout, and the
    cohesions below which a vertical face H0 high must fail by Culmann's wedge and may fail by
    the Rankine crack (``dem_comparison.standing_face_heights``: a standing height is
    proportional to c, so the critical cohesion is c H0 / height)."""
    table = read_csv(require(results / f"collapse_dem_law_scan{tag}.csv", "make collapse-dem-law-scan"))
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    curved = [r.get("cohesion_curve_Pa", "") != "" for r in table]  # no column before c(p)
    curves = [r for r, is_curve in zip(table, curved) if is_curve]
    table = [r for r, is_curve in zip(table, curved) if not is_curve]
    cohesion, runout = _floats(table, "cohesion_Pa"), _floats(table, "continuum_runout")
    tension = np.array([r["tensile_strength_Pa"] != "" for r in table])
    order = np.argsort(cohesion[~tension])
    ax.plot(cohesion[~tension][order], runout[~tension][order], "o-", color="C3",
            label="continuum, cohesion kept in tension")
    for row in curves:
        ax.axhline(float(row["continuum_runout"]), color="C2", linestyle="-.",
                   label=f"continuum, c(p) = {row['cohesion_curve_Pa']} (p:c, Pa)")
    for row in (r for r in table if r["tensile_strength_Pa"] != ""):
        ax.scatter(float(row["cohesion_Pa"]), float(row["continuum_runout"]), marker="x", s=60,
                   label=f"continuum, {row['variant']}", zorder=3)
    first = table[0]
    ax.axhline(float(first["dem_runout"]), color="k", label="DEM")
    bounds = next(filter(None, map(critical_cohesions, table)), None)
    for critical, style, name in zip(bounds or (), ("--", ":"),
                                     ("may fail below (Rankine crack)",
                                      "must fail below (Culmann's wedge)")):
        ax.axvline(critical, color="0.5", linestyle=style, label=f"c = {critical:.0f} Pa: {name}")
    ax.set(xlabel="cohesion c of the continuum's law (Pa)", ylabel="final runout (L - L0) / L0",
           title=f"{first['run_id']} at t = {float(first['time_tau']):.1f} tau")
    ax.legend(fontsize=7)
    fig.tight_layout()
    return _save(fig, f"collapse_dem_law_scan{tag}")


def _plot_cohesion_number(ax, table: list[dict]) -> None:
    """Every column's final runout (own fronts) against its cohesion number Co = c / (rho g H0),
    with the cohesion numbers above which a vertical face of height H0 may stand and surely
    stands (Culmann's wedge and the Rankine tension crack, ``standing_face_heights``): Co times
    H0 over each standing height, one value for the wet columns' one mu_s (their median)."""
    co = _floats(table, "cohesion_number")
    height = _floats(table, "column_height_m")
    shapes = np.array([is_rectangle(r) for r in table])
    for colour, source in (("k", "dem"), ("C3", "continuum")):
        for rectangle, marker, shape in ((True, "o", "rectangle"), (False, "^", "trapezoid")):
            chosen = shapes == rectangle
            if chosen.any():
                ax.scatter(co[chosen], _floats(table, f"{source}_runout")[chosen], color=colour,
                           marker=marker, facecolors="none" if source == "continuum" else colour,
                           label=f"{source}, {shape}", zorder=3)
    wet = co > 0
    if wet.any():
        may, surely = (float(np.median(co[wet] * height[wet]
                                       / _floats(table, f"standing_face_height_{bound}_m")[wet]))
                       for bound in ("high", "low"))
        ax.axvspan(may, surely, color="0.85", label=f"a face H0 high may stand: Co > {may:.2f}")
        ax.axvspan(surely, 1.05 * max(co.max(), surely), color="0.65",
                   label=f"it surely stands: Co > {surely:.2f}")
    for c, x, row in zip(co[shapes], _floats(table, "dem_runout")[shapes],
                         [r for r in table if is_rectangle(r)]):
        ax.annotate(f"a = {float(row['aspect_ratio']):g}", (c, x), textcoords="offset points",
                    xytext=(4, 4), fontsize=7)
    ax.set(xlabel="cohesion number Co = c / (rho g H0)", ylabel="final runout (L - L0) / L0",
           title="runout against cohesion")
    ax.legend(fontsize=7)


def _plot_runout_law(ax, dry: list[dict], laws: list[dict]) -> None:
    """The dry rectangles' runouts against a (log-log), each code's own front and the h < 1 d
    front, their fitted laws, and Balmforth & Kerswell's wide-channel exponent through the
    DEM's lowest a."""
    a = _floats(dry, "aspect_ratio")
    if not len(a):
        ax.set(title="runout law: no dry rectangle")
        return
    span = np.geomspace(a.min() / 1.2, a.max() * 1.2, 20)
    for colour, source in (("k", "dem"), ("C3", "continuum")):
        for (suffix, label), marker in zip(list(FRONTS.items())[:2], "os"):
            ax.scatter(a, _floats(dry, f"{source}_runout{suffix}"), color=colour, marker=marker,
                       label=f"{source}, {label}", zorder=3)
            law = next(r for r in laws if r["source"] == source and r["front"] == label)
            if np.isfinite(float(law["exponent"])):
                ax.plot(span, float(law["prefactor"]) * span ** float(law["exponent"]),
                        color=colour, ls="-" if marker == "o" else ":", lw=1,
                        label=f"{float(law['prefactor']):.2f} a^{float(law['exponent']):.2f}")
    exponent, spread = WIDE_CHANNEL_EXPONENT
    a0, x0 = a.min(), _floats(dry, "dem_runout")[np.argmin(a)]
    ax.fill_between(span, x0 * (span / a0) ** (exponent - spread),
                    x0 * (span / a0) ** (exponent + spread), color="0.88",
                    label=f"a^({exponent} +- {spread}), {WIDE_CHANNEL_SOURCE.split(',')[0]}")
    ax.set(xscale="log", yscale="log", xlabel="a = H0 / L0", ylabel="final runout (L - L0) / L0",
           title="dry rectangles: runout law")
    ax.legend(fontsize=7)
