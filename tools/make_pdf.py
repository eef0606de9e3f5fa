"""Print the whole built book to one PDF, a book, with the Chromium used by the browser tests.

Route chosen by measuring (see the README): TeX Live is not installed on these machines, and
Jupyter Book's LaTeX route would need it plus re-executing every notebook; Typst would need every
page converted from HTML again. Printing the built HTML needs nothing beyond the Chromium the tests
already use, and keeps every rendered figure, table, equation (MathJax) and explorer image exactly as
on the site. pypdf (a requirement already) adds what Chromium does not make: the outline by chapter
then section, and the document's metadata.

Steps:

1. Serve the built site on 127.0.0.1 (every other request blocked) and open each page of the table
   of contents in order; wait for MathJax and the widgets.
2. Take the article as print wants it (``ASSEMBLE``): no buttons or header links; solutions open, as
   one click shows them on the web; each precomputed explorer as its current image, its settings
   in words and its numbers; each live view as one line saying where it is live (its figure is the
   explorer's above it); images made ``data:`` or absolute, a vector drawing (SVG) rasterised at twice
   its size so that it prints as the picture it is; every heading given an id.
3. Join the pages after a title page (title, authors, version of the package, date) and a table of
   contents by chapter and section, with the print style sheet ``book/static/handbook-print.css``.
4. Lay the document out at the printed column's width and shrink to fit (CSS ``zoom``) whatever is
   still wider: equations, tables, outputs, figures (``FIT``).
5. Print (A4, page numbers in the footer), read the page of every chapter and section from the PDF's
   named destinations, print again with those page numbers in the contents, and write the outline.

Usage: ``python tools/make_pdf.py [--site _build/html] [--out <site>/handbook.pdf]``
"""

from __future__ import annotations

import argparse
import functools
import html
import http.server
import io
import os
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
PRINT_CSS = ROOT / "book" / "static" / "handbook-print.css"
#: the printed column: A4 (210 mm) less the 12 mm margins, in CSS px (96 per inch)
COLUMN_PX = int((210 - 2 * 12) / 25.4 * 96)
LIVE_NOTE = ("Live view: with a running kernel this view recomputes over its full range. Run it with "
             "<code>make app</code> (the classroom app) or <code>make lab</code>, or open the chapter on "
             "Binder or Colab from the launch buttons of its web page.")


def toc_pages(toc: Path = ROOT / "_toc.yml") -> list[str]:
    """The book's pages in reading order, as site paths (``notebooks/01-requirements.html``)."""
    import yaml

    data = yaml.safe_load(toc.read_text(encoding="utf-8"))
    pages = [data["root"]]

    def walk(items):
        for it in items or []:
            if "file" in it:
                pages.append(it["file"])
            walk(it.get("sections"))

    for part in data.get("parts", []):
        walk(part.get("chapters"))
    walk(data.get("chapters"))
    return [str(Path(p).with_suffix("")) + ".html" for p in pages]


