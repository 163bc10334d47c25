"""What the parameters of a DEM run share, whatever it simulates: checking their types, reading
them from a mapping or a yade-batch table, recording them, their run-id tags, their grain material
and time step, how their pendular law is computed. Pure, no YADE.

``TableParams`` is the base of the frozen dataclasses of parameters, the rheometer's
(``base.run_params.RunParams``) and the column collapse's
(``yade_scripts.collapse_params.CollapseParams``). A subclass names the ``ValueError`` it raises in
``error``; each message is one line naming the bad value.
"""
from __future__ import annotations

import ast
import math
import os
from dataclasses import asdict, fields
from functools import cached_property
from pathlib import Path
from typing import Iterator, NoReturn

from base.materials import GrainMaterial, MaterialError
from base.saturation import PENDULAR, regime

NOT_PHYSICS = ("max_wall_time_s", "out_dir", "run_id")
"""Parameters that do not change a run's result: where it is written and when it pauses."""
WET_LAWS = ("engines", "plugin")
"""How the pendular law is computed: YADE's Mindlin law plus its tabulated capillary engine
(``capillary_law.yade_contact``; the default, the law of every run before the option), or the
compiled ConstantBridge Law2 (``capillary_law/plugin``)."""
DEFAULT_WET_LAW = WET_LAWS[0]
PLUGIN_LIBRARY = "lib/x86_64-linux-gnu/yade-double/plugin/libConstantCapillary.so"
"""Where ``capillary_law/plugin/build.sh`` puts the plugin under the ``YADE_PREFIX`` it lays out."""
WET_LAW_HELP = ("how the pendular contact law is computed: engines (YADE's Mindlin law and its "
                "tabulated capillary engine) or plugin (the compiled ConstantBridge Law2 of "
                "capillary_law/plugin; needs YADE_PREFIX set as its build.sh says)")
"""The ``wet_law`` parameter's description (the command lines' --help)."""


