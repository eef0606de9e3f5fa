"""The phone image of the chapters' widest figures (a legend in several columns, a long panel title)
is at most 4.4 in wide, so that text drawn at 10.5 pt measures at least 9 CSS px in a 360 px column,
and drawing it leaves the desktop image byte for byte as it was."""

import io

import matplotlib.pyplot as plt
import numpy as np
import pytest
from PIL import Image

from suspension.views import style

COLUMN_PX = 360  # the book's text column on a 390 px phone


def _transmissibility():
    from suspension import TABLE_I
    from suspension.views.quarter_car_plots import plot_transmissibility
    return plot_transmissibility(TABLE_I)


def _run_from_rest():
    from suspension import paper_run, table_iii_road
    from suspension.views.quarter_car_plots import plot_run
    return plot_run(paper_run(table_iii_road(2), "start-up"), title="1.2 Hz / 35 mm + 9 Hz / 1.5 mm, from rest")


def _invariant_point():
    from suspension import TABLE_I
    from suspension.views.quarter_car_plots import plot_invariant_point
    return plot_invariant_point(TABLE_I)


def _sizing_explorer():
    from suspension.views.machine_widgets import render_sizing
    return render_sizing(110, 1000)[0]


def _measurement():
    from suspension.rig.workbench import EXAMPLE_FILE, read_measurement
    from suspension.views.workbench_plots import plot_measurement
    return plot_measurement(read_measurement(EXAMPLE_FILE))


def _rig_traces():
    """Chapter 4's Figs 18-19 layout (a three-column legend below the axes), on short synthetic traces."""
    from types import SimpleNamespace

    from suspension.views.workbench_plots import plot_rig
    t = np.linspace(3.0, 4.0, 200)
    runs = {name: SimpleNamespace(t=t, a_s=np.sin(20 * t + k), force=300 * np.cos(20 * t + k))
            for k, name in enumerate(("generator (0.39 Ω per phase)", "passive damper 1363 N·s/m", "skyhook active"))}
    return plot_rig(runs, (3.0, 4.0))


def _boundaries():
    from suspension.vehicle.ride import table_iii_exposures
    from suspension.views.comfort_plots import plot_boundaries
    return plot_boundaries({f"paper Table III case {c}": acc for c, (acc, _) in table_iii_exposures().items()})


def _corner():
    from suspension.views.corner_widgets import render_corner
    return render_corner()[0]


def _network():
    from suspension.views.thermal_plots import plot_network
    return plot_network()


FIGURES = {"ch1 transmissibility": _transmissibility, "ch1 run from rest": _run_from_rest,
           "ch1 invariant point": _invariant_point, "ch2 sizing explorer": _sizing_explorer,
           "ch4 measurement": _measurement, "ch4 rig traces": _rig_traces, "ch5 boundaries": _boundaries,
           "ch6 network": _network, "ch8 corner explorer": lambda: _corner()}


def _figure(drawn):
    first = drawn.flat[0] if isinstance(drawn, np.ndarray) else drawn
    return first if hasattr(first, "savefig") else first.figure


def _texts(fig) -> list[str]:
    """The titles, axis labels and legend entries of ``fig`` (not its tick labels, set at each draw)."""
    out = [fig.get_suptitle()]
    for ax in fig.get_axes():
        out += [ax.get_title(loc) for loc in ("left", "center", "right")] + [ax.get_xlabel(), ax.get_ylabel()]
    for leg in [ax.get_legend() for ax in fig.get_axes()] + list(fig.legends):
        out += [t.get_text() for t in leg.get_texts()] if leg is not None else []
    return out