#: page i's article for print: returns {html, headings: [[level, text, id], ...]}
ASSEMBLE = """async ([i, liveNote]) => {
  const art = document.querySelector('article.bd-article') || document.querySelector('[role=main]');
  const toData = async (img) => {
    const src = img.currentSrc || img.src;
    if (!src || src.startsWith('data:')) return src;
    if (src.startsWith('blob:')) {
      const blob = await (await fetch(src)).blob();
      return await new Promise(r => { const f = new FileReader(); f.onload = () => r(f.result); f.readAsDataURL(blob); });
    }
    return src;  // absolute http URL of the site itself
  };
  // explorers: the current image and numbers, the settings as text, no controls
  for (const ex of art.querySelectorAll('.hb-explorer')) {
    const settings = [...ex.querySelectorAll('.widget-slider')].map(s => {
      const label = (s.querySelector('.widget-label') || {}).innerText || '';
      const value = (s.querySelector('.widget-readout') || {}).innerText || '';
      return `${label.trim()} = ${value.trim()}`;
    });
    const shown = document.createElement('div');
    shown.className = 'hb-print-explorer';
    const head = document.createElement('p');
    head.className = 'hb-print-settings';
    head.innerHTML = '<b>Explorer, as printed:</b> '
      + settings.map(s => s.replace(/&/g, '&amp;').replace(/</g, '&lt;')).join('; ');
    shown.appendChild(head);
    const stack = ex.querySelector('.hb-stack');
    const img = stack && stack.querySelector('img');
    if (img) {
      const copy = document.createElement('img');
      copy.src = await toData(img);
      copy.className = 'hb-print-figure';
      copy.style.width = img.naturalWidth ? `${img.naturalWidth}px` : '';
      shown.appendChild(copy);
    }
    const nums = stack && (stack.querySelector('.hb-numbers') || stack.querySelector('.hb-msg'));
    if (nums) {
      const n = document.createElement('div'); n.className = 'hb-numbers'; n.innerHTML = nums.innerHTML; shown.appendChild(n); }
    const note = ex.querySelector('.hb-note');
    if (note) {
      const n = document.createElement('p'); n.className = 'hb-note'; n.innerHTML = note.innerHTML; shown.appendChild(n); }
    ex.setAttribute('data-hb-print', '1');
    ex.parentNode.insertBefore(shown, ex);
  }
  // every other widget view of a cell (a live view): its images if it shows any, and one line
  const liveOutputs = new Set();
  art.querySelectorAll('.cell_output .jupyter-widgets, '
                       + '.cell_output script[type="application/vnd.jupyter.widget-view+json"]').forEach(w => {
    if (w.closest('.hb-explorer') || w.closest('.hb-print-explorer')) return;
    const out = w.closest('.output') || w.closest('.cell_output');
    if (out && !out.querySelector('.hb-explorer')) liveOutputs.add(out);
  });
  for (const out of liveOutputs) {
    const keep = document.createElement('div');
    keep.className = 'hb-print-live';
    for (const img of out.querySelectorAll('img')) {
      if (!(img.naturalWidth > 0)) continue;
      const copy = document.createElement('img'); copy.src = await toData(img); copy.className = 'hb-print-figure';
      copy.style.width = `${img.naturalWidth}px`; keep.appendChild(copy);
    }
    const p = document.createElement('p'); p.className = 'hb-note'; p.innerHTML = liveNote; keep.appendChild(p);
    out.setAttribute('data-hb-print-live', '1');
    out.parentNode.insertBefore(keep, out);
  }
  // a vector drawing (SVG: the schematics) prints as a picture drawn at twice its size (shown at most
  // as wide as the column, by the print style sheet), as every other figure
  const raster = async (img) => {
    try { await img.decode(); } catch (e) { return null; }
    const w = img.naturalWidth, h = img.naturalHeight;
    if (!(w > 0 && h > 0)) return null;
    const c = document.createElement('canvas'); c.width = 2 * w; c.height = 2 * h;
    const g = c.getContext('2d'); g.fillStyle = '#fff'; g.fillRect(0, 0, c.width, c.height);
    g.drawImage(img, 0, 0, c.width, c.height);
    return c.toDataURL('image/png');
  };
  for (const img of art.querySelectorAll('img')) {
    if (img.closest('[data-hb-print], [data-hb-print-live]')) continue;
    const svg = /\.svg(\?|$)/i.test(img.currentSrc || img.src) ? await raster(img) : null;
    img.setAttribute('data-hb-src', svg || await toData(img));
  }
  // headings: ids for the contents and the outline, text without the header links
  const headings = [];
  let j = 0;
  art.querySelectorAll('h1, h2, h3').forEach(h => {
    if (h.closest('.admonition, .exercise, .solution, .cell_output, [data-hb-print]')) return;
    h.id = `hb-${i}-${j++}`;
    const c = h.cloneNode(true);
    c.querySelectorAll('.headerlink').forEach(e => e.remove());
    headings.push([Number(h.tagName[1]), c.textContent.replace(/\\s+/g, ' ').replace(/#$/, '').trim(), h.id]);
  });
  const clone = art.cloneNode(true);
  clone.querySelectorAll('[data-hb-print], [data-hb-print-live]').forEach(e => e.remove());
  clone.querySelectorAll('img[data-hb-src]').forEach(e => {
    e.setAttribute('src', e.getAttribute('data-hb-src')); e.removeAttribute('data-hb-src'); e.removeAttribute('loading'); });
  clone.querySelectorAll('.headerlink, button, .copybtn, .prev-next-area, .toggle-details__summary .toggle-hidden, '
    + 'details.hide > summary, details.hide-input > summary, script, .hb-meta, .hb-scroll-hint, picture > source')
    .forEach(e => e.remove());
  clone.querySelectorAll('.hb-scrolls').forEach(e => e.classList.remove('hb-scrolls'));
  // solutions and other dropdowns: open, as one click opens them on the web
  clone.querySelectorAll('details').forEach(d => d.setAttribute('open', ''));
  clone.querySelectorAll('.toggle-hidden').forEach(e => e.classList.remove('toggle-hidden'));
  clone.querySelectorAll('.dropdown, .toggle').forEach(e => e.classList.add('hb-print-open'));
  // code of hidden-input cells stays out of the PDF, as on the page
  clone.querySelectorAll('.tag_hide-input .cell_input, .tag_remove-input .cell_input').forEach(e => e.remove());
  // a hidden cell's fold ("Show code cell source") is not printed, nor the box left empty without its code
  clone.querySelectorAll('details.hide').forEach(d => { if (!d.querySelector(':scope > :not(summary)')) d.remove(); });
  clone.querySelectorAll('a[href]').forEach(a => {
    const h = a.href;
    if (h.startsWith(location.origin)) { a.removeAttribute('href'); } else { a.setAttribute('href', h); }
  });
  return {html: clone.innerHTML, headings};
}"""

