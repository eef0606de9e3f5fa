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


def test_table_shows_the_text_and_in_the_book_an_html_table_of_the_same_cells(monkeypatch):
    import html as _html
    import re

    from suspension.report.tables import BOOK_OUTPUTS, table

    t = table(ROWS, ["name", Column("x", fmt=".3g", align=">", missing="n/a"), Column("n", align=">")])
    assert str(t) == format_table(ROWS, ["name", Column("x", fmt=".3g", align=">", missing="n/a"),
                                         Column("n", align=">")])
    monkeypatch.delenv(BOOK_OUTPUTS, raising=False)
    assert t._repr_mimebundle_() == {"text/plain": t.text}  # what nbval compares: text only
    monkeypatch.setenv(BOOK_OUTPUTS, "1")
    page = t._repr_mimebundle_()["text/html"]
    cells = re.findall(r'<td([^>]*)>(.*?)</td>', page)
    assert [_html.unescape(c) for _, c in cells] == [x for r in t.rows for x in r]
    assert len(cells) == len(ROWS) * 3
    # every value carries its column's header, numbers are marked for right alignment
    assert all(f'data-label="{h}"' in a for (a, _), h in zip(cells, ["name", "x", "n"] * len(ROWS)))
    assert ["hb-num" in a for a, _ in cells] == [False, True, True, False, False, True]  # "n/a" is text


def test_frame_table_keeps_pandas_text_and_formatting():
    pd = pytest.importorskip("pandas")
    from suspension.report.tables import frame_table

    frame = pd.DataFrame({"class": ["A", "A", "B"], "v": [30, 50, 30], "a_w (m/s²)": [0.1724, 0.2, None]})
    frame = frame.set_index(["class", "v"])
    t = frame_table(frame, na_rep="—")
    assert t.text == frame.to_string(na_rep="—")
    assert t.header == ("class", "v", "a_w (m/s²)")
    assert t.label_columns == 2
    # the same digits as the text, every index level on every row
    assert t.rows == (("A", "30", "0.1724"), ("A", "50", "0.2000"), ("B", "30", "—"))
    assert frame_table(frame.reset_index(), index=False).header == ("class", "v", "a_w (m/s²)")
    with pytest.raises(ValueError, match="frame"):
        frame_table([1, 2])


def test_frame_table_takes_a_series_as_one_column():
    pd = pytest.importorskip("pandas")
    from suspension.report.tables import frame_table

    s = pd.Series({"a (m)": 1.5, "b": 2.25}, name="value")
    t = frame_table(s)
    assert t.text == s.to_string()
    assert t.header == ("", "value") and t.rows == (("a (m)", "1.50"), ("b", "2.25"))
