"""REPORT.md and REPORT.html: the paper's figures, tables and claims beside ours, in one file.

    /usr/bin/python3 -m postprocess.report [--out REPORT.md] [--results results]

It reads the committed files only (``results/*.csv``, ``*.md``, ``*.json``, their provenance
sidecars, ``BENCHMARKS.md``); it runs no simulation and refits nothing. Every number it prints
is read from one of those files, or is one of the paper's published values: Eq. 24 and Table 3
from ``base.paper``, the others from ``PAPER`` below (each with the paper's section), the
quotations from ``PAPER_QUOTES``. Ratios are ours / paper. The output carries no date of its own
(the dates are the sidecars'), so two runs on the same files give the same bytes.

The links in the report (figures, files) are relative to the repository root, where
``REPORT.md`` belongs, whatever ``--out`` says. A missing input stops it before it writes
anything: one line naming the file and the target that builds it, exit status 2. The HTML is
written from the same document as the markdown (no markdown converter is needed).
"""
from __future__ import annotations

import argparse
import csv
import html
import json
import math
import re
import statistics
import sys
from pathlib import Path

from base.paper import PAPER_NORMAL_STRESS_PA, PAPER_POWER_LAWS, PAPER_SATURATIONS, paper_law_key
from base.paper import paper_viscosity
from base.saturation import S_CRIT
from base.runout import (FRONTS, WIDE_CHANNEL_EXPONENT, WIDE_CHANNEL_SOURCE, critical_cohesions,
                         is_dry_rectangle, is_rectangle)
from base.targets import DRY_RUNOUT_ASPECT_RATIOS, DRY_RUNOUT_FRONT, DRY_RUNOUT_TOLERANCE

ROOT = Path(__file__).resolve().parent.parent

# --- the paper ---------------------------------------------------------------------------------
PAPER = {
    "s_crit_percent": {"value": 34.2, "where": "Section 2.2 (zone D) and Section 4.1.3"},
    "contact_angle_deg": {"value": 30.0, "where": "Table 1; Fig. 6 caption"},
    "particle_radius_m": {"value": 0.5e-3, "where": "Table 1"},
    "particle_density_kg_m3": {"value": 2660.0, "where": "Table 1"},
    "fig10_size_independent_case": {"value": 2, "where": "Section 4.1.2 (Case #2 of Table 2)"},
    "fig12_inertia_number": {"value": 8e-3, "where": "Section 4.1.3; Fig. 12 caption"},
    "slip_length_m": {"value": 0.016, "where": "Sections 4.2.1 and 4.2.2"},
    "fig15_times_s": {"value": (0.09, 0.12, 0.19, 0.24), "where": "Fig. 15 caption"},
    "fig17_order": {"value": ("paper-S30", "paper-S20", "paper-S10", "paper-dry",
                              "paper-saturated"),
                    "where": "Section 4.2.2 (runout and collapsed area, smallest first)"},
}
"""The paper's published values the report needs beyond Eq. 24 and Table 3 (``base.paper``)."""

PAPER_QUOTES = {
    "fig6": ("Section 2.2", (
        "In zone D (S = 34.2%), the air core reaches the surface of particles.",
        "For S < 34.2%, saturation decreases by depth as half filling angle reduces. Figure 6 "
        "shows variation in saturation due to the half filling angle.")),
    "fig10": ("Section 4.1.2", (
        "the results become independent of the specimen size by increasing the number of "
        "particles to more than those in Case #2. Figure 10 also indicates that the viscosity of "
        "dry sand decreases as the shear rate increases.",)),
    "fig11": ("Section 4.1.2", (
        "It is observed that increasing the normal stress increases the viscosity at any shear "
        "rate. The rheological equation which relates apparent viscosity, shear rate, and normal "
        "stress can be extracted as follows for the dry specimen",)),
    "fig12": ("Section 4.1.3", (
        "This figure indicates that the viscosity of the wet specimen increases with saturation, "
        "up to a critical saturation degree",
        "and its value is higher than that of the dry one.",
        "the viscosity of the wet specimen becomes lower than that of the dry specimen.")),
    "fig13": ("Section 4.1.3", (
        "As can be seen, as the inertia number increases, the difference between the apparent "
        "viscosities for different saturations decreases.",)),
    "table3": ("Section 4.1.3 and Table 3", (
        "where A and B values are listed in Table 3. By applying Eq. (25) along with Table 3, "
        "the flow of wet granular materials can be studied.",
        "Coefficients of the rheological equation for different saturations.")),
    "fig15": ("Section 4.2.1", (
        "In the current numerical simulation, the slip length was changed to obtain runout "
        "values close to the experiments.",
        "by applying the rheological model, numerical modeling predicted the runout close to "
        "experiments at each elapsed time.")),
    "fig17": ("Section 4.2.2", (
        "The final shapes of the collapsed material are compared in Figure 17 for different "
        "saturations.",
        "Similar behavior can be observed in the amount of collapsed material")),
}
"""Short verbatim fragments of the paper (``tests/test_report.py`` finds each in the paper's
text); a quotation is its fragments joined by [...]."""

# --- inputs ------------------------------------------------------------------------------------
ISPH_README = "the command in isph_fenicsx/README.md"
BUILT_BY = {
    "results/fig6.csv": "make fig6",
    "results/fig10.csv": "make sim-fig10",
    "results/fig11.csv": "make sim-fig11",
    "results/fig12.csv": "make sim-fig12",
    "results/fig13.csv": "make sim-fig13",
    "results/table3.csv": "make table3",
    "results/rheology.json": "make rheology",
    "results/table3_wall_free.csv": "make rheology",
    "results/saturation_law_stress_split.csv": "make rheology",
    "results/power_law_by_stress.csv": "make stress-collapse",
    "results/claims.md": "make claims",
    "results/cells_claims.md": "make sim-fig-cells",
    "results/saturation_law_claims.md": "make rheology",
    "results/true3d_claims.md": "make sim-true3d",
    "results/fig15.csv": "make sim-fig15",
    "results/fig17.csv": "make sim-fig17",
    "results/collapse_dem_vs_continuum.csv": "make collapse-dem-vs-continuum",
    "results/collapse_runout_law.csv": "make collapse-runout-law",
    "results/collapse_dem_law_scan.csv": "make collapse-dem-law-scan",
    "results/cohesion_vs_stress.csv": "make cohesion-vs-stress",
    "results/collapse_dem_law_scan_cohesion_curve.csv": "make collapse-dem-cohesion-curve",
    "results/campaign_cost.csv":
        "/usr/bin/python3 -m postprocess.campaign_status --csv results/campaign_cost.csv",
    "results/bench_contact.csv": "make bench-contact",
    "results/bench_shear_cell.csv": "the bench/bench_shear_cell.py command in BENCHMARKS.md",
    "results/bench_shear_cell_nz5.csv": "the bench/bench_shear_cell.py command in BENCHMARKS.md",
    "results/bench_periodic_cell.csv": "the bench/bench_shear_cell.py command in BENCHMARKS.md",
    "BENCHMARKS.md": "the repository (it is committed, not built)",
}
"""Every input the report needs, and what builds it (named when it is missing)."""

FIG15_VARIANTS = ("fig15_n150", "fig15_n350", "fig15_ls0.001", "fig15_mui")
FIG17_VARIANTS = ("fig17_mumax200",)
"""Sensitivity runs shown when present (built by ``ISPH_README``); a missing one is said so."""

FIGURES = {"fig6": "make fig6", "fig10": "make fig10", "fig11": "make fig11",
           "fig12": "make fig12", "fig13": "make fig13", "fig15": "make fig15",
           "fig17": "make fig17", "fig15_variants": "make fig15",
           "fig17_mumax200": "make fig17", "cells": "make fig-cells", "true3d": "make true3d",
           "stress_collapse": "make stress-collapse",
           "collapse_dem_vs_continuum": "make fig-collapse-dem",
           "collapse_dem_law_scan": "make fig-collapse-dem-law-scan",
           "cohesion_vs_stress": "make cohesion-vs-stress"}


class ReportError(Exception):
    """An input is missing or unusable: one line, exit status 2."""


class CellError(ReportError):
    """A CSV cell that is not a number (the section that read it is added to the message)."""


class Table:
    """The rows of one CSV file (strings), with the name it is shown under."""

    def __init__(self, name: str, rows: list[dict], columns: list[str]):
        self.name, self.rows, self.columns = name, rows, columns

    def need(self, *columns: str) -> "Table":
        missing = [c for c in columns if c not in self.columns]
        if missing:
            raise ReportError(f"{self.name} has no column {', '.join(missing)}: rebuild it with "
                              f"{built_by(self.name)}")
        return self


def built_by(name: str) -> str:
    return BUILT_BY.get(name, ISPH_README)


class Inputs:
    """The files the report reads, under the names it shows (``results/...``, ``BENCHMARKS.md``);
    it remembers each file read, for the provenance section."""

    def __init__(self, results: Path, root: Path = ROOT):
        self.results, self.root = Path(results), Path(root)
        self.read: list[str] = []

    def path(self, name: str) -> Path:
        if name.startswith("results/"):
            return self.results / name[len("results/"):]
        return self.root / name

    def exists(self, name: str) -> bool:
        return self.path(name).is_file()

    def _open(self, name: str) -> Path:
        path = self.path(name)
        if not path.is_file():
            raise ReportError(f"{name} is missing: build it with {built_by(name)}")
        if name not in self.read:
            self.read.append(name)
        return path

    def text(self, name: str) -> str:
        return self._open(name).read_text(encoding="utf-8")

    def json(self, name: str):
        try:
            return json.loads(self.text(name))
        except json.JSONDecodeError as err:
            raise ReportError(f"{name} is not valid JSON ({err.msg}, line {err.lineno}): "
                              f"rebuild it with {built_by(name)}") from None

    def csv(self, name: str) -> Table:
        with self._open(name).open(newline="", encoding="utf-8") as fh:
            reader = csv.DictReader(fh)
            rows = list(reader)
            return Table(name, rows, list(reader.fieldnames or []))

    def sidecar(self, name: str) -> dict | None:
        """The provenance sidecar ``<stem>.provenance.json`` of a results file, if any."""
        if not name.startswith("results/"):
            return None
        path = self.path(name).with_suffix(".provenance.json")
        if not path.is_file():
            return None
        try:
            return json.loads(path.read_text(encoding="utf-8"))
        except json.JSONDecodeError:
            return {"unreadable": True}


def num(value) -> float:
    """A number of a CSV cell; an empty cell is NaN."""
    if value is None or value == "":
        return math.nan
    try:
        return float(value)
    except ValueError:
        raise CellError(f"a cell holds {value!r} where a number belongs") from None


