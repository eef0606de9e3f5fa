"""Figures of the control chapter: the MathWorks benchmark, the controllers on a random road and the
comfort–energy trade-off. Every function draws numbers computed by :mod:`suspension.system.control`
and :mod:`suspension.system.control_benchmark`; units are in every axis label."""

from __future__ import annotations

import numpy as np

from . import style

CONTROLLER_STYLE = {
    "passive": style.SUSPENSION_STYLE["passive"] | {"label": "passive (actuator as damper)"},
    "skyhook": style.SUSPENSION_STYLE["electromagnetic"] | {"label": "skyhook (paper eq. (6))"},
    "groundhook": {"color": "#D55E00", "linestyle": (0, (6, 2)), "linewidth": 1.8, "label": "groundhook"},
    "hybrid": {"color": "#009E73", "linestyle": (0, (1.5, 1.5)), "linewidth": 2.0, "label": "hybrid"},
    "lqr": {"color": "#CC79A7", "linestyle": (0, (5, 2, 1, 2)), "linewidth": 1.8, "label": "LQR"},
    "hinf": {"color": "#E69F00", "linestyle": (0, (3, 1, 1, 1, 1, 1)), "linewidth": 1.8, "label": "H∞ (β = 0.5)"},
}
"""Line style per controller (distinct dash patterns where curves overlap)."""

BENCH_STYLE = {
    "open loop": {"color": "#555555", "linestyle": "-", "linewidth": 2.2},
    "β = 0.01": {"color": "#0072B2", "linestyle": (0, (6, 2)), "linewidth": 1.6},
    "β = 0.5": {"color": "#009E73", "linestyle": (0, (1.5, 1.5)), "linewidth": 2.0},
    "β = 0.99": {"color": "#D55E00", "linestyle": (0, (5, 2, 1, 2)), "linewidth": 1.6},
}


def plot_benchmark_gains(gains: dict, axes=None):
    """Road → body acceleration and road → suspension deflection, open loop and the three β designs
    (:func:`suspension.system.control_benchmark.gains`)."""
    if axes is None:
        _, axes = style.figure(1, 2, size="row2")
    w = gains["omega"]["rad/s"]
    for name, g in gains.items():
        if name == "omega":
            continue
        st = BENCH_STYLE.get(name, {})
        axes[0].loglog(w, g["ab"], label=name, **st)
        axes[1].loglog(w, g["sd"], label=name, **st)
    style.panel_title(axes[0], "(a) road → body acceleration")
    style.panel_title(axes[1], "(b) road → deflection")
    axes[0].set_ylabel("|a_b / r| ((m/s²)/m)")
    axes[1].set_ylabel("|sd / r| (m/m)")
    for ax in axes:
        ax.set_xlabel("ω (rad/s)")
        ax.grid(True, which="both", alpha=0.3)
    axes[1].legend(loc="lower left")
    return axes


def plot_bump(responses: dict, axes=None):
    """Bump responses (:func:`suspension.system.control_benchmark.bump_response` per design): body travel,
    body acceleration, suspension deflection and actuator force against time."""
    if axes is None:
        _, axes = style.figure(2, 2, size="tall", sharex=True)
    axes = np.asarray(axes).ravel()
    panels = (("z_s", 1e3, "body travel (mm)"), ("a_s", 1.0, "body acceleration (m/s²)"),
              ("deflection", 1e3, "deflection (mm)"), ("force", 1.0, "actuator force (N)"))
    for name, r in responses.items():
        st = BENCH_STYLE.get(name, {})
        for ax, (key, scale, _) in zip(axes, panels):
            ax.plot(r["t"], scale * r[key], label=name, **st)
    axes[0].plot(next(iter(responses.values()))["t"], 1e3 * next(iter(responses.values()))["road"], color="0.6",
                 lw=1.0, label="road")
    for k, (ax, (_, _, label)) in enumerate(zip(axes, panels)):
        style.panel_title(ax, f"({'abcd'[k]}) {label.split(' (')[0]}")
        ax.set_ylabel(label)
    for ax in axes[2:]:
        ax.set_xlabel("t (s)")
    axes[0].legend(loc="upper right", fontsize=9)
    return axes


