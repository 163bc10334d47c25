"""The paper's claims on the rheology (Sections 4.1.2-4.1.3), checked against a table of runs.

Each check takes a frame with one row a run (columns ``saturation``, ``inertia_number``,
``normal_stress_Pa``, ``apparent_viscosity_Pa_s`` and its ``_stderr``) and returns a ``Claim``:
holds, does not hold, or cannot be checked (too few runs), with the numbers behind the verdict.
Two viscosities differ when they are more than two combined standard errors apart.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from base.paper import PAPER_NORMAL_STRESS_PA
from base.saturation import PENDULAR, SATURATED, regime

MU, ERR = "apparent_viscosity_Pa_s", "apparent_viscosity_stderr_Pa_s"


@dataclass(frozen=True)
class Claim:
    text: str
    verdict: str  # "holds", "does not hold", "not checked"
    evidence: str


def _verdict(ok: bool) -> str:
    return "holds" if ok else "does not hold"


def _fmt(mu, err) -> str:
    return f"{mu:.3g} +- {err:.2g}"


def _greater(a, b) -> bool:
    return a[MU] - b[MU] > 2 * np.hypot(a[ERR], b[ERR])


def dry_viscosity_falls_with_rate(runs: pd.DataFrame) -> Claim:
    text = "dry viscosity falls as the shear rate rises"
    dry = runs[runs.saturation == 0].sort_values("inertia_number")
    if len(dry) < 2:
        return Claim(text, "not checked", "fewer than two dry runs")
    verdicts = []
    for sigma, group in dry.groupby("normal_stress_Pa"):
        falls = all(_greater(a, b) for (_, a), (_, b) in zip(group.iloc[:-1].iterrows(),
                                                               group.iloc[1:].iterrows()))
        verdicts.append(falls)
    first, last = dry.iloc[0], dry.iloc[-1]
    return Claim(text, _verdict(all(verdicts)),
                 f"mu = {_fmt(first[MU], first[ERR])} Pa s at I = {first.inertia_number:g}, "
                 f"{_fmt(last[MU], last[ERR])} Pa s at I = {last.inertia_number:g}")


def dry_viscosity_rises_with_stress(runs: pd.DataFrame) -> Claim:
    """At equal shear rate: each run of a higher stress against the lower stress's viscosity
    interpolated (log-log) at its shear rate, where the lower stress's runs bracket it."""
    text = "dry viscosity rises with the normal stress at a given shear rate"
    dry = runs[runs.saturation == 0].sort_values("shear_rate_1_s")
    by_stress = dict(tuple(dry.groupby("normal_stress_Pa")))
    lines, ok = [], True
    for low, high in zip(sorted(by_stress)[:-1], sorted(by_stress)[1:]):
        lo, hi = by_stress[low], by_stress[high]
        inside = hi[(hi.shear_rate_1_s >= lo.shear_rate_1_s.min())
                    & (hi.shear_rate_1_s <= lo.shear_rate_1_s.max())]
        for _, run in inside.iterrows():
            x = np.log(lo.shear_rate_1_s)
            mu_lo = float(np.exp(np.interp(np.log(run.shear_rate_1_s), x, np.log(lo[MU]))))
            err_lo = float(np.interp(np.log(run.shear_rate_1_s), x, lo[ERR]))
            ok &= run[MU] - mu_lo > 2 * np.hypot(run[ERR], err_lo)
            lines.append(f"gamma_dot = {run.shear_rate_1_s:.3g} 1/s: {high / 1e3:g} kPa "
                         f"{_fmt(run[MU], run[ERR])} vs {low / 1e3:g} kPa {_fmt(mu_lo, err_lo)}")
    if not lines:
        return Claim(text, "not checked", "no shear rate covered at two normal stresses")
    return Claim(text, _verdict(ok), "; ".join(lines) + " (Pa s)")


def _at(sigma: float) -> str:
    return f" (sigma = {sigma / 1e3:g} kPa)"


def _pivot(runs: pd.DataFrame, sigma: float) -> pd.DataFrame:
    at = runs[np.isclose(runs.normal_stress_Pa, sigma)]
    return at.set_index(["inertia_number", "saturation"])[[MU, ERR]]


def _with_dry(runs: pd.DataFrame, sigma: float, wet, min_wet: int = 1):
    """(I, dry run, selected wet runs) for each I that has a dry run and at least ``min_wet``
    wet runs ``wet(S)``."""
    for inertia, group in _pivot(runs, sigma).groupby(level=0):
        group = group.droplevel(0).sort_index()
        chosen = group[wet(group.index)]
        if 0.0 in group.index and len(chosen) >= min_wet:
            yield inertia, group.loc[0.0], chosen


def _pendular(runs: pd.DataFrame, sigma: float, text: str, breaking, min_wet: int) -> Claim:
    """Check the claim at every I with a dry run and ``min_wet`` or more pendular runs;
    ``breaking(dry, wet)`` lists the saturations that break it. The evidence lists every run."""
    lines, broken, checked = [], [], 0
    for inertia, dry, wet in _with_dry(runs, sigma, lambda S: [regime(s) == PENDULAR for s in S], min_wet):
        checked += 1
        broken += [f"S = {100 * s:g} % at I = {inertia:g}" for s in breaking(dry, wet)]
        lines.append(f"I = {inertia:g}: dry {_fmt(dry[MU], dry[ERR])}; " + ", ".join(
            f"S = {100 * s:g} %: {_fmt(r[MU], r[ERR])}" for s, r in wet.iterrows()))
    if not checked:
        return Claim(text, "not checked",
                     f"no inertia number with a dry run and {min_wet} or more pendular runs")
    verdict = _verdict(not broken)
    tail = f" (Pa s). Broken by: {', '.join(broken)}" if broken else " (Pa s)"
    return Claim(text, verdict, "; ".join(lines) + tail)


