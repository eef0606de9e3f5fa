"""ipywidgets views of the cooling chapter: the prototype's temperatures against current density under a
cooling, an ambient temperature and an ISO 8608 road at a speed — live (kernel) and precomputed (static site)."""

from __future__ import annotations

import io

import ipywidgets as w
import matplotlib.pyplot as plt

from ..machine.design import AMBIENT, THERMAL_CONSTRAINTS
from ..machine.thermal import COOLINGS
from ..report.tables import Column, book_outputs, table
from ..system.thermal_duty import (
    ROAD_CLASSES,
    force_at_current_density,
    prototype_corrected,
    road_duty,
    temperature_curve,
    under_duty,
)
from . import style
from .controls import columns, guarded, slider
from .thermal_plots import COOLING_STYLE, plot_duty

#: the duty explorer's table of numbers, one row per operating point (a card on a phone); the
#: temperatures are blank ("—") where the point has no steady state
DUTY_COLUMNS = (Column("point", "operating point"), Column("force", "RMS force (N)", ".0f"),
                Column("j", "J RMS (A/mm²)", ".2f"), Column("loss", "copper loss (W)", ".0f", missing="—"),
                Column("winding", "winding (°C)", ".0f", missing="—"), Column("hot", "hot spot (°C)", ".0f", missing="—"),
                Column("magnet", "magnets (°C)", ".0f", missing="—"), Column("within", "within limits"))


def render_duty(cooling: str = "natural", road_class: str = "C", ambient: float = AMBIENT, speed_kmh: float = 90.0,
                current_density: float = 4.0, magnet: str = "N35"):
    """The prototype's steady temperatures against RMS current density with ``cooling`` at ``ambient`` (°C), the
    operating point of an ISO 8608 road (``road_class``, ``speed_kmh``) and of ``current_density`` (A/mm², RMS)
    marked; returns the figure and an HTML table of the numbers."""
    base = prototype_corrected(cooling, ambient, magnet)
    duty = road_duty(road_class, speed_kmh)
    curve = temperature_curve(base, cooling, ambient, max_velocity=duty["max_velocity"])
    at_road = under_duty(base, duty["rms_force"], duty["max_velocity"], cooling, ambient)
    f_j = force_at_current_density(base, current_density * 1e6)
    at_j = under_duty(base, f_j, duty["max_velocity"], cooling, ambient)
    fig, ax = style.figure(size="wide")
    marks = {}
    rows = []
    for label, d, force in ((f"road {road_class}, {speed_kmh:g} km/h", at_road, duty["rms_force"]),
                            (f"{current_density:g} A/mm²", at_j, f_j)):
        steady = not d.runaway
        if steady:
            marks[label] = (d.current_density_rms, d.winding_temperature)
        ok = steady and max(d.constraints[THERMAL_CONSTRAINTS]) <= 0
        row = {"point": label, "force": force, "j": d.current_density_rms / 1e6,
               "within": "yes" if ok else ("no" if steady else "no: thermal runaway, no steady state")}
        if steady:
            row |= {"loss": d.copper_loss, "winding": d.winding_temperature, "hot": d.hot_spot,
                    "magnet": d.magnet_temperature}
        rows.append(row)
    plot_duty(curve, cooling, {"insulation": base.insulation_limit, "magnet": base.magnet_limit}, marks, ax)
    numbers = table(rows, DUTY_COLUMNS, label_columns=1).html()
    note = (f"<p>Limits: winding mean ≤ {base.winding_limit:.0f} °C and hot spot ≤ "
            f"{base.insulation_limit:.0f} °C (class {base.insulation}), {magnet} magnets ≤ {base.magnet_limit:.0f} °C; ambient "
            f"{ambient:g} °C.</p>")
    return fig, numbers + note


def duty_static() -> w.Widget:
    """Precomputed explorer over cooling × road class (90 km/h, 40 °C ambient, 4 A/mm²): static site, no kernel."""
    from .static import Axis, precomputed_explorer

    return precomputed_explorer(
        render_duty,
        [Axis("cooling", "cooling", list(COOLINGS), "natural", "{}"),
         Axis("road_class", "ISO 8608 road class", list(ROAD_CLASSES), "C", "{}")],
        note="The prototype (N35 magnets) at 90 km/h, 40 °C ambient; the second marked point is 4 A/mm² RMS.")


def duty_explorer() -> w.Widget:
    """Live view (kernel): cooling, ambient temperature, road class and speed, current density, magnet grade."""
    cool = w.Dropdown(options=[(COOLING_STYLE[c]["label"], c) for c in COOLINGS], value="natural", description="cooling")
    road = w.Dropdown(options=list(ROAD_CLASSES), value="C", description="road class")
    mag = w.Dropdown(options=["N35", "N38UH", "N35EH"], value="N35", description="magnets")
    amb = slider(AMBIENT, -20, 70, 5, "ambient (°C)")
    speed = slider(90, 10, 200, 10, "speed (km/h)")
    j = slider(4.0, 0.5, 20.0, 0.5, "J RMS (A/mm²)", ".1f")
    image = w.Image(format="png", layout=w.Layout(max_width="100%", width="700px"))
    # the book's page (no kernel) shows the first drawing: on a phone, that one drawn at phone width
    phone = w.Image(format="png", layout=w.Layout(width="100%", height="auto", display="none"))
    numbers = w.HTML()
    out = w.Output()

    def draw(*_):
        def body():
            fig, table = render_duty(cool.value, road.value, amb.value, speed.value, j.value, mag.value)
            buf = io.BytesIO()
            try:
                fig.savefig(buf, format="png", dpi=style.DPI)
                small = style.palette_png(style.png_bytes(fig, style.PHONE_WIDTH)) if book_outputs() else None
            finally:
                plt.close(fig)
            image.value = buf.getvalue()
            if small is not None:
                phone.value = small
                image.add_class("hb-wide-only")
                phone.add_class("hb-phone-only")
                phone.layout.display = ""
            numbers.value = table
            image.layout.display = numbers.layout.display = ""
        if not guarded(out, body):
            image.layout.display = numbers.layout.display = phone.layout.display = "none"

    for x in (cool, road, mag, amb, speed, j):
        x.observe(draw, names="value")
    draw()
    return w.VBox([columns([cool, road, mag], [amb, speed, j]), out, image, phone, numbers])