class TableParams:
    """The base of a frozen dataclass of one run's parameters, among them ``material``,
    ``dt_safety``, ``max_wall_time_s``, ``out_dir`` and ``run_id``; ``error`` is the class it
    raises."""

    error: type[ValueError]  # each subclass's own

    @classmethod
    def defaults(cls) -> dict:
        """Each parameter's default, in the order of the fields."""
        return {f.name: f.default for f in fields(cls)}

    def bad(self, name: str, why: str) -> NoReturn:
        """Raise ``error``: ``<name> = <value>: <why>``."""
        raise self.error(f"{name} = {getattr(self, name)!r}: {why}")

    def check_types(self, whole_numbers: tuple[str, ...], strings: bool) -> None:
        """Raise naming the first field (in their order) whose value is not a finite number (a
        float or int field; a bool is not one) or, with ``strings``, not a string (a str field);
        then the first of ``whole_numbers`` that is not a whole number."""
        for f in fields(self):
            value = getattr(self, f.name)
            if f.type in ("float", "int") and not (isinstance(value, (int, float))
                                                   and not isinstance(value, bool)
                                                   and math.isfinite(value)):
                self.bad(f.name, "must be a finite number")
            if strings and f.type == "str" and not isinstance(value, str):
                self.bad(f.name, "must be a string (quote it in a table: 'table1_sand')")
        for name in whole_numbers:
            if getattr(self, name) != int(getattr(self, name)):
                self.bad(name, "must be a whole number")

    def check_material(self) -> None:
        """Raise naming the material if its file is missing or holds a bad value."""
        try:
            self.grain_material
        except MaterialError as err:
            raise self.error(f"material = {self.material!r}: {err}") from None

    def check_wet_law(self) -> None:
        """Raise naming ``wet_law`` if it is not one of WET_LAWS, or if it is the plugin outside
        the pendular regime (dry or saturated, the plugin's law is the engines' law: one run,
        not two)."""
        if self.wet_law not in WET_LAWS:
            self.bad("wet_law", f"must be one of {', '.join(WET_LAWS)}")
        if self.wet_law == "plugin" and regime(self.saturation) != PENDULAR:
            self.bad("wet_law", f"the plugin computes the pendular law only; a "
                     f"{regime(self.saturation)} run (saturation = {self.saturation!r}) takes engines")

    def check_runnable(self) -> None:
        """Raise naming ``wet_law`` if it is the plugin and ``YADE_PREFIX`` holds no
        PLUGIN_LIBRARY. Checked when a run starts, not when its parameters are read: the record
        of a plugin run is read on a machine without the plugin."""
        prefix = os.environ.get("YADE_PREFIX", "")
        if self.wet_law == "plugin" and not (prefix and (Path(prefix) / PLUGIN_LIBRARY).is_file()):
            self.bad("wet_law", f"needs YADE_PREFIX (now {prefix!r}) to be a prefix holding "
                     f"{PLUGIN_LIBRARY} (build it with capillary_law/plugin/build.sh)")

    def make_ints(self, names: tuple[str, ...]) -> None:
        """Store the fields ``names`` (whole numbers, ``check_types``) as ints."""
        for name in names:
            object.__setattr__(self, name, int(getattr(self, name)))

    @classmethod
    def from_mapping(cls, values: dict):
        """The parameters of ``values``; an unknown name raises ``error`` naming the known ones."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise cls.error(f"unknown parameter(s) {', '.join(unknown)}; known: "
                            f"{', '.join(sorted(known))}")
        return cls(**values)

    def to_dict(self) -> dict:
        return asdict(self)

    @cached_property
    def grain_material(self) -> GrainMaterial:
        """The material file's grains, read once."""
        return GrainMaterial.load(self.material)

    def time_step(self) -> float:
        """The DEM time step: dt_safety times the Rayleigh time step of the grains."""
        return self.dt_safety * self.grain_material.rayleigh_time_step_s

    def number_tags(self, tags: dict[str, str]) -> str:
        """The run-id tags ``_<tag><value:g>`` of the numeric parameters named in ``tags`` (name:
        tag) that are not at their default, in the order of ``tags``."""
        defaults = self.defaults()
        return "".join(f"_{tag}{getattr(self, name):g}" for name, tag in tags.items()
                       if getattr(self, name) != defaults[name])

    def material_tag(self) -> str:
        """The run-id tag ``_<file stem>`` of a material other than the default one, else ""."""
        default = self.defaults()["material"]
        return "" if self.material == default else f"_{Path(self.material).stem}"

    def wet_law_tag(self) -> str:
        """The run-id tag ``_<wet_law>`` of a wet law other than the default one, else ""."""
        return "" if self.wet_law == DEFAULT_WET_LAW else f"_{self.wet_law}"

    def differences(self, recorded: dict) -> list[str]:
        """``name = recorded value (now value)`` for each parameter that changes the result and
        differs from ``recorded`` (a run folder's params.json). A key absent there (a parameter
        added since) takes the value the record's parameters give it now (its default, as the
        record's run had it); a record no longer valid is compared on the keys it holds."""
        names = {f.name for f in fields(self)}
        try:
            then = self.from_mapping({k: v for k, v in recorded.items() if k in names}).to_dict()
        except ValueError:
            then = {f.name: recorded[f.name] for f in fields(self) if f.name in recorded}
        return [f"{f.name} = {then[f.name]!r} (now {getattr(self, f.name)!r})"
                for f in fields(self) if f.name not in NOT_PHYSICS and f.name in then
                and then[f.name] != getattr(self, f.name)]

    @classmethod
    def table_rows(cls, path: Path) -> Iterator[tuple[int, "TableParams"]]:
        """(line number in the file, parameters) of each row of a yade-batch table, validated;
        raise ``error`` naming the first bad line and value.

        Values are Python literals (numbers, quoted strings, True/False), which yade-batch reads
        the same way; ``#`` starts a comment; the first line that is not blank is the heading; the
        ``description`` column and columns starting with ``!`` are yade-batch's own."""
        if not Path(path).is_file():
            raise cls.error(f"table {path} does not exist")
        lines = [(n, text.split("#")[0].split())
                 for n, text in enumerate(Path(path).read_text().splitlines(), start=1)]
        lines = [(n, cells) for n, cells in lines if cells]
        if not lines:
            raise cls.error(f"table {path} has no heading line")
        (_, heading), body = lines[0], lines[1:]
        for n, cells in body:
            if len(cells) != len(heading):
                raise cls.error(f"table {path} line {n}: {len(cells)} values for "
                                f"{len(heading)} columns ({' '.join(heading)})")
            values = {}
            for name, text in zip(heading, cells):
                if name == "description" or name.startswith("!"):
                    continue
                try:
                    values[name] = ast.literal_eval(text)
                except (ValueError, SyntaxError):
                    raise cls.error(f"table {path} line {n}: {name} = {text} is not a value "
                                    "(quote strings: 'table1_sand')") from None
            try:
                params = cls.from_mapping(values)
            except cls.error as err:
                raise cls.error(f"table {path} line {n}: {err}") from None
            yield n, params
