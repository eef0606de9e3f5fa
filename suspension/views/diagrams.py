"""Schematic drawings for the book: block diagrams (Figs 1, 2, 5) and
quarter-car models (Figs 3, 4), drawn with matplotlib so they render
in the static book and the PDF without any external asset."""

from __future__ import annotations

from dataclasses import dataclass

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch, Rectangle

from .._validate import choice


@dataclass(frozen=True)
class Block:
    """A labelled box centred at ``(x, y)`` in axis units."""

    key: str
    label: str
    x: float
    y: float
    width: float = 2.2
    height: float = 0.9
    color: str = "#e8eef7"


def draw_blocks(ax: plt.Axes, blocks: list[Block], arrows: list[tuple[str, str, str]]) -> None:
    """Draw ``blocks`` and arrows ``(from_key, to_key, label)`` between their edges."""
    pos = {b.key: b for b in blocks}
    for b in blocks:
        ax.add_patch(FancyBboxPatch((b.x - b.width / 2, b.y - b.height / 2), b.width, b.height,
                                    boxstyle="round,pad=0.05", fc=b.color, ec="#34495e", lw=1.2))
        ax.text(b.x, b.y, b.label, ha="center", va="center", fontsize=8.5, wrap=True)
    for a, b, label in arrows:
        p, q = pos[a], pos[b]
        dx, dy = q.x - p.x, q.y - p.y
        # leave each box through the side facing the other box
        if abs(dx) * p.height >= abs(dy) * p.width:
            start = (p.x + np.sign(dx) * p.width / 2, p.y)
            end = (q.x - np.sign(dx) * q.width / 2, q.y)
        else:
            start = (p.x, p.y + np.sign(dy) * p.height / 2)
            end = (q.x, q.y - np.sign(dy) * q.height / 2)
        ax.add_patch(FancyArrowPatch(start, end, arrowstyle="-|>", mutation_scale=12, lw=1.2, color="#34495e"))
        if label:
            ax.text((start[0] + end[0]) / 2, (start[1] + end[1]) / 2 + 0.15, label,
                    ha="center", va="bottom", fontsize=7.5, color="#555")
    ax.set_aspect("equal")
    ax.axis("off")
    xs = [b.x for b in blocks]
    ys = [b.y for b in blocks]
    ax.set_xlim(min(xs) - 1.5, max(xs) + 1.5)
    ax.set_ylim(min(ys) - 1.0, max(ys) + 1.0)


def layout_diagram(kind: str = "hydraulic", ax: plt.Axes | None = None) -> plt.Axes:
    """Block diagram of a single-wheel active suspension: Fig. 1 (hydraulic) or Fig. 2 (electromagnetic)."""
    choice("kind", kind, ("hydraulic", "electromagnetic"))
    if ax is None:
        _, ax = plt.subplots(figsize=(7.5, 3.0))
    body = Block("body", "Sprung mass\n(body)", 10, 2, color="#f6e6d8")
    wheel = Block("wheel", "Unsprung mass\n(wheel)", 10, -1, color="#f6e6d8")
    if kind == "hydraulic":
        blocks = [Block("engine", "Engine", 0, 2), Block("pump", "Hydraulic\npump", 3.3, 2),
                  Block("valve", "Hydraulic\nvalve", 6.6, 0.5), Block("act", "Hydraulic\nactuator", 10, 0.5, color="#dcefdc"),
                  Block("ctrl", "Control\nsystem", 0, -1), Block("conv", "Power\nconverter", 3.3, -1),
                  Block("sol", "Low-power\nEM actuator", 6.6, -1), body, wheel]
        arrows = [("engine", "pump", ""), ("pump", "valve", "oil"), ("valve", "act", "oil"),
                  ("ctrl", "conv", ""), ("conv", "sol", ""), ("sol", "valve", ""),
                  ("act", "body", ""), ("act", "wheel", "")]
        title = "Fig. 1 (redrawn): hydraulic active suspension"
    else:
        blocks = [Block("engine", "Engine", 0, 2), Block("gen", "Electrical\ngenerator", 3.3, 2),
                  Block("bat", "Battery", 6.6, 2), Block("ctrl", "Control\nsystem", 3.3, -1),
                  Block("conv", "Power\nconverter", 6.6, -1),
                  Block("act", "EM linear\nactuator", 10, 0.5, color="#dcefdc"), body, wheel]
        arrows = [("engine", "gen", ""), ("gen", "bat", ""), ("bat", "conv", ""),
                  ("ctrl", "conv", ""), ("conv", "act", ""),
                  ("act", "body", ""), ("act", "wheel", "")]
        title = "Fig. 2 (redrawn): electromagnetic active suspension"
    draw_blocks(ax, blocks, arrows)
    ax.set_title(title, fontsize=10)
    return ax


