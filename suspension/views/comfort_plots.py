"""Figures of the comfort chapter."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from scipy import signal

from ..vehicle.comfort import FDP_DURATIONS_H, ISO2631_1_TABLE, boundary, weighting_gain, weighting_sos
from ..vehicle.road import ISO8608_CLASSES, RandomRoad, band_psd, iso8608_psd
from . import style


def _labels_apart(ax, items, min_px: float = 15.0, alternatives: tuple[float, ...] = (), **text_kw) -> list[str]:
    """Write ``(x, y, text)`` labels so that none sits within ``min_px`` of one already written: a label
    that would collide tries each x of ``alternatives`` in turn (same y), and is left out only if all of
    them collide. Returns the texts left out (the first item of ``items`` is always written)."""
    placed, left_out = [], []
    for x, y, text in items:
        for xx in (x, *alternatives):
            px = ax.transData.transform((xx, y))
            if all(np.hypot(*(px - q)) >= min_px for q in placed):
                ax.text(xx, y, text, **text_kw)
                placed.append(px)
                break
        else:
            left_out.append(text)
    return left_out


def plot_weightings(fs: float = 1000.0, ax: plt.Axes | None = None) -> plt.Axes:
    """W_k and W_d: analog definition, digital filter at ``fs``, and the standard's table."""
    if ax is None:
        _, ax = style.figure(size="wide")
    f = np.logspace(-1, np.log10(400), 400)
    fc = np.array(sorted(ISO2631_1_TABLE))
    for j, (name, col) in enumerate((("Wk", "C0"), ("Wd", "C1"))):
        tex = f"$W_{name[1]}$"
        ax.loglog(f, weighting_gain(f, name), color=col, label=f"{tex} analog")
        fd = f[f < fs / 2.2]
        _, h = signal.sosfreqz(weighting_sos(name, fs), worN=fd, fs=fs)
        ax.loglog(fd, np.abs(h), "--", color=col, lw=0.8, label=f"{tex} digital, {fs:.0f} Hz")
        ax.loglog(fc, [ISO2631_1_TABLE[c][j] / 1000 for c in fc], "o", ms=3, color=col, label=f"{tex} ISO 2631-1 table")
    ax.set_ylim(1e-3, 2)
    ax.set_xlabel("frequency f (Hz)")
    ax.set_ylabel("weighting factor (–)")
    ax.legend(fontsize=9, ncols=2, loc="lower center")
    return ax


def plot_boundaries(points: dict | None = None, kind: str = "reduced-comfort", ax: plt.Axes | None = None) -> plt.Axes:
    """ISO 2631 (1985) vertical boundaries for each tabulated exposure, with optional (f, a_rms) points."""
    if ax is None:
        _, ax = style.figure(size="wide")
    f = np.logspace(0, np.log10(80), 200)
    items = []
    for n, T in enumerate(FDP_DURATIONS_H):
        label = f"{T * 60:.0f} min" if T < 1 else f"{T:g} h"
        ax.loglog(f, [boundary(x, T, kind) for x in f], color="0.6", lw=0.9,
                  label=f"{kind} boundary, one per exposure time (labelled at right)" if n == 0 else None)
        items.append((85, boundary(80, T, kind), label))
    ax.set_xlim(1, 260)
    if points:
        for k, (label, pts) in enumerate(points.items()):
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], "os^"[k % 3], ms=7, label=label,
                      color=style.PALETTE[k])
    ax.legend(loc="lower right", fontsize=9)
    ax.set_xlabel("frequency f (Hz)")
    ax.set_ylabel("RMS acceleration (m/s²)")
    ax.set_title(f"ISO 2631 (1985) {kind} boundary, by exposure time", loc="left", fontsize=11)
    ax.figure.canvas.draw()
    # every boundary is labelled: one too close to its neighbour moves to a second column
    _labels_apart(ax, items, min_px=13, alternatives=(150,), fontsize=9.5, va="center")
    return ax


def plot_psd_check(road: RandomRoad, ax: plt.Axes | None = None) -> plt.Axes:
    """One-third-octave PSD of one generated profile period against the ISO 8608 class lines."""
    if ax is None:
        _, ax = style.figure(size="wide")
    c, g, ref = band_psd(road)
    ax.loglog(c, g, "o", ms=5, color=style.PALETTE[0], label=f"generated profile, class {road.road_class} (1/3-octave bands)")
    nn = np.logspace(np.log10(road.n[0]), np.log10(road.n[-1]), 50)
    for cls in ISO8608_CLASSES:
        ax.loglog(nn, iso8608_psd(nn, cls), color="0.6", lw=0.8)
        ax.text(nn[0] * 0.95, iso8608_psd(nn[:1], cls)[0], cls, fontsize=10, ha="right", va="center")
    ax.set_xlim(nn[0] * 0.6, nn[-1] * 1.1)
    ax.set_xlabel("spatial frequency n (cycles/m)")
    ax.set_ylabel("$G_d(n)$ (m³)")
    ax.legend(loc="upper right")
    return ax


def plot_carpet(c: dict, ax: plt.Axes | None = None) -> plt.Axes:
    """Comfort (:math:`a_w`, m/s²) against road holding (tyre-load ratio) over a grid of C and b_s."""
    if ax is None:
        _, ax = style.figure(size="square")
    A, T = c["a_w"], c["tyre_load_ratio"]
    blue, orange = style.PALETTE[0], style.PALETTE[4]
    for i in range(len(c["C"])):
        ax.plot(100 * T[i], A[i], "-", color=blue, lw=1.2)
    for j in range(len(c["b_s"])):
        ax.plot(100 * T[:, j], A[:, j], ls=(0, (4, 2)), color=orange, lw=1.2)
    ax.plot([], [], "-", color=blue, label="constant C, $b_s$ varies")
    ax.plot([], [], ls=(0, (4, 2)), color=orange, label="constant $b_s$, C varies")
    ax.figure.canvas.draw()
    _labels_apart(ax, [(100 * T[i, 0], A[i, 0], f" C={C:.0f}") for i, C in enumerate(c["C"])], min_px=13,
                  fontsize=9.5, color=blue, ha="left", va="center")
    _labels_apart(ax, [(100 * T[0, j], A[0, j], f"$b_s$={b:.0f} ") for j, b in enumerate(c["b_s"])], min_px=13,
                  fontsize=9.5, color=orange, ha="right", va="top")
    ax.margins(x=0.18, y=0.08)
    ax.set_xlabel("RMS dynamic tyre load / static load (%)")
    ax.set_ylabel("$a_w$, $W_k$ weighted RMS (m/s²)")
    ax.legend(loc="upper right", fontsize=9.5)
    return ax
