"""ipywidgets views of the magnetic-design chapter: sizing and a live coarse FEA, each also as a
precomputed explorer for the static site (no kernel)."""

from __future__ import annotations

import html
import io

import ipywidgets as w
import matplotlib.pyplot as plt
import pandas as pd
from IPython.display import display

from .. import paper
from ..machine.fea import COARSE_H, clear_cache, custom_model, demagnetization, solve, table_v_quantities
from ..machine.magnets import catalogue, grade, working_point
from ..machine.sizing import size_actuator
from . import style
from .controls import columns, guarded, slider
from .fem_plots import fea_figure
from .static import Axis, precomputed_explorer


def design_table(design) -> pd.DataFrame:
    """A sized actuator beside Table VI (units in the index; "—" where the paper gives no value)."""
    t6 = paper.TABLE_VI
    rows = [("outer diameter (mm)", 1e3 * design.d3, t6["diameter_mm"], 0),
            ("fixed-part length (mm)", 1e3 * design.fixed_length, t6["length_mm"], 0),
            ("stroke (mm)", 1e3 * design.stroke, t6["stroke_mm"], 0),
            ("active stroke, all poles under copper (mm)", 1e3 * design.active_stroke, None, 0),
            ("fixed-part mass (kg)", design.fixed_mass, t6["fixed_part_mass_kg"], 1),
            ("moving-part mass (kg)", design.moving_mass, t6["moving_part_mass_kg"], 1),
            ("poles", design.poles, t6["poles"], 0), ("coils", design.coils, t6["coils"], 0),
            ("phases", design.phases, t6["phases"], 0),
            ("magnet diameter d1 (mm)", 1e3 * design.d1, None, 1), ("bore d2 (mm)", 1e3 * design.d2, None, 1),
            ("air gap (mm)", 1e3 * design.air_gap, None, 1), ("pole pitch (mm)", 1e3 * design.pole_pitch, None, 1),
            ("turns per coil", design.turns, None, 0), ("force constant KΦ (N/A)", design.force_constant, None, 1),
            ("phase resistance (Ω)", design.phase_resistance, None, 3),
            ("rated current, amplitude (A)", design.rated_current, None, 1),
            ("current density, amplitude (A/mm²)", design.current_density / 1e6, None, 2),
            ("current density, RMS (A/mm²)", design.current_density_rms / 1e6, None, 2),
            ("voltage at rated force and peak speed (V)", design.voltage_at(design.peak_speed, design.rated_current), None, 1)]
    fmt = lambda v, n: "—" if v is None else f"{v:.{n}f}"  # noqa: E731
    return pd.DataFrame([(q, fmt(o, n), fmt(p, n)) for q, o, p, n in rows],
                        columns=["quantity", "ours", "paper Table VI"]).set_index("quantity")


def _warnings_html(design) -> str:
    if not design.warnings:
        return "<p>Meets its voltage condition and Table IV's envelope.</p>"
    items = "".join(f"<li>{html.escape(x)}</li>" for x in design.warnings)
    return f"<p style='color:#b00'><b>This design breaks:</b></p><ul style='color:#b00'>{items}</ul>"


def _scaled_design(outer_diameter_mm, force, stroke_mm=180.0, current_density=6.0, supply_voltage=50.0,
                   magnet="N35", temperature=20.0):
    g = grade(magnet)
    # the working flux density follows the remanence at temperature (B_m ∝ B_r for the same circuit)
    scale = g.remanence_at(temperature) / grade("N35").remanence
    d = size_actuator(outer_diameter=outer_diameter_mm / 1e3, force=force, stroke=stroke_mm / 1e3,
                      current_density=current_density * 1e6, supply_voltage=supply_voltage, magnet=magnet,
                      magnet_flux_density=0.68 * scale, gap_flux_density=0.50 * scale)
    wp = working_point(g, permeance_coefficient=d.hm / (2 * d.air_gap), temperature=temperature)
    return d, wp


def sizing_explorer() -> w.Widget:
    """Size the actuator for a force, stroke, outer diameter, current density and magnet grade (live kernel)."""
    grades = list(catalogue())
    c = {"outer_diameter": slider(110, 70, 160, 1, "d3 (mm)"), "force": slider(1000, 200, 3000, 50, "force (N)"),
         "stroke": slider(180, 50, 300, 5, "stroke (mm)"),
         "current_density": slider(6.0, 2, 12, 0.25, "J peak (A/mm²)", ".2f"),
         "supply_voltage": slider(50, 12, 400, 2, "bus U (V)")}
    mag = w.Dropdown(options=grades, value="N35", description="magnet")
    temp = slider(20, -40, 150, 5, "magnet T (°C)")
    out = w.Output()

    def draw(*_):
        def body():
            d, wp = _scaled_design(c["outer_diameter"].value, c["force"].value, c["stroke"].value,
                                   c["current_density"].value, c["supply_voltage"].value, mag.value, temp.value)
            display(design_table(d))
            display(w.HTML(_warnings_html(d)))
            state = "safe" if wp.safe else "IRREVERSIBLE DEMAGNETIZATION"
            display(w.HTML(f"Lumped magnet working point at {temp.value:.0f} °C: B = {wp.flux_density:.2f} T, "
                           f"H = {wp.field / 1e3:.0f} kA/m, knee at {wp.knee_field / 1e3:.0f} kA/m → <b>{state}</b> "
                           "(the FEA view checks the field in the magnet itself)."))
        guarded(out, body)

    for x in [*c.values(), mag, temp]:
        x.observe(draw, names="value")
    draw()
    return w.VBox([columns(list(c.values())[:3], [*list(c.values())[3:], mag, temp]), out])