def control_loop_diagram(ax: plt.Axes | None = None) -> plt.Axes:
    """The closed loop of Fig. 5: skyhook law → K = 1/KΦ → current control → converter → actuator → quarter car."""
    if ax is None:
        _, ax = plt.subplots(figsize=(8.5, 2.8))
    blocks = [Block("law", "Force law (6)\n$-b_s v_{rel} - C\\dot z_s$", 0, 1.5, width=2.6),
              Block("k", "$K = 1/K\\Phi$", 3.4, 1.5, width=1.8),
              Block("comm", "Commutation\n$\\sin\\theta$, $\\cos\\theta$", 6.4, 1.5, width=2.2),
              Block("smc", "Hysteresis\ncurrent control", 9.6, 1.5, width=2.4),
              Block("conv", "Two IGBT\nH-bridges", 12.8, 1.5, width=2.2),
              Block("act", "Linear\nactuator", 12.8, -1.0, width=2.2, color="#dcefdc"),
              Block("car", "Quarter car\neqs (4)–(5)", 8.0, -1.0, width=2.4, color="#f6e6d8"),
              Block("sens", "Sensors: $\\dot z_s$, $\\dot z_u$,\nLVDT $z_s - z_u$", 3.0, -1.0, width=2.8)]
    arrows = [("law", "k", "$F_A^*$"), ("k", "comm", "$i^*$"), ("comm", "smc", "$i_A^*, i_B^*$"),
              ("smc", "conv", "gates"), ("conv", "act", "$u_A, u_B$"), ("act", "car", "$F_A$"),
              ("car", "sens", ""), ("sens", "law", "speeds")]
    draw_blocks(ax, blocks, arrows)
    ax.set_title("Fig. 5 (redrawn): electromagnetic active suspension control loop", fontsize=10)
    return ax


def _spring(ax: plt.Axes, x: float, y0: float, y1: float, label: str, n: int = 6, w: float = 0.18) -> None:
    ys = np.linspace(y0, y1, 2 * n + 3)
    xs = np.full_like(ys, x)
    xs[2:-2] = x + w * np.array([(-1) ** k for k in range(2 * n - 1)])
    ax.plot(xs, ys, color="k", lw=1.2)
    ax.text(x - 0.3, (y0 + y1) / 2, label, ha="right", va="center", fontsize=9)


def _damper(ax: plt.Axes, x: float, y0: float, y1: float, label: str) -> None:
    ym = (y0 + y1) / 2
    ax.plot([x, x], [y0, ym - 0.15], color="k", lw=1.2)
    ax.plot([x - 0.2, x - 0.2, x + 0.2, x + 0.2], [ym + 0.25, ym - 0.25, ym - 0.25, ym + 0.25], color="k", lw=1.2)
    ax.plot([x - 0.15, x + 0.15], [ym - 0.1, ym - 0.1], color="k", lw=2)
    ax.plot([x, x], [ym - 0.1, y1], color="k", lw=1.2)
    ax.text(x + 0.3, ym, label, ha="left", va="center", fontsize=9)


def _actuator(ax: plt.Axes, x: float, y0: float, y1: float, label: str, color: str) -> None:
    ym = (y0 + y1) / 2
    ax.plot([x, x], [y0, ym - 0.3], color="k", lw=1.2)
    ax.plot([x, x], [ym + 0.3, y1], color="k", lw=1.2)
    ax.add_patch(Rectangle((x - 0.22, ym - 0.3), 0.44, 0.6, fc=color, ec="k"))
    ax.text(x + 0.3, ym, label, ha="left", va="center", fontsize=9)


