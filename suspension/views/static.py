"""Explorers that work on the static site, with no kernel.

A handbook page is static HTML: a slider there cannot ask Python to recompute. So the principal
views of each chapter are also rendered by the package at build time over a small stated grid
(at most two parameters, the others at the paper's values), and the page switches between the
precomputed images in the browser.

Mechanism (measured with ipywidgets 8.1.9 and @jupyter-widgets/html-manager 1.0.15, offline): each
slider is a :class:`ipywidgets.SelectionSlider` whose ``index`` is linked *client-side*
(:func:`ipywidgets.jslink`) to the ``selected_index`` of a :class:`ipywidgets.Stack` of outputs. With
two sliders the first one selects among an outer Stack of inner Stacks, each linked to the second
slider. Each output is a PNG (:class:`ipywidgets.Image`) and an HTML snippet of the numbers shown
beneath it. The same widget works in a live kernel too (JupyterLab, Voilà), with the same grid.

The page carries every image, so its weight is the sum of the PNGs (base64 adds a third):
:func:`precomputed_explorer` refuses more than :data:`MAX_IMAGES` grid points and stores the images
as palette PNGs, which are 2–4 times smaller than matplotlib's RGBA PNGs for line plots.
"""

from __future__ import annotations

import html as _html
import io
import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from PIL import Image as PILImage

from ..report.tables import book_outputs
from . import style

MAX_AXES = 2
MAX_IMAGES = 60

#: CSS that keeps every slider readout whole (ipywidgets caps a readout at 148 px and lets the flex
#: row shrink it, which clipped "3000" to "300") and keeps the track usable on a 390 px phone.
#: Shipped inside the widget, so it applies on the static site, in JupyterLab and in Voilà. A table of
#: numbers made by :meth:`suspension.report.tables.Table.html` (class ``hb-table``) is styled by the
#: book's style sheet instead, which shows each of its rows as a card on a phone, as the chapters'
#: own tables.
CSS = """<style>
.hb-explorer .widget-readout, .hb-control .widget-readout {
  max-width: none !important; min-width: max-content !important; overflow: visible !important;
  flex: 0 0 auto !important; padding: 0 2px; }
.hb-explorer .widget-slider, .hb-control .widget-slider { max-width: 100%; }
.hb-explorer .widget-slider .slider-container, .hb-control .widget-slider .slider-container {
  min-width: 110px; flex: 1 1 auto; }
.hb-explorer .widget-label, .hb-control .widget-label { max-width: none; overflow: visible;
  white-space: nowrap; }
.hb-explorer img { max-width: 100%; height: auto; }
.hb-explorer .hb-numbers table:not(.hb-table) { border-collapse: collapse; font-size: 0.9em; }
.hb-explorer .hb-numbers table:not(.hb-table) :is(td, th) { padding: 1px 8px; text-align: right; }
.hb-explorer .hb-note { font-size: 0.85em; color: #444; line-height: 1.35; }
.hb-msg { color: #b00; }
.hb-explorer img.hb-phone-only { display: none !important; }
@media (max-width: PHONEpx) {
  .hb-explorer img.hb-phone-only { display: block !important; }
  .hb-explorer img.hb-wide-only { display: none !important; } }
</style>""".replace("PHONE", str(style.PHONE_BREAKPOINT_PX))


