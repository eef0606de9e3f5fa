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


def test_phone_picture_draws_the_figure_narrower_with_the_same_fonts():
    import base64
    import io
    import re

    from PIL import Image

    fig, ax = style.figure(size="wide")
    ax.plot([0, 1], [0, 1], label="curve")
    ax.legend()
    page = style.picture_html(fig)
    wide, phone = [Image.open(io.BytesIO(base64.b64decode(m)))
                   for m in re.findall(r'(?:src|srcset)="data:image/png;base64,([^"]+)"', page)[::-1]]
    assert f"max-width: {style.PHONE_BREAKPOINT_PX}px" in page
    assert abs(wide.width - style.FIGSIZE["wide"][0] * style.DPI) < 0.1 * style.DPI * 7
    assert phone.width <= (style.PHONE_WIDTH + 0.4) * style.DPI < wide.width
    # shown in a 360 px column, the legend's points measure at least 9 CSS px
    assert style.RC["legend.fontsize"] / 72 * style.DPI * min(1.0, 360 / phone.width) >= 9
    assert tuple(fig.get_size_inches()) == style.FIGSIZE["wide"]  # the figure is left as it was
    small, _ = style.figure(size=(4.0, 3.0))
    assert style.picture_html(small) is None
    plt.close("all")


def test_phone_image_stacks_a_row_of_panels():
    import io

    from PIL import Image

    fig, axes = style.figure(1, 3, size="row3")
    specs = [ax.get_subplotspec() for ax in axes]
    phone = Image.open(io.BytesIO(style.png_bytes(fig, style.PHONE_WIDTH)))
    assert phone.height > 1.5 * phone.width  # three panels one above the other
    assert [ax.get_subplotspec() for ax in axes] == specs
    with pytest.raises(ValueError, match="width"):
        style.png_bytes(fig, -1.0)
    plt.close("all")