def quarter_car_diagram(kind: str = "electromagnetic", ax: plt.Axes | None = None) -> plt.Axes:
    """Quarter-car model: Fig. 3 (hydraulic: spring, damper, actuator and friction) or Fig. 4 (electromagnetic)."""
    choice("kind", kind, ("passive", "hydraulic", "electromagnetic"))
    if ax is None:
        _, ax = plt.subplots(figsize=(3.2, 4.2))
    ax.add_patch(Rectangle((-1.2, 3.0), 2.4, 0.8, fc="#f6e6d8", ec="k"))
    ax.text(0, 3.4, "$m_s$", ha="center", va="center")
    ax.add_patch(Rectangle((-0.8, 1.0), 1.6, 0.6, fc="#f6e6d8", ec="k"))
    ax.text(0, 1.3, "$m_u$", ha="center", va="center")
    ax.annotate("", xy=(1.6, 3.8), xytext=(1.6, 3.2), arrowprops=dict(arrowstyle="->"))
    ax.text(1.7, 3.5, "$z_s$", va="center")
    ax.annotate("", xy=(1.6, 1.6), xytext=(1.6, 1.0), arrowprops=dict(arrowstyle="->"))
    ax.text(1.7, 1.3, "$z_u$", va="center")
    _spring(ax, -0.7, 1.6, 3.0, "$k_s$")
    if kind == "electromagnetic":
        _actuator(ax, 0.5, 1.6, 3.0, "$F_A$", "#dcefdc")
    else:
        _damper(ax, 0.0 if kind == "passive" else -0.05, 1.6, 3.0, "" if kind != "passive" else "$b_s$")
        if kind == "hydraulic":
            ax.text(0.12, 2.3, "$b_s$", fontsize=9, va="center")
            _actuator(ax, 0.75, 1.6, 3.0, "$F_A,\\,F_f$", "#dcefdc")
    _spring(ax, 0.0, 0.2, 1.0, "$k_t$", n=4)
    ax.plot([-1.2, 1.2], [0.2, 0.2], color="k", lw=2)
    ax.annotate("", xy=(1.6, 0.5), xytext=(1.6, 0.0), arrowprops=dict(arrowstyle="->"))
    ax.text(1.7, 0.25, "$z_r$", va="center")
    ax.set_xlim(-1.8, 2.3)
    ax.set_ylim(-0.2, 4.1)
    ax.set_aspect("equal")
    ax.axis("off")
    names = {"passive": "passive", "hydraulic": "Fig. 3: hydraulic active", "electromagnetic": "Fig. 4: electromagnetic"}
    ax.set_title(names[kind], fontsize=9)
    return ax


class Schematic:
    """An SVG drawing that shows itself in a notebook, identical in every run.

    schemdraw's own SVG canvas writes no random clip-path ids, no date and no object address; the
    plain-text form of the output is a fixed description, so nbval and the book's cache see the same
    output twice in a row (issue 18).
    """

    def __init__(self, svg: str, description: str) -> None:
        self.svg = svg
        self.description = description

    def _repr_svg_(self) -> str:
        return self.svg

    def __repr__(self) -> str:
        return self.description


def converter_schematic() -> Schematic:
    """Paper Fig. 14 redrawn: a DC supply feeding two IGBT full bridges; each bridge drives one actuator
    phase in series with its current-limiting inductor (``L1 = L2 = 5 mH`` with the phase's own).

    Returns a :class:`Schematic` (it renders itself as SVG in a notebook; deterministic).
    """
    import schemdraw
    import schemdraw.elements as elm

    d = schemdraw.Drawing(show=False, canvas="svg")
    d.config(unit=2.0, fontsize=9)
    ytop, ybot, ymid = 3.2, 0.0, 1.6
    d.add(elm.SourceV().at((0, ybot)).to((0, ytop)).label("U", loc="left"))
    d.add(elm.Line().at((0, ytop)).to((14.5, ytop)))
    d.add(elm.Line().at((0, ybot)).to((14.5, ybot)))
    names = iter(["T1", "T2", "T3", "T4", "T5", "T6", "T7", "T8"])
    for bridge, (xa, xb) in enumerate(((2.5, 7.0), (9.0, 13.5))):
        for x in (xa, xb):
            q1 = d.add(elm.IgbtN().right().anchor("collector").at((x, ytop)).label(next(names), loc="right"))
            d.add(elm.Line().at(q1.emitter).to((x, ymid)))
            q2 = d.add(elm.IgbtN().right().anchor("collector").at((x, ymid - 0.15)).label(next(names), loc="right"))
            d.add(elm.Line().at((x, ymid)).to(q2.collector))
            d.add(elm.Line().at(q2.emitter).to((x, ybot)))
            for y in (ytop, ymid, ybot):
                d.add(elm.Dot().at((x, y)))
        phase = "A" if bridge == 0 else "B"
        mid = ((xa + xb) / 2, ymid)
        d.add(elm.Inductor2().right().at((xa, ymid)).to(mid).label(f"L{bridge + 1}", loc="bottom"))
        d.add(elm.Inductor().right().at(mid).to((xb, ymid)).label(f"phase {phase}", loc="bottom"))
    data = d.get_imagedata("svg")
    svg = data.decode() if isinstance(data, bytes) else str(data)
    return Schematic(svg, "Converter of paper Fig. 14: DC supply U, two IGBT full bridges T1–T8, "
                          "inductors L1, L2 in series with phases A and B (SVG drawing)")
