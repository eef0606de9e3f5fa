"""ipywidgets views of the experiments chapter: the drum rig with the actuator as a generator, live (kernel)
and as a precomputed explorer over load resistance × drum frequency for the static site (no kernel)."""

from __future__ import annotations

import ipywidgets as w
import matplotlib.pyplot as plt
from IPython.display import display

from ..report.rig import rig_summary
from ..rig.workbench import drum_comparison
from . import style
from .controls import columns, guarded, slider
from .workbench_plots import plot_rig

DURATION, SETTLE = 4.0, 2.0
"""Run length and start-up transient left out (s) — the same as the chapter's table, so that the
explorer's numbers at the paper's setting are the table's."""


def render_workbench(load_resistance: float = 0.39, frequency: float = 3.28, amplitude_mm: float = 8.0):
    """The rig at one setting: figure (last second) and the generator's numbers as HTML.

    ``load_resistance`` R_L (Ω per phase), ``frequency`` drum fundamental (Hz), ``amplitude_mm`` (mm).
    """
    runs = drum_comparison(load_resistance, frequency, amplitude_mm / 1e3, DURATION)
    fig, axes = style.figure(2, 1, size=(7.0, 5.6), sharex=True, layout="none")
    fig.subplots_adjust(left=0.12, right=0.97, top=0.94, bottom=0.2, hspace=0.35)
    plot_rig(runs, (DURATION - 1.0, DURATION), axes)
    table = rig_summary(runs, SETTLE).round(2)
    return fig, table.to_html(classes="hb-numbers", border=0, na_rep="—")


def workbench_static() -> w.Widget:
    """Precomputed rig explorer over load resistance × drum frequency (static site, no kernel)."""
    from .static import Axis, precomputed_explorer

    return precomputed_explorer(
        render_workbench,
        [Axis("load_resistance", "load R_L (Ω)", [0.1, 0.39, 1.5], 0.39, "{:.2f}"),
         Axis("frequency", "drum f (Hz)", [1.5, 3.28, 6.0, 9.0], 3.28, "{:.2f}")],
        note=f"Drum amplitude 8 mm, phase inductance from the FEA; each setting is {DURATION:g} s from rest with "
             f"the first {SETTLE:g} s left out, as in the table above, so at 0.39 Ω and 3.28 Hz the numbers are "
             "the table's.")


def workbench_explorer() -> w.Widget:
    """The rig on the drum with the actuator as a generator (live kernel): load resistance, drum frequency
    and amplitude."""
    RL = slider(0.39, 0.0, 3.0, 0.01, "load R_L (Ω)", ".2f")
    f = slider(3.28, 0.5, 12.0, 0.02, "drum f (Hz)", ".2f")
    a = slider(8.0, 0.5, 20.0, 0.5, "drum amplitude (mm)", ".1f")
    out = w.Output()

    def draw(*_):
        def body():
            fig, table = render_workbench(RL.value, f.value, a.value)
            display(fig)
            plt.close(fig)
            display(w.HTML(table))
        guarded(out, body)

    for x in (RL, f, a):
        x.observe(draw, names="value")
    draw()
    return w.VBox([columns([RL], [f, a], title=["generator", "drum"]), out])