#: the page's style sheets: links, and every <style> as its rules read from the CSSOM. MathJax writes
#: CSS for the characters a page uses only, so the print takes every page's rules (else a letter that
#: only a later chapter uses prints as a blank)
HEAD = """() => {
  const out = [];
  document.querySelectorAll('link[rel=stylesheet]').forEach(l => out.push(`<link rel="stylesheet" href="${l.href}">`));
  document.querySelectorAll('style').forEach(s => {
    let css = '';
    try { css = [...s.sheet.cssRules].map(r => r.cssText).join('\\n'); } catch (e) { css = s.textContent; }
    out.push(`<style>${css || s.textContent}</style>`);
  });
  return out;
}"""

#: shrink (CSS zoom) every block wider than its column, down to 45 %; code and text outputs then wrap
FIT = """() => {
  const sel = 'mjx-container[display="true"], .cell_output table, article table, .cell_output pre, .cell_input pre, '
    + 'div.highlight pre, .hb-print-figure, .cell_output img, figure img, .hb-numbers, .hb-print-settings';
  let n = 0;
  document.querySelectorAll(sel).forEach(e => {
    const box = e.parentElement.getBoundingClientRect().width;
    const w = e.scrollWidth;
    if (box > 0 && w > box + 1) {
      const z = Math.max(0.45, box / w);
      e.style.zoom = z.toFixed(3);
      n += 1;
      if (e.tagName === 'PRE' && e.scrollWidth * z > box + 1) {
        e.style.whiteSpace = 'pre-wrap'; e.style.overflowWrap = 'anywhere'; }
    }
  });
  return n;
}"""


def _serve(site: Path):
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(site)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server, f"http://127.0.0.1:{server.server_address[1]}"


def _book_info(config: Path = ROOT / "_config.yml") -> dict:
    import yaml

    cfg = yaml.safe_load(config.read_text(encoding="utf-8"))
    sys.path.insert(0, str(ROOT))
    try:
        import suspension

        version = suspension.__version__
    except ImportError:
        version = "unknown"
    return {"title": cfg.get("title", "Handbook"), "author": cfg.get("author", ""), "version": version,
            "date": time.strftime("%Y-%m-%d")}


