"""ipywidgets views of the magnetic-design chapter (sizing and a live coarse FEA)."""

from __future__ import annotations

import ipywidgets as w
import numpy as np
import matplotlib.pyplot as plt
import pandas as pd
from IPython.display import display

from .actuator_fea import COARSE_H, custom_model, table_v_quantities
from .fem import solve
from .fem_plots import plot_flux
from .magnets import catalogue, working_point
from .sizing import size_actuator
from .widgets import _guarded, _slider
from . import paper


def design_table(design) -> pd.DataFrame:
    """A sized actuator beside Table VI."""
    t6 = paper.TABLE_VI
    rows = [("outer diameter", "mm", 1e3 * design.d3, t6["diameter_mm"]),
            ("fixed-part length", "mm", 1e3 * design.fixed_length, t6["length_mm"]),
            ("stroke", "mm", 1e3 * design.stroke, t6["stroke_mm"]),
            ("fixed-part mass", "kg", design.fixed_mass, t6["fixed_part_mass_kg"]),
            ("moving-part mass", "kg", design.moving_mass, t6["moving_part_mass_kg"]),
            ("poles", "", design.poles, t6["poles"]), ("coils", "", design.coils, t6["coils"]),
            ("phases", "", design.phases, t6["phases"]),
            ("magnet diameter d1", "mm", 1e3 * design.d1, None), ("bore d2", "mm", 1e3 * design.d2, None),
            ("air gap", "mm", 1e3 * design.air_gap, None), ("pole pitch", "mm", 1e3 * design.pole_pitch, None),
            ("turns per coil", "", design.turns, None), ("force constant KΦ", "N/A", design.force_constant, None),
            ("phase resistance", "Ω", design.phase_resistance, None),
            ("rated current (amplitude)", "A", design.rated_current, None),
            ("current density", "A/mm²", design.current_density / 1e6, None),
            ("voltage at rated force and peak speed", "V", design.voltage_at(design.peak_speed, design.rated_current), None)]
    df = pd.DataFrame(rows, columns=["quantity", "unit", "ours", "Table VI"]).set_index("quantity")
    df["ours"] = df["ours"].astype(float).round(2)
    return df


def sizing_explorer() -> w.Widget:
    """Size the actuator for a force, stroke, outer diameter, current density and magnet grade."""
    grades = list(catalogue())
    c = {"outer_diameter": _slider(110, 70, 160, 1, "d3 (mm)"), "force": _slider(1000, 200, 3000, 50, "force (N)"),
         "stroke": _slider(180, 50, 300, 5, "stroke (mm)"), "current_density": _slider(6.0, 2, 12, 0.25, "J (A/mm²)", ".2f"),
         "supply_voltage": _slider(50, 12, 400, 2, "bus U (V)")}
    mag = w.Dropdown(options=grades, value="N35", description="magnet")
    temp = _slider(20, -40, 200, 5, "magnet T (°C)")
    out = w.Output()

    def draw(*_):
        def body():
            g = catalogue()[mag.value]
            # the working flux density follows the remanence at temperature (B_m ∝ B_r for the same circuit)
            scale = g.remanence_at(temp.value) / catalogue()["N35"].remanence
            d = size_actuator(outer_diameter=c["outer_diameter"].value / 1e3, force=c["force"].value,
                              stroke=c["stroke"].value / 1e3, current_density=c["current_density"].value * 1e6,
                              supply_voltage=c["supply_voltage"].value, magnet=mag.value,
                              magnet_flux_density=0.68 * scale, gap_flux_density=0.50 * scale)
            wp = working_point(g, permeance_coefficient=d.hm / (2 * d.air_gap), temperature=temp.value)
            display(design_table(d))
            state = "safe" if wp.safe else "IRREVERSIBLE DEMAGNETIZATION"
            display(w.HTML(f"Magnet working point at {temp.value:.0f} °C: B = {wp.flux_density:.2f} T, "
                           f"H = {wp.field / 1e3:.0f} kA/m, knee at {wp.knee_field / 1e3:.0f} kA/m → <b>{state}</b>"))
        _guarded(out, body)

    for x in [*c.values(), mag, temp]:
        x.observe(draw, names="value")
    draw()
    return w.VBox([w.HBox([w.VBox(list(c.values())[:3]), w.VBox([*list(c.values())[3:], mag, temp])]), out])


