"""The site's tools: the classroom app's MyST-to-Markdown conversion and view selection, and the
idempotent Colab install cell."""

import importlib.util
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _load(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


make_app = _load("make_app")
colab_cell = _load("colab_cell")


def test_myst_roles_become_plain_text():
    md = make_app.myst_to_markdown(
        "As {cite:t}`martins2006` show in {numref}`fig-x`, see {numref}`Fig. %s <fig-y>` and "
        "{eq}`eq-force`; also {cite:p}`karnopp1974,hrovat1997`.")
    assert "{" not in md and "`" not in md
    assert "Martins et al. (2006)" in md and "(Karnopp et al., 1974; Hrovat, 1997)" in md
    assert "Fig." in md


def test_solutions_figures_and_glue_are_dropped():
    src = """(sec-x)=
## Title

The peak is {glue:text}`peak:.1f` N. The rest stays.

:::{exercise}
:label: ex-1
Compute the peak.
:::

:::{solution} ex-1
:class: dropdown
It is 42.
:::

```{figure} a.png
:name: fig-a
Caption.
```

```{note}
Keep me.
```

$$ x = 1 $$ (eq-x)
"""
    md = make_app.myst_to_markdown(src)
    assert "It is 42" not in md and "Caption" not in md and "(sec-x)=" not in md
    assert "The peak is" not in md and "The rest stays." in md
    assert "**Exercise.** Compute the peak." in md and "**Note.** Keep me." in md
    assert "(eq-x)" not in md and "$$ x = 1 $$" in md


def test_live_views_selected_not_static_ones():
    assert make_app.is_live_view("transmissibility_explorer()")
    assert not make_app.is_live_view("drive_static()")
    assert not make_app.is_live_view("precomputed_explorer(render, axes)")


def test_app_notebook_keeps_views_and_their_dependencies():
    nb = {"metadata": {}, "cells": [
        {"cell_type": "markdown", "source": "# Chapter\n\nIntro {cite:t}`martins2006`."},
        {"cell_type": "code", "source": "import numpy as np\nfrom x import y_explorer\nheavy = np.ones(3)"},
        {"cell_type": "code", "source": "params = 3"},
        {"cell_type": "code", "source": "unused = heavy * 2"},
        {"cell_type": "markdown", "source": "Move the slider."},
        {"cell_type": "code", "source": "y_explorer(params)"}]}
    app = make_app.build_app_notebook(nb, "01-x")
    code = [c["source"] for c in app["cells"] if c["cell_type"] == "code"]
    # the imports are cut to the names the kept cells use: numpy served only the dropped computation
    assert "from x import y_explorer" in code[0] and "numpy" not in code[0] and "heavy" not in code[0]
    assert "params = 3" in code and "y_explorer(params)" in code
    assert not any("unused" in c for c in code)
    md = [c["source"] for c in app["cells"] if c["cell_type"] == "markdown"]
    assert md[0].startswith("# Chapter") and "Move the slider." in md


def test_colab_cell_is_idempotent_and_follows_the_config(tmp_path):
    src = ROOT / "notebooks" / "01-requirements.ipynb"
    nb = tmp_path / src.name
    data = json.loads(src.read_text(encoding="utf-8"))  # the chapter without its cell, as before the tool ran
    data["cells"] = [c for c in data["cells"] if c.get("id") != colab_cell.CELL_ID]
    n_cells = len(data["cells"])
    nb.write_text(json.dumps(data, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    url, branch = colab_cell.repository()
    cell = colab_cell.make_cell(url, branch)
    assert colab_cell.apply(nb, cell) is True
    first = nb.read_text(encoding="utf-8")
    assert colab_cell.apply(nb, cell) is False and nb.read_text(encoding="utf-8") == first
    data = json.loads(first)
    c0 = data["cells"][0]
    assert c0["id"] == colab_cell.CELL_ID and "remove-cell" in c0["metadata"]["tags"]
    assert f"git+{url}.git@{branch}" in c0["source"] and '"google.colab" in sys.modules' in c0["source"]
    assert len(data["cells"]) == n_cells + 1
    # the cell does nothing outside Colab
    exec(compile(c0["source"], "colab-cell", "exec"), {})
    # a new repository setting replaces the cell rather than adding a second one
    colab_cell.apply(nb, colab_cell.make_cell("https://github.com/fork/handbook", "dev"))
    data = json.loads(nb.read_text(encoding="utf-8"))
    assert sum(c.get("id") == colab_cell.CELL_ID for c in data["cells"]) == 1
    assert "fork/handbook.git@dev" in data["cells"][0]["source"]


def test_every_chapter_carries_the_colab_cell_the_tool_writes():
    """Each chapter's Colab cell installs what the chapters import (the ``book`` extra), as tools/colab_cell.py
    writes it for the configured repository: a chapter edited by hand or left behind by the tool fails here."""
    url, branch = colab_cell.repository()
    expected = colab_cell.cell_source(url, branch)
    assert "suspension[book] @ git+" in expected
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        cells = json.loads(nb.read_text(encoding="utf-8"))["cells"]
        colab = [c for c in cells if c.get("id") == colab_cell.CELL_ID]
        assert len(colab) == 1, f"{nb.name}: {len(colab)} Colab cells"
        assert "".join(colab[0]["source"]) == expected, f"{nb.name}: run tools/colab_cell.py"
