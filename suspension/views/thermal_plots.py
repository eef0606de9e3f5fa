"""Figures of the cooling chapter: the thermal network, temperature fields, transients, Pareto fronts and
cross-sections of the designs (matplotlib, the handbook's style; SI inputs, labelled in mm, kg, W, °C)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Circle, Rectangle
from matplotlib.tri import Triangulation

from . import style

COOLING_STYLE = {
    "natural": {"color": "#D55E00", "linestyle": "-", "marker": "o", "label": "natural convection"},
    "forced-air": {"color": "#0072B2", "linestyle": (0, (6, 3)), "marker": "s", "label": "forced air"},
    "water": {"color": "#009E73", "linestyle": (0, (1.5, 1.5)), "marker": "^", "label": "water jacket"},
}
TOPOLOGY_MARKER = {"axial": "o", "radial": "s", "halbach": "D"}


def _zigzag(ax, p, q, text=None, color="k", side=1.0, ha="center", at=0.5):
    """A resistor drawn from ``p`` to ``q`` (data units), ``text`` beside it at the fraction ``at`` of the
    way: 0.2 to the left of the direction p -> q (``side`` -1: to its right), aligned ``ha``."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    d = q - p
    n = np.array([-d[1], d[0]]) / (np.hypot(*d) + 1e-12)
    s = np.linspace(0.25, 0.75, 9)
    pts = [p, p + 0.25 * d]
    for k, si in enumerate(s[1:-1]):
        pts.append(p + si * d + (0.08 if k % 2 == 0 else -0.08) * n)
    pts += [p + 0.75 * d, q]
    pts = np.array(pts)
    ax.plot(pts[:, 0], pts[:, 1], color=color, lw=1.3)
    if text:
        m = p + at * d + 0.2 * side * n
        ax.text(m[0], m[1], text, ha=ha, va="center", fontsize=9)


def plot_network(ax=None, column: bool = False):
    """The half-actuator network: parts (mean-temperature nodes) with their T-equivalents, sinks and loss inputs.

    Drawn as a row (the parts from the mover out to the side sink, left to right), or with ``column`` as a
    column (mover at the top), narrow enough for a phone; a row registers the column as its phone image
    (:func:`style.set_phone_figure`)."""
    if ax is None:
        _, ax = style.figure(size="wide")
    ax.set_axis_off()
    if column:
        return _network_column(ax)
    style.set_phone_figure(ax.figure, _network_phone)
    xs = {"mover": 0.0, "winding": 2.0, "armature": 4.0, "housing": 5.6, "side sink": 7.4}
    y0, ycap = 0.0, 2.2
    for name, x in xs.items():
        if name == "side sink":
            continue
        ax.add_patch(Circle((x, y0), 0.18, color="#0072B2" if name == "winding" else "#555555", zorder=3))
        ax.text(x, y0 - 0.45, name, ha="center", va="top")
    _zigzag(ax, (0.18, y0), (1.82, y0), "clearance (air)")
    _zigzag(ax, (2.18, y0), (3.82, y0), "winding + liner")
    _zigzag(ax, (4.18, y0), (5.42, y0), "armature")
    _zigzag(ax, (5.78, y0), (7.2, y0), "h A (side)")
    ax.plot([7.4, 7.4], [-0.4, 0.4], color="#009E73", lw=4)
    ax.text(7.4, -0.55, "ambient or\ncoolant", ha="center", va="top", color="#009E73")
    ax.add_patch(Circle((3.0, ycap), 0.18, color="#555555", zorder=3))
    ax.text(3.0, ycap + 0.3, "end cap", ha="center", va="bottom")
    for name in ("mover", "winding", "armature"):
        _zigzag(ax, (xs[name], y0 + 0.18), (3.0 - 0.1 * np.sign(3.0 - xs[name]), ycap - 0.16))
    ax.text(1.1, 1.55, "axial paths", ha="center", va="center", fontsize=9, rotation=35)
    _zigzag(ax, (3.18, ycap), (5.2, ycap), "h A (caps)")
    ax.plot([5.4, 5.4], [ycap - 0.4, ycap + 0.4], color="#009E73", lw=4)
    ax.text(5.55, ycap, "ambient", ha="left", va="center", color="#009E73")
    ax.annotate("copper loss P(T)", xy=(2.0, y0 - 0.18), xytext=(2.0, -1.6), ha="center",
                arrowprops=dict(arrowstyle="->", color="#0072B2"), color="#0072B2")
    ax.annotate("iron-loss bound", xy=(4.0, y0 - 0.18), xytext=(4.4, -1.6), ha="center",
                arrowprops=dict(arrowstyle="->", color="#555555"))
    ax.set_xlim(-0.8, 8.4)
    ax.set_ylim(-2.1, 3.0)
    ax.set_aspect("equal")
    return ax


