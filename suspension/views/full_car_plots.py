"""Figures of the whole-car chapter: body attitude and corner forces of one scenario and controller against the
passive car, and the scenario × controller comparison bars (pure functions of the package's results)."""

from __future__ import annotations

import html
import math

import numpy as np

from ..system.full_car_eval import evaluate
from ..vehicle.full_car import CORNERS
from . import style

WINDOW_S = 3.0
"""Seconds shown of a random road's period (the manoeuvres show their whole simulated window)."""
CORNER_LABELS = {"FL": "front left", "FR": "front right", "RL": "rear left", "RR": "rear right"}


MAX_POINTS = 600
"""Most points drawn per curve (the samples are decimated to it — the figures rasterise faster)."""


def _window(samples: dict) -> np.ndarray:
    idx = np.flatnonzero(samples["t"] <= WINDOW_S)
    return idx[::max(1, idx.size // MAX_POINTS)]


def plot_attitude(ax, samples: dict, reference: dict | None, controller: str) -> None:
    """Pitch and roll (deg) against time (s) of ``samples``; the passive car's dashed if ``reference``."""
    k = _window(samples)
    t = samples["t"][k]
    ax.plot(t, np.degrees(samples["pitch"][k]), color=style.PALETTE[0], label=f"pitch $\\theta$, {controller}")
    ax.plot(t, np.degrees(samples["roll"][k]), color=style.PALETTE[1], label=f"roll $\\varphi$, {controller}")
    if reference is not None:
        kr = _window(reference)
        ax.plot(reference["t"][kr], np.degrees(reference["pitch"][kr]), "--", color=style.PALETTE[0], lw=1,
                label="pitch $\\theta$, passive")
        ax.plot(reference["t"][kr], np.degrees(reference["roll"][kr]), "--", color=style.PALETTE[1], lw=1,
                label="roll $\\varphi$, passive")
    ax.set_xlabel("time $t$ (s)")
    ax.set_ylabel("angle (deg)")
    ax.legend(fontsize=8, loc="best")


def plot_forces(ax, samples: dict) -> None:
    """The four actuator forces (N) against time (s)."""
    k = _window(samples)
    for i, c in enumerate(CORNERS):
        ax.plot(samples["t"][k], samples[f"force_{c}"][k], color=style.PALETTE[i], lw=1,
                label=f"$F$ {CORNER_LABELS[c]}")
    ax.set_xlabel("time $t$ (s)")
    ax.set_ylabel("actuator force (N)")
    ax.legend(fontsize=8, loc="best")


def numbers_html(m: dict, passive: dict) -> str:
    """Key figures of one result beside the passive car's, as a small HTML table."""
    def row(label, f, unit):
        return f"<tr><td style='text-align:left'>{label} ({unit})</td><td>{f(m)}</td><td>{f(passive)}</td></tr>"

    head = "<tr><th style='text-align:left'>quantity</th><th>this controller</th><th>passive</th></tr>"
    body = "".join([
        row("seat a<sub>w</sub>", lambda x: f"{x['a_w_seat']:.3f}", "m/s²"),
        row("roll peak", lambda x: f"{math.degrees(x['roll_peak']):.2f}", "deg"),
        row("pitch peak", lambda x: f"{math.degrees(x['pitch_peak']):.2f}", "deg"),
        row("worst tyre load RMS", lambda x: f"{np.max(x['tyre_load_rms']):.0f}", "N"),
        row("worst force peak", lambda x: f"{np.max(x['force_peak']):.0f}", "N"),
        row("battery, four corners", lambda x: f"{x['battery_power']:.0f}", "W"),
        row("peak power, four corners", lambda x: f"{x['peak_power']:.0f}", "W"),
        row("within limits", lambda x: "yes" if x["within_limits"] else "no: " + html.escape(x["limits"]), ""),
    ])
    return f"<table class='hb-numbers'>{head}{body}</table>"


def render_scenario(scenario: str = "turn", controller: str = "modal+ff"):
    """Figure (attitude and corner forces) and HTML numbers of ``controller`` in ``scenario`` (see
    :func:`suspension.system.full_car_eval.evaluate`), the passive car beside it."""
    m = evaluate(scenario, controller)
    p = evaluate(scenario, "passive")
    return attitude_figure(m, p, scenario, controller), numbers_html(m, p)


def attitude_figure(m: dict, passive: dict, scenario: str, controller: str):
    """Two panels side by side: (a) pitch and roll against the passive car's, (b) the corner forces."""
    fig, (a1, a2) = style.figure(1, 2, size="row2", layout="none")
    fig.subplots_adjust(left=0.08, right=0.99, top=0.9, bottom=0.15, wspace=0.38)
    plot_attitude(a1, m["samples"], None if controller == "passive" else passive["samples"], controller)
    plot_forces(a2, m["samples"])
    style.panel_title(a1, f"(a) attitude: {scenario}")
    style.panel_title(a2, f"(b) forces: {controller}")
    return fig


def plot_comparison(rows: list[dict], field: str = "a_w_seat", ax=None, label: str = "seat $a_w$ (m/s²)"):
    """Grouped bars of ``field`` per scenario (groups) and controller (bars) from report rows."""
    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    if ax is None:
        _, ax = style.figure(size="wide")
    width = 0.8 / len(controllers)
    x = np.arange(len(scenarios))
    for j, c in enumerate(controllers):
        vals = [next(r[field] for r in rows if r["scenario"] == s and r["controller"] == c) for s in scenarios]
        ax.bar(x + (j - (len(controllers) - 1) / 2) * width, vals, width, label=c, color=style.PALETTE[j % 8])
    ax.set_xticks(x, scenarios)
    ax.set_ylabel(label)
    ax.legend(fontsize=8, ncol=3)
    return ax


def plot_road_inputs(coherence_n: np.ndarray, coherence: np.ndarray, frequencies: np.ndarray, heave: np.ndarray,
                     pitch: np.ndarray, speed_kmh: float, axes=None):
    """(a) the left/right coherence against spatial frequency; (b) the wheelbase filter: the heave input
    ``|1 + e^{-jωL/V}|/2`` and pitch input ``|1 - e^{-jωL/V}|/2`` of identical axles against frequency."""
    if axes is None:
        fig, axes = style.figure(1, 2, size="row2")
    a1, a2 = axes
    a1.semilogx(coherence_n, coherence, color=style.PALETTE[0], label="isotropic road, $\\rho = x K_1(x)$")
    a1.set_xlabel("spatial frequency $n$ (cycle/m)")
    a1.set_ylabel("coherence $\\rho$")
    a1.legend(fontsize=8)
    style.panel_title(a1, "(a) left–right coherence")
    a2.plot(frequencies, heave, color=style.PALETTE[1], label="heave input $|1 + e^{-j\\omega L/V}|/2$")
    a2.plot(frequencies, pitch, color=style.PALETTE[2], label="pitch input $|1 - e^{-j\\omega L/V}|/2$")
    a2.set_xlabel("frequency $f$ (Hz)")
    a2.set_ylabel("gain")
    a2.legend(fontsize=8, loc="lower right")
    style.panel_title(a2, f"(b) wheelbase filter, {speed_kmh:.0f} km/h")
    return axes
