"""The control chapter's views: every controller renders with finite numbers, the live explorer redraws
through every controller, road class and slider extreme without a traceback or a NaN, and the
precomputed explorer holds its stated grid within the page budget."""

import re

import ipywidgets as w
import matplotlib.pyplot as plt
import pytest

from suspension.system.control import CONTROLLERS
from suspension.views.controls import find_sliders


@pytest.mark.parametrize("name", CONTROLLERS)
def test_render_every_controller(name):
    from suspension.views.control_widgets import render_controller

    fig, table = render_controller(name, 72.0)
    try:
        lines = fig.axes[0].get_lines()
        assert len(lines) == (1 if name == "passive" else 2)
        assert all(l.get_ydata().size > 100 for l in lines)
    finally:
        plt.close(fig)
    assert not re.search(r"\b(nan|inf)\b", table.lower())
    assert name in table and "a_w (m/s²)" in table


def test_live_explorer_every_setting(monkeypatch):
    import suspension.views.control_widgets as cw
    import suspension.views.controls as sc

    shown, messages = [], []
    monkeypatch.setattr(cw, "display", lambda obj: shown.append(obj))
    monkeypatch.setattr(sc, "display", lambda obj: messages.append(obj))
    view = cw.control_explorer()
    drops = []
    todo = [view]
    while todo:
        x = todo.pop()
        if isinstance(x, w.Dropdown):
            drops.append(x)
        todo.extend(getattr(x, "children", ()))
    pick = next(d for d in drops if d.description == "controller")
    cls = next(d for d in drops if d.description == "road class")
    sliders = {s.description: s for s in find_sliders(view)}
    for name in pick.options:
        pick.value = name
        for road in ("A", "D"):
            cls.value = road
        for desc in ("speed (km/h)", "gain C (N·s/m)", "LQR tyre scale (N)"):
            s = sliders[desc]
            s.value = s.max
            s.value = s.min
    plt.close("all")
    tables = [x.value for x in shown if isinstance(x, w.HTML)]
    assert len(tables) > 20
    assert not messages, [m.value for m in messages]  # no setting of this view fails
    for t in tables:
        assert not re.search(r"\b(nan|inf)\b", t.lower()) and "Traceback" not in t
    assert any("no:" in t for t in tables)  # class D at speed breaks a limit, and the view says which


def test_relevant_slider_only():
    import suspension.views.control_widgets as cw

    view = cw.control_explorer()
    sliders = {s.description: s for s in find_sliders(view)}
    todo, pick = [view], None
    while todo:
        x = todo.pop()
        if isinstance(x, w.Dropdown) and x.description == "controller":
            pick = x
        todo.extend(getattr(x, "children", ()))
    pick.value = "lqr"
    plt.close("all")
    # the gain slider's Control (its parent VBox) is hidden for the LQR
    controls = []
    todo = [view]
    while todo:
        x = todo.pop()
        if hasattr(x, "slider"):
            controls.append(x)
        todo.extend(getattr(x, "children", ()))
    shown = {c.slider.description: c.layout.display for c in controls}
    assert shown["gain C (N·s/m)"] == "none" and shown["LQR tyre scale (N)"] == ""
    assert sliders["speed (km/h)"].max == 130


def test_static_explorer_grid_and_budget():
    from suspension.views.control_widgets import control_static
    from suspension.views.static import explorer_images, explorer_weight

    view = control_static()
    images = explorer_images(view)
    assert len(images) == len(CONTROLLERS) * 3
    assert explorer_weight(view) < 8e6
