"""The reproduction report: the paper's numbers beside ours, each saying how it was obtained.

``python -m suspension reproduce`` prints a table; ``--json`` prints a list of rows
``{"table", "case", "quantity", "unit", "paper", "computed", "deviation", "window", "basis"[, "fitted"]}``.
``deviation`` is ``computed/paper - 1``. ``basis`` is one of

* ``predicted`` — only the paper's inputs and physics went in;
* ``fitted`` — a parameter was tuned to the paper; ``fitted`` then names it:
  ``{"parameter", "value", "unit", "rows"}`` (the rows it was fitted to);
* ``given`` — the paper's own value fed back in (an input, not a result);
* ``design`` — a choice of ours (for example rounding to an E12 resistor).

The rows come from the report modules of each domain (:mod:`~suspension.report.vehicle`,
:mod:`~suspension.report.machine`, :mod:`~suspension.report.drive`, :mod:`~suspension.report.rig`); this module
collects, checks and formats them.
"""

from __future__ import annotations

from collections.abc import Callable

from . import tables
from .drive import converter_rows
from .machine import table_v_rows
from .rig import workbench_rows
from .tables import Column, Row, format_table
from .vehicle import requirements_rows, ride_rows

BASES = ("predicted", "fitted", "given", "design")

SECTIONS: list[tuple[str, Callable[[], list[Row]]]] = [
    ("requirements", requirements_rows),
    ("actuator FEA", table_v_rows),
    ("converter", converter_rows),
    ("workbench", workbench_rows),
    ("ride", ride_rows),
]
"""(section, row producer) in report order; later chapters append theirs."""

COLUMNS = (
    Column("table", width=11),
    Column("case", width=4, align=">", sep=""),
    Column("quantity", width=24),
    Column("unit", width=6, sep=""),
    Column("paper", width=10, align=">", sep="", fmt=lambda v: "—" if v is None else f"{v:.4g}"),
    Column("computed", "ours", width=12, align=">", sep="", fmt=".4g"),
    Column("deviation", "dev", width=9, align=">", sep="", fmt=lambda v: "" if v is None else f"{100 * v:+.1f}%"),
    Column("basis", width=10),
    Column("window", sep=""),
)
"""The printed table — paper and ours to 4 significant digits, the deviation in percent."""


def check_row(row: Row) -> Row:
    """Raise ``ValueError`` unless ``row`` states a valid basis (and what was fitted, when fitted)."""
    basis = row.get("basis")
    if basis not in BASES:
        raise ValueError(f"row {row.get('table')}/{row.get('quantity')}: basis must be one of {BASES}, got {basis!r}")
    if basis == "fitted" and not isinstance(row.get("fitted"), dict):
        raise ValueError(f"row {row.get('table')}/{row.get('quantity')}: a fitted row must name what was fitted")
    return row


def report() -> list[Row]:
    """Every row of the reproduction report."""
    return [check_row(r) for _, rows in SECTIONS for r in rows()]


def main(as_json: bool = False) -> str:
    """The ``python -m suspension reproduce`` report: a text table, or JSON rows with ``as_json``."""
    rows = report()
    return tables.as_json(rows) if as_json else format_table(rows, COLUMNS)