@dataclass(frozen=True)
class Axis:
    """One slider of a precomputed explorer.

    Parameters
    ----------
    name : str
        Keyword passed to ``render`` for this axis.
    description : str
        Slider label, with its unit, e.g. ``"C (N·s/m)"``.
    values : sequence
        The grid of values, in the unit ``render`` expects (the unit of the label).
    default : Any
        One of ``values``: the setting shown when the page opens (normally the paper's).
    fmt : str
        Format of each value's readout label, e.g. ``"{:.0f}"``.
    """

    name: str
    description: str
    values: Sequence
    default: Any
    fmt: str = "{:g}"

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise ValueError(f"name must be a Python identifier (the keyword passed to render), got {self.name!r}")
        object.__setattr__(self, "values", tuple(self.values))
        if len(self.values) < 2:
            raise ValueError(f"values of axis {self.name!r} must hold at least two grid points, got {len(self.values)}")
        if self.default not in self.values:
            raise ValueError(f"default of axis {self.name!r} must be one of its values {self.values}, got {self.default!r}")
        labels = self.labels
        if len(set(labels)) != len(labels):
            raise ValueError(f"fmt {self.fmt!r} of axis {self.name!r} gives equal labels to different values: {labels}")

    @property
    def labels(self) -> list[str]:
        """The readout label of each grid value."""
        return [self.fmt.format(v) for v in self.values]

    @property
    def default_index(self) -> int:
        return self.values.index(self.default)


def _png(fig) -> bytes:
    """Rasterise and close a figure (or take an (h, w, 3|4) uint8 pixel array) as a 256-colour palette
    PNG: 2–4 times smaller than matplotlib's RGBA PNG for line plots, and indistinguishable for the
    colour maps drawn here.

    A figure is drawn once on an Agg canvas at its own dpi (:data:`style.DPI`) and its pixels are
    quantized directly (fast octree, zlib level 6: measured here 8 times faster than median-cut with
    level 9, and smaller); no intermediate RGBA PNG is encoded."""
    if isinstance(fig, np.ndarray):
        img = PILImage.fromarray(fig).convert("RGB")
    else:
        try:
            if fig.dpi != style.DPI:
                buf = io.BytesIO()
                fig.savefig(buf, format="png", dpi=style.DPI)
                img = PILImage.open(io.BytesIO(buf.getvalue())).convert("RGB")
            else:
                canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
                canvas.draw()
                img = PILImage.fromarray(np.asarray(canvas.buffer_rgba())).convert("RGB")
        finally:
            plt.close(fig)
    small = io.BytesIO()
    img.quantize(colors=256, method=PILImage.Quantize.FASTOCTREE, dither=PILImage.Dither.NONE).save(
        small, format="PNG", compress_level=6)
    return small.getvalue()


def _message(text: str) -> w.HTML:
    return w.HTML(f"<span class='hb-msg'><b>Not computed:</b> {_html.escape(text)}</span>")


def _cell(render: Callable, kwargs: dict[str, Any], where: str) -> w.Widget:
    """One precomputed output: the figure as an image and the numbers beneath it, or a one-line
    message if the package refuses the setting (never a traceback)."""
    try:
        fig, numbers = render(**kwargs)
        width = fig.shape[1] if isinstance(fig, np.ndarray) else int(round(fig.get_figwidth() * style.DPI))
        phone = _phone_png(fig)
        png = _png(fig)
    except Exception as err:  # shown to the reader at that grid point, as the live view would
        first = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        return w.VBox([_message(f"{where}: {first}")], layout=w.Layout(width="100%"))
    image = w.Image(value=png, format="png",
                    layout=w.Layout(width="100%", max_width=f"{width}px", height="auto"))
    image.add_class("hb-figure")
    images = [image]
    if phone is not None:  # the book's pages show this one instead on a phone (CSS above)
        image.add_class("hb-wide-only")
        small = w.Image(value=phone[0], format="png",
                        layout=w.Layout(width="100%", max_width=f"{phone[1]}px", height="auto"))
        small.add_class("hb-figure")
        small.add_class("hb-phone-only")
        images.append(small)
    text = w.HTML(numbers or "")
    text.add_class("hb-numbers")
    return w.VBox([*images, text], layout=w.Layout(width="100%"))


