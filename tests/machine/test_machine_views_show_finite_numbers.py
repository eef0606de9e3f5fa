"""The chapter-2 views driven to their extremes: a message instead of a traceback, a NaN or a silent
clamp; the demagnetization warning at high temperature; the precomputed explorers within budget."""

import math

import matplotlib.pyplot as plt
import pytest

from suspension.machine.sizing import prototype, size_actuator
from suspension.views import controls, machine_widgets
from suspension.views.controls import find_sliders
from suspension.views.machine_widgets import design_table, fea_explorer, render_fea, sizing_explorer

SHOWN = []


@pytest.fixture(autouse=True)
def capture(monkeypatch):
    """Outside a kernel an Output widget prints instead of storing: record what the views display."""
    SHOWN.clear()
    monkeypatch.setattr(controls, "display", SHOWN.append)
    monkeypatch.setattr(machine_widgets, "display", SHOWN.append)
    yield


def _text(widget) -> str:
    out = [x.to_string() if hasattr(x, "to_string") else str(getattr(x, "value", x)) for x in SHOWN]
    stack = [widget]
    while stack:
        x = stack.pop()
        if isinstance(getattr(x, "value", None), str):
            out.append(x.value)
        stack.extend(getattr(x, "children", ()))
    return "\n".join(out)


def test_design_table_has_no_nan():
    for d in (prototype(), size_actuator(coils=20), size_actuator(outer_diameter=0.07, force=3000)):
        t = design_table(d)
        assert not t.isin(["nan", "NaN"]).any().any() and "nan" not in t.to_string().lower()


@pytest.mark.parametrize("settings", [{"d3 (mm)": 70, "force (N)": 3000}, {"bus U (V)": 12, "force (N)": 3000},
                                      {"J peak (A/mm²)": 2, "d3 (mm)": 70}, {"magnet T (°C)": 150}])
def test_sizing_view_extremes_show_messages(settings):
    view = sizing_explorer()
    sliders = {s.description: s for s in find_sliders(view)}
    for k, v in settings.items():
        sliders[k].value = v
    text = _text(view)
    assert "Traceback" not in text and "nan" not in text.lower()
    assert "breaks" in text or "Invalid input" in text or "Meets" in text
    plt.close("all")


def test_fea_view_warns_of_demagnetization_when_hot():
    view = fea_explorer()
    sliders = {s.description: s for s in find_sliders(view)}
    sliders["magnet T (°C)"].value = 200
    text = _text(view)
    assert "Demagnetization" in text and "Traceback" not in text and "nan" not in text.lower()
    sliders["air gap (mm)"].value = 25     # a gap larger than the bore allows: a message, not a traceback
    sliders["d3 (mm)"].value = 70
    text = _text(view)
    assert "Traceback" not in text
    plt.close("all")


def test_fea_render_numbers_are_finite():
    fig, table, s = render_fea(3000.0, 20.0)
    plt.close(fig)
    assert "nan" not in table.lower() and math.isfinite(s.lorentz_force())


def test_fea_view_keeps_one_mesh_while_the_geometry_changes():
    """A reader sweeping d3 holds one pole-pitch mesh in the kernel (10–20 MB each), not one per setting."""
    from suspension.machine.fea import pitch

    view = fea_explorer()
    sliders = {s.description: s for s in find_sliders(view)}
    for d3 in (90, 110, 130):
        sliders["d3 (mm)"].value = d3
    assert pitch._pitch_mesh.cache_info().currsize == 1
    plt.close("all")
