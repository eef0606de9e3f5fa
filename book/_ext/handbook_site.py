"""Sphinx extension: what a web reader meets beyond the chapters' content.

* The download menu's ".pdf" entry links to the real PDF of the whole book (``handbook.pdf`` at
  the site's root, made by ``make pdf`` from the built pages) instead of ``window.print()``.
* The site's ``index.html`` is a real page (title, chapters, PDF) that then forwards to the
  introduction, instead of the bare redirect Jupyter Book writes.
* Search snippets skip code cells, outputs and raw LaTeX (``_static/handbook-search.js``).
* The chapters' kernels run with ``SUSPENSION_BOOK_OUTPUTS=1``
  (:data:`suspension.report.tables.BOOK_OUTPUTS`): their tables come also as HTML that a phone shows
  row by row, and every figure too wide for a phone comes also drawn at phone width, as a
  ``<picture>`` whose phone source a narrow screen loads. The inline PNGs of those pictures are
  written out as files of ``_images/`` (a page loads only the one its screen uses).
"""

from __future__ import annotations

import base64
import hashlib
import html
import os
import re
from pathlib import Path

from suspension.report.tables import BOOK_OUTPUTS

PDF_NAME = "handbook.pdf"


def _pdf_button(app, pagename, templatename, context, doctree):
    pathto = context.get("pathto")
    if pathto is None:
        return
    for group in context.get("header_buttons", []):
        for b in group.get("buttons", []) if isinstance(group, dict) else []:
            if b.get("label") == "download-pdf-button":
                b.update({"type": "link", "url": pathto(PDF_NAME, 1), "text": ".pdf (whole book)",
                          "tooltip": "Download the whole book as one PDF", "javascript": None})
                b.pop("javascript", None)


def _search_script(app, pagename, templatename, context, doctree):
    if pagename == "search":
        app.add_js_file("handbook-search.js")  # after searchtools.js in the page


def _index_page(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    out = Path(app.outdir)
    root = app.config.root_doc
    title = html.escape(app.config.html_title or app.config.project or "")
    env = app.env
    items = []

    docs = []
    seen = set()

    def walk(doc):
        for ref in env.toctree_includes.get(doc, []):
            if ref not in seen:
                seen.add(ref)
                docs.append(ref)
                walk(ref)

    walk(root)
    for d in [root, *docs]:
        t = env.titles.get(d)
        label = html.escape(t.astext()) if t is not None else d
        items.append(f'<li><a href="{d}.html">{label}</a></li>')
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<meta http-equiv="refresh" content="3; url={root}.html">
<link rel="icon" href="_static/favicon.svg">
<style>body{{font-family:system-ui,sans-serif;max-width:40em;margin:2em auto;padding:0 1em;line-height:1.5}}</style>
</head><body>
<h1>{title}</h1>
<p>An interactive engineering handbook: every number of the paper it follows, recomputed by a tested
Python package. The book opens at <a href="{root}.html">the introduction</a> in a moment.</p>
<ul>{''.join(items)}</ul>
<p><a href="{PDF_NAME}">The whole book as one PDF</a></p>
</body></html>
"""
    (out / "index.html").write_text(page, encoding="utf-8")


#: an inline PNG of a <picture> (suspension.views.style.picture_html): its attribute and its data
_INLINE_PNG = re.compile(r'(src|srcset)="data:image/png;base64,([A-Za-z0-9+/=]+)"')


def _picture_files(app, exception):
    """Write each inline PNG of the pages' <picture> elements as a file of ``_images`` (named by its
    hash, as myst-nb names the figures) and point the page at it."""
    if exception is not None or app.builder.format != "html":
        return
    out = Path(app.outdir)
    images = out / "_images"
    images.mkdir(exist_ok=True)
    for page in out.rglob("*.html"):
        text = page.read_text(encoding="utf-8")
        if 'class="hb-picture"' not in text:
            continue
        prefix = "../" * (len(page.relative_to(out).parts) - 1)

        def to_file(m, _prefix=prefix):
            data = base64.b64decode(m.group(2))
            name = hashlib.sha256(data).hexdigest() + ".png"
            target = images / name
            if not target.exists():
                target.write_bytes(data)
            return f'{m.group(1)}="{_prefix}_images/{name}"'

        parts = re.split(r'(<picture class="hb-picture">.*?</picture>)', text, flags=re.S)
        parts = [_INLINE_PNG.sub(to_file, x) if x.startswith('<picture class="hb-picture">') else x for x in parts]
        page.write_text("".join(parts), encoding="utf-8")


def setup(app):
    os.environ[BOOK_OUTPUTS] = "1"  # inherited by the kernels that execute the chapters
    app.connect("html-page-context", _pdf_button, priority=600)  # after sphinx-book-theme's buttons (500)
    app.connect("html-page-context", _search_script)
    app.connect("build-finished", _index_page, priority=900)
    app.connect("build-finished", _picture_files, priority=800)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