def wet_above_dry(runs: pd.DataFrame, sigma: float = PAPER_NORMAL_STRESS_PA) -> Claim:
    return _pendular(runs, sigma, f"below S_crit, wet viscosity exceeds dry{_at(sigma)}",
                     lambda dry, wet: [s for s, row in wet.iterrows() if not _greater(row, dry)],
                     min_wet=1)


def wet_rises_with_saturation(runs: pd.DataFrame, sigma: float = PAPER_NORMAL_STRESS_PA) -> Claim:
    """Each pendular S against the next one up: a run not above its lower neighbour breaks it."""
    return _pendular(runs, sigma, f"below S_crit, wet viscosity rises with S{_at(sigma)}",
                     lambda dry, wet: [s for (_, a), (s, b) in zip(wet.iloc[:-1].iterrows(),
                                                                   wet.iloc[1:].iterrows())
                                       if not _greater(b, a)],
                     min_wet=2)


def saturated_below_dry(runs: pd.DataFrame, sigma: float = PAPER_NORMAL_STRESS_PA) -> Claim:
    text = f"above S_crit, viscosity drops below the dry one{_at(sigma)}"
    lines, ok, checked = [], True, 0
    for inertia, dry, saturated in _with_dry(runs, sigma, lambda S: [regime(s) == SATURATED for s in S]):
        for s, row in saturated.iterrows():
            checked += 1
            ok &= _greater(dry, row)
            lines.append(f"I = {inertia:g}, S = {100 * s:g} %: {_fmt(row[MU], row[ERR])} "
                         f"vs dry {_fmt(dry[MU], dry[ERR])}")
    if not checked:
        return Claim(text, "not checked", "no inertia number with dry and saturated runs")
    return Claim(text, _verdict(ok), "; ".join(lines) + " (Pa s)")


def spread_shrinks_with_inertia(runs: pd.DataFrame, sigma: float = PAPER_NORMAL_STRESS_PA) -> Claim:
    """The spread of each I is taken over the saturations run at every such I, so that an I
    with more saturations (Fig. 12's) is compared like with like."""
    text = f"the difference between saturations shrinks as I grows{_at(sigma)}"
    by_inertia = {i: g.droplevel(0)[MU] for i, g in _pivot(runs, sigma).groupby(level=0)
                  if len(g) >= 2}
    common = sorted(set.intersection(*(set(mu.index) for mu in by_inertia.values()))
                    if by_inertia else ())
    if len(by_inertia) < 2 or len(common) < 2:
        return Claim(text, "not checked",
                     "fewer than two inertia numbers with two saturations in common")
    spreads = [(i, float((mu[common].max() - mu[common].min()) / mu[common].mean()))
               for i, mu in by_inertia.items()]
    values = [s for _, s in spreads]
    shrinking = all(b < a for a, b in zip(values[:-1], values[1:]))
    return Claim(text, _verdict(shrinking), "relative spread (max - min) / mean over S = "
                 + ", ".join(f"{100 * s:g}" for s in common) + " %: "
                 + ", ".join(f"{v:.3g} at I = {i:g}" for i, v in spreads))


WET_CLAIMS = (wet_above_dry, wet_rises_with_saturation, saturated_below_dry,
              spread_shrinks_with_inertia)
"""The paper's claims on the wet runs at one normal stress, ``check(runs, sigma)``."""


def wet_checks(runs: pd.DataFrame) -> list[Claim]:
    """The ``WET_CLAIMS`` at every normal stress of the wet runs (1 kPa if there are none)."""
    stresses = sorted(runs[runs.saturation > 0].normal_stress_Pa.unique()) or [PAPER_NORMAL_STRESS_PA]
    return [check(runs, sigma) for sigma in stresses for check in WET_CLAIMS]


def wet_markdown(runs: pd.DataFrame, title: str) -> str:
    """The ``WET_CLAIMS`` on ``runs`` (at 1 kPa) as one markdown table."""
    return markdown([check(runs) for check in WET_CLAIMS], title)


def per_seed(runs: pd.DataFrame, sigma: float = PAPER_NORMAL_STRESS_PA) -> list[Claim]:
    """The pendular claims on each seed's runs alone (``runs`` has a ``seed`` column), so that
    a verdict that one seed's flow state decides shows as verdicts that differ between seeds."""
    return [replace(claim, text=f"seed {seed}: {claim.text}")
            for seed, group in runs.groupby("seed")
            for claim in (wet_above_dry(group, sigma), wet_rises_with_saturation(group, sigma))]


def markdown(claims: list[Claim], title: str) -> str:
    lines = [f"# {title}", "", "| claim | verdict | numbers |", "|---|---|---|"]
    lines += [f"| {c.text} | {c.verdict} | {c.evidence} |" for c in claims]
    return "\n".join(lines) + "\n"
