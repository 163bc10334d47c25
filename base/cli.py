"""The project's command lines: usage errors as one line naming the value, exit status 2."""
from __future__ import annotations

import argparse
import math
import re
import sys
from pathlib import Path
from typing import Callable

from base.params_table import TableParams
from base.run_folder import check_runnable_unless_done

NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$|^-(inf|infinity|nan)$", re.I)
"""A value such as -1e-3 (argparse's own pattern takes it for an option and says only
"expected one argument"); the option's type then names the value."""


class OneLineParser(argparse.ArgumentParser):
    """An ``ArgumentParser`` whose usage errors are one line, ``<label>: error: <message>``
    (``say``), with exit status 2; negative numbers are values, not options. A command line
    sets ``label`` (its subcommands' parsers are of the same class)."""

    label = ""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_NUMBER

    def say(self, message: str) -> None:
        sys.stderr.write(f"{self.label or self.prog}: error: {message}\n")

    def error(self, message):
        self.say(message)
        raise SystemExit(2)


class DefaultsHelpFormatter(argparse.ArgumentDefaultsHelpFormatter,
                            argparse.RawDescriptionHelpFormatter):
    """Each option's default after its help line, except where there is none to show (a required
    option, a flag, an empty default); the description printed as written."""

    def _get_help_string(self, action):
        if (action.required or action.default is None or action.default is False
                or action.default == "" or action.default is argparse.SUPPRESS):
            return action.help
        return super()._get_help_string(action)


def finite_number(text: str) -> float:
    """An argparse type: a finite number (its range is checked by whoever uses it)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def batch_lines(text: str) -> list[int]:
    """yade-batch's line list ``2,3-5,8`` as line numbers, each >= 1 (an argparse ``type``)."""
    lines = []
    for part in text.split(","):
        first, dash, last = part.partition("-")
        try:
            span = range(int(first), int(last if dash else first) + 1)
        except ValueError:
            span = range(0)
        if not span or span[0] < 1:
            where = repr(part) if part == text else f"{part!r} of {text!r}"
            raise argparse.ArgumentTypeError(f"{where} is not a line or a range (format 2,3-5,8)")
        lines += span
    return lines


def selected_lines(rows: list[tuple[int, object]],
                   lines: list[int] | None) -> tuple[list[tuple[int, object]], list[int]]:
    """The ``(line, row)`` pairs of ``rows`` on ``lines`` (all of them when None), and the lines
    of ``lines`` that hold no row."""
    if lines is None:
        return list(rows), []
    held = {n for n, _ in rows}
    return [(n, row) for n, row in rows if n in lines], sorted(set(lines) - held)


def add_table_check(parser: argparse.ArgumentParser, what: str) -> None:
    """A one-run command line's ``--check-table TABLE [--lines LINES]`` (``one_run_main``)."""
    parser.add_argument("--check-table", type=Path, metavar="TABLE",
                        help=f"validate every row of a yade-batch table of {what} and exit")
    parser.add_argument("--lines", type=batch_lines, metavar="LINES",
                        help="with --check-table: the lines (yade-batch's format 2,3-5,8) to be "
                             "run here, each checked runnable (default: every line)")


def one_run_main(label: str, errors: tuple[type[Exception], ...], table: Path | None,
                 params: type[TableParams], start: Callable[[], object], fold: bool,
                 lines: list[int] | None = None) -> int:
    """The exit status of a command line of one run (``yade_scripts.shear_cell``,
    ``yade_scripts.column_collapse``): with a ``table`` (its --check-table), every row validated
    as ``params`` (``TableParams.table_rows``), each not done yet of ``lines`` (default: every
    line; a line that holds no row, or none selected, is an error) checked runnable here
    (``check_runnable_unless_done``), and their count said; else ``start()``, the run. 0; or 2
    after
    ``<label>: error: <message>`` on stderr for one of ``errors`` (a bad value, a folder of another
    run or a damaged one, raised before any simulation); with ``fold``, the message's white space
    folded into single spaces."""
    try:
        if table:
            rows = list(params.table_rows(table))
            selected, missing = selected_lines(rows, lines)
            if missing or not selected:
                raise params.error(f"--lines: line(s) {', '.join(map(str, missing or lines))} "
                                   f"of {table} hold no row")
            for n, row in selected:
                try:
                    check_runnable_unless_done(row)
                except params.error as err:
                    raise params.error(f"table {table} line {n}: {err}") from None
            print(f"{table}: {len(rows)} rows, all valid; {len(selected)} selected")
        elif lines is not None:
            raise params.error("--lines selects the lines of --check-table; give the table")
        else:
            start()
    except errors as err:
        message = " ".join(str(err).split()) if fold else str(err)
        sys.stderr.write(f"{label}: error: {message}\n")
        return 2
    return 0