def _contents(chapters: list[dict], pages: dict[str, int]) -> str:
    """The table of contents: each page of the book, then its sections (h2), with their page numbers."""
    rows = []
    for ch in chapters:
        for level, text, hid in ch["headings"]:
            if level > 2:
                continue
            num = pages.get(hid)
            cls = "hb-toc-chapter" if level == 1 else "hb-toc-section"
            rows.append(f"<li class='{cls}'><a href='#{hid}'><span class='hb-toc-text'>{html.escape(text)}</span>"
                        f"<span class='hb-toc-page'>{'' if num is None else num}</span></a></li>")
    return f"<section class='hb-chapter hb-toc'><h2 class='hb-toc-title'>Contents</h2><ul>{''.join(rows)}</ul></section>"


def _document(info: dict, head: str, chapters: list[dict], pages: dict[str, int]) -> str:
    css = PRINT_CSS.read_text(encoding="utf-8")
    title = (f"<section class='hb-chapter hb-title'><h1 class='hb-book-title'>{html.escape(info['title'])}</h1>"
             f"<p class='hb-authors'>{html.escape(info['author'])}</p>"
             f"<p class='hb-version'>Version {html.escape(info['version'])} of the <code>suspension</code> package"
             f" &middot; printed {html.escape(info['date'])}</p>"
             "<p class='hb-origin'>Printed from the built web pages of the book; the interactive views appear "
             "as their figures, with where to run them live.</p></section>")
    body = "".join(f"<section class='hb-chapter' id='hb-page-{i}'>{ch['html']}</section>" for i, ch in enumerate(chapters))
    return (f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>{html.escape(info['title'])}</title>"
            f"{head}<style>{css}</style></head><body class='hb-print'><main class='bd-main'><div class='bd-content'>"
            f"<article class='bd-article'>{title}{_contents(chapters, pages)}{body}</article></div></main></body></html>")


def _print(pg, url: str, site: Path, doc: str, out: Path) -> int:
    (site / "_pdf_source.html").write_text(doc, encoding="utf-8")
    pg.emulate_media(media="print")
    pg.set_viewport_size({"width": COLUMN_PX, "height": 1100})
    pg.goto(f"{url}/_pdf_source.html", wait_until="networkidle")
    pg.evaluate("() => document.fonts.ready")
    pg.wait_for_timeout(300)
    fitted = pg.evaluate(FIT)
    pg.pdf(path=str(out), format="A4", print_background=True, display_header_footer=True,
           header_template="<span></span>",
           footer_template="<div style='font-size:8pt;width:100%;text-align:center;color:#555'>"
                           "<span class='pageNumber'></span> / <span class='totalPages'></span></div>",
           margin={"top": "14mm", "bottom": "16mm", "left": "12mm", "right": "12mm"},
           outline=False, tagged=True)
    return fitted


def _destinations(pdf: Path) -> dict[str, int]:
    """Page number (1-based) of every named destination (the headings the contents link to)."""
    from pypdf import PdfReader

    r = PdfReader(str(pdf))
    return {name.lstrip("/"): r.get_destination_page_number(d) + 1 for name, d in r.named_destinations.items()}


def _outline(pdf: Path, chapters: list[dict], pages: dict[str, int], info: dict) -> None:
    """Write the outline (each page of the book, then its sections) and the metadata with pypdf."""
    from pypdf import PdfReader, PdfWriter

    writer = PdfWriter(clone_from=PdfReader(str(pdf)))
    writer.add_outline_item("Title page", 0)
    writer.add_outline_item("Contents", 1)
    for ch in chapters:
        parent = None
        for level, text, hid in ch["headings"]:
            if hid not in pages:
                continue
            if level == 1:
                parent = writer.add_outline_item(text, pages[hid] - 1)
            elif level == 2 and parent is not None:
                writer.add_outline_item(text, pages[hid] - 1, parent=parent)
    writer.add_metadata({"/Title": info["title"], "/Author": info["author"],
                         "/Subject": f"suspension {info['version']}, printed {info['date']}"})
    writer.page_mode = "/UseOutlines"
    buf = io.BytesIO()
    writer.write(buf)
    pdf.write_bytes(buf.getvalue())


