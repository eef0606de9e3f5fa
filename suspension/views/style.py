"""One figure style for the whole handbook.

Every views module that draws calls :func:`figure` (or :func:`apply` before its own
``plt.subplots``) instead of tweaking fonts per figure, so that text stays legible at 100 % zoom
on a desktop and on a 390 px phone (where a 7 in figure is shown at about half its size), and the
suspension kinds keep one colour and one dash pattern on every page.

Sizes are in inches (matplotlib's unit), fonts in points; at :data:`DPI` = 100 a 7 in figure is
700 px wide, the width of the book's text column at 1400 px.
"""

from __future__ import annotations

import base64
import io
from typing import Any

import matplotlib as mpl
import matplotlib.gridspec  # noqa: F401  (mpl.gridspec)
import matplotlib.pyplot as plt
import matplotlib.ticker  # noqa: F401  (mpl.ticker)
import matplotlib.transforms  # noqa: F401  (mpl.transforms)
import numpy as np
from cycler import cycler
from matplotlib.figure import Figure
from matplotlib.legend import Legend
from PIL import Image as PILImage

from ..report.tables import book_outputs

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


#: On a phone the book's column is about 360 CSS px wide: a figure drawn 7 in (700 px) wide is shown at
#: about half its size and its 10.5 pt legend at 7 px. So the book's build also draws each figure wider
#: than :data:`PHONE_MAX_WIDTH` at :data:`PHONE_WIDTH` (same fonts: the text keeps its size and the
#: plot gets narrower; a row of panels is stacked into a column) and the page serves that image below
#: :data:`PHONE_BREAKPOINT_PX`. Shown in a 360 px column, a 4 in (400 px) image keeps 90 % of its size:
#: 10.5 pt measures 13 CSS px and the smallest legend (7 pt) 9 px.
PHONE_WIDTH = 4.0
PHONE_MAX_WIDTH = 4.4
PHONE_BREAKPOINT_PX = 600


def _row_of_panels(fig) -> list | None:
    """The axes of ``fig`` when they are exactly one row of two panels or more of one grid (no other
    axes, such as a colour bar), in order; else ``None``."""
    axes = fig.get_axes()
    specs = [ax.get_subplotspec() for ax in axes]
    if len(axes) < 2 or any(sp is None for sp in specs):
        return None
    grid = specs[0].get_gridspec()
    if grid.nrows != 1 or grid.ncols != len(axes) or any(sp.get_gridspec() is not grid for sp in specs):
        return None
    cols = [sp.colspan.start for sp in specs]
    if sorted(cols) != list(range(len(axes))) or any(len(sp.colspan) != 1 for sp in specs):
        return None
    return [ax for _, ax in sorted(zip(cols, axes), key=lambda t: t[0])]


def _wrap(text: str, chars: int) -> str:
    """``text`` broken at spaces into lines of at most about ``chars`` characters, never inside a
    ``$...$`` formula (a mathtext formula cannot span lines)."""
    words, inside, word = [], False, ""
    for ch in text:
        if ch == "$":
            inside = not inside
        if ch == " " and not inside:
            words.append(word)
            word = ""
        else:
            word += ch
    words.append(word)
    lines = [""]
    for w in words:
        if lines[-1] and len(lines[-1]) + 1 + len(w) > chars:
            lines.append(w)
        else:
            lines[-1] = f"{lines[-1]} {w}" if lines[-1] else w
    return "\n".join(lines)


def _fit_texts(fig, renderer) -> list:
    """Wrap every title, suptitle, x-axis label and text (captions, annotations) of ``fig`` wider than
    its room (the panel's width, the figure's for a suptitle or a figure text) to that room; returns
    ``(text, original string)`` to restore."""
    room_fig = 0.95 * fig.bbox.width
    texts = [(t, room_fig) for t in (getattr(fig, "_suptitle", None), getattr(fig, "_supxlabel", None)) if t]
    texts += [(t, room_fig) for t in fig.texts]  # captions written with fig.text
    for ax in fig.get_axes():
        for t in (ax.title, ax._left_title, ax._right_title, ax.xaxis.label, *ax.texts):
            texts.append((t, max(ax.bbox.width, 0.5 * room_fig)))
    changed = []
    for t, room in texts:
        s = t.get_text()
        if not s or "\n" in s or not t.get_visible():
            continue
        wide = t.get_window_extent(renderer).width
        if wide > room:
            changed.append((t, s))
            t.set_text(_wrap(s, max(8, int(len(s) * room / wide))))
    return changed