def plot_comparison(df, axes=None):
    """Bars of comfort, road holding, travel and energy per controller (:func:`suspension.report.control.comparison`)."""
    if axes is None:
        _, axes = style.figure(2, 2, size="tall")
    axes = np.asarray(axes).ravel()
    names = list(df.index)
    colors = [CONTROLLER_STYLE.get(n, {}).get("color", "C0") for n in names]
    cols = (("a_w", "a_w (m/s²)"), ("tyre_load_rms_N", "tyre load RMS (N)"), ("travel_rms_mm", "travel RMS (mm)"),
            ("electrical_power_W", "battery power (W)"))
    for k, (ax, (col, label)) in enumerate(zip(axes, cols)):
        ax.bar(range(len(names)), df[col].to_numpy(), color=colors)
        ax.set_xticks(range(len(names)), names, rotation=35, ha="right")
        ax.set_ylabel(label)
        style.panel_title(ax, f"({'abcd'[k]}) {label.split(' (')[0]}")
        ax.axhline(0, color="0.3", lw=0.8)
    return axes


def plot_pareto(rows: list[dict], cost: dict | None = None, ax=None):
    """Comfort ``a_w`` against the mean battery power of a :func:`suspension.system.control.pareto` sweep;
    the non-dominated designs joined, the paper's skyhook and its better alternatives marked."""
    if ax is None:
        _, ax = style.figure(size="wide")
    fam_style = {"skyhook": ("o", CONTROLLER_STYLE["skyhook"]["color"]), "lqr": ("s", CONTROLLER_STYLE["lqr"]["color"])}
    for fam, (marker, color) in fam_style.items():
        ok = [r for r in rows if r["family"] == fam and r["eligible"]]
        bad = [r for r in rows if r["family"] == fam and not r["eligible"]]
        ax.plot([r["electrical_power_W"] for r in ok], [r["a_w"] for r in ok], marker, color=color, ms=6,
                linestyle="none", label=f"{fam}")
        ax.plot([r["electrical_power_W"] for r in bad], [r["a_w"] for r in bad], marker, color=color, ms=6,
                mfc="none", linestyle="none", label=f"{fam}: more tyre load or out of limits")
    front = sorted((r for r in rows if r["on_front"]), key=lambda r: r["electrical_power_W"])
    ax.plot([r["electrical_power_W"] for r in front], [r["a_w"] for r in front], "-", color="0.2", lw=1.2,
            label="front (no worse road holding)")
    if cost:
        s = cost["skyhook"]
        ax.plot(s["electrical_power_W"], s["a_w"], "*", color="#E69F00", ms=15, mec="k", label="paper's skyhook")
        if cost.get("same_comfort"):
            r = cost["same_comfort"]
            ax.annotate("", xy=(r["electrical_power_W"], r["a_w"]), xytext=(s["electrical_power_W"], s["a_w"]),
                        arrowprops={"arrowstyle": "->", "color": "#E69F00", "lw": 1.5})
    ax.set_xlabel("mean battery power (W, negative = regenerated)")
    ax.set_ylabel("a_w (m/s², ISO 2631-1 W_k)")
    ax.legend(fontsize=8.5, loc="best")
    return ax


def plot_spectra(curves: dict, ax=None):
    """Weighted body-acceleration amplitude per road line (:func:`suspension.system.control.spectra`) for
    several controllers, keyed by controller name."""
    if ax is None:
        _, ax = style.figure(size="wide")
    for name, s in curves.items():
        st = CONTROLLER_STYLE.get(name, {"label": name})
        ax.semilogx(s["f"], 1e3 * s["a_w"], **st)
    ax.set_xlabel("f (Hz)")
    ax.set_ylabel("W_k-weighted |a_s| per line (mm/s²)")
    ax.set_xlim(0.3, 40)
    ax.legend(fontsize=9)
    return ax
