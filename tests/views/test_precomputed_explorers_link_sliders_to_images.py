"""Precomputed explorers for the static site: the widget tree, the client-side links, the labels,
the page weight, and render errors shown as a message."""

import io
import re

import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np
import pytest
from ipywidgets.embed import embed_data
from PIL import Image as PILImage

from suspension.views import static, style
from suspension.views.static import Axis, explorer_images, explorer_weight, precomputed_explorer

CALLS = []


def render(C, b=1000.0):
    """A stand-in view: a resonance curve whose shape depends on both settings, and its peak."""
    CALLS.append((C, b))
    f = np.logspace(-1, 1.5, 400)
    zeta = (C + b) / 8000.0
    g = 1 / np.sqrt((1 - f**2) ** 2 + (2 * zeta * f) ** 2)
    fig, ax = style.figure()
    ax.loglog(f, g, **style.SUSPENSION_STYLE["electromagnetic"])
    ax.set_xlabel("f (Hz)")
    ax.set_ylabel("gain (1)")
    return fig, f"<table><tr><td>peak gain</td><td>{g.max():.3f}</td></tr></table>"


def _links():
    from ipywidgets.widgets.widget import _instances
    from ipywidgets.widgets.widget_link import Link

    return [m for m in list(_instances.values()) if isinstance(m, Link)]


def _stack(view):
    """The outer Stack (inside its box of class hb-stack). html-manager 1.0.15 cannot create the view of
    a Stack that carries a DOM class at selected_index 0, so the Stack itself must carry none."""
    holder = next(c for c in view.children if "hb-stack" in c._dom_classes)
    stack = holder.children[0]
    assert isinstance(stack, w.Stack) and stack._dom_classes == ()
    return stack


def test_axis_validation():
    a = Axis("C", "C (N·s/m)", [0, 1000, 3000], 3000, "{:.0f}")
    assert a.labels == ["0", "1000", "3000"] and a.default_index == 2
    with pytest.raises(ValueError, match="default"):
        Axis("C", "C (N·s/m)", [0, 1000], 3000)
    with pytest.raises(ValueError, match="name"):
        Axis("not a name", "x", [0, 1], 0)
    with pytest.raises(ValueError, match="equal labels"):
        Axis("C", "C", [0.11, 0.12], 0.11, "{:.1f}")
    with pytest.raises(ValueError, match="two grid points"):
        Axis("C", "C", [1], 1)


def test_one_axis_tree_links_labels_and_images():
    CALLS.clear()
    a = Axis("C", "C (N·s/m)", [0, 1000, 3000, 190000], 3000, "{:.0f}")
    view = precomputed_explorer(render, [a], note="Body mass held at paper Table I.")
    assert "hb-explorer" in view._dom_classes
    sliders = [x for x in view.children[1].children if isinstance(x, w.SelectionSlider)]
    assert len(sliders) == 1
    s = sliders[0]
    # the readout labels are the formatted values, in full (190000 is not "1900")
    assert list(s._options_labels) == ["0", "1000", "3000", "190000"]
    assert s.description == "C (N·s/m)" and s.index == 2
    stack = _stack(view)
    assert len(stack.children) == 4 and stack.selected_index == 2
    assert [c[0] for c in CALLS] == [0, 1000, 3000, 190000]
    # a client-side link from the slider's index to the stack's selected_index
    assert any(l.source == (s, "index") and l.target == (stack, "selected_index") for l in _links())
    # each child: the image of that setting and its numbers
    for child, C in zip(stack.children, a.values):
        img, numbers = child.children
        assert isinstance(img, w.Image) and img.format == "png"
        assert PILImage.open(io.BytesIO(img.value)).size == (700, 360)
        expected = render(C)[1]
        assert numbers.value == expected
    plt.close("all")
    # distinct settings give distinct images
    assert len(set(explorer_images(view))) == 4
    meta = view.children[0].value
    assert "hb-meta" in meta and f"{__name__.rsplit('.', 1)[-1]}:render" in meta and "190000" in meta
    note = view.children[-1].value
    assert "4 settings" in note and "C (N·s/m) ∈ {0, 1000, 3000, 190000}" in note
    assert "make app" in note and "launch buttons" in note and "paper Table I" in note


