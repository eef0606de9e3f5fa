"""Every chapter read on a 390 px phone (and at 1400 px): no equation clipped, figure text large enough
to read, outputs and tables that fit (or scroll with a visible cue, one per chapter at most), and no
machinery shown to the reader (nbval markers, raw glue calls, NaN)."""

from __future__ import annotations

import re

import pytest

from suspension.views import style

from .conftest import SHOTS, SITE, Page
from .test_site import CHAPTERS, PAGES, WIDTHS, _open, _wait_widgets

#: the book's pages that carry chapter text: every page of the table of contents (errata included)
READ = PAGES

#: display and inline equations whose box ends beyond the column that holds them and that do not
#: sit in a scroll box showing the scroll cue
CLIPPED_MATH_JS = """() => {
  const art = document.querySelector('article.bd-article');
  const right = art.getBoundingClientRect().right + 1;
  const out = [];
  document.querySelectorAll('article mjx-container').forEach(m => {
    if (m.offsetParent === null) return;
    const scroller = m.closest('.hb-scrolls');
    const r = m.getBoundingClientRect();
    const display = m.getAttribute('display') === 'true';
    const box = display ? m : m.parentElement;
    const over = display ? (m.scrollWidth > m.clientWidth + 1 || r.right > right) : r.right > right;
    if (over && !scroller) out.push((m.getAttribute('aria-label') || m.textContent).slice(0, 60)
      + ` (${Math.round(r.right)} > ${Math.round(right)})`);
  });
  return out;
}"""

#: every figure PNG of a cell output or a figure: its shown width over its natural width, and the
#: size (CSS px) of the handbook's smallest font drawn at that scale
FIGURE_SCALE_JS = """(minPt) => [...document.querySelectorAll('article .cell_output img, article figure img')]
  .map((i, k) => [i, k]).filter(([i]) => i.offsetParent !== null && i.naturalWidth > 0)
  .map(([i, k]) => ({k, src: i.src.slice(-40), shown: i.getBoundingClientRect().width, natural: i.naturalWidth,
                     px: minPt / 72 * 100 * i.getBoundingClientRect().width / i.naturalWidth}))"""

#: outputs and tables wider than their box; the ones in a scroll box that shows the cue
OVERFLOW_JS = """() => {
  const art = document.querySelector('article.bd-article');
  const right = art.getBoundingClientRect().right + 1;
  const wide = [], cued = [];
  document.querySelectorAll('article .cell_output pre, article .cell_output table, article table').forEach(e => {
    if (e.offsetParent === null || e.closest('.hb-explorer .hb-stack > div:not(:first-child)')) return;
    const r = e.getBoundingClientRect();
    const scroller = e.closest('.hb-scrolls');
    if (scroller) { if (!cued.includes(scroller)) cued.push(scroller); return; }
    if (r.right > right || e.scrollWidth > e.clientWidth + 1) wide.push(e.innerText.slice(0, 50));
  });
  return {wide, cued: cued.length};
}"""

#: the elements that show the "Tap the figure" hint (a CSS ::after) inside another that shows it too,
#: and how many show it
HINTS_JS = """() => {
  const hints = [...document.querySelectorAll('article *')]
    .filter(e => (getComputedStyle(e, '::after').content || '').includes('Tap the figure'));
  const nested = hints.filter(e => hints.some(h => h !== e && h.contains(e)));
  return {hints: hints.length, nested: nested.map(e => e.tagName + ' in ' + e.parentElement.className.toString().slice(0, 40)),
          zoomable: document.querySelectorAll('article img.hb-zoomable').length};
}"""

MACHINERY_JS = """() => {
  const vis = e => e.offsetParent !== null || e.closest('details');
  const code = [...document.querySelectorAll('article .cell_input')].filter(vis).map(e => e.textContent).join('\\n');
  const outputs = [...document.querySelectorAll('article .cell_output')].filter(vis).map(e => e.innerText).join('\\n');
  const text = document.querySelector('article').innerText;
  return {nbval: /NBVAL/.test(text) || /NBVAL/.test(code), glue: (code.match(/(^|[^\\w.])glue\\(/gm) || []).length,
          nan: (outputs.match(/\\bNaN\\b/g) || []).length};
}"""


def _phone(chromium, site_url, path, width="phone"):
    page = Page(chromium, *WIDTHS[width])
    _open(page.page, f"{site_url}/{path}")
    _wait_widgets(page.page, (SITE / path).read_text(encoding="utf-8"))
    page.page.wait_for_timeout(600)  # handbook.js marks scroll boxes after MathJax
    return page


@pytest.mark.parametrize("width", list(WIDTHS))
@pytest.mark.parametrize("path", READ)
def test_page_reads_whole_at_390_and_1400_px(chromium, site_url, path, width):
    """One load per page and width: no equation clipped; on the phone, figures legible without a tap (_figures_legible),
    outputs and tables that fit (one at most scrolls, with the cue), no sideways scroll of the page and the
    tap hint once per figure; at 1400 px, no machinery."""
    page = _phone(chromium, site_url, path, width)
    pg = page.page
    try:
        SHOTS.mkdir(parents=True, exist_ok=True)
        pg.screenshot(path=str(SHOTS / f"read-{path.replace('/', '_').removesuffix('.html')}-{WIDTHS[width][0]}.png"))
        clipped = pg.evaluate(CLIPPED_MATH_JS)
        assert clipped == [], f"{path} at {WIDTHS[width][0]} px: clipped equations {clipped}"
        if width == "phone":
            res = pg.evaluate(OVERFLOW_JS)
            assert res["wide"] == [], f"{path}: outputs or tables run off a 390 px phone: {res['wide']}"
            assert res["cued"] <= 1, f"{path}: {res['cued']} outputs scroll sideways (one at most)"
            assert pg.evaluate("() => document.documentElement.scrollWidth") <= WIDTHS["phone"][0] + 1
            if path in CHAPTERS:
                _figures_legible(pg, path)
            hints = pg.evaluate(HINTS_JS)
            assert hints["nested"] == [], f"{path}: the tap hint is shown twice for one figure: {hints}"
            assert hints["hints"] <= hints["zoomable"], f"{path}: more tap hints than figures to tap: {hints}"
        else:
            m = pg.evaluate(MACHINERY_JS)
            assert not m["nbval"], f"{path}: an nbval marker is shown"
            assert m["glue"] == 0, f"{path}: {m['glue']} raw glue( calls in visible code"
            assert m["nan"] == 0, f"{path}: NaN shown in {m['nan']} places of the outputs"
    finally:
        page.close()