@pytest.mark.parametrize("name", sorted(FIGURES))
def test_phone_image_fits_a_phone_column_and_keeps_the_figure_texts(name):
    fig = _figure(FIGURES[name]())
    assert style.needs_phone_image(fig)
    texts = _texts(fig)
    legends = [ax.get_legend() for ax in fig.get_axes()] + list(fig.legends)
    phone = Image.open(io.BytesIO(style.png_bytes(fig, style.PHONE_WIDTH)))
    assert phone.width <= style.PHONE_MAX_WIDTH * style.DPI
    assert phone.height > 0.5 * phone.width
    # the smallest text these figures draw (9 pt legends) measures at least 9 CSS px as shown
    assert 9 / 72 * style.DPI * min(1.0, COLUMN_PX / phone.width) >= 9
    assert _texts(fig) == texts
    assert [ax.get_legend() for ax in fig.get_axes()] + list(fig.legends) == legends
    plt.close("all")


DESKTOP_CHECKED = ("ch1 run from rest", "ch4 rig traces", "ch6 network", "ch8 corner explorer")
"""One figure per way :func:`style.png_bytes` lays out a phone image — a row of panels restacked with a
wrapped title, a legend below its axes laid out in one column, a figure's own phone layout, and a figure of
fixed margins laid out for the phone; a figure legend below a row of panels is
:func:`test_phone_image_stacks_legends_in_one_column_and_wraps_long_titles`'s."""


@pytest.mark.parametrize("name", DESKTOP_CHECKED)
def test_drawing_the_phone_image_leaves_the_desktop_image(name):
    # a constrained layout starts from the axes' last positions, so a figure may move by a pixel from one
    # draw to the next: the figure drawn for the desktop, for a phone and for the desktop again is
    # compared with its twin drawn twice for the desktop
    fig, twin = _figure(FIGURES[name]()), _figure(FIGURES[name]())
    style.png_bytes(fig)
    style.png_bytes(twin)
    style.png_bytes(fig, style.PHONE_WIDTH)
    assert style.png_bytes(fig) == style.png_bytes(twin)
    plt.close("all")


def test_phone_image_stacks_legends_in_one_column_and_wraps_long_titles():
    fig, axes = style.figure(1, 2, size="row2")
    for k, ax in enumerate(axes):
        for j in range(4):
            ax.plot([0, 1], [j, j + k], label=f"a curve with a long label number {j}")
        ax.set_title("a panel title much longer than a phone's column is wide, with $z_s - z_u$ in it")
    axes[0].legend(ncols=2, loc="upper center", bbox_to_anchor=(0.5, -0.2))
    fig.legend(*axes[1].get_legend_handles_labels(), ncols=4, loc="outside lower center")
    fig.suptitle("a figure title that is also far wider than four inches at thirteen points")
    before = [ax.get_title() for ax in axes] + [fig.get_suptitle()]
    desktop = style.png_bytes(fig)
    assert style.png_bytes(fig) == desktop  # this layout is the same from draw to draw
    phone = Image.open(io.BytesIO(style.png_bytes(fig, style.PHONE_WIDTH)))
    assert phone.width <= (style.PHONE_WIDTH + 0.2) * style.DPI
    assert [ax.get_title() for ax in axes] + [fig.get_suptitle()] == before
    assert style.png_bytes(fig) == desktop
    assert style._wrap("a $z_s - z_u$ b c", 4) == "a\n$z_s - z_u$\nb c"
    plt.close("all")


@pytest.mark.parametrize("render", ["grade", "ride"])
def test_blitted_explorer_gets_a_phone_image_and_keeps_its_desktop_pixels(render, monkeypatch):
    """Chapters 2 and 5's precomputed explorers store a blitted view's pixels: in the book's build the
    view draws the same state again at phone width, and its next desktop image is unchanged."""
    from suspension.report.tables import BOOK_OUTPUTS
    from suspension.views import static
    from suspension.views.magnet_widgets import render_grade
    from suspension.views.vehicle_explorers import render_ride

    draw = {"grade": render_grade, "ride": render_ride}[render]
    monkeypatch.setenv(BOOK_OUTPUTS, "1")
    pixels = draw()[0]
    assert pixels.shape[1] > style.PHONE_MAX_WIDTH * style.DPI
    png, width = static._phone_png(pixels)
    assert width == Image.open(io.BytesIO(png)).width <= style.PHONE_MAX_WIDTH * style.DPI
    assert 9 / 72 * style.DPI * min(1.0, COLUMN_PX / width) >= 9
    assert np.array_equal(draw()[0], pixels)
    monkeypatch.setenv(BOOK_OUTPUTS, "0")
    assert static._phone_png(pixels) is None


