"""Byte-mutation fuzzing of a good workbench file: every outcome is a correct read or a ValueError
that names the file (and the line, wherever the fault sits on one)."""

import csv
import io
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from suspension.rig.workbench import COLUMNS, read_measurement, write_measurement

ROWS = 24


def _good_bytes() -> bytes:
    t = np.arange(ROWS) * 2e-3
    data = {"time": t, "road": 0.008 * np.sin(20.6 * t), "acceleration": 1.5 * np.cos(20.6 * t),
            "force": 300.0 * np.sin(20.6 * t + 0.3)}
    buf = io.StringIO()
    buf.write("# drum run, 500 Hz\n")
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(list(data))
    for j in range(ROWS):
        w.writerow([f"{data[c][j]:.6g}" for c in data])
    return buf.getvalue().encode()


GOOD = _good_bytes()
WHOLE_FILE = ("the file is empty", "data rows; at least", "no such file")


def _reference_parse(raw: bytes):
    """An independent reading of what a correct parse must give (UTF-8 text, plain comma split)."""
    text = raw.decode("utf-8-sig") if not raw.startswith((b"\xff\xfe", b"\xfe\xff")) else raw.decode("utf-16")
    lines = [l for l in text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
             if l.strip() and not l.lstrip().startswith("#")]
    header = [h.strip() for h in lines[0].split(",")]
    cols = {c: header.index(c) for c in COLUMNS}
    return {c: np.array([float(l.split(",")[j]) for l in lines[1:]]) for c, j in cols.items()}


def _check(tmp_path, raw: bytes):
    path = tmp_path / "mutated.csv"
    path.write_bytes(raw)
    try:
        out = read_measurement(path)
    except ValueError as err:
        msg = str(err)
        assert msg.startswith(str(path)), msg
        assert "line" in msg or any(w in msg for w in WHOLE_FILE), msg
        return None
    # a read must be correct: finite, same lengths, strictly increasing time, and what the file says
    n = out["time"].size
    assert n >= 16 and all(v.size == n and np.all(np.isfinite(v)) for v in out.values())
    assert np.all(np.diff(out["time"]) > 0)
    if b'"' not in raw:  # quoting aside, a plain split must agree
        ref = _reference_parse(raw)
        for c in COLUMNS:
            np.testing.assert_array_equal(out[c], ref[c])
    return out


@settings(max_examples=300, deadline=2000, derandomize=True, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.tuples(st.integers(0, len(GOOD) - 1), st.integers(0, 255), st.sampled_from(["set", "insert", "delete"])),
                min_size=1, max_size=4))
def test_byte_mutations(tmp_path, edits):
    raw = bytearray(GOOD)
    for pos, byte, op in edits:
        pos = min(pos, len(raw) - 1)
        if op == "set":
            raw[pos] = byte
        elif op == "insert":
            raw.insert(pos, byte)
        elif len(raw) > 1:
            del raw[pos]
    _check(tmp_path, bytes(raw))


def test_good_file_reads(tmp_path):
    out = _check(tmp_path, GOOD)
    assert out is not None and out["time"].size == ROWS


def test_excel_bom_is_accepted(tmp_path):
    out = _check(tmp_path, b"\xef\xbb\xbf" + GOOD)
    assert out is not None and out["time"].size == ROWS


def test_utf16_with_bom_is_read(tmp_path):
    out = _check(tmp_path, GOOD.decode().encode("utf-16"))
    assert out is not None and out["force"][3] == pytest.approx(300.0 * math.sin(20.6 * 6e-3 + 0.3), rel=1e-5)


def test_latin1_names_file_and_line(tmp_path):
    raw = GOOD.replace(b"# drum run", "# Trommel-Lauf bei 20 \u00b0C".encode("latin-1"))
    path = tmp_path / "latin.csv"
    path.write_bytes(raw)
    with pytest.raises(ValueError, match=r"latin\.csv, line 1, column \d+: byte 0xb0 is not UTF-8"):
        read_measurement(path)


def test_duplicated_column_is_refused(tmp_path):
    path = tmp_path / "dup.csv"
    path.write_text("time,road,acceleration,force,time\n" + "".join(f"{k},0,0,0,{k}\n" for k in range(20)))
    with pytest.raises(ValueError, match="line 1: the header names column.*time.*more than once"):
        read_measurement(path)


def test_huge_field_names_file_and_line(tmp_path):
    path = tmp_path / "huge.csv"
    path.write_text("time,road,acceleration,force\n" + "".join(f"{k},0,0,0\n" for k in range(20))
                    + "20,0,0," + "1" * 200_000 + "\n")
    with pytest.raises(ValueError, match=r"huge\.csv, line 22"):
        read_measurement(path)


@pytest.mark.parametrize("bad", [None, 3.0, b"file.csv", ["a.csv"]])
def test_path_must_be_a_path(bad):
    with pytest.raises(ValueError, match="path"):
        read_measurement(bad)


def test_time_error_names_the_line(tmp_path):
    path = tmp_path / "t.csv"
    write_measurement(path, {"time": np.r_[np.arange(10.0), 5.0, np.arange(11.0, 20.0)], "road": np.zeros(20),
                             "acceleration": np.zeros(20), "force": np.zeros(20)}, comment="one comment")
    with pytest.raises(ValueError, match=r"line 13: time does not increase"):
        read_measurement(path)
