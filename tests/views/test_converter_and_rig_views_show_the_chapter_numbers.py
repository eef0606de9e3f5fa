"""Views of the converter and experiments chapters: deterministic schematic, bounded redraws with a message
instead of a traceback, and a static explorer whose numbers are the chapter table's."""

import re

import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np
import pytest

from suspension.drive.converter import HysteresisBridge, TwoPhaseActuator, simulate_drive
from suspension.report.rig import rig_summary
from suspension.rig.workbench import drum_comparison
from suspension.views.controls import find_sliders
from suspension.views.diagrams import converter_schematic
from suspension.views.drive_widgets import drive_explorer, render_drive
from suspension.views.rig_widgets import SETTLE, render_workbench


def test_schematic_svg_is_identical_twice_and_has_no_address():
    a, b = converter_schematic(), converter_schematic()
    assert a._repr_svg_() == b._repr_svg_()
    assert a._repr_svg_().lstrip().startswith("<svg")
    assert not re.search(r"0x[0-9a-f]{6,}", repr(a) + a._repr_svg_())
    assert "<dc:date>" not in a._repr_svg_()


def test_drive_view_refuses_a_2_MHz_setting_quickly_with_a_reason():
    with pytest.raises(ValueError, match="kHz"):
        render_drive(band=0.05, speed=0.3, supply_voltage=200.0, inductance_mH=0.5)


def test_live_drive_view_shows_a_message_not_a_traceback(monkeypatch):
    import suspension.views.controls as sw
    import suspension.views.drive_widgets as dw

    shown = []
    monkeypatch.setattr(sw, "display", lambda obj: shown.append(obj))
    monkeypatch.setattr(dw, "display", lambda obj: shown.append(obj))
    view = drive_explorer()
    sliders = {s.description: s for s in find_sliders(view)}
    sliders["inductance L (mH)"].value = 0.5
    sliders["band Δi (A)"].value = 0.05
    shown.clear()
    sliders["supply U (V)"].value = 200.0  # U/(4ΔiL) = 2 MHz
    messages = [x.value for x in shown if isinstance(x, w.HTML)]
    assert len(messages) == 1 and "Invalid input" in messages[0] and "2000 kHz" in messages[0]
    assert "Traceback" not in messages[0]
    plt.close("all")


def test_mean_bridge_voltage_is_what_the_phase_needs():
    """Averaged over each switching period the bridge delivers e + R i* + L di*/dt (0.3 m/s, 500 N)."""
    act = TwoPhaseActuator.from_design()
    r = simulate_drive(act, HysteresisBridge(), force_reference=500.0, speed=0.3, duration=0.02)
    tm, um = r.mean_voltage(0)
    I, wv = 500.0 / act.force_constant, np.pi * 0.3 / act.pole_pitch
    th = np.pi / 2 + wv * tm
    need = act.force_constant * 0.3 * np.sin(th) + act.resistance * I * np.sin(th) + act.inductance * I * wv * np.cos(th)
    np.testing.assert_allclose(um, need, atol=0.01)
    # the duty cycle is not a solid block: it moves with the phase's need
    assert np.ptp(um) > 1.0


def test_workbench_explorer_numbers_are_the_chapter_table():
    fig, html = render_workbench(0.39, 3.28, 8.0)
    plt.close(fig)
    table = rig_summary(drum_comparison(0.39, 3.28, 0.008, 4.0), SETTLE).round(2)
    assert html == table.to_html(classes="hb-numbers", border=0, na_rep="—")
    assert "nan" not in html.lower()
