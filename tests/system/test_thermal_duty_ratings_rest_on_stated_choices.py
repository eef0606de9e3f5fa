"""The prototype's continuous rating and the water design under the choices chapter 6 states: the emissivity and
the natural-convection correlation, the magnet temperature from the heat-conduction FEA, and the water jacket's
contact, coolant rise and cooler mass."""

import math

import pytest

from suspension.machine import design as dz
from suspension.machine import thermal_materials as mat
from suspension.machine.thermal import Cooling, steady_state
from suspension.system import thermal_duty as td


@pytest.fixture(scope="module")
def sensitivity():
    return {(r["correlation"], r["emissivity"]): r for r in td.rating_sensitivity("N35")}


def test_rating_falls_with_the_emissivity_and_with_the_laminar_correlation(sensitivity):
    """An independent review of chapter 6 found 468, 405 and 345 N at ε = 0.9, 0.5 and 0.2 and about 4 % less
    with the laminar form; the strut's Rayleigh number is in the laminar range."""
    for eps, expected in ((0.9, 468.0), (0.5, 405.0), (0.2, 345.0)):
        assert sensitivity[("all-range", eps)]["rating_N"] == pytest.approx(expected, rel=0.01)
    for eps in td.EMISSIVITIES:
        assert sensitivity[("laminar", eps)]["rating_N"] < sensitivity[("all-range", eps)]["rating_N"]
        assert sensitivity[("all-range", eps)]["rayleigh"] < mat.LAMINAR_RAYLEIGH
    assert -5.0 < sensitivity[("laminar", 0.9)]["change_pct"] < -3.0
    # radiation scales with ε (linearised grey body) at nearly the same surface temperature
    r9, r2 = sensitivity[("all-range", 0.9)], sensitivity[("all-range", 0.2)]
    assert r2["h_radiation"] / r9["h_radiation"] == pytest.approx(0.2 / 0.9, rel=0.05)
    with pytest.raises(ValueError, match="emissivities"):
        td.rating_sensitivity("N35", emissivities=(1.5,))


def test_fea_magnet_temperature_lowers_the_rating_to_the_magnet_limit():
    """The FEA reads the mover hotter than the network's lumped node (review: 81.6 °C against 80.0 °C at the
    468 N rating, about 459 N when rated with it); re-rated, the FEA's magnets sit at N35's 80 °C."""
    r = td.prototype_fea_rating("N35")
    assert r.network.magnet_temperature == pytest.approx(80.0, abs=0.05)
    assert r.fea_magnet == pytest.approx(81.6, abs=0.3)
    assert r.rated.force < r.network.force
    assert r.rated.force == pytest.approx(459.0, rel=0.01)
    assert r.fea_at_rated[0] == pytest.approx(r.rated.magnet_limit, abs=0.2)


@pytest.fixture(scope="module")
def water():
    return dz.load_study()["best"]["water"]


def test_water_defaults_are_the_ideal_jacket_of_the_stored_study(water):
    ideal = dz.reevaluate(water, cooling=Cooling("water"))
    assert ideal.winding_temperature == pytest.approx(water.winding_temperature, rel=1e-9)
    assert ideal.total_mass == pytest.approx(water.total_mass, rel=1e-12)


def test_contact_gap_coolant_rise_and_cooler_mass_act_as_stated(water):
    geo = dz.thermal_geometry(water)
    loss = water.copper_loss_20
    base = steady_state(geo, Cooling("water"), loss, 40.0, 20.0, water.iron_loss)
    hotter = [steady_state(geo, Cooling("water", contact_gap=g), loss, 40.0, 20.0, water.iron_loss).winding
              for g in td.CONTACT_GAPS]
    assert hotter[0] == base.winding and all(b > a + 3.0 for a, b in zip(hotter, hotter[1:]))
    # the coolant warms by Q/(ρ c V̇); the side exchanges with its mean, half that above the inlet
    flow = Cooling("water").channel_flow
    assert flow == pytest.approx(math.pi * 4.6e-3 ** 2 / 4 * 1.0)
    warm = steady_state(geo, Cooling("water", coolant_flow=flow), loss, 40.0, 20.0, water.iron_loss)
    rise = warm.heat_to_side / (mat.WATER_DENSITY * mat.WATER_HEAT * flow)
    assert warm.coefficients["sink"] - 50.0 == pytest.approx(rise / 2, rel=1e-4)
    assert warm.winding > base.winding + rise / 2 - 1.0
    # the pump and radiator mass is charged per kW of loss
    heavy = dz.reevaluate(water, cooling=Cooling("water", cooler_mass_per_kw=1.5))
    assert heavy.fixed_mass - water.fixed_mass == pytest.approx(1.5 * (water.copper_loss + water.iron_loss) / 1e3)
    with pytest.raises(ValueError, match="contact_gap"):
        Cooling("water", contact_gap=-1e-5)
    with pytest.raises(ValueError, match="coolant_flow"):
        Cooling("water", coolant_flow=0.0)


def test_water_sensitivity_rows(water):
    rows = td.water_sensitivity(water)
    assert rows[0]["within_limits"] and rows[0]["coolant_rise_K"] == 0.0
    assert not rows[-1]["within_limits"] and rows[-1]["total_mass_kg"] > rows[0]["total_mass_kg"]
    with pytest.raises(ValueError, match="water-cooled"):
        td.water_sensitivity(dz.load_study()["best"]["natural"])
