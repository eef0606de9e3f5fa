"""Fixtures for the browser checks: the built site served on 127.0.0.1, Debian's Chromium driven
by Playwright (never a downloaded browser), and every request that would leave 127.0.0.1 blocked
and recorded."""

from __future__ import annotations

import functools
import http.server
import os
import shutil
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
# the built site under test: _build/html, or another build (HANDBOOK_SITE=/tmp/site_build/_build/html)
SITE = Path(os.environ.get("HANDBOOK_SITE", ROOT / "_build" / "html"))
# the table of contents the site was built from (HANDBOOK_TOC), for the reading order and numbering
TOC = Path(os.environ.get("HANDBOOK_TOC", ROOT / "_toc.yml"))
# screenshots of every page at 1400 and 390 px, for a person to look at
SHOTS = Path(os.environ.get("HANDBOOK_SCREENSHOTS", SITE.parent / "screenshots"))
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="session")
def site_url():
    if not (SITE / "index.html").is_file():
        pytest.fail(f"the book is not built: {SITE}/index.html is missing (run `make book` first)")
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):  # keep the test output clean
            pass

    handler = functools.partial(Quiet, directory=str(SITE))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", _free_port()), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()


@pytest.fixture(scope="session")
def chromium():
    from playwright.sync_api import sync_playwright

    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} not found: install Debian's chromium (apt-get install chromium)")
    with sync_playwright() as p:  # Playwright gives the browser a new, empty profile directory
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()


class Page:
    """A page with its console errors and the requests that tried to leave 127.0.0.1."""

    def __init__(self, browser, width: int = 1280, height: int = 900):
        self.context = browser.new_context(viewport={"width": width, "height": height})
        self.page = self.context.new_page()
        self.errors: list[str] = []
        self.external: list[str] = []
        self.failed: list[str] = []
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("requestfailed", lambda r: self.failed.append(r.url))
        self.page.on("response", lambda r: self.failed.append(f"{r.status} {r.url}") if r.status >= 400 else None)

        def route(r):
            url = r.request.url
            if url.startswith(("http://127.0.0.1", "data:", "blob:", "about:")):
                r.continue_()
            else:
                self.external.append(url)
                r.abort()

        self.context.route("**/*", route)

    def close(self):
        self.context.close()


@pytest.fixture
def site_page(chromium):
    p = Page(chromium)
    yield p
    p.close()


@pytest.fixture(scope="session")
def voila_url(tmp_path_factory):
    """The classroom app's chapter 1 (as `make app` generates and serves it) in Voilà on 127.0.0.1
    with a live kernel (its log is printed if a test fails)."""
    port = _free_port()
    app_dir = tmp_path_factory.mktemp("app")
    subprocess.run([sys.executable, str(ROOT / "tools" / "make_app.py"), "--out", str(app_dir),
                    str(ROOT / "notebooks" / "01-requirements.ipynb")], check=True, stdout=subprocess.DEVNULL)
    exe = shutil.which("voila", path=str(Path(sys.executable).parent)) or "voila"
    log = open(tmp_path_factory.mktemp("voila") / "voila.log", "w+")
    proc = subprocess.Popen([exe, str(app_dir / "01-requirements.ipynb"), "--no-browser", f"--port={port}",
                             "--Voila.ip=127.0.0.1", "--template=handbook"],
                            stdout=log, stderr=subprocess.STDOUT,
                            env={**os.environ, "MPLBACKEND": "module://matplotlib_inline.backend_inline",
                                 "JUPYTER_PATH": str(ROOT / "tools" / "app_template")})
    url = f"http://127.0.0.1:{port}"
    deadline = time.time() + 60
    while time.time() < deadline:
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=1):
                break
        except OSError:
            time.sleep(0.3)
    else:
        proc.kill()
        pytest.fail("Voilà did not start")
    yield url, log
    proc.terminate()
    try:
        proc.wait(10)
    except subprocess.TimeoutExpired:
        proc.kill()


KNOWN_DEFECTS: dict[str, str] = {}
"""Checks that fail today for a stated, open defect: each runs and is reported as xfail with its reason (an
unexpected pass is reported too), so that it is seen until fixed; remove an entry when its page is fixed."""


def pytest_collection_modifyitems(config, items):
    for item in items:
        key = item.nodeid.split("tests/browser/", 1)[-1]
        if key in KNOWN_DEFECTS:
            item.add_marker(pytest.mark.xfail(reason=KNOWN_DEFECTS[key], strict=False))