def _network_phone(width: float):
    """The network drawn as a column on a new figure ``width`` inches wide (the phone image)."""
    fig, ax = style.figure(size=(width, 1.25 * width))
    _network_column(ax)
    return fig


def _network_column(ax):
    """:func:`plot_network` as a column: the radial chain down the middle with the parts' names and loss
    inputs on its left, the resistors' names on its right, the end cap and its paths to the right."""
    ax.set_axis_off()
    names = ("mover", "winding", "armature", "housing")
    ys = {"mover": 0.0, "winding": -2.2, "armature": -4.4, "housing": -6.2}
    sink = -7.9
    for name, y in ys.items():
        ax.add_patch(Circle((0.0, y), 0.18, color="#0072B2" if name == "winding" else "#555555", zorder=3))
        ax.text(-0.35, y, name, ha="right", va="center")
    chain = [ys[n] for n in names] + [sink]
    # the resistors' names sit where the axial paths are furthest from the chain (clear of them)
    texts = (("clearance (air)", 0.65), ("winding + liner", 0.25), ("armature", 0.5), ("h A (side)", 0.5))
    for (a, b), (text, at) in zip(zip(chain[:-1], chain[1:]), texts):
        _zigzag(ax, (0.0, a - 0.18), (0.0, b + (0.18 if b != sink else 0.0)), text, ha="left", at=at)
    ax.plot([-0.4, 0.4], [sink, sink], color="#009E73", lw=4)
    ax.text(0.55, sink, "ambient or coolant", ha="left", va="center", color="#009E73")
    cap = np.array([4.0, -2.2])
    ax.add_patch(Circle(tuple(cap), 0.18, color="#555555", zorder=3))
    ax.text(cap[0] + 0.3, cap[1], "end cap", ha="left", va="center")
    for name in ("mover", "winding", "armature"):
        p = np.array([0.0, ys[name]])
        d = (cap - p) / np.hypot(*(cap - p))
        _zigzag(ax, p + 0.18 * d, cap - 0.18 * d)
    ax.text(1.3, -0.36, "axial paths", ha="center", va="center", fontsize=9, rotation=-29)
    _zigzag(ax, (cap[0], cap[1] + 0.18), (cap[0], -0.4), "h A (caps)", side=-1.0, ha="left")
    ax.plot([cap[0] - 0.4, cap[0] + 0.4], [-0.2, -0.2], color="#009E73", lw=4)
    ax.text(cap[0], 0.0, "ambient", ha="center", va="bottom", color="#009E73")
    for name, text, colour in (("winding", "copper loss P(T)", "#0072B2"), ("armature", "iron-loss bound", "#555555")):
        ax.annotate(text, xy=(-0.2, ys[name] - 0.12), xytext=(-0.35, ys[name] - 0.75), ha="right", va="center",
                    fontsize=10, color=colour, arrowprops=dict(arrowstyle="->", color=colour))
    ax.set_xlim(-2.9, 5.6)
    ax.set_ylim(sink - 0.5, 0.6)
    ax.set_aspect("equal")
    return ax


def plot_field(field, ax=None, title: str | None = None):
    """Temperature (°C) of an FEA solution over the half actuator (r, z in mm), with the material regions outlined."""
    if ax is None:
        _, ax = style.figure(size="wide")
    mesh = field.mesh
    tri = Triangulation(1e3 * mesh.p[1], 1e3 * mesh.p[0], mesh.t.T)
    T = field.T[: mesh.p.shape[1]]
    pc = ax.tricontourf(tri, T, levels=24, cmap="inferno")
    plt.colorbar(pc, ax=ax, label="temperature (°C)")
    ax.set_xlabel("z from the mid-plane (mm)")
    ax.set_ylabel("r (mm)")
    if title:
        style.panel_title(ax, title)
    return ax