def test_two_axes_nested_stacks_linked_to_each_slider():
    a = Axis("C", "C (N·s/m)", [0, 3000, 6000], 3000, "{:.0f}")
    b = Axis("b", "b_s (N·s/m)", [0, 500, 1000, 1500], 1000, "{:.0f}")
    view = precomputed_explorer(render, [a, b])
    s1, s2 = view.children[1].children
    outer = _stack(view)
    assert len(outer.children) == 3 and outer.selected_index == 1
    links = _links()
    assert any(l.source == (s1, "index") and l.target == (outer, "selected_index") for l in links)
    for i, inner in enumerate(outer.children):
        assert isinstance(inner, w.Stack) and len(inner.children) == 4 and inner.selected_index == 2
        assert any(l.source == (s2, "index") and l.target == (inner, "selected_index") for l in links)
        for j, cell in enumerate(inner.children):
            assert cell.children[1].value == render(a.values[i], b.values[j])[1]
    plt.close("all")
    # the embedded state (what the page carries) holds every image and every link
    state = embed_data(views=[view])["manager_state"]["state"]
    images = []
    todo = [view]
    while todo:
        x = todo.pop()
        images += [x.model_id] if isinstance(x, w.Image) else []
        todo.extend(getattr(x, "children", ()))
    assert len(images) == 12 and all(state[i]["model_name"] == "ImageModel" for i in images)
    links = [m["state"] for m in state.values() if m["model_name"] == "LinkModel"]
    from_s1 = [l for l in links if l["source"][0] == f"IPY_MODEL_{s1.model_id}"]
    from_s2 = [l for l in links if l["source"][0] == f"IPY_MODEL_{s2.model_id}"]
    assert [l["target"] for l in from_s1] == [[f"IPY_MODEL_{outer.model_id}", "selected_index"]]
    assert sorted(l["target"][0] for l in from_s2) == sorted(f"IPY_MODEL_{x.model_id}" for x in outer.children)


def test_grid_and_axes_limits():
    a = Axis("C", "C", list(range(8)), 0)
    b = Axis("b", "b", list(range(8)), 0)
    with pytest.raises(ValueError, match="at most 60"):
        precomputed_explorer(render, [a, b])
    with pytest.raises(ValueError, match="1 to 2"):
        precomputed_explorer(render, [])
    with pytest.raises(ValueError, match="differ"):
        precomputed_explorer(render, [a, Axis("C", "C", [1, 2], 1)])


def test_render_error_is_a_message_at_that_setting():
    def sometimes(C):
        if C == 0:
            raise ValueError("skyhook_gain must be positive for this view, got 0\nsecond line")
        if C == 2:
            raise RuntimeError("Newton did not converge")
        return render(C)

    view = precomputed_explorer(sometimes, [Axis("C", "C (N·s/m)", [0, 1, 2], 1)])
    cells = _stack(view).children
    bad, good, solver = cells
    assert not any(isinstance(x, w.Image) for x in bad.children)
    msg = bad.children[0].value
    assert "C (N·s/m) = 0" in msg and "skyhook_gain must be positive" in msg and "second line" not in msg
    assert "Traceback" not in msg
    assert "Newton did not converge" in solver.children[0].value
    assert isinstance(good.children[0], w.Image)
    assert plt.get_fignums() == []  # every rendered figure was closed


