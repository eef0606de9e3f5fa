"""Bridge losses against hand calculations from the stated device data."""


import numpy as np
import pytest

from suspension.drive.losses import DEVICES, Device, bridge_loss, conduction_loss, switching_loss, voltage_drop

IGBT, MOS = DEVICES["igbt"], DEVICES["mosfet"]


def test_igbt_hand_calculation_at_30_A_5_kHz_50_V():
    # conduction: two IGBTs, each 0.9 V + 0.020 Ω × 30 A = 1.5 V -> 2 × 1.5 × 30 = 90 W
    assert conduction_loss(30.0, IGBT) == pytest.approx(90.0, rel=1e-12)
    # switching: 2 devices × 3.3 mJ × (50/400) × (30/50) × 5000 Hz = 2.475 W
    assert switching_loss(30.0, 5000.0, 50.0, IGBT) == pytest.approx(2.475, rel=1e-12)
    assert bridge_loss(30.0, 5000.0, 50.0, IGBT) == pytest.approx(92.475, rel=1e-12)
    assert voltage_drop(30.0, IGBT) == pytest.approx(3.0)


def test_mosfet_hand_calculation():
    # two channels: 2 × 6.3 mΩ × 30² = 11.34 W; switching 2 × 0.38 mJ × 50/65 × 30/75 × 5 kHz = 1.1692 W
    assert conduction_loss(-30.0, MOS) == pytest.approx(11.34, rel=1e-12)
    assert switching_loss(-30.0, 5000.0, 50.0, MOS) == pytest.approx(2 * 0.38e-3 * 50 / 65 * 30 / 75 * 5000, rel=1e-12)
    # reverse power still through the channel
    np.testing.assert_allclose(conduction_loss([-30.0], MOS, bridge_voltage=[50.0]), [11.34])


def test_mosfet_switching_energy_is_the_stated_half_v_i_t():
    assert MOS.e_sw == pytest.approx(0.5 * 65 * 75 * (67e-9 + 88e-9), rel=0.01)


def test_regenerating_current_goes_through_the_diodes():
    i = np.array([20.0, 20.0, -20.0, -20.0])
    u = np.array([50.0, -50.0, 50.0, -50.0])
    p = conduction_loss(i, IGBT, bridge_voltage=u)
    pt = 2 * (0.9 * 20 + 0.020 * 400)
    pdiode = 2 * (0.9 * 20 + 0.014 * 400)
    np.testing.assert_allclose(p, [pt, pdiode, pdiode, pt])


def test_loss_is_even_in_current_and_linear_in_frequency():
    i = np.linspace(-60, 60, 13)
    np.testing.assert_allclose(bridge_loss(i, 4000.0, 50.0, IGBT), bridge_loss(-i, 4000.0, 50.0, IGBT))
    p1 = switching_loss(i, 2000.0, 50.0, IGBT)
    np.testing.assert_allclose(switching_loss(i, 6000.0, 50.0, IGBT), 3 * p1)
    # array of frequencies
    f = np.full(i.size, 5000.0)
    np.testing.assert_allclose(bridge_loss(i, f, 50.0, IGBT), bridge_loss(i, 5000.0, 50.0, IGBT))


def test_mosfet_beats_igbt_at_50_V():
    i = np.linspace(1, 60, 20)
    assert np.all(bridge_loss(i, 5000.0, 50.0, MOS) < bridge_loss(i, 5000.0, 50.0, IGBT))


@pytest.mark.parametrize("call, name", [
    (lambda: bridge_loss(np.nan, 5000.0, 50.0, IGBT), "current"),
    (lambda: bridge_loss(1.0, -1.0, 50.0, IGBT), "switching_frequency"),
    (lambda: bridge_loss(1.0, 5000.0, 0.0, IGBT), "bus_voltage"),
    (lambda: bridge_loss(1.0, 5000.0, 200.0, MOS), "bus_voltage"),
    (lambda: bridge_loss(1.0, 5000.0, 50.0, "igbt"), "device"),
    (lambda: Device("x", "BJT", 600, 50, 1, 0.01, 1, 0.01, 1e-3, 400, 50), "kind"),
    (lambda: Device("x", "IGBT", 600, 50, -1, 0.01, 1, 0.01, 1e-3, 400, 50), "v0"),
    (lambda: Device("x", "IGBT", 600, 50, 1, 0.01, 1, 0.01, 1e-3, 0, 50), "v_ref"),
])
def test_bad_input(call, name):
    with pytest.raises(ValueError, match=name):
        call()