def plot_transients(curves: dict, limit: float | None = None, ax=None):
    """Mean winding temperature (°C) against time (min) for several runs ``{label: Transient}``."""
    if ax is None:
        _, ax = style.figure(size="wide")
    for label, tr in curves.items():
        st = COOLING_STYLE.get(label, {})
        ax.plot(tr.t / 60, tr.temperatures["winding"], color=st.get("color"), linestyle=st.get("linestyle", "-"),
                label=st.get("label", label))
    if limit is not None:
        ax.axhline(limit, color="k", lw=1, linestyle=":", label=f"class limit by resistance ({limit:.0f} °C)")
    ax.set_xlabel("time from a cold start (min)")
    ax.set_ylabel("mean winding temperature (°C)")
    ax.legend(loc="lower right")
    return ax


def plot_fronts(fronts: dict, prototype=None, ax=None, verified=None):
    """Pareto fronts: total mass (kg) against copper loss (W), colour per cooling, marker per topology."""
    if ax is None:
        _, ax = style.figure(size="square")
    for (topology, cooling), f in fronts.items():
        if not f.designs:
            continue
        st = COOLING_STYLE[cooling]
        m = np.array([d.total_mass for d in f.designs])
        p = np.array([d.copper_loss for d in f.designs])
        ax.plot(p, m, linestyle="none", marker=TOPOLOGY_MARKER[topology], color=st["color"], ms=5,
                mfc="none" if topology == "halbach" else st["color"], alpha=0.85)
    for _cooling, st in COOLING_STYLE.items():
        ax.plot([], [], color=st["color"], marker="o", linestyle="none", label=st["label"])
    for topology, mk in TOPOLOGY_MARKER.items():
        ax.plot([], [], color="#444", marker=mk, linestyle="none", mfc="none" if topology == "halbach" else "#444",
                label="quasi-Halbach" if topology == "halbach" else topology)
    if verified:
        for d in verified.values():
            ax.plot(d.copper_loss, d.total_mass, marker="*", ms=16, color="k", linestyle="none")
        ax.plot([], [], marker="*", ms=12, color="k", linestyle="none", label="lightest verified")
    if prototype is not None:
        ax.axhline(prototype, color="#555", lw=1, linestyle=":")
        ax.text(ax.get_xlim()[1], prototype, " prototype", va="bottom", ha="right", fontsize=9, color="#555")
    ax.set_xscale("log")
    ax.set_xlabel("copper loss at the duty (W)")
    ax.set_ylabel("total mass (kg)")
    ax.legend(fontsize=8.5, loc="lower left", ncol=1)
    return ax


def plot_sections(designs: dict, ax=None):
    """Half cross-sections (r against z, to scale, mm) of designs ``{label: Design}`` stacked one above another."""
    if ax is None:
        _, ax = style.figure(size="tall")
    y = 0.0
    ticks, labels = [], []
    for label, d in designs.items():
        L = 1e3 * d.length
        Lact = 1e3 * d.coils * d.pitch / 2
        e = (L - Lact) / 2
        r = lambda v, y=y: y + 1e3 * v  # noqa: E731
        # mover at mid stroke
        Lm = 1e3 * d.poles * d.pitch
        z0 = (L - Lm) / 2
        ax.add_patch(Rectangle((z0, r(d.rod_radius)), Lm, 1e3 * (d.mover_radius - d.rod_radius), color="#CC79A7"))
        if d.rod_radius > 0:
            ax.add_patch(Rectangle((z0, y), Lm, 1e3 * d.rod_radius, color="#999999" if d.topology == "radial" else "#cfcfcf"))
        ax.add_patch(Rectangle((e, r(d.winding_inner)), Lact, 1e3 * (d.winding_outer - d.winding_inner), color="#E69F00"))
        ax.add_patch(Rectangle((e, r(d.bore_radius)), Lact, 1e3 * (d.armature_radius - d.bore_radius), color="#555555"))
        ro = d.outer_diameter / 2
        if ro > d.armature_radius + 1e-6:
            ax.add_patch(Rectangle((e, r(d.armature_radius)), Lact, 1e3 * (ro - d.armature_radius), color="#56B4E9"))
        for z in (0.0, L - e):
            ax.add_patch(Rectangle((z, y), e, 1e3 * ro, color="#bbbbbb"))
        ticks.append(y + 1e3 * ro / 2)
        labels.append(f"{label}\n{d.total_mass:.1f} kg")
        y += 1e3 * ro + 12
    ax.set_yticks(ticks, labels)
    ax.set_xlim(-10, 650)
    ax.set_ylim(-5, y)
    ax.set_aspect("equal")
    ax.set_xlabel("z (mm): fixed part, mover at mid-stroke")
    ax.grid(False)
    for name, c in (("magnets", "#CC79A7"), ("winding", "#E69F00"), ("armature", "#555555"),
                    ("water jacket", "#56B4E9"), ("end caps", "#bbbbbb")):
        ax.plot([], [], color=c, lw=6, label=name)
    ax.legend(loc="upper right", fontsize=8.5, ncol=5, bbox_to_anchor=(1.0, 1.12))
    return ax