def _hide_legends(fig) -> list:
    """Hide every shown legend of ``fig`` (so that the phone layout is computed without them);
    returns ``(owner, legend)`` for each, the owner an axes or the figure."""
    hidden = [(ax, ax.get_legend()) for ax in fig.get_axes()] + [(fig, leg) for leg in fig.legends]
    hidden = [(owner, leg) for owner, leg in hidden if leg is not None and leg.get_visible()]
    for _, leg in hidden:
        leg.set_visible(False)
    return hidden


def _one_column_legends(fig, renderer, hidden: list) -> None:
    """Draw each legend of ``hidden`` (:func:`_hide_legends`) again in a single column, its labels
    wrapped to the figure's width: an axes legend below its axes' tick labels and x label, a figure
    legend below the figure; so that the phone-width figure is neither widened by a legend in several
    columns nor has its curves covered. The axes' and the figure's legends are replaced (restore them
    with :func:`_restore_legends`)."""
    for owner, leg in hidden:
        handles = list(leg.legend_handles)
        em = leg._fontsize * fig.dpi / 72  # px
        room = fig.bbox.x1 - (fig.bbox.x0 if owner is fig else max(owner.bbox.x0, fig.bbox.x0))
        chars = max(12, int((room - 4.0 * em) / (0.6 * em)))  # handle and padding about 4 em
        labels = [_wrap(t.get_text(), chars) for t in leg.get_texts()]
        kw = {"ncols": 1, "fontsize": leg._fontsize, "title": leg.get_title().get_text() or None,
              "title_fontsize": leg.get_title().get_fontsize(), "framealpha": leg.get_frame().get_alpha(),
              "loc": "upper left", "bbox_to_anchor": (0, 0), "borderaxespad": 0}
        if owner is fig:
            new = Legend(fig, handles, labels, bbox_transform=fig.transFigure, **kw)
            new.set_figure(fig)
            fig.legends[fig.legends.index(leg)] = new
        else:
            below = (owner.bbox.y0 - owner.get_tightbbox(renderer).y0) * 72 / fig.dpi + 4
            anchor = mpl.transforms.offset_copy(owner.transAxes, fig=fig, y=-max(below, 4), units="points")
            owner.legend(handles, labels, bbox_transform=anchor, **kw)


def _restore_legends(fig, hidden: list, fig_legends: list) -> None:
    """Undo :func:`_hide_legends` and :func:`_one_column_legends`."""
    fig.legends[:] = fig_legends
    for owner, leg in hidden:
        if owner is not fig:
            owner.legend_ = leg
        leg.set_visible(True)


class _SomeMinorLabels(mpl.ticker.Formatter):
    """The labels of ``inner`` (a log axis's minor formatter) only at the mantissas ``keep`` (2 of 2×10ⁿ)."""

    def __init__(self, inner, keep: tuple[int, ...]):
        self.inner, self.keep = inner, keep

    def set_locs(self, locs) -> None:
        self.inner.set_locs(locs)

    def __call__(self, x, pos=None) -> str:
        if not x > 0:
            return ""
        mantissa = x / 10 ** np.floor(np.log10(x) + 1e-9)
        return self.inner(x, pos) if any(abs(mantissa - k) < 1e-6 for k in self.keep) else ""


def _labels_collide(axis, renderer) -> bool:
    """Whether two shown tick labels of ``axis`` (major and minor) overlap or nearly touch."""
    labels = [t for t in axis.get_ticklabels(minor=False) + axis.get_ticklabels(minor=True)
              if t.get_visible() and t.get_text()]
    boxes = [t.get_window_extent(renderer) for t in labels]
    horizontal = axis.axis_name == "x"
    spans = sorted((b.x0, b.x1) if horizontal else (b.y0, b.y1) for b in boxes)
    gap = 0.3 * mpl.rcParams["font.size"] * axis.figure.dpi / 72
    return any(b0 < a1 + gap for (_, a1), (b0, _) in zip(spans, spans[1:]))