def render_sizing(outer_diameter: float, force: float):
    """Precomputed-explorer view: the sized design (bar chart of length and masses) and its table, at the
    paper's other inputs (180 mm stroke, 6 A/mm² peak, 50 V, N35). ``outer_diameter`` in mm, ``force`` in N."""
    d, _ = _scaled_design(outer_diameter, force)
    fig, axes = style.figure(1, 2, size="row2")
    axes[0].barh(["fixed length", "active stroke"], [1e3 * d.fixed_length, 1e3 * d.active_stroke],
                 color=["#0072B2", "#009E73"])
    axes[0].axvline(600, color="#D55E00", ls="--", lw=1.4, label="Table IV: 600 mm")
    axes[0].set_xlabel("length (mm)")
    axes[0].set_xlim(0, 1300)
    axes[0].legend(loc="lower right", fontsize=9)
    style.panel_title(axes[0], f"(a) {d.poles} poles, {d.coils} coils")
    axes[1].bar(["fixed", "moving"], [d.fixed_mass, d.moving_mass], color=["#0072B2", "#E69F00"])
    axes[1].set_ylabel("mass (kg)")
    axes[1].set_ylim(0, 45)
    style.panel_title(axes[1], "(b) masses")
    table = design_table(d).to_html(classes="hb-numbers", border=0)
    return fig, table + _warnings_html(d)


def sizing_static() -> w.Widget:
    """Precomputed sizing explorer over outer diameter × force (static site, no kernel)."""
    return precomputed_explorer(
        render_sizing,
        [Axis("outer_diameter", "d3 (mm)", [80, 95, 110, 125, 140], 110, "{:.0f}"),
         Axis("force", "force (N)", [500, 1000, 1500, 2000], 1000, "{:.0f}")],
        note="Stroke 180 mm, 6 A/mm² peak current density, 50 V bus and N35 at 20 °C are held at the book's values.")


def render_fea(ampere_turns: float, temperature: float, outer_diameter: float = 100.0, air_gap: float | None = None,
               magnet: str = "N35", initial=None):
    """The FEA view at one setting: the figure and its HTML numbers, and the solution (for warm starts).

    ``ampere_turns`` (A·turns in coil A, centred on the pole), ``temperature`` (°C), ``outer_diameter``
    (mm), ``air_gap`` (mm; default the sizing's), ``magnet`` a grade name.
    """
    model = custom_model(outer_diameter / 1e3, None if air_gap is None else air_gap / 1e3, magnet, temperature,
                         ampere_turns)
    s = solve(model, COARSE_H, initial=initial)
    fig, table = fea_figure(s, table_v_quantities(s), demagnetization(s))
    return fig, table, s


def fea_static() -> w.Widget:
    """Precomputed FEA explorer over coil current × magnet temperature (static site, no kernel)."""
    state = {"last": None}

    def render(ampere_turns, temperature):
        fig, table, state["last"] = render_fea(ampere_turns, temperature, initial=state["last"])  # warm start
        return fig, table

    render.__module__, render.__qualname__ = __name__, "render_fea"
    return precomputed_explorer(
        render,
        [Axis("ampere_turns", "coil NI (A·turns)", [0, 1226, 2452], 1226, "{:.0f}"),
         Axis("temperature", "magnet T (°C)", [20, 60, 100, 140], 20, "{:.0f}")],
        note="The 100 mm axial Table V pitch with N35 magnets; linear recoil line in the solve, demagnetization "
             "judged on the computed field (coarse 4 mm mesh).")


def fea_explorer() -> w.Widget:
    """A coarse FEA of one axial pole pitch (live kernel): flux plot, Table V quantities and the
    demagnetization check. Newton starts from the previous solution when only currents or temperature change."""
    grades = list(catalogue())
    d3 = slider(100, 70, 160, 1, "d3 (mm)")
    gap = slider(13.0, 4, 25, 0.5, "air gap (mm)", ".1f")
    mag = w.Dropdown(options=grades, value="N35", description="magnet")
    temp = slider(20, -40, 200, 5, "magnet T (°C)")
    at = slider(1226, 0, 3000, 25, "coil NI (A·turns)")
    image = w.Image(format="png", layout=w.Layout(max_width="100%", width="460px"))
    numbers = w.HTML()
    out = w.Output()
    state = {"last": None, "geometry": None}

    def draw(*_):
        def body():
            # a new geometry needs a new mesh: forget the memoised ones (10–20 MB each, 24 kept), so that a
            # reader sweeping d3 or the gap keeps one mesh in the kernel, not one per setting tried
            if state["geometry"] not in (None, (d3.value, gap.value)):
                clear_cache()
            state["geometry"] = (d3.value, gap.value)
            fig, table, s = render_fea(at.value, temp.value, d3.value, gap.value, mag.value, initial=state["last"])
            state["last"] = s
            buf = io.BytesIO()
            try:
                fig.savefig(buf, format="png", dpi=style.DPI)   # one draw (no inline tight-bbox double draw)
            finally:
                plt.close(fig)
            image.value = buf.getvalue()
            numbers.value = table
            image.layout.display = numbers.layout.display = ""
        if not guarded(out, body):
            image.layout.display = numbers.layout.display = "none"

    for x in (d3, gap, mag, temp, at):
        x.observe(draw, names="value")
    draw()
    return w.VBox([columns([d3, gap, at], [mag, temp]), out, image, numbers])
