"""ipywidgets views of the vehicle chapters: requirements runs, transmissibility and random-road ride.

Each live view keeps one persistent figure: its axes, ticks and labels are rendered once and the
curves are blitted onto that background at every change (:class:`~suspension.views.vehicle_live.BlitFigure`),
then shown as a PNG in an :class:`ipywidgets.Image` with the numbers in an HTML table beneath. Any
failure (e.g. a zero mass typed in a box) is shown as a one-line message, never as a traceback.
These views need a live kernel; the static pages use :mod:`suspension.views.vehicle_explorers`.
"""

from __future__ import annotations

import ipywidgets as w
import numpy as np
import pandas as pd

from ..report.tables import book_outputs
from ..vehicle.comfort import comfort_reaction
from ..vehicle.contact import lift_off
from ..vehicle.quarter_car import TABLE_I, QuarterCar, invariant_point, state_space
from ..vehicle.requirements import actuator_requirements, paper_run
from ..vehicle.response import frequency_response
from ..vehicle.ride import phasors, ride_metrics, synthesize
from ..vehicle.road import ISO8608_CLASSES, SumOfSines, iso8608_road
from . import style
from .controls import columns, guarded, slider
from .quarter_car_plots import KINDS, TRANSMISSIBILITY, requirements_frame
from .style import SUSPENSION_STYLE, panel_title
from .vehicle_live import BlitFigure


def parameter_sliders(params: QuarterCar = TABLE_I) -> dict:
    """Sliders for the quarter-car parameters (SI units, labelled)."""
    return {
        "sprung_mass": slider(params.sprung_mass, 100, 600, 5, "sprung mass mₛ (kg)"),
        "unsprung_mass": slider(params.unsprung_mass, 20, 120, 1, "unsprung mass mᵤ (kg)"),
        "spring_stiffness": slider(params.spring_stiffness, 5_000, 60_000, 100, "spring kₛ (N/m)"),
        "tyre_stiffness": slider(params.tyre_stiffness, 80_000, 400_000, 1000, "tyre kₜ (N/m)"),
        "damping": slider(params.damping, 0, 5000, 50, "damping bₛ (N·s/m)"),
        "skyhook_gain": slider(params.skyhook_gain, 0, 8000, 50, "skyhook C (N·s/m)"),
    }


def _own(fig):
    """Detach a figure from pyplot (the inline backend must never show it) and give it an Agg canvas."""
    import matplotlib.pyplot as plt
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    plt.close(fig)
    FigureCanvasAgg(fig)
    return fig


def _image(fig) -> w.Image:
    width = int(round(fig.get_figwidth() * style.DPI))
    return w.Image(format="png", layout=w.Layout(width="100%", max_width=f"{width}px", height="auto"))


def _with_phone(image: w.Image, blit: BlitFigure) -> w.Widget:
    """In the book's build, the view's first image with the same state drawn at phone width beside it
    (the page shows that one on a phone: handbook.css); elsewhere the image alone."""
    if not book_outputs() or not style.needs_phone_image(blit.fig):
        return image
    phone = w.Image(value=blit.phone_png(), format="png", layout=w.Layout(width="100%", height="auto"))
    image.add_class("hb-wide-only")
    phone.add_class("hb-phone-only")
    return w.VBox([image, phone], layout=w.Layout(width="100%"))


def _table_html(frame) -> str:
    """A table of the package's numbers; its row and column names are the views' own HTML labels."""
    return frame.to_html(border=0, classes="hb-table", na_rep="—", escape=False)