def _thin_log_ticks(fig, renderer) -> list:
    """On each log axis of ``fig`` whose tick labels collide (minor labels such as 3×10⁰, 4×10⁰, 6×10⁰
    on a narrow decade), label fewer minor ticks: at 2, 3 and 5 of each decade, else 2 and 5, else none;
    returns ``(axis, formatter, default flag)`` to restore."""
    changed = []
    for ax in fig.get_axes():
        for axis in (ax.xaxis, ax.yaxis):
            if axis.get_scale() != "log" or not axis.get_visible() or not _labels_collide(axis, renderer):
                continue
            changed.append((axis, axis.get_minor_formatter(), axis.isDefault_minfmt))
            for keep in ((2, 3, 5), (2, 5), ()):
                axis.set_minor_formatter(_SomeMinorLabels(changed[-1][1], keep) if keep else mpl.ticker.NullFormatter())
                fig.draw_without_rendering()
                if not _labels_collide(axis, renderer):
                    break
    return changed


def _restore_ticks(changed: list) -> None:
    """Undo :func:`_thin_log_ticks`."""
    for axis, formatter, default in changed:
        axis.set_minor_formatter(formatter)
        axis.isDefault_minfmt = default


def _phone_bbox(fig, renderer) -> mpl.transforms.Bbox:
    """The tight bounding box (inches, 0.1 in of padding) of ``fig`` cut to its width: text still too
    wide is clipped rather than let widen the image."""
    tight = fig.get_tightbbox(renderer)
    width = fig.get_figwidth()
    return mpl.transforms.Bbox([[max(tight.x0 - 0.1, 0.0), tight.y0 - 0.1], [min(tight.x1 + 0.1, width), tight.y1 + 0.1]])


def set_phone_figure(fig, draw) -> None:
    """Have the phone image of ``fig`` drawn by ``draw(width)``, which returns a new figure laid out
    for that width in inches (a drawing whose labels would collide if the same layout were only made
    narrower, e.g. a schematic drawn as a column instead of a row). :func:`png_bytes` rasterises that
    figure as it is, then closes it."""
    if not callable(draw):
        raise ValueError(f"draw must be callable (width in inches -> Figure), got {draw!r}")
    fig._hb_phone_figure = draw


def png_bytes(fig, width: float | None = None) -> bytes:
    """``fig`` as a PNG at :data:`DPI`, cropped to its drawn content as the inline backend does; the
    figure is left as it was.

    With ``width`` (the phone image) it is drawn that many inches wide with the same fonts (or by the
    phone layout :func:`set_phone_figure` gave it): a row of
    panels is stacked into a column (each panel 0.8 of the figure's height), every legend is laid out
    in one column below its axes, titles and x labels wider than their panel are wrapped, a log axis
    whose tick labels would collide labels fewer minor ticks, a figure of fixed margins is laid out
    (constrained) for that width, and the
    crop is cut to the figure's width, so the image is at most ``width`` + 0.2 in wide.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    width : float, optional
        Width in inches to draw it at (positive); ``None``: as it is.
    """
    if width is not None and not 0 < width < 40:
        raise ValueError(f"width must be between 0 and 40 inches, got {width!r}")
    draw = getattr(fig, "_hb_phone_figure", None)
    if width is not None and draw is not None:  # a layout of its own for the phone (set_phone_figure)
        phone = draw(width)
        try:
            return png_bytes(phone)
        finally:
            plt.close(phone)
    size = tuple(fig.get_size_inches())
    row = _row_of_panels(fig) if width is not None else None
    specs = [ax.get_subplotspec() for ax in row] if row else []
    buf = io.BytesIO()
    texts: list = []
    hidden: list = []
    ticks: list = []
    fixed = width is not None and fig.get_layout_engine() is None
    # a layout places the figure's titles too: they are put back as well
    titles = [(t, t.get_position()) for t in (getattr(fig, k, None) for k in ("_suptitle", "_supxlabel", "_supylabel"))
              if t is not None]
    fig_legends = list(fig.legends)
    # constrained layout starts from the axes' current positions: they are put back as well
    positions = [(ax, ax.get_position(original=True).frozen(), ax.get_position().frozen()) for ax in fig.get_axes()]
    try:
        if width is None:
            fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight")
            return buf.getvalue()
        if fixed:  # margins fixed for the desktop width cut the tick labels at a phone's: lay it out
            fig.set_layout_engine("constrained")
        if row:
            column = mpl.gridspec.GridSpec(len(row), 1, figure=fig)
            for k, ax in enumerate(row):
                ax.set_subplotspec(column[k])
            fig.set_size_inches(width, 0.8 * size[1] * len(row))
        else:
            fig.set_size_inches(width, size[1])
        renderer = fig.canvas.get_renderer()
        hidden = _hide_legends(fig)
        fig.draw_without_rendering()
        texts = _fit_texts(fig, renderer)
        fig.draw_without_rendering()
        _one_column_legends(fig, renderer, hidden)
        fig.draw_without_rendering()
        ticks = _thin_log_ticks(fig, renderer)
        fig.savefig(buf, format="png", dpi=DPI, bbox_inches=_phone_bbox(fig, renderer))
    finally:
        if fixed:
            fig.set_layout_engine("none")
            for t, xy in titles:
                t.set_position(xy)
        _restore_ticks(ticks)
        _restore_legends(fig, hidden, fig_legends)
        for t, s in texts:
            t.set_text(s)
        for ax, sp in zip(row or [], specs):
            ax.set_subplotspec(sp)
        fig.set_size_inches(*size)
        for ax, original, active in positions:
            ax._set_position(original, which="original")
            ax._set_position(active, which="active")
    return buf.getvalue()