def truth(value) -> bool:
    return str(value).strip().lower() in ("true", "1", "yes")


# --- formatting --------------------------------------------------------------------------------
def g(x, digits: int = 4) -> str:
    """``x`` to ``digits`` significant digits: plain below 1e5, else 1.23e5 (no + or leading 0
    in the exponent)."""
    x = num(x) if isinstance(x, str) else x
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    text = f"{x:.{digits}g}"
    if "e+" in text and abs(x) < 1e5:
        return str(int(round(x, digits - 1 - int(math.floor(math.log10(abs(x)))))))
    return re.sub(r"e([+-])0*(\d)", lambda m: "e" + ("-" if m.group(1) == "-" else "") + m.group(2),
                  text)


def pm(mu, err) -> str:
    return f"{g(mu)} +- {g(err, 2)}"


def percent(s: float) -> str:
    return f"{g(100.0 * s, 5)} %"


def sat_label(s: float) -> str:
    return "dry" if s == 0 else f"S = {percent(s)}"


def paper_label(key: str) -> str:
    """The paper's name of one of its laws (``base.paper``)."""
    if key == "paper-dry":
        return "Eq. 24 (dry)"
    if key == "paper-saturated":
        return "Table 3, S >= S_crit"
    return f"Table 3, S = {percent(PAPER_SATURATIONS[key])}"


def case_label(key: str) -> str:
    """A saturation of the paper's laws, short: dry, S = 10 %, S >= S_crit."""
    if key == "paper-dry":
        return "dry"
    if key == "paper-saturated":
        return "S >= S_crit"
    return f"S = {percent(PAPER_SATURATIONS[key])}"


def ratio(ours: float, paper: float) -> float:
    return ours / paper if paper else math.nan


def code(text: str) -> str:
    return f"`{text}`"


def decimals(value: float) -> int:
    text = repr(float(value))
    return len(text.split(".")[1]) if "." in text and "e" not in text else 0


# --- the document: blocks rendered to markdown and to HTML -------------------------------------
class Doc:
    def __init__(self):
        self.blocks: list[tuple] = []

    def h(self, level: int, text: str):
        self.blocks.append(("h", level, text))

    def p(self, text: str):
        self.blocks.append(("p", text))

    def quote(self, text: str):
        self.blocks.append(("quote", text))

    def ul(self, items: list[str]):
        if items:
            self.blocks.append(("ul", list(items)))

    def table(self, header: list[str], rows: list[list[str]], raw: list[str] | None = None):
        """A table; ``raw``: its markdown lines exactly as a source file has them."""
        self.blocks.append(("table", list(header), [list(r) for r in rows], raw))

    def image(self, alt: str, src: str):
        self.blocks.append(("img", alt, src))


def slug(text: str) -> str:
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"`|\*\*", "", text).strip().lower()
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def md_cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def to_markdown(doc: Doc) -> str:
    out = []
    for block in doc.blocks:
        kind = block[0]
        if kind == "h":
            out.append("#" * block[1] + " " + block[2])
        elif kind == "p":
            out.append(block[1])
        elif kind == "quote":
            out.append("> " + block[1])
        elif kind == "ul":
            out.append("\n".join("- " + item for item in block[1]))
        elif kind == "table":
            _, header, rows, raw = block
            if raw is not None:
                out.append("\n".join(raw))
            else:
                lines = ["| " + " | ".join(md_cell(c) for c in header) + " |",
                         "|" + "---|" * len(header)]
                lines += ["| " + " | ".join(md_cell(c) for c in row) + " |" for row in rows]
                out.append("\n".join(lines))
        elif kind == "img":
            out.append(f"![{block[1]}]({block[2]})")
    return "\n\n".join(out) + "\n"


INLINE = re.compile(r"`([^`]+)`|!\[([^\]]*)\]\(([^)\s]+)\)|\[([^\]]+)\]\(([^)\s]+)\)"
                    r"|\*\*(.+?)\*\*")


def inline_html(text: str) -> str:
    """The inline markup the report writes: `code`, ![image](src), [link](href), **bold**."""
    out, pos = [], 0
    for m in INLINE.finditer(text):
        out.append(html.escape(text[pos:m.start()], quote=False))
        if m.group(1) is not None:
            out.append(f"<code>{html.escape(m.group(1), quote=False)}</code>")
        elif m.group(3) is not None:
            out.append(f'<img src="{html.escape(m.group(3))}" alt="{html.escape(m.group(2))}">')
        elif m.group(5) is not None:
            out.append(f'<a href="{html.escape(m.group(5))}">{inline_html(m.group(4))}</a>')
        else:
            out.append(f"<strong>{inline_html(m.group(6))}</strong>")
        pos = m.end()
    out.append(html.escape(text[pos:], quote=False))
    return "".join(out)


STYLE = ("body{font-family:sans-serif;max-width:70em;margin:auto;padding:0 1em;line-height:1.4}"
         "table{border-collapse:collapse;margin:0.5em 0}"
         "th,td{border:1px solid #bbb;padding:0.2em 0.5em;vertical-align:top;text-align:left}"
         "th{background:#eee}img{max-width:100%}code{background:#f3f3f3}"
         "blockquote{border-left:4px solid #ccc;margin-left:0;padding-left:1em;color:#333}")


def to_html(doc: Doc, title: str) -> str:
    out = ["<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
           f"<title>{html.escape(title)}</title>", f"<style>{STYLE}</style>", "</head>", "<body>"]
    seen: dict[str, int] = {}
    for block in doc.blocks:
        kind = block[0]
        if kind == "h":
            level = min(block[1], 6)
            anchor = slug(block[2])
            if anchor in seen:   # as GitHub: the second "x" is "x-1"
                seen[anchor] += 1
                anchor = f"{anchor}-{seen[anchor]}"
            else:
                seen[anchor] = 0
            out.append(f'<h{level} id="{anchor}">{inline_html(block[2])}</h{level}>')
        elif kind == "p":
            out.append(f"<p>{inline_html(block[1])}</p>")
        elif kind == "quote":
            out.append(f"<blockquote><p>{inline_html(block[1])}</p></blockquote>")
        elif kind == "ul":
            out.append("<ul>" + "".join(f"<li>{inline_html(i)}</li>" for i in block[1]) + "</ul>")
        elif kind == "table":
            _, header, rows, _raw = block
            out.append("<table>")
            out.append("<tr>" + "".join(f"<th>{inline_html(c)}</th>" for c in header) + "</tr>")
            for row in rows:
                out.append("<tr>" + "".join(f"<td>{inline_html(c)}</td>" for c in row) + "</tr>")
            out.append("</table>")
        elif kind == "img":
            out.append(f'<p><img src="{html.escape(block[2])}" alt="{html.escape(block[1])}"></p>')
    out += ["</body>", "</html>"]
    return "\n".join(out) + "\n"


# --- pieces of the sections --------------------------------------------------------------------
def md_tables(text: str) -> list[tuple[str, list[str], list[str], list[list[str]]]]:
    """The markdown file's parts: ("h", heading), ("table", raw lines, header, rows) and
    ("p", paragraph), in order."""
    parts, table, para = [], [], []

    def flush():
        if table:
            cells = [[c.strip().replace("\\|", "|")
                      for c in re.split(r"(?<!\\)\|", line.strip()[1:].rstrip("|"))]
                     for line in table]
            body = [r for r in cells[1:] if not all(set(c) <= set("-: ") for c in r)]
            parts.append(("table", list(table), cells[0], body))
            table.clear()
        if para:
            parts.append(("p", " ".join(para)))
            para.clear()

    for line in text.splitlines():
        if line.startswith("|"):
            if para:
                flush()
            table.append(line)
            continue
        flush()
        if line.startswith("#"):
            parts.append(("h", line.lstrip("#").strip()))
        elif line.strip():
            para.append(line.strip())
    flush()
    return parts


class Claims:
    """The verdict lines of one claims file: (section heading, claim, verdict, raw line)."""

    def __init__(self, inputs: Inputs, name: str):
        self.name = name
        self.parts = md_tables(inputs.text(name))
        self.lines = []
        heading = ""
        for part in self.parts:
            if part[0] == "h":
                heading = part[1]
            elif part[0] == "table":
                header = [c.lower() for c in part[2]]
                if "claim" not in header or "verdict" not in header:
                    continue
                ci, vi = header.index("claim"), header.index("verdict")
                raw_rows = part[1][2:]
                for raw, row in zip(raw_rows, part[3]):
                    self.lines.append((heading, row[ci], row[vi], raw))
        if not self.lines:
            raise ReportError(f"{name} holds no claim | verdict table: rebuild it with "
                              f"{built_by(name)}")

    def section(self, word: str | None = None) -> str:
        """The heading of the first section whose heading holds ``word`` (default, or none
        does: the file's first section)."""
        headings = [h for h, _, _, _ in self.lines]
        return next((h for h in headings if word and word in h), headings[0])

    def pick(self, *words: str, section: str | None = None) -> list[tuple[str, str]]:
        """(claim, verdict) of the claims of ``section`` (default: the first) whose text holds
        every word."""
        heading = section or self.section()
        return [(c, v) for h, c, v, _ in self.lines
                if h == heading and all(w in c for w in words)]

    def first_section(self, *words: str) -> list[tuple[str, str]]:
        return self.pick(*words)

    def sentence(self, start: str) -> str | None:
        for part in self.parts:
            if part[0] == "p":
                for s in re.split(r"(?<=\.) ", part[1]):
                    if s.startswith(start):
                        return s
        return None


def verdict_items(claims: Claims, pairs: list[tuple[str, str]],
                  section: str | None = None) -> list[str]:
    where = code(claims.name) + (f" (\"{section}\")" if section else "")
    return [f"{where}: {claim}: **{verdict}**" for claim, verdict in pairs]


def quote(doc: Doc, key: str):
    where, fragments = PAPER_QUOTES[key]
    doc.quote(" [...] ".join(f'"{f}"' for f in fragments) + f" (paper, {where})")


def figure(doc: Doc, inputs: Inputs, name: str, alt: str):
    src = f"figures/{name}.png"
    if (inputs.root / src).is_file():
        doc.image(alt, src)
    else:
        doc.p(f"({src} is not built: {FIGURES.get(name, 'make ' + name)})")


def paper_value(key: str):
    return PAPER[key]["value"]


def paper_where(key: str) -> str:
    return PAPER[key]["where"]


def within(value: float, low: float, high: float) -> bool:
    return low <= value <= high


