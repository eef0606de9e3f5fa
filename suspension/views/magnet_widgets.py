"""The magnet-grade explorer of the magnetic-design chapter: any grade of a stated set at a magnet
temperature, its second-quadrant curves, the working point of the Table V circuit, and what that
does to flux, force and the demagnetization margin. Precomputed for the static site (no kernel).

Lumped model (stated beside the widget): the Table V design of paper eqs (12)–(20) fixes the
circuit's permeance coefficient ``P_c = h_m / (2 g)``; the grade at the temperature sets the working
point on its recoil line (:func:`suspension.machine.magnets.working_point`); flux per magnet and
force per pole scale with the working flux density ``B_m`` from the N35, 20 °C design (a linear,
unsaturated circuit). The finite-element view checks the field inside the magnet itself.
"""

from __future__ import annotations

from functools import lru_cache

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg

from ..machine.magnets import MU0, grade, intrinsic_polarization, working_point
from ..machine.sizing import table_v_design
from . import style
from .static import Axis, precomputed_explorer
from .vehicle_live import BlitFigure

#: the grades of the chapter's catalogue table, strongest NdFeB to ferrite
GRADE_GRID = ("N35", "N42", "N52", "N42H", "N42SH", "N38UH", "N35EH", "NdFeB-bonded", "SmCo5", "Sm2Co17",
              "Y30", "Y35")
TEMPERATURE_GRID = (20.0, 60.0, 100.0, 140.0)
#: an opposing armature field, as in the chapter's lumped demagnetization figure (A/m)
OPPOSING_FIELD = 3e5


@lru_cache(maxsize=1)
def _design():
    d = table_v_design()
    pc = d.hm / (2 * d.air_gap)
    return d, pc, working_point("N35", pc, 20.0)


class GradeView:
    """Persistent B–H figure of one grade at one temperature: its axes and legend are rendered once per
    x-range and the curves blitted per setting (:class:`~suspension.views.vehicle_live.BlitFigure`)."""

    def __init__(self) -> None:
        self.fig, self.ax = style.figure(size=(6.4, 3.6))
        plt.close(self.fig)
        FigureCanvasAgg(self.fig)
        ax = self.ax
        self.normal, = ax.plot([], [], color="#0072B2", label="normal B–H")
        self.intrinsic, = ax.plot([], [], color="#009E73", ls=(0, (5, 2)), label="intrinsic J–H")
        self.knee, = ax.plot([], [], "x", color="#D55E00", ms=9, mew=2, label="knee $H_k$")
        self.load, = ax.plot([], [], "k--", lw=1, label=f"load line, no current ($P_c$ = {_design()[1]:.2f})")
        self.loaded, = ax.plot([], [], color="0.5", ls=":", lw=1.4,
                               label=f"load line, $H_a$ = {OPPOSING_FIELD / 1e3:.0f} kA/m")
        self.points, = ax.plot([], [], "o", color="k", label="working points")
        self.title = ax.text(0.0, 1.02, "", transform=ax.transAxes, ha="left", va="bottom", fontsize=11,
                             fontweight="bold")
        ax.set_xlabel("H (kA/m)")
        ax.set_ylabel("B, J (T)")
        ax.set_ylim(0, 1.5)
        ax.legend(fontsize=8.5, loc="upper left")
        self.blit = BlitFigure(self.fig, [self.normal, self.intrinsic, self.knee, self.load, self.loaded,
                                          self.points, self.title])

    def set(self, g, T: float, pc: float, wp, hot) -> None:
        """Put grade ``g`` at ``T`` (°C) with permeance coefficient ``pc`` and its two working points in."""
        hk = g.knee_field_at(T)
        # one x-range per grade (over the grid's temperatures it can take): the background is
        # rendered once per grade, the temperatures only move the curves
        temps = [t for t in (*TEMPERATURE_GRID, T) if g.valid_min <= t <= g.valid_max]
        hmin = -1.15 * max(max(g.coercivity_j_at(t), -working_point(g, pc, t, OPPOSING_FIELD).field) for t in temps)
        H = np.linspace(hmin, 0, 300)
        J = intrinsic_polarization(g, H, T)
        self.normal.set_data(H / 1e3, MU0 * H + J)
        self.intrinsic.set_data(H / 1e3, J)
        self.knee.set_data([hk / 1e3], [MU0 * hk + 0.9 * g.remanence_at(T)])
        self.load.set_data(H / 1e3, -MU0 * pc * H)
        self.loaded.set_data(H / 1e3, -MU0 * pc * (H + OPPOSING_FIELD))
        self.points.set_data([wp.field / 1e3, hot.field / 1e3], [wp.flux_density, hot.flux_density])
        self.title.set_text(f"{g.name} ({g.material}) at {T:.0f} °C")
        xlim = (hmin / 1e3, 0.0)
        ylim = (0.0, 1.15 * max(g.remanence, 0.2))
        if self.ax.get_xlim() != xlim or self.ax.get_ylim() != ylim:
            self.ax.set_xlim(*xlim)
            self.ax.set_ylim(*ylim)
            self.blit._bg = None


