"""Figures and tables of the Requirements chapter (static at default values; the live views of
:mod:`suspension.views.vehicle_widgets` and the precomputed explorers of
:mod:`suspension.views.vehicle_explorers` draw the same artists)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from .. import paper
from ..vehicle.quarter_car import TABLE_I, QuarterCar, invariant_point, modes, state_space, uncoupled_frequencies
from ..vehicle.requirements import (
    WINDOWS,
    ActuatorRequirements,
    actuator_requirements,
    design_envelope,
    requirements_for,
    window_sweep,
)
from ..vehicle.response import Response, frequency_response
from ..vehicle.road import Road
from . import style
from .style import SUSPENSION_STYLE, panel_title

KINDS = ("passive", "hydraulic", "electromagnetic")
SUSPENSION_LABELS = {k: SUSPENSION_STYLE[k]["label"] for k in KINDS}

QUANTITY_LABELS = {
    "max_stroke": "stroke, peak to peak", "max_velocity": "largest relative velocity", "peak_force": "peak force",
    "rms_force": "RMS force", "peak_power": "peak power", "rms_power": "RMS power", "comfort_time": "reduced-comfort time",
    "mean_power": "mean power",
}
"""Readable names of the requirement quantities (tables never show snake_case)."""

TRANSMISSIBILITY = (("a_s", "(a) body accel.", "$|\\ddot z_s / z_r|$ (1/s²)"),
                    ("deflection", "(b) deflection", "$|(z_s-z_u)/z_r|$ (–)"),
                    ("tyre_load", "(c) tyre load", "$|F_t / z_r|$ (N/m)"))


def _clean(x: float, digits: int) -> float:
    """Round and drop the sign of a rounded zero (no "-0.0" in tables)."""
    r = round(float(x), digits)
    return 0.0 if r == 0 else r


def plot_run(response: Response, title: str = "", axes: np.ndarray | None = None) -> np.ndarray:
    """Actuator force (as in paper Figs 6–7), deflection and power of one run, against time."""
    if axes is None:
        _, axes = style.figure(3, 1, size="tall", sharex=True)
    t = response.t
    axes[0].plot(t, response["force"], color=SUSPENSION_STYLE["electromagnetic"]["color"])
    axes[0].set_ylabel("$F_A$ (N)")
    panel_title(axes[0], "(a) actuator force" + (f" — {title}" if title else ""))
    axes[1].plot(t, 1e3 * response["deflection"], color="#D55E00", label="deflection $z_s-z_u$")
    axes[1].plot(t, 1e3 * response.road, color="0.45", lw=1.0, ls=(0, (4, 2)), label="road $z_r$")
    axes[1].set_ylabel("displacement (mm)")
    axes[1].legend(loc="lower right", ncols=2)
    panel_title(axes[1], "(b) deflection and road")
    p = response.power
    axes[2].fill_between(t, p, 0, where=p >= 0, color="#D55E00", alpha=0.6, label="delivered (motor)")
    axes[2].fill_between(t, p, 0, where=p < 0, color="#009E73", alpha=0.6, label="absorbed (generator)")
    axes[2].set_ylabel("power $F_A(\\dot z_s-\\dot z_u)$ (W)")
    axes[2].set_xlabel("time t (s)")
    axes[2].legend(loc="lower right", ncols=2)
    panel_title(axes[2], "(c) mechanical power of the actuator")
    return axes


def plot_transmissibility(params: QuarterCar = TABLE_I, f_min: float = 0.1, f_max: float = 30.0,
                          axes: np.ndarray | None = None, mark_invariant: bool = True) -> np.ndarray:
    """Road-to-body acceleration, deflection and tyre-load gains of the three suspensions.

    The hydraulic (friction-free) and electromagnetic suspensions are the same linear system, so
    their curves coincide exactly: the hydraulic one is drawn wide and dashed beneath the other.
    """
    f = np.logspace(np.log10(f_min), np.log10(f_max), 400)
    if axes is None:
        _, axes = style.figure(1, 3, size="row3")
    for kind in KINDS:
        ss = state_space(params, kind)
        for ax, (out, _, _) in zip(axes, TRANSMISSIBILITY):
            ax.loglog(f, np.abs(frequency_response(ss, f, out)), **SUSPENSION_STYLE[kind])
    for ax, (_, title, ylabel) in zip(axes, TRANSMISSIBILITY):
        ax.set_xlabel("frequency f (Hz)")
        ax.set_ylabel(ylabel)
        panel_title(ax, title)
    if mark_invariant:
        f0, g = invariant_point(params)
        axes[0].plot([f0], [g], "o", ms=7, mfc="none", mec="k", mew=1.4, zorder=5)
        axes[0].annotate("invariant\npoint", (f0, g), xytext=(0.35, 0.12), textcoords="axes fraction",
                         fontsize=10, arrowprops=dict(arrowstyle="-", lw=0.8))
    axes[0].figure.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncols=3, fontsize=9.5)
    return axes


def plot_invariant_point(params: QuarterCar = TABLE_I, dampings=(250.0, 1000.0, 4000.0),
                         skyhook_gains=(0.0, 3000.0, 8000.0), ax: plt.Axes | None = None) -> plt.Axes:
    """Body acceleration per road displacement for many dampers and skyhook gains: every curve passes
    through (√(k_t/m_u)/2π, k_t/m_s); the paper's 9 Hz test sine is marked."""
    if ax is None:
        _, ax = style.figure(size="wide")
    f = np.logspace(np.log10(3.0), np.log10(20.0), 500)
    dashes = ["-", (0, (5, 2)), (0, (1.5, 1.5))]
    colours = style.PALETTE[:len(skyhook_gains)]
    for j, C in enumerate(skyhook_gains):
        for i, b in enumerate(dampings):
            p = params.with_(damping=b, skyhook_gain=C)
            ax.loglog(f, np.abs(frequency_response(state_space(p, "electromagnetic"), f, "a_s")),
                      color=colours[j], ls=dashes[i % 3], lw=1.5,
                      label=f"C = {C:.0f}, $b_s$ = {b:.0f} N·s/m")
    f0, g = invariant_point(params)
    ax.plot([f0], [g], "o", ms=9, mfc="none", mec="k", mew=1.6, zorder=5, label=f"$k_t/m_s$ at {f0:.2f} Hz")
    ax.axvline(9.0, color="0.3", lw=0.9, ls=(0, (2, 2)))
    ax.text(8.85, 0.03, "paper's 9 Hz sine", transform=ax.get_xaxis_transform(), rotation=90, va="bottom", ha="right",
            fontsize=9.5, color="0.3")
    ax.set_xlabel("frequency f (Hz)")
    ax.set_ylabel("$|\\ddot z_s / z_r|$ (1/s²)")
    ax.figure.legend(*ax.get_legend_handles_labels(), fontsize=8.5, ncols=3, loc="outside lower center")
    return ax