class RunView:
    """Persistent three-panel figure of one run (force, deflection and road, power)."""

    def __init__(self) -> None:
        self.fig, self.axes = style.figure(3, 1, size="tall", sharex=True)
        _own(self.fig)   # owned by the view, never shown by the inline backend
        ax = self.axes
        self.force, = ax[0].plot([], [], color=SUSPENSION_STYLE["electromagnetic"]["color"])
        self.defl, = ax[1].plot([], [], color="#D55E00", label="deflection $z_s-z_u$")
        self.road, = ax[1].plot([], [], color="0.45", lw=1.0, ls=(0, (4, 2)), label="road $z_r$")
        self.power, = ax[2].plot([], [], color="0.2", lw=1.0, label="power")
        self.caption = self.fig.text(0.99, 0.995, "", ha="right", va="top", fontsize=10.5, color="0.25")
        ax[0].set_ylabel("$F_A$ (N)")
        ax[1].set_ylabel("displacement (mm)")
        ax[2].set_ylabel("$F_A(\\dot z_s-\\dot z_u)$ (W)")
        ax[2].set_xlabel("time t (s)")
        panel_title(ax[0], "(a) actuator force")
        panel_title(ax[1], "(b) deflection (solid) and road (dashed)")
        panel_title(ax[2], "(c) power: > 0 delivered, < 0 absorbed")
        self.blit = BlitFigure(self.fig, [self.force, self.defl, self.road, self.power, self.caption])
        self._t_end = None

    def update(self, resp, caption: str = "") -> bytes:
        self.set(resp, caption)
        return self.blit.png()

    def set(self, resp, caption: str = "") -> None:
        """Put ``resp`` into the artists (without rendering)."""
        self.caption.set_text(caption)
        t = resp.t
        self.force.set_data(t, resp["force"])
        self.defl.set_data(t, 1e3 * resp["deflection"])
        self.road.set_data(t, 1e3 * resp.road)
        self.power.set_data(t, resp.power)
        if self._t_end != t[-1]:
            self.axes[0].set_xlim(t[0], t[-1])
            self._t_end = t[-1]
            self.blit._bg = None
        self.blit.fit(self.axes[0], resp["force"])
        self.blit.fit(self.axes[1], [1e3 * resp["deflection"], 1e3 * resp.road])
        self.blit.fit(self.axes[2], resp.power)


def requirements_explorer(params: QuarterCar = TABLE_I) -> w.Widget:
    """Run of the chosen suspension under a one- or two-sine road (live kernel).

    Shows the force/deflection/power traces (paper Figs 6–7) and the requirement table (paper
    Tables II–III) for the chosen window.
    """
    sliders = parameter_sliders(params)
    road = {
        "a1": slider(25.4, 0, 100, 0.5, "a₁ (mm)", ".1f"),
        "f1": slider(1.2, 0.2, 5, 0.05, "f₁ (Hz)", ".2f"),
        "a2": slider(0.0, 0, 5, 0.05, "a₂ (mm)", ".2f"),
        "f2": slider(9.0, 5, 20, 0.1, "f₂ (Hz)", ".1f"),
    }
    kind = w.Dropdown(options=[("electromagnetic (paper eq. (6))", "electromagnetic"),
                               ("hydraulic (paper eq. (3))", "hydraulic"), ("passive", "passive")],
                      value="electromagnetic", description="suspension")
    window = w.ToggleButtons(options=["start-up", "steady-state"], value="start-up", description="window")
    view = RunView()
    image, table, out = _image(view.fig), w.HTML(), w.Output()

    def draw(*_: object) -> None:
        def body() -> None:
            p = params.with_(**{k: s.value for k, s in sliders.items()})
            comps = [(road["a1"].value / 1e3, road["f1"].value)]
            if road["a2"].value > 0:
                comps.append((road["a2"].value / 1e3, road["f2"].value))
            resp = paper_run(SumOfSines.of(*comps), window.value, p, kind.value)
            image.value = view.update(resp)
            table.value = _table_html(requirements_frame(actuator_requirements(resp)))
        guarded(out, body)

    for c in [*sliders.values(), *road.values(), kind, window]:
        c.observe(draw, names="value")
    draw()
    controls = columns(list(sliders.values()), [*road.values(), kind, window], title=["Quarter car", "Road and run"])
    root = w.VBox([controls, out, _with_phone(image, view.blit), table])
    root.redraw = draw
    return root


