"""ipywidgets views of the control chapter: one controller on an ISO 8608 road against the passive car,
live (kernel: controller, its gain or weight, road class, speed) and as a precomputed explorer over
controller × speed for the static site (no kernel)."""

from __future__ import annotations

import ipywidgets as w
import matplotlib.pyplot as plt
from IPython.display import display

from ..report.tables import Column, table
from ..system.control import CONTROLLERS, controller, evaluate, spectra
from ..system.control_lqr import LQRWeights
from ..vehicle.road import iso8608_road
from . import style
from .control_plots import plot_spectra
from .controls import columns, guarded, slider

HINF_BETAS = (0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99)
"""β values the live view offers (each is a new H∞ synthesis, about a second)."""


def _options(name: str, gain: float | None, tyre_scale: float | None, beta: float | None) -> dict:
    if name in ("skyhook", "groundhook", "hybrid") and gain is not None:
        return {"gain": gain}
    if name == "lqr" and tyre_scale is not None:
        return {"weights": LQRWeights(tyre=1.0 / tyre_scale ** 2)}
    if name == "hinf" and beta is not None:
        return {"beta": beta}
    return {}


#: the control explorer's table of numbers, one row per controller (a card on a phone)
NUMBER_COLUMNS = (Column("controller"), Column("a_w", "a_w (m/s²)", ".3f"),
                  Column("travel_mm", "travel RMS (mm)", ".1f"),
                  Column("tyre_load_rms", "tyre load RMS (N)", ".0f"), Column("force_rms", "force RMS (N)", ".0f"),
                  Column("battery", "battery (W)", ".1f"), Column("limits", "within limits"))


def numbers_html(rows: dict[str, dict]) -> str:
    """Metrics of :func:`suspension.system.control.evaluate` per controller as an HTML table
    (:class:`suspension.report.tables.Table`, units in the headers; each controller a card on a phone)."""
    cells = [{**m, "controller": name, "battery": m["power"]["battery"], "travel_mm": 1e3 * m["travel_rms"],
              "limits": "yes" if m["within_limits"] else f"no: {m['limits']}"} for name, m in rows.items()]
    return table(cells, NUMBER_COLUMNS, label_columns=1).html()


def render_controller(name: str = "skyhook", speed_kmh: float = 72.0, road_class: str = "C",
                      gain: float | None = None, tyre_scale: float | None = None, beta: float | None = None):
    """One controller against the passive car on an ISO 8608 road: figure and HTML numbers.

    ``name`` one of :data:`suspension.system.control.CONTROLLERS`; ``speed_kmh`` km/h; ``gain`` (N·s/m,
    skyhook/groundhook/hybrid), ``tyre_scale`` (N, LQR tyre-load weight 1/scale²), ``beta`` (H∞).
    """
    road = iso8608_road(road_class, float(speed_kmh) / 3.6)
    ctrls = {"passive": controller("passive")}
    ctrls[name] = controller(name, **_options(name, gain, tyre_scale, beta))
    metrics = {k: evaluate(c, road) for k, c in ctrls.items()}
    fig, ax = style.figure(size="wide", layout="none")  # fixed margins: twice as fast to rasterise
    fig.subplots_adjust(left=0.11, right=0.98, top=0.91, bottom=0.15)
    plot_spectra({k: spectra(c, road) for k, c in ctrls.items()}, ax=ax)
    ax.set_title(f"class {road_class}, {float(speed_kmh):.0f} km/h", loc="left", fontsize=11)
    return fig, numbers_html(metrics)


def control_static() -> w.Widget:
    """Precomputed explorer over controller × speed on a class C road (static site, no kernel)."""
    from .static import Axis, precomputed_explorer

    return precomputed_explorer(
        render_controller,
        [Axis("name", "controller", list(CONTROLLERS), "skyhook", "{}"),
         Axis("speed_kmh", "speed (km/h)", [30, 72, 130], 72, "{:g}")],
        note="Class C road; every controller at its default gains (skyhook C = 3000 N·s/m as in the paper, "
             "LQR and H∞ as designed in the text); the prototype's actuator and IGBT drive.")


def control_explorer() -> w.Widget:
    """A controller against the passive car on an ISO 8608 road (live kernel): controller, its gain
    (skyhook, groundhook, hybrid) or LQR tyre-load weight or H∞ β, road class and speed."""
    pick = w.Dropdown(options=[c for c in CONTROLLERS if c != "passive"], value="skyhook", description="controller")
    cls = w.Dropdown(options=["A", "B", "C", "D"], value="C", description="road class")
    speed = slider(72, 20, 130, 1, "speed (km/h)")
    gain = slider(3000, 0, 9000, 100, "gain C (N·s/m)")
    tyre = slider(1500, 300, 8000, 100, "LQR tyre scale (N)")
    beta = w.SelectionSlider(options=list(HINF_BETAS), value=0.5, description="H∞ β", continuous_update=False)
    out = w.Output()

    def show_relevant():
        gain.layout.display = "" if pick.value in ("skyhook", "groundhook", "hybrid") else "none"
        tyre.layout.display = "" if pick.value == "lqr" else "none"
        beta.layout.display = "" if pick.value == "hinf" else "none"

    def draw(*_):
        show_relevant()

        def body():
            fig, table = render_controller(pick.value, speed.value, cls.value, gain.value, tyre.value, beta.value)
            display(fig)
            plt.close(fig)
            display(w.HTML(table))
        guarded(out, body)

    for x in (pick, cls, speed, gain, tyre, beta):
        x.observe(draw, names="value")
    draw()
    return w.VBox([columns([pick, gain, tyre, beta], [cls, speed], title=["controller", "road"]), out])