def plot_window_sweep(roads: dict[str, tuple[Road, dict[str, float]]], durations: np.ndarray,
                      quantities: tuple[str, ...] = ("rms_force", "rms_power"), ax: plt.Axes | None = None) -> plt.Axes:
    """Ratio computed/paper of RMS figures against the length of the run from rest."""
    if ax is None:
        _, ax = style.figure(size="wide")
    colours = style.PALETTE
    for k, (name, (road, published)) in enumerate(roads.items()):
        sweep = window_sweep(road, durations)
        for q, ls in zip(quantities, ("-", (0, (5, 2)))):
            if q in published:
                ax.plot(durations, sweep[q] / published[q], ls=ls, color=colours[k],
                        label=f"{name}: {QUANTITY_LABELS.get(q, q)}")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xlabel("length of the run from rest, T (s)")
    ax.set_ylabel("ours / paper (–)")
    ax.legend(fontsize=8.5, ncols=3, loc="upper right")
    return ax


def plot_identifiability(fit, ax: plt.Axes | None = None) -> plt.Axes:
    """RMS deviation of Table III's six RMS rows against the run length, with the consistency threshold,
    the consistent intervals (shaded) and the minima below it."""
    if ax is None:
        _, ax = style.figure(size="wide")
    ax.semilogy(fit.durations, 100 * fit.deviation, color=style.PALETTE[0], lw=1.6,
                label="RMS of the six relative deviations")
    ax.axhline(100 * fit.threshold, color="#D55E00", ls=(0, (5, 2)), lw=1.4,
               label=f"printing noise of the tables, {100 * fit.threshold:.2f} %")
    for lo, hi in fit.consistent:
        ax.axvspan(lo - 0.003, hi + 0.003, color="#E69F00", alpha=0.35, lw=0)
    labelled: list[float] = []
    for T, e in fit.minima:
        ax.plot([T], [100 * e], "o", color="k", ms=5)
        if all(abs(T - x) > 0.15 for x in labelled):   # one label per cluster of minima (no overlaps)
            ax.annotate(f"{T:.3g} s", (T, 100 * e), xytext=(0, -15), textcoords="offset points", ha="center",
                        fontsize=10)
            labelled.append(T)
    ax.set_xlabel("length of the run from rest, T (s)")
    ax.set_ylabel("deviation (%)")
    ax.set_ylim(0.08, 100)
    ax.legend(loc="upper right", fontsize=9.5)
    return ax


def requirements_frame(req: ActuatorRequirements, published: dict[str, float] | None = None) -> pd.DataFrame:
    """One run's requirements in the paper's units, beside the paper's values if given."""
    rows = []
    for q, (unit, scale) in paper.UNITS.items():
        ours = getattr(req, q) * scale
        row = {"quantity": f"{QUANTITY_LABELS[q]} ({unit})", "ours": _clean(ours, 3)}
        if published is not None:
            pub = published.get(q)
            row["paper"] = "—" if pub is None else f"{pub:g}"
            row["deviation (%)"] = "—" if pub is None else f"{_clean(100 * (ours / pub - 1), 1):+.1f}"
        rows.append(row)
    return pd.DataFrame(rows).set_index("quantity")