@pytest.mark.slow  # page weight: renders every image of a full-size explorer
def test_page_weight_of_a_full_explorer():
    """60 precomputed line plots stay well inside a page's 8 MB budget, and palette PNGs are smaller."""
    a = Axis("C", "C (N·s/m)", list(np.linspace(0, 8000, 10)), 0.0, "{:.0f}")
    b = Axis("b", "b_s (N·s/m)", [0, 500, 1000, 1500, 2000, 2500], 1000, "{:.0f}")
    view = precomputed_explorer(render, [a, b])
    weight = explorer_weight(view)
    assert weight < 4e6, f"{weight / 1e6:.2f} MB for 60 images"
    fig, _ = render(3000)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=style.DPI)
    plt.close(fig)
    fig, _ = render(3000)
    assert len(static._png(fig)) < len(buf.getvalue())


def test_png_takes_pixels_and_gives_a_palette_png():
    import io as _io

    import numpy as _np
    from PIL import Image as _Image

    from suspension.views.static import _png

    pixels = _np.zeros((40, 60, 4), dtype=_np.uint8)
    pixels[..., 3] = 255
    pixels[10:20, :, 0] = 200
    img = _Image.open(_io.BytesIO(_png(pixels)))
    assert img.size == (60, 40) and img.mode == "P"
    rgb = _np.asarray(img.convert("RGB"))
    assert tuple(rgb[15, 30]) == (200, 0, 0) and tuple(rgb[5, 30]) == (0, 0, 0)


def test_mass_explorer_shows_the_invariant_gain_of_each_sprung_mass():
    """The invariant point's gain is k_t/m_s (closed form): the body explorer's numbers follow m_s."""
    from suspension import TABLE_I
    from suspension.views.vehicle_explorers import render_transmissibility

    for m_s in (200.0, 400.0):
        pixels, text = render_transmissibility(sprung_mass=m_s)
        assert pixels.ndim == 3 and pixels.shape[2] == 4
        assert f"= {TABLE_I.tyre_stiffness / m_s:.0f} s<sup>" in text


def test_grade_explorer_working_point_is_the_recoil_line_closed_form():
    """No current: B_m = B_r(T) P_c / (μ_r + P_c) on the straight recoil line, for any grade and temperature;
    flux and force scale with B_m from the N35, 20 °C design."""
    import re as _re

    from suspension.machine.magnets import grade
    from suspension.machine.sizing import table_v_design
    from suspension.views.magnet_widgets import render_grade

    d = table_v_design()
    pc = d.hm / (2 * d.air_gap)
    ref = grade("N35").remanence * pc / (grade("N35").recoil_permeability + pc)
    for name, T in (("N42SH", 100.0), ("Y30", 20.0), ("SmCo5", 140.0)):
        g = grade(name)
        expected = g.remanence_at(T) * pc / (g.recoil_permeability + pc)
        _, html = render_grade(name, T)
        cells = dict(_re.findall(r"<th[^>]*>(.*?)</th><td>(.*?)</td>", html))
        assert float(cells["working flux density B<sub>m</sub>, no current (T)"]) == pytest.approx(expected, abs=6e-4)
        assert float(cells["flux per magnet (mWb)"]) == pytest.approx(1e3 * d.flux_per_magnet * expected / ref, abs=6e-4)


def test_grade_explorer_refuses_a_temperature_outside_the_datasheet_range():
    from suspension.views.magnet_widgets import render_grade

    with pytest.raises(ValueError, match="temperature"):
        render_grade("N35", 400.0)


def test_ride_explorer_and_its_static_form_show_the_same_table():
    """One computation (ride_state) for the live view and the precomputed explorer."""
    from suspension.views import vehicle_explorers as vx
    from suspension.views.controls import find_sliders
    from suspension.views.vehicle_widgets import ride_explorer

    _, static_table = vx.render_ride("C", 70.0)
    view = ride_explorer()
    next(s for s in find_sliders(view) if s.description == "speed (km/h)").value = 70.0
    live_table = view.children[-1].value
    strip = lambda t: re.sub(r"\s+", " ", re.sub(r"<table[^>]*>", "<table>", t))  # noqa: E731
    assert strip(live_table) == strip(static_table)
