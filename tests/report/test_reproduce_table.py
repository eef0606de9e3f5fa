"""The reproduction report's text table and row checks (synthetic rows: no physics is run)."""

import pytest

from suspension.report.reproduce import COLUMNS, check_row
from suspension.report.tables import format_table

ROWS = [
    {"table": "II", "case": 1, "quantity": "max_stroke", "unit": "mm", "paper": 50.0, "computed": 49.269399,
     "deviation": -0.014612, "window": "start-up", "basis": "fitted", "fitted": {}},
    {"table": "experiment", "case": 1, "quantity": "load_resistance", "unit": "ohm", "paper": None,
     "computed": 0.392, "deviation": None, "window": "generator", "basis": "given"},
]


def test_table_reads_paper_ours_deviation_and_basis_in_fixed_columns():
    lines = format_table(ROWS, COLUMNS).splitlines()
    head = lines[0]
    assert head.startswith("table      case  quantity") and head.endswith("basis     window")
    assert lines[1] == "-" * len(head)
    # the right-aligned numbers end under their headers
    for name, text in (("paper", "50"), ("ours", "49.27"), ("dev", "-1.5%")):
        assert lines[2][:head.index(name) + len(name)].endswith(text)
    assert lines[3][:head.index("paper") + 5].endswith("—")  # no paper value
    assert lines[3][head.index("dev"):head.index("dev") + 3] == "   "  # no deviation either
    for line in lines[2:]:
        assert line[head.index("basis"):].split()[0] in ("fitted", "given")


@pytest.mark.parametrize("row, match", [
    ({"table": "x", "quantity": "q", "basis": "guessed"}, "basis"),
    ({"table": "x", "quantity": "q", "basis": "fitted"}, "fitted"),
])
def test_a_row_must_say_how_it_was_obtained(row, match):
    with pytest.raises(ValueError, match=match):
        check_row(row)
