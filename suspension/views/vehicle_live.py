"""Fast redraws for the live (kernel) views: one persistent figure whose static parts are rendered
once and whose moving artists are blitted onto that background, encoded as a PNG for an
:class:`ipywidgets.Image`.

Measured on the transmissibility view (three log-log panels): a full ``savefig`` per update costs
300–500 ms, almost all of it in tick and label layout; restoring the rendered background and drawing
only the nine curves costs a few milliseconds plus the PNG encoding. Axis limits are part of the
background: :meth:`BlitFigure.fit` re-renders it only when the data leave the limits (or shrink far
inside them), which a slider move rarely causes.
"""

from __future__ import annotations

import io

import numpy as np
from PIL import Image as PILImage

from . import style


class BlitPixels(np.ndarray):
    """The pixels of a :class:`BlitFigure` (an ordinary (h, w, 4) uint8 array) that keep the view they
    came from as ``blit``, so that a precomputed explorer can draw the same state at phone width."""

    blit: BlitFigure | None = None


class BlitFigure:
    """A figure with a cached background and animated artists.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure, fully built (labels, titles, legends).
    artists : sequence of matplotlib.artist.Artist
        The artists that change between updates (lines, texts).
    """

    def __init__(self, fig, artists) -> None:
        self.fig = fig
        self.artists = list(artists)
        for a in self.artists:
            a.set_animated(True)
        self._bg = None
        self.redraws = 0
        self._layout = fig.get_layout_engine()

    def refresh_background(self, layout: bool = True) -> None:
        """Render the static parts (after a change of limits or labels), laying the axes out again
        unless ``layout`` is false (then they stay where they are)."""
        canvas = self.fig.canvas
        if self._layout is not None and layout:
            self.fig.set_layout_engine(self._layout)
        canvas.draw()
        if self._layout is not None:  # freeze the layout: blitted artists must not move it
            self.fig.set_layout_engine("none")
        self._bg = canvas.copy_from_bbox(self.fig.bbox)
        self.redraws += 1

    def phone_png(self) -> bytes:
        """The current state drawn at phone width (:func:`style.png_bytes`: same fonts, a row of panels
        stacked) as a palette PNG: every artist drawn and the axes laid out for that width; the figure is
        then left as it was (:func:`style.png_bytes` puts its axes back) and its background redrawn, so
        that the desktop image is unchanged."""
        for a in self.artists:
            a.set_animated(False)
        try:
            if self._layout is not None:
                self.fig.set_layout_engine(self._layout)
            return style.palette_png(style.png_bytes(self.fig, style.PHONE_WIDTH))
        finally:
            for a in self.artists:
                a.set_animated(True)
            if self._layout is not None:
                self.fig.set_layout_engine("none")
            self.refresh_background(layout=False)

    def fit(self, ax, y: np.ndarray | list, log: bool = False, margin: float = 1.1, shrink: float = 0.25) -> None:
        """Widen (or tighten) ``ax``'s y-limits if the data ``y`` leave them or fill less than ``shrink`` of them."""
        vals = np.concatenate([np.ravel(v) for v in y]) if isinstance(y, list) else np.ravel(y)
        vals = vals[np.isfinite(vals)]
        if vals.size == 0:
            return
        lo, hi = ax.get_ylim()
        if log:
            vals = vals[vals > 0]
            if vals.size == 0:
                return
            dlo, dhi = vals.min(), vals.max()
            span = np.log10(hi / lo)
            need = dlo < lo or dhi > hi or np.log10(dhi / dlo) < shrink * span
            if need:
                ax.set_ylim(10 ** np.floor(np.log10(dlo) - 0.1), 10 ** np.ceil(np.log10(dhi) + 0.1))
                self._bg = None
            return
        dlo, dhi = vals.min(), vals.max()
        amp = max(abs(dlo), abs(dhi), 1e-12)
        headroom = 1.35 * margin   # new limits leave room, so that small changes do not re-render again
        need = dlo < lo or dhi > hi or (hi - lo) > 2 * headroom * amp / shrink
        if need:
            pad = headroom * amp
            ax.set_ylim(-pad if dlo < 0 else -0.05 * pad, pad if dhi > 0 else 0.05 * pad)
            self._bg = None

    def rgba(self) -> BlitPixels:
        """The current state as an (h, w, 4) uint8 array (background + artists) that knows this view."""
        if self._bg is None:
            self.refresh_background()
        canvas = self.fig.canvas
        canvas.restore_region(self._bg)
        for a in self.artists:
            a.axes.draw_artist(a) if a.axes is not None else self.fig.draw_artist(a)
        pixels = np.asarray(canvas.buffer_rgba()).copy().view(BlitPixels)
        pixels.blit = self
        return pixels

    def png(self) -> bytes:
        """The current state as PNG bytes (background + artists)."""
        buf = self.rgba()
        img = PILImage.frombuffer("RGBA", (buf.shape[1], buf.shape[0]), buf.tobytes(), "raw", "RGBA", 0, 1)
        out = io.BytesIO()
        img.convert("RGB").save(out, format="PNG", compress_level=1)
        return out.getvalue()

    def snapshot(self):
        """The current state as a new axes-free :class:`~matplotlib.figure.Figure` holding the rendered
        pixels (what :func:`suspension.views.static.precomputed_explorer` rasterises: saving it at the
        same dpi reproduces the pixels without laying out the axes again)."""
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        arr = self.rgba()
        dpi = self.fig.dpi
        fig = Figure(figsize=(arr.shape[1] / dpi, arr.shape[0] / dpi), dpi=dpi)
        FigureCanvasAgg(fig)
        fig.figimage(arr, 0, 0, resize=False, origin="upper")
        return fig
