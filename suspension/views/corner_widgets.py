"""ipywidgets views of the corner chapter: one corner (design × controller) on an ISO 8608 road, as a
precomputed explorer for the static site (design × controller on a class C road at 72 km/h) and live
(kernel: design, controller, device, road class and speed)."""

from __future__ import annotations

import ipywidgets as w
import matplotlib.pyplot as plt
from IPython.display import display

from ..report.tables import table
from ..system.control import CONTROLLERS
from ..system.corner import Corner, evaluate_cached
from ..system.corner_actuator import DESIGNS
from .controls import columns, guarded, slider
from .corner_plots import plot_power_and_limits


def numbers_html(r) -> str:
    """The corner's key numbers as an HTML table of one row (:class:`suspension.report.tables.Table`,
    units in the headers; a card of "header  value" lines on a phone)."""
    cells = [("mass (kg)", f"{r.corner.actuator.mass:.1f}"), ("a_w (m/s²)", f"{r.a_w:.3f}"),
             ("force RMS (N)", f"{r.force_rms:.0f}"), ("K_Φ (N/A)", f"{r.force_constant:.1f}"),
             ("copper (W)", f"{r.copper_loss:.1f}"), ("battery (W)", f"{r.battery_power:.1f}"),
             ("winding (°C)", f"{r.winding_temperature:.0f}"), ("sag 100 kg (mm)", f"{1e3 * r.static_sag:.0f}"),
             ("within limits", "yes" if r.within_limits else f"no: {r.binding}")]
    return table([dict(cells)], [k for k, _ in cells]).html()


def render_corner(design: str = "prototype", controller: str = "skyhook", road_class: str = "C",
                  speed_kmh: float = 72.0, device: str = "igbt"):
    """One corner on an ISO 8608 road: the power and limits figure and the HTML numbers.

    ``design`` of :data:`~suspension.system.corner_actuator.DESIGNS`, ``controller`` of
    :data:`~suspension.system.control.CONTROLLERS`, ``speed_kmh`` km/h, ``device`` ``"igbt"`` or ``"mosfet"``.
    """
    r = evaluate_cached(Corner(design=design, controller=controller, device=device), road_class, float(speed_kmh))
    fig, axes = plt.subplots(1, 2, figsize=(8.0, 3.0), layout="none")  # fixed margins: faster to rasterise
    fig.subplots_adjust(left=0.15, right=0.98, top=0.86, bottom=0.17, wspace=0.8)
    plot_power_and_limits(r, axes)
    fig.suptitle(f"{design}, {controller}: class {road_class}, {float(speed_kmh):.0f} km/h", fontsize=11)
    return fig, numbers_html(r)


def corner_static() -> w.Widget:
    """Precomputed explorer over design × controller on a class C road at 72 km/h (static site, no kernel)."""
    from .static import Axis, precomputed_explorer

    return precomputed_explorer(
        render_corner,
        [Axis("design", "actuator", list(DESIGNS), "prototype", "{}"),
         Axis("controller", "controller", list(CONTROLLERS), "skyhook", "{}")],
        note="Class C road at 72 km/h; paper Table I car; IGBT bridges on the 50 V bus; every law at its "
             "default gains (LQR levelled).")


def corner_explorer() -> w.Widget:
    """One corner (live kernel): design, controller, bridge device, road class and speed."""
    design = w.Dropdown(options=list(DESIGNS), value="prototype", description="actuator")
    ctrl = w.Dropdown(options=list(CONTROLLERS), value="skyhook", description="controller")
    device = w.Dropdown(options=["igbt", "mosfet"], value="igbt", description="bridges")
    cls = w.Dropdown(options=["A", "B", "C", "D"], value="C", description="road class")
    speed = slider(72, 20, 130, 1, "speed (km/h)")
    out = w.Output()

    def draw(*_):
        def body():
            fig, table = render_corner(design.value, ctrl.value, cls.value, speed.value, device.value)
            display(fig)
            plt.close(fig)
            display(w.HTML(table))
        guarded(out, body)

    for x in (design, ctrl, device, cls, speed):
        x.observe(draw, names="value")
    draw()
    return w.VBox([columns([design, ctrl, device], [cls, speed], title=["corner", "road"]), out])
