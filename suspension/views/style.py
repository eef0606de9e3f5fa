"""One figure style for the whole handbook.

Every views module that draws calls :func:`figure` (or :func:`apply` before its own
``plt.subplots``) instead of tweaking fonts per figure, so that text stays legible at 100 % zoom
on a desktop and on a 390 px phone, and the suspension kinds keep one colour and one dash pattern on
every page.

Legible on a phone. A page shows a figure at its own width in pixels, or narrower where the column
is narrower: on a 390 px phone the column is :data:`PHONE_COLUMN_PX` wide, and a figure ``w`` inches
wide is drawn there at ``PHONE_COLUMN_PX / w`` px per inch, whatever its dpi. A text of ``s`` points
then measures ``s / 72 * PHONE_COLUMN_PX / w`` CSS px. So that every text (tick labels, legends,
annotations) is at least :data:`MIN_TEXT_PX` there:

* figures are at most :data:`MAX_WIDTH` inches wide (:func:`figure` scales a wider request down,
  keeping its aspect), and the fonts of :data:`RC` are above the floor at that width;
* a figure made by :func:`figure` raises, when it is drawn, any smaller text to the floor of its
  width (:func:`min_text_points`): an explicit ``fontsize=8.5`` of a legend is drawn at the floor.

The same figure, and so the same PNG, serves the desktop (shown at its own size, 600 px at most in
a column of about 750 px) and the phone; the precomputed explorers rasterise figures made here, so
they follow the same rule. Sizes are in inches (matplotlib's unit), fonts in points.
"""

from __future__ import annotations

from typing import Any

import matplotlib as mpl
import matplotlib.pyplot as plt
from cycler import cycler
from matplotlib.figure import Figure
from matplotlib.text import Text

DPI = 100  # px per inch of figures shown in the pages and rasterised by the static explorers

#: Width (CSS px) at which a 390 px phone shows a full-width figure (measured in Chromium 2026-12: a
#: cell output's image in the article), and the smallest text a figure may show there.
PHONE_COLUMN_PX = 342
MIN_TEXT_PX = 9.0
#: The inline backend saves figures with a tight bounding box, up to a few percent wider than the
#: figure (an outside legend or label): the floor keeps that much in hand.
TIGHT_MARGIN = 1.06

#: Widest figure (in): wider requests are scaled down to it by :func:`figure`.
MAX_WIDTH = 6.0

#: Figure sizes (width, height) in inches: one full-width plot, a square one, a tall stack of
#: panels, and rows of two or three panels side by side.
FIGSIZE: dict[str, tuple[float, float]] = {
    "wide": (6.0, 3.3),
    "square": (4.8, 4.3),
    "tall": (6.0, 6.0),
    "row2": (6.0, 3.1),
    "row3": (6.0, 2.9),
}

# Okabe & Ito's colour-blind-safe palette
PALETTE = ["#0072B2", "#E69F00", "#009E73", "#CC79A7", "#D55E00", "#56B4E9", "#F0E442", "#000000"]

#: Line style of each suspension / machine mode. The hydraulic and electromagnetic curves of the
#: paper overlap almost everywhere: the hydraulic one is drawn wide and dashed, the
#: electromagnetic one thin and solid on top, so both stay visible where they coincide.
SUSPENSION_STYLE: dict[str, dict[str, Any]] = {
    "passive": {"color": "#555555", "linestyle": "-", "linewidth": 1.6, "label": "passive"},
    "hydraulic": {"color": "#E69F00", "linestyle": (0, (6, 3)), "linewidth": 2.8,
                  "label": "hydraulic active (paper eq. (3))"},
    "electromagnetic": {"color": "#0072B2", "linestyle": "-", "linewidth": 1.4,
                        "label": "electromagnetic active (paper eq. (6))"},
    "active": {"color": "#CC79A7", "linestyle": (0, (5, 2, 1, 2)), "linewidth": 1.8, "label": "active"},
    "generator": {"color": "#009E73", "linestyle": (0, (1.5, 1.5)), "linewidth": 2.0, "label": "generator (damper)"},
}

