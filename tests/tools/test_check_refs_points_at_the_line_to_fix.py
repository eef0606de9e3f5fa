"""tools/check_refs.py: each unresolved reference of a build log, mapped to the file and line to fix."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("check_refs", ROOT / "tools" / "check_refs.py")
check_refs = importlib.util.module_from_spec(_spec)
sys.modules["check_refs"] = check_refs  # dataclasses look their module up there
_spec.loader.exec_module(check_refs)

MODULE = '''"""A module."""


def f(x):
    """Uses :func:`missing_helper` once."""
'''


def _book(tmp_path: Path) -> Path:
    (tmp_path / "suspension" / "vehicle").mkdir(parents=True)
    (tmp_path / "suspension" / "vehicle" / "road.py").write_text(MODULE, encoding="utf-8")
    (tmp_path / "notebooks").mkdir()
    return tmp_path


def test_an_api_page_warning_points_at_the_source_line_that_names_the_target(tmp_path):
    root = _book(tmp_path)
    log = (f"\x1b[91m{root}/book/api/suspension/vehicle/road/index.rst:12: WARNING: py:func reference target "
           "not found: missing_helper [ref.func]\x1b[39;49;00m\n")
    assert check_refs.parse(log, root) == [check_refs.Unresolved("suspension/vehicle/road.py", 5, "py:func",
                                                                 "missing_helper")]


def test_chapter_warnings_keep_their_path_and_repeats_are_listed_once(tmp_path):
    root = _book(tmp_path)
    line = (f"{root}/notebooks/01-requirements.ipynb:3: WARNING: 'myst' cross-reference target not found: "
            "'suspension.vehicle.nothing' [myst.xref_missing]")
    other = f"{root}/book/intro.md:7: WARNING: undefined label: 'no-such-label' [ref.ref]"
    refs = check_refs.parse("\n".join([line, line, other, "WARNING: something else entirely"]), root)
    assert refs == [check_refs.Unresolved("book/intro.md", 7, "undefined label", "no-such-label"),
                    check_refs.Unresolved("notebooks/01-requirements.ipynb", 3, "myst", "suspension.vehicle.nothing")]


def test_the_tool_exits_1_when_a_reference_is_unresolved_and_0_when_none_is(tmp_path, capsys):
    root = _book(tmp_path)
    log = tmp_path / "build.log"
    log.write_text(f"{root}/book/intro.md:7: WARNING: py:class reference target not found: Road [ref.class]\n")
    assert check_refs.main([str(log), "--root", str(root)]) == 1
    assert "book/intro.md:7: py:class Road" in capsys.readouterr().out
    log.write_text("build succeeded.\n")
    assert check_refs.main([str(log), "--root", str(root)]) == 0


def test_a_docstring_bar_pair_read_as_a_substitution_points_at_its_line(tmp_path):
    root = _book(tmp_path)
    (root / "suspension" / "vehicle" / "road.py").write_text('"""Road."""\n\n\ndef g():\n    """The |x| of it."""\n')
    log = (f'{root}/book/api/suspension/vehicle/road/index.rst:9:<autosummary>:1: ERROR: Undefined substitution '
           'referenced: "x".')
    assert check_refs.parse(log, root) == [check_refs.Unresolved("suspension/vehicle/road.py", 5, "substitution", "x")]
