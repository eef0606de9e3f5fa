"""Reproduction rows and tables of the vehicle chapters: paper Tables II and III (requirements, both
windows), Table III's comfort times (ISO 2631), the worst deviation of a set of rows, and the comfort and
coverage tables of chapter 5."""

from __future__ import annotations

import pandas as pd

from .. import paper
from ..vehicle.comfort import fit_boundary_level
from ..vehicle.requirements import START_UP_DURATION, WINDOWS, requirements_for, window_identifiability
from ..vehicle.ride import table_iii_exposures
from ..vehicle.road import table_ii_road, table_iii_road
from .tables import Row


def requirements_rows() -> list[Row]:
    """Rows of the reproduction report for paper Tables II and III, in both windows.

    ``basis``: the steady-state window is *predicted* from the paper's inputs alone; the start-up
    window's length (:data:`~suspension.vehicle.requirements.START_UP_DURATION`) was *fitted* to
    Table III's RMS rows. Stroke in mm, velocity m/s, force N, power W (the paper's units).
    """
    wf = window_identifiability()
    fit = {"parameter": "START_UP_DURATION", "value": START_UP_DURATION, "unit": "s",
           "rows": "Table III rms_force and rms_power, cases 1-3",
           "consistent_range": list(wf.consistent_range), "consistent_intervals": [list(i) for i in wf.consistent],
           "minima": [m[0] for m in wf.minima], "threshold": round(wf.threshold, 5),
           "criterion": "RMS relative deviation of the six rows within the printing noise of the tables"}
    rows: list[Row] = []
    cases = [("II", 1, table_ii_road(), paper.TABLE_II)] + [
        ("III", c, table_iii_road(c), paper.TABLE_III[c]) for c in (1, 2, 3)]
    for table, case, road, published in cases:
        for window in WINDOWS:
            req = requirements_for(road, window).as_dict()
            for quantity, value in published.items():
                if quantity not in paper.UNITS:
                    continue
                unit, scale = paper.UNITS[quantity]
                computed = req[quantity] * scale
                row = {"table": table, "case": case, "quantity": quantity, "unit": unit, "paper": value,
                       "computed": round(computed, 6), "deviation": round(computed / value - 1.0, 6),
                       "window": window, "basis": "predicted" if window == "steady-state" else "fitted"}
                if window == "start-up":
                    row["fitted"] = fit
                rows.append(row)
    return rows


def ride_rows() -> list[Row]:
    """Table III: reduced-comfort exposure time (h) by the literal reading of ISO 2631 (1985), band by band.
    ``basis`` *predicted*: the paper's roads and the standard's boundaries, nothing tuned."""
    rows = []
    for case, (_, e) in table_iii_exposures().items():
        pub = paper.TABLE_III[case]["comfort_time_h"]
        rows.append({"table": "III", "case": case, "quantity": "comfort_time", "unit": "h", "paper": round(pub, 5),
                     "computed": round(e.hours, 6), "deviation": round(e.hours / pub - 1, 6),
                     "window": "steady-state, ISO 2631" + (" (extrapolated)" if e.extrapolated else ""),
                     "basis": "predicted"})
    return rows


def worst_deviation(rows: list[Row], table: str, quantity: str, window: str = "start-up",
                    cases: tuple[int, ...] = (1, 2, 3)) -> float:
    """The largest ``|deviation|`` (%) from the paper among report ``rows`` (as :func:`requirements_rows` returns)
    of ``table`` and ``quantity`` in ``window`` over ``cases``; ``ValueError`` when no row matches."""
    devs = [abs(r["deviation"]) for r in rows if r["table"] == table and r["quantity"] == quantity
            and r["window"] == window and r["case"] in cases and r.get("deviation") is not None]
    if not devs:
        raise ValueError(f"no report row for table={table!r}, quantity={quantity!r}, window={window!r}, cases={cases!r}")
    return 100.0 * max(devs)


def table_iii_comfort_frame():
    """Table III exposure times (h): the paper's, our literal reading of ISO 2631, and two fitted readings.

    Returns the table (a DataFrame by case), and the boundary levels fitted to both bands and to 1.2 Hz only.
    """
    hours = [paper.TABLE_III[c]["comfort_time_h"] for c in (1, 2, 3)]
    literal = table_iii_exposures()
    both = fit_boundary_level([literal[c][0] for c in (1, 2, 3)], hours)
    low = table_iii_exposures(frequencies=(1.2,))
    only12 = fit_boundary_level([low[c][0] for c in (1, 2, 3)], hours)
    fitted_both = table_iii_exposures(level=both)
    fitted_12 = table_iii_exposures(level=only12, frequencies=(1.2,))
    rows = []
    for c in (1, 2, 3):
        acc = dict(literal[c][0])
        rows.append({"case": c, "a 1.2 Hz (m/s² RMS)": acc[1.2], "a 9 Hz (m/s² RMS)": acc[9.0], "paper (h)": hours[c - 1],
                     "ISO 2631, band by band (h)": literal[c][1].hours, "governing (Hz)": literal[c][1].governing_frequency,
                     f"boundary ×{both:.2f}, both bands (h)": fitted_both[c][1].hours,
                     f"boundary ×{only12:.2f}, 1.2 Hz only (h)": fitted_12[c][1].hours})
    return pd.DataFrame(rows).set_index("case"), both, only12


def coverage_frame(sweep, kind: str = "electromagnetic"):
    """Worst case of each road class over the swept speeds, for ``kind``, beside Table IV (mm, N, m/s, W)."""
    t4 = paper.TABLE_IV
    d = sweep[sweep["suspension"] == kind]
    rows = []
    for cls, g in d.groupby("class"):
        worst = {"class": cls, "stroke (mm)": 1e3 * g["stroke"].max(), "RMS force (N)": g["rms_force"].max(),
                 "peak force (N)": g["peak_force"].max(), "max velocity (m/s)": g["max_velocity"].max(),
                 "RMS power (W)": g["rms_power"].max(), "a_w at worst speed (m/s²)": g["a_w"].max()}
        ok = (worst["stroke (mm)"] <= t4["stroke_mm"] and worst["RMS force (N)"] <= t4["steady_state_force_N"]
              and worst["max velocity (m/s)"] <= t4["peak_velocity_m_s"] and worst["RMS power (W)"] <= t4["rms_power_W"])
        worst["within Table IV at every speed"] = "yes" if ok else "no"
        rows.append(worst)
    rows.append({"class": "Table IV", "stroke (mm)": t4["stroke_mm"], "RMS force (N)": t4["steady_state_force_N"],
                 "peak force (N)": None, "max velocity (m/s)": t4["peak_velocity_m_s"], "RMS power (W)": t4["rms_power_W"],
                 "a_w at worst speed (m/s²)": None, "within Table IV at every speed": ""})
    return pd.DataFrame(rows).set_index("class")