class TransmissibilityView:
    """Persistent 1×3 log-log figure of the three suspensions' gains."""

    F = np.logspace(-1, np.log10(30.0), 300)

    def __init__(self) -> None:
        self.fig, self.axes = style.figure(1, 3, size="row3")
        _own(self.fig)
        self.lines = {}
        for ax, (out, title, ylabel) in zip(self.axes, TRANSMISSIBILITY):
            for kind in KINDS:
                self.lines[kind, out], = ax.loglog(self.F, np.ones_like(self.F), **SUSPENSION_STYLE[kind])
            ax.set_xlabel("frequency f (Hz)")
            ax.set_ylabel(ylabel)
            panel_title(ax, title)
        self.marker, = self.axes[0].plot([], [], "o", ms=7, mfc="none", mec="k", mew=1.4)
        # fixed limits covering the sliders' ranges: the background is rendered once
        for ax, lim in zip(self.axes, ((1e-2, 1e4), (1e-3, 1e2), (1e1, 1e7))):
            ax.set_ylim(*lim)
        self.fig.legend(*self.axes[0].get_legend_handles_labels()[:2], loc="outside lower center", ncols=3, fontsize=9.5)
        self.blit = BlitFigure(self.fig, [*self.lines.values(), self.marker])

    def update(self, p: QuarterCar) -> bytes:
        self.set(p)
        return self.blit.png()

    def set(self, p: QuarterCar) -> None:
        """Put the responses of ``p`` into the artists (without rendering)."""
        for kind in KINDS:
            ss = state_space(p, kind)
            for out, _, _ in TRANSMISSIBILITY:
                self.lines[kind, out].set_ydata(np.abs(frequency_response(ss, self.F, out)))
        f0, g = invariant_point(p)
        self.marker.set_data([f0], [g])
        for ax, (out, _, _) in zip(self.axes, TRANSMISSIBILITY):
            self.blit.fit(ax, [self.lines[k, out].get_ydata() for k in KINDS], log=True, shrink=0.0)


def transmissibility_explorer(params: QuarterCar = TABLE_I) -> w.Widget:
    """Frequency responses of the three suspensions for adjustable parameters (live kernel)."""
    sliders = parameter_sliders(params)
    view = TransmissibilityView()
    image, out = _image(view.fig), w.Output()

    def draw(*_: object) -> None:
        def body() -> None:
            image.value = view.update(params.with_(**{k: s.value for k, s in sliders.items()}))
        guarded(out, body)

    for s in sliders.values():
        s.observe(draw, names="value")
    draw()
    vals = list(sliders.values())
    root = w.VBox([columns(vals[:3], vals[3:]), out, _with_phone(image, view.blit)])
    root.redraw = draw
    return root


class RideView:
    """Persistent figure of the body acceleration on a random road, passive against active."""

    def __init__(self) -> None:
        self.fig, self.ax = style.figure(size="wide")
        _own(self.fig)
        self.lines = {k: self.ax.plot([], [], **{**SUSPENSION_STYLE[k], "linewidth": 1.0})[0]
                      for k in ("passive", "electromagnetic")}
        self.ax.set_xlim(0, 10)
        self.ax.set_xlabel("time t (s)")
        self.ax.set_ylabel("body acceleration $\\ddot z_s$ (m/s²)")
        self.fig.legend(*self.ax.get_legend_handles_labels(), loc="outside lower center", ncols=2)
        self.caption = self.ax.text(0.01, 0.98, "", transform=self.ax.transAxes, ha="left", va="top",
                                    fontsize=11, fontweight="bold")
        self.blit = BlitFigure(self.fig, [*self.lines.values(), self.caption])

    def update(self, series: dict, caption: str = "") -> bytes:
        self.set(series, caption)
        return self.blit.png()

    def set(self, series: dict, caption: str = "") -> None:
        """Put the acceleration histories ``{kind: (t, a)}`` into the artists (without rendering)."""
        self.caption.set_text(caption)
        shown = []
        for k, (t, a) in series.items():
            period = t[-1] + (t[1] - t[0])          # one exact period of a periodic history
            reps = int(np.ceil(10.0 / period))
            tt = (t[None, :] + period * np.arange(reps)[:, None]).ravel()
            aa = np.tile(a, reps)
            sel = tt <= 10
            self.lines[k].set_data(tt[sel], aa[sel])
            shown.append(aa[sel])
        self.blit.fit(self.ax, shown)


