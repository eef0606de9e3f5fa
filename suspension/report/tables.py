"""Command-line tables and JSON rows, shared by every report.

A *row* is a ``dict`` of plain values (numbers, strings, ``None``, nested dicts or lists for JSON); a
report is a list of rows. The API:

* ``Column(field, header=None, fmt="", width=None, align="<", missing="", sep=None)`` — how one field is
  shown: ``fmt`` is a format spec (``".4g"``) or a callable ``value -> str``; ``missing`` is shown for an
  absent or ``None`` value (a callable ``fmt`` receives ``None`` itself and decides); ``width`` is the
  column's width in characters (``None``: the widest cell or header); ``align`` is ``"<"`` or ``">"``;
  ``sep`` the text before this column (``None``: the table's ``sep``; the first column has none).
* ``format_table(rows, fields, sep="  ", rule="-")`` — the rows as an aligned text table: a header line,
  a rule as long as the header (``rule=""``: none), one line per row; trailing spaces are stripped.
  ``fields`` is a sequence of field names or :class:`Column`\\ s (a name is ``Column(name)``).
* ``as_json(rows, fields=None, ensure_ascii=True)`` — the rows as a JSON list (indent 1), each row reduced
  to ``fields`` in that order when given (a missing field raises ``ValueError``).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass

Row = dict[str, object]


@dataclass(frozen=True)
class Column:
    """How one field of the rows is shown in a text table (see the module docstring)."""

    field: str
    header: str | None = None
    fmt: str | Callable[[object], str] = ""
    width: int | None = None
    align: str = "<"
    missing: str = ""
    sep: str | None = None

    def __post_init__(self):
        if self.align not in ("<", ">"):
            raise ValueError(f"align must be '<' or '>', got {self.align!r}")
        if self.width is not None and self.width < 0:
            raise ValueError(f"width must be ≥ 0, got {self.width}")

    @property
    def title(self) -> str:
        return self.field if self.header is None else self.header

    def cell(self, row: Row) -> str:
        """The text of this column for ``row``."""
        value = row.get(self.field)
        if callable(self.fmt):
            return self.fmt(value)
        if value is None:
            return self.missing
        return format(value, self.fmt)


def _columns(fields: Sequence[str | Column]) -> list[Column]:
    if isinstance(fields, str) or not len(fields):
        raise ValueError("fields must be a non-empty sequence of field names or Columns")
    cols = [Column(f) if isinstance(f, str) else f for f in fields]
    if not all(isinstance(c, Column) for c in cols):
        raise ValueError("fields must hold field names or Columns")
    return cols


def format_table(rows: Sequence[Row], fields: Sequence[str | Column], sep: str = "  ", rule: str = "-") -> str:
    """``rows`` as an aligned text table: header, rule, one line per row (see the module docstring)."""
    cols = _columns(fields)
    cells = [[c.cell(r) for c in cols] for r in rows]
    widths = [c.width if c.width is not None else max([len(c.title)] + [len(line[i]) for line in cells])
              for i, c in enumerate(cols)]

    def line(texts: Sequence[str]) -> str:
        out = []
        for i, (c, t) in enumerate(zip(cols, texts)):
            if i:
                out.append(sep if c.sep is None else c.sep)
            out.append(f"{t:{c.align}{widths[i]}}")
        return "".join(out).rstrip()

    head = line([c.title for c in cols])
    lines = [head] + ([rule * len(head)] if rule else []) + [line(t) for t in cells]
    return "\n".join(lines)


def as_json(rows: Sequence[Row], fields: Sequence[str] | None = None, ensure_ascii: bool = True) -> str:
    """``rows`` as a JSON list (indent 1), each reduced to ``fields`` (in that order) when given."""
    if fields is not None:
        missing = sorted({f for r in rows for f in fields if f not in r})
        if missing:
            raise ValueError(f"rows lack the fields {missing}")
        rows = [{f: r[f] for f in fields} for r in rows]
    return json.dumps(list(rows), indent=1, ensure_ascii=ensure_ascii)
