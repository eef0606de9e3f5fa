"""The corner as a whole: energy balance, the road-power invariant for any car, the thermal fixed point,
the static sag against closed forms and the limits."""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from suspension.machine.design import ARMATURE_FLUX_DENSITY, thermal_geometry
from suspension.machine.magnets import grade
from suspension.machine.sizing import LAMINATION_DENSITY
from suspension.machine.thermal import iron_loss_bound, steady_state
from suspension.system.control import road_power
from suspension.system.control_lqr import LQRWeights, levelled_lqr, lqr
from suspension.system.corner import Corner, evaluate
from suspension.system.corner_actuator import actuator, per_turn_resistance
from suspension.system.corner_static import GRAVITY, static_sag
from suspension.vehicle.quarter_car import TABLE_I, QuarterCar
from suspension.vehicle.road import ISO8608_CLASSES, ISO8608_N0, iso8608_road

STATIC_LAWS = ("passive", "skyhook", "groundhook", "hybrid", "lqr")


def closed_form_road_power(car, road_class, speed_kmh):
    """π² k_t G_d(n0) n0² V: the mean power a white-velocity road (ISO 8608, w = 2) feeds any quarter car."""
    return math.pi ** 2 * car.tyre_stiffness * ISO8608_CLASSES[road_class] * ISO8608_N0 ** 2 * speed_kmh / 3.6


@pytest.mark.parametrize("design", ["prototype", "water"])
@pytest.mark.parametrize("name", ["passive", "skyhook", "lqr"])
def test_battery_is_mechanical_plus_copper_plus_drive(design, name):
    r = evaluate(Corner(design=design, controller=name), "C", 72)
    parts = r.mechanical_power + r.copper_loss + r.drive_loss
    assert r.battery_power == pytest.approx(parts, rel=0.01, abs=0.01)
    assert r.copper_loss == pytest.approx(r.resistance * (r.force_rms / r.force_constant) ** 2, rel=1e-3)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(ms=st.floats(150, 600), mu=st.floats(25, 80), ks=st.floats(1.2e4, 4e4), kt=st.floats(1.2e5, 3e5),
       b=st.floats(500, 3000), damper=st.sampled_from([0.0, 400.0]), name=st.sampled_from(STATIC_LAWS),
       road=st.sampled_from([("B", 50.0), ("C", 72.0), ("D", 100.0)]))
@example(ms=218.0, mu=25.0, ks=1.2e4, kt=1.2e5, b=500.0, damper=0.0, name="lqr", road=("C", 72.0))  # slycot: "poor scaling"
@example(ms=547.0, mu=40.0, ks=25258.0, kt=1.2e5, b=500.0, damper=0.0, name="lqr", road=("B", 50.0))  # levelling
def test_suspension_absorbs_the_road_power_for_any_car(ms, mu, ks, kt, b, damper, name, road):
    """Whatever the car, the law and a parallel damper, the actuator and damper absorb π² k_t G_d(n0) n0² V.

    The closed form holds for a white road velocity of infinite band, resolved finely enough. The road here
    spans 0.011–10 cycles/m (the standard's 2.83 leaves a light wheel on a stiff tyre, hop near 17 Hz, up to
    4.5 % of its power above the band at 50 km/h) with lines Δf = 0.02 Hz apart (the book's 400 lines leave a
    lightly damped body mode, ζ ≈ 0.06, a few lines across its peak and miss up to 6 %). What is left is
    below 0.2 % over the cars drawn: hence 0.5 %."""
    car = QuarterCar(sprung_mass=ms, unsprung_mass=mu, spring_stiffness=ks, tyre_stiffness=kt, damping=b)
    road_class, speed_kmh = road
    v = speed_kmh / 3.6
    wide = iso8608_road(road_class, v, n_min=0.011, n_max=10.0, count=math.ceil(10.0 * v / 0.02))
    try:
        r = evaluate(Corner(car=car, design="forced-air", controller=name, damper=damper), wide, speed_kmh)
    except ValueError as e:     # a law that levelling or stability refuses on this car is not a counterexample
        assert "unstable" in str(e) or "travel weight" in str(e)
        return
    assert r.suspension_absorbed == pytest.approx(closed_form_road_power(car, *road), rel=0.005)
    assert road_power(road_class, speed_kmh, car) == pytest.approx(closed_form_road_power(car, *road), rel=1e-9)


def test_table_i_road_power_is_96_W_on_class_c_at_72():
    r = evaluate(Corner(controller="skyhook"), "C", 72)
    assert r.suspension_absorbed == pytest.approx(96.01, abs=0.05)
    assert r.mechanical_power == pytest.approx(-r.suspension_absorbed)


def test_temperatures_are_the_fixed_point_of_the_duty():
    """The thermal network fed the copper loss of the reported force constant and RMS force gives back the
    reported temperatures and loss, and the force constant follows the magnets' remanence at their temperature."""
    c = Corner(design="water", controller="skyhook")
    r = evaluate(c, "C", 72)
    a = c.actuator
    d = a.design
    p20 = a.resistance(20.0) * (r.force_rms / r.force_constant) ** 2
    arm = math.pi * (d.armature_radius ** 2 - d.bore_radius ** 2) * d.coils * d.pitch / 2 * LAMINATION_DENSITY
    st = steady_state(thermal_geometry(d), d.cooling, p20, c.ambient, 20.0,
                      iron_loss_bound(arm, r.velocity_rms, d.pitch, ARMATURE_FLUX_DENSITY))
    assert st.winding == pytest.approx(r.winding_temperature, abs=0.15)
    assert st.magnet == pytest.approx(r.magnet_temperature, abs=0.15)
    assert st.copper_loss == pytest.approx(r.copper_loss, rel=0.005)
    g = grade(d.magnet)
    k_rated = a.turns * d.poles * d.force_per_ampere_turn
    assert r.force_constant / k_rated == pytest.approx(
        g.remanence_at(r.magnet_temperature) / g.remanence_at(d.magnet_temperature), rel=0.003)
    assert r.iterations >= 2