def comparison_frame(rows: list[dict]) -> pd.DataFrame:
    """Rows of :func:`suspension.report.reproduce.report` as a table, one column pair per window, with the basis."""
    out = []
    keys = []
    for r in rows:
        key = (f"{r['table']}-{r['case']}", f"{QUANTITY_LABELS.get(r['quantity'], r['quantity'])} ({r['unit']})")
        if key not in keys:
            keys.append(key)
    by = {(f"{r['table']}-{r['case']}", f"{QUANTITY_LABELS.get(r['quantity'], r['quantity'])} ({r['unit']})", r["window"]): r
          for r in rows}
    for key in keys:
        first = next(by[(key[0], key[1], w)] for w in WINDOWS if (key[0], key[1], w) in by)
        row = {"table-case": key[0], "quantity": key[1], "paper": f"{first['paper']:g}"}
        for w in WINDOWS:
            r = by.get((key[0], key[1], w))
            if r is None:
                row[f"ours, {w}"] = row[f"dev. {w} (%)"] = row[f"basis, {w}"] = "—"
                continue
            row[f"ours, {w}"] = f"{r['computed']:.4g}"
            row[f"dev. {w} (%)"] = f"{_clean(100 * r['deviation'], 1):+.1f}"
            row[f"basis, {w}"] = r["basis"]
        out.append(row)
    return pd.DataFrame(out).set_index(["table-case", "quantity"])


def modes_frame(params: QuarterCar = TABLE_I) -> pd.DataFrame:
    """Paper eqs (7)–(8) beside the coupled modes of each suspension (Hz, damping ratio)."""

    fs, fu = uncoupled_frequencies(params)
    rows = [{"model": "uncoupled, paper eqs (7)–(8)", "body f_n (Hz)": f"{fs:.3f}", "body ζ (–)": "—",
             "wheel f_n (Hz)": f"{fu:.3f}", "wheel ζ (–)": "—"}]
    for kind, label in SUSPENSION_LABELS.items():
        m = modes(params, kind)
        body = max(m, key=lambda x: x.sprung_share)
        wheel = min(m, key=lambda x: x.sprung_share)
        rows.append({"model": label, "body f_n (Hz)": f"{body.natural_frequency:.3f}",
                     "body ζ (–)": f"{body.damping_ratio:.3f}", "wheel f_n (Hz)": f"{wheel.natural_frequency:.3f}",
                     "wheel ζ (–)": f"{wheel.damping_ratio:.3f}"})
    return pd.DataFrame(rows).set_index("model")


def compare_requirements(responses: dict[str, Response]) -> pd.DataFrame:
    """Requirements of several runs side by side, in the paper's units."""

    cols = {}
    for label, resp in responses.items():
        req = actuator_requirements(resp)
        cols[label] = {f"{QUANTITY_LABELS[q]} ({unit})": _clean(getattr(req, q) * scale, 3)
                       for q, (unit, scale) in paper.UNITS.items()}
        cols[label]["mean power (W)"] = _clean(req.mean_power, 3)
    return pd.DataFrame(cols)


def envelope_frame(window: str = "start-up") -> pd.DataFrame:
    """Table IV beside the worst case of the three Table III runs."""

    env = design_envelope(window)
    rows = [
        ("stroke (mm)", paper.TABLE_IV["stroke_mm"], 1e3 * env["max_stroke"], env["max_stroke_case"]),
        ("steady-state (RMS) force (N)", paper.TABLE_IV["steady_state_force_N"], env["rms_force"], env["rms_force_case"]),
        ("peak velocity (m/s)", paper.TABLE_IV["peak_velocity_m_s"], env["max_velocity"], env["max_velocity_case"]),
        ("RMS power (W)", paper.TABLE_IV["rms_power_W"], env["rms_power"], env["rms_power_case"]),
        ("peak force (N)", None, env["peak_force"], env["peak_force_case"]),
    ]
    df = pd.DataFrame([{"quantity": q, "paper Table IV": "—" if t4 is None else f"{t4:g}",
                        "worst Table III run": f"{ours:.4g}", "set by case": int(case)} for q, t4, ours, case in rows])
    return df.set_index("quantity")


def windows_frame(road: Road, published: dict[str, float] | None = None) -> pd.DataFrame:
    """Requirements of ``road`` in the start-up and steady-state windows side by side."""

    frames = {w: requirements_frame(requirements_for(road, w), published) for w in WINDOWS}
    first = frames[WINDOWS[0]]
    cols = ["paper"] if published is not None else []
    parts = [f[[c for c in ("ours", "deviation (%)") if c in f.columns]].add_suffix(f", {w}") for w, f in frames.items()]
    return pd.concat([first[cols], *parts], axis=1)
