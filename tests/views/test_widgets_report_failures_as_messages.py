"""The widget views and their shared controls: built at defaults, redraw on change, any failure shown
as a one-line message, typed values outside a slider's range reported instead of clamped."""

import math

import ipywidgets as w
import pytest

from suspension import TABLE_I
from suspension.views.controls import Control, columns, find_sliders, guarded, slider
from suspension.views.vehicle_widgets import requirements_explorer, transmissibility_explorer


def test_explorers_build_and_redraw():
    for make in (requirements_explorer, transmissibility_explorer):
        view = make(TABLE_I)
        sliders = find_sliders(view)
        assert {"sprung mass mₛ (kg)", "spring kₛ (N/m)", "skyhook C (N·s/m)"} <= {s.description for s in sliders}
        s = next(s for s in sliders if s.description == "skyhook C (N·s/m)")
        s.value = 1500.0  # triggers a redraw through the package; must not raise


@pytest.mark.parametrize("exc, head", [(ValueError("sprung_mass must be positive, got 0"), "Invalid input:"),
                                       (RuntimeError("Newton did not converge in 50 iterations"), "(RuntimeError)"),
                                       (ZeroDivisionError("division by zero"), "(ZeroDivisionError)")])
def test_any_failure_is_one_line_message_not_traceback(monkeypatch, exc, head):
    import suspension.views.controls as sw

    shown = []
    monkeypatch.setattr(sw, "display", lambda obj: shown.append(obj))

    def bad():
        raise exc

    assert guarded(w.Output(), bad) is False  # nothing escapes
    assert len(shown) == 1 and isinstance(shown[0], w.HTML)
    msg = shown[0].value
    assert head in msg and str(exc).splitlines()[0] in msg
    assert "Traceback" not in msg and "\n" not in msg
    shown.clear()
    drew = []
    assert guarded(w.Output(), lambda: drew.append(1)) is True and drew == [1] and shown == []


def test_multiline_error_shows_first_line_only(monkeypatch):
    import suspension.views.controls as sw

    shown = []
    monkeypatch.setattr(sw, "display", lambda obj: shown.append(obj))

    def bad():
        raise RuntimeError("factor is exactly singular\n  at row 17\n  more detail")

    guarded(w.Output(), bad)
    assert "factor is exactly singular" in shown[0].value and "row 17" not in shown[0].value


def test_invalid_parameter_reaches_the_user_as_message(monkeypatch):
    """A slider pushed to an invalid value (a zero sprung mass) shows the ValueError's message, no traceback."""
    import suspension.views.controls as sw

    shown = []
    monkeypatch.setattr(sw, "display", lambda obj: shown.append(obj))
    view = requirements_explorer(TABLE_I)
    m = next(s for s in find_sliders(view) if s.description == "sprung mass mₛ (kg)")
    m.min = 0.0
    shown.clear()
    m.value = 0.0
    messages = [x.value for x in shown if isinstance(x, w.HTML)]
    assert len(messages) == 1 and "sprung_mass must be positive" in messages[0]


def test_slider_control_mirrors_and_types_values():
    c = slider(3000, 0, 8000, 50, "C (N·s/m)")
    assert isinstance(c, Control) and find_sliders(c) == [c.slider]
    assert c.slider.readout is False  # the clipped readout is replaced by the number box
    assert c.entry.value == 3000 and c.description == "C (N·s/m)" and (c.min, c.max) == (0, 8000)
    seen = []
    c.observe(lambda ch: seen.append(ch["new"]), names="value")
    c.slider.value = 3050.0           # a drag: the box follows and observers fire
    assert c.entry.value == 3050 and seen == [3050.0] and c.value == 3050.0
    c.entry.value = 4321.0            # a typed value inside the range is taken exactly
    assert c.slider.value == 4321.0 and seen[-1] == 4321.0 and c.message.value == ""
    c.value = 100.0                   # setting the control sets the slider
    assert c.slider.value == 100.0 and c.entry.value == 100


@pytest.mark.parametrize("typed", [9000.0, -1.0, 8000.5])
def test_typed_value_outside_range_is_reported_not_clamped(typed):
    c = slider(3000, 0, 8000, 50, "C (N·s/m)")
    seen = []
    c.observe(lambda ch: seen.append(ch["new"]), names="value")
    c.entry.value = typed
    assert c.slider.value == 3000 and seen == []          # the view did not move (no silent clamp)
    assert c.entry.value == 3000                          # the box shows what the view shows
    assert c.message.layout.display != "none"
    assert f"{typed:g}" in c.message.value and "0 to 8000" in c.message.value
    c.entry.value = 2000.0                                # a good value clears the message
    assert c.message.value == "" and c.message.layout.display == "none" and c.slider.value == 2000.0


def test_shown_value_is_rounded_to_the_format_not_float_noise():
    c = slider(0.3, -1.5, 1.5, 0.05, "speed v (m/s)", ".2f")
    c.slider.value = 0.1 + 0.2  # 0.30000000000000004
    assert c.entry.value == 0.3


@pytest.mark.parametrize("args", [(5, 0, 1, 0.1, "x"), (0.5, 1, 0, 0.1, "x"), (0.5, 0, 1, 0, "x"),
                                  (math.nan, 0, 1, 0.1, "x")])
def test_slider_rejects_bad_ranges(args):
    with pytest.raises(ValueError):
        slider(*args)


def test_columns_wrap_on_narrow_screens():
    a, b = slider(1, 0, 2, 1, "a"), slider(1, 0, 2, 1, "b")
    box = columns([a], [b], title=["left", "right"])
    assert box.layout.flex_flow == "row wrap"
    cols = [c for c in box.children if isinstance(c, w.VBox)]
    assert len(cols) == 2 and all(c.layout.flex.endswith("320px") for c in cols)
    assert find_sliders(box) and len(find_sliders(box)) == 2