def plot_duty(curve: dict, cooling: str, limits: dict, marks: dict | None = None, ax=None):
    """Steady winding (mean, hot spot) and magnet temperature (°C) against RMS current density (A/mm²).

    ``limits``: ``{"insulation": °C, "magnet": °C}``; ``marks``: ``{label: (current density A/m², °C)}`` points.
    """
    if ax is None:
        _, ax = style.figure(size="wide")
    j = 1e-6 * curve["current_density"]
    st = COOLING_STYLE[cooling]
    ax.plot(j, curve["winding"], color=st["color"], label="winding, mean")
    ax.plot(j, curve["hot_spot"], color=st["color"], linestyle=(0, (6, 3)), label="winding, hot spot")
    ax.plot(j, curve["magnet"], color="#CC79A7", linestyle=(0, (1.5, 1.5)), lw=2, label="magnets")
    ax.axhline(limits["insulation"], color="k", lw=1, linestyle=":")
    xr = float(j.max()) if j.size else 1.0
    ax.text(xr, limits["insulation"], f"insulation class {limits['insulation']:.0f} °C ", ha="right",
            va="bottom", fontsize=9)
    ax.axhline(limits["magnet"], color="#CC79A7", lw=1, linestyle=":")
    ax.text(xr, limits["magnet"], f"magnet limit {limits['magnet']:.0f} °C ", ha="right", va="top",
            fontsize=9, color="#CC79A7")
    for label, (jj, T) in (marks or {}).items():
        ax.plot(1e-6 * jj, T, marker="o", color="k", ms=6, linestyle="none")
        ax.annotate(label, (1e-6 * jj, T), textcoords="offset points", xytext=(6, -12), fontsize=9)
    ax.set_xlabel("RMS current density in the copper (A/mm²)")
    ax.set_ylabel("steady temperature (°C)")
    ax.set_ylim(bottom=min(20.0, ax.get_ylim()[0]), top=max(limits["insulation"] + 40, 60))
    style.panel_title(ax, st["label"])
    ax.legend(loc="upper left", fontsize=9)
    ax.set_xlim(left=0)
    return ax


def design_table_text(rows: list[dict]) -> str:
    """The design rows as a plain-text table (for ``print`` and nbval)."""
    import pandas as pd

    df = pd.DataFrame(rows).set_index("cooling")
    return df.to_string(na_rep="n/a")




def plot_pitch_flux(solution, ax=None, title: str = ""):
    """Flux lines (contours of ``r A_φ``) and ``|B|`` (T) of one solved pitch, r and z in mm.

    Works for a :class:`~suspension.machine.fea.pitch.Solution` and a
    :class:`~suspension.machine.fea.halbach.HalbachSolution` (both carry ``mesh``, ``basis`` and ``A``).
    """
    if ax is None:
        _, ax = style.figure(size="square")
    mesh = solution.mesh
    nv = mesh.p.shape[1]
    A = solution.A[:nv]                       # P2: the vertex unknowns come first
    u = solution.basis.interpolate(solution.A)
    r = np.asarray(solution.basis.global_coordinates())[0]
    br, bz = -u.grad[1], u.grad[0] + np.asarray(u) / np.maximum(r, 1e-12)
    bmag = np.sqrt(br ** 2 + bz ** 2).mean(axis=1)
    tri = Triangulation(1e3 * mesh.p[0], 1e3 * mesh.p[1], mesh.t.T)
    pc = ax.tripcolor(tri, facecolors=bmag, cmap="viridis", vmin=0, vmax=2.0)
    ax.tricontour(tri, mesh.p[0] * A, levels=18, colors="w", linewidths=0.7, linestyles="solid")
    plt.colorbar(pc, ax=ax, label="|B| (T)", shrink=0.75)
    ax.set_xlabel("r (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_aspect("equal")
    if title:
        style.panel_title(ax, title)
    return ax


__all__ = ["COOLING_STYLE", "plot_network", "plot_field", "plot_transients", "plot_fronts", "plot_sections",
           "plot_duty", "design_table_text", "plot_pitch_flux"]
