"""Vehicle views: live views draw through the persistent figure, tables carry units and no NaN/-0.0,
the precomputed explorers keep to their grid and page budget and show the package's numbers."""

import io
import re

import matplotlib
import numpy as np
import pytest
from PIL import Image

matplotlib.use("Agg")

from suspension import TABLE_I, paper, table_ii_road  # noqa: E402
from suspension.report.vehicle import requirements_rows  # noqa: E402
from suspension.vehicle.requirements import requirements_for  # noqa: E402
from suspension.views import quarter_car_plots as plots  # noqa: E402
from suspension.views import vehicle_explorers as vx  # noqa: E402
from suspension.views.controls import find_sliders  # noqa: E402
from suspension.views.vehicle_widgets import requirements_explorer, ride_explorer, transmissibility_explorer  # noqa: E402


def images(widget):
    todo, out = [widget], []
    while todo:
        x = todo.pop()
        if x.__class__.__name__ == "Image":
            out.append(x)
        todo.extend(getattr(x, "children", ()))
    return out


def not_blank(png: bytes) -> bool:
    a = np.asarray(Image.open(io.BytesIO(png)).convert("L"), dtype=float)
    return a.std() > 5 and a.shape[0] > 200


@pytest.mark.parametrize("make, label, value", [(transmissibility_explorer, "damping bₛ (N·s/m)", 2500.0),
                                                (requirements_explorer, "skyhook C (N·s/m)", 1500.0),
                                                (ride_explorer, "speed (km/h)", 100.0)])
def test_live_views_draw_and_redraw(make, label, value):
    view = make()
    img = images(view)[0]
    first = bytes(img.value)
    assert not_blank(first)
    s = next(x for x in find_sliders(view) if x.description == label)
    s.value = value
    assert bytes(img.value) != first and not_blank(bytes(img.value))


def test_transmissibility_view_keeps_its_background():
    from suspension.views.vehicle_widgets import TransmissibilityView

    v = TransmissibilityView()
    v.update(TABLE_I)
    n = v.blit.redraws
    for b in (250.0, 2000.0, 4000.0):
        v.update(TABLE_I.with_(damping=b))
    assert v.blit.redraws == n   # only the curves were drawn again


def text_of(frame) -> str:
    return frame.to_string()


@pytest.mark.parametrize("frame", [
    lambda: plots.requirements_frame(requirements_for(table_ii_road()), paper.TABLE_II),
    lambda: plots.windows_frame(table_ii_road(), paper.TABLE_II),
    lambda: plots.comparison_frame(requirements_rows()),
    lambda: plots.envelope_frame(),
    lambda: plots.modes_frame(),
])
def test_tables_are_readable(frame):
    text = text_of(frame())
    assert "NaN" not in text and "nan" not in text and "-0.0 " not in text and "None" not in text
    assert not re.search(r"\b[a-z]+_[a-z_]+_[A-Za-z]\b", text)   # no snake_case such as rms_force_drive_N
    assert "(" in text and ")" in text                            # units in the headers


def test_comparison_frame_shows_basis():
    text = plots.comparison_frame(requirements_rows()).to_string()
    assert "fitted" in text and "predicted" in text


def test_explorer_renders_show_the_package_numbers():
    fig, html = vx.render_requirements(C=3000.0, amplitude_mm=25.4)
    req = requirements_for(table_ii_road())
    assert f"{req.rms_force:.3f}".rstrip("0") in html or f"{round(req.rms_force, 3)}" in html
    fig, html = vx.render_transmissibility(C=0.0, b_s=1000.0)
    assert "9.03 Hz" in html and "655" in html
    fig, html = vx.render_ride(road_class="D", speed_kmh=130.0)
    assert "linear model invalid" in html


def test_explorer_grids_fit_the_budget():
    from suspension.views.static import MAX_IMAGES

    for grids in ((vx.AMPLITUDE_GRID_MM, vx.C_GRID), ((0, 1500, 3000, 6000), vx.B_GRID), (vx.CLASS_GRID, vx.SPEED_GRID_KMH)):
        assert np.prod([len(g) for g in grids]) <= MAX_IMAGES
    assert 3000.0 in vx.C_GRID and 25.4 in vx.AMPLITUDE_GRID_MM and 1000.0 in vx.B_GRID


def test_ride_static_builds_within_budget():
    from suspension.views.static import explorer_images, explorer_weight

    w = vx.ride_static()
    imgs = explorer_images(w)
    assert len(imgs) == len(vx.CLASS_GRID) * len(vx.SPEED_GRID_KMH)
    assert all(not_blank(b) for b in imgs[:3])
    assert explorer_weight(w) < 8e6


@pytest.mark.parametrize("make", [transmissibility_explorer, requirements_explorer, ride_explorer])
def test_every_slider_at_both_ends_gives_numbers_or_a_message(make, monkeypatch):
    """Each control driven to its minimum and maximum: the view shows a finite picture and table, or a
    one-line message — never a traceback, a NaN or a silently clamped value."""
    import suspension.views.controls as sw

    shown = []
    monkeypatch.setattr(sw, "display", lambda obj: shown.append(obj))
    view = make()
    img = images(view)[0]
    tables = [x for x in view.children if x.__class__.__name__ == "HTML"]
    for s in find_sliders(view):
        start = s.value
        for v in (s.min, s.max):
            shown.clear()
            s.value = v
            assert s.value == v                      # not clamped
            msgs = [x.value for x in shown if hasattr(x, "value")]
            assert all("Traceback" not in m for m in msgs)
            if not msgs:
                assert not_blank(bytes(img.value))
                for t in tables:
                    assert "nan" not in t.value.lower() and ">-0.0<" not in t.value
        s.value = start
