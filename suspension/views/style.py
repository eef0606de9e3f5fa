"""One figure style for the whole handbook.

Every views module that draws calls :func:`figure` (or :func:`apply` before its own
``plt.subplots``) instead of tweaking fonts per figure, so that text stays legible at 100 % zoom
on a desktop and on a 390 px phone (where a 7 in figure is shown at about half its size), and the
suspension kinds keep one colour and one dash pattern on every page.

Sizes are in inches (matplotlib's unit), fonts in points; at :data:`DPI` = 100 a 7 in figure is
700 px wide, the width of the book's text column at 1400 px.
"""

from __future__ import annotations

from typing import Any

import matplotlib as mpl
import matplotlib.pyplot as plt
from cycler import cycler

DPI = 100  # px per inch of figures shown in the pages and rasterised by the static explorers

#: Figure sizes (width, height) in inches: one full-width plot, a square one, a tall stack of
#: panels, and rows of two or three panels side by side.
FIGSIZE: dict[str, tuple[float, float]] = {
    "wide": (7.0, 3.6),
    "square": (5.2, 4.6),
    "tall": (7.0, 6.6),
    "row2": (7.0, 3.3),
    "row3": (7.2, 3.1),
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
    "xtick.labelsize": 11.0,
    "ytick.labelsize": 11.0,
    "legend.fontsize": 10.5,
    "legend.framealpha": 0.85,
    "figure.titlesize": 13.0,
    "lines.linewidth": 1.6,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.prop_cycle": cycler(color=PALETTE),
    "mathtext.fontset": "dejavusans",
    "image.cmap": "viridis",
}


def apply() -> None:
    """Set the handbook's matplotlib rcParams (idempotent: calling it again changes nothing)."""
    mpl.rcParams.update(RC)


def panel_title(ax: plt.Axes, text: str) -> None:
    """Title a panel of a multi-panel figure, left-aligned and bold, e.g. ``"(a) body acceleration"``."""
    ax.set_title(text, loc="left", fontsize=RC["axes.titlesize"], fontweight="bold")


def figure(nrows: int = 1, ncols: int = 1, size: str | tuple[float, float] = "wide", **kw: Any):
    """A new figure in the handbook's style with constrained layout.

    Parameters
    ----------
    nrows, ncols : int
        Grid of axes (positive).
    size : str or tuple of float
        A key of :data:`FIGSIZE` or an explicit (width, height) in inches.
    **kw
        Passed to :func:`matplotlib.pyplot.subplots` (``sharex``, ``gridspec_kw``, ...).

    Returns
    -------
    tuple of Figure and Axes or ndarray of Axes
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
    apply()
    kw.setdefault("layout", "constrained")
    return plt.subplots(int(nrows), int(ncols), figsize=figsize, **kw)
