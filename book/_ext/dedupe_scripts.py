"""Sphinx extension: drop repeated <script> entries from each page.

sphinx-thebe adds its inline configuration (``const THEBE_JS_URL = …``) on every
``env-before-read-docs`` event; when Jupyter Book fires that event twice in one build the page
declares the constant twice and the browser logs a SyntaxError. Keeping the first copy of each
script (same file or body, any priority) fixes it without touching the extension.
"""


def _dedupe(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if not scripts:
        return
    seen, kept = set(), []
    for js in scripts:
        # the same file or inline body, whatever priority it was added with (inline scripts
        # arrive with filename None or "")
        key = (str(getattr(js, "filename", js) or ""), tuple(sorted(getattr(js, "attributes", {}).items())))
        if key not in seen:
            seen.add(key)
            kept.append(js)
    scripts[:] = kept


def setup(app):
    app.connect("html-page-context", _dedupe, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
