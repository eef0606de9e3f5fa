"""Precomputed explorers of the vehicle chapters for the static site (no kernel): the package renders
each view over a small stated grid at build time (:func:`suspension.views.static.precomputed_explorer`);
every other parameter stays at the paper's Table I value.

The ``render_*`` functions are module-level so that the browser tests can recompute any shown
setting through the package. The ride explorer and the live ride view compute through one function,
:func:`suspension.views.vehicle_widgets.ride_state`, so that both show the same numbers and labels.
"""

from __future__ import annotations

import pandas as pd

from ..vehicle.quarter_car import TABLE_I, invariant_point
from ..vehicle.requirements import actuator_requirements, paper_run
from ..vehicle.road import SumOfSines, table_ii_road
from .quarter_car_plots import requirements_frame
from .static import Axis, precomputed_explorer
from .vehicle_widgets import RideView, RunView, TransmissibilityView, ride_caption, ride_state

_VIEWS: dict[str, object] = {}


def _view(name: str, make):
    """One persistent view per explorer: its axes are laid out once, the curves blitted per setting."""
    if name not in _VIEWS:
        _VIEWS[name] = make()
    return _VIEWS[name]


C_GRID = (0.0, 1500.0, 3000.0, 4500.0, 6000.0)
AMPLITUDE_GRID_MM = (10.0, 25.4, 50.0, 85.0)
B_GRID = (250.0, 1000.0, 2000.0, 4000.0)
CLASS_GRID = ("A", "B", "C", "D", "E")
SPEED_GRID_KMH = (30.0, 70.0, 100.0, 130.0)
#: the masses and stiffnesses a reader varies on the static pages (Table I's value among them)
SPRUNG_MASS_GRID = (200.0, 290.0, 400.0, 500.0)
SPRING_GRID = (10_000.0, 16_812.0, 30_000.0, 45_000.0)
UNSPRUNG_MASS_GRID = (30.0, 59.0, 90.0, 120.0)
TYRE_GRID = (100_000.0, 190_000.0, 300_000.0)


def _table(frame: pd.DataFrame) -> str:
    return frame.to_html(border=0, na_rep="—", escape=False)


def render_requirements(C: float = 3000.0, amplitude_mm: float = 25.4):
    """Run from rest (1.5 s) of the electromagnetic suspension on a 1.2 Hz sine of ``amplitude_mm`` (mm)
    with skyhook gain ``C`` (N·s/m): the force, deflection and power traces and the requirement table."""
    p = TABLE_I.with_(skyhook_gain=float(C))
    resp = paper_run(SumOfSines.of((float(amplitude_mm) / 1e3, 1.2)), "start-up", p)
    view = _view("run", RunView)
    view.set(resp, f"1.2 Hz, {amplitude_mm:g} mm, C = {C:.0f} N·s/m")
    return view.blit.rgba(), _table(requirements_frame(actuator_requirements(resp)))


def requirements_static():
    """The requirements view over C × road amplitude (1.2 Hz sine, run from rest), precomputed."""
    return precomputed_explorer(render_requirements, [
        Axis("amplitude_mm", "road amplitude, 1.2 Hz (mm)", AMPLITUDE_GRID_MM, 25.4, "{:g}"),
        Axis("C", "skyhook gain C (N·s/m)", C_GRID, 3000.0, "{:.0f}")],
        note="The road is a 1.2 Hz sine (paper Table II uses 25.4 mm); the run starts from rest and lasts 1.5 s.")


def render_transmissibility(C: float = TABLE_I.skyhook_gain, b_s: float = TABLE_I.damping,
                            sprung_mass: float = TABLE_I.sprung_mass, spring_stiffness: float = TABLE_I.spring_stiffness,
                            unsprung_mass: float = TABLE_I.unsprung_mass, tyre_stiffness: float = TABLE_I.tyre_stiffness):
    """Transmissibilities of the three suspensions with skyhook gain ``C`` and damping ``b_s`` (N·s/m),
    masses (kg) and stiffnesses (N/m); the others at paper Table I."""
    p = TABLE_I.with_(skyhook_gain=float(C), damping=float(b_s), sprung_mass=float(sprung_mass),
                      spring_stiffness=float(spring_stiffness), unsprung_mass=float(unsprung_mass),
                      tyre_stiffness=float(tyre_stiffness))
    view = _view("transmissibility", TransmissibilityView)
    view.set(p)
    f0, g = invariant_point(p)
    text = (f"<p>Invariant point: {f0:.2f} Hz, |a<sub>s</sub>/z<sub>r</sub>| = k<sub>t</sub>/m<sub>s</sub> = "
            f"{g:.0f} s<sup>−2</sup> for every C and b<sub>s</sub>.</p>")
    return view.blit.rgba(), text