def _overlaps(fig) -> list[tuple[str, str]]:
    """Pairs of texts of ``fig`` (its axes' texts and annotations, without their arrows) whose drawn
    boxes overlap."""
    from matplotlib.text import Text

    renderer = fig.canvas.get_renderer()
    fig.draw_without_rendering()
    texts = [t for ax in fig.get_axes() for t in ax.texts if t.get_visible() and t.get_text()]
    boxes = [Text.get_window_extent(t, renderer) for t in texts]
    return [(texts[i].get_text(), texts[j].get_text()) for i in range(len(texts)) for j in range(i + 1, len(texts))
            if boxes[i].overlaps(boxes[j])]


def test_network_schematic_on_a_phone_is_a_column_whose_labels_stay_apart():
    """Chapter 6's thermal network drawn as its row only narrower would put its labels on each other; the
    phone image is the same network drawn as a column, in which no two labels overlap."""
    from suspension.views.thermal_plots import _network_phone, plot_network

    row = plot_network().figure
    row.set_size_inches(style.PHONE_WIDTH, row.get_figheight())
    assert _overlaps(row), "positive control: the row at phone width has overlapping labels"
    column = _network_phone(style.PHONE_WIDTH)
    assert _overlaps(column) == []
    same = lambda ax: {" ".join(t.get_text().split()) for t in ax.texts}  # noqa: E731  (the same labels)
    assert same(column.axes[0]) == same(plot_network())
    phone = Image.open(io.BytesIO(style.png_bytes(plot_network().figure, style.PHONE_WIDTH)))
    assert phone.width <= style.PHONE_MAX_WIDTH * style.DPI
    plt.close("all")


def test_crowded_log_tick_labels_are_thinned_on_the_phone_image_only():
    """Chapter 1's invariant-point figure at phone width: its log frequency axis labels 3, 4 and 6 Hz on
    top of each other; the phone image labels fewer minor ticks (at least three labels stay), and the
    desktop figure keeps its own."""
    fig = _figure(_invariant_point())
    ax = fig.get_axes()[0]
    before = ax.xaxis.get_minor_formatter()
    fig.set_size_inches(style.PHONE_WIDTH, fig.get_figheight())
    renderer = fig.canvas.get_renderer()
    fig.draw_without_rendering()
    assert style._labels_collide(ax.xaxis, renderer), "positive control: the labels collide at phone width"
    changed = style._thin_log_ticks(fig, renderer)
    shown = [t.get_text() for t in ax.xaxis.get_ticklabels() + ax.xaxis.get_ticklabels(minor=True) if t.get_text()]
    assert not style._labels_collide(ax.xaxis, renderer) and len(shown) >= 3, shown
    style._restore_ticks(changed)
    assert ax.xaxis.get_minor_formatter() is before
    plt.close("all")


def test_a_figure_of_fixed_margins_is_laid_out_for_the_phone_and_nothing_is_cut_at_its_edge():
    """Chapter 8's explorer draws with margins fixed for 8 in (a faster rasterisation); at phone width those
    margins cut its bar labels ("from the road") at the image's left edge. The phone image is laid out
    for its width: its first and last pixel columns are blank, and the desktop figure keeps its margins."""
    fig = _corner()
    positions = [ax.get_position().bounds for ax in fig.get_axes()]
    phone = np.asarray(Image.open(io.BytesIO(style.png_bytes(fig, style.PHONE_WIDTH))).convert("L"))
    assert phone[:, :2].min() > 200 and phone[:, -2:].min() > 200, "text or lines cut at the image's edge"
    assert [ax.get_position().bounds for ax in fig.get_axes()] == positions
    plt.close("all")
