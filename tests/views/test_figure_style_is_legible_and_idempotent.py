"""The handbook's figure style: idempotent, legible sizes, distinguishable suspension curves."""

import matplotlib as mpl
import matplotlib.pyplot as plt
import pytest

from suspension.views import style


def test_apply_is_idempotent_and_sets_legible_fonts():
    style.apply()
    first = {k: mpl.rcParams[k] for k in style.RC}
    style.apply()
    assert {k: mpl.rcParams[k] for k in style.RC} == first
    # at DPI 100 a 7 in figure is 700 px; on a 390 px phone it shows at ~0.5: ticks must stay >= 5 px
    tick_px = mpl.rcParams["xtick.labelsize"] * style.DPI / 72 * 360 / (style.FIGSIZE["wide"][0] * style.DPI)
    assert tick_px >= 7.5


def test_figsizes_and_figure():
    assert set(style.FIGSIZE) == {"wide", "square", "tall", "row2", "row3"}
    for size in style.FIGSIZE:
        fig, ax = style.figure(size=size)
        assert tuple(fig.get_size_inches()) == pytest.approx(style.FIGSIZE[size])
        assert fig.get_layout_engine() is not None
        plt.close(fig)
    fig, axes = style.figure(1, 3, size="row3", sharey=True)
    assert len(axes) == 3
    style.panel_title(axes[0], "(a) body")
    assert axes[0].get_title(loc="left") == "(a) body"
    plt.close(fig)
    for bad in ("huge", (0, 3), (3,)):
        with pytest.raises(ValueError, match="size"):
            style.figure(size=bad)
    with pytest.raises(ValueError, match="nrows"):
        style.figure(0, 1)


def test_suspension_styles_distinguishable():
    kinds = ("passive", "hydraulic", "electromagnetic", "active", "generator")
    assert set(style.SUSPENSION_STYLE) == set(kinds)
    for k in kinds:
        assert {"color", "linestyle", "linewidth", "label"} <= set(style.SUSPENSION_STYLE[k])
    pairs = [(a, b) for i, a in enumerate(kinds) for b in kinds[i + 1:]]
    for a, b in pairs:
        sa, sb = style.SUSPENSION_STYLE[a], style.SUSPENSION_STYLE[b]
        assert sa["color"] != sb["color"]
        assert (sa["linestyle"], sa["linewidth"]) != (sb["linestyle"], sb["linewidth"])
    # the overlapping pair: hydraulic wide and dashed under a thinner solid electromagnetic line
    h, e = style.SUSPENSION_STYLE["hydraulic"], style.SUSPENSION_STYLE["electromagnetic"]
    assert h["linewidth"] > 1.5 * e["linewidth"] and h["linestyle"] != "-"
    fig, ax = style.figure()
    for k in kinds:
        ax.plot([0, 1], [0, 1], **style.SUSPENSION_STYLE[k])
    plt.close(fig)