# --- the sections ------------------------------------------------------------------------------
class Report:
    def __init__(self, inputs: Inputs):
        self.inputs = inputs
        self.doc = Doc()
        self.summary: list[list[str]] = []   # item, the paper, verdict, section heading

    def add_summary(self, item: str, paper: str, verdict: str, heading: str):
        self.summary.append([item, paper, verdict, heading])

    # Fig. 6 ------------------------------------------------------------------------------------
    def fig6(self):
        inp, doc = self.inputs, self.doc
        heading = "Fig. 6: saturation against the half filling angle"
        t = inp.csv("results/fig6.csv").need("phi_deg", "saturation", "capillary_force_N",
                                             "rupture_distance_m")
        if not t.rows:
            raise ReportError("results/fig6.csv has no rows: rebuild it with make fig6")
        last = max(t.rows, key=lambda r: num(r["phi_deg"]))
        ours_s = num(last["saturation"])
        paper_s = paper_value("s_crit_percent")
        side = inp.sidecar("results/fig6.csv") or {}
        theta = (side.get("parameters") or {}).get("contact_angle_deg")
        doc.h(3, heading)
        quote(doc, "fig6")
        figure(doc, inp, "fig6", "Fig. 6, ours: saturation against the half filling angle")
        rows = [[f"S_crit = S(phi = {g(num(last['phi_deg']))} deg), where neighbouring bridges "
                 f"meet", percent(ours_s), f"{g(paper_s)} % ({paper_where('s_crit_percent')})",
                 g(ratio(100.0 * ours_s, paper_s))]]
        if theta is not None:
            rows.append(["contact angle theta (deg)", g(float(theta)),
                         f"{g(paper_value('contact_angle_deg'))} "
                         f"({paper_where('contact_angle_deg')})",
                         g(ratio(float(theta), paper_value('contact_angle_deg')))])
        first = min(t.rows, key=lambda r: num(r["phi_deg"]))
        rows.append([f"F_cap (Eq. 8) at phi = {g(num(first['phi_deg']))} deg and at S_crit (mN)",
                     f"{g(1e3 * num(first['capillary_force_N']))}, "
                     f"{g(1e3 * num(last['capillary_force_N']))}", "not given", "n/a"])
        rows.append(["rupture distance (Eq. 9) at S_crit (mm)",
                     g(1e3 * num(last["rupture_distance_m"])), "not given", "n/a"])
        doc.table(["quantity", "ours", "paper", "ratio"], rows)
        d = decimals(paper_s)
        rounded = round(100.0 * ours_s, d)
        same = f"{rounded:.{d}f}" == f"{paper_s:.{d}f}"
        phi = g(num(last["phi_deg"]))
        verdict = (f"S(phi = {phi} deg) of Eq. 4 is {percent(ours_s)}, ratio "
                   f"{g(ratio(100.0 * ours_s, paper_s))} to the paper's {g(paper_s)} %: " +
                   ("**equal to the paper's printed digits**." if same else
                    f"**differs in the paper's last printed digit**: rounded as the paper "
                    f"prints it, ours is {rounded:.{d}f} %, the paper's {g(paper_s)} %."))
        doc.p(f"**Verdict**: {verdict} Source: {code('results/fig6.csv')}.")
        self.add_summary("Fig. 6, S_crit", f"{g(paper_s)} %",
                         f"{percent(ours_s)} (ratio {g(ratio(100.0 * ours_s, paper_s))}; "
                         f"{'equal to' if same else 'differs in'} the paper's "
                         f"{'printed digits' if same else 'last printed digit'})", heading)

    # Fig. 10 -----------------------------------------------------------------------------------
    def fig10(self, claims: Claims):
        from postprocess.claims import _greater  # the claims' rule for two viscosities
        inp, doc = self.inputs, self.doc
        heading = "Fig. 10: size study (the cells of Table 2, dry)"
        mu, err = "apparent_viscosity_Pa_s", "apparent_viscosity_stderr_Pa_s"
        t = inp.csv("results/fig10.csv").need("case", "n_particles", "inertia_number", mu, err,
                                              "converged")
        by = {}
        grains = {}
        for r in t.rows:
            case = int(num(r["case"]))
            by.setdefault(case, {})[num(r["inertia_number"])] = r
            grains[case] = r["n_particles"]
        cases = sorted(by)
        doc.h(3, heading)
        quote(doc, "fig10")
        figure(doc, inp, "fig10", "Fig. 10, ours: apparent viscosity of the three cells")
        ref = paper_value("fig10_size_independent_case")
        if ref not in by:
            raise ReportError(f"results/fig10.csv has no case {ref} run: rebuild it with "
                              f"make sim-fig10")
        others = [c for c in cases if c != ref]
        header = ["I"] + [f"case {c} ({grains[c]} grains), mu (Pa s)" for c in cases] + \
                 [f"case {c} / case {ref}" for c in others]
        rows = []
        differ, agree = [], []
        for inertia in sorted(set().union(*(by[c] for c in cases))):
            row = [g(inertia)]
            for c in cases:
                r = by[c].get(inertia)
                row.append("" if r is None else pm(r[mu], r[err]) +
                           ("" if truth(r["converged"]) else " (open)"))
            for c in others:
                a, b = by[c].get(inertia), by[ref].get(inertia)
                if a is None or b is None:
                    row.append("")
                    continue
                row.append(g(ratio(num(a[mu]), num(b[mu]))))
                if c > ref:
                    x = {mu: num(a[mu]), err: num(a[err])}
                    y = {mu: num(b[mu]), err: num(b[err])}
                    (differ if _greater(x, y) or _greater(y, x) else agree).append(g(inertia))
            rows.append(row)
        doc.table(header, rows)
        doc.p("(open: the run reached its strain limit unconverged.)")
        rule = claims.sentence("Two viscosities differ") or "the rule of postprocess/claims.py"
        larger = [c for c in others if c > ref]
        if larger:
            held = not differ
            verdict = (f"size independence beyond case {ref}: "
                       f"**{'holds' if held else 'does not hold'}**"
                       f": case {', '.join(map(str, larger))} differs from case {ref} at "
                       f"I = {', '.join(differ) or 'none'} and agrees at "
                       f"I = {', '.join(agree) or 'none'} (the claims' rule, "
                       f"{code(claims.name)}: \"{rule}\")")
        else:
            held, verdict = None, f"size independence: not checked (no case larger than {ref})"
        items = [verdict] + verdict_items(claims, claims.first_section("falls as the shear rate"))
        doc.p(f"**Verdict** (source: {code('results/fig10.csv')}):")
        doc.ul(items)
        self.add_summary(f"Fig. 10, size independence beyond case {ref}", CLAIMED,
                         "not checked" if held is None else ("holds" if held else "does not hold"),
                         heading)
        for claim, verdict_ in claims.first_section("falls as the shear rate"):
            self.add_summary("Fig. 10, " + claim, CLAIMED, verdict_, heading)

    # Fig. 11 and Eq. 24 ------------------------------------------------------------------------
    def fig11(self, claims: Claims, table3: Table):
        inp, doc = self.inputs, self.doc
        heading = "Fig. 11 and Eq. 24: dry viscosity against shear rate and normal stress"
        mu = "apparent_viscosity_Pa_s"
        t = inp.csv("results/fig11.csv").need("saturation", "normal_stress_Pa", "inertia_number",
                                              mu, "ratio_to_paper")
        doc.h(3, heading)
        quote(doc, "fig11")
        A, B = PAPER_POWER_LAWS["paper-dry"]
        doc.p(f"Eq. 24 (base/paper.py): mu = {g(A)} I^-{g(B)} Pa s.")
        figure(doc, inp, "fig11", "Fig. 11, ours: dry apparent viscosity at three normal stresses")
        dry = next((r for r in table3.rows if num(r["saturation"]) == 0), None)
        if dry is None:
            raise ReportError("results/table3.csv has no dry row: rebuild it with make table3")
        rows, verdicts = self.law_rows(dry, "paper-dry", "Eq. 24")
        doc.p(f"Eq. 24 refitted on our dry runs at sigma = {dry['normal_stresses_Pa']} Pa "
              f"({dry['n_points']} runs, {code('results/table3.csv')}; A, B with their 95 % "
              f"intervals):")
        doc.table(["quantity", "ours", "paper", "ratio"], rows)
        per_stress = {}
        mismatch = 0
        for r in t.rows:
            if num(r["saturation"]) != 0:
                continue
            ours = num(r[mu])
            paper = float(paper_viscosity(0.0, num(r["inertia_number"])))
            q = ratio(ours, paper)
            if abs(q - num(r["ratio_to_paper"])) > 1e-6 * abs(q):
                mismatch += 1
            per_stress.setdefault(num(r["normal_stress_Pa"]), []).append(
                (num(r["inertia_number"]), q))
        rows = [[g(s), str(len(v)), f"{g(min(i for i, _ in v))} to {g(max(i for i, _ in v))}",
                 f"{g(min(q for _, q in v))} to {g(max(q for _, q in v))}"]
                for s, v in sorted(per_stress.items())]
        doc.p(f"Each dry run against Eq. 24 at its own I ({code('results/fig11.csv')}):")
        doc.table(["sigma (Pa)", "runs", "I", "ours / Eq. 24"], rows)
        if mismatch:
            doc.p(f"Note: the file's {code('ratio_to_paper')} differs from ours / Eq. 24 in "
                  f"{mismatch} rows.")
        pl = inp.csv("results/power_law_by_stress.csv").need("saturation", "normal_stress_Pa",
                                                              "A", "B", "n_points")
        rows = [[g(num(r["normal_stress_Pa"])), r["n_points"], g(r["A"]), g(ratio(num(r["A"]), A)),
                 g(r["B"]), g(ratio(num(r["B"]), B))]
                for r in pl.rows if num(r["saturation"]) == 0]
        if rows:
            doc.p(f"The power law fitted at each stress alone "
                  f"({code('results/power_law_by_stress.csv')}, dry):")
            doc.table(["sigma (Pa)", "runs", "A", f"A / {g(A)}", "B", f"B / {g(B)}"], rows)
        items = verdict_items(claims, claims.first_section("normal stress")) + verdicts
        doc.p("**Verdict**:")
        doc.ul(items)
        for claim, v in claims.first_section("normal stress"):
            self.add_summary("Fig. 11, " + claim, CLAIMED, v, heading)

    def law_rows(self, row: dict, key: str, label: str) -> tuple[list[list[str]], list[str]]:
        """quantity | ours | paper | ratio rows of A and B of one table3.csv row against the
        paper's law ``key``, and a verdict per coefficient: the paper's value inside our 95 %
        interval or not."""
        rows, verdicts = [], []
        s = num(row["saturation"])
        for i, coef in enumerate(("A", "B")):
            ours = num(row[coef])
            low, high = num(row[f"{coef}_ci95_low"]), num(row[f"{coef}_ci95_high"])
            paper = PAPER_POWER_LAWS[key][i]
            where = f"{coef}, {label}" + ("" if PAPER_SATURATIONS[key] == s else
                                         f" (ours at {sat_label(s)})")
            rows.append([where, f"{g(ours)} [{g(low)}, {g(high)}]", g(paper),
                         g(ratio(ours, paper))])
            inside = within(paper, low, high)
            verdicts.append(f"{where}: the paper's {g(paper)} is "
                            f"**{'inside' if inside else 'outside'}** our 95 % interval "
                            f"[{g(low)}, {g(high)}]")
        return rows, verdicts

    # Fig. 12 -----------------------------------------------------------------------------------
    def fig12(self, claims: Claims, cells: Claims):
        inp, doc = self.inputs, self.doc
        heading = ("Fig. 12: viscosity against saturation at I = "
                   f"{g(paper_value('fig12_inertia_number'))}")
        mu, err = "apparent_viscosity_Pa_s", "apparent_viscosity_stderr_Pa_s"
        t = inp.csv("results/fig12.csv").need("saturation", "normal_stress_Pa", "inertia_number",
                                              mu, err, "converged", "ratio_to_paper")
        doc.h(3, heading)
        quote(doc, "fig12")
        figure(doc, inp, "fig12", "Fig. 12, ours: apparent viscosity against saturation")
        i_paper = paper_value("fig12_inertia_number")
        rows, mismatch = [], 0
        inertias = sorted({num(r["inertia_number"]) for r in t.rows})
        for r in sorted(t.rows, key=lambda r: (num(r["normal_stress_Pa"]), num(r["saturation"]))):
            s, inertia = num(r["saturation"]), num(r["inertia_number"])
            ours = num(r[mu])
            key = paper_law_key(s)
            quantity = (f"mu at {sat_label(s)}, I = {g(inertia)}, sigma = "
                        f"{g(num(r['normal_stress_Pa']))} Pa")
            ours_text = pm(r[mu], r[err]) + ("" if truth(r["converged"]) else " (open)")
            if key is None:
                rows.append([quantity, ours_text, "no law", "n/a"])
                continue
            paper = float(paper_viscosity(s, inertia))
            q = ratio(ours, paper)
            if abs(q - num(r["ratio_to_paper"])) > 1e-6 * abs(q):
                mismatch += 1
            rows.append([quantity, ours_text, f"{g(paper)} ({paper_label(key)})", g(q)])
        doc.p(f"Ours against the paper's law at the same I and S ({code('results/fig12.csv')}; "
              f"mu in Pa s, +- one standard error; open: the run reached its strain limit "
              f"unconverged). The paper's Fig. 12 is at I = {g(i_paper)} "
              f"({paper_where('fig12_inertia_number')}) and sigma = "
              f"{g(PAPER_NORMAL_STRESS_PA)} Pa (base/paper.py); our runs are at I = "
              f"{', '.join(g(i) for i in inertias)}, sigma = "
              f"{', '.join(g(x) for x in sorted({num(r['normal_stress_Pa']) for r in t.rows}))}"
              f" Pa.")
        doc.table(["quantity", "ours", "paper", "ratio"], rows)
        if mismatch:
            doc.p(f"Note: the file's {code('ratio_to_paper')} differs from ours / paper in "
                  f"{mismatch} rows.")
        pairs = claims.first_section("S_crit")
        heading_periodic = cells.section("periodic")
        periodic = cells.pick("S_crit", section=heading_periodic)
        doc.p("**Verdict** (the paper's wall cell, then the file's section named):")
        doc.ul(verdict_items(claims, pairs) + verdict_items(cells, periodic, heading_periodic))
        for claim, v in pairs:
            self.add_summary("Fig. 12, " + claim, CLAIMED, v, heading)
        for claim, v in periodic:
            self.add_summary(f"Fig. 12, {code(cells.name)}: " + claim, CLAIMED, v, heading)

    # Fig. 13 -----------------------------------------------------------------------------------
    def fig13(self, claims: Claims):
        inp, doc = self.inputs, self.doc
        heading = "Fig. 13: viscosity against I at several saturations"
        mu = "apparent_viscosity_Pa_s"
        t = inp.csv("results/fig13.csv").need("saturation", "normal_stress_Pa", "inertia_number",
                                              mu)
        doc.h(3, heading)
        quote(doc, "fig13")
        figure(doc, inp, "fig13", "Fig. 13, ours: apparent viscosity against I")
        groups = {}
        for r in t.rows:
            s = num(r["saturation"])
            key = paper_law_key(s)
            ours, inertia = num(r[mu]), num(r["inertia_number"])
            q = ratio(ours, float(paper_viscosity(s, inertia))) if key else math.nan
            groups.setdefault((s, num(r["normal_stress_Pa"])), []).append((inertia, q, key))
        rows = []
        for (s, sigma), v in sorted(groups.items()):
            key = v[0][2]
            qs = [q for _, q, _ in v if math.isfinite(q)]
            rows.append([sat_label(s), g(sigma), str(len(v)),
                         f"{g(min(i for i, _, _ in v))} to {g(max(i for i, _, _ in v))}",
                         paper_label(key) if key else "no law",
                         f"{g(min(qs))} to {g(max(qs))}" if qs else "n/a"])
        doc.p(f"Each run against the paper's law at its own I ({code('results/fig13.csv')}):")
        doc.table(["saturation", "sigma (Pa)", "runs", "I", "paper's law", "ours / paper"], rows)
        pairs = claims.first_section("difference between saturations")
        doc.p("**Verdict**:")
        doc.ul(verdict_items(claims, pairs))
        for claim, v in pairs:
            self.add_summary("Fig. 13, " + claim, CLAIMED, v, heading)

    # Table 3 -----------------------------------------------------------------------------------
    def table3(self, t: Table):
        doc = self.doc
        heading = "Table 3: the power law mu = A I^-B per saturation"
        doc.h(3, heading)
        quote(doc, "table3")
        rows, verdicts, fit = [], [], []
        for r in sorted(t.rows, key=lambda r: num(r["saturation"])):
            s = num(r["saturation"])
            key = paper_law_key(s)
            if key is None:
                continue
            label = "Eq. 24" if key == "paper-dry" else paper_label(key)
            rr, vv = self.law_rows(r, key, label)
            rows += rr
            verdicts += vv
            fit.append([sat_label(s), r["n_points"], r["normal_stresses_Pa"], g(r["reduced_chi2"]),
                        r["at_bound"] or "none"])
            paper_text, ours_text = [], []
            for i, coef in enumerate(("A", "B")):
                ours, paper = num(r[coef]), PAPER_POWER_LAWS[key][i]
                inside = within(paper, num(r[f"{coef}_ci95_low"]), num(r[f"{coef}_ci95_high"]))
                paper_text.append(f"{coef} = {g(paper)}")
                ours_text.append(f"{coef} = {g(ours)} (ratio {g(ratio(ours, paper))}; the "
                                 f"paper's {'inside' if inside else 'outside'} our 95 % interval)")
            item = paper_label(key) + ("" if PAPER_SATURATIONS[key] == s else
                                       f" (ours at {sat_label(s)})")
            self.add_summary(item, ", ".join(paper_text), ", ".join(ours_text), heading)
        doc.p(f"Fitted on the runs of Fig. 13 ({code('results/table3.csv')}); ours with its 95 % "
              f"interval in brackets; the paper's from base/paper.py; ratio = ours / paper. The "
              f"paper's S >= S_crit law is compared with our saturated runs.")
        doc.table(["quantity", "ours", "paper", "ratio"], rows)
        mismatch = []
        for r in t.rows:
            key = paper_law_key(num(r["saturation"]))
            if key and {"paper_A", "paper_B"} <= set(t.columns):
                if (num(r["paper_A"]), num(r["paper_B"])) != PAPER_POWER_LAWS[key]:
                    mismatch.append(sat_label(num(r["saturation"])))
        if mismatch:
            doc.p(f"Note: the paper's A, B in results/table3.csv differ from base/paper.py at "
                  f"{', '.join(mismatch)}.")
        doc.p("The fits (the same file):")
        doc.table(["saturation", "runs", "sigma (Pa)", "reduced chi2", "parameter at a bound"],
                  fit)
        doc.p("**Verdict**: the paper's coefficient against our 95 % interval:")
        doc.ul(verdicts)
        self.table3_wall_free(heading)

    def table3_wall_free(self, heading: str):
        """Table 3 refitted in the wall-free cell (the power form of the saturation law)."""
        doc = self.doc
        t = self.inputs.csv("results/table3_wall_free.csv").need(
            "saturation", "paper_law", "n_points", "A", "A_ci95_low", "A_ci95_high", "B",
            "B_ci95_low", "B_ci95_high", "wall_cell_A", "wall_cell_B", "paper_A", "paper_B")
        rows = []
        for r in sorted(t.rows, key=lambda r: num(r["saturation"])):
            rows.append([sat_label(num(r["saturation"])), r["n_points"],
                         f"{g(num(r['A']))} [{g(num(r['A_ci95_low']))}, {g(num(r['A_ci95_high']))}]",
                         f"{g(num(r['B']))} [{g(num(r['B_ci95_low']))}, {g(num(r['B_ci95_high']))}]",
                         f"{g(num(r['wall_cell_A']))}, {g(num(r['wall_cell_B']))}",
                         f"{g(num(r['paper_A']))}, {g(num(r['paper_B']))}",
                         g(ratio(num(r["B"]), num(r["paper_B"])))])
        doc.p(f"The same power law in the wall-free periodic cell ({code('results/table3_wall_free.csv')}, "
              f"the `power` form of `make rheology` on the campaign's points, 95 % intervals), "
              f"beside the wall cell's and the paper's:")
        doc.table(["saturation", "points", "A (wall-free)", "B (wall-free)", "A, B (wall cell)",
                   "A, B (paper)", "B ratio to the paper"], rows)
        wet = [r for r in t.rows if 0 < num(r["saturation"]) < S_CRIT]
        if wet:
            low, high = min(num(r["B"]) for r in wet), max(num(r["B"]) for r in wet)
            paper_low = min(num(r["paper_B"]) for r in wet)
            paper_high = max(num(r["paper_B"]) for r in wet)
            self.add_summary("Table 3, B of the wet laws in the wall-free cell",
                             f"B = {g(paper_low)}-{g(paper_high)}",
                             f"B = {g(low)}-{g(high)}: tau/sigma nearly independent of I", heading)

    # Fig. 15 -----------------------------------------------------------------------------------
    def fig15(self):
        inp, doc = self.inputs, self.doc
        heading = "Fig. 15: dry column collapse against the experiment"
        t = inp.csv("results/fig15.csv").need("time_s", "runout_m", "runout_exp_m", "max_height_m")
        side = inp.sidecar("results/fig15.csv") or {}
        params = side.get("parameters") or {}
        doc.h(3, heading)
        quote(doc, "fig15")
        figure(doc, inp, "fig15", "Fig. 15, ours: free surfaces and runout of the dry column")
        outputs = fig15_outputs(t)
        if not outputs:
            raise ReportError("results/fig15.csv has no output times (max_height_m): rebuild it "
                              "with make sim-fig15")
        h0 = outputs[0][2]
        rows = []
        ls = params.get("slip_length_m")
        if ls is not None:
            rows.append(["slip length l_s (m)", g(float(ls)),
                         f"{g(paper_value('slip_length_m'))} ({paper_where('slip_length_m')})",
                         g(ratio(float(ls), paper_value("slip_length_m")))])
        times = [tt for tt, _, _, _ in outputs]
        for tt, runout, height, exp in outputs[1:]:
            rows.append([f"runout x_front - L0 at t = {g(tt)} s (m)", g(runout),
                         "measured: " + (g(exp) if math.isfinite(exp) else "none in the file"),
                         g(ratio(runout, exp)) if math.isfinite(exp) else "n/a"])
        for tt, runout, height, exp in outputs[1:]:
            rows.append([f"highest surface point h_max / h0 at t = {g(tt)} s", g(height / h0),
                         "not given", "n/a"])
        paper_times = paper_value("fig15_times_s")
        doc.p(f"Ours at the output times of {code('results/fig15.csv')} (t = "
              f"{', '.join(g(x) for x in times)} s; the paper's panels are at t = "
              f"{', '.join(g(x) for x in paper_times)} s, {paper_where('fig15_times_s')}); "
              f"rheology {params.get('rheology', {}).get('name', 'n/a')} "
              f"({params.get('material', 'n/a')}); h0 = {g(h0)} m.")
        doc.table(["quantity", "ours", "paper", "ratio"], rows)
        missing = [x for x in paper_times if not any(abs(x - tt) < 1e-9 for tt in times)]
        if missing:
            doc.p(f"Note: no output at the paper's t = {', '.join(g(x) for x in missing)} s.")
        measured = [exp for _, _, _, exp in outputs[1:] if math.isfinite(exp)]
        why = side.get("runout_exp_m")
        if measured:
            verdict = "compared with the measured runout in the table above"
            short = "see the ratios"
        else:
            verdict = ("**not checked**: the file has no measured runout (column "
                       f"{code('runout_exp_m')} is empty)" +
                       (f"; its sidecar says: \"{why}\"" if isinstance(why, str) else ""))
            short = "not checked: no measured runout"
        doc.p(f"**Verdict**: runout close to the experiment: {verdict}. Variants: "
              f"[Collapse comparisons](#{slug(COLLAPSE_HEADING)}).")
        self.add_summary("Fig. 15, runout close to the experiment", CLAIMED, short, heading)

    # Fig. 17 -----------------------------------------------------------------------------------
    def fig17(self):
        inp, doc = self.inputs, self.doc
        heading = "Fig. 17: trapezoid collapses from dry to saturated"
        t = inp.csv("results/fig17.csv").need("case", "saturation", "bulk_density_kg_m3",
                                              "runout_m", "collapsed_area_m2", "final_time_s",
                                              "stopped_by")
        side = inp.sidecar("results/fig17.csv") or {}
        doc.h(3, heading)
        quote(doc, "fig17")
        order = paper_value("fig17_order")
        doc.p("The paper's order (" + paper_where("fig17_order") + "): " +
              " < ".join(f"X({case_label(k)})" for k in order) +
              ", and the same for the collapsed area.")
        figure(doc, inp, "fig17", "Fig. 17, ours: final shapes of the trapezoid")
        rows = [[r["case"], sat_label(num(r["saturation"])), g(r["bulk_density_kg_m3"]),
                 g(r["runout_m"]), g(r["collapsed_area_m2"]), g(r["final_time_s"]), r["stopped_by"]]
                for r in t.rows]
        doc.p(f"Ours ({code('results/fig17.csv')}; the paper gives no number):")
        doc.table(["case", "saturation", "bulk density, Eq. 26 (kg/m3)", "runout X (m)",
                   "collapsed area (m2)", "final time (s)", "stopped by"], rows)
        params = side.get("parameters") or {}
        cells = {k: (params.get(k) or {}).get("cells_per_metre") for k in order}
        links, summary = ordering({r["case"]: r for r in t.rows}, order,
                                  {k: 1.0 / c if c else None for k, c in cells.items()})
        doc.p("**Verdict**, link by link (a runout below one mesh cell, or a collapsed area below "
              "one cell's area, is not resolved: that column did not move; the cell size is the "
              "sidecar's 1 / cells_per_metre):")
        doc.table(["the paper", "runout", "collapsed area"], links)
        self.add_summary("Fig. 17, runout and area order", CLAIMED, summary, heading)
        self.fig17_own_grains(order)

    def fig17_own_grains(self, paper_order):
        """Fig. 17 asked of the project's own grains: the trapezoid in DEM and in the continuum
        with the periodic cell's law (results/fig17_dem.csv, fig17_own_law.csv), if run."""
        inp, doc = self.inputs, self.doc
        heading = "Fig. 17 with the project's grains: DEM and the periodic cell's law"
        doc.h(3, heading)
        names = {"DEM": "results/fig17_dem.csv", "continuum, own law": "results/fig17_own_law.csv"}
        absent = [name for name in names.values() if not inp.exists(name)]
        if absent:
            doc.p("Not present (built by `make collapse-dem-vs-continuum` once the trapezoids of "
                  "`make sim-fig17-dem` have run): " + ", ".join(code(a) for a in absent) + ".")
            return
        doc.p("The Fig. 16 trapezoid scaled to 1 mm grains (base 40 d, crest and height 20 d) in "
              "DEM (`yade_scripts/collapse/fig17_dem.table`) and the same trapezoid in the "
              "continuum solver with the periodic cell's law at each S (`results/rheology.json`, "
              "`isph_fenicsx/dem_comparison.py`). Runout X = L - L0 by each code's own front; a "
              "runout below the resolution (a grain, a cell) or an area below its square is not "
              "resolved.")
        for source, name in names.items():
            t = inp.csv(name).need("case", "saturation", "runout_m", "runout_h1d_m",
                                   "collapsed_area_m2", "resolution_m")
            own = {r["case"]: r for r in t.rows}
            by_case = {key: own[case] for key, case in OWN_CASE.items() if case in own}
            doc.p(f"**{source}** ({code(name)}):")
            doc.table(["case", "saturation", "runout X (m)", "X where h < 1 d (m)",
                       "collapsed area (m2)", "resolution (m)"],
                      [[r["case"], sat_label(num(r["saturation"])), g(r["runout_m"]),
                        g(r["runout_h1d_m"]), g(r["collapsed_area_m2"]), g(r["resolution_m"])]
                       for r in t.rows])
            links, summary = ordering(by_case, paper_order,
                                      {k: num(r["resolution_m"]) for k, r in by_case.items()})
            doc.p(f"**Verdict, {source}**, the paper's order link by link:")
            doc.table(["the paper", "runout", "collapsed area"], links)
            dry = num(own["dry"]["collapsed_area_m2"]) if "dry" in own else math.nan
            wet = [r for r in t.rows if r["case"] not in ("dry", "saturated")]
            if wet and dry > 0:
                doc.p("Collapsed areas of the pendular runs against the dry one's: " + ", ".join(
                    f"{r['case']} {100 * num(r['collapsed_area_m2']) / dry:.2g} %" for r in wet) +
                    "; where their runouts are below the resolution, these areas are the settling "
                    "of a face that stands, so the links between them compare that settling.")
            self.add_summary(f"Fig. 17 order, {source} (own grains)", CLAIMED, summary, heading)

    # claims ------------------------------------------------------------------------------------
    def claims_section(self, files: list[Claims]):
        doc = self.doc
        doc.h(2, "The claims, verbatim")
        doc.p("Each claims file as it stands (verdict lines and their numbers, Pa s), with its "
              "headings and notes.")
        for claims in files:
            doc.h(3, code(claims.name))
            for part in claims.parts:
                if part[0] == "h":
                    doc.h(4, part[1])
                elif part[0] == "table":
                    doc.table(part[2], part[3], raw=part[1])
                else:
                    doc.p(part[1])

    # rheology.json -----------------------------------------------------------------------------
    def stress_split(self):
        """The wet runs' stresses split into the contacts' and the bridges' parts."""
        doc = self.doc
        t = self.inputs.csv("results/saturation_law_stress_split.csv").need(
            "saturation", "contact_friction_ratio_to_dry", "capillary_normal_stress_over_rumpf",
            "capillary_shear_stress_over_rumpf")
        rows = []
        for S in sorted({num(r["saturation"]) for r in t.rows}):
            at = [r for r in t.rows if num(r["saturation"]) == S]

            def span(name):
                values = [num(r[name]) for r in at]
                return f"{g(min(values), 3)}-{g(max(values), 3)}"
            rows.append([sat_label(S), str(len(at)), span("capillary_normal_stress_over_rumpf"),
                         span("contact_friction_ratio_to_dry"),
                         span("capillary_shear_stress_over_rumpf")])
        doc.p(f"The wet runs' stress split ({code('results/saturation_law_stress_split.csv')}): the "
              f"bridges' normal stress against Rumpf's sigma_R = phi Z_b F_cap / (pi d^2), the "
              f"contacts' friction tau_cont / sigma_cont against the dry mu(I) at their own inertia "
              f"number, and the bridges' shear stress over sigma_R (ranges over the points):")
        doc.table(["saturation", "points", "-sigma_cap / sigma_R", "contact friction / dry mu(I_c)",
                   "tau_cap / sigma_R"], rows)

    def rheology(self):
        inp, doc = self.inputs, self.doc
        name = "results/rheology.json"
        data = inp.json(name)
        doc.h(2, RHEOLOGY_HEADING)
        if not isinstance(data, dict):
            raise ReportError(f"{name} is not a JSON object: rebuild it with make rheology")
        version = data.get("schema_version")
        kind = data.get("kind")
        doc.p(f"{code(name)}: " +
              (f"schema_version {render_value(version)}" if version is not None
               else "no `schema_version` (the unversioned file)") +
              (f", kind {render_value(kind)}" if kind is not None else "") + ".")
        top = [[k, render_value(v)] for k, v in data.items()
               if k not in ("laws", "provenance", "schema_version", "kind", "validity")]
        if top:
            doc.table(["key", "value"], top)
        laws = data.get("laws")
        law_items = (list(laws.items()) if isinstance(laws, dict) else
                     [(str(i), law) for i, law in enumerate(laws)] if isinstance(laws, list)
                     else [])
        validity = []
        if "validity" in data:
            validity.append(f"the whole file: {render_value(data['validity'])}")
        if law_items:
            columns = []
            for _, law in law_items:
                for k in (law if isinstance(law, dict) else {}):
                    if k not in columns and k != "validity" and not (
                            k in data and all(isinstance(l, dict) and l.get(k) == data[k]
                                              for _, l in law_items)):
                        columns.append(k)
            rows = []
            for key, law in law_items:
                law = law if isinstance(law, dict) else {"value": law}
                rows.append([key] + [render_value(law.get(c, "")) for c in columns])
                if "validity" in law:
                    validity.append(f"law {key}: {render_value(law['validity'])}")
            doc.p(f"Its laws ({len(law_items)}; keys the laws share with the file's top level "
                  f"are in the table above):")
            doc.table(["law"] + columns, rows)
        if validity:
            doc.p("Validity domain, as the file states it:")
            doc.ul(validity)
            self.add_summary("rheology.json, validity domain", "not given",
                             "stated (" + str(len(validity)) + " entries)", RHEOLOGY_HEADING)
        else:
            self.add_summary("rheology.json, validity domain", "not given",
                             "none stated", RHEOLOGY_HEADING)
            doc.p("**The file states no validity domain** (no `validity` key): the law carries "
                  "no range of I, sigma or S within which it may be used.")
        rows = []
        d = data.get("grain_diameter_m")
        if isinstance(d, (int, float)):
            paper_d = 2.0 * paper_value("particle_radius_m")
            rows.append(["grain diameter d in I (m)", g(d),
                         f"{g(paper_d)} (2R, {paper_where('particle_radius_m')})",
                         g(ratio(d, paper_d))])
        rho = data.get("grain_density_kg_m3")
        if isinstance(rho, (int, float)):
            paper_rho = paper_value("particle_density_kg_m3")
            rows.append(["grain density in I (kg/m3)", g(rho),
                         f"{g(paper_rho)} ({paper_where('particle_density_kg_m3')})",
                         g(ratio(rho, paper_rho))])
        if rows:
            doc.table(["quantity", "ours", "paper", "ratio"], rows)

    # collapse comparisons ----------------------------------------------------------------------
    def collapses(self):
        inp, doc = self.inputs, self.doc
        doc.h(2, COLLAPSE_HEADING)
        base_t = inp.csv("results/fig15.csv").need("time_s", "runout_m", "max_height_m")
        base_side = inp.sidecar("results/fig15.csv") or {}
        base_out = fig15_outputs(base_t)
        times = [tt for tt, _, _, _ in base_out[1:]]
        doc.p(f"Fig. 15 with one setting changed at a time: runout x_front - L0 (m) and "
              f"h_max / h0 at the output times (each file's own rows; the change is read from "
              f"the sidecars' parameters against {code('results/fig15.csv')}'s).")
        header = ["file", "change"] + [f"runout at {g(x)} s" for x in times] + \
                 [f"h_max / h0 at {g(times[-1])} s"] if times else ["file", "change"]
        rows = [[code("results/fig15.csv"), "none (the committed run)"] +
                fig15_cells(base_out, times)]
        absent = []
        for stem in FIG15_VARIANTS:
            name = f"results/{stem}.csv"
            if not inp.exists(name):
                absent.append(name)
                continue
            t = inp.csv(name).need("time_s", "runout_m", "max_height_m")
            side = inp.sidecar(name) or {}
            rows.append([code(name), changes(base_side.get("parameters") or {},
                                             side.get("parameters") or {})] +
                        fig15_cells(fig15_outputs(t), times))
        doc.table(header, rows)
        figure(doc, inp, "fig15_variants", "Fig. 15 variants, ours")
        base17 = inp.csv("results/fig17.csv").need("case", "runout_m", "collapsed_area_m2")
        by_case = {r["case"]: r for r in base17.rows}
        for stem in FIG17_VARIANTS:
            name = f"results/{stem}.csv"
            if not inp.exists(name):
                absent.append(name)
                continue
            t = inp.csv(name).need("case", "runout_m", "collapsed_area_m2", "final_time_s",
                                   "stopped_by")
            side = inp.sidecar(name) or {}
            base_params = (inp.sidecar("results/fig17.csv") or {}).get("parameters") or {}
            params = side.get("parameters") or {}
            rows = []
            for r in t.rows:
                b = by_case.get(r["case"])
                rows.append([r["case"], changes(base_params.get(r["case"], {}),
                                                params.get(r["case"], {})),
                             g(r["runout_m"]), g(b["runout_m"]) if b else "n/a",
                             g(r["collapsed_area_m2"]), g(b["collapsed_area_m2"]) if b else "n/a",
                             g(r["final_time_s"]), r["stopped_by"]])
            doc.p(f"Fig. 17 with the viscosity cap changed ({code(name)} against "
                  f"{code('results/fig17.csv')}):")
            doc.table(["case", "change", "runout X (m)", "X, committed run (m)",
                       "collapsed area (m2)", "area, committed run (m2)", "final time (s)",
                       "stopped by"], rows)
            figure(doc, inp, stem, f"{stem}, ours")
        if absent:
            doc.p("Not present (built by " + ISPH_README + "): " +
                  ", ".join(code(a) for a in absent) + ".")
        doc.p("The discussion of these runs is in "
              "[isph_fenicsx/README.md](isph_fenicsx/README.md).")

    # DEM collapses ----------------------------------------------------------------------------
    def dem_collapses(self):
        """The DEM collapses beside the continuum with the periodic cell's law, the dry runout
        target (``base.targets``) and the dry runout law (results/collapse_dem_vs_continuum.csv,
        collapse_runout_law.csv)."""
        inp, doc = self.inputs, self.doc
        heading = "DEM collapses beside the continuum: same grains, same columns"
        doc.h(3, heading)
        t = inp.csv("results/collapse_dem_vs_continuum.csv").need(
            "run_id", "aspect_ratio", "saturation", "column_length_m", "crest_length_m",
            "grain_diameter_m", "cohesion_number", "dem_at_rest",
            *(f"{side}{suffix}" for suffix in FRONTS
              for side in ("dem_runout", "continuum_runout", "continuum_over_dem")))

        def ratio(r, suffix):
            """continuum / DEM, or "neither moved" when both runouts are below a grain."""
            grain = num(r["grain_diameter_m"]) / num(r["column_length_m"])
            if max(abs(num(r[f"{side}_runout{suffix}"])) for side in ("dem", "continuum")) < grain:
                return "neither moved"
            return g(r[f"continuum_over_dem{suffix}"], 3)

        doc.p("Each DEM column collapse of `runs/collapse_dem/` run again in the continuum solver "
              "as the same column of the same grains with the law of `results/rheology.json` "
              "(`isph_fenicsx/dem_comparison.py`). Final runout (L - L0) / L0 by each code's own "
              "front and where the profile falls below 1 d and 2 d (the common fronts), and "
              "continuum / DEM (\"neither moved\": both runouts below a grain diameter):")
        doc.table(["run", "a", "S", "shape", "c / (rho g H0)", "DEM at rest",
                   *(f"DEM, {label}" for label in FRONTS.values()),
                   *(f"continuum / DEM, {label}" for label in FRONTS.values())],
                  [[code(r["run_id"]), g(r["aspect_ratio"]), sat_label(num(r["saturation"])),
                    "rectangle" if is_rectangle(r) else "trapezoid", g(r["cohesion_number"], 2),
                    r["dem_at_rest"], *(g(r[f"dem_runout{suffix}"], 3) for suffix in FRONTS),
                    *(ratio(r, suffix) for suffix in FRONTS)] for r in t.rows])
        figure(doc, inp, "collapse_dem_vs_continuum", "DEM collapses beside the continuum")
        self.standing_faces(t, ratio)
        self.law_scan()
        self.cohesion_below_domain()
        dry = [r for r in t.rows if is_dry_rectangle(r)]
        aspect = sorted({num(r["aspect_ratio"]) for r in dry})
        missing = ", ".join(f"{a:g}" for a in DRY_RUNOUT_ASPECT_RATIOS if a not in aspect)
        tolerance = f"{100 * DRY_RUNOUT_TOLERANCE:g} %"

        def within(suffix):
            ratios = {g(r["aspect_ratio"]): num(r[f"continuum_over_dem{suffix}"]) for r in dry}
            met = sum(abs(x - 1) <= DRY_RUNOUT_TOLERANCE for x in ratios.values())
            return (f"{FRONTS[suffix]}: {met} of {len(ratios)} within (" +
                    ", ".join(f"a = {a}: {g(x, 3)}" for a, x in ratios.items()) + ")")

        verdict = within(DRY_RUNOUT_FRONT) + (f"; a = {missing} not compared" if missing else "")
        others = "; ".join(within(suffix) for suffix in FRONTS if suffix != DRY_RUNOUT_FRONT)
        doc.p(f"**The target**: the dry final runout within {tolerance} at a = "
              f"{', '.join(f'{a:g}' for a in DRY_RUNOUT_ASPECT_RATIOS)}, judged on the front "
              f"{FRONTS[DRY_RUNOUT_FRONT]} (`base/targets.py` says why). Dry rectangles: "
              f"{verdict}. By the other fronts: {others}.")
        self.add_summary(f"DEM collapse: continuum's dry runout within {tolerance} of the DEM's",
                         "no such check (the project's target)",
                         f"{verdict}; {others}", heading)
        laws = inp.csv("results/collapse_runout_law.csv").need(
            "source", "front", "n_columns", "aspect_ratios", "prefactor", "exponent",
            "exponent_low", "exponent_high")
        exponent, spread = WIDE_CHANNEL_EXPONENT
        doc.p("The dry runout law X = lam a^alpha on those rectangles "
              f"({code('results/collapse_runout_law.csv')}; the 95 % interval of alpha from three "
              f"aspect ratios on), beside {WIDE_CHANNEL_SOURCE}: alpha = {exponent} +- {spread} "
              "in wide channels, the prefactor material-dependent:")
        doc.table(["code", "front", "columns (a)", "lam", "alpha", "alpha, 95 %"],
                  [[r["source"], r["front"], f"{r['n_columns']} ({r['aspect_ratios']})",
                    g(r["prefactor"], 3), g(r["exponent"], 3),
                    f"[{g(r['exponent_low'], 3)}, {g(r['exponent_high'], 3)}]"]
                   for r in laws.rows])

    def standing_faces(self, t: Table, ratio):
        """The cohesive columns against the vertical-cut bounds of their law (``ratio``: the
        comparison's continuum / DEM cell, "neither moved" when neither did)."""
        doc = self.doc
        t.need("column_height_m", "cohesion_Pa", "standing_face_height_low_m",
               "standing_face_height_high_m")
        wet = [r for r in t.rows if num(r["cohesion_Pa"]) > 0]
        if not wet:
            return
        doc.p("The cohesive columns beside the heights below which a vertical face of their law "
              "stands (the law's Mohr-Coulomb equivalent in plane strain, sin(phi) = mu_s and "
              "c' = c / cos(phi): the soil-mechanics bounds for an unsupported vertical cut, the "
              "Rankine tension crack below, Culmann's wedge above; "
              "`dem_comparison.standing_face_heights`):")

        def expected(r):
            h0 = num(r["column_height_m"])
            if h0 < num(r["standing_face_height_low_m"]):
                return "stands"
            return "fails" if h0 > num(r["standing_face_height_high_m"]) else "may stand or fail"

        doc.table(["run", "a", "S", "c (Pa)", "H0 (m)", "stands below (m)", "fails above (m)",
                   "expected", "continuum / DEM, own fronts"],
                  [[code(r["run_id"]), g(r["aspect_ratio"]), sat_label(num(r["saturation"])),
                    g(r["cohesion_Pa"], 3), g(r["column_height_m"], 3),
                    g(r["standing_face_height_low_m"], 3), g(r["standing_face_height_high_m"], 3),
                    expected(r), ratio(r, "")] for r in wet])

    def law_scan(self):
        """One DEM column beside its continuum twin with the law changed
        (results/collapse_dem_law_scan.csv, ``campaign.sim_law_scan``)."""
        inp, doc = self.inputs, self.doc
        t = inp.csv("results/collapse_dem_law_scan.csv").need(
            "run_id", "variant", "cohesion_Pa", "cohesion_number", "column_height_m",
            "standing_face_height_low_m", "standing_face_height_high_m", "time_tau",
            "dem_runout", "continuum_runout", "continuum_height_ratio")
        first = t.rows[0]
        bounds = next(filter(None, map(critical_cohesions, t.rows)), None)
        limit = ("" if bounds is None else f" Below c = {g(bounds[1], 3)} Pa its face must fail "
                 f"(Culmann's wedge with the law's friction), below {g(bounds[0], 3)} Pa it may "
                 "(the Rankine crack).")
        doc.p(f"The law scan ({code('results/collapse_dem_law_scan.csv')}, "
              f"`make collapse-dem-law-scan`): the DEM column {code(first['run_id'])} "
              f"(runout {g(first['dem_runout'], 3)} at {g(first['time_tau'], 2)} tau) beside its "
              "continuum twin with the law as fitted and changed (a tensile strength sigma_t: "
              "the cohesion lost from p = 0 to p = -sigma_t; `rheology.Regularisation`)." + limit)
        doc.table(["law", "c (Pa)", "c / (rho g H0)", "continuum runout", "continuum H_f / H0"],
                  [[r["variant"], g(r["cohesion_Pa"], 3), g(r["cohesion_number"], 2),
                    g(r["continuum_runout"], 3), g(r["continuum_height_ratio"], 3)]
                   for r in t.rows])
        figure(doc, inp, "collapse_dem_law_scan", "the continuum's runout against its cohesion")

    def cohesion_below_domain(self):
        """The periodic cell's cohesion below P* = 2 (results/cohesion_vs_stress.csv,
        ``postprocess.low_pressure``) and the law scan's column with that cohesion, c(p)
        (results/collapse_dem_law_scan_cohesion_curve.csv)."""
        inp, doc = self.inputs, self.doc
        t = inp.csv("results/cohesion_vs_stress.csv").need(
            "normal_stress_Pa", "reduced_pressure", "inertia_number", "cohesion_Pa",
            "cohesion_error_Pa", "law_cohesion_Pa")
        inertia = sorted({num(r["inertia_number"]) for r in t.rows})
        stresses = sorted({num(r["normal_stress_Pa"]) for r in t.rows})
        cell = {(num(r["normal_stress_Pa"]), num(r["inertia_number"])): r for r in t.rows}
        reduced = {num(r["normal_stress_Pa"]): r["reduced_pressure"] for r in t.rows}

        def value(sigma, i):
            r = cell.get((sigma, i))
            return "" if r is None else f"{g(r['cohesion_Pa'], 3)} +- {g(r['cohesion_error_Pa'], 2)}"
        doc.p(f"The cohesion the periodic cell measures at S = 20 % below the law's domain "
              f"({code('results/cohesion_vs_stress.csv')}, `make cohesion-vs-stress`): "
              "c = (tau/sigma - mu_dry) sigma, the wet point over the dry one at the same sigma "
              f"and I; the law's c = {g(t.rows[0]['law_cohesion_Pa'], 3)} Pa.")
        doc.table(["sigma (Pa)", "P*", *(f"c at I = {i:g} (Pa)" for i in inertia)],
                  [[g(sigma), g(reduced[sigma], 2), *(value(sigma, i) for i in inertia)]
                   for sigma in stresses])
        figure(doc, inp, "cohesion_vs_stress", "the cohesion against the normal stress")
        scan = inp.csv("results/collapse_dem_law_scan_cohesion_curve.csv").need(
            "run_id", "variant", "cohesion_curve_Pa", "dem_runout", "continuum_runout",
            "continuum_height_ratio", "dem_height_ratio")
        doc.p(f"The same DEM column beside its continuum twin with that cohesion "
              f"({code('results/collapse_dem_law_scan_cohesion_curve.csv')}, "
              "`make collapse-dem-cohesion-curve`: c(p) the measured mean over the inertia "
              "numbers every stress has, pairs p:c in Pa, the law's c from P* = 2 up):")
        doc.table(["law", "c(p) (p:c, Pa)", "continuum runout", "DEM runout",
                   "continuum H_f / H0", "DEM H_f / H0"],
                  [[r["variant"], r["cohesion_curve_Pa"] or "constant", g(r["continuum_runout"], 3),
                    g(r["dem_runout"], 3), g(r["continuum_height_ratio"], 3),
                    g(r["dem_height_ratio"], 3)] for r in scan.rows])

    # cost --------------------------------------------------------------------------------------
    def cost(self):
        inp, doc = self.inputs, self.doc
        doc.h(2, "Cost")
        t = inp.csv("results/campaign_cost.csv").need("table", "rows", "done", "started", "to_do",
                                                      "wall_time_done_h", "estimate_to_do_h",
                                                      "unknown_rows")
        doc.p(f"The campaign per batch table ({code('results/campaign_cost.csv')}: one job's wall "
              f"time; a row two tables share counts in both, the last row counts it once):")
        doc.table(["table", "rows", "done", "started", "to do", "wall time done (h)",
                   "estimate to do (h)", "rows with no estimate"],
                  [[r["table"], r["rows"], r["done"], r["started"], r["to_do"],
                    g(r["wall_time_done_h"], 3), g(r["estimate_to_do_h"], 3), r["unknown_rows"]]
                   for r in t.rows])
        bench = inp.text("BENCHMARKS.md")
        rows = benchmarks_campaign(bench, t)
        if rows:
            doc.p(f"{code('BENCHMARKS.md')} (\"Campaign cost so far\") against the file, each "
                  f"figure rounded as BENCHMARKS.md prints it:")
            doc.table(["BENCHMARKS.md row", "BENCHMARKS.md: done / all, h done, h to do",
                       "campaign_cost.csv", "agree"], rows)
        else:
            doc.p(f"{code('BENCHMARKS.md')} has no \"Campaign cost so far\" table to compare.")
        c = inp.csv("results/bench_contact.csv").need("saturation", "grains",
                                                      "particle_steps_per_s",
                                                      "real_interactions")
        speeds = {}
        for r in c.rows:
            speeds.setdefault(num(r["saturation"]), []).append(r)
        dry = statistics.median(num(r["particle_steps_per_s"]) for r in speeds.get(0.0, [])) \
            if 0.0 in speeds else math.nan
        rows = []
        for s, rs in sorted(speeds.items()):
            med = statistics.median(num(r["particle_steps_per_s"]) for r in rs)
            rows.append([sat_label(s), rs[0]["grains"], str(len(rs)), g(med, 3),
                         g(ratio(dry, med), 3), rs[0]["real_interactions"]])
        doc.p(f"The contact law, a periodic assembly ({code('results/bench_contact.csv')}; "
              f"median of the repeats):")
        doc.table(["law", "grains", "repeats", "particle-steps/s", "cost vs dry",
                   "real interactions"], rows)
        rows = []
        for name in ("results/bench_shear_cell.csv", "results/bench_shear_cell_nz5.csv",
                     "results/bench_periodic_cell.csv"):
            b = inp.csv(name).need("n_z", "saturation", "threads", "spheres", "steps", "wall_s",
                                   "particle_steps_per_s")
            for r in b.rows:
                rows.append([code(name), r.get("cell", "walls"), r["n_z"],
                             sat_label(num(r["saturation"])), r["threads"], r["spheres"],
                             g(r["particle_steps_per_s"], 3),
                             g(num(r["steps"]) / num(r["wall_s"]), 3)])
        doc.p("The shear cells, I as in each file (the machine quiet during the measurement, "
              "BENCHMARKS.md):")
        doc.table(["file", "cell", "n_z", "saturation", "threads", "spheres", "particle-steps/s",
                   "steps/s"], rows)
        doc.p("What limits a run and the dearest runs: [BENCHMARKS.md](BENCHMARKS.md).")

    # provenance --------------------------------------------------------------------------------
    def provenance(self):
        inp, doc = self.inputs, self.doc
        doc.h(2, "Provenance")
        doc.p("Every file this report quotes, with the git commit and date of its provenance "
              "sidecar (`<name>.provenance.json`; +dirty or dirty: the working tree had "
              "uncommitted code changes then).")
        rows = []
        for name in sorted(inp.read):
            side = inp.sidecar(name)
            where = code(name[:-len(Path(name).suffix)] + ".provenance.json") if side else "none"
            if side is None and name.endswith(".json"):
                data = inp.json(name)
                embedded = data.get("provenance") if isinstance(data, dict) else None
                if isinstance(embedded, dict):
                    side, where = embedded, "embedded `provenance`"
            if side is None:
                note = "committed document" if not name.startswith("results/") else "no sidecar"
                rows.append([code(name), where, note, "", ""])
                continue
            commit = str(side.get("git_commit", "not recorded"))
            dirty = side.get("git_dirty")
            rows.append([code(name), where, commit,
                         "yes" if dirty is True or commit.endswith("+dirty") else
                         ("no" if dirty is False or "git_commit" in side else ""),
                         str(side.get("date_utc", "not recorded"))])
        doc.table(["file", "sidecar", "git commit", "dirty", "date (UTC)"], rows)

    # the whole ---------------------------------------------------------------------------------
    def build(self) -> Doc:
        inp = self.inputs
        for name in BUILT_BY:   # every input present before anything is read
            if not inp.exists(name):
                raise ReportError(f"{name} is missing: build it with {built_by(name)}")
        claims = Claims(inp, "results/claims.md")
        cells = Claims(inp, "results/cells_claims.md")
        true3d = Claims(inp, "results/true3d_claims.md")
        campaign = Claims(inp, "results/saturation_law_claims.md")
        table3 = inp.csv("results/table3.csv").need(
            "saturation", "n_points", "normal_stresses_Pa", "reduced_chi2", "at_bound",
            "A", "A_ci95_low", "A_ci95_high", "B", "B_ci95_low", "B_ci95_high")

        body = Report(inp)
        body.doc.h(2, "The paper's figures and tables beside ours")
        for section, write in (
                ("Fig. 6", body.fig6), ("Fig. 10", lambda: body.fig10(claims)),
                ("Fig. 11", lambda: body.fig11(claims, table3)),
                ("Fig. 12", lambda: body.fig12(claims, cells)),
                ("Fig. 13", lambda: body.fig13(claims)), ("Table 3", lambda: body.table3(table3)),
                ("Fig. 15", body.fig15), ("Fig. 17", body.fig17),
                ("claims", lambda: body.claims_section([claims, cells, campaign, true3d])),
                ("rheology", body.rheology), ("stress split", body.stress_split),
                ("collapses", body.collapses), ("DEM collapses", body.dem_collapses),
                ("cost", body.cost),
                ("provenance", body.provenance)):
            read = len(inp.read)
            try:
                write()
            except CellError as err:
                files = ", ".join(inp.read[read:]) or "its inputs"
                raise ReportError(f"{section} section ({files}): {err}: rebuild the file") \
                    from None

        doc = self.doc
        doc.h(1, TITLE)
        doc.p("The study reproduced: \"Development of a saturation-based mu(I)-rheology for wet "
              "granular materials using discrete element method\". Written by "
              "`/usr/bin/python3 -m postprocess.report` from the committed files in `results/` "
              "and `BENCHMARKS.md`; it runs no simulation and refits nothing. Every number is "
              "read from the file named beside it, or is the paper's own value: Eq. 24 and "
              "Table 3 from `base/paper.py`, the others from `PAPER` in "
              "`postprocess/report.py`, with the paper's section. Ratios are ours / paper. The "
              "commits and dates of the files are in [Provenance](#provenance).")
        doc.h(2, "What holds")
        doc.table(["item", "the paper", "ours", "section"],
                  [[item, paper, verdict, f"[{heading.split(':')[0]}](#{slug(heading)})"]
                   for item, paper, verdict, heading in body.summary])
        doc.p("Sections: " + ", ".join(
            f"[{h}](#{slug(h)})" for h in ("The paper's figures and tables beside ours",
                                           "The claims, verbatim", RHEOLOGY_HEADING,
                                           COLLAPSE_HEADING, "Cost", "Provenance")) + ".")
        doc.blocks += body.doc.blocks
        return doc