def transmissibility_static():
    """The transmissibility view over C × b_s, precomputed."""
    return precomputed_explorer(render_transmissibility, [
        Axis("C", "skyhook gain C (N·s/m)", (0.0, 1500.0, 3000.0, 6000.0), 3000.0, "{:.0f}"),
        Axis("b_s", "damping bₛ (N·s/m)", B_GRID, 1000.0, "{:.0f}")])


def body_transmissibility_static():
    """The transmissibility view over the sprung mass × the spring stiffness, precomputed."""
    return precomputed_explorer(render_transmissibility, [
        Axis("sprung_mass", "sprung mass mₛ (kg)", SPRUNG_MASS_GRID, TABLE_I.sprung_mass, "{:.0f}"),
        Axis("spring_stiffness", "spring kₛ (N/m)", SPRING_GRID, TABLE_I.spring_stiffness, "{:.0f}")],
        note="C = 3000 and bₛ = 1000 N·s/m, mᵤ = 59 kg and kₜ = 190 000 N/m (paper Table I).")


def wheel_transmissibility_static():
    """The transmissibility view over the unsprung mass × the tyre stiffness, precomputed."""
    return precomputed_explorer(render_transmissibility, [
        Axis("unsprung_mass", "unsprung mass mᵤ (kg)", UNSPRUNG_MASS_GRID, TABLE_I.unsprung_mass, "{:.0f}"),
        Axis("tyre_stiffness", "tyre kₜ (N/m)", TYRE_GRID, TABLE_I.tyre_stiffness, "{:.0f}")],
        note="C = 3000 and bₛ = 1000 N·s/m, mₛ = 290 kg and kₛ = 16 812 N/m (paper Table I).")


def render_ride(road_class: str = "C", speed_kmh: float = 70.0, sprung_mass: float = TABLE_I.sprung_mass,
                spring_stiffness: float = TABLE_I.spring_stiffness):
    """Body acceleration (10 s) and ride figures of the passive and skyhook suspensions on an ISO 8608
    road of ``road_class`` at ``speed_kmh`` (km/h), with sprung mass (kg) and spring stiffness (N/m);
    computed by :func:`~suspension.views.vehicle_widgets.ride_state`, as the live view is."""
    p = TABLE_I.with_(sprung_mass=float(sprung_mass), spring_stiffness=float(spring_stiffness))
    series, frame = ride_state(road_class, speed_kmh, TABLE_I.skyhook_gain, TABLE_I.damping, p)
    view = _view("ride", RideView)
    view.set(series, ride_caption(road_class, speed_kmh, TABLE_I.skyhook_gain, TABLE_I.damping))
    return view.blit.rgba(), _table(frame)


def ride_static():
    """The random-road view over road class × speed, precomputed."""
    return precomputed_explorer(render_ride, [
        Axis("road_class", "ISO 8608 road class", CLASS_GRID, "C", "{}"),
        Axis("speed_kmh", "speed (km/h)", SPEED_GRID_KMH, 70.0, "{:.0f}")],
        note="C = 3000 and bₛ = 1000 N·s/m (paper Table I); one 141 m road per setting (seed 8608).")


def ride_mass_static():
    """The random-road view over the sprung mass × the spring stiffness (class C, 70 km/h), precomputed."""
    return precomputed_explorer(render_ride, [
        Axis("sprung_mass", "sprung mass mₛ (kg)", SPRUNG_MASS_GRID, TABLE_I.sprung_mass, "{:.0f}"),
        Axis("spring_stiffness", "spring kₛ (N/m)", SPRING_GRID[:3], TABLE_I.spring_stiffness, "{:.0f}")],
        note="ISO 8608 class C at 70 km/h (one 141 m road, seed 8608); C = 3000 and bₛ = 1000 N·s/m, "
             "mᵤ = 59 kg and kₜ = 190 000 N/m (paper Table I).")


__all__ = ["requirements_static", "transmissibility_static", "body_transmissibility_static",
           "wheel_transmissibility_static", "ride_static", "ride_mass_static",
           "render_requirements", "render_transmissibility", "render_ride", "table_ii_road"]