def build_pdf(site: Path, out: Path, pages: list[str] | None = None, title: str | None = None) -> dict:
    from playwright.sync_api import TimeoutError as PlaywrightTimeout
    from playwright.sync_api import sync_playwright

    pages = pages or toc_pages()
    missing = [p for p in pages if not (site / p).is_file()]
    if missing:
        raise SystemExit(f"not built: {missing} (run `make book` first)")
    info = _book_info()
    if title:
        info["title"] = title
    server, url = _serve(site)
    t0 = time.perf_counter()
    chapters, head, blocked, warnings = [], [], [], []
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            ctx = browser.new_context(viewport={"width": 1100, "height": 1400})

            def route(r):
                if r.request.url.startswith(("http://127.0.0.1", "data:", "blob:", "about:")):
                    r.continue_()
                else:
                    blocked.append(r.request.url)
                    r.abort()

            ctx.route("**/*", route)
            pg = ctx.new_page()
            for i, path in enumerate(pages):
                pg.goto(f"{url}/{path}", wait_until="networkidle")
                pg.wait_for_function("() => !window.MathJax || (MathJax.startup && MathJax.startup.promise)", timeout=120000)
                pg.evaluate("() => window.MathJax && MathJax.startup.promise")
                n_views = pg.evaluate("() => document.querySelectorAll("
                                      "'script[type=\"application/vnd.jupyter.widget-view+json\"]').length")
                if n_views:
                    try:
                        pg.wait_for_function("() => document.querySelectorAll('.jupyter-widgets.widget-vbox, "
                                             ".jupyter-widgets.widget-box')"
                                             f".length >= {n_views}",
                                             timeout=30000)
                        pg.wait_for_function("() => [...document.querySelectorAll('.hb-stack img')].every(i => i.complete)",
                                             timeout=30000)
                    except PlaywrightTimeout:  # printed as the page shows them; said so
                        warnings.append(f"{path}: not every widget rendered within 30 s")
                pg.wait_for_timeout(200)
                for piece in pg.evaluate(HEAD):
                    if piece not in head:
                        head.append(piece)
                chapters.append(pg.evaluate(ASSEMBLE, [i, LIVE_NOTE]))
            tmp = out.with_suffix(".pass1.pdf")
            head = "\n".join(head)
            _print(pg, url, site, _document(info, head, chapters, {}), tmp)
            numbers = _destinations(tmp)
            fitted = _print(pg, url, site, _document(info, head, chapters, numbers), out)
            tmp.unlink(missing_ok=True)
            numbers = _destinations(out)
            browser.close()
    finally:
        server.shutdown()
        (site / "_pdf_source.html").unlink(missing_ok=True)
    _outline(out, chapters, numbers, info)
    return {"pdf": str(out), "pages": _page_count(out),
            "chapters": [c["headings"][0][1] if c["headings"] else "?" for c in chapters],
            "seconds": time.perf_counter() - t0, "blocked": blocked, "warnings": warnings, "fitted": fitted}


def _page_count(pdf: Path) -> int:
    from pypdf import PdfReader

    return len(PdfReader(str(pdf)).pages)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--site", type=Path, default=ROOT / "_build" / "html")
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--toc", type=Path, default=ROOT / "_toc.yml")
    args = ap.parse_args(argv)
    out = args.out or args.site / "handbook.pdf"
    info = build_pdf(args.site, out, toc_pages(args.toc))
    print(f"{info['pdf']}: {info['pages']} pages, {len(info['chapters'])} pages of the book, "
          f"{info['fitted']} blocks shrunk to the column, {info['seconds']:.1f} s")
    for w in info["warnings"]:
        print("warning:", w)
    if info["blocked"]:
        print("blocked requests (not on this machine):", *info["blocked"], sep="\n  ")
    return 0


if __name__ == "__main__":
    sys.exit(main())
