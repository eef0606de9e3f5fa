"""Insert (idempotently) a first code cell into every chapter notebook that installs the handbook's
package when the notebook runs on Google Colab, and does nothing anywhere else.

Colab opens one notebook from the repository without the rest of it: the ``suspension`` package
and its data are not there. The cell pip-installs the package from the repository named once in
``_config.yml`` (``repository.url`` and ``repository.branch``; a fork changes it there and reruns
this tool). Elsewhere (the book build, nbval, JupyterLab, Voilà, Binder) the package is already
installed and the cell only checks ``sys.modules``. The cell is tagged ``remove-cell`` so the
book does not show it.

Usage::

    python tools/colab_cell.py            # insert or update the cell in notebooks/*.ipynb
    python tools/colab_cell.py --check    # exit 1 if a notebook lacks the current cell
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CELL_ID = "colab-install"
MARKER = "# Colab only: install the handbook's package (nothing happens elsewhere)"


def repository(config: Path = ROOT / "_config.yml") -> tuple[str, str]:
    """``(url, branch)`` of ``repository:`` in the book's configuration."""
    import yaml  # PyYAML comes with Jupyter Book

    cfg = yaml.safe_load(config.read_text(encoding="utf-8"))
    repo = cfg.get("repository") or {}
    url, branch = repo.get("url"), repo.get("branch", "main")
    if not url:
        raise ValueError(f"{config}: repository.url is not set")
    return url.rstrip("/"), branch


def cell_source(url: str, branch: str) -> str:
    # the chapters need the views, control, design and myst-nb (glued numbers): the "book" extra
    spec = f"suspension[book] @ git+{url}.git@{branch}"
    return (f"{MARKER}\n"
            "import sys\n"
            "if \"google.colab\" in sys.modules:\n"
            "    import subprocess\n"
            f"    subprocess.run([sys.executable, \"-m\", \"pip\", \"install\", \"--quiet\", \"{spec}\"], check=True)\n"
            "    from google.colab import output\n"
            "    output.enable_custom_widget_manager()  # ipywidgets 8 views in Colab\n")


def make_cell(url: str, branch: str) -> dict:
    return {"cell_type": "code", "execution_count": None, "id": CELL_ID,
            "metadata": {"tags": ["remove-cell"]}, "outputs": [], "source": cell_source(url, branch)}


def apply(path: Path, cell: dict) -> bool:
    """Insert or refresh the cell in one notebook; returns whether the file changed."""
    text = path.read_text(encoding="utf-8")
    nb = json.loads(text)
    cells = nb["cells"]
    existing = [i for i, c in enumerate(cells) if c.get("id") == CELL_ID
                or "".join(c.get("source", "")).startswith(MARKER)]
    for i in reversed(existing):
        del cells[i]
    cells.insert(0, dict(cell))
    if (nb.get("nbformat"), nb.get("nbformat_minor", 0)) < (4, 5):
        nb["nbformat"], nb["nbformat_minor"] = 4, 5  # cell ids need nbformat 4.5
    new = json.dumps(nb, indent=1, ensure_ascii=False) + "\n"
    if new != text:
        path.write_text(new, encoding="utf-8")
        return True
    return False


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebooks", nargs="*", type=Path, help="default: notebooks/*.ipynb")
    ap.add_argument("--check", action="store_true", help="report notebooks without the current cell; change nothing")
    args = ap.parse_args(argv)
    paths = args.notebooks or sorted((ROOT / "notebooks").glob("*.ipynb"))
    cell = make_cell(*repository())
    missing = []
    for p in paths:
        nb = json.loads(p.read_text(encoding="utf-8"))
        first = nb["cells"][0] if nb["cells"] else {}
        current = first.get("id") == CELL_ID and "".join(first.get("source", "")) == cell["source"]
        if args.check:
            if not current:
                missing.append(p)
            continue
        print(f"{p.relative_to(ROOT) if p.is_relative_to(ROOT) else p}: {'updated' if apply(p, cell) else 'unchanged'}")
    if args.check and missing:
        print("without the current Colab cell:", *map(str, missing), sep="\n  ")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
