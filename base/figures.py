"""The one figure saver: the same figure gives the same PNG and PDF bytes on every rebuild.

Matplotlib's Agg backend; a PDF is written without its creation and modification dates, a PNG
keeps matplotlib's only default key, ``Software`` (its version, no date). Nothing else in the
files depends on when or where they were made, so a committed figure rebuilt from unchanged
tables leaves ``git status`` clean; a file that already holds the same bytes is not rewritten.
"""
from __future__ import annotations

import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from base.provenance import write_if_changed  # noqa: E402

METADATA = {"png": None, "pdf": {"CreationDate": None, "ModDate": None}}
"""``savefig`` metadata per format: no date in a PDF, matplotlib's default (no date) in a PNG."""


def save_figure(fig, stem, dpi: float = 150, **options) -> list[Path]:
    """Write ``<stem>.png`` and ``<stem>.pdf`` (``options`` go to ``savefig``, e.g.
    ``bbox_inches``), close the figure and return the two paths."""
    stem = Path(stem)
    paths = [stem.with_name(f"{stem.name}.{ext}") for ext in METADATA]
    for path, (ext, metadata) in zip(paths, METADATA.items()):
        image = io.BytesIO()
        fig.savefig(image, format=ext, dpi=dpi, metadata=metadata, **options)
        write_if_changed(path, image.getvalue())
    plt.close(fig)
    return paths