def _phone_png(fig) -> tuple[bytes, int] | None:
    """In the book's build, a figure too wide for a phone drawn again at phone width
    (:func:`style.png_bytes`: same fonts, panels stacked), as a palette PNG with its width in px;
    otherwise ``None``. A blitted view's pixels (:class:`~.vehicle_live.BlitPixels`) are drawn again by
    their view (:meth:`~.vehicle_live.BlitFigure.phone_png`)."""
    if not book_outputs():
        return None
    if isinstance(fig, np.ndarray):  # a blitted view's pixels: that view draws the state again
        blit = getattr(fig, "blit", None)
        if blit is None or fig.shape[1] <= style.PHONE_MAX_WIDTH * style.DPI:
            return None
        png = blit.phone_png()
    elif style.needs_phone_image(fig):
        png = style.png_bytes(fig, style.PHONE_WIDTH)
    else:
        return None
    with PILImage.open(io.BytesIO(png)) as img:
        pixels = np.asarray(img.convert("RGB"))
    return _png(pixels), pixels.shape[1]


def _grid_text(axes: Sequence[Axis]) -> str:
    parts = []
    for a in axes:
        labels = a.labels
        shown = ", ".join(labels) if len(labels) <= 8 else f"{labels[0]}, {labels[1]}, …, {labels[-1]} ({len(labels)} values)"
        parts.append(f"{_html.escape(a.description)} ∈ {{{_html.escape(shown)}}}")
    return " × ".join(parts)


def _note(axes: Sequence[Axis], note: str) -> w.HTML:
    n = 1
    for a in axes:
        n *= len(a.values)
    extra = f" {note}" if note else ""
    body = (f"<b>Precomputed, no kernel needed:</b> the package drew these {n} settings when the book was built, "
            f"over the grid {_grid_text(axes)}; every other parameter is at the paper's value.{extra} "
            "For the full range, run the view live: <code>make app</code> (the classroom app) or "
            "<code>make lab</code> on your machine, or open this chapter with the launch buttons "
            "(Binder, Colab) at the top of the page.")
    out = w.HTML(f"<div class='hb-note'>{body}</div>")
    out.add_class("hb-note-box")
    return out


def _meta(render: Callable, axes: Sequence[Axis]) -> str:
    """A hidden record of what was precomputed, so that the browser tests can recompute any shown
    setting through the package (``module:qualname`` of ``render`` and the grid)."""
    target = getattr(render, "func", render)  # a functools.partial names its function
    where = f"{getattr(target, '__module__', '')}:{getattr(target, '__qualname__', '')}"
    kwargs = getattr(render, "keywords", None) or {}
    try:
        grid = json.dumps({"axes": [{"name": a.name, "values": list(a.values), "labels": a.labels} for a in axes],
                           "partial": kwargs})
    except TypeError:  # values or partial arguments that JSON cannot carry: the tests then skip this one
        grid = json.dumps({"axes": [{"name": a.name, "labels": a.labels} for a in axes]})
    return (f"<span class='hb-meta' hidden data-render='{_html.escape(where, quote=True)}' "
            f"data-grid='{_html.escape(grid, quote=True)}'></span>")


def _slider(axis: Axis, label_width: str = "initial") -> w.SelectionSlider:
    s = w.SelectionSlider(options=list(zip(axis.labels, range(len(axis.values)))), index=axis.default_index,
                          description=axis.description, continuous_update=True,
                          style={"description_width": label_width},
                          layout=w.Layout(width="100%", max_width="560px"))
    s.add_class("hb-explorer-slider")
    return s