RIDE_KINDS = ("passive", "electromagnetic")


def ride_state(road_class: str = "C", speed_kmh: float = 60.0, C: float = 3000.0, b_s: float = 1000.0,
               params: QuarterCar = TABLE_I) -> tuple[dict, pd.DataFrame]:
    """What the ride view shows at one setting, for the live view and the static explorer alike.

    ``road_class`` an ISO 8608 class, ``speed_kmh`` (km/h), skyhook gain ``C`` and damping ``b_s``
    (N·s/m) on top of ``params`` (the other quarter-car parameters). Returns the body-acceleration
    histories ``{kind: (t (s), a (m/s²))}`` of the passive and skyhook suspensions and the table of
    their ride figures (one column per suspension, units in the row names).
    """
    road = iso8608_road(road_class, float(speed_kmh) / 3.6)
    rows, series = {}, {}
    for kind, p in (("passive", params.with_(damping=float(b_s))),
                    ("electromagnetic", params.with_(damping=float(b_s), skyhook_gain=float(C)))):
        m = ride_metrics(p, kind, road)
        lo = lift_off(p, kind, road)
        rows[SUSPENSION_STYLE[kind]["label"]] = {
            "a<sub>w</sub> at the body, ISO 2631-1 W<sub>k</sub> (m/s²)": f"{m['a_w']:.3f}",
            "reaction (ISO 2631-1 Annex C)": comfort_reaction(m["a_w"]),
            "RMS dynamic tyre load / static (%)": f"{100 * m['tyre_load_ratio']:.1f}",
            "time airborne, linear model (%)": f"{100 * lo['fraction']:.2f}"
            + (" — linear model invalid" if lo["flagged"] else ""),
            "stroke, one road period (mm)": f"{1e3 * m['stroke']:.1f}",
            "RMS force (N)": f"{m['rms_force']:.0f}", "peak force (N)": f"{m['peak_force']:.0f}",
            "largest relative velocity (m/s)": f"{m['max_velocity']:.2f}",
            "RMS power (W)": f"{m['rms_power']:.0f}"}
        series[kind] = synthesize(road, phasors(p, kind, road, ("a_s",))["a_s"])
    return series, pd.DataFrame(rows)


def ride_caption(road_class: str, speed_kmh: float, C: float, b_s: float) -> str:
    """The ride view's caption at one setting (the live view and the static explorer print the same)."""
    return f"class {road_class}, {speed_kmh:.0f} km/h, C = {C:.0f}, $b_s$ = {b_s:.0f} N·s/m"


def ride_explorer(params: QuarterCar = TABLE_I) -> w.Widget:
    """An ISO 8608 road driven at a speed: the comfort, road-holding and actuator figures of the passive
    and skyhook suspensions, for any road class, speed, gain, damping, sprung mass and spring (live kernel).

    :func:`ride_state` computes what it shows, as it does for the static explorer."""
    cls = w.Dropdown(options=list(ISO8608_CLASSES)[:6], value="C", description="road class")
    v = slider(60, 10, 150, 5, "speed (km/h)")
    C = slider(params.skyhook_gain, 0, 8000, 100, "skyhook C (N·s/m)")
    b = slider(params.damping, 0, 5000, 50, "damping bₛ (N·s/m)")
    ms = slider(params.sprung_mass, 100, 600, 5, "sprung mass mₛ (kg)")
    ks = slider(params.spring_stiffness, 5_000, 60_000, 100, "spring kₛ (N/m)")
    view = RideView()
    image, table, out = _image(view.fig), w.HTML(), w.Output()

    def draw(*_):
        def body():
            p = params.with_(sprung_mass=ms.value, spring_stiffness=ks.value)
            series, frame = ride_state(cls.value, v.value, C.value, b.value, p)
            image.value = view.update(series, ride_caption(cls.value, v.value, C.value, b.value))
            table.value = _table_html(frame)
        guarded(out, body)

    for x in (cls, v, C, b, ms, ks):
        x.observe(draw, names="value")
    draw()
    root = w.VBox([columns([cls, v, C], [b, ms, ks]), out, _with_phone(image, view.blit), table])
    root.redraw = draw
    return root