MIN_TEXT_PX = 9.0


def _figures_legible(pg, path):
    """Each figure's smallest handbook font (the tick and legend sizes of style.RC) measures at least
    9 CSS px as the phone shows it in the column, without a tap: its shown width over its natural width
    (the phone image that the book's <picture> or explorer serves below 600 px, drawn
    style.PHONE_WIDTH inches wide with the same fonts) times the font's natural size."""
    min_pt = min(style.RC["xtick.labelsize"], style.RC["legend.fontsize"])
    figs = pg.evaluate(FIGURE_SCALE_JS, min_pt)
    assert figs, f"{path}: no figure found"
    small = [f for f in figs if f["px"] < MIN_TEXT_PX]
    assert small == [], f"{path}: figure text below {MIN_TEXT_PX} px at 390 px: {small}"
    SHOTS.mkdir(parents=True, exist_ok=True)
    (SHOTS / f"figure-px-{path.replace('/', '_').removesuffix('.html')}.txt").write_text(
        "\n".join(f"{f['px']:.1f} px  shown {f['shown']:.0f} / natural {f['natural']} px  {f['src']}" for f in figs))


def test_equations_fit_a_320_px_phone(chromium, site_url):
    """MathJax breaks long equations to the column from 320 px up (the narrowest phone)."""
    page = Page(chromium, 320, 700)
    try:
        for path in CHAPTERS:
            _open(page.page, f"{site_url}/{path}")
            page.page.wait_for_timeout(300)
            assert page.page.evaluate(CLIPPED_MATH_JS) == [], path
    finally:
        page.close()


def test_scroll_boxes_show_a_cue(chromium, site_url):
    """On a phone, printed text wider than the column wraps its lines (the handbook.js class hb-wrap) rather
    than scroll, and what cannot wrap — a vector drawing kept at its size — scrolls in its box with the cue:
    the class hb-scrolls, drawn as a shadow at the edge that hides content."""
    page = Page(chromium, *WIDTHS["phone"])
    pg = page.page
    try:
        _open(pg, f"{site_url}/{CHAPTERS[0]}")
        pg.evaluate("""() => { const p = document.createElement('pre'); p.id = 'hb-wide-test';
            p.textContent = 'x '.repeat(300); document.querySelector('article .cell_output').appendChild(p);
            const box = document.createElement('div'); box.id = 'hb-wide-box';
            const img = document.createElement('img'); img.src = '../_static/images/logo_binder.svg';
            img.style.cssText = 'width: 900px; max-width: none; height: 20px';
            box.appendChild(img); document.querySelector('article.bd-article').appendChild(box);
            window.dispatchEvent(new Event('resize')); }""")
        pg.wait_for_timeout(800)
        pre = pg.evaluate("() => { const p = document.getElementById('hb-wide-test'); "
                          "return {cls: p.className, over: p.scrollWidth - p.clientWidth}; }")
        assert "hb-wrap" in pre["cls"] and pre["over"] <= 1, pre
        cls = pg.evaluate("() => document.getElementById('hb-wide-box').className")
        assert "hb-scrolls" in cls
        shadow = pg.evaluate("() => getComputedStyle(document.getElementById('hb-wide-box')).backgroundImage")
        assert "gradient" in shadow
    finally:
        page.close()


def test_next_link_and_one_search_box(chromium, site_url):
    """At 390 px the "Next" link keeps its title on few lines; at 1400 px the page has one search box."""
    page = Page(chromium, *WIDTHS["phone"])
    pg = page.page
    try:
        _open(pg, f"{site_url}/{CHAPTERS[0]}")
        nxt = pg.locator(".prev-next-area a.right-next")
        assert nxt.count() == 1
        title = nxt.locator(".prev-next-title")
        lines = title.evaluate("e => Math.round(e.getBoundingClientRect().height"
                               " / parseFloat(getComputedStyle(e).lineHeight || 20))")
        words = len(re.findall(r"\w+", title.inner_text()))
        assert lines <= max(2, words // 3), f"the Next link's title wraps on {lines} lines for {words} words"
    finally:
        page.close()
    page = Page(chromium, *WIDTHS["wide"])
    pg = page.page
    try:
        _open(pg, f"{site_url}/{CHAPTERS[0]}")
        boxes = pg.evaluate("""() => [...document.querySelectorAll(
            '.search-button-field, form.bd-search, .search-button__button, input[type=search]')]
            .filter(e => e.offsetParent !== null && getComputedStyle(e).visibility !== 'hidden').length""")
        assert boxes == 1, f"{boxes} search boxes at 1400 px"
    finally:
        page.close()
