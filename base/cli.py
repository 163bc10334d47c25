"""The project's command lines: usage errors as one line naming the value, exit status 2."""
from __future__ import annotations

import argparse
import re
import sys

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
