"""ipywidgets views of the whole-car chapter: scenario × controller, precomputed for the static site and live
in a kernel (where the manoeuvre's size and the road's speed can move too)."""

from __future__ import annotations

import ipywidgets as w
import matplotlib.pyplot as plt
from IPython.display import display

from ..system.full_car_control import CONTROLLERS
from ..system.full_car_eval import SCENARIO_NAMES, evaluate_manoeuvre, evaluate_road
from ..vehicle.two_track import Manoeuvre, two_track_road
from .controls import columns, guarded, slider
from .full_car_plots import attitude_figure, numbers_html, render_scenario
from .static import Axis, precomputed_explorer


def full_car_static() -> w.Widget:
    """Precomputed explorer over scenario × controller (static site, no kernel)."""
    return precomputed_explorer(
        render_scenario,
        [Axis("scenario", "scenario", list(SCENARIO_NAMES), "turn", "{}"),
         Axis("controller", "controller", list(CONTROLLERS), "modal+ff", "{}")],
        note="Default sedan on Table I corners; the prototype's actuator and IGBT drive at every corner; road: "
             "ISO 8608 class C at 72 km/h (isotropic tracks); turn 0.5 g and brake 0.8 g from 72 km/h; bump "
             "30 mm × 0.6 m under the left wheels at 36 km/h. Dashed: the passive car.")


def render_live(scenario: str, controller: str, level: float, speed_kmh: float):
    """Like :func:`~suspension.views.full_car_plots.render_scenario` with the manoeuvre's ``level`` (g, or bump
    height in mm) and the speed (km/h) free."""
    def run(name):
        if scenario == "road":
            return evaluate_road(name, two_track_road("C", speed_kmh / 3.6))
        size = level / 1000 if scenario == "bump" else level
        return evaluate_manoeuvre(name, Manoeuvre(scenario, speed_kmh / 3.6, size))
    m, p = run(controller), run("passive")
    return attitude_figure(m, p, scenario, controller), numbers_html(m, p)


def full_car_explorer() -> w.Widget:
    """Live view: scenario, controller, the manoeuvre's size and the speed."""
    scen = w.Dropdown(options=list(SCENARIO_NAMES), value="turn", description="scenario")
    ctrl = w.Dropdown(options=list(CONTROLLERS), value="modal+ff", description="controller")
    level = slider(0.5, 0.05, 1.0, 0.05, "level (g)", ".2f")
    bump = slider(30, 5, 80, 5, "bump (mm)")
    speed = slider(72, 20, 130, 2, "speed (km/h)")
    out = w.Output()

    def draw(*_):
        bump.layout.display = "" if scen.value == "bump" else "none"
        level.layout.display = "" if scen.value in ("turn", "brake") else "none"

        def body():
            size = bump.value if scen.value == "bump" else level.value
            fig, table = render_live(scen.value, ctrl.value, size, speed.value)
            display(fig)
            plt.close(fig)
            display(w.HTML(table))
        guarded(out, body)

    for x in (scen, ctrl, level, bump, speed):
        x.observe(draw, names="value")
    draw()
    return w.VBox([columns([scen, ctrl], [level, bump, speed], title=["scenario", "size and speed"]), out])