TITLE = "What holds: the paper beside our results"
CLAIMED = "claims it"
COLLAPSE_HEADING = "Collapse comparisons"
RHEOLOGY_HEADING = "The rheology law handed on"


def render_value(v) -> str:
    """A JSON value on one line: numbers to 4 digits, [a, b] pairs as ranges kept as lists."""
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, (int, float)):
        return g(v) if isinstance(v, float) else str(v)
    if isinstance(v, str):
        return v
    if v is None:
        return "null"
    if isinstance(v, list):
        return "[" + ", ".join(render_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "; ".join(f"{k}: {render_value(x)}" for k, x in v.items())
    return str(v)


def fig15_outputs(t: Table) -> list[tuple[float, float, float, float]]:
    """(t, runout, h_max, measured runout) at the output times: the rows with a max_height_m."""
    out = []
    for r in t.rows:
        height = num(r["max_height_m"])
        if math.isfinite(height):
            out.append((num(r["time_s"]), num(r["runout_m"]), height,
                        num(r.get("runout_exp_m", ""))))
    return out


def fig15_cells(outputs, times) -> list[str]:
    if not outputs:
        return ["n/a"] * (len(times) + 1)
    h0 = outputs[0][2]
    at = {round(tt, 9): (runout, height) for tt, runout, height, _ in outputs}
    cells = [g(at[round(x, 9)][0], 3) if round(x, 9) in at else "n/a" for x in times]
    last = at.get(round(times[-1], 9)) if times else None
    return cells + ([g(last[1] / h0, 3) if last else "n/a"] if times else [])


def flatten(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(flatten(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def changes(before: dict, after: dict) -> str:
    a, b = flatten(before), flatten(after)
    diffs = [f"{k}: {render_value(a.get(k, 'absent'))} -> {render_value(b.get(k, 'absent'))}"
             for k in list(a) + [k for k in b if k not in a] if a.get(k) != b.get(k)]
    return "; ".join(diffs) or "none"


OWN_CASE = {"paper-dry": "dry", "paper-S10": "S10", "paper-S20": "S20", "paper-S30": "S30",
            "paper-saturated": "saturated"}
"""The cases of results/fig17_dem.csv and fig17_own_law.csv by the paper's preset they ask of."""


def ordering(by_case: dict, order, resolution: dict) -> tuple[list[list[str]], str]:
    """The paper's chain of inequalities, link by link, for runout and collapsed area, over the
    rows ``by_case`` (case: row with ``runout_m`` and ``collapsed_area_m2``); ``resolution``
    (case: m, or None) the smallest runout resolved (a cell, a grain), its square the smallest
    area: a link between two cases below it is not resolved."""
    rows, verdicts = [], []
    for a, b in zip(order[:-1], order[1:]):
        row = [f"X({case_label(a)}) < X({case_label(b)})"]
        for col, power in (("runout_m", 1), ("collapsed_area_m2", 2)):
            if a not in by_case or b not in by_case:
                row.append("not checked (case not run)")
                verdicts.append("not checked")
                continue
            xa, xb = num(by_case[a][col]), num(by_case[b][col])
            small = [x < resolution[k] ** power if resolution.get(k) else False
                     for x, k in zip((xa, xb), (a, b))]
            text = f"{g(xa, 3)} vs {g(xb, 3)}"
            if all(small):
                v = "not resolved"
            else:
                v = "holds" if xa < xb else "does not hold"
            verdicts.append(v)
            row.append(f"**{v}** ({text})")
        rows.append(row)
    counts = {v: verdicts.count(v) for v in ("holds", "does not hold", "not resolved",
                                             "not checked")}
    summary = "; ".join(f"{v}: {n} of {len(verdicts)} links" for v, n in counts.items() if n)
    return rows, summary


def benchmarks_campaign(text: str, t: Table) -> list[list[str]]:
    """The rows of BENCHMARKS.md's "Campaign cost so far" table beside campaign_cost.csv."""
    part = text.split("## Campaign cost so far", 1)
    if len(part) < 2:
        return []
    section = part[1].split("\n## ", 1)[0]
    tables = [p for p in md_tables(section) if p[0] == "table"]
    if not tables:
        return []
    csv_rows = {r["table"]: r for r in t.rows}
    out = []
    for cells in tables[0][3]:
        if len(cells) < 4:
            continue
        label = cells[0].replace("**", "").strip()
        if label.startswith("whole campaign"):
            names = [n for n in csv_rows if n.startswith("all")]
        else:
            names = [n.strip() for n in re.sub(r"\(.*?\)", "", label).split(",")]
        found = [csv_rows[n] for n in names if n in csv_rows]
        m_done = re.match(r"\s*(\d+)\s*/\s*(\d+)", cells[1])
        m_h = re.match(r"\s*([\d.]+)", cells[2])
        m_e = re.match(r"\s*([\d.]+)", cells[3])
        if not found or len(found) != len(names) or not (m_done and m_h and m_e):
            out.append([label, " / ".join(cells[1:4]), "no matching row", "n/a"])
            continue
        done = sum(int(num(r["done"])) for r in found)
        rows_ = sum(int(num(r["rows"])) for r in found)
        hours = sum(num(r["wall_time_done_h"]) for r in found)
        est = sum(num(r["estimate_to_do_h"]) for r in found)
        agree = (int(m_done.group(1)) == done and int(m_done.group(2)) == rows_ and
                 round(hours, decimals(float(m_h.group(1)))) == float(m_h.group(1)) and
                 round(est, decimals(float(m_e.group(1)))) == float(m_e.group(1)))
        out.append([label, f"{m_done.group(1)} / {m_done.group(2)}, {m_h.group(1)}, "
                           f"{m_e.group(1)}",
                    f"{done} / {rows_}, {g(hours, 4)}, {g(est, 4)}", "yes" if agree else "**no**"])
    return out


# --- command line ------------------------------------------------------------------------------
def main(argv=None) -> None:
    parser = argparse.ArgumentParser(
        prog="postprocess.report",
        description="Write REPORT.md and REPORT.html (beside it) from the committed results: the "
                    "paper's figures and tables beside ours, the claims, the rheology law, the "
                    "collapses, the cost and the provenance of every file quoted. Seconds; no "
                    "simulation.")
    parser.add_argument("--out", type=Path, default=ROOT / "REPORT.md",
                        help="the markdown file to write; the HTML goes beside it with the suffix "
                             ".html (default: REPORT.md at the repository root). Links stay "
                             "relative to the repository root.")
    parser.add_argument("--results", type=Path, default=ROOT / "results",
                        help="the folder read as results/ (default: the repository's results/)")
    args = parser.parse_args(argv)
    report = Report(Inputs(args.results))
    try:
        doc = report.build()
    except ReportError as err:
        print(f"error: {' '.join(str(err).split())}", file=sys.stderr)
        raise SystemExit(2)
    markdown, page = to_markdown(doc), to_html(doc, TITLE)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(markdown.encode("utf-8"))
    out.with_suffix(".html").write_bytes(page.encode("utf-8"))
    print(f"report: {out} and {out.with_suffix('.html')} from {len(report.inputs.read)} files")


if __name__ == "__main__":
    main()
