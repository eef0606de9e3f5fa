"""The built book as a reader sees it, and the live Voilà app, in Debian's Chromium."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from .conftest import SITE

# Console messages that are not faults of the book:
ALLOWED_CONSOLE = [
    # pydata-sphinx-theme logs this on a fresh profile with no stored light/dark choice, then picks "auto"
    re.compile(r"Got invalid theme mode"),
]

PAGES = sorted(str(p.relative_to(SITE)) for p in SITE.glob("**/*.html")
               if p.name not in ("genindex.html", "search.html") and "_static" not in p.parts
               and p.name != "index.html" and "_sources" not in p.parts) if SITE.exists() else []


def test_every_chapter_is_built():
    for chapter in ("notebooks/01-requirements.html", "notebooks/02-magnetic-design.html",
                    "notebooks/03-converter.html", "notebooks/04-experiments.html", "book/intro.html",
                    "book/references.html"):
        assert chapter in PAGES


@pytest.mark.parametrize("path", PAGES)
def test_page_renders_offline(site_page, site_url, path):
    page = site_page
    pg = page.page
    pg.goto(f"{site_url}/{path}", wait_until="networkidle")
    # MathJax (served locally) typesets every equation
    pg.wait_for_function("() => !window.MathJax || (MathJax.startup && MathJax.startup.promise)", timeout=20000)
    pg.evaluate("() => window.MathJax && MathJax.startup.promise")
    html = Path(SITE / path).read_text(encoding="utf-8")
    n_math = html.count('class="math') + html.count("\\(")
    if n_math:
        assert pg.locator("mjx-container").count() > 0, "equations were not typeset"
        assert pg.locator("mjx-merror, .MathJax_Error").count() == 0, "MathJax reported an error"
    # chapters carry their static figures (a build whose kernel had a non-inline backend loses them)
    if path.startswith("notebooks/"):
        assert pg.locator(".cell_output img").count() >= 3, "a chapter page has lost its figures"
    # every image has loaded
    broken = pg.evaluate("() => [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src)")
    assert broken == []
    # every widget view embedded in the page is rendered by the local widget manager
    n_views = html.count("application/vnd.jupyter.widget-view+json")
    if n_views:
        pg.wait_for_function(f"() => document.querySelectorAll('.jupyter-widgets.widget-vbox, .jupyter-widgets.widget-box').length >= {n_views}",
                             timeout=20000)
        assert pg.locator(".widget-slider").count() > 0
    errors = [e for e in page.errors if not any(a.search(e) for a in ALLOWED_CONSOLE)]
    assert errors == [], errors
    assert page.failed == [], page.failed
    assert page.external == [], f"requests left 127.0.0.1: {page.external}"


def test_reader_features(site_page, site_url):
    pg = site_page.page
    pg.goto(f"{site_url}/notebooks/01-requirements.html", wait_until="networkidle")
    # download buttons (source .ipynb), launch buttons, repository link
    assert pg.locator("a[href$='01-requirements.ipynb']").count() > 0
    assert pg.locator("a[href*='mybinder']").count() > 0 and pg.locator("a[href*='colab']").count() > 0
    # numbered equations, numbered figures, hidden solutions, citations
    assert pg.locator("span.eqno").count() > 0
    assert pg.locator("figcaption .caption-number").count() > 0
    assert pg.locator(".solution.dropdown, details.solution, .dropdown.solution").count() > 0
    assert pg.locator("a[href*='references.html']").count() > 0


def test_voila_slider_recomputes_through_the_package(chromium, voila_url):
    from suspension import TABLE_I, requirements_for, table_ii_road

    url, log = voila_url
    ctx = chromium.new_context(viewport={"width": 1300, "height": 900})
    pg = ctx.new_page()
    try:
        _open_voila(pg, url)
    except Exception:
        log.flush()
        log.seek(0)
        print("Voilà log:\n" + log.read()[-4000:])
        raise
    slider = pg.locator(".widget-slider", has_text="C (N·s/m)").nth(1)  # the requirements explorer's C
    assert slider.locator(".widget-readout").inner_text().strip() == "3000"
    before = _rms_force(pg)
    slider.locator(".noUi-handle").focus()
    pg.keyboard.press("ArrowRight")  # one step: C = 3050 N·s/m
    expected = requirements_for(table_ii_road(), "start-up", TABLE_I.with_(skyhook_gain=3050.0)).rms_force
    pg.wait_for_function(
        "(v) => [...document.querySelectorAll('table')].some(t => t.innerText.includes('rms force') && t.innerText.includes(v))",
        arg=f"{expected:.3f}", timeout=60000)
    assert slider.locator(".widget-readout").inner_text().strip() == "3050"
    assert _rms_force(pg) == pytest.approx(expected, abs=1e-3)
    assert _rms_force(pg) != before
    ctx.close()


def _open_voila(pg, url: str) -> None:
    """Load the app, once more if the first kernel start was slow (Voilà executes the whole chapter)."""
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    for attempt in range(2):
        try:
            pg.goto(url, timeout=120000)
            pg.wait_for_selector("table:has-text('rms force')", timeout=120000)
            return
        except PlaywrightTimeout:
            if attempt:
                raise


def _rms_force(pg) -> float:
    text = pg.locator("table:has-text('rms force')").last.inner_text()
    m = re.search(r"rms force\s+N\s+([-\d.]+)", text)
    assert m, text
    return float(m.group(1))