_VIEW: list[GradeView] = []


def render_grade(magnet: str = "N35", temperature: float = 20.0):
    """The grade ``magnet`` at ``temperature`` (°C) in the Table V circuit: the figure's pixels (B–H
    curves, knee, load lines and working points) and an HTML table of B_r, H_cJ, B_m, flux per magnet
    (mWb), force per pole (N) and the margins to the knee (no current, and with ``OPPOSING_FIELD``)."""
    g = grade(magnet)
    T = g.check_temperature(float(temperature))
    d, pc, ref = _design()
    wp = working_point(g, pc, T)
    hot = working_point(g, pc, T, OPPOSING_FIELD)
    if not _VIEW:
        _VIEW.append(GradeView())
    view = _VIEW[0]
    view.set(g, T, pc, wp, hot)
    ratio = wp.flux_density / ref.flux_density

    def verdict(p):
        if p.safe:
            return f"{100 * p.margin:.0f} % (safe)"
        return f"<b style='color:#b00'>{100 * p.margin:.0f} % — irreversible loss</b>"

    rows = [("remanence B<sub>r</sub> (T)", f"{g.remanence_at(T):.3f}"),
            ("intrinsic coercivity H<sub>cJ</sub> (kA/m)", f"{g.coercivity_j_at(T) / 1e3:.0f}"),
            ("working flux density B<sub>m</sub>, no current (T)", f"{wp.flux_density:.3f}"),
            ("flux per magnet (mWb)", f"{1e3 * d.flux_per_magnet * ratio:.3f}"),
            ("force per pole at the Table V current (N)", f"{d.force_per_pole * ratio:.0f}"),
            ("margin to the knee, 1 − H<sub>m</sub>/H<sub>k</sub>, no current", verdict(wp)),
            (f"margin to the knee, H<sub>a</sub> = {OPPOSING_FIELD / 1e3:.0f} kA/m", verdict(hot))]
    body = "".join(f"<tr><th style='text-align:left'>{q}</th><td>{v}</td></tr>" for q, v in rows)
    return view.blit.rgba(), f"<table>{body}</table>"


def grade_static():
    """The grade explorer over the chapter's grades × magnet temperature, precomputed."""
    d, pc, ref = _design()
    return precomputed_explorer(render_grade, [
        Axis("magnet", "magnet grade", GRADE_GRID, "N35", "{}"),
        Axis("temperature", "magnet T (°C)", TEMPERATURE_GRID, 20.0, "{:.0f}")],
        note=(f"Lumped model: the circuit of the 100 mm Table V design (paper eqs (12)–(20), P<sub>c</sub> = "
              f"h<sub>m</sub>/2g = {pc:.2f}); flux and force scale with the working flux density from the N35, "
              f"20 °C design ({1e3 * d.flux_per_magnet:.3f} mWb, {d.force_per_pole:.0f} N per pole), as in a "
              "linear, unsaturated circuit. A temperature outside a grade's datasheet range is not computed."))


__all__ = ["render_grade", "grade_static", "GRADE_GRID", "TEMPERATURE_GRID"]
