"""The book's PDF (tools/make_pdf.py) is a book: the title on page 1, the chapters in the outline,
then their sections, no entry doubled, the chapters' prose in the text, at least as many images as
the pages show on screen, no text beyond the paper's edge; and three pages saved as images to look at."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import unicodedata

import pytest

from .conftest import ROOT, SHOTS, SITE, TOC, Page
from .test_site import CHAPTERS, PAGES, WIDTHS, _open, _wait_widgets

PDF = SITE / "handbook.pdf"


@pytest.fixture(scope="module")
def pdf():
    from pypdf import PdfReader

    if not PDF.is_file():  # `make test-book` rebuilds the HTML without it: print it as `make pdf` does
        subprocess.run([sys.executable, str(ROOT / "tools" / "make_pdf.py"), "--site", str(SITE), "--toc", str(TOC)],
                       check=True)
    return PdfReader(str(PDF))


def _norm(s: str) -> str:
    s = unicodedata.normalize("NFKC", s)  # "ﬁ" ligatures back to "fi"
    s = re.sub(r"-\s*\n\s*", "", s)  # a word hyphenated at a line end
    return re.sub(r"\s+", " ", s).strip().lower()


@pytest.fixture(scope="module")
def pdf_text(pdf):
    return _norm(" ".join((p.extract_text() or "") for p in pdf.pages))


def _outline(pdf):
    """[(level, title)] of the PDF's outline, depth first."""
    out = []

    def walk(items, level):
        for it in items:
            if isinstance(it, list):
                walk(it, level + 1)
            else:
                out.append((level, it.title))

    walk(pdf.outline, 0)
    return out


def _title(path: str) -> str:
    import html

    raw = (SITE / path).read_text(encoding="utf-8")
    return re.sub(r"\s+", " ", html.unescape(re.search(r"<title>(.*?)(?: &#8212;| —|</title>)", raw).group(1))).strip()


def test_title_page_names_the_book(pdf):
    import yaml

    from suspension import __version__

    cfg = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
    first = _norm(pdf.pages[0].extract_text())
    # the title may wrap at its dash, and the PDF's text then joins the lines without a space
    assert _norm(cfg["title"]).replace(" ", "") in first.replace(" ", "")
    assert _norm(cfg["author"]) in first
    assert __version__ in first
    assert re.search(r"20\d\d-\d\d-\d\d", first)
    assert "contents" in _norm(pdf.pages[1].extract_text())


def test_outline_is_chapters_then_sections_without_doubles(pdf):
    entries = _outline(pdf)
    top = [t for lvl, t in entries if lvl == 0]
    for path in PAGES:
        title = _title(path)
        assert any(title in t for t in top), f"the outline lacks the page {title!r} at its top level: {top}"
    assert any(lvl == 1 for lvl, _ in entries), "the outline has no sections under its chapters"
    titles = [t for _, t in entries]
    assert len(titles) == len(set(titles)), f"doubled entries: {sorted({t for t in titles if titles.count(t) > 1})}"
    for t in titles:  # no "1.3. 1.3. ResonancesResonances"
        half = len(t) // 2
        assert not (len(t) > 3 and t[:half].strip() == t[half:].strip()), f"doubled text in {t!r}"
        num = re.match(r"^(\d+(?:\.\d+)*\.)\s", t)
        assert not (num and t.count(num.group(1)) > 1), f"doubled number in {t!r}"


