"""The corner chapter's views: the pure render function, the live explorer and the front figure."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from suspension.system.corner import Corner, evaluate_cached  # noqa: E402
from suspension.views.corner_plots import plot_front  # noqa: E402
from suspension.views.corner_widgets import corner_explorer, numbers_html, render_corner  # noqa: E402


def test_render_shows_the_corner_numbers():
    fig, html = render_corner("water", "skyhook", "C", 72.0)
    r = evaluate_cached(Corner(design="water", controller="skyhook"), "C", 72.0)
    assert f"{r.battery_power:.1f}" in html and f"{r.copper_loss:.1f}" in html and "nan" not in html.lower()
    assert len(fig.axes) == 2
    plt.close(fig)


def test_numbers_name_the_binding_limit_when_broken():
    r = evaluate_cached(Corner(design="prototype", controller="hinf"), "C", 72.0)
    assert not r.within_limits and f"no: {r.binding}" in numbers_html(r)


def test_live_explorer_builds_and_front_plots_every_corner():
    box = corner_explorer()
    assert box.children
    rows = [{"actuator_mass_kg": m, "energy_Wh_per_100km": e, "a_w": a, "within_limits": ok, "on_front": f}
            for m, e, a, ok, f in ((8.8, 170.0, 1.2, False, False), (23.3, -48.0, 1.2, True, True),
                                   (37.5, -76.0, 1.19, True, True))]
    ax = plot_front(rows)
    assert len(ax.collections) == 3
    plt.close(ax.figure)