def fea_explorer() -> w.Widget:
    """A coarse (about one second) FEA of one axial pole pitch: flux plot and Table V quantities."""
    grades = list(catalogue())
    d3 = _slider(100, 70, 160, 1, "d3 (mm)")
    gap = _slider(13.0, 4, 25, 0.5, "air gap (mm)", ".1f")
    mag = w.Dropdown(options=grades, value="N35", description="magnet")
    temp = _slider(20, -40, 200, 5, "magnet T (°C)")
    at = _slider(1226, 0, 3000, 25, "coil NI (A·turns)")
    out = w.Output()

    def draw(*_):
        def body():
            model = custom_model(d3.value / 1e3, gap.value / 1e3, mag.value, temp.value, at.value)
            s = solve(model, COARSE_H)
            q = table_v_quantities(s)
            fig, ax = plt.subplots(figsize=(4.0, 5.5))
            plot_flux(s, ax)
            plt.show()
            display(pd.Series({"force per pole (N)": q["force_per_pole"], "Maxwell check (N)": q["maxwell_force"],
                               "one-pole flux (mWb)": 1e3 * q["one_pole_flux"], "|B| near pole (T)": q["flux_density_pole"],
                               "|B| at winding (T)": q["flux_density_armature"], "DOFs": s.dofs,
                               "solve (s)": s.seconds}).round(3).to_frame("value"))
        _guarded(out, body)

    for x in (d3, gap, mag, temp, at):
        x.observe(draw, names="value")
    draw()
    return w.VBox([w.HBox([w.VBox([d3, gap, at]), w.VBox([mag, temp])]), out])


def drive_explorer() -> w.Widget:
    """Both phases under hysteresis control at an imposed speed: currents, voltages, force, frequency."""
    from .converter import HysteresisBridge, TwoPhaseActuator, max_switching_frequency, simulate_drive
    from .converter_plots import plot_drive

    U = _slider(50, 10, 200, 5, "supply U (V)")
    di = _slider(0.5, 0.05, 2.0, 0.05, "band Δi (A)", ".2f")
    L = _slider(5.0, 0.5, 20, 0.5, "inductance L (mH)", ".1f")
    I = _slider(15.8, -60, 60, 0.5, "reference I (A)", ".1f")
    v = _slider(0.3, -1.5, 1.5, 0.05, "speed v (m/s)", ".2f")
    out = w.Output()
    base = TwoPhaseActuator.from_design()

    def draw(*_):
        def body():
            act = TwoPhaseActuator(base.force_constant, base.resistance, L.value / 1e3, base.pole_pitch)
            br = HysteresisBridge(U.value, di.value)
            r = simulate_drive(act, br, force_reference=I.value * act.force_constant, speed=v.value, duration=0.02)
            fig, axes = plt.subplots(3, 1, figsize=(8, 5.5), sharex=True)
            plot_drive(r, br.band, axes=axes)
            plt.show()
            display(pd.Series({"eq. (25) f_max (Hz)": max_switching_frequency(br.supply_voltage, br.band, act.inductance),
                               "largest simulated device frequency (Hz)": r.max_device_frequency,
                               "mean device frequency (Hz)": r.mean_device_frequency,
                               "largest |i* - i| (A)": r.tracking_error, "RMS ripple (A)": r.current_ripple,
                               "mean force (N)": float(np.mean(r.force)), "force ripple p-p (%)": 100 * r.force_ripple,
                               "back-EMF amplitude (V)": act.force_constant * abs(v.value)}).round(3).to_frame("value"))
        _guarded(out, body)

    for x in (U, di, L, I, v):
        x.observe(draw, names="value")
    draw()
    return w.VBox([w.HBox([w.VBox([U, di, L]), w.VBox([I, v])]), out])


