"""The shared report formatting: aligned text tables and JSON rows."""

import json

import pytest

from suspension.report.tables import Column, as_json, format_table

ROWS = [{"name": "a", "x": 1.23456, "n": 3}, {"name": "long name", "x": None, "n": 12}]


def test_table_aligns_columns_to_the_widest_cell_and_rules_the_header():
    text = format_table(ROWS, ["name", Column("x", fmt=".3g", align=">", missing="n/a"), Column("n", align=">")])
    assert text.splitlines() == ["name          x   n",
                                 "-------------------",
                                 "a          1.23   3",
                                 "long name   n/a  12"]


def test_fixed_widths_separators_and_callable_formats_are_honoured():
    cols = [Column("name", width=4), Column("x", "value", width=8, align=">", sep="|",
                                            fmt=lambda v: "—" if v is None else f"{100 * v:+.0f}%")]
    lines = format_table(ROWS, cols, rule="").splitlines()
    assert lines == ["name|   value", "a   |   +123%", "long name|       —"]  # a wider cell overflows, as f-strings do


def test_json_keeps_the_fields_in_order_and_rejects_missing_ones():
    assert json.loads(as_json(ROWS, ["n", "name"])) == [{"n": 3, "name": "a"}, {"n": 12, "name": "long name"}]
    assert list(json.loads(as_json(ROWS, ["n", "name"]))[0]) == ["n", "name"]
    assert json.loads(as_json(ROWS)) == ROWS
    assert "\\u2014" in as_json([{"s": "—"}]) and "—" in as_json([{"s": "—"}], ensure_ascii=False)
    with pytest.raises(ValueError, match="missing"):
        as_json(ROWS, ["name", "missing"])


@pytest.mark.parametrize("fields", [[], "name", [1]])
def test_bad_fields_raise(fields):
    with pytest.raises(ValueError, match="fields"):
        format_table(ROWS, fields)


def test_bad_column_raises():
    with pytest.raises(ValueError, match="align"):
        Column("x", align="^")
    with pytest.raises(ValueError, match="width"):
        Column("x", width=-1)
