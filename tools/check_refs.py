"""List every unresolved cross-reference of a book build, with the source file and line to fix it in.

A build with ``-n`` (nitpicky) warns for each ``:func:``/``:class:``/``:mod:``... role, and each type in a
signature, whose target it cannot find. The API pages are generated (sphinx-autoapi writes
``book/api/<module path>/index.rst``), so this tool maps each such warning back to the module it was
generated from and to the first line there that names the target; chapter and page warnings keep their
own path and line.

Usage::

    make book 2>&1 | tee _build/book.log      # or: jupyter-book build . -W -n --keep-going > _build/book.log 2>&1
    python tools/check_refs.py _build/book.log [--json]

Prints one line per reference, ``file:line: role target``, grouped by file, then a count per role; exits 1
when any reference is unresolved (0 when none, so it can gate a build).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections import Counter
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
API_ROOT = "book/api"  # autoapi_root in _config.yml
ANSI = re.compile(r"\x1b\[[0-9;]*m")
# Sphinx: "<path>:<line>: WARNING: py:func reference target not found: <target> [ref.func]"
PY_REF = re.compile(r"^(?P<path>.*?):(?P<line>\d+)?:? WARNING: (?P<role>[\w:]+) reference target not found: "
                    r"(?P<target>.+?)(?: \[ref\.\w+\])?$")
# MyST: "<path>:<line>: WARNING: 'myst' cross-reference target not found: '<target>' [myst.xref_missing]"
MYST_REF = re.compile(r"^(?P<path>.*?):(?P<line>\d+)?:? WARNING: '?(?P<role>\w+)'? cross-reference target not "
                      r"found: '(?P<target>[^']+)'")
# "undefined label: '<target>'" (std:ref) and "unknown document: '<target>'" (std:doc)
STD_REF = re.compile(r"^(?P<path>.*?):(?P<line>\d+)?:? WARNING: (?P<role>undefined label|unknown document): "
                     r"'?(?P<target>[^'\[]+?)'?(?: \[ref\.\w+\])?$")

# reST reads "|x|" in a docstring as a substitution: "ERROR: Undefined substitution referenced: "x"."
SUBST = re.compile(r'^(?P<path>.*?):(?P<line>\d+)?(?::<\w+>:\d+)?:? ERROR: Undefined (?P<role>substitution) '
                   r'referenced: "(?P<target>.+)"\.?$')


@dataclass(frozen=True)
class Unresolved:
    """One unresolved reference: where to fix it (``file``, ``line``; 0 if not found), its role and target."""

    file: str
    line: int
    role: str
    target: str


def source_of(path: str, line: int, target: str, root: Path = ROOT, substitution: bool = False) -> tuple[str, int]:
    """The file (relative to ``root``) and line to fix for a warning at ``path``:``line`` about ``target``.

    A generated API page ``book/api/suspension/a/b/index.rst`` maps to ``suspension/a/b.py`` (or
    ``suspension/a/b/__init__.py``), at the first line that names the target's last component (for a
    ``substitution``, the first line with ``|target|``, which reST reads as one: write it as a literal).
    """
    p = Path(path)
    try:
        rel = p.resolve().relative_to(root.resolve()).as_posix()
    except ValueError:
        rel = p.as_posix()
    if not rel.startswith(API_ROOT + "/"):
        return rel, line
    parts = Path(rel[len(API_ROOT) + 1:]).with_suffix("").parts
    parts = parts[:-1] if parts and parts[-1] == "index" else parts
    candidates = [Path(*parts).with_suffix(".py"), Path(*parts, "__init__.py")] if parts else []
    module = next((c for c in candidates if (root / c).is_file()), None)
    if module is None:
        return rel, line
    name = target.split(".")[-1].strip("`~ ")
    pattern = re.escape(f"|{target}|") if substitution else rf"(?<![\w.]){re.escape(name)}(?!\w)"
    for i, text in enumerate((root / module).read_text(encoding="utf-8").splitlines(), start=1):
        if re.search(pattern, text):
            return module.as_posix(), i
    return module.as_posix(), 0


def parse(log: str, root: Path = ROOT) -> list[Unresolved]:
    """Every unresolved reference in a build's output ``log``, without repeats, sorted by file and line."""
    found = set()
    for raw in log.splitlines():
        text = ANSI.sub("", raw).strip()
        m = PY_REF.match(text) or MYST_REF.match(text) or STD_REF.match(text) or SUBST.match(text)
        if not m:
            continue
        line = int(m.group("line") or 0)
        target = m.group("target").strip()
        file, src_line = source_of(m.group("path"), line, target, root, m.group("role") == "substitution")
        found.add(Unresolved(file, src_line, m.group("role"), target))
    return sorted(found, key=lambda u: (u.file, u.line, u.role, u.target))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("log", nargs="?", help="the build's captured output (default: standard input)")
    ap.add_argument("--json", action="store_true", help="print a JSON list of {file, line, role, target}")
    ap.add_argument("--root", type=Path, default=ROOT, help="the book's root folder (default: this repository)")
    args = ap.parse_args(argv)
    text = Path(args.log).read_text(encoding="utf-8", errors="replace") if args.log else sys.stdin.read()
    refs = parse(text, args.root)
    if args.json:
        print(json.dumps([asdict(u) for u in refs], indent=1))
        return 1 if refs else 0
    current = None
    for u in refs:
        if u.file != current:
            current = u.file
            print(f"\n{u.file}")
        print(f"  {u.file}:{u.line}: {u.role} {u.target}")
    counts = Counter(u.role for u in refs)
    print(f"\n{len(refs)} unresolved reference(s) in {len({u.file for u in refs})} file(s)"
          + (": " + ", ".join(f"{n} {role}" for role, n in counts.most_common()) if refs else ""))
    return 1 if refs else 0


if __name__ == "__main__":
    sys.exit(main())