def test_every_page_has_a_page_number(pdf):
    n = len(pdf.pages)
    for i in (2, n // 2, n - 1):
        text = pdf.pages[i].extract_text() or ""
        assert re.search(rf"\b{i + 1}\s*/\s*{n}\b", text), f"page {i + 1} has no page number"


def _prose(pg) -> list[list[str]]:
    """The chapter's prose as runs of words (paragraphs and list items outside code, outputs and
    widgets, each cut where an equation stands)."""
    return pg.evaluate("""() => {
      const runs = [];
      document.querySelectorAll('article.bd-article p, article.bd-article li').forEach(p => {
        if (p.closest('.cell_output, .cell_input, .jupyter-widgets, nav, .prev-next-area, .toggle-details, .citation')) return;
        if (p.querySelector('p, li')) return;  // the innermost blocks only
        let run = [];
        const flush = () => { if (run.length) runs.push(run.join(' ')); run = []; };
        const walk = n => {
          for (const c of n.childNodes) {
            if (c.nodeType === 3) run.push(c.textContent);
            else if (c.matches && c.matches('mjx-container, .math, code, sup, sub, .headerlink, a.footnote-reference')) flush();
            else walk(c);
          }
        };
        walk(p); flush();
      });
      return runs.map(r => r.split(/\\s+/).filter(w => w));
    }""")


@pytest.mark.parametrize("path", CHAPTERS)
def test_chapter_prose_is_in_the_pdf(chromium, site_url, pdf_text, path):
    """At least 95 % of the chapter's four-word sequences of prose are in the PDF's text."""
    page = Page(chromium, *WIDTHS["wide"])
    try:
        _open(page.page, f"{site_url}/{path}")
        runs = _prose(page.page)
    finally:
        page.close()
    grams = []
    for words in runs:
        words = [_norm(w) for w in words]
        grams += [" ".join(words[k:k + 4]) for k in range(len(words) - 3)]
    assert len(grams) > 200, f"{path}: too little prose found ({len(grams)})"
    flat = pdf_text.replace(" ", "")
    found = sum(1 for g in grams if g in pdf_text or g.replace(" ", "") in flat)
    share = found / len(grams)
    missing = [g for g in grams if g not in pdf_text and g.replace(" ", "") not in flat][:8]
    assert share >= 0.95, f"{path}: {100 * share:.1f} % of the prose in the PDF; missing e.g. {missing}"


def test_pdf_holds_every_image_the_pages_show(chromium, site_url, pdf):
    """Every figure, and the current image of every explorer, is printed: the PDF holds at least as many
    images as the pages show on screen."""
    shown = 0
    page = Page(chromium, *WIDTHS["wide"])
    try:
        for path in PAGES:
            _open(page.page, f"{site_url}/{path}")
            _wait_widgets(page.page, (SITE / path).read_text(encoding="utf-8"))
            page.page.wait_for_timeout(300)
            shown += page.page.evaluate("""() => [...document.querySelectorAll('article img')]
                .filter(i => i.offsetParent !== null && i.naturalWidth > 0 && !i.closest('.bd-header, .navbar-brand')).length""")
    finally:
        page.close()
    printed = sum(len(p.images) for p in pdf.pages)
    assert printed >= shown, f"the PDF holds {printed} images, the pages show {shown}"


def test_no_page_machinery_is_printed(pdf_text):
    """The folds of hidden code cells ("Show code cell source", "Hide code cell source") and the page's
    buttons are the web page's, not the book's: none of their text is in the PDF."""
    for text in ("code cell source", "code cell output", "copy to clipboard", "tap the figure"):
        assert text not in pdf_text, f"the PDF prints {text!r}"


def test_nothing_runs_off_the_paper(pdf):
    """No text is drawn beyond the right edge of the printed area (the issue's cut tables and code)."""
    over = []
    for i, p in enumerate(pdf.pages):
        width = float(p.mediabox.width)

        def visit(text, cm, tm, font, size, _i=i, _w=width):
            if text.strip():
                x = cm[4] + tm[4] * cm[0]
                if x > _w - 30:  # starts in the 12 mm (34 pt) right margin or beyond
                    over.append((_i + 1, text[:30]))

        p.extract_text(visitor_text=visit)
    assert over == [], f"text beyond the paper's edge: {over[:10]}"


def test_three_pages_saved_as_images(pdf):
    """The title page, a chapter's first page and a page from its middle, as PNG for a person to look at."""
    exe = shutil.which("pdftoppm")
    if exe is None:
        pytest.skip("pdftoppm (poppler-utils) is not installed")
    SHOTS.mkdir(parents=True, exist_ok=True)
    starts = [i for i, p in enumerate(pdf.pages) if i > 1 and "1. " in (p.extract_text() or "")[:200]]
    chosen = [1, (starts[0] + 1) if starts else 3, len(pdf.pages) // 2]
    for n in chosen:
        subprocess.run([exe, "-png", "-r", "70", "-f", str(n), "-l", str(n), str(PDF), str(SHOTS / f"pdf-page-{n:03d}")],
                       check=True)
    assert len(list(SHOTS.glob("pdf-page-*.png"))) >= 3
