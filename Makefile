# The two commands of the README:  make book   and   make test
# Everything they need (venv, Python packages, front-end assets) is set up on first use.

PYTHON  ?= python3
VENV    ?= .venv
BIN     := $(VENV)/bin
PY      := $(BIN)/python
STAMP   := $(VENV)/.requirements-installed
VENDOR  := _vendor/.installed
HTML    := _build/html/index.html
# the inline backend whatever MPLBACKEND the caller exported, so that every figure is in the book
JB      := MPLBACKEND=module://matplotlib_inline.backend_inline $(BIN)/jupyter-book build . -W -n --keep-going

.PHONY: help setup book test test-package test-notebooks test-book test-browser lab app reproduce bench clean

help:
	@echo "make book       build the handbook (sets up .venv and assets first) and print where to open it"
	@echo "make test       run every test: package, notebooks (nbval), book build with warnings as errors, browser"
	@echo "make lab        open the chapters in JupyterLab"
	@echo "make app        serve the chapters live with Voilà on http://127.0.0.1:8866"
	@echo "make reproduce  print the paper's numbers beside ours"
	@echo "make bench      print the benchmark figures (no pass/fail)"

$(STAMP): requirements.txt pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements.txt
	$(PY) -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (handbook)" >/dev/null
	touch $@

# Front-end assets served by the book itself (widget manager, require.js, MathJax): no CDN.
$(VENDOR): package.json package-lock.json
	npm ci --no-audit --no-fund --ignore-scripts --loglevel=error
	rm -rf _vendor && mkdir -p _vendor/widgets _vendor/mathjax
	cp node_modules/@jupyter-widgets/html-manager/dist/* _vendor/widgets/
	cp node_modules/requirejs/require.js _vendor/widgets/
	cp -r node_modules/mathjax/es5/tex-chtml.js node_modules/mathjax/es5/input node_modules/mathjax/es5/output \
	      node_modules/mathjax/es5/ui node_modules/mathjax/es5/a11y _vendor/mathjax/
	touch $@

setup: $(STAMP) $(VENDOR)

# _build/html is rebuilt from scratch (Sphinx does not overwrite changed static files);
# executed notebooks stay cached in _build/.jupyter_cache, so a rebuild is fast.
book: setup
	rm -rf _build/html
	$(JB)
	@echo
	@echo "The book is built: open file://$(CURDIR)/$(HTML)"
	@echo "(or serve it: $(PY) -m http.server -d _build/html 8000 --bind 127.0.0.1, then http://127.0.0.1:8000)"
	-@if [ -n "$$DISPLAY" ]; then $(PY) -m webbrowser -t "file://$(CURDIR)/$(HTML)" >/dev/null 2>&1; fi

test-package: setup
	$(PY) -m pytest tests -q --ignore=tests/browser

test-notebooks: setup
	MPLBACKEND=Agg $(PY) -m pytest --nbval-lax --nbval-current-env -p no:cacheprovider notebooks -q

test-book: setup
	rm -rf _build/html
	$(JB)

# Debian's chromium driven by Playwright (never a downloaded browser): every page offline, and Voilà live
test-browser: setup
	$(PY) -m pytest tests/browser -q

test: test-package test-notebooks test-book test-browser

lab: setup
	$(BIN)/jupyter lab notebooks

# The live teaching app: every chapter's interactive views with a live kernel, on this machine only
app: setup
	MPLBACKEND=module://matplotlib_inline.backend_inline $(BIN)/voila notebooks --no-browser --port=8866 --Voila.ip=127.0.0.1

reproduce: setup
	$(PY) -m suspension reproduce

bench: setup
	@for f in bench/*.py; do echo "== $$f"; $(PY) $$f; done

clean:
	rm -rf _build _vendor
