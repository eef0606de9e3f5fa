"""ipywidgets views over the package's pure functions.

Each view returns a widget whose output area is drawn once at the default
values; moving a control recomputes through the package. Invalid input
(e.g. a zero mass) is shown as a short message, never as a traceback.
"""

from __future__ import annotations

from typing import Callable

import ipywidgets as w
import matplotlib.pyplot as plt
from IPython.display import display

from .quarter_car import TABLE_I, QuarterCar
from .requirements import paper_run, actuator_requirements
from .road import SumOfSines
from .plots import plot_run, plot_transmissibility, requirements_frame


def _slider(value: float, lo: float, hi: float, step: float, desc: str, fmt: str = ".0f") -> w.FloatSlider:
    return w.FloatSlider(value=value, min=lo, max=hi, step=step, description=desc, readout_format=fmt,
                         continuous_update=False, style={"description_width": "150px"},
                         layout=w.Layout(width="420px"))


def parameter_sliders(params: QuarterCar = TABLE_I) -> dict[str, w.FloatSlider]:
    """Sliders for the quarter-car parameters (SI units, labelled)."""
    return {
        "sprung_mass": _slider(params.sprung_mass, 100, 600, 5, "m_s (kg)"),
        "unsprung_mass": _slider(params.unsprung_mass, 20, 120, 1, "m_u (kg)"),
        "spring_stiffness": _slider(params.spring_stiffness, 5_000, 60_000, 100, "k_s (N/m)"),
        "tyre_stiffness": _slider(params.tyre_stiffness, 80_000, 400_000, 1000, "k_t (N/m)"),
        "damping": _slider(params.damping, 0, 5000, 50, "b_s (N·s/m)"),
        "skyhook_gain": _slider(params.skyhook_gain, 0, 8000, 50, "C (N·s/m)"),
    }


def _guarded(out: w.Output, draw: Callable[[], None]) -> bool:
    """Run ``draw`` into ``out``; show a ``ValueError`` as a one-line message instead of a traceback.

    Returns whether the view was drawn.
    """
    with out:
        out.clear_output(wait=True)
        try:
            draw()
        except ValueError as err:
            display(w.HTML(f"<b style='color:#b00'>Invalid input:</b> {err}"))
            return False
    return True


def requirements_explorer(params: QuarterCar = TABLE_I) -> w.Widget:
    """Run from rest of the chosen suspension under a one- or two-sine road.

    Shows the force/deflection/power traces (Figs 6–7) and the requirement
    table (Tables II–III) for the chosen window.
    """
    sliders = parameter_sliders(params)
    road = {
        "a1": _slider(25.4, 0, 100, 0.5, "a₁ (mm)", ".1f"),
        "f1": _slider(1.2, 0.2, 5, 0.05, "f₁ (Hz)", ".2f"),
        "a2": _slider(0.0, 0, 5, 0.05, "a₂ (mm)", ".2f"),
        "f2": _slider(9.0, 5, 20, 0.1, "f₂ (Hz)", ".1f"),
    }
    kind = w.Dropdown(options=[("electromagnetic (6)", "electromagnetic"), ("hydraulic (3)", "hydraulic"),
                               ("passive", "passive")], value="electromagnetic", description="suspension")
    window = w.ToggleButtons(options=["start-up", "steady-state"], value="start-up", description="window")
    out = w.Output()

    def draw(*_: object) -> None:
        def body() -> None:
            p = params.with_(**{k: s.value for k, s in sliders.items()})
            comps = [(road["a1"].value / 1e3, road["f1"].value)]
            if road["a2"].value > 0:
                comps.append((road["a2"].value / 1e3, road["f2"].value))
            resp = paper_run(SumOfSines.of(*comps), window.value, p, kind.value)
            fig, axes = plt.subplots(3, 1, figsize=(7.5, 5.5), sharex=True)
            plot_run(resp, axes=axes)
            display(requirements_frame(actuator_requirements(resp)))
            plt.show()
        _guarded(out, body)

    for c in [*sliders.values(), *road.values(), kind, window]:
        c.observe(draw, names="value")
    draw()
    left = w.VBox([w.HTML("<b>Quarter car</b>"), *sliders.values()])
    right = w.VBox([w.HTML("<b>Road and run</b>"), *road.values(), kind, window])
    return w.VBox([w.HBox([left, right]), out])


def transmissibility_explorer(params: QuarterCar = TABLE_I) -> w.Widget:
    """Frequency responses of the three suspensions for adjustable parameters."""
    sliders = parameter_sliders(params)
    out = w.Output()

    def draw(*_: object) -> None:
        def body() -> None:
            p = params.with_(**{k: s.value for k, s in sliders.items()})
            plot_transmissibility(p)
            plt.tight_layout()
            plt.show()
        _guarded(out, body)

    for s in sliders.values():
        s.observe(draw, names="value")
    draw()
    return w.VBox([w.HBox([w.VBox(list(sliders.values())[:3]), w.VBox(list(sliders.values())[3:])]), out])


def find_sliders(widget: w.Widget) -> list[w.FloatSlider]:
    """Every :class:`ipywidgets.FloatSlider` inside a view (for scripting, tests and benchmarks)."""
    stack, out = [widget], []
    while stack:
        x = stack.pop()
        if isinstance(x, w.FloatSlider):
            out.append(x)
        stack.extend(getattr(x, "children", ()))
    return out
