"""The explorers' tables of numbers (chapters 6, 7 and 8) are the book's result tables
(suspension.report.tables.Table, class hb-table): every value carries its column's header, which the
book's style sheet shows beside it when a phone turns each row into a card; and the value under each
header is the package's number for that setting."""

from __future__ import annotations

import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402


def _cards(html: str) -> list[dict[str, str]]:
    """The body rows of the one hb-table in ``html`` as {header: value}; every cell must be labelled."""
    tables = re.findall(r'<table class="hb-table">.*?</table>', html)
    assert len(tables) == 1, html[:300]
    body = re.search(r"<tbody>(.*)</tbody>", tables[0]).group(1)
    rows = []
    for tr in re.findall(r"<tr>(.*?)</tr>", body):
        cells = re.findall(r"<td([^>]*)>(.*?)</td>", tr)
        labels = [re.search(r'data-label="([^"]*)"', a) for a, _ in cells]
        assert all(labels), f"a cell without its header: {tr[:200]}"
        rows.append({m.group(1): v for m, (_, v) in zip(labels, cells)})
    return rows


def test_corner_numbers_are_one_labelled_card():
    from suspension.system.corner import Corner, evaluate_cached
    from suspension.views.corner_widgets import render_corner

    fig, html = render_corner("prototype", "skyhook")
    plt.close(fig)
    (card,) = _cards(html)
    r = evaluate_cached(Corner(design="prototype", controller="skyhook", device="igbt"), "C", 72.0)
    assert float(card["a_w (m/s²)"]) == pytest.approx(r.a_w, abs=6e-4)
    assert float(card["copper (W)"]) == pytest.approx(r.copper_loss, abs=0.06)
    assert card["within limits"] == ("yes" if r.within_limits else f"no: {r.binding}")


def test_control_numbers_are_a_card_per_controller():
    from suspension.system.control import controller, evaluate
    from suspension.vehicle.road import iso8608_road
    from suspension.views.control_widgets import render_controller

    fig, html = render_controller("groundhook", 72.0)
    plt.close(fig)
    cards = _cards(html)
    assert [c["controller"] for c in cards] == ["passive", "groundhook"]
    m = evaluate(controller("groundhook"), iso8608_road("C", 72.0 / 3.6))
    assert float(cards[1]["a_w (m/s²)"]) == pytest.approx(m["a_w"], abs=6e-4)
    assert float(cards[1]["travel RMS (mm)"]) == pytest.approx(1e3 * m["travel_rms"], abs=0.06)


def test_duty_numbers_are_a_card_per_operating_point_and_a_runaway_has_no_temperatures():
    from suspension.views.cooling_widgets import render_duty

    fig, html = render_duty("natural", "C", current_density=20.0)
    plt.close(fig)
    road, hot = _cards(html)
    assert road["operating point"] == "road C, 90 km/h" and float(road["winding (°C)"]) > 40.0
    # 20 A/mm² RMS under natural convection has no steady state: no temperature is shown for it
    assert hot["J RMS (A/mm²)"] == "20.00"
    assert hot["winding (°C)"] == hot["magnets (°C)"] == "—" and hot["within limits"].startswith("no: thermal runaway")


def test_duty_live_view_carries_a_phone_image_in_the_book_build(monkeypatch):
    """The book's page shows the live duty view's first drawing without a kernel: in the book's build it
    carries that drawing at phone width too (shown below 600 px), elsewhere not."""
    import io

    import ipywidgets as w
    from PIL import Image

    from suspension.report.tables import BOOK_OUTPUTS
    from suspension.views import style
    from suspension.views.cooling_widgets import duty_explorer

    def images(view):
        todo, out = [view], []
        while todo:
            x = todo.pop()
            if isinstance(x, w.Image) and x.value:
                out.append(x)
            todo.extend(getattr(x, "children", ()))
        return out

    monkeypatch.setenv(BOOK_OUTPUTS, "1")
    phone = [i for i in images(duty_explorer()) if "hb-phone-only" in i._dom_classes]
    assert len(phone) == 1
    assert Image.open(io.BytesIO(phone[0].value)).width <= style.PHONE_MAX_WIDTH * style.DPI
    monkeypatch.setenv(BOOK_OUTPUTS, "0")
    assert [i for i in images(duty_explorer()) if "hb-phone-only" in i._dom_classes] == []
    plt.close("all")
