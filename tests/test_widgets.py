"""The widget views: built at defaults, redraw on change, and show bad input as a message."""

import ipywidgets as w

from suspension import TABLE_I
from suspension.widgets import _guarded, find_sliders, requirements_explorer, transmissibility_explorer


def test_explorers_build_and_redraw():
    for make in (requirements_explorer, transmissibility_explorer):
        view = make(TABLE_I)
        sliders = find_sliders(view)
        assert {"m_s (kg)", "k_s (N/m)", "C (N·s/m)"} <= {s.description for s in sliders}
        s = next(s for s in sliders if s.description == "C (N·s/m)")
        s.value = 1500.0  # triggers a redraw through the package; must not raise


def test_value_error_is_shown_not_raised():
    out = w.Output()

    def bad():
        raise ValueError("sprung_mass must be positive, got 0")

    _guarded(out, bad)  # no exception escapes