def workbench_explorer() -> w.Widget:
    """The rig on the drum with the actuator as a generator: load resistance, drum frequency and amplitude."""
    from .road import drum_road
    from .workbench import generator_damping, phase_inductance_fea, simulate_rig
    from .workbench_plots import plot_rig
    from .converter import TwoPhaseActuator

    RL = _slider(0.39, 0.0, 3.0, 0.01, "load R_L (Ω)", ".2f")
    f = _slider(3.28, 0.5, 12.0, 0.02, "drum f (Hz)", ".2f")
    a = _slider(8.0, 0.5, 20.0, 0.5, "drum amplitude (mm)", ".1f")
    out = w.Output()
    act = TwoPhaseActuator.from_design()
    L = phase_inductance_fea()

    def draw(*_):
        def body():
            road = drum_road(f.value, a.value / 1e3)
            c = generator_damping(act.force_constant, act.resistance, RL.value)
            runs = {"generator": simulate_rig("generator", road, 3.0, load_resistance=RL.value, inductance=L),
                    f"passive damper {c:.0f} N·s/m": simulate_rig("passive", road, 3.0, damping=c),
                    "skyhook active": simulate_rig("skyhook", road, 3.0)}
            fig, axes = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
            plot_rig(runs, (2.0, 3.0), axes)
            plt.show()
            g = runs["generator"].steady(2.0)
            display(pd.Series({"equivalent damping (N·s/m)": c, "peak |a_s| (m/s²)": np.abs(g.a_s).max(),
                               "peak |F| (N)": np.abs(g.force).max(), "mean power in the resistors (W)": g.load_power.mean(),
                               "mean copper loss (W)": g.copper_power.mean()}).round(3).to_frame("generator"))
        _guarded(out, body)

    for x in (RL, f, a):
        x.observe(draw, names="value")
    draw()
    return w.VBox([w.HBox([RL, f, a], layout=w.Layout(flex_flow="row wrap")), out])


def ride_explorer() -> w.Widget:
    """An ISO 8608 road driven at a speed: comfort (a_w, ISO 2631-1 reaction), road holding and requirements."""
    from .comfort import comfort_reaction
    from .quarter_car import TABLE_I
    from .ride import ride_metrics, synthesize, _phasors
    from .road import ISO8608_CLASSES, iso8608_road

    cls = w.Dropdown(options=list(ISO8608_CLASSES)[:6], value="C", description="road class")
    v = _slider(60, 10, 150, 5, "speed (km/h)")
    C = _slider(3000, 0, 8000, 100, "C (N·s/m)")
    b = _slider(1000, 0, 5000, 50, "b_s (N·s/m)")
    out = w.Output()

    def draw(*_):
        def body():
            road = iso8608_road(cls.value, v.value / 3.6)
            rows = {}
            fig, ax = plt.subplots(figsize=(8, 3))
            for kind, p in (("passive", TABLE_I.with_(damping=b.value)),
                            ("electromagnetic", TABLE_I.with_(damping=b.value, skyhook_gain=C.value))):
                m = ride_metrics(p, kind, road)
                rows[kind] = {**m, "reaction": comfort_reaction(m["a_w"])}
                t, a = synthesize(road, _phasors(p, kind, road, ("a_s",))["a_s"])
                sel = t <= 10
                ax.plot(t[sel], a[sel], lw=0.6, label=kind)
            ax.set_xlabel("t (s)")
            ax.set_ylabel("body acceleration (m/s²)")
            ax.legend(fontsize=8)
            ax.grid(alpha=0.3)
            plt.show()
            display(pd.DataFrame(rows))
        _guarded(out, body)

    for x in (cls, v, C, b):
        x.observe(draw, names="value")
    draw()
    return w.VBox([w.HBox([w.VBox([cls, v]), w.VBox([C, b])]), out])