RC: dict[str, Any] = {
    "figure.dpi": DPI,
    "savefig.dpi": DPI,
    "font.size": 12.0,
    "axes.titlesize": 12.5,
    "axes.labelsize": 12.0,
    "xtick.labelsize": 12.0,
    "ytick.labelsize": 12.0,
    "legend.fontsize": 12.0,
    "legend.framealpha": 0.85,
    "figure.titlesize": 13.0,
    "lines.linewidth": 1.6,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.prop_cycle": cycler(color=PALETTE),
    "mathtext.fontset": "dejavusans",
    "image.cmap": "viridis",
}


def min_text_points(width: float) -> float:
    """Smallest font size (pt) that a figure ``width`` inches wide may use so that its text measures
    at least :data:`MIN_TEXT_PX` on a phone (shown :data:`PHONE_COLUMN_PX` wide, or at its own
    :data:`DPI` size if narrower)."""
    if not width > 0:
        raise ValueError(f"width must be positive (in), got {width!r}")
    shown_px = min(PHONE_COLUMN_PX, width * DPI)
    return MIN_TEXT_PX * TIGHT_MARGIN * 72.0 * width / shown_px


class HandbookFigure(Figure):
    """A matplotlib figure that draws no text below the phone floor of its width
    (:func:`min_text_points`): tick labels, legends, titles, annotations."""

    def draw(self, renderer):
        floor = min_text_points(float(self.get_figwidth()))
        for ax in self.axes:
            for axis in (ax.xaxis, ax.yaxis):
                size = axis.get_ticklabels()[0].get_fontsize() if axis.get_ticklabels() else None
                if size is not None and size < floor:
                    ax.tick_params(axis="x" if axis is ax.xaxis else "y", which="both", labelsize=floor)
        for text in self.findobj(Text):
            if text.get_text() and text.get_fontsize() < floor:
                text.set_fontsize(floor)
        return super().draw(renderer)


def apply() -> None:
    """Set the handbook's matplotlib rcParams (idempotent: calling it again changes nothing)."""
    mpl.rcParams.update(RC)


def panel_title(ax: plt.Axes, text: str) -> None:
    """Title a panel of a multi-panel figure, left-aligned and bold, e.g. ``"(a) body acceleration"``."""
    ax.set_title(text, loc="left", fontsize=RC["axes.titlesize"], fontweight="bold")


def figure(nrows: int = 1, ncols: int = 1, size: str | tuple[float, float] = "wide", **kw: Any):
    """A new figure in the handbook's style with constrained layout, legible on a phone.

    At most :data:`MAX_WIDTH` inches wide (a wider ``size`` is scaled down, same aspect), and no text
    drawn below :func:`min_text_points` of its width (:class:`HandbookFigure`).

    Parameters
    ----------
    nrows, ncols : int
        Grid of axes (positive).
    size : str or (float, float)
        A key of :data:`FIGSIZE` or an explicit (width, height) in inches.
    **kw
        Passed to :func:`matplotlib.pyplot.subplots` (``sharex``, ``gridspec_kw``, ...).

    Returns
    -------
    (Figure, Axes or ndarray of Axes)
    """
    if isinstance(size, str):
        if size not in FIGSIZE:
            raise ValueError(f"size must be one of {sorted(FIGSIZE)} or a (width, height) in inches, got {size!r}")
        figsize = FIGSIZE[size]
    else:
        figsize = tuple(float(x) for x in size)
        if len(figsize) != 2 or not all(0 < x < 40 for x in figsize):
            raise ValueError(f"size must be a (width, height) in inches between 0 and 40, got {size!r}")
    for name, n in (("nrows", nrows), ("ncols", ncols)):
        if int(n) != n or n < 1:
            raise ValueError(f"{name} must be a positive integer, got {n!r}")
    if figsize[0] > MAX_WIDTH:  # same aspect, narrower: the fonts' share of the width grows
        figsize = (MAX_WIDTH, figsize[1] * MAX_WIDTH / figsize[0])
    apply()
    kw.setdefault("layout", "constrained")
    kw.setdefault("FigureClass", HandbookFigure)
    return plt.subplots(int(nrows), int(ncols), figsize=figsize, **kw)