def palette_png(png: bytes) -> bytes:
    """A PNG re-encoded with a 256-colour palette (as the static explorers store theirs): 2-4 times
    smaller for line plots, the same to the eye for the colour maps of the handbook."""
    with PILImage.open(io.BytesIO(png)) as img:
        small = img.convert("RGB").quantize(colors=256, method=PILImage.Quantize.FASTOCTREE,
                                             dither=PILImage.Dither.NONE)
    buf = io.BytesIO()
    small.save(buf, format="PNG", compress_level=6)
    return buf.getvalue()


def needs_phone_image(fig) -> bool:
    """Whether ``fig`` is wider than :data:`PHONE_MAX_WIDTH` inches (a phone would shrink its text
    below 9 CSS px)."""
    return float(fig.get_figwidth()) > PHONE_MAX_WIDTH


def picture_html(fig) -> str | None:
    """``fig`` as an HTML ``<picture>``: the figure as drawn, and below :data:`PHONE_BREAKPOINT_PX` the
    same figure drawn :data:`PHONE_WIDTH` inches wide (:func:`png_bytes`; both palette PNGs, inline);
    ``None`` for a figure narrow enough for a phone as it is."""
    if not needs_phone_image(fig):
        return None
    wide = base64.b64encode(palette_png(png_bytes(fig))).decode("ascii")
    phone = base64.b64encode(palette_png(png_bytes(fig, PHONE_WIDTH))).decode("ascii")
    return (f'<picture class="hb-picture"><source media="(max-width: {PHONE_BREAKPOINT_PX}px)" '
            f'srcset="data:image/png;base64,{phone}"><img src="data:image/png;base64,{wide}" alt=""></picture>')


def install_book_display() -> bool:
    """In the book's build (:func:`suspension.report.tables.book_outputs`), have IPython show every
    matplotlib figure also as :func:`picture_html` (``text/html``, which the book prefers to the PNG);
    elsewhere do nothing. Returns whether it was installed.

    The inline backend resets IPython's figure formatters when it is first loaded: it is loaded here
    first, and the formatter is set again before every cell."""
    if not book_outputs():
        return False
    from IPython import get_ipython  # the views' extra installs IPython

    ip = get_ipython()
    if ip is None:
        return False
    if "matplotlib_inline" in str(mpl.get_backend()):
        import matplotlib_inline.backend_inline  # noqa: F401  (configures IPython's formatters now)

    def register(*_args) -> None:
        ip.display_formatter.formatters["text/html"].for_type(Figure, picture_html)

    register()
    ip.events.register("pre_run_cell", register)
    return True