def precomputed_explorer(render: Callable[..., tuple[Any, str]], axes: Sequence[Axis], *, note: str = "") -> w.Widget:
    """A view that responds to its sliders without a kernel, from images rendered now.

    Parameters
    ----------
    render : callable
        ``render(**{axis.name: value}) -> (figure, str)``: the figure at one grid setting (a
        matplotlib Figure, rasterised at :data:`style.DPI` and closed here, or its (h, w, 4) uint8
        pixels) and an HTML snippet of the numbers shown beneath it.
        An exception at a grid point is shown there as a one-line message.
    axes : sequence of Axis
        One or two sliders (:data:`MAX_AXES`); at most :data:`MAX_IMAGES` grid points in all.
    note : str
        Extra sentence for the note printed beside the widget (e.g. what is held fixed).

    Returns
    -------
    ipywidgets.VBox
        Sliders, the stacked outputs and the note. The sliders are linked to the stacks with
        :func:`ipywidgets.jslink`, so the embedded page switches images in the browser.
    """
    axes = list(axes)
    if not axes or len(axes) > MAX_AXES:
        raise ValueError(f"axes must hold 1 to {MAX_AXES} Axis objects, got {len(axes)}")
    if not all(isinstance(a, Axis) for a in axes):
        raise ValueError("axes must be suspension.views.static.Axis objects")
    names = [a.name for a in axes]
    if len(set(names)) != len(names):
        raise ValueError(f"axis names must differ, got {names}")
    n = 1
    for a in axes:
        n *= len(a.values)
    if n > MAX_IMAGES:
        raise ValueError(f"the grid has {n} settings; at most {MAX_IMAGES} images fit a page's budget: use fewer values")
    if not callable(render):
        raise ValueError("render must be callable")

    def where(combo: Sequence[int]) -> str:
        return ", ".join(f"{a.description} = {a.labels[i]}" for a, i in zip(axes, combo))

    # one label width for the explorer's sliders, so that their tracks line up (wide enough for the
    # longest label: never clipped); very long labels size themselves
    longest = max(len(a.description) for a in axes)
    label_width = f"{0.62 * longest + 0.8:.1f}em" if longest <= 24 else "initial"
    sliders = [_slider(a, label_width) for a in axes]
    if len(axes) == 1:
        a = axes[0]
        stack = w.Stack([_cell(render, {a.name: v}, where((i,))) for i, v in enumerate(a.values)],
                        selected_index=a.default_index)
        w.jslink((sliders[0], "index"), (stack, "selected_index"))
    else:
        a, b = axes
        inner = []
        for i, va in enumerate(a.values):
            st = w.Stack([_cell(render, {a.name: va, b.name: vb}, where((i, j))) for j, vb in enumerate(b.values)],
                         selected_index=b.default_index)
            w.jslink((sliders[1], "index"), (st, "selected_index"))
            inner.append(st)
        stack = w.Stack(inner, selected_index=a.default_index)
        w.jslink((sliders[0], "index"), (stack, "selected_index"))
    # the class goes on a box around the Stack: html-manager 1.0.15 fails to create the view of a Stack
    # that carries a DOM class while its selected_index is 0 ("Could not create a view"; measured here)
    holder = w.VBox([stack], layout=w.Layout(width="100%"))
    holder.add_class("hb-stack")
    controls = w.VBox(sliders, layout=w.Layout(width="100%"))
    root = w.VBox([w.HTML(CSS + _meta(render, axes)), controls, holder, _note(axes, note)], layout=w.Layout(width="100%"))
    root.add_class("hb-explorer")
    return root


def explorer_images(widget: w.Widget) -> list[bytes]:
    """The PNG bytes of every precomputed image inside an explorer (for tests and page budgets)."""
    todo, out = [widget], []
    while todo:
        x = todo.pop()
        if isinstance(x, w.Image):
            out.append(bytes(x.value))
        todo.extend(getattr(x, "children", ()))
    return out


def explorer_weight(widget: w.Widget) -> int:
    """Bytes the explorer adds to a page: its images base64-encoded (4/3 of the PNG bytes) plus the HTML."""
    todo, total = [widget], 0
    while todo:
        x = todo.pop()
        if isinstance(x, w.Image):
            total += (len(x.value) + 2) // 3 * 4
        elif isinstance(x, w.HTML):
            total += len(x.value.encode())
        todo.extend(getattr(x, "children", ()))
    return total