def test_winding_meets_the_bus_at_rated_force_and_speed():
    """K_Φ·1.2 m/s + R·(1000 N/K_Φ) ≤ 50 V at the rated winding temperature, and one more turn would not."""
    a = actuator("water")
    d = a.design
    k1 = d.poles * d.force_per_ampere_turn
    volts = lambda n: n * (k1 * 1.2 + per_turn_resistance(d, d.winding_temperature) * d.force / k1)  # noqa: E731
    assert volts(a.turns) <= 50.0 < volts(a.turns + 1)
    # the small winding of the light design reaches the bus with a lower force constant than the prototype's
    p = actuator("prototype")
    assert a.turns * k1 < p.turns * p.design.poles * p.design.force_per_ampere_turn


def test_light_design_pays_in_copper():
    proto = evaluate(Corner(design="prototype", controller="skyhook"), "C", 72)
    water = evaluate(Corner(design="water", controller="skyhook"), "C", 72)
    assert water.copper_loss > 2.5 * proto.copper_loss
    assert water.battery_power > 0 > proto.battery_power


def test_low_bus_makes_the_voltage_bind():
    r = evaluate(Corner(design="natural", controller="skyhook", bus_voltage=24.0), "D", 100)
    assert r.voltage_ratio > 1 and not r.within_limits and r.utilisation["bus voltage"] > 1


def test_within_limits_is_every_utilisation_at_most_one():
    r = evaluate(Corner(design="forced-air", controller="skyhook"), "C", 72)
    assert r.within_limits == (max(r.utilisation.values()) <= 1)
    assert r.binding == max(r.utilisation, key=r.utilisation.get)


# ------------------------------------------------------------------ static sag


@pytest.mark.parametrize("payload", [0.0, 50.0, 100.0, 250.0])
def test_passive_sag_is_weight_over_spring(payload):
    from suspension.system.control_laws import passive, skyhook

    for law in (passive(), skyhook()):
        assert static_sag(TABLE_I, law, payload) == pytest.approx(payload * GRAVITY / TABLE_I.spring_stiffness)


def test_lqr_sag_against_its_gains_closed_form():
    """F = -K1 (z_s - z_u) - K2 (z_u - z_r): -(k_s + K1) δ - K2 z_u = W with z_u = -W/k_t."""
    ctrl = lqr(TABLE_I, LQRWeights())
    K1, K2 = ctrl.info["design"].K[0, :2]
    W = 100 * GRAVITY
    zu = -W / TABLE_I.tyre_stiffness
    delta = -(W + K2 * zu) / (TABLE_I.spring_stiffness + K1)
    assert static_sag(TABLE_I, ctrl) == pytest.approx(-delta, rel=1e-9)
    assert -delta == pytest.approx(0.230, abs=0.002)   # the review's 230 mm


@pytest.mark.parametrize("stroke", [0.16, 0.18])
def test_levelled_lqr_keeps_sag_within_half_the_stroke(stroke):
    ctrl = levelled_lqr(TABLE_I, max_sag=stroke / 2)
    assert static_sag(TABLE_I, ctrl) <= stroke / 2 + 1e-6
    assert static_sag(TABLE_I, ctrl) >= 0.98 * stroke / 2      # the least travel weight that does it


def test_levelling_a_heavy_softly_sprung_car_needs_no_extreme_weight():
    """A 547 kg body on a 25 kN/m spring needs about twice the default travel weight to keep 100 kg within
    90 mm; the factor is bracketed by decades from 1, so no Riccati equation is solved at 10⁸ times the weight
    (where this car's has no accurate solution: a relative residual of 1.5 %)."""
    car = QuarterCar(sprung_mass=547.0, unsprung_mass=40.0, spring_stiffness=25258.0, tyre_stiffness=1.2e5,
                     damping=500.0)
    ctrl = levelled_lqr(car, max_sag=0.09)
    assert 0.98 * 0.09 <= static_sag(car, ctrl) <= 0.09 + 1e-6
    assert 1 < ctrl.info["design"].weights.travel / LQRWeights().travel < 10


def test_corner_lqr_is_levelled_for_its_actuator():
    r = evaluate(Corner(design="natural", controller="lqr"), "C", 72)
    assert r.static_sag <= actuator("natural").stroke / 2 + 1e-6 and r.utilisation["sag"] <= 1 + 1e-6


@pytest.mark.parametrize("kwargs, word", [
    ({"design": "steel"}, "design"), ({"controller": "pid"}, "controller"), ({"device": "triac"}, "device"),
    ({"bus_voltage": -5}, "bus_voltage"), ({"cooling": "oil"}, "cooling"), ({"damper": -1.0}, "damper"),
    ({"ambient": 300.0}, "ambient"), ({"car": "Table I"}, "car"),
])
def test_bad_corner_raises_value_error_naming_it(kwargs, word):
    with pytest.raises(ValueError, match=word):
        Corner(**kwargs)


def test_bad_road_and_speed_raise_before_work():
    with pytest.raises(ValueError, match="road"):
        evaluate(Corner(), "Z", 72)
    with pytest.raises(ValueError, match="speed_kmh"):
        evaluate(Corner(), "C", np.inf)
