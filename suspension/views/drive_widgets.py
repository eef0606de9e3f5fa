"""ipywidgets views of the converter chapter: both phases under hysteresis current control, live (kernel)
and as a precomputed explorer over band × speed for the static site (no kernel)."""

from __future__ import annotations

import html

import ipywidgets as w
import matplotlib.pyplot as plt
from IPython.display import display

from ..drive.converter import HysteresisBridge, TwoPhaseActuator, max_switching_frequency, simulate_drive
from ..report.drive import drive_summary
from . import style
from .controls import columns, guarded, slider
from .converter_plots import plot_drive

MAX_VIEW_FREQUENCY = 50e3
"""Largest eq. (25) frequency the drive views simulate, Hz. A 600 V IGBT of the paper's kind is not
switched much above 20–50 kHz (its switching loss grows with frequency), and a run of 20 ms would hold
up to 4·f·0.02 switchings: above this the view explains instead of computing for seconds."""

DURATION = 0.01
"""Window simulated by the drive views, s (long enough for 50 periods at 5 kHz)."""


def summary_html(numbers: dict) -> str:
    """The numbers of :func:`suspension.report.drive.drive_summary` as a small HTML table (units in the names)."""
    def fmt(v):
        if v is None:
            return "—"
        return f"{v:.0f}" if abs(v) >= 100 else f"{v:.2f}" if abs(v) >= 1 else f"{v:.3f}"

    rows = "".join(f"<tr><td style='text-align:left'>{html.escape(k)}</td><td>{fmt(v)}</td></tr>"
                   for k, v in numbers.items())
    return f"<table class='hb-numbers'>{rows}</table>"


def render_drive(band: float = 0.5, speed: float = 0.3, supply_voltage: float = 50.0, inductance_mH: float = 5.0,
                 current: float = 15.8):
    """The drive at one setting: figure and HTML numbers. ``band`` Δi (A), ``speed`` v (m/s),
    ``supply_voltage`` U (V), ``inductance_mH`` L (mH), ``current`` I = F*/KΦ (A)."""
    base = TwoPhaseActuator.from_design()
    act = TwoPhaseActuator(base.force_constant, base.resistance, inductance_mH / 1e3, base.pole_pitch)
    br = HysteresisBridge(supply_voltage, band)
    f25 = max_switching_frequency(br.supply_voltage, br.band, act.inductance)
    if f25 > MAX_VIEW_FREQUENCY:
        raise ValueError(f"U/(4ΔiL) = {f25 / 1e3:.0f} kHz is above the {MAX_VIEW_FREQUENCY / 1e3:.0f} kHz this view "
                         f"simulates (no IGBT of this size switches that fast): widen the band or raise the inductance")
    r = simulate_drive(act, br, force_reference=current * act.force_constant, speed=speed, duration=DURATION)
    fig, axes = style.figure(4, 1, size=(7.0, 8.4), layout="none")  # fixed margins: 2× faster to rasterise
    fig.subplots_adjust(left=0.11, right=0.89, top=0.965, bottom=0.06, hspace=0.72)
    plot_drive(r, br.band, axes=axes)
    return fig, summary_html(drive_summary(r, act, br))


def drive_static() -> w.Widget:
    """Precomputed drive explorer over band Δi × speed v (static site, no kernel)."""
    from .static import Axis, precomputed_explorer

    return precomputed_explorer(
        render_drive,
        [Axis("band", "band Δi (A)", [0.25, 0.5, 1.0], 0.5, "{:.2f}"),
         Axis("speed", "speed v (m/s)", [0.0, 0.3, 0.6, 1.2], 0.3, "{:.1f}")],
        note="U = 50 V, L = 5 mH and a 500 N reference (15.8 A) are held at the paper's values.")


def drive_explorer() -> w.Widget:
    """Both phases under hysteresis control at an imposed speed (live kernel): currents, voltages,
    force, frequency. Settings whose eq. (25) frequency exceeds :data:`MAX_VIEW_FREQUENCY` are refused
    with a message."""
    U = slider(50, 10, 200, 5, "supply U (V)")
    di = slider(0.5, 0.05, 2.0, 0.05, "band Δi (A)", ".2f")
    L = slider(5.0, 0.5, 20, 0.5, "inductance L (mH)", ".1f")
    I = slider(15.8, -60, 60, 0.5, "reference I (A)", ".1f")
    v = slider(0.3, -1.5, 1.5, 0.05, "speed v (m/s)", ".2f")
    out = w.Output()

    def draw(*_):
        def body():
            fig, table = render_drive(di.value, v.value, U.value, L.value, I.value)
            display(fig)
            plt.close(fig)
            display(w.HTML(table))
        guarded(out, body)

    for x in (U, di, L, I, v):
        x.observe(draw, names="value")
    draw()
    return w.VBox([columns([U, di, L], [I, v], title=["bridge", "operating point"]), out])
